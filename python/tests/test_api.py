"""The Python API: its conventions (shapes, broadcasting, dtypes, strides), its errors, the GIL
and threads. Expected values come from the Rust bits through other calls (checked against the
vector file in test_vectors.py), from Perlin's published value, or from identities."""

from __future__ import annotations

import pickle
import re
import threading
import time

import numpy as np
import pytest

import inoise
from inoise import _inoise

P = inoise.Perlin.improved()
F = inoise.Fbm(P, 8, 2.0, 0.5)
RNG = np.random.default_rng(0x1B0034)


def bits(a) -> np.ndarray:
    a = np.asarray(a)
    a = np.ascontiguousarray(a) if a.ndim else a.copy()
    return a.view(f"u{a.dtype.itemsize}")


def show(values) -> str:
    """Values in decimal and as their bits."""
    a = np.atleast_1d(np.asarray(values))
    return "[" + ", ".join(f"{float(v)!r} ({hex(int(bits(v)))})" for v in a.ravel()) + "]"


def assert_same_bits(got, expected, what="", inputs=None):
    """Equal bits (NaN matching NaN); on failure, the first differing element and, given the
    inputs (elements along the result's leading axes), its input, in decimal and hex."""
    got, expected = np.asarray(got), np.asarray(expected)
    assert got.dtype == expected.dtype, f"{what}: dtype {got.dtype}, expected {expected.dtype}"
    assert got.shape == expected.shape, f"{what}: shape {got.shape}, expected {expected.shape}"
    equal = (bits(got) == bits(expected)) | (np.isnan(got) & np.isnan(expected))
    if not equal.all():
        k = tuple(int(i) for i in np.argwhere(~equal)[0])
        shown = ""
        if inputs is not None:
            shown = ", input " + " / ".join(show(np.asarray(a)[k[: np.ndim(a) - 1] or k]) for a in inputs)
        raise AssertionError(
            f"{what}: {(~equal).sum()} differ; at {k}{shown}: got {show(got[k])}, expected {show(expected[k])}"
        )


# ---- published values and scalars


def test_perlins_published_value():
    v = P.noise([3.14, 42, 7])
    assert isinstance(v, np.float64)
    assert v == 0.13691995878400012, f"{v!r} ({v.hex()})"
    # The same with integers converted, and in a batch.
    assert P.noise(np.array([[3.14, 42, 7]] * 3))[2] == 0.13691995878400012


def test_noise_at_half_is_minus_a_quarter():
    # Perlin's reference noise at (0.5, 0.5, 0.5) is exactly -0.25, in both precisions.
    assert P.noise(np.full(3, 0.5, np.float32)) == np.float32(-0.25)
    assert P.noise(np.full(3, 0.5)) == -0.25


# ---- shapes and broadcasting


@pytest.mark.parametrize("d", [1, 2, 3, 4])
def test_shapes_are_kept(d):
    pts = RNG.uniform(-10, 10, (3, 5, d))
    v, g = P.noise_deriv(pts)
    assert v.shape == (3, 5) and g.shape == (3, 5, d)
    assert_same_bits(v, P.noise(pts), "noise_deriv values vs noise")
    flat = P.noise(pts.reshape(-1, d)).reshape(3, 5)
    assert_same_bits(P.noise(pts), flat, "a 3-D array vs its flattened batch")


def test_one_point_gives_a_scalar_and_a_gradient():
    v, g = P.noise_deriv([0.3, 0.7])
    assert np.ndim(v) == 0 and g.shape == (2,)
    m, gm = P.inoise_deriv([0.1, 0.2], [0.6, 0.5])
    assert np.ndim(m) == 0 and gm.shape == (2,)


def test_lo_and_hi_broadcast():
    lo = RNG.uniform(-5, 5, (4, 1, 3))
    hi = lo[0, 0] + RNG.uniform(0, 2, (6, 3))  # (6, 3) against (4, 1, 3): (4, 6, 3)
    got = P.inoise(lo, hi)
    assert got.shape == (4, 6)
    lo_b, hi_b = np.broadcast_arrays(lo, hi)
    assert_same_bits(got, P.inoise(lo_b.copy(), hi_b.copy()), "broadcast vs explicit")
    # A scalar corner broadcasts on every axis.
    assert_same_bits(F.ifbm(0.25, hi), F.ifbm(np.full_like(hi, 0.25), hi), "scalar lo")


def test_empty_arrays():
    assert P.noise(np.zeros((0, 3))).shape == (0,)
    assert P.inoise(np.zeros((2, 0, 2)), np.zeros((2, 0, 2))).shape == (2, 0)
    assert F.ifbm_grid(0, 0.5, (0, 4)).shape == (0, 4)


def test_a_point_box_is_the_point():
    p = RNG.uniform(-50, 50, (100, 3))
    assert_same_bits(P.inoise(p, p), P.noise(p), "inoise(p, p) vs noise(p)", inputs=[p])


def test_a_reversed_box_is_the_box():
    lo = RNG.uniform(-50, 50, (100, 2))
    hi = lo + RNG.uniform(0, 3, (100, 2))
    assert_same_bits(P.inoise(hi, lo), P.inoise(lo, hi), "reversed box", inputs=[lo, hi])


# ---- dtypes


def test_float32_stays_float32_and_is_the_f32_path():
    p64 = RNG.uniform(-20, 20, (1000, 3))
    p32 = p64.astype(np.float32)
    v32 = P.noise(p32)
    assert v32.dtype == np.float32
    # The f32 path widens exactly and rounds the f64 result once.
    assert_same_bits(v32, P.noise(p32.astype(np.float64)).astype(np.float32), "f32 vs rounded f64", inputs=[p32])


def test_integers_become_float64():
    p = RNG.integers(-100, 100, (50, 2))
    for dt in (np.int8, np.int32, np.int64, np.uint16):
        got = P.noise(p.astype(dt) if dt != np.uint16 else np.abs(p).astype(dt))
        assert got.dtype == np.float64
    assert_same_bits(P.noise(p), P.noise(p.astype(np.float64)), "int64 vs float64")
    assert P.noise([[1, 2]]).dtype == np.float64


def test_mixed_precisions_give_float64():
    lo = RNG.uniform(0, 5, (10, 2)).astype(np.float32)
    hi = lo.astype(np.float64) + 0.5
    assert P.inoise(lo, hi).dtype == np.float64
    assert P.inoise(lo, lo + np.float32(0.5)).dtype == np.float32


@pytest.mark.parametrize(
    "value, dtype_name",
    [
        (np.zeros((2, 3), np.complex128), "complex128"),
        (np.zeros((2, 3), np.float16), "float16"),
        (np.zeros((2, 3), bool), "bool"),
        (np.array([["a", "b"]]), "<U1"),
        (np.array([[None, 1.0]], dtype=object), "object"),
    ],
)
def test_other_dtypes_are_type_errors_naming_the_dtype(value, dtype_name):
    with pytest.raises(TypeError, match=dtype_name):
        P.noise(value)
    with pytest.raises(TypeError, match=dtype_name):
        P.inoise(value, np.zeros((2, 3)))
    with pytest.raises(TypeError, match=dtype_name):
        F.ifbm_footprint(value, value, value)


def test_byte_order_is_converted():
    p = RNG.uniform(-5, 5, (20, 3))
    assert_same_bits(P.noise(p.astype(">f8")), P.noise(p), "big-endian")


# ---- strides


def test_non_contiguous_and_negative_strides_work():
    base = RNG.uniform(-30, 30, (200, 8))
    cases = {
        "every other row": base[::2, :3],
        "reversed rows": base[::-1, 2:5],
        "reversed axes": base[:, 5:2:-1],
        "Fortran order": np.asfortranarray(base[:, :3]),
        "transposed": base[:3].T,
    }
    for what, arr in cases.items():
        assert not arr.flags.c_contiguous or what == "transposed"
        assert_same_bits(P.noise(arr), P.noise(np.ascontiguousarray(arr)), what, inputs=[arr])
        assert_same_bits(F.ifbm(arr, arr[::-1] + 0.5), F.ifbm(arr.copy(), arr[::-1].copy() + 0.5), what)


# ---- NaN and huge inputs


def test_nan_and_infinity_give_nan():
    bad = np.array([[np.nan, 0.5, 0.5], [0.5, np.inf, 0.5], [0.5, 0.5, -np.inf]])
    assert np.isnan(P.noise(bad)).all()
    assert np.isnan(P.inoise(bad, np.zeros(3))).all()
    v, g = F.fbm_deriv(bad)
    assert np.isnan(v).all()
    corners = np.zeros((4, 2))
    corners[2, 0] = np.nan
    assert np.isnan(P.inoise_footprint(corners))
    assert np.isnan(F.ifbm_grid((np.nan, 0.0), 0.5, (2, 3))).all()


def test_huge_boxes_are_finite_and_bounded():
    m = P.inoise(np.full(3, -1e300), np.full(3, 1e300))
    assert np.isfinite(m) and abs(m) <= inoise.BOUNDS[2]


# ---- errors


@pytest.mark.parametrize("shape", [(5,), (10, 5), (3, 0), ()])
def test_a_wrong_last_axis_is_a_value_error_with_the_shape(shape):
    with pytest.raises(ValueError, match=r"\(\.\.\., D\) with D = 1, 2, 3 or 4.*found shape " + re_shape(shape)):
        P.noise(np.zeros(shape))


def re_shape(shape) -> str:
    return re.escape(str(tuple(shape)))


def test_shapes_that_do_not_broadcast():
    with pytest.raises(ValueError, match=r"lo has shape \(3, 2\), hi has shape \(4, 2\)"):
        P.inoise(np.zeros((3, 2)), np.ones((4, 2)))
    with pytest.raises(ValueError, match=r"center has shape \(2, 2\), dpdx has shape \(3, 2\)"):
        P.inoise_footprint(np.zeros((2, 2)), np.ones((3, 2)), np.ones(2))


def test_period_errors():
    with pytest.raises(ValueError, match="the period of axis 1 must be in 1..=256, got 257"):
        P.with_period((8, 257))
    with pytest.raises(ValueError, match="the period of axis 0 must be in 1..=256, got 0"):
        P.with_period([0])
    with pytest.raises(ValueError, match="the period of axis 2 must be in 1..=256, got 70000"):
        P.with_period((8, 8, 70000))
    with pytest.raises(ValueError, match="1 to 4 periods.*got 5"):
        P.with_period((8,) * 5)
    with pytest.raises(TypeError):
        P.with_period((8.5, 8))
    assert P.with_period((8, 8)).period == (8, 8, 256, 256)
    assert P.with_period(16).period == (16, 256, 256, 256)


def test_fbm_parameter_errors():
    with pytest.raises(ValueError, match=r"1..=64 octaves, got 0"):
        inoise.Fbm(P, 0)
    with pytest.raises(ValueError, match=r"1..=64 octaves, got 65"):
        inoise.Fbm(P, 65)
    with pytest.raises(ValueError, match=r"1..=64 octaves, got -3"):
        inoise.Fbm(P, -3)
    with pytest.raises(ValueError, match="lacunarity must be finite and positive, got 0"):
        inoise.Fbm(P, 4, 0.0)
    with pytest.raises(ValueError, match="lacunarity must be finite and positive, got NaN"):
        inoise.Fbm(P, 4, float("nan"))
    with pytest.raises(ValueError, match="gain must be finite, got inf"):
        inoise.Fbm(P, 4, 2.0, float("inf"))
    with pytest.raises(TypeError, match="octaves must be an int"):
        inoise.Fbm(P, 4.0)
    with pytest.raises(TypeError, match="Perlin"):
        inoise.Fbm("improved", 4)


def test_permutation_errors():
    with pytest.raises(ValueError, match="needs 256 entries, got 3"):
        inoise.Perlin.from_permutation([1, 2, 3])
    table = list(range(256))
    table[7] = 8
    with pytest.raises(ValueError, match="value 8 occurs more than once"):
        inoise.Perlin.from_permutation(table)
    with pytest.raises(ValueError, match="0..=255; found 300"):
        inoise.Perlin.from_permutation([300] + list(range(255)))
    with pytest.raises(TypeError, match="float64"):
        inoise.Perlin.from_permutation(np.arange(256.0))
    identity = inoise.Perlin.from_permutation(np.arange(256))
    assert np.array_equal(identity.permutation, np.arange(256))
    assert inoise.Perlin.from_permutation(P.permutation) == P


def test_seed_errors():
    with pytest.raises(ValueError, match=r"0..=2\*\*64-1; found -1"):
        inoise.Perlin.seeded(-1)
    with pytest.raises(ValueError, match="found 18446744073709551616"):
        inoise.Perlin.seeded(2**64)
    assert inoise.Perlin.seeded(2**64 - 1) != inoise.Perlin.seeded(0)


def test_footprint_errors():
    quad = np.array([[0.0, 0.0], [1.0, 0.2], [1.1, 1.0], [0.1, 0.9]])
    with pytest.raises(ValueError, match="1 to 64 probes, not 0"):
        P.inoise_footprint(quad, max_probes=0)
    with pytest.raises(ValueError, match="1 to 64 probes, not 65"):
        P.inoise_footprint(np.stack([quad, quad]), max_probes=[16, 65])
    with pytest.raises(TypeError, match="max_probes"):
        P.inoise_footprint(quad, max_probes=4.5)
    with pytest.raises(ValueError, match=r"\(\.\.\., 4, 2\) or \(\.\.\., 4, 3\).*found shape \(3, 2\)"):
        P.inoise_footprint(quad[:3])
    with pytest.raises(ValueError, match="2D only.*found D = 3"):
        P.inoise_footprint_deriv(np.zeros((4, 3)))
    with pytest.raises(TypeError, match="1 or 3 arrays, got 2"):
        P.inoise_footprint(quad, quad)
    with pytest.raises(ValueError, match=r"max_probes must broadcast.*\(2,\).*\(3,\)"):
        P.inoise_footprint(np.stack([quad, quad]), max_probes=[4, 4, 4])


def test_grid_errors():
    with pytest.raises(ValueError, match="grid step on axis 1 is zero"):
        P.noise_grid((0, 0), (0.5, 0.0), (4, 4))
    with pytest.raises(ValueError, match="grid step on axis 0 is not finite"):
        P.inoise_grid((0, 0), (np.nan, 1.0), (4, 4))
    with pytest.raises(ValueError, match=r"2D or 3D.*found \(4,\)"):
        P.noise_grid(0, 1, (4,))
    with pytest.raises(ValueError, match=r"2D or 3D.*found \(2, 2, 2, 2\)"):
        P.noise_grid(0, 1, (2, 2, 2, 2))
    with pytest.raises(ValueError, match="must not be negative"):
        P.noise_grid(0, 1, (2, -2))
    with pytest.raises(ValueError, match=r"origin must be a number or 2 numbers \(x, y\).*found shape \(3,\)"):
        P.noise_grid((0, 0, 0), 1, (2, 2))
    with pytest.raises(TypeError, match="dtype must be float32 or float64; found int32"):
        P.noise_grid(0, 1, (2, 2), dtype=np.int32)
    # float32 steps that round to zero are zero steps.
    with pytest.raises(ValueError, match="grid step on axis 0 is zero"):
        P.noise_grid(0, (1e-50, 1.0), (2, 2), dtype=np.float32)


def test_threads_errors():
    with pytest.raises(ValueError, match="threads must be 0.*found -1"):
        P.noise(np.zeros((2, 2)), threads=-1)
    with pytest.raises(TypeError, match="threads must be an int"):
        P.noise(np.zeros((2, 2)), threads=2.0)


def test_the_compiled_module_checks_its_arguments_and_writes_nothing_on_error():
    # What inoise/__init__.py guarantees, checked again by the compiled module: misuse raises,
    # and leaves the outputs as they were.
    f = P._field
    pts = np.zeros((10, 3))
    out = np.full(9, 7.0)
    with pytest.raises(ValueError, match="`values` has 9 elements, expected 10"):
        _inoise.points(f, pts, out, None, 1)
    assert (out == 7.0).all()
    out = np.full(10, 7.0)
    grads = np.full((9, 3), 7.0)
    with pytest.raises(ValueError, match="`grads` has 27 elements, expected 30"):
        _inoise.points(f, pts, out, grads, 1)
    assert (out == 7.0).all() and (grads == 7.0).all()
    with pytest.raises(ValueError, match="C-contiguous"):
        _inoise.points(f, np.zeros((10, 6))[:, ::2], out, None, 1)
    with pytest.raises(TypeError, match="f64"):
        _inoise.points(f, pts.astype(np.float32), out, None, 1)
    with pytest.raises(TypeError, match="float32 or float64"):
        _inoise.points(f, pts, out.astype(np.int64), None, 1)
    with pytest.raises(ValueError, match="coordinates per element, expected 1 to 4"):
        _inoise.points(f, np.zeros((10, 5)), out, None, 1)
    with pytest.raises(ValueError, match="one shape"):
        _inoise.boxes(f, pts, np.zeros((5, 3)), out, None, 1)
    read_only = np.full(10, 7.0)
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="values"):
        _inoise.points(f, pts, read_only, None, 1)
    # The output aliasing the input.
    with pytest.raises(ValueError):
        _inoise.points(f, out.reshape(10, 1), out, None, 1)
    # Bad max_probes in the middle: nothing written.
    quads = np.zeros((3, 4, 2))
    out3 = np.full(3, 7.0)
    with pytest.raises(ValueError, match="not 99 .*index 1"):
        _inoise.footprints(f, 2, quads, None, None, None, np.array([4, 99, 4]), out3, None, 1)
    assert (out3 == 7.0).all()
    grid_out = np.full((4, 4), 7.0)
    with pytest.raises(ValueError, match="grid step on axis 1 is zero"):
        _inoise.grid_fill(f, True, [0.0, 0.0], [1.0, 0.0], [0, 0], [4, 4], grid_out, None, 1)
    assert (grid_out == 7.0).all()
    with pytest.raises(ValueError, match="the grid has 16 elements but the output has 15"):
        _inoise.grid_fill(f, True, [0.0, 0.0], [1.0, 1.0], [0, 0], [4, 4], np.zeros(15), None, 1)


# ---- footprints


def test_the_derivative_form_is_its_corners():
    c = RNG.uniform(-10, 10, (50, 2))
    dx = RNG.uniform(-1, 1, (50, 2))
    dy = RNG.uniform(-1, 1, (50, 2))
    corners = inoise.footprint_corners(c, dx, dy)
    assert corners.shape == (50, 4, 2) and corners.dtype == np.float64
    # Footprint::from_derivatives: each corner is center + (sx * dpdx / 2 + sy * dpdy / 2).
    assert_same_bits(corners[:, 2], c + (0.5 * dx + 0.5 * dy), "corner (+, +)")
    assert_same_bits(corners[:, 0], c + (-0.5 * dx + -0.5 * dy), "corner (-, -)")
    for mp in (1, 6, 64):
        assert_same_bits(
            P.inoise_footprint(c, dx, dy, max_probes=mp), P.inoise_footprint(corners, max_probes=mp), f"{mp}"
        )
        v, g = F.ifbm_footprint_deriv(c, dx, dy, max_probes=mp)
        w, h = F.ifbm_footprint_deriv(corners, max_probes=mp)
        assert_same_bits(v, w, "deriv values")
        assert_same_bits(g, h, "deriv gradients")
    c3 = RNG.uniform(-10, 10, (20, 3))
    assert_same_bits(
        F.ifbm_footprint(c3, [0.4, 0.1, 0.0], [0.0, 0.3, 0.2]),
        F.ifbm_footprint(inoise.footprint_corners(c3, [0.4, 0.1, 0.0], [0.0, 0.3, 0.2])),
        "3D",
    )


def test_a_rectangle_footprint_is_its_box_mean():
    lo = RNG.uniform(-10, 10, (30, 2))
    hi = lo + RNG.uniform(0.1, 2, (30, 2))
    corners = np.stack(
        [lo, np.stack([hi[:, 0], lo[:, 1]], -1), hi, np.stack([lo[:, 0], hi[:, 1]], -1)], axis=1
    )
    assert_same_bits(F.ifbm_footprint(corners), F.ifbm(lo, hi), "rectangle footprint vs ifbm", inputs=[lo, hi])


def test_float32_footprints_are_the_float64_ones_rounded():
    corners = RNG.uniform(-10, 10, (200, 4, 2)).astype(np.float32)
    got = P.inoise_footprint(corners, max_probes=8)
    assert got.dtype == np.float32
    # Footprint<f32> widens its corners and rounds the f64 mean once.
    assert_same_bits(got, P.inoise_footprint(corners.astype(np.float64), max_probes=8).astype(np.float32), "f32")


def test_max_probes_broadcasts():
    corners = RNG.uniform(-10, 10, (3, 5, 4, 2))
    probes = np.array([1, 2, 4, 8, 64])
    got = F.ifbm_footprint(corners, max_probes=probes)
    for k, mp in enumerate(probes):
        assert_same_bits(got[:, k], F.ifbm_footprint(corners[:, k], max_probes=int(mp)), f"max_probes {mp}")


# ---- grids


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_grid_points_are_origin_plus_step_times_index(dtype):
    origin, step = (0.1, -3.7), (0.125, 0.3)
    got = P.noise_grid(origin, step, (7, 9), dtype=dtype)
    assert got.shape == (7, 9) and got.dtype == dtype and got.flags.c_contiguous
    o, s = np.array(origin, dtype), np.array(step, dtype)
    j, i = np.meshgrid(np.arange(7), np.arange(9), indexing="ij")
    x = o[0] + s[0] * i.astype(dtype)
    y = o[1] + s[1] * j.astype(dtype)
    pts = np.stack([x, y], -1)
    assert_same_bits(got, P.noise(pts), "noise_grid vs noise at the points", inputs=[pts])
    v, g = F.fbm_grid_deriv(origin, step, (7, 9), dtype=dtype)
    assert_same_bits(v, F.fbm(np.stack([x, y], -1)), "fbm_grid_deriv vs fbm")
    assert g.shape == (7, 9, 2)
    assert_same_bits(g, F.fbm_deriv(np.stack([x, y], -1))[1], "grid gradients vs fbm_deriv")


def test_texel_grids_are_texel_means():
    origin, step, shape = (0.3, 0.2, -1.0), (0.25, 0.5, 0.4), (3, 4, 5)
    got = P.inoise_grid(origin, step, shape)
    assert got.shape == shape
    k, j, i = np.meshgrid(*(np.arange(n) for n in shape), indexing="ij")
    idx = np.stack([i, j, k], -1).astype(np.float64)
    lo = np.array(origin) + np.array(step) * idx
    hi = np.array(origin) + np.array(step) * (idx + 1)
    assert np.abs(got - P.inoise(lo, hi)).max() < 1e-13
    # Texel centres: shift by step / 2 to point-sample them.
    centres = P.noise_grid(np.array(origin) + np.array(step) / 2, step, shape)
    assert np.allclose(centres, P.noise(np.array(origin) + np.array(step) * (idx + 0.5)), atol=1e-12)
    # The gradient grids are the pointwise _deriv functions' bits at each texel (the Rust grid
    # docs); their values agree with the value grids to rounding.
    m, g = F.ifbm_grid_deriv(origin[:2], step[:2], (6, 7))
    assert g.shape == (6, 7, 2)
    j, i = np.meshgrid(np.arange(6), np.arange(7), indexing="ij")
    idx = np.stack([i, j], -1).astype(np.float64)
    lo2, hi2 = np.array(origin[:2]) + np.array(step[:2]) * idx, np.array(origin[:2]) + np.array(step[:2]) * (idx + 1)
    v_ref, g_ref = F.ifbm_deriv(lo2, hi2)
    assert_same_bits(m, v_ref, "ifbm_grid_deriv values vs ifbm_deriv of the texels")
    assert_same_bits(g, g_ref, "ifbm_grid_deriv gradients vs ifbm_deriv of the texels")
    assert np.abs(m - F.ifbm_grid(origin[:2], step[:2], (6, 7))).max() < 1e-13


def test_a_tileable_texture_tiles():
    tile = inoise.Fbm(P.with_period((8, 8)), 8, 2.0, 0.5)
    assert tile.tiles
    row = tile.ifbm_grid((0.0, 0.0), 8 / 128, (1, 129))
    assert abs(row[0, 128] - row[0, 0]) < 1e-12


# ---- objects


def test_fields_compare_hash_and_pickle():
    fields = [
        P,
        inoise.Perlin.classic(),
        inoise.Perlin.seeded(7).with_period((5, 7, 3)),
        inoise.Perlin.from_permutation(np.arange(256)[::-1]),
    ]
    for f in fields:
        g = pickle.loads(pickle.dumps(f))
        assert g == f and hash(g) == hash(f) and repr(g) == repr(f)
        p = RNG.uniform(-9, 9, (20, 3))
        assert_same_bits(g.noise(p), f.noise(p), repr(f))
        fb = inoise.Fbm(f, 5, 1.9, -0.4)
        fb2 = pickle.loads(pickle.dumps(fb))
        assert fb2 == fb and (fb2.octaves, fb2.lacunarity, fb2.gain) == (5, 1.9, -0.4)
        assert_same_bits(fb2.ifbm(p, p + 0.3), fb.ifbm(p, p + 0.3), repr(fb))
        method = pickle.loads(pickle.dumps(fb.ifbm_grid))
        assert_same_bits(method((0, 0), 0.25, (3, 3)), fb.ifbm_grid((0, 0), 0.25, (3, 3)), "bound method")
    assert inoise.Perlin() == P and P != inoise.Perlin.classic()
    assert inoise.Perlin.classic().fade == "cubic" and P.fade == "quintic"
    assert F.bound(2) == pytest.approx(1.5 * sum(0.5**i for i in range(8)))


def test_the_docstring_examples_run():
    import doctest
    import importlib

    modules = [inoise]
    try:
        modules.append(importlib.import_module("inoise.dask"))  # its docstring builds a lazy array
    except ImportError:
        pass
    for module in modules:
        result = doctest.testmod(module)
        assert result.failed == 0 and result.attempted > 0, f"{module.__name__}: {result}"


def test_backend_is_one_of_the_names():
    assert inoise.backend() in {"avx512vbmi", "avx2", "neon", "simd128", "scalar"}


# ---- threads and the GIL


def _large_calls(threads):
    pts = RNG_LARGE.uniform(-100, 100, (100_003, 3))
    pts32 = pts.astype(np.float32)
    lo, hi = pts[:, :2], pts[:, :2] + RNG_LARGE.uniform(0, 1.5, (100_003, 2))
    corners = RNG_LARGE.uniform(-5, 5, (40_001, 4, 2))
    return {
        "noise": P.noise(pts, threads=threads),
        "noise f32": P.noise(pts32, threads=threads),
        "noise_deriv": P.noise_deriv(pts, threads=threads)[1],
        "inoise": P.inoise(lo, hi, threads=threads),
        "ifbm_deriv": F.ifbm_deriv(lo[:30_000], hi[:30_000], threads=threads)[1],
        "fbm 1D": F.fbm(pts[:, :1], threads=threads),
        "footprints": F.ifbm_footprint(corners, threads=threads),
        "footprint gradients": P.inoise_footprint_deriv(corners, threads=threads)[1],
        "texel grid (dyadic: split)": F.ifbm_grid((0.0, 0.0), 1 / 64, (300, 257), dtype=np.float32, threads=threads),
        "texel grid 3D": P.inoise_grid((0.5, 0.25, 0.0), 0.125, (40, 33, 31), threads=threads),
        "texel grid (step 0.1: split too)": F.ifbm_grid((0.3, 0.7), 0.1, (300, 257), threads=threads),
        "point grid": P.noise_grid((-3.0, 1.0), (0.375, 0.5), (400, 300), threads=threads),
    }


RNG_LARGE = np.random.default_rng(7)


def test_threads_give_the_single_thread_bits():
    global RNG_LARGE
    RNG_LARGE = np.random.default_rng(7)
    one = _large_calls(1)
    for threads in (2, 3, 0):
        RNG_LARGE = np.random.default_rng(7)
        many = _large_calls(threads)
        for what in one:
            assert_same_bits(many[what], one[what], f"{what}, threads={threads}")


POINTS_1M = np.random.default_rng(1).uniform(-50, 50, (1_000_000, 3))


@pytest.mark.parametrize(
    "call",
    [lambda: F.ifbm_grid((0.0, 0.0), 1 / 64, (1024, 1024)), lambda: F.fbm(POINTS_1M)],
    ids=["ifbm_grid", "fbm"],
)
def test_a_long_call_releases_the_gil(call):
    call()  # warm up: the backend's detection, the output's pages
    span = {}

    def work():
        span["start"] = time.perf_counter()
        call()
        span["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    length = span["end"] - span["start"]
    inside = [x for x in ticks if span["start"] <= x <= span["end"]]
    edges = [span["start"]] + inside + [span["end"]]
    gap = max(b - a for a, b in zip(edges, edges[1:]))
    assert length > 0.02, f"the call took {length:.4f} s: too short to tell"
    # Holding the GIL, the call would stop this thread for its whole length.
    assert gap < 0.5 * length, f"this thread stood still for {gap:.4f} s of a {length:.4f} s call"
    assert len(inside) > 100, f"{len(inside)} iterations of this thread during a {length:.4f} s call"


# ---- out=


def test_out_is_written_and_returned():
    pts = RNG.uniform(-5, 5, (4, 25, 3))
    out = np.empty((4, 25))
    assert P.noise(pts, out=out) is out
    assert_same_bits(out, P.noise(pts), "noise out=")
    lo = pts.astype(np.float32)
    out32 = np.empty((4, 25), np.float32)
    assert F.ifbm(lo, lo + np.float32(0.5), out=out32) is out32
    assert_same_bits(out32, F.ifbm(lo, lo + np.float32(0.5)), "ifbm out=")
    texture = np.empty((6, 7), np.float32)
    assert F.ifbm_grid((0, 0), 0.25, (6, 7), dtype=np.float32, out=texture) is texture
    assert_same_bits(texture, F.ifbm_grid((0, 0), 0.25, (6, 7), dtype=np.float32), "ifbm_grid out=")
    corners = RNG.uniform(-3, 3, (5, 4, 2))
    means = np.empty(5)
    assert P.inoise_footprint(corners, out=means) is means
    assert_same_bits(means, P.inoise_footprint(corners), "footprint out=")


def test_a_wrong_out_is_refused_and_left_alone():
    pts = RNG.uniform(-5, 5, (10, 2))
    out = np.full(10, 7.0, np.float32)
    with pytest.raises(TypeError, match="out has dtype float32; this call gives float64"):
        P.noise(pts, out=out)
    out = np.full(9, 7.0)
    with pytest.raises(ValueError, match=r"out has shape \(9,\); this call gives shape \(10,\)"):
        P.noise(pts, out=out)
    assert (out == 7.0).all()
    with pytest.raises(ValueError, match="C-contiguous"):
        P.noise(pts, out=np.full(20, 7.0)[::2])
    frozen = np.full(10, 7.0)
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        P.noise(pts, out=frozen)
    with pytest.raises(TypeError, match="out must be a numpy array; found list"):
        P.noise(pts, out=[0.0] * 10)
    with pytest.raises(ValueError, match=r"this call gives shape \(4, 4\)"):
        P.inoise_grid(0, 1, (4, 4), out=np.zeros((4, 5)))
    # An out that is the input itself: refused before anything is written.
    same = RNG.uniform(-5, 5, 10)
    keep = same.copy()
    with pytest.raises(ValueError, match="values"):
        P.noise(same.reshape(10, 1), out=same)
    assert_same_bits(same, keep, "aliased input")
