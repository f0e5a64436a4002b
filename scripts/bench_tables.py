#!/usr/bin/env python3
"""Markdown tables for the README from criterion medians saved by
`python3 scripts/criterion_medians.py > FILE` after each bench run.
Usage: python3 scripts/bench_tables.py core.txt scaling.txt scaling_plain.txt simd.txt simd_native.txt"""
import sys

def load(path):
    out = {}
    for line in open(path):
        name, ns = line.rstrip("\n").split("\t")
        out[name] = float(ns)
    return out

def fmt(ns):
    return "%.0f ns" % ns if ns < 1e4 else "%.1f µs" % (ns / 1e3)

core, scaling, plain, simd, native = (load(p) for p in sys.argv[1:6])
per = lambda d, k, n=4096: d[k] / n

print("| dimension | point sample | box ≤ 0.6 cells | box / point (target ≤ 2, 4, 8, 16) |")
print("| --- | --- | --- | --- |")
for d, target in zip(range(1, 5), (2, 4, 8, 16)):
    p, b = per(core, "box_vs_point/point/%d" % d), per(core, "box_vs_point/box<=0.6/%d" % d)
    print("| %dD | %.1f ns | %.1f ns | %.2f× |" % (d, p, b, b / p))
ours, theirs = per(core, "noise3_f64/inoise::noise3"), per(core, "noise3_f64/noise-0.9::Perlin::get")
print()
print("`noise3` f64: %.1f ns vs `noise` 0.9 `Perlin::get` %.1f ns: %.2f of its time (target ≤ 0.25)." % (ours, theirs, ours / theirs))
print("Worst boxes: 3D [0.37, 1000.61]³ %s, 3D whole range %s, 4D [0.37, 1000.61]⁴ %s." % (
    fmt(core["worst_box/3D [0.37, 1000.61]^3"]), fmt(core["worst_box/3D whole range"]), fmt(core["worst_box/4D [0.37, 1000.61]^4"])))
print()
sizes = ["1", "4", "16", "64", "256", "1024", "1000000000"]
print("| cells per axis | " + " | ".join("%dD plain | %dD tables" % (d, d) if d == 2 else "%dD" % d for d in range(1, 5)) + " |")
print("| --- " * 6 + "|")
for s in sizes:
    row = []
    for d in range(1, 5):
        k = "scaling_%dd/%s" % (d, s)
        row.append(fmt(plain[k]) + " | " + fmt(scaling[k]) if d == 2 else fmt(scaling[k]))
    print("| %s | %s |" % ("1e9" if s == "1000000000" else s, " | ".join(row)))
r2 = scaling["scaling_2d/1024"] / scaling["scaling_2d/1"]
r3 = scaling["scaling_3d/256"] / scaling["scaling_3d/1"]
ss = [k for k in scaling if k.startswith("inoise2_vs_supersampling_4x4_cells/supersampled")][0]
rs = scaling[ss] / scaling["inoise2_vs_supersampling_4x4_cells/inoise2"]
print()
print("2D 1024 cells / 1 cell: %.2f× (target ≤ 3). 3D 256 cells / 1 cell: %.1f× (target ≤ 50). "
      "`inoise2` on 4×4 cells vs %s point samples reaching 1e-3: %.0f× cheaper (target ≥ 100)." % (r2, r3, ss.split("/")[-1], rs))
print()
print("| f32, per element | default build | `-C target-cpu=native` |")
print("| --- | --- | --- |")
for f in ["noise3", "inoise2<=0.6", "inoise3<=0.6"]:
    cells = []
    for d in (simd, native):
        sc, ba = per(d, "simd_f32/%s/scalar" % f), per(d, "simd_f32/%s/batch" % f)
        cells.append("scalar %.1f ns, batch %.1f ns (%.2f×)" % (sc, ba, sc / ba))
    print("| %s | %s |" % (f.replace("<=", " ≤ "), " | ".join(cells)))
