//! Pixel footprints (`Footprint`, `inoise2_footprint` and the others) against an independent
//! reference: the screen-space mean `∫∫ n(Q(s, t)) ds dt` by tensor Gauss–Legendre quadrature
//! of point `noise` over a grid of sub-squares of `[0, 1]²`, and against `inoise`/`ifbm`
//! themselves for the footprints that are boxes.

use crate::common::{show, uniform};
use inoise::{Fbm, Footprint, Perlin};
use proptest::prelude::*;

/// 4-point Gauss–Legendre nodes and weights on `[0, 1]`.
const GAUSS: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// The bilinear map of four corners in the footprint's order.
fn bilinear<const D: usize>(c: &[[f64; D]; 4], s: f64, t: f64) -> [f64; D] {
    core::array::from_fn(|e| {
        (1.0 - s) * (1.0 - t) * c[0][e] + s * (1.0 - t) * c[1][e] + s * t * c[2][e] + (1.0 - s) * t * c[3][e]
    })
}

/// `∫∫ f(Q(s, t)) ds dt` over `[0, 1]²` with `m × m` sub-squares of 4 × 4 Gauss points each.
fn screen_mean<const D: usize>(c: &[[f64; D]; 4], m: usize, f: impl Fn([f64; D]) -> f64) -> f64 {
    let h = 1.0 / m as f64;
    let mut total = 0.0;
    for i in 0..m {
        for j in 0..m {
            for (u, wu) in GAUSS {
                for (v, wv) in GAUSS {
                    total += wu * wv * f(bilinear(c, (i as f64 + u) * h, (j as f64 + v) * h));
                }
            }
        }
    }
    total * h * h
}

/// The reference, with its own convergence checked: the quadrature at `m` and `2m` sub-squares
/// agree to well below the tolerances tested here.
fn reference<const D: usize>(c: &[[f64; D]; 4], m: usize, f: impl Fn([f64; D]) -> f64 + Copy) -> f64 {
    let (coarse, fine) = (screen_mean(c, m, f), screen_mean(c, 2 * m, f));
    assert!((coarse - fine).abs() < 2e-4, "quadrature not converged: {coarse} vs {fine} for {}", corners(c));
    fine
}

/// The corners in decimal and bits, for replaying a failure.
fn corners<const D: usize>(c: &[[f64; D]; 4]) -> String {
    c.iter().map(|p| format!("[{}]", show(*p))).collect::<Vec<_>>().join(", ")
}

/// A parallelogram with long edge `length` (cells) at `angle` to the x axis, its other edge
/// at `shear` to it and no longer, and its height across the long edge `length / anisotropy`:
/// `shear` is taken into the range where that edge is no longer than the first.
fn parallelogram(
    center: [f64; 2],
    length: f64,
    anisotropy: f64,
    angle: f64,
    shear: f64,
) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let steepest = (1.0 / anisotropy).asin();
    let shear = steepest + (std::f64::consts::PI - 2.0 * steepest) * (shear / std::f64::consts::PI);
    let b = [length * angle.cos(), length * angle.sin()];
    let side = length / anisotropy / shear.sin();
    let c = [side * (angle + shear).cos(), side * (angle + shear).sin()];
    (center, b, c)
}

#[test]
fn rectangles_are_one_probe_with_the_box_means_bits() {
    let n = Perlin::improved();
    let f = Fbm::new(Perlin::seeded(7), 6, 2.0, 0.5).unwrap();
    let mut rng = fastrand::Rng::with_seed(21);
    for _ in 0..500 {
        let lo = [uniform(&mut rng, -50.0, 50.0), uniform(&mut rng, -50.0, 50.0)];
        let hi = [lo[0] + uniform(&mut rng, -3.0, 3.0), lo[1] + uniform(&mut rng, -3.0, 3.0)];
        // Both orientations of the corner order.
        for c in [[lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]], [lo, [lo[0], hi[1]], hi, [hi[0], lo[1]]]] {
            let fp = Footprint::from_corners(c);
            assert_eq!(n.footprint_probes(&fp).len(), 1);
            assert_eq!(n.inoise2_footprint(&fp).to_bits(), n.inoise2(lo, hi).to_bits(), "{}", corners(&c));
            assert_eq!(f.ifbm2_footprint(&fp).to_bits(), f.ifbm2(lo, hi).to_bits(), "{}", corners(&c));
        }
        // In 3D, a rectangle in an axis plane, and the f32 path.
        let z = uniform(&mut rng, -9.0, 9.0);
        let c3 = [[lo[0], z, lo[1]], [hi[0], z, lo[1]], [hi[0], z, hi[1]], [lo[0], z, hi[1]]];
        let fp3 = Footprint::from_corners(c3);
        assert_eq!(n.inoise3_footprint(&fp3).to_bits(), n.inoise3(c3[0], c3[2]).to_bits());
        let c32 = [lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]].map(|p| p.map(|v| v as f32));
        let fp32 = Footprint::from_corners(c32);
        assert_eq!(n.inoise2_footprint(&fp32).to_bits(), n.inoise2(c32[0], c32[2]).to_bits());
    }
}

#[test]
fn a_point_footprint_is_the_point_value() {
    let n = Perlin::classic();
    for p in [[0.25f64, 0.75], [-3.5, 100.125], [1e9, -2.0]] {
        let fp = Footprint::from_corners([p; 4]);
        assert_eq!(n.inoise2_footprint(&fp).to_bits(), n.noise2(p).to_bits());
    }
}

#[test]
fn non_finite_corners_give_nan() {
    let n = Perlin::improved();
    let f = Fbm::new(n, 4, 2.0, 0.5).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..4 {
            for e in 0..2 {
                let mut c = [[0.0, 0.0], [1.0, 0.2], [1.3, 1.1], [0.1, 0.9]];
                c[k][e] = bad;
                let fp = Footprint::from_corners(c);
                assert!(n.inoise2_footprint(&fp).is_nan() && f.ifbm2_footprint(&fp).is_nan());
                let mut c3 = c.map(|p| [p[0], 0.5 * p[1], p[1]]);
                c3[k][2] = bad;
                assert!(n.inoise3_footprint(&Footprint::from_corners(c3)).is_nan());
            }
        }
    }
}

#[test]
fn derivatives_are_the_parallelogram_of_their_corners() {
    let n = Perlin::improved();
    let mut rng = fastrand::Rng::with_seed(5);
    for _ in 0..200 {
        let center = [uniform(&mut rng, -30.0, 30.0), uniform(&mut rng, -30.0, 30.0)];
        let dx = [uniform(&mut rng, -2.0, 2.0), uniform(&mut rng, -2.0, 2.0)];
        let dy = [uniform(&mut rng, -2.0, 2.0), uniform(&mut rng, -2.0, 2.0)];
        let fp = Footprint::from_derivatives(center, dx, dy);
        let again = Footprint::from_corners(fp.corners());
        assert_eq!(n.inoise2_footprint(&fp).to_bits(), n.inoise2_footprint(&again).to_bits());
        // The corners are the parallelogram's, to rounding.
        let c = fp.corners();
        for e in 0..2 {
            assert!((c[2][e] - (center[e] + 0.5 * dx[e] + 0.5 * dy[e])).abs() < 1e-12);
            assert!((c[1][e] - (center[e] + 0.5 * dx[e] - 0.5 * dy[e])).abs() < 1e-12);
        }
    }
}

/// Worst error of `inoise2_footprint` with at most `max_probes` over random parallelograms of
/// 1–4 cells, anisotropy up to 10, any rotation and shear, against quadrature.
fn parallelograms_2d(max_probes: usize, cases: usize, tol: f64) -> f64 {
    let n = Perlin::improved();
    let mut rng = fastrand::Rng::with_seed(max_probes as u64);
    let mut worst = 0.0f64;
    for _ in 0..cases {
        let center = [uniform(&mut rng, -100.0, 100.0), uniform(&mut rng, -100.0, 100.0)];
        let (length, anisotropy) = (uniform(&mut rng, 1.0, 4.0), uniform(&mut rng, 1.0, 10.0));
        let angle = uniform(&mut rng, 0.0, std::f64::consts::TAU);
        let shear = uniform(&mut rng, 0.0, std::f64::consts::PI);
        let (center, b, c) = parallelogram(center, length, anisotropy, angle, shear);
        let fp = Footprint::from_derivatives(center, b, c).with_max_probes(max_probes).unwrap();
        assert!(n.footprint_probes(&fp).len() <= max_probes);
        let got = n.inoise2_footprint(&fp);
        let want = reference(&fp.corners(), 24, |p| n.noise2(p));
        let err = (got - want).abs();
        assert!(
            err <= tol,
            "max_probes {max_probes}: |{got} - {want}| = {err:e} > {tol:e} for the corners {}",
            corners(&fp.corners())
        );
        worst = worst.max(err);
    }
    worst
}

#[test]
fn parallelograms_within_the_documented_error() {
    // docs/FOOTPRINTS.md: the default within 0.02 (the contract), and more probes closer
    // (the bounds there, from 300 cases of each setting).
    let w = [
        parallelograms_2d(16, 300, 0.02),
        parallelograms_2d(32, 100, 0.015),
        parallelograms_2d(64, 100, 0.005),
    ];
    eprintln!("worst |inoise2_footprint − quadrature|, 16, 32 and 64 probes: {w:?}");
}

/// Worst error of `inoise3_footprint` over planar patches of 1–4 cells tilted out of every
/// axis plane.
fn tilted_patches_3d(max_probes: usize, cases: usize, tol: f64) -> f64 {
    let n = Perlin::improved();
    let mut rng = fastrand::Rng::with_seed(3 + max_probes as u64);
    let mut worst = 0.0f64;
    for _ in 0..cases {
        let center = [
            uniform(&mut rng, -100.0, 100.0),
            uniform(&mut rng, -100.0, 100.0),
            uniform(&mut rng, -9.0, 9.0),
        ];
        let (length, anisotropy) = (uniform(&mut rng, 1.0, 4.0), uniform(&mut rng, 1.0, 10.0));
        let angle = uniform(&mut rng, 0.0, std::f64::consts::TAU);
        let shear = uniform(&mut rng, 0.0, std::f64::consts::PI);
        let tilt = uniform(&mut rng, 0.1, 3.0);
        let (_, b, c) = parallelogram([0.0; 2], length, anisotropy, angle, shear);
        let lift = |v: [f64; 2]| [v[0], v[1] * tilt.cos(), v[1] * tilt.sin()];
        let fp = Footprint::from_derivatives(center, lift(b), lift(c)).with_max_probes(max_probes).unwrap();
        let got = n.inoise3_footprint(&fp);
        let want = reference(&fp.corners(), 24, |p| n.noise3(p));
        let err = (got - want).abs();
        assert!(
            err <= tol,
            "3D max_probes {max_probes}: |{got} - {want}| = {err:e} > {tol:e} for {}",
            corners(&fp.corners())
        );
        worst = worst.max(err);
    }
    worst
}

#[test]
fn tilted_3d_patches_within_the_documented_error() {
    let w = [tilted_patches_3d(16, 100, 0.06), tilted_patches_3d(64, 40, 0.02)];
    eprintln!("worst |inoise3_footprint − quadrature|, 16 and 64 probes: {w:?}");
}

/// Perspective-like footprints: a parallelogram with each corner moved by up to `warp` of the
/// footprint's size, so the bilinear map's density varies across it.
#[test]
fn warped_quads_within_the_documented_error() {
    let n = Perlin::improved();
    let mut rng = fastrand::Rng::with_seed(77);
    let mut worst = 0.0f64;
    for _ in 0..150 {
        let center = [uniform(&mut rng, -100.0, 100.0), uniform(&mut rng, -100.0, 100.0)];
        let (length, anisotropy) = (uniform(&mut rng, 0.2, 4.0), uniform(&mut rng, 1.0, 10.0));
        let angle = uniform(&mut rng, 0.0, std::f64::consts::TAU);
        let (center, b, c) = parallelogram(center, length, anisotropy, angle, std::f64::consts::FRAC_PI_2);
        let mut q = Footprint::from_derivatives(center, b, c).corners();
        for p in &mut q {
            for v in p.iter_mut() {
                *v += uniform(&mut rng, -0.3, 0.3) * length / anisotropy;
            }
        }
        let fp = Footprint::from_corners(q);
        let got = n.inoise2_footprint(&fp);
        let want = reference(&q, 24, |p| n.noise2(p));
        let err = (got - want).abs();
        assert!(err <= 0.05, "warped quad: |{got} - {want}| = {err:e} for {}", corners(&q));
        worst = worst.max(err);
    }
    eprintln!("worst |inoise2_footprint − quadrature|, warped quads: {worst}");
}

/// fBm footprints of a few base cells down to a hundredth, where the finer octaves span many
/// of their cells: the octave-weighted probes against quadrature of `fbm2`.
#[test]
fn fbm_footprints_within_the_documented_error() {
    let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5).unwrap();
    let mut rng = fastrand::Rng::with_seed(99);
    let mut worst = 0.0f64;
    for _ in 0..40 {
        let center = [uniform(&mut rng, -100.0, 100.0), uniform(&mut rng, -100.0, 100.0)];
        let length = 10f64.powf(uniform(&mut rng, -2.0, 0.3));
        let anisotropy = uniform(&mut rng, 1.0, 10.0);
        let angle = uniform(&mut rng, 0.0, std::f64::consts::TAU);
        let shear = uniform(&mut rng, 0.0, std::f64::consts::PI);
        let (center, b, c) = parallelogram(center, length, anisotropy, angle, shear);
        let fp = Footprint::from_derivatives(center, b, c);
        let got = f.ifbm2_footprint(&fp);
        // 32 sub-squares: the finest octave has 32 times the base frequency.
        let want = reference(&fp.corners(), 48, |p| f.fbm2(p));
        let err = (got - want).abs();
        assert!(err <= 0.02, "fbm: |{got} - {want}| = {err:e} for {}", corners(&fp.corners()));
        worst = worst.max(err);
    }
    eprintln!("worst |ifbm2_footprint − quadrature|: {worst}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The probes' weights sum to 1, their number stays within the setting, and a footprint's
    /// mean is theirs; the mean respects the noise's bound.
    #[test]
    fn probes_partition_the_footprint(
        center in proptest::array::uniform2(-1e3f64..1e3),
        dx in proptest::array::uniform2(-5f64..5.0),
        dy in proptest::array::uniform2(-5f64..5.0),
        max in 1usize..=64,
    ) {
        let n = Perlin::improved();
        let fp = Footprint::from_derivatives(center, dx, dy).with_max_probes(max).unwrap();
        let probes = n.footprint_probes(&fp);
        prop_assert!(!probes.is_empty() && probes.len() <= max);
        let total: f64 = probes.as_slice().iter().map(|p| p.weight).sum();
        prop_assert!((total - 1.0).abs() < 1e-9, "weights sum to {total}");
        prop_assert!(probes.as_slice().iter().all(|p| p.weight > 0.0));
        let m = n.inoise2_footprint(&fp);
        prop_assert!(m.abs() <= inoise::BOUND_2D);
        prop_assert_eq!(m.to_bits(), probes.combine(|p| n.inoise2(p.lo, p.hi)).to_bits());
    }

    /// The same for trapezoids with their parallel edges along x, a pixel of a camera without
    /// roll, whose vertices coincide in pairs to rounding (the stretches a footprint leaves out,
    /// the others' weights scaled to the piece): built in f64 from f32-rounded corners, as a
    /// renderer in f32 gives them.
    #[test]
    fn trapezoid_probes_partition_the_footprint(
        x in -1e3f32..1e3,
        y in -1e3f32..1e3,
        near in 0.01f32..5.0,
        far in 0.01f32..5.0,
        height in 0.01f32..5.0,
        lean in -3f32..3.0,
        tilt in 0f32..5e-4,
        max in 1usize..=64,
    ) {
        let n = Perlin::improved();
        // `tilt` lifts one far corner by under 1/1024 of the height: a stretch left out.
        let corners =
            [[x, y], [x + near, y], [x + lean + far, y + height], [x + lean, y + height * (1.0 + tilt)]];
        let fp = Footprint::from_corners(corners).with_max_probes(max).unwrap();
        let probes = n.footprint_probes(&fp);
        prop_assert!(!probes.is_empty() && probes.len() <= max);
        let total: f64 = probes.as_slice().iter().map(|p| p.weight).sum();
        prop_assert!((total - 1.0).abs() < 1e-9, "weights sum to {total}");
        prop_assert!(probes.as_slice().iter().all(|p| p.weight > 0.0));
    }
}

/// The gradient of the footprint mean, for a shift of the whole footprint, is the mean of the
/// point gradient over it: `ifbm2_footprint_deriv` and `inoise2_footprint_deriv` against
/// quadrature of `noise2_deriv` / `fbm2_deriv`, and their values are the means' bits.
#[test]
fn footprint_gradients_against_quadrature() {
    let n = Perlin::improved();
    let f = Fbm::new(Perlin::seeded(4), 4, 2.0, 0.5).unwrap();
    let mut rng = fastrand::Rng::with_seed(123);
    let mut worst = [0.0f64; 2];
    for k in 0..24 {
        let center = [uniform(&mut rng, -50.0, 50.0), uniform(&mut rng, -50.0, 50.0)];
        let (length, anisotropy) = (uniform(&mut rng, 0.3, 3.0), uniform(&mut rng, 1.0, 6.0));
        let angle = uniform(&mut rng, 0.0, std::f64::consts::TAU);
        let shear = uniform(&mut rng, 0.0, std::f64::consts::PI);
        let (center, b, c) = parallelogram(center, length, anisotropy, angle, shear);
        let fp = Footprint::from_derivatives(center, b, c);
        let q = fp.corners();
        let (v, g) = n.inoise2_footprint_deriv(&fp);
        assert_eq!(v.to_bits(), n.inoise2_footprint(&fp).to_bits());
        let (fv, fg) = f.ifbm2_footprint_deriv(&fp);
        assert_eq!(fv.to_bits(), f.ifbm2_footprint(&fp).to_bits());
        for e in 0..2 {
            let want = reference(&q, 24, |p| n.noise2_deriv(p).1[e]);
            let err = (g[e] - want).abs();
            // docs/FOOTPRINTS.md's bounds for gradients (components up to SLOPE_2D = 6.6, and
            // about four times that for the fBm).
            assert!(err <= 0.1, "case {k} axis {e}: |{} - {want}| = {err:e} for {}", g[e], corners(&q));
            worst[0] = worst[0].max(err);
            let want = reference(&q, 48, |p| f.fbm2_deriv(p).1[e]);
            let err = (fg[e] - want).abs();
            assert!(err <= 0.2, "fbm case {k} axis {e}: |{} - {want}| = {err:e} for {}", fg[e], corners(&q));
            worst[1] = worst[1].max(err);
        }
    }
    eprintln!("worst gradient error, noise and fBm: {worst:?}");
}

#[test]
fn every_kind_of_footprint_stays_within_its_probes() {
    let n = Perlin::improved();
    let f = Fbm::new(n, 8, 2.0, 0.5).unwrap();
    let mut rng = fastrand::Rng::with_seed(8);
    for _ in 0..300 {
        let max = 1 + rng.usize(..64);
        let q: [[f64; 3]; 4] =
            core::array::from_fn(|_| core::array::from_fn(|_| uniform(&mut rng, -3.0, 3.0)));
        let flat = Footprint::from_corners(q.map(|p| [p[0], p[1]])).with_max_probes(max).unwrap();
        let solid = Footprint::from_corners(q).with_max_probes(max).unwrap();
        for probes in [n.footprint_probes(&flat).len(), f.footprint_probes(&flat).len()] {
            assert!((1..=max).contains(&probes), "{probes} probes of at most {max}");
        }
        for probes in [n.footprint_probes(&solid).len(), f.footprint_probes(&solid).len()] {
            assert!((1..=max).contains(&probes), "3D: {probes} probes of at most {max}");
        }
        let (m, m3) = (n.inoise2_footprint(&flat), n.inoise3_footprint(&solid));
        assert!(m.abs() <= inoise::BOUND_2D && m3.abs() <= inoise::BOUND_3D, "{m} {m3}");
        assert!(f.ifbm2_footprint(&flat).abs() <= f.bound::<2>());
    }
}

#[test]
fn degenerate_and_huge_footprints_stay_finite() {
    let n = Perlin::improved();
    let f = Fbm::new(n, 6, 2.0, 0.5).unwrap();
    // Collinear corners (zero area), a lattice point (whose noise is −0 or +0: the bits kept),
    // and extents up to f64::MAX, whose edges and area overflow.
    let big = f64::MAX;
    let cases: [[[f64; 2]; 4]; 6] = [
        [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [1.0, 1.0]],
        [[0.25, 0.5], [3.25, 0.5], [3.25, 0.5], [0.25, 0.5]],
        [[-1.0, 2.0]; 4],
        [[0.0, 0.0], [1e155, 1e155], [0.0, 2e155], [-1e155, 1e155]],
        [[-big, -big], [big, -big * 0.5], [big, big], [-big * 0.5, big]],
        [[-big, 0.0], [big, 0.0], [0.0, big], [0.0, -big]],
    ];
    for (k, q) in cases.iter().enumerate() {
        let fp = Footprint::from_corners(*q);
        let (m, fm) = (n.inoise2_footprint(&fp), f.ifbm2_footprint(&fp));
        assert!(m.is_finite() && m.abs() <= inoise::BOUND_2D, "inoise2_footprint {m} for {}", corners(q));
        assert!(!n.footprint_probes(&fp).is_empty());
        if k < 4 {
            assert!(fm.is_finite() && fm.abs() <= f.bound::<2>(), "ifbm2_footprint {fm} for {}", corners(q));
        } else {
            // Near f64::MAX the finer octaves' coordinates overflow, and `ifbm2` of the corners'
            // bounds, the one probe here, is NaN itself.
            let (lo, hi) = ([-big, -big], [big, big]);
            assert_eq!(fm.to_bits(), f.ifbm2(lo, hi).to_bits(), "ifbm2_footprint {fm} for {}", corners(q));
        }
    }
    for p in [[-1.0f64, 2.0], [3.0, -7.0], [0.0, 0.0]] {
        let fp = Footprint::from_corners([p; 4]);
        assert_eq!(n.inoise2_footprint(&fp).to_bits(), n.noise2(p).to_bits(), "lattice point {p:?}");
    }
}
