"""The Dask seam: a grid assembled from irregular chunks computed on two worker processes is
one grid call, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

import inoise

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")

import inoise.dask  # noqa: E402  (needs dask)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
    )
    c = distributed.Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


def first_difference(a, b) -> str:
    width = a.dtype.itemsize
    k = tuple(np.argwhere(a.view(f"u{width}") != b.view(f"u{width}"))[0])
    return f"at {k}: chunked {float(a[k])!r} ({a[k].tobytes()[::-1].hex()}), one call {float(b[k])!r} ({b[k].tobytes()[::-1].hex()})"


@pytest.mark.parametrize(
    "dtype, origin, step",
    [(np.float32, (0.0, 0.0), 1 / 64), (np.float64, (-3.25, 17.5), (3 / 128, 0.1875))],
)
def test_irregular_chunks_on_two_processes_are_one_grid_call(client, dtype, origin, step):
    assert len(client.scheduler_info()["workers"]) == 2
    fbm = inoise.Fbm(inoise.Perlin.seeded(34), 8, 2.0, 0.5)
    shape, chunks = (1000, 777), (300, 250)
    assert inoise.dask.exact(origin, step, shape, chunks, dtype)
    lazy = inoise.dask.grid(fbm.ifbm_grid, origin, step, shape, chunks=chunks, dtype=dtype)
    assert lazy.chunks == ((300, 300, 300, 100), (250, 250, 250, 27))
    chunked = client.compute(lazy).result()
    whole = fbm.ifbm_grid(origin, step, shape, dtype=dtype)
    assert chunked.dtype == whole.dtype and chunked.shape == whole.shape
    same = chunked.view(f"u{whole.dtype.itemsize}") == whole.view(f"u{whole.dtype.itemsize}")
    assert same.all(), f"{(~same).sum()} texels differ; first {first_difference(chunked, whole)}"


def test_point_grids_and_3d_chunks_too(client):
    p = inoise.Perlin.improved()
    lazy = inoise.dask.grid(p.inoise_grid, (0.5, 0.25, -1.0), 0.125, (20, 33, 41), chunks=(7, 16, 9))
    assert np.array_equal(client.compute(lazy).result(), p.inoise_grid((0.5, 0.25, -1.0), 0.125, (20, 33, 41)))
    lazy = inoise.dask.grid(p.noise_grid, (0.0, 0.0), 0.375, (100, 90), chunks=(33, 40))
    assert np.array_equal(client.compute(lazy).result(), p.noise_grid((0.0, 0.0), 0.375, (100, 90)))


def test_inexact_chunk_origins_are_told():
    fbm = inoise.Fbm(inoise.Perlin.improved(), 4, 2.0, 0.5)
    assert not inoise.dask.exact((0.0, 0.0), 0.1, (100, 100), 30, np.float64)
    with pytest.warns(UserWarning, match="do not restart exactly"):
        lazy = inoise.dask.grid(fbm.ifbm_grid, (0.0, 0.0), 0.1, (100, 100), chunks=30)
    # Still the texel means, to rounding.
    whole = fbm.ifbm_grid((0.0, 0.0), 0.1, (100, 100))
    assert np.abs(lazy.compute(scheduler="synchronous") - whole).max() < 1e-12
