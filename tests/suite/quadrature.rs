//! Differential test: `inoise` against an independent reference, 4-point Gauss–Legendre
//! quadrature of point `noise` per cell and axis (exact for the per-cell polynomials up to
//! rounding, ≈ 1e-13 here), on every kind of box the contract names.

use crate::common;

use common::{check_box, inoise, inoise_f32, reference, show32, uniform};
use inoise::{Fade, Perlin};

const TOL64: f64 = inoise_core::testing::tolerance::MEAN_F64;
const TOL32: f64 = inoise_core::testing::tolerance::MEAN_F32;

fn fields() -> [Perlin; 3] {
    [Perlin::improved(), Perlin::classic(), Perlin::seeded(2001).with_fade(Fade::Quintic)]
}

/// Random boxes spanning up to `cells` cells per axis near the origin.
fn random_boxes<const D: usize>(seed: u64, count: usize, cells: f64) -> Vec<([f64; D], [f64; D])> {
    let mut rng = fastrand::Rng::with_seed(seed);
    (0..count)
        .map(|_| {
            let mut lo = [0.0; D];
            let mut hi = [0.0; D];
            for e in 0..D {
                lo[e] = uniform(&mut rng, -20.0, 20.0);
                hi[e] = lo[e] + uniform(&mut rng, 0.0, cells);
            }
            (lo, hi)
        })
        .collect()
}

fn against_quadrature<const D: usize>(count: usize, cells: f64) -> f64 {
    let mut worst = 0.0f64;
    for (k, n) in fields().iter().enumerate() {
        for (lo, hi) in random_boxes::<D>(0xD1 + k as u64, count, cells) {
            let got = inoise(n, lo, hi);
            let want = reference(n, lo, hi);
            worst = worst.max(check_box(&format!("{D}D field {k}"), lo, hi, got, want, TOL64));
            // Reversed on every axis: the same box, so the same bits.
            assert_eq!(inoise(n, hi, lo).to_bits(), got.to_bits(), "reversed {D}D box");
        }
    }
    worst
}

#[test]
fn random_boxes_1d_to_4d() {
    let w = [
        against_quadrature::<1>(400, 3.0),
        against_quadrature::<2>(200, 3.0),
        against_quadrature::<3>(60, 3.0),
        against_quadrature::<4>(8, 2.5),
    ];
    eprintln!("worst |inoise − quadrature| 1D..4D: {w:?}");
}

#[test]
fn boxes_inside_one_cell() {
    // ≤ 0.6 cells per axis: the common pixel-footprint case.
    let w = [
        against_quadrature::<2>(300, 0.6),
        against_quadrature::<3>(200, 0.6),
        against_quadrature::<4>(40, 0.6),
    ];
    eprintln!("worst, small boxes 2D..4D: {w:?}");
}

#[test]
fn tiny_boxes() {
    for n in fields() {
        let mut rng = fastrand::Rng::with_seed(9);
        for _ in 0..200 {
            let lo = [
                uniform(&mut rng, -300.0, 300.0),
                uniform(&mut rng, -300.0, 300.0),
                uniform(&mut rng, -3.0, 3.0),
            ];
            let hi = lo.map(|x| x + 1e-9);
            check_box("tiny 3D", lo, hi, inoise(&n, lo, hi), reference(&n, lo, hi), TOL64);
        }
    }
}

#[test]
fn straddling_lattice_lines_by_one_ulp() {
    let n = Perlin::improved();
    for k in [-3.0f64, -1.0, 0.0, 1.0, 2.0, 17.0, 255.0, 256.0] {
        let (below, above) = (k.next_down(), k.next_up());
        for (lo, hi) in [(below, above), (below, k), (k, above), (below, k + 0.5), (k - 0.5, above)] {
            let lo3 = [lo, 0.3, k + 0.25];
            let hi3 = [hi, 0.7, k + 0.75];
            check_box("straddle", lo3, hi3, inoise(&n, lo3, hi3), reference(&n, lo3, hi3), TOL64);
            check_box("straddle 1D", [lo], [hi], inoise(&n, [lo], [hi]), reference(&n, [lo], [hi]), TOL64);
        }
    }
}

#[test]
fn degenerate_axes_give_point_values_along_them() {
    for n in fields() {
        for (lo, mut hi) in random_boxes::<3>(77, 60, 2.0) {
            // Axis 1 degenerate: the reference puts one node there (weight 1).
            hi[1] = lo[1];
            check_box("one degenerate axis", lo, hi, inoise(&n, lo, hi), reference(&n, lo, hi), TOL64);
            hi[0] = lo[0];
            check_box("two degenerate axes", lo, hi, inoise(&n, lo, hi), reference(&n, lo, hi), TOL64);
            hi = lo;
            assert_eq!(inoise(&n, lo, hi).to_bits(), n.noise3(lo).to_bits(), "all degenerate: noise(lo)");
        }
    }
}

#[test]
fn boxes_spanning_hundreds_of_cells() {
    // Interior folding: 300 and 700 cells on one axis (quadrature over every cell).
    let n = Perlin::improved();
    for (lo, hi) in
        [([0.3, -0.2], [300.9, 0.4]), ([-350.25, 1.5], [349.5, 2.0]), ([5.5, -1.0], [6.0, 699.75])]
    {
        check_box("long 2D", lo, hi, inoise(&n, lo, hi), reference(&n, lo, hi), TOL64);
    }
    let (lo, hi) = ([0.5, 0.1, 0.2], [260.5, 1.9, 0.3]);
    check_box("long 3D", lo, hi, inoise(&n, lo, hi), reference(&n, lo, hi), TOL64);
}

/// Far boxes and their hand-reduced equivalents near the origin. Each reduction shifts by a
/// multiple of 256, or replaces a whole number of periods by one period, which leaves the
/// exact mean unchanged.
fn far_cases() -> Vec<(f64, f64, f64, f64)> {
    let two53 = 2f64.powi(53);
    vec![
        // 1e15 = 2^15·5^15 ≡ 0 (mod 256); ulp there is 1/8, so these are exact.
        (1e15 + 0.125, 1e15 + 2.375, 0.125, 2.375),
        (-1e15 - 1.5, -1e15 + 0.25, -1.5, 0.25),
        // 2^53 ≡ 0; ulp 2.
        (two53 + 2.0, two53 + 10.0, 2.0, 10.0),
        (two53 + 2.0, two53 + 2.0, 2.0, 2.0),
        // 9.3e18 = 93·10^17 ≡ 0 (2^17 divides 10^17); width 3072 = 12 periods.
        (9.3e18, 9.3e18 + 3072.0, 0.0, 256.0),
        (-9.3e18, -9.3e18, 0.0, 0.0),
        // 1e308 ≡ 0 and its ulp 2^971 is a whole number of periods.
        (1e308, 1e308f64.next_up(), 0.0, 256.0),
        (1e308, 1e308, 0.0, 0.0),
        // The whole range: both ends ≡ 0, width a whole number of periods.
        (-f64::MAX, f64::MAX, 0.0, 256.0),
        (-f64::MAX, -f64::MAX, 0.0, 0.0),
    ]
}

#[test]
fn far_from_the_origin_and_the_whole_range() {
    for n in fields() {
        for (lo, hi, rlo, rhi) in far_cases() {
            // The far interval on one axis, ordinary ones on the others.
            let lo3 = [0.2, lo, -1.3];
            let hi3 = [0.9, hi, -0.4];
            let want = reference(&n, [0.2, rlo, -1.3], [0.9, rhi, -0.4]);
            check_box("far 3D", lo3, hi3, inoise(&n, lo3, hi3), want, TOL64);
            check_box("far 1D", [lo], [hi], inoise(&n, [lo], [hi]), reference(&n, [rlo], [rhi]), TOL64);
            let lo2 = [lo, lo];
            let hi2 = [hi, hi];
            check_box(
                "far 2D diagonal",
                lo2,
                hi2,
                inoise(&n, lo2, hi2),
                reference(&n, [rlo; 2], [rhi; 2]),
                TOL64,
            );
        }
        // Every axis the whole range: the mean over whole periods, which is 0.
        for got in [
            n.inoise3([-f64::MAX; 3], [f64::MAX; 3]),
            n.inoise4([-f64::MAX; 4], [f64::MAX; 4]),
            n.inoise2([f64::MAX; 2], [-f64::MAX; 2]),
        ] {
            assert!(got.abs() <= TOL64, "whole range: {got:e}");
        }
    }
}

#[test]
fn f32_boxes_within_1e_5() {
    let n = Perlin::improved();
    let mut rng = fastrand::Rng::with_seed(32);
    let mut worst = 0.0f64;
    for _ in 0..150 {
        let lo: [f32; 3] = core::array::from_fn(|_| uniform(&mut rng, -50.0, 50.0) as f32);
        let hi: [f32; 3] = core::array::from_fn(|e| lo[e] + uniform(&mut rng, 0.0, 2.5) as f32);
        let got = inoise_f32(&n, lo, hi);
        let want = reference(&n, lo.map(f64::from), hi.map(f64::from));
        let err = (got - want).abs();
        assert!(err <= TOL32, "f32: {err:e}\n lo = [{}]\n hi = [{}]", show32(lo), show32(hi));
        worst = worst.max(err);
    }
    // Far f32: 3e38 ≡ 0 (mod 256) with a whole-period ulp; the whole f32 range likewise.
    let far: f32 = 3e38;
    let got = inoise_f32(&n, [far, 0.25], [far.next_up(), 0.5]);
    let want = reference(&n, [0.0, 0.25], [256.0, 0.5]);
    assert!((got - want).abs() <= TOL32, "far f32: {got:e} vs {want:e}");
    let got = inoise_f32(&n, [-f32::MAX, 0.25], [f32::MAX, 0.5]);
    assert!((got - want).abs() <= TOL32, "whole f32 range: {got:e} vs {want:e}");
    eprintln!("worst f32 |inoise − quadrature|: {worst:e}");
}

/// `TabledPerlin` (heap tables, any permutation) against quadrature on seeded fields, from
/// boxes inside a cell to boxes of a few hundred cells (2D) and a few dozen (3D), and on the
/// far and whole-range boxes against their reduced equivalents.
#[test]
fn tabled_seeded_fields_against_quadrature() {
    for (k, n) in [Perlin::seeded(77), Perlin::seeded(1 << 40).with_fade(Fade::Cubic)].iter().enumerate() {
        let t = inoise::TabledPerlin::new(*n);
        for cells in [0.6, 3.0, 40.0] {
            for (lo, hi) in random_boxes::<2>(0x7AB + k as u64, 40, cells) {
                check_box("tabled 2D", lo, hi, t.inoise2(lo, hi), reference(n, lo, hi), TOL64);
            }
        }
        let (lo, hi) = ([-350.25, 1.5], [349.5, 2.0]);
        check_box("tabled long 2D", lo, hi, t.inoise2(lo, hi), reference(n, lo, hi), TOL64);
        // 3D: long first axis (the tabled path), inner axes with runs and without.
        for (lo, hi) in [([0.3, -1.2, 5.5], [30.9, 2.4, 6.1]), ([-12.25, 3.5, -2.0], [9.5, 4.0, 3.75])] {
            check_box("tabled 3D", lo, hi, t.inoise3(lo, hi), reference(n, lo, hi), TOL64);
        }
        for (lo, hi, rlo, rhi) in far_cases() {
            let want = reference(n, [rlo, 0.25], [rhi, 3.5]);
            check_box("tabled far 2D", [lo, 0.25], [hi, 3.5], t.inoise2([lo, 0.25], [hi, 3.5]), want, TOL64);
        }
    }
}
