"""Grids of noise as Dask arrays: one grid call per chunk, for heightmaps larger than memory
or than one machine.

>>> import numpy as np, inoise, inoise.dask
>>> fbm = inoise.Fbm(inoise.Perlin.improved(), 8, 2.0, 0.5)
>>> heights = inoise.dask.grid(fbm.ifbm_grid, (0.0, 0.0), 1 / 64, (32768, 32768),
...                            chunks=4096, dtype=np.float32)
>>> heights.to_zarr("heights.zarr")                      # doctest: +SKIP

Each chunk is the grid call over its own part of the grid: its origin is the whole grid's
point at the chunk's offset, taken from ``block_info[None]["array-location"]``, so irregular
chunks work and any scheduler (threads, processes, a ``distributed`` cluster) runs it. A
texel mean depends only on the texel's corners, so the chunks meet without seams: where the
grid's coordinates restart exactly at each chunk (``origin + step * (start + i)`` equal to
``chunk_origin + step * i`` in the dtype, true for dyadic origins and steps such as 1/64), the
assembled array is one grid call's bits. :func:`exact` tells; :func:`grid` warns otherwise
(the chunks then differ from one call by the rounding of their coordinates, about an ulp).
"""

from __future__ import annotations

import warnings

import numpy as np

import dask.array as da

__all__ = ["exact", "grid"]


def _axes(origin, step, shape):
    d = len(shape)
    o = np.broadcast_to(np.asarray(origin, dtype=np.float64), (d,))
    s = np.broadcast_to(np.asarray(step, dtype=np.float64), (d,))
    return o, s


def _coordinates(origin, step, start, count, dtype):
    """``origin + step * index`` for ``index`` in ``start .. start + count`` (inclusive), in
    ``dtype``, as the Rust ``Grid::point`` computes it."""
    o, s = dtype.type(origin), dtype.type(step)
    i = np.arange(start, start + count + 1).astype(dtype)
    return o + s * i


def _chunk_exact(origin, step, start, count, dtype) -> bool:
    whole = _coordinates(origin, step, start, count, dtype)
    first = whole[0]
    part = _coordinates(first, step, 0, count, dtype)
    same = (whole.view(f"u{dtype.itemsize}") == part.view(f"u{dtype.itemsize}")) | (
        np.isnan(whole) & np.isnan(part)
    )
    return bool(same.all())


def exact(origin, step, shape, chunks, dtype=np.float64) -> bool:
    """Whether every chunk of ``chunks`` (Dask's forms: an int, a tuple, or per-axis tuples
    of sizes) restarts the grid's coordinates exactly, so that the chunked array is one grid
    call's bits."""
    dt = np.dtype(dtype)
    o, s = _axes(origin, step, shape)
    norm = da.core.normalize_chunks(chunks, tuple(shape), dtype=dt)
    d = len(shape)
    for k, sizes in enumerate(norm):
        axis = d - 1 - k  # numpy axis k is coordinate axis d - 1 - k
        start = 0
        for n in sizes:
            if not _chunk_exact(o[axis], s[axis], start, n, dt):
                return False
            start += n
    return True


def grid(method, origin, step, shape, *, chunks="auto", dtype=np.float64, threads: int = 1):
    """A lazy Dask array of ``method`` over a grid, one ``method`` call per chunk.

    ``method`` is a bound grid method: ``fbm.ifbm_grid``, ``perlin.inoise_grid``,
    ``perlin.noise_grid`` or ``fbm.fbm_grid`` (the value forms). ``origin``, ``step``,
    ``shape`` and ``dtype`` are the method's (``shape`` in numpy order, ``(ny, nx)`` or
    ``(nz, ny, nx)``); ``chunks`` is any of Dask's forms. ``threads`` is passed to each call
    (with Dask's own workers, leave it at 1). Warns where the chunks cannot give one call's
    bits (see :func:`exact`)."""
    dt = np.dtype(dtype)
    shape = tuple(int(v) for v in shape)
    o, s = _axes(origin, step, shape)
    norm = da.core.normalize_chunks(chunks, shape, dtype=dt)
    if not exact(o, s, shape, norm, dt):
        warnings.warn(
            "the chunks' coordinates do not restart exactly at every chunk (origin "
            f"{tuple(o)}, step {tuple(s)} in {dt}): chunks differ from one grid call by the "
            "rounding of their coordinates; a dyadic origin and step (such as 1/64) make them "
            "equal bit for bit",
            stacklevel=2,
        )
    d = len(shape)
    origin_t = [dt.type(v) for v in o]
    step_t = [dt.type(v) for v in s]

    def block(block_info=None):
        where = block_info[None]["array-location"]
        # Coordinate axis a is numpy axis d - 1 - a; each chunk starts at the grid's point.
        chunk_origin = tuple(
            float(origin_t[a] + step_t[a] * dt.type(where[d - 1 - a][0])) for a in range(d)
        )
        chunk_shape = tuple(stop - start for start, stop in where)
        return method(chunk_origin, tuple(float(v) for v in step_t), chunk_shape, dtype=dt, threads=threads)

    return da.map_blocks(block, chunks=norm, dtype=dt, meta=np.empty((0,) * d, dt))
