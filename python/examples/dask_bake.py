"""Bake a heightmap of filtered fBm (exact texel means) with Dask and write it to zarr.

    python examples/dask_bake.py --size 8192 --chunk 2048 --out heights.zarr

The heightmap is a dask.array built with map_blocks (inoise.dask.grid): each chunk is one
grid call of its own part, its offset taken from block_info[None]["array-location"], so the
chunks meet without seams and any chunking works. It runs on a distributed.LocalCluster of
--workers processes here; pass --scheduler ADDRESS to run the same graph on a real cluster.
The default, 32768 x 32768 float32, is 4 GiB; larger sizes run the same way, chunk by chunk,
out of core.
"""

from __future__ import annotations

import argparse
import fractions
import time

import numpy as np


def positive_fraction(text: str) -> float:
    value = float(fractions.Fraction(text))
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=32768, help="texels per side (default 32768)")
    ap.add_argument("--chunk", type=int, default=4096, help="texels per chunk side (default 4096)")
    ap.add_argument("--out", required=True, help="the zarr store to write, DIR.zarr")
    ap.add_argument("--octaves", type=int, default=8, help="fBm octaves (default 8)")
    ap.add_argument(
        "--step",
        type=positive_fraction,
        default=1 / 64,
        help="lattice cells per texel, a number or a fraction such as 1/64 (default 1/64)",
    )
    ap.add_argument("--workers", type=int, default=2, help="worker processes of the LocalCluster (default 2)")
    ap.add_argument("--seed", type=int, default=None, help="a seeded field instead of Perlin's table")
    ap.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler to use instead")
    ap.add_argument("--float64", action="store_true", help="bake float64 instead of float32")
    args = ap.parse_args()

    import distributed

    import inoise
    import inoise.dask

    perlin = inoise.Perlin.improved() if args.seed is None else inoise.Perlin.seeded(args.seed)
    fbm = inoise.Fbm(perlin, args.octaves, 2.0, 0.5)
    dtype = np.float64 if args.float64 else np.float32
    shape = (args.size, args.size)
    heights = inoise.dask.grid(fbm.ifbm_grid, (0.0, 0.0), args.step, shape, chunks=args.chunk, dtype=dtype)
    texels = args.size * args.size
    print(
        f"{args.size} x {args.size} texels ({texels * np.dtype(dtype).itemsize / 2**30:.2f} GiB {np.dtype(dtype)}), "
        f"chunks of {args.chunk}, {args.octaves}-octave filtered fBm, {args.step} cells per texel, "
        f"backend {inoise.backend()}"
    )
    if args.scheduler:
        client = distributed.Client(args.scheduler)
        cluster = None
    else:
        cluster = distributed.LocalCluster(
            n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = distributed.Client(cluster)
    try:
        start = time.perf_counter()
        store = heights.to_zarr(args.out, overwrite=True, compute=False)
        future = client.compute(store)
        distributed.progress(future)
        future.result()
        seconds = time.perf_counter() - start
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"\nwrote {args.out} in {seconds:.1f} s: {texels / seconds / 1e6:.2f} million texels/s")


if __name__ == "__main__":
    main()
