// three.js itself on issue 13's four lookup cases, the reference that bench/arc_length_bench's
// exact lookups are compared with (bench/lookup_comparison.py runs both, side by side).
//
//   node bench/three_js/lookup_bench.mjs [--min-time SECONDS] [--json]
//
// Each case is Curve.getPointAt(u) (arcLengthDivisions = 200, three.js's default) on 4096
// requests: uniform random u in [0, 1), or playback u = i / 4095. It prints CPU nanoseconds per
// lookup (process.cpuUsage, like Google Benchmark's CPU time) after a warm-up that lets the JIT
// compile the loop. The curves are those of arc_length_bench.cpp:
//   S-shaped Bezier (0,0), (0.1,1), (0.9,-1), (1,0);
//   uniform Catmull-Rom (type 'catmullrom', tension 0.5) through (0,0), (1,2), (2,-1), (3,1.5),
//   (4,-0.5), (5,0), open: three.js extends the ends as 2 P0 - P1 and 2 P5 - P4.
import * as THREE from 'three';

const args = process.argv.slice(2);
const minTime = args.includes('--min-time') ? Number(args[args.indexOf('--min-time') + 1]) : 0.5;
const json = args.includes('--json');

// xorshift32: the requests only need to be uniform and the same on every run.
function uniformRequests(count, seed) {
    let x = seed >>> 0;
    const out = new Float64Array(count);
    for (let i = 0; i < count; ++i) {
        x ^= x << 13;
        x >>>= 0;
        x ^= x >>> 17;
        x ^= x << 5;
        x >>>= 0;
        out[i] = x / 4294967296;
    }
    return out;
}

function playbackRequests(count) {
    const out = new Float64Array(count);
    for (let i = 0; i < count; ++i) out[i] = i / (count - 1);
    return out;
}

function measure(curve, requests) {
    const mask = requests.length - 1;
    let sink = 0;
    for (let i = 0; i < 200000; ++i) sink += curve.getPointAt(requests[i & mask]).x;
    let iterations = 0;
    const start = process.cpuUsage();
    const wallStart = process.hrtime.bigint();
    const batch = 65536;
    for (;;) {
        for (let i = 0; i < batch; ++i) sink += curve.getPointAt(requests[(iterations + i) & mask]).x;
        iterations += batch;
        if (Number(process.hrtime.bigint() - wallStart) >= minTime * 1e9) break;
    }
    const used = process.cpuUsage(start);
    if (sink === 0.123456789) console.log('');
    return ((used.user + used.system) * 1000) / iterations;
}

const bezier = new THREE.CubicBezierCurve(
    new THREE.Vector2(0, 0), new THREE.Vector2(0.1, 1), new THREE.Vector2(0.9, -1),
    new THREE.Vector2(1, 0));
const points = [[0, 0], [1, 2], [2, -1], [3, 1.5], [4, -0.5], [5, 0]].map(
    ([x, y]) => new THREE.Vector3(x, y, 0));
const catmullRom = new THREE.CatmullRomCurve3(points, false, 'catmullrom', 0.5);

const cases = [
    ['SBezier', bezier],
    ['UniformCatmullRom6', catmullRom],
];
const results = [];
for (const [name, curve] of cases) {
    curve.arcLengthDivisions = 200;
    for (const [kind, requests] of [
             ['random', uniformRequests(4096, 13)], ['sequential', playbackRequests(4096)]]) {
        results.push({name: `BM_${name}_${kind}_ThreeJsLibrary`, cpu_ns: measure(curve, requests)});
    }
}
if (json) {
    console.log(JSON.stringify({three: THREE.REVISION, benchmarks: results}));
} else {
    for (const r of results) console.log(`${r.name.padEnd(40)} ${r.cpu_ns.toFixed(1)} ns`);
}
