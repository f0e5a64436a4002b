"""Side-by-side timings, in one process: inoise from Python against the same Rust batch and grid
calls (timed inside the extension, on the same inputs, into an output allocated once), and
against the other noise packages that import here (noise, opensimplex, pyfastnoiselite,
pyfastnoisesimd), on a 1024 x 1024 point grid and 10^6 random 3D points; then the texel
means, which none of them has.

    python bench.py [--rounds 15] [--json]

Inputs are random and generated before any timing; each round times every case once after an
untimed call, Python and Rust alternating (every other round in reverse order, Rust first);
the table gives medians. The other
packages run single-threaded, as inoise does unless told otherwise.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import platform
import statistics
import sys
import time

import numpy as np

# Run as `python bench.py` in python/, this directory (the package's sources, without the
# compiled module) would shadow the installed package.
_here = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _here]

import inoise  # noqa: E402
from inoise import _inoise  # noqa: E402

N_POINTS = 1_000_000
SIDE = 1024


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def timed(f) -> float:
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


class Case:
    """One row: a package's call on one task, timed once per round."""

    def __init__(self, task: str, package: str, run, elements: int, note: str = "", rust=None, warm=True):
        self.task, self.package, self.run, self.elements, self.note = task, package, run, elements, note
        # Whether each timed call follows an untimed one, as the Rust side's does: both then
        # time a call whose output is in cache, as in a loop of calls.
        self.warm = warm
        self.rust = rust  # a callable giving the seconds of one Rust call, for inoise's rows
        self.times: list = []
        self.rust_times: list = []


def other_packages(pts32: np.ndarray, xs: np.ndarray, loop_points: int) -> list:
    """The other packages' cases that can run here, each on the same task as inoise's."""
    cases = []
    sub = pts32[:loop_points].astype(np.float64)
    scale = N_POINTS / loop_points
    try:
        import noise  # the `noise` package: C functions called per point

        def noise_points():
            f = noise.pnoise3
            for x, y, z in sub:
                f(x, y, z)

        def noise_grid():
            f = noise.pnoise2
            for y in xs[: SIDE // 16]:
                for x in xs:
                    f(x, y)

        loop = f"a Python loop over {loop_points:,} points, x{scale:g}"
        cases.append(Case("random points (3D)", "noise (pnoise3 per point)", noise_points, loop_points, loop,
                          warm=False))
        cases.append(Case("point grid (2D)", "noise (pnoise2 per point)", noise_grid, SIDE * SIDE // 16,
                          "a Python loop over 1/16 of the grid, x16", warm=False))
    except ImportError:
        pass
    try:
        import opensimplex

        try:
            import numba  # noqa: F401  (opensimplex compiles its loops with it when installed)

            jit = ", numba"
        except ImportError:
            jit = ", no numba"
        opensimplex.seed(1234)
        ys = xs.astype(np.float64)

        def os_grid():
            opensimplex.noise2array(ys, ys)

        def os_points():
            f = opensimplex.noise3
            for x, y, z in sub:
                f(x, y, z)

        cases.append(Case("point grid (2D)", "opensimplex (noise2array)", os_grid, SIDE * SIDE,
                          f"OpenSimplex, not Perlin{jit}; an outer-product grid"))
        cases.append(Case("random points (3D)", "opensimplex (noise3 per point)", os_points, loop_points,
                          f"OpenSimplex{jit}; a Python loop over {loop_points:,} points, x{scale:g}", warm=False))
    except ImportError:
        pass
    try:
        import pyfastnoiselite.pyfastnoiselite as fnl

        lite = fnl.FastNoiseLite(1234)
        lite.noise_type = fnl.NoiseType.NoiseType_Perlin
        lite.frequency = 1.0
        lite_coords = np.ascontiguousarray(pts32.T, dtype=np.float32)
        gx, gy = np.meshgrid(xs, xs)
        lite_grid = np.ascontiguousarray(np.stack([gx.ravel(), gy.ravel()]), dtype=np.float32)

        cases.append(Case("random points (3D)", "pyfastnoiselite (gen_from_coords)",
                          lambda: lite.gen_from_coords(lite_coords), N_POINTS, "Perlin"))
        cases.append(Case("point grid (2D)", "pyfastnoiselite (gen_from_coords)",
                          lambda: lite.gen_from_coords(lite_grid), SIDE * SIDE, "Perlin, coordinates given"))
    except ImportError:
        pass
    try:
        # pyfastnoisesimd 0.4.2 calls np.product, which numpy 2 removed (np.prod is the same).
        if not hasattr(np, "product"):
            np.product = np.prod
        import pyfastnoisesimd as fns

        simd_gen = fns.Noise(seed=1234, numWorkers=1)
        simd_gen.noiseType = fns.NoiseType.Perlin
        simd_gen.frequency = 1.0
        simd_coords = fns.empty_coords(N_POINTS)
        simd_coords[:, :N_POINTS] = pts32.T
        simd = f"SIMD alignment {fns.extension.SIMD_ALIGNMENT} B"

        cases.append(Case("random points (3D)", "pyfastnoisesimd (genFromCoords)",
                          lambda: simd_gen.genFromCoords(simd_coords), N_POINTS, f"Perlin, {simd}"))
        cases.append(Case("point grid (2D)", "pyfastnoisesimd (genAsGrid)",
                          lambda: simd_gen.genAsGrid(shape=[1, SIDE, SIDE]), SIDE * SIDE, f"Perlin, {simd}"))
    except ImportError:
        pass
    return cases


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--loop-points", type=int, default=100_000,
                    help="points the per-point Python loops of other packages take (scaled to 10^6)")
    ap.add_argument("--json", action="store_true", help="print the medians as JSON too")
    ap.add_argument("--inoise-only", action="store_true", help="skip the other packages")
    args = ap.parse_args()

    rng = np.random.default_rng(2026)
    pts64 = rng.uniform(-100.0, 100.0, (N_POINTS, 3))
    pts32 = pts64.astype(np.float32)
    xs = (np.arange(SIDE) / 64).astype(np.float32)
    p = inoise.Perlin.improved()
    fbm = inoise.Fbm(p, 8, 2.0, 0.5)
    field, ffield = p._field, fbm._field
    grid = dict(origin=[0.0, 0.0], size=[SIDE, SIDE])
    lo2 = np.ascontiguousarray(pts32[:, :2])
    hi2 = lo2 + rng.uniform(0, 0.6, (N_POINTS, 2)).astype(np.float32)

    out_pts = np.empty(N_POINTS, np.float32)
    out_grid = np.empty((SIDE, SIDE), np.float32)
    t_pts32 = lambda: _inoise.time_batch(field, pts32, None, 1)[0]  # noqa: E731
    t_pgrid = lambda: _inoise.time_grid(field, False, grid["origin"], [1 / 64] * 2, grid["size"], True, 1)[0]  # noqa: E731
    t_tgrid = lambda: _inoise.time_grid(field, True, grid["origin"], [1 / 8] * 2, grid["size"], True, 1)[0]  # noqa: E731
    cases = [
        Case("random points (3D)", "inoise noise, float32", lambda: p.noise(pts32), N_POINTS, rust=t_pts32),
        Case("random points (3D)", "inoise noise, float32, out=", lambda: p.noise(pts32, out=out_pts), N_POINTS,
             rust=t_pts32),
        Case("random points (3D)", "inoise noise, float64", lambda: p.noise(pts64), N_POINTS,
             rust=lambda: _inoise.time_batch(field, pts64, None, 1)[0]),
        Case("random points (3D)", "inoise noise, float32, threads=2", lambda: p.noise(pts32, threads=2), N_POINTS),
        Case("point grid (2D)", "inoise noise_grid, float32",
             lambda: p.noise_grid((0, 0), 1 / 64, (SIDE, SIDE), dtype=np.float32), SIDE * SIDE, rust=t_pgrid),
        Case("point grid (2D)", "inoise noise_grid, float32, out=",
             lambda: p.noise_grid((0, 0), 1 / 64, (SIDE, SIDE), dtype=np.float32, out=out_grid), SIDE * SIDE,
             rust=t_pgrid),
        Case("texel means (2D)", "inoise inoise_grid, float32, 1/8 cell",
             lambda: p.inoise_grid((0, 0), 1 / 8, (SIDE, SIDE), dtype=np.float32), SIDE * SIDE, rust=t_tgrid),
        Case("texel means (2D)", "inoise inoise_grid, float32, 1/8 cell, out=",
             lambda: p.inoise_grid((0, 0), 1 / 8, (SIDE, SIDE), dtype=np.float32, out=out_grid), SIDE * SIDE,
             rust=t_tgrid),
        Case("texel means (2D)", "inoise inoise_grid, float64, 1/8 cell", lambda: p.inoise_grid((0, 0), 1 / 8, (SIDE, SIDE)),
             SIDE * SIDE, rust=lambda: _inoise.time_grid(field, True, grid["origin"], [1 / 8] * 2, grid["size"], False, 1)[0]),
        Case("texel means (2D)", "inoise inoise_grid, float32, threads=2",
             lambda: p.inoise_grid((0, 0), 1 / 8, (SIDE, SIDE), dtype=np.float32, threads=2), SIDE * SIDE),
        Case("texel means (2D)", "inoise ifbm_grid 8 octaves, float32, 1/64 cell",
             lambda: fbm.ifbm_grid((0, 0), 1 / 64, (SIDE, SIDE), dtype=np.float32), SIDE * SIDE,
             rust=lambda: _inoise.time_grid(ffield, True, grid["origin"], [1 / 64] * 2, grid["size"], True, 1)[0]),
        Case("texel means (2D)", "inoise inoise, float32, 10^6 random boxes <= 0.6 cells",
             lambda: p.inoise(lo2, hi2), N_POINTS, rust=lambda: _inoise.time_batch(field, lo2, hi2, 1)[0]),
    ]
    if not args.inoise_only:
        cases += other_packages(pts32, xs, args.loop_points)

    for c in cases:  # warm up every call once
        c.run()
        if c.rust:
            c.rust()
    def python_side(c):
        if c.warm:
            c.run()
        c.times.append(timed(c.run))

    def rust_side(c):
        if c.rust:
            c.rust_times.append(c.rust())

    for r in range(args.rounds):
        # Every other round the cases run in reverse order, Rust before Python: neither side
        # always follows the same call.
        forward = r % 2 == 0
        for c in cases if forward else cases[::-1]:
            for side in (python_side, rust_side) if forward else (rust_side, python_side):
                side(c)

    print(f"CPU: {cpu_name()} ({inoise.backend()}), Python {platform.python_version()}, numpy {np.__version__}; "
          f"medians of {args.rounds} rounds")
    print()
    print("| task | package | time | per element | vs the Rust call | note |")
    print("| --- | --- | --- | --- | --- | --- |")
    rows = []
    for c in cases:
        med = statistics.median(c.times)
        scale = N_POINTS / c.elements if c.task == "random points (3D)" else SIDE * SIDE / c.elements
        total = med * scale
        per = med / c.elements * 1e9
        vs = ""
        rust_med = None
        if c.rust_times:
            rust_med = statistics.median(c.rust_times)
            vs = f"{med / rust_med:.3f}x ({rust_med * 1e3:.2f} ms)"
        print(f"| {c.task} | {c.package} | {total * 1e3:.2f} ms | {per:.2f} ns | {vs} | {c.note} |")
        rows.append(dict(task=c.task, package=c.package, ms=total * 1e3, ns=per,
                         rust_ms=None if rust_med is None else rust_med * 1e3, note=c.note))
    if args.json:
        print(json.dumps(dict(cpu=cpu_name(), backend=inoise.backend(), rounds=args.rounds, rows=rows), indent=1))

if __name__ == "__main__":
    main()
