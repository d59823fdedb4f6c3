#!/usr/bin/env python3
"""Draws assets/sprites/plane.png: a 48 x 32 paper plane pointing right (+x is the heading the
object turns to), straight RGBA with a transparent background. Run from anywhere; stdlib only."""
import os
import struct
import zlib

W, H = 48, 32


def inside(px, py, tri):
    (ax, ay), (bx, by), (cx, cy) = tri
    d1 = (px - bx) * (ay - by) - (ax - bx) * (py - by)
    d2 = (px - cx) * (by - cy) - (bx - cx) * (py - cy)
    d3 = (px - ax) * (cy - ay) - (cx - ax) * (py - ay)
    neg = d1 < 0 or d2 < 0 or d3 < 0
    pos = d1 > 0 or d2 > 0 or d3 > 0
    return not (neg and pos)


# Upper wing (light), lower wing (darker), tip at the right middle.
upper = ((46.0, 16.0), (2.0, 2.0), (14.0, 16.0))
lower = ((46.0, 16.0), (14.0, 16.0), (2.0, 30.0))
keel = ((46.0, 16.0), (14.0, 16.0), (10.0, 22.0))

rows = []
for y in range(H):
    row = bytearray([0])  # PNG filter type 0 (none)
    for x in range(W):
        # 4 x 4 supersampling for smooth edges
        cover = {"u": 0, "l": 0, "k": 0}
        for sy in range(4):
            for sx in range(4):
                p = (x + (sx + 0.5) / 4, y + (sy + 0.5) / 4)
                if inside(*p, keel):
                    cover["k"] += 1
                elif inside(*p, upper):
                    cover["u"] += 1
                elif inside(*p, lower):
                    cover["l"] += 1
        total = sum(cover.values())
        if total == 0:
            row += bytes([0, 0, 0, 0])
            continue
        colours = {"u": (250, 200, 70), "l": (215, 140, 40), "k": (150, 80, 30)}
        rgb = [sum(colours[k][i] * n for k, n in cover.items()) // total for i in range(3)]
        row += bytes(rgb + [255 * total // 16])
    rows.append(bytes(row))


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


png = b"\x89PNG\r\n\x1a\n"
png += chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 6, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9))
png += chunk(b"IEND", b"")
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plane.png")
with open(out, "wb") as f:
    f.write(png)
print(out)
