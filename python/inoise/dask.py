"""Grids of noise as Dask arrays: one grid call per chunk, for heightmaps larger than memory
or than one machine.

>>> import numpy as np, inoise, inoise.dask
>>> fbm = inoise.Fbm(inoise.Perlin.improved(), 8, 2.0, 0.5)
>>> heights = inoise.dask.grid(fbm.ifbm_grid, (0.0, 0.0), 1 / 64, (32768, 32768),
...                            chunks=4096, dtype=np.float32)
>>> heights.to_zarr("heights.zarr")                      # doctest: +SKIP

Each chunk is the grid call over its own part of the grid, a window of it (the grid methods'
``start=``): its points are the whole grid's, ``origin + step * (start + i)``, bit for bit,
with the chunk's offset taken from ``block_info[None]["array-location"]``, so irregular chunks
work and any scheduler (threads, processes, a ``distributed`` cluster) runs it. A texel mean
depends only on the texel's corners, so the chunks meet without seams: the assembled array
is one grid call's bits, whatever the origin and step.
"""

from __future__ import annotations

import numpy as np

import dask.array as da

__all__ = ["grid"]


def _axes(origin, step, shape):
    """Origin and step as tuples of one float per axis (errors at graph build, not compute)."""
    d = len(shape)
    o = np.broadcast_to(np.asarray(origin, dtype=np.float64), (d,))
    s = np.broadcast_to(np.asarray(step, dtype=np.float64), (d,))
    return tuple(float(v) for v in o), tuple(float(v) for v in s)


def grid(method, origin, step, shape, *, chunks="auto", dtype=np.float64, threads: int = 1):
    """A lazy Dask array of ``method`` over a grid, one ``method`` call per chunk.

    ``method`` is a bound grid method: ``fbm.ifbm_grid``, ``perlin.inoise_grid``,
    ``perlin.noise_grid`` or ``fbm.fbm_grid`` (the value forms). ``origin``, ``step``,
    ``shape`` and ``dtype`` are the method's (``shape`` in numpy order, ``(ny, nx)`` or
    ``(nz, ny, nx)``); ``chunks`` is any of Dask's forms. ``threads`` is passed to each call
    (with Dask's own workers, leave it at 1). The assembled array is one call's bits."""
    dt = np.dtype(dtype)
    shape = tuple(int(v) for v in shape)
    o, s = _axes(origin, step, shape)
    norm = da.core.normalize_chunks(chunks, shape, dtype=dt)
    d = len(shape)

    def block(block_info=None):
        where = block_info[None]["array-location"]
        # Coordinate axis a is numpy axis d - 1 - a; each chunk is the window of the grid
        # from its first index.
        start = tuple(int(where[d - 1 - a][0]) for a in range(d))
        chunk_shape = tuple(stop - begin for begin, stop in where)
        return method(o, s, chunk_shape, dtype=dt, threads=threads, start=start)

    return da.map_blocks(block, chunks=norm, dtype=dt, meta=np.empty((0,) * d, dt))
