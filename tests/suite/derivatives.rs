//! Analytic derivatives against independent references: point gradients against central
//! differences of the value; box-mean gradients against the face identity (the difference of
//! the faces' means over the width, computed with `inoise` on degenerate faces), against
//! central differences of the lower-dimensional mean on zero-width axes, and against
//! Gauss–Legendre quadrature of the point gradient over the box (the mean of the gradient is
//! the gradient of the mean). Plus: the value is the plain function's bits, bounds, periodicity
//! and reversal to the bit, NaN propagation, no panics on any bits (proptest).

use crate::common;

use common::{inoise, inoise_deriv, noise, noise_deriv, reference_slope, show};
use inoise::{BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D, Fade, Perlin};
use inoise_core::testing::tolerance;
use proptest::prelude::*;

const BOUNDS: [f64; 4] = [BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D];

fn fields() -> [Perlin; 4] {
    [Perlin::improved(), Perlin::classic(), Perlin::seeded(17), Perlin::seeded(4).with_fade(Fade::Cubic)]
}

fn uniform(rng: &mut fastrand::Rng, a: f64, b: f64) -> f64 {
    a + (b - a) * rng.f64()
}

/// A coordinate whose cell fraction is in `[0.01, 0.99]`, so a stencil of `h ≤ 1e-3` around it
/// stays in one cell (the cubic fade is only C¹ across lattice lines).
fn inside(rng: &mut fastrand::Rng) -> f64 {
    uniform(rng, -300.0, 300.0).floor() + uniform(rng, 0.01, 0.99)
}

fn check_point_gradients<const D: usize>() {
    let mut rng = fastrand::Rng::with_seed(31 + D as u64);
    let h = tolerance::FD_STEP;
    for n in fields() {
        let bound = n.fade().slope_bound(BOUNDS[D - 1]);
        let tol = tolerance::point_fd(n.fade(), BOUNDS[D - 1]);
        for _ in 0..2000 {
            let p: [f64; D] = core::array::from_fn(|_| inside(&mut rng));
            let (v, g) = noise_deriv(&n, p);
            assert_eq!(v.to_bits(), noise(&n, p).to_bits(), "{D}D value at [{}]", show(p));
            for k in 0..D {
                let (mut a, mut b) = (p, p);
                a[k] -= h;
                b[k] += h;
                let fd = (noise(&n, b) - noise(&n, a)) / (b[k] - a[k]);
                assert!(
                    (g[k] - fd).abs() <= tol,
                    "{D}D ∂{k} at [{}] ({:?}): {:e} vs central difference {fd:e}",
                    show(p),
                    n.fade(),
                    g[k]
                );
                assert!(g[k].abs() <= bound, "{D}D ∂{k} = {:e} beyond {bound} at [{}]", g[k], show(p));
            }
        }
    }
}

#[test]
fn point_gradients_match_central_differences() {
    check_point_gradients::<1>();
    check_point_gradients::<2>();
    check_point_gradients::<3>();
    check_point_gradients::<4>();
}

/// `lo`, `hi` with axis `k` set to `x` on both ends: the face at `x`.
fn face<const D: usize>(lo: [f64; D], hi: [f64; D], k: usize, x: f64) -> ([f64; D], [f64; D]) {
    let (mut a, mut b) = (lo, hi);
    a[k] = x;
    b[k] = x;
    (a, b)
}

fn check_box_gradients<const D: usize>(widths: &[f64]) {
    let mut rng = fastrand::Rng::with_seed(77 + D as u64);
    for n in fields() {
        let bound = n.fade().slope_bound(BOUNDS[D - 1]);
        for &wmax in widths {
            for _ in 0..300 {
                let lo: [f64; D] = core::array::from_fn(|_| uniform(&mut rng, -200.0, 200.0));
                let hi: [f64; D] = core::array::from_fn(|e| lo[e] + uniform(&mut rng, 1e-3, wmax.max(2e-3)));
                let (m, g) = inoise_deriv(&n, lo, hi);
                assert_eq!(
                    m.to_bits(),
                    inoise(&n, lo, hi).to_bits(),
                    "{D}D value on [{}]..[{}]",
                    show(lo),
                    show(hi)
                );
                for k in 0..D {
                    let (fa, fb) = (face(lo, hi, k, lo[k]), face(lo, hi, k, hi[k]));
                    let w = hi[k] - lo[k];
                    let want = (inoise(&n, fb.0, fb.1) - inoise(&n, fa.0, fa.1)) / w;
                    let tol = tolerance::face_difference(w);
                    assert!(
                        (g[k] - want).abs() <= tol,
                        "{D}D ∂{k} on [{}]..[{}] ({:?}): {:e} vs faces {want:e}",
                        show(lo),
                        show(hi),
                        n.fade(),
                        g[k]
                    );
                    assert!(g[k].abs() <= bound, "{D}D ∂{k} = {:e} beyond {bound}", g[k]);
                }
                // Reversed corners: the same mean and the same gradient, bit for bit.
                let (m2, g2) = inoise_deriv(&n, hi, lo);
                assert_eq!(m2.to_bits(), m.to_bits());
                assert_eq!(g2.map(f64::to_bits), g.map(f64::to_bits));
            }
        }
    }
}

/// Within a few cells (the small-box kernel and the contraction of a few cells) and across
/// hundreds (the tables and the general sums).
#[test]
fn box_gradients_are_the_face_differences() {
    check_box_gradients::<1>(&[0.6, 2.5, 40.0, 700.0]);
    check_box_gradients::<2>(&[0.6, 2.5, 40.0, 700.0]);
    check_box_gradients::<3>(&[0.6, 2.5, 40.0]);
    check_box_gradients::<4>(&[0.6, 2.5]);
}

/// A zero-width axis: the derivative of the lower-dimensional mean along it, against central
/// differences of that mean (the axis's coordinate kept inside a cell).
fn check_flat_axes<const D: usize>() {
    let mut rng = fastrand::Rng::with_seed(5 + D as u64);
    let h = tolerance::MEAN_FD_STEP;
    for n in fields() {
        let tol = tolerance::mean_fd(n.fade(), BOUNDS[D - 1]);
        for _ in 0..400 {
            let lo: [f64; D] = core::array::from_fn(|_| inside(&mut rng));
            let mut hi: [f64; D] = core::array::from_fn(|e| lo[e] + uniform(&mut rng, 0.0, 1.5));
            let k = rng.usize(..D);
            hi[k] = lo[k];
            let (_, g) = inoise_deriv(&n, lo, hi);
            let (fa, fb) = (face(lo, hi, k, lo[k] - h), face(lo, hi, k, lo[k] + h));
            let fd = (inoise(&n, fb.0, fb.1) - inoise(&n, fa.0, fa.1)) / (2.0 * h);
            assert!(
                (g[k] - fd).abs() <= tol,
                "{D}D flat ∂{k} on [{}]..[{}]: {:e} vs central difference {fd:e}",
                show(lo),
                show(hi),
                g[k]
            );
        }
    }
}

#[test]
fn zero_width_axes_give_the_lower_dimensional_derivative() {
    check_flat_axes::<2>();
    check_flat_axes::<3>();
    check_flat_axes::<4>();
}

/// The mean of the point gradient over the box, by quadrature, is the box gradient.
fn check_quadrature<const D: usize>(cases: usize) {
    let mut rng = fastrand::Rng::with_seed(13 + D as u64);
    for n in fields() {
        for _ in 0..cases {
            let lo: [f64; D] = core::array::from_fn(|_| uniform(&mut rng, -100.0, 100.0));
            let hi: [f64; D] = core::array::from_fn(|e| lo[e] + uniform(&mut rng, 0.0, 3.0));
            let (_, g) = inoise_deriv(&n, lo, hi);
            for (k, gk) in g.iter().enumerate() {
                let want = reference_slope(&n, lo, hi, k);
                assert!(
                    (gk - want).abs() <= tolerance::MEAN_DERIV_F64,
                    "{D}D ∂{k} on [{}]..[{}] ({:?}): {gk:e} vs quadrature {want:e}",
                    show(lo),
                    show(hi),
                    n.fade()
                );
            }
        }
    }
}

#[test]
fn box_gradients_are_the_mean_of_the_point_gradient() {
    check_quadrature::<1>(400);
    check_quadrature::<2>(200);
    check_quadrature::<3>(60);
    check_quadrature::<4>(8);
}

/// Boxes `c ± ε` inside a cell, `c` on a 2⁻²⁰ grid and `ε` a power of two so the corners are
/// exact and the center is `c`: the mean is the point's first-order expansion to second order
/// (here the first-order term vanishes) and the box gradient the point gradient to second
/// order, both within the bounds derived in `tolerance::tiny_box*`.
#[test]
fn tiny_boxes_converge_to_the_point_to_second_order() {
    let mut rng = fastrand::Rng::with_seed(99);
    let b = BOUND_3D;
    for n in fields() {
        for _ in 0..500 {
            let c: [f64; 3] =
                core::array::from_fn(|_| (inside(&mut rng) * 1_048_576.0).round() / 1_048_576.0);
            let (v, want) = noise_deriv(&n, c);
            for k in [10, 14, 20, 26, 32] {
                let eps = 0.5f64.powi(k);
                let lo = c.map(|x| x - eps);
                let hi = c.map(|x| x + eps);
                let reach = 3.0 * eps;
                let (m, g) = inoise_deriv(&n, lo, hi);
                let tol = tolerance::tiny_box(n.fade(), b, reach);
                assert!(
                    (m - v).abs() <= tol,
                    "mean at [{}] ± 2^-{k}: {m:e} vs noise {v:e} (bound {tol:e})",
                    show(c)
                );
                let tol = tolerance::tiny_box_gradient(n.fade(), b, reach);
                for e in 0..3 {
                    assert!(
                        (g[e] - want[e]).abs() <= tol,
                        "∂{e} at [{}] ± 2^-{k}: {:e} vs {:e} (bound {tol:e})",
                        show(c),
                        g[e],
                        want[e]
                    );
                }
            }
        }
    }
}

#[test]
fn gradients_are_periodic_to_the_bit() {
    let mut rng = fastrand::Rng::with_seed(3);
    for n in fields() {
        for _ in 0..500 {
            // Multiples of 1/1024: adding 256·k is exact.
            let p: [f64; 3] = core::array::from_fn(|_| f64::from(rng.i32(-1 << 20..1 << 20)) / 1024.0);
            let w: [f64; 3] = core::array::from_fn(|_| f64::from(rng.u32(0..4096)) / 1024.0);
            let shift = 256.0 * f64::from(rng.i32(-1000..1000));
            let q = [p[0] + shift, p[1] - shift, p[2] + 2.0 * shift];
            let (_, a) = n.noise3_deriv(p);
            let (_, b) = n.noise3_deriv(q);
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "point [{}]", show(p));
            let hi = |x: [f64; 3]| core::array::from_fn::<f64, 3, _>(|e| x[e] + w[e]);
            let (_, a) = n.inoise3_deriv(p, hi(p));
            let (_, b) = n.inoise3_deriv(q, hi(q));
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "box [{}] + [{}]", show(p), show(w));
        }
    }
}

#[test]
fn non_finite_input_gives_nan_everywhere() {
    let n = Perlin::improved();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (v, g) = n.noise3_deriv([0.5, bad, 0.5]);
        assert!(v.is_nan() && g.iter().all(|c| c.is_nan()), "noise3_deriv with {bad}");
        let (v, g) = n.inoise2_deriv([0.5, 0.5], [bad, 0.7]);
        assert!(v.is_nan() && g.iter().all(|c| c.is_nan()), "inoise2_deriv with {bad}");
        let (v, d) = n.inoise1_deriv(bad, 0.5);
        assert!(v.is_nan() && d.is_nan(), "inoise1_deriv with {bad}");
        let (v, d) = n.noise1_deriv(bad);
        assert!(v.is_nan() && d.is_nan(), "noise1_deriv with {bad}");
    }
}

fn any_bits() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        any::<u64>().prop_map(f64::from_bits),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(-0.0),
        Just(f64::MAX),
        Just(-5e-324),
        (-1e3f64..1e3),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Any bits: no panic (overflow checks on in tests), the value is the plain function's,
    /// finite input gives a finite gradient within the bound, non-finite gives NaN.
    #[test]
    fn any_bits_keep_the_contract(
        lo in proptest::array::uniform4(any_bits()),
        hi in proptest::array::uniform4(any_bits()),
        seed in any::<u64>(),
    ) {
        let n = Perlin::seeded(seed);
        let finite = lo.iter().chain(&hi).all(|v| v.is_finite());
        let (m, g) = n.inoise4_deriv(lo, hi);
        let plain: f64 = n.inoise4(lo, hi);
        prop_assert!(m.to_bits() == plain.to_bits() || (m.is_nan() && plain.is_nan()));
        if finite {
            prop_assert!(g.iter().all(|c| c.is_finite() && c.abs() <= inoise::SLOPE_4D), "{g:?}");
        } else {
            prop_assert!(m.is_nan() && g.iter().all(|c| c.is_nan()));
        }
        let (l3, h3) = ([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]);
        let (m, g) = n.inoise3_deriv(l3, h3);
        let plain: f64 = n.inoise3(l3, h3);
        prop_assert!(m.to_bits() == plain.to_bits() || (m.is_nan() && plain.is_nan()));
        if l3.iter().chain(&h3).all(|v| v.is_finite()) {
            prop_assert!(g.iter().all(|c| c.is_finite() && c.abs() <= inoise::SLOPE_3D), "{g:?}");
        }
        let (v, g) = n.noise2_deriv([lo[0], lo[1]]);
        let plain: f64 = n.noise2([lo[0], lo[1]]);
        prop_assert!(v.to_bits() == plain.to_bits() || (v.is_nan() && plain.is_nan()));
        if lo[0].is_finite() && lo[1].is_finite() {
            prop_assert!(g.iter().all(|c| c.abs() <= inoise::SLOPE_2D));
        }
    }
}
