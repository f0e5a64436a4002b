//! Periodic fields (`Perlin::with_period`): periodicity to the bit, an independent point
//! reference written here from the definition (hash of `L mod period`), quadrature of that
//! reference for box means, whole periods, fBm across the seam, and the batches bit for bit.

use crate::common;

use common::{check_box, quad_mean_split, reference, reference_slope, show, uniform};
use inoise::simd::{Backend, Batch};
use inoise::{Fade, Fbm, PeriodError, Perlin};
use inoise_core::testing::tolerance;
use inoise_props::{batches_agree, fbm_batches_agree, slope_batches_agree, supported_backends};

/// The periods the issue names, and a few more.
const PERIODS: [u16; 11] = [1, 2, 3, 5, 7, 16, 64, 100, 200, 255, 256];

/// Fields to test: both fades, reference and seeded permutations, with `period` on every axis
/// and a mixed one.
fn fields(rng: &mut fastrand::Rng) -> Vec<Perlin> {
    let mut out = Vec::new();
    for &p in &PERIODS {
        let q = PERIODS[rng.usize(..PERIODS.len())];
        for base in [Perlin::improved(), Perlin::classic(), Perlin::seeded(rng.u64(..))] {
            out.push(base.with_period([p; 4]).unwrap());
            out.push(base.with_period([p, q, PERIODS[rng.usize(..PERIODS.len())], p]).unwrap());
        }
    }
    out
}

/// The noise from its definition (`inoise_props::reference::definition`), value only.
fn definition<const D: usize>(n: &Perlin, p: [f64; D]) -> f64 {
    common::definition(n, p).0
}

fn noise<const D: usize>(n: &Perlin, p: [f64; D]) -> f64 {
    common::noise(n, p)
}

fn inoise<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    common::inoise(n, lo, hi)
}

/// A coordinate on a 1/1024 grid, so that shifting it by whole periods is exact.
fn dyadic(rng: &mut fastrand::Rng, range: f64) -> f64 {
    (uniform(rng, -range, range) * 1024.0).round() / 1024.0
}

#[test]
fn the_definition_is_the_plain_field_at_period_256() {
    let mut rng = fastrand::Rng::with_seed(1);
    for n in [Perlin::improved(), Perlin::classic(), Perlin::seeded(9)] {
        for _ in 0..2000 {
            let p: [f64; 4] = core::array::from_fn(|_| uniform(&mut rng, -600.0, 600.0));
            let q = [p[0], p[1], p[2]];
            let (got, want) = (n.noise3(q), definition(&n, q));
            assert!(
                (got - want).abs() <= tolerance::POINT_F64,
                "noise3 at [{}]: {got:e} vs {want:e}",
                show(q)
            );
            let (got, want) = (n.noise4(p), definition(&n, p));
            assert!(
                (got - want).abs() <= tolerance::POINT_F64,
                "noise4 at [{}]: {got:e} vs {want:e}",
                show(p)
            );
        }
    }
}

#[test]
fn periodic_points_match_the_definition() {
    let mut rng = fastrand::Rng::with_seed(2);
    for n in fields(&mut rng) {
        for _ in 0..150 {
            let p: [f64; 4] = core::array::from_fn(|_| uniform(&mut rng, -700.0, 700.0));
            let what = format!("period {:?} fade {:?}", n.period(), n.fade());
            let err = |got: f64, want: f64| (got - want).abs();
            assert!(
                err(n.noise1(p[0]), definition(&n, [p[0]])) <= tolerance::POINT_F64,
                "noise1 {what} [{}]",
                show(p)
            );
            let p2 = [p[0], p[1]];
            assert!(
                err(n.noise2(p2), definition(&n, p2)) <= tolerance::POINT_F64,
                "noise2 {what} [{}]",
                show(p)
            );
            let p3 = [p[0], p[1], p[2]];
            assert!(
                err(n.noise3(p3), definition(&n, p3)) <= tolerance::POINT_F64,
                "noise3 {what} [{}]",
                show(p)
            );
            assert!(
                err(n.noise4(p), definition(&n, p)) <= tolerance::POINT_F64,
                "noise4 {what} [{}]",
                show(p)
            );
        }
    }
}

/// Shifts every coordinate by a random multiple (−3 to 3) of its axis's period.
fn shifted<const D: usize>(n: &Perlin, rng: &mut fastrand::Rng, p: [f64; D]) -> [f64; D] {
    let period = n.period();
    core::array::from_fn(|e| p[e] + f64::from(rng.i32(-3..=3)) * f64::from(period[e]))
}

fn periodic_to_the_bit<const D: usize>(n: &Perlin, rng: &mut fastrand::Rng) {
    let p: [f64; D] = core::array::from_fn(|_| dyadic(rng, 300.0));
    let q = shifted(n, rng, p);
    let (a, b) = (noise(n, p), noise(n, q));
    assert_eq!(a.to_bits(), b.to_bits(), "noise{D} {:?}: [{}] vs [{}]", n.period(), show(p), show(q));
    // Boxes from a quarter cell to thousands of cells per axis.
    let width = [0.25, 0.75, 1.5, 3.0, 40.0, 700.0, 5000.0][rng.usize(..7)];
    let hi: [f64; D] = core::array::from_fn(|e| p[e] + (rng.f64() * width * 1024.0).round() / 1024.0);
    let (lo2, hi2): ([f64; D], [f64; D]) = {
        let k: [f64; D] = core::array::from_fn(|e| f64::from(rng.i32(-3..=3)) * f64::from(n.period()[e]));
        (core::array::from_fn(|e| p[e] + k[e]), core::array::from_fn(|e| hi[e] + k[e]))
    };
    let (a, b) = (inoise(n, p, hi), inoise(n, lo2, hi2));
    assert_eq!(
        a.to_bits(),
        b.to_bits(),
        "inoise{D} {:?}: [{}]..[{}] vs [{}]..[{}]",
        n.period(),
        show(p),
        show(hi),
        show(lo2),
        show(hi2)
    );
}

#[test]
fn noise_and_means_repeat_to_the_bit() {
    let mut rng = fastrand::Rng::with_seed(3);
    for n in fields(&mut rng) {
        for _ in 0..20 {
            periodic_to_the_bit::<1>(&n, &mut rng);
            periodic_to_the_bit::<2>(&n, &mut rng);
            periodic_to_the_bit::<3>(&n, &mut rng);
            periodic_to_the_bit::<4>(&n, &mut rng);
        }
    }
}

#[test]
fn derivatives_repeat_to_the_bit_and_match_differences() {
    let mut rng = fastrand::Rng::with_seed(4);
    for n in fields(&mut rng) {
        let p = [dyadic(&mut rng, 200.0), dyadic(&mut rng, 200.0), dyadic(&mut rng, 200.0)];
        let q = shifted(&n, &mut rng, p);
        let (v, g) = n.noise3_deriv(p);
        assert_eq!((v, g), n.noise3_deriv(q), "{:?} [{}]", n.period(), show(p));
        assert_eq!(v, n.noise3(p));
        // Central differences of the definition, away from lattice lines (the cubic fade's
        // second derivative jumps there).
        let h = tolerance::FD_STEP;
        let tol = tolerance::point_fd(n.fade(), inoise::BOUND_3D);
        for (e, ge) in g.iter().enumerate() {
            let frac = p[e] - p[e].floor();
            if frac < 2.0 * h || frac > 1.0 - 2.0 * h {
                continue;
            }
            let (mut up, mut down) = (p, p);
            up[e] += h;
            down[e] -= h;
            let fd = (definition(&n, up) - definition(&n, down)) / (2.0 * h);
            assert!((ge - fd).abs() <= tol, "∂{e} {:?} at [{}]: {ge:e} vs {fd:e}", n.period(), show(p));
        }
        let hi = [p[0] + 2.5, p[1] + 0.25, p[2] + 300.0];
        let hq: [f64; 3] = core::array::from_fn(|e| hi[e] + (q[e] - p[e]));
        assert_eq!(n.inoise3_deriv(p, hi), n.inoise3_deriv(q, hq), "{:?} [{}]", n.period(), show(p));
    }
}

/// Cuts at every lattice line inside `[lo, hi]`, so each quadrature piece is a polynomial.
fn cuts(lo: f64, hi: f64) -> Vec<f64> {
    let mut c = vec![lo];
    let mut line = lo.floor() + 1.0;
    while line < hi {
        c.push(line);
        line += 1.0;
    }
    c.push(hi);
    c
}

fn quadrature<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    let c: [Vec<f64>; D] = core::array::from_fn(|e| cuts(lo[e], hi[e]));
    quad_mean_split(&c, |p| definition(n, p))
}

#[test]
fn periodic_box_means_match_quadrature() {
    let mut rng = fastrand::Rng::with_seed(5);
    let mut worst: f64 = 0.0;
    for &p in &[1u16, 2, 3, 5, 7, 16] {
        for base in [Perlin::improved(), Perlin::classic(), Perlin::seeded(rng.u64(..))] {
            let n = base.with_period([p, PERIODS[rng.usize(..6)], p, p]).unwrap();
            for _ in 0..6 {
                // Boxes up to 3 cells (12 in 1D) per axis, around the period's wrap.
                let at = |rng: &mut fastrand::Rng| {
                    f64::from(p) * f64::from(rng.i32(-2..=2)) + uniform(rng, -2.0, 1.0)
                };
                let lo: [f64; 4] = core::array::from_fn(|_| at(&mut rng));
                let w: [f64; 4] = core::array::from_fn(|_| uniform(&mut rng, 0.0, 3.0));
                let hi: [f64; 4] = core::array::from_fn(|e| lo[e] + w[e]);
                let hi1 = lo[0] + 4.0 * w[0];
                worst = worst.max(check_box(
                    "inoise1",
                    [lo[0]],
                    [hi1],
                    n.inoise1(lo[0], hi1),
                    quadrature(&n, [lo[0]], [hi1]),
                    tolerance::MEAN_F64,
                ));
                let (l2, h2) = ([lo[0], lo[1]], [hi[0], hi[1]]);
                worst = worst.max(check_box(
                    "inoise2",
                    l2,
                    h2,
                    n.inoise2(l2, h2),
                    quadrature(&n, l2, h2),
                    tolerance::MEAN_F64,
                ));
                let (l3, h3) = ([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]);
                worst = worst.max(check_box(
                    "inoise3",
                    l3,
                    h3,
                    n.inoise3(l3, h3),
                    quadrature(&n, l3, h3),
                    tolerance::MEAN_F64,
                ));
                let h4 = lo.map(|x| x + 1.25);
                worst = worst.max(check_box(
                    "inoise4",
                    lo,
                    h4,
                    n.inoise4(lo, h4),
                    quadrature(&n, lo, h4),
                    tolerance::MEAN_F64,
                ));
            }
        }
    }
    eprintln!("periodic box means vs quadrature: worst {worst:e}");
}

/// Each component of a box gradient `g` against quadrature of the definition's gradient,
/// within `MEAN_DERIV_F64`; the largest error.
fn slope_errors<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D], g: [f64; D]) -> f64 {
    let what = format!("∂ inoise{D}");
    (0..D)
        .map(|k| check_box(&what, lo, hi, g[k], reference_slope(n, lo, hi, k), tolerance::MEAN_DERIV_F64))
        .fold(0.0, f64::max)
}

/// Every period 1–256 (one axis, the others random), boxes of up to hundreds of cells along
/// the first axis: the mean and each gradient component against quadrature of the definition
/// (`reference`, `reference_slope`: cells placed at their residue, the point value and
/// gradient from the definition), the large-box paths included.
#[test]
fn every_period_matches_quadrature_of_the_definition() {
    let mut rng = fastrand::Rng::with_seed(11);
    let (mut worst, mut worst_slope): (f64, f64) = (0.0, 0.0);
    let bases = [Perlin::improved(), Perlin::classic(), Perlin::seeded(rng.u64(..))];
    for p in 1..=256u16 {
        let other = |rng: &mut fastrand::Rng| rng.u16(1..=256);
        let n = bases[usize::from(p) % 3]
            .with_fade([Fade::Quintic, Fade::Cubic][usize::from(p / 3) % 2])
            .with_period([p, other(&mut rng), other(&mut rng), 256])
            .unwrap();
        let long =
            [uniform(&mut rng, 0.0, 2.0), uniform(&mut rng, 3.0, 40.0), uniform(&mut rng, 100.0, 600.0)]
                [usize::from(p) % 3];
        let lo = [
            uniform(&mut rng, -1000.0, 1000.0),
            uniform(&mut rng, -1000.0, 1000.0),
            uniform(&mut rng, -50.0, 50.0),
        ];
        let hi = [lo[0] + long, lo[1] + uniform(&mut rng, 0.0, 2.5), lo[2] + uniform(&mut rng, 0.0, 1.5)];
        let (l1, h1) = ([lo[0]], [hi[0]]);
        let (l2, h2) = ([lo[0], lo[1]], [hi[0], hi[1]]);
        worst = worst.max(check_box(
            "inoise1",
            l1,
            h1,
            n.inoise1(lo[0], hi[0]),
            reference(&n, l1, h1),
            tolerance::MEAN_F64,
        ));
        worst = worst.max(check_box(
            "inoise2",
            l2,
            h2,
            n.inoise2(l2, h2),
            reference(&n, l2, h2),
            tolerance::MEAN_F64,
        ));
        worst_slope = worst_slope.max(slope_errors(&n, l1, h1, [n.inoise1_deriv(lo[0], hi[0]).1]));
        worst_slope = worst_slope.max(slope_errors(&n, l2, h2, n.inoise2_deriv(l2, h2).1));
        if long < 40.0 {
            let h3 = [lo[0] + long.min(3.0), hi[1], hi[2]];
            worst = worst.max(check_box(
                "inoise3",
                lo,
                h3,
                n.inoise3(lo, h3),
                reference(&n, lo, h3),
                tolerance::MEAN_F64,
            ));
            worst_slope = worst_slope.max(slope_errors(&n, lo, h3, n.inoise3_deriv(lo, h3).1));
        }
    }
    eprintln!(
        "every period vs quadrature of the definition: worst mean {worst:e}, worst gradient {worst_slope:e}"
    );
}

#[test]
fn whole_periods_average_out() {
    let mut rng = fastrand::Rng::with_seed(6);
    let mut worst: f64 = 0.0;
    for n in fields(&mut rng) {
        let period = n.period().map(f64::from);
        for _ in 0..4 {
            let lo: [f64; 4] = core::array::from_fn(|_| uniform(&mut rng, -1000.0, 1000.0));
            let k = f64::from(rng.u32(1..=40));
            // Whole periods on every axis: the mean is 0.
            let hi: [f64; 4] = core::array::from_fn(|e| lo[e] + k * period[e]);
            for m in [
                n.inoise1(lo[0], hi[0]),
                n.inoise2([lo[0], lo[1]], [hi[0], hi[1]]),
                n.inoise3([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]),
                n.inoise4(lo, hi),
            ] {
                assert!(
                    m.abs() <= tolerance::WHOLE_PERIOD,
                    "{:?}: [{}]..[{}]: {m:e}",
                    n.period(),
                    show(lo),
                    show(hi)
                );
                worst = worst.max(m.abs());
            }
            // One axis over whole periods: the same mean wherever it starts and however many
            // periods it covers (that axis is averaged out).
            let other = [lo[1] + uniform(&mut rng, 0.0, 3.0), lo[2] + uniform(&mut rng, 0.0, 3.0)];
            let one = n.inoise3([lo[0], lo[1], lo[2]], [lo[0] + period[0], other[0], other[1]]);
            let start = uniform(&mut rng, -5000.0, 5000.0);
            let many = n.inoise3([start, lo[1], lo[2]], [start + k * period[0], other[0], other[1]]);
            assert!(
                (one - many).abs() <= tolerance::WHOLE_PERIOD,
                "{:?}: {one:e} vs {many:e} (k = {k})",
                n.period()
            );
            // A huge box: k whole periods plus a rest is the width-weighted mix of the two.
            let rest = uniform(&mut rng, 0.0, period[0]);
            let big = n.inoise2([start, lo[1]], [start + k * period[0] + rest, other[0]]);
            let periods = n.inoise2([start, lo[1]], [start + period[0], other[0]]);
            let tail = n.inoise2([start, lo[1]], [start + rest, other[0]]);
            let mix = (k * period[0] * periods + rest * tail) / (k * period[0] + rest);
            assert!((big - mix).abs() <= tolerance::WHOLE_PERIOD, "{:?}: {big:e} vs {mix:e}", n.period());
        }
    }
    // Beyond what f64 can count: every residue weighs the same.
    let n = Perlin::improved().with_period([7, 7, 7, 7]).unwrap();
    let m: f64 = n.inoise2([-f64::MAX, -f64::MAX], [f64::MAX, f64::MAX]);
    assert!(m.abs() <= tolerance::WHOLE_PERIOD, "whole range: {m:e}");
    eprintln!("whole-period means: worst |mean| {worst:e}");
}

#[test]
fn period_256_is_the_plain_field_and_others_differ() {
    for base in [Perlin::improved(), Perlin::classic(), Perlin::seeded(77)] {
        assert_eq!(base.with_period([256; 4]), Ok(base));
        let seven = base.with_period([7; 4]).unwrap();
        assert_eq!(seven.period(), [7; 4]);
        assert_ne!(seven, base);
        let mut rng = fastrand::Rng::with_seed(8);
        let differs = (0..100).any(|_| {
            let p = [uniform(&mut rng, 0.0, 50.0), uniform(&mut rng, 0.0, 50.0)];
            // Beyond both values' errors: the exact values differ.
            (seven.noise2::<f64>(p) - base.noise2::<f64>(p)).abs() > 2.0 * tolerance::POINT_F64
        });
        assert!(differs, "a period-7 field should differ from the plain one");
        // Inside the first period, away from the wrap, the lattice points are the same ones.
        let p = [2.5, 3.25, 1.75];
        assert!((seven.noise3::<f64>(p) - base.noise3::<f64>(p)).abs() <= tolerance::POINT_F64);
    }
}

#[test]
fn bad_periods_are_errors() {
    let n = Perlin::improved();
    assert_eq!(n.with_period([0, 1, 1, 1]), Err(PeriodError { axis: 0, value: 0 }));
    assert_eq!(n.with_period([1, 1, 1, 257]), Err(PeriodError { axis: 3, value: 257 }));
    assert_eq!(n.with_period([5, 300, 0, 5]), Err(PeriodError { axis: 1, value: 300 }));
    let msg = n.with_period([5, 5, 0, 5]).unwrap_err().to_string();
    assert!(msg.contains("axis 2") && msg.contains("got 0"), "{msg}");
}

#[test]
fn nan_and_infinity_give_nan() {
    let n = Perlin::improved().with_period([5; 4]).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(n.noise2([bad, 0.5]).is_nan());
        assert!(n.inoise3([0.0, bad, 0.0], [1.0, 1.0, 1.0]).is_nan());
        let (v, g) = n.noise4_deriv([0.1, 0.2, bad, 0.4]);
        assert!(v.is_nan() && g.iter().all(|c| c.is_nan()));
    }
    // Huge finite coordinates are reduced exactly: 2^60 ≡ 2^60 mod 5 = 1 (2^4 ≡ 1).
    let big = 1_152_921_504_606_846_976.0_f64;
    assert_eq!(n.noise2([big + 0.0, 0.5]), n.noise2([1.0, 0.5]));
}

#[test]
fn fbm_tiles_with_a_whole_lacunarity() {
    let mut rng = fastrand::Rng::with_seed(9);
    for period in [1u16, 3, 16, 100] {
        let field = Perlin::seeded(rng.u64(..)).with_fade(Fade::Cubic).with_period([period; 4]).unwrap();
        let fbm = Fbm::new(field, 6, 2.0, 0.5).unwrap();
        assert!(fbm.tiles());
        assert!(!Fbm::new(field, 6, 2.5, 0.5).unwrap().tiles());
        let p = f64::from(period);
        for _ in 0..50 {
            let a = [dyadic(&mut rng, 50.0), dyadic(&mut rng, 50.0)];
            let b = [a[0] + p, a[1] - 2.0 * p];
            let (x, y): (f64, f64) = (fbm.fbm2(a), fbm.fbm2(b));
            assert!(
                (x - y).abs() <= tolerance::MEAN_F64,
                "fbm2 period {period} [{}]: {x:e} vs {y:e}",
                show(a)
            );
            let w = [0.125, 0.375];
            let (x, y): (f64, f64) =
                (fbm.ifbm2(a, [a[0] + w[0], a[1] + w[1]]), fbm.ifbm2(b, [b[0] + w[0], b[1] + w[1]]));
            assert!(
                (x - y).abs() <= tolerance::MEAN_F64,
                "ifbm2 period {period} [{}]: {x:e} vs {y:e}",
                show(a)
            );
        }
    }
}

/// The batch entry points send a field periodic on one of the call's axes to the scalar core
/// (`inoise-simd`'s `batch/entry.rs`: the block kernels evaluate the plain field), so here
/// every backend runs the same scalar path: this checks the routing and the staging (element
/// order, f32 conversion, fBm octaves), once, on the scalar backend. A field periodic only on
/// axes a call does not use takes the kernels, which `periods_of_unused_axes_leave_the_kernels`
/// checks on every backend.
#[test]
fn batches_give_the_scalar_bits_on_periodic_fields() {
    let mut rng = fastrand::Rng::with_seed(10);
    let len = 70; // more than a block, not a multiple of one
    let (lo, hi) = boxes(&mut rng, len);
    for n in fields(&mut rng).into_iter().step_by(5) {
        let fbm = Fbm::new(n, 4, 2.0, 0.5).unwrap();
        batches_agree(&n, Backend::Scalar, &lo, &hi).unwrap();
        slope_batches_agree(&n, &fbm, Backend::Scalar, &lo, &hi).unwrap();
        fbm_batches_agree(&fbm, Backend::Scalar, &lo, &hi).unwrap();
        // And on the process's active backend, through the free functions' `Batch`.
        let batch = Batch::new(&n);
        let pts: Vec<[f64; 2]> = lo.iter().map(|p| [p[0], p[1]]).collect();
        let mut out = vec![0.0; len];
        batch.noise2(&pts, &mut out).unwrap();
        for (o, p) in out.iter().zip(&pts) {
            assert_eq!(o.to_bits(), n.noise2(*p).to_bits());
        }
    }
}

/// Boxes from degenerate to hundreds of cells wide.
fn boxes(rng: &mut fastrand::Rng, len: usize) -> (Vec<[f64; 4]>, Vec<[f64; 4]>) {
    let lo: Vec<[f64; 4]> = (0..len).map(|_| core::array::from_fn(|_| uniform(rng, -300.0, 300.0))).collect();
    let hi: Vec<[f64; 4]> = lo
        .iter()
        .enumerate()
        .map(|(i, p)| p.map(|x| x + [0.0, 0.3, 1.7, 25.0, 600.0][i % 5] * rng.f64()))
        .collect();
    (lo, hi)
}

/// A field periodic in `w` alone is the plain field in 1D–3D: its `noise3` is the plain
/// field's bit for bit, and its 1D–3D batches run the kernels on every backend (with the
/// scalar core's bits, which `batches_agree` checks in every dimension).
#[test]
fn periods_of_unused_axes_leave_the_kernels() {
    let mut rng = fastrand::Rng::with_seed(12);
    let (lo, hi) = boxes(&mut rng, 70);
    for base in [Perlin::improved(), Perlin::seeded(rng.u64(..))] {
        let n = base.with_period([256, 256, 256, 7]).unwrap();
        for (a, b) in lo.iter().zip(&hi) {
            let (l, h) = ([a[0], a[1], a[2]], [b[0], b[1], b[2]]);
            assert_eq!(n.noise3(l).to_bits(), base.noise3(l).to_bits(), "noise3 at [{}]", show(l));
            let (m, plain): (f64, f64) = (n.inoise3(l, h), base.inoise3(l, h));
            assert_eq!(m.to_bits(), plain.to_bits(), "inoise3 on [{}]..[{}]", show(l), show(h));
        }
        for backend in supported_backends() {
            batches_agree(&n, backend, &lo, &hi).unwrap();
        }
    }
}
