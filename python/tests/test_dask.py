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
    [(np.float32, (0.0, 0.0), 1 / 64), (np.float64, (-3.25, 17.5), (3 / 128, 0.1875)), (np.float32, (0.1, -2.3), (0.1, 0.07)), (np.float64, (1e6 + 0.3, 0.0), 0.1)],
)
def test_irregular_chunks_on_two_processes_are_one_grid_call(client, dtype, origin, step):
    assert len(client.scheduler_info()["workers"]) == 2
    fbm = inoise.Fbm(inoise.Perlin.seeded(34), 8, 2.0, 0.5)
    shape, chunks = (1000, 777), (300, 250)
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


def test_windows_are_the_grids_bits_for_any_step():
    # Not dyadic: a grid restarted at a chunk's first point would round its coordinates anew.
    p = inoise.Perlin.seeded(5)
    whole = p.inoise_grid((0.1, 0.0), 0.1, (60, 50), dtype=np.float32)
    part = p.inoise_grid((0.1, 0.0), 0.1, (20, 30), dtype=np.float32, start=(13, 29))
    assert part.tobytes() == whole[29:49, 13:43].tobytes()
    restarted = p.inoise_grid((0.1 + 0.1 * 13, 0.1 * 29), 0.1, (20, 30), dtype=np.float32)
    assert restarted.tobytes() != part.tobytes()
    with pytest.raises(ValueError, match="start must be 2 indices"):
        p.inoise_grid((0.0, 0.0), 0.1, (4, 4), start=(1, -1))


def test_windows_are_the_grids_bits_where_coordinates_round_coarser_than_the_step():
    # Rows past 2**53 hold every other integer only: texels of 0 and 2 cells among texels of
    # 1, which the tiles of a window (or of a thread's share) mix otherwise than the grid's.
    p = inoise.Perlin.improved()
    origin = (0.25, 2.0**53 - 48)
    whole = p.inoise_grid(origin, 1.0, (300, 200))
    for y0 in (5, 13):
        part = p.inoise_grid(origin, 1.0, (300 - y0, 200), start=(0, y0))
        assert part.tobytes() == whole[y0:].tobytes(), f"window from row {y0}"
    assert p.inoise_grid(origin, 1.0, (300, 200), threads=3).tobytes() == whole.tobytes()
