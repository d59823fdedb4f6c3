#include "message_text.hpp"

#include <cstdio>

namespace mp {

namespace {

// Length of the valid UTF-8 sequence starting at `i`, 0 when the bytes there are not one
// (overlong forms, surrogates and code points above U+10FFFF count as invalid).
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b = byte(i);
    if (b < 0x80) return 1;
    std::size_t n = 0;
    unsigned min = 0;
    unsigned cp = 0;
    if ((b & 0xe0) == 0xc0) {
        n = 2, min = 0x80, cp = b & 0x1fu;
    } else if ((b & 0xf0) == 0xe0) {
        n = 3, min = 0x800, cp = b & 0x0fu;
    } else if ((b & 0xf8) == 0xf0) {
        n = 4, min = 0x10000, cp = b & 0x07u;
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xc0) != 0x80) return 0;
        cp = (cp << 6) | (byte(i + k) & 0x3fu);
    }
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
    return n;
}

void append_escaped(std::string& out, std::string_view text, std::size_t limit) {
    std::size_t i = 0;
    while (i < text.size() && i < limit) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const std::size_t n = utf8_sequence(text, i);
        char buf[8];
        if (n == 0) {
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
            ++i;
        } else if (n == 1 && (c < 0x20 || c == 0x7f)) {
            if (c == '\n')
                out += "\\n";
            else if (c == '\t')
                out += "\\t";
            else if (c == '\r')
                out += "\\r";
            else {
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
            }
            ++i;
        } else {
            if (i + n > limit) break; // do not cut a character in half
            out.append(text.substr(i, n));
            i += n;
        }
    }
}

} // namespace

std::string printable_text(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    append_escaped(out, text, text.size());
    return out;
}

std::string quoted_text(std::string_view text, std::size_t max_chars) {
    std::string out = "\"";
    append_escaped(out, text, max_chars);
    if (text.size() <= max_chars) return out + "\"";
    return out + "...\" (" + std::to_string(text.size()) + " bytes)";
}

} // namespace mp
