//! Second moments of the noise and of its slopes over boxes (`inoise*_second_moment`,
//! `inoise*_slope_moments`) against 7-point Gauss–Legendre quadrature of the point noise, which
//! integrates `n²` and the products of slopes exactly per cell (docs/MATH.md §10).

use inoise::Perlin;
use inoise_props::reference::{definition, quad_mean7, reference_moments, show};

/// The contract's bound for a box mean, and so for these means of products.
const TOL: f64 = 1e-12;

/// A seeded uniform generator on `[0, 1)`.
fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The crate's second moment and slope moments of dimension `D` (slopes only for 2D and 3D;
/// zeros otherwise).
fn moments<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, Option<[[f64; D]; D]>) {
    let mut s = [[0.0; D]; D];
    let fill = |s: &mut [[f64; D]; D], m: &[&[f64]]| {
        for (row, src) in s.iter_mut().zip(m) {
            row.copy_from_slice(src);
        }
    };
    match D {
        1 => (n.inoise1_second_moment(lo[0], hi[0]), None),
        2 => {
            let m: [[f64; 2]; 2] = n.inoise2_slope_moments([lo[0], lo[1]], [hi[0], hi[1]]);
            fill(&mut s, &[&m[0], &m[1]]);
            (n.inoise2_second_moment([lo[0], lo[1]], [hi[0], hi[1]]), Some(s))
        }
        3 => {
            let (l, h) = ([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]);
            let m: [[f64; 3]; 3] = n.inoise3_slope_moments(l, h);
            fill(&mut s, &[&m[0], &m[1], &m[2]]);
            (n.inoise3_second_moment(l, h), Some(s))
        }
        _ => (n.inoise4_second_moment([lo[0], lo[1], lo[2], lo[3]], [hi[0], hi[1], hi[2], hi[3]]), None),
    }
}

/// Random boxes of up to `max_cells` cells per axis (some zero-width or reversed axes) near
/// `offset`, against the quadrature reference on `n`.
fn against_quadrature<const D: usize>(
    n: &Perlin,
    cases: usize,
    max_cells: f64,
    offset: f64,
    seed: u64,
) -> f64 {
    let mut r = uniform(seed);
    let mut worst: f64 = 0.0;
    for case in 0..cases {
        let mut lo = [0.0; D];
        let mut hi = [0.0; D];
        for e in 0..D {
            lo[e] = offset + 40.0 * r() - 20.0;
            let width = match case % 7 {
                0 if e == 0 => 0.0,
                1 => 1e-9 * r(),
                _ => max_cells * r(),
            };
            hi[e] = lo[e] + width;
            if case % 5 == 2 && e == D - 1 {
                (lo[e], hi[e]) = (hi[e], lo[e]);
            }
        }
        let (second, slopes) = moments::<D>(n, lo, hi);
        let (want, want_slopes) = reference_moments::<D>(n, lo, hi);
        let err = (second - want).abs();
        worst = worst.max(err);
        assert!(
            err <= TOL,
            "{D}D second moment {second:e} vs quadrature {want:e} (error {err:e})\n lo = [{}]\n hi = [{}]",
            show(lo),
            show(hi)
        );
        if let Some(s) = slopes {
            for a in 0..D {
                for b in 0..D {
                    let err = (s[a][b] - want_slopes[a][b]).abs();
                    worst = worst.max(err);
                    assert!(
                        err <= TOL,
                        "{D}D slope moment [{a}][{b}] {:e} vs quadrature {:e} (error {err:e})\n lo = [{}]\n hi = [{}]",
                        s[a][b],
                        want_slopes[a][b],
                        show(lo),
                        show(hi)
                    );
                }
            }
        }
    }
    worst
}

#[test]
fn second_moments_match_quadrature_over_boxes_of_up_to_three_cells() {
    let fields = [Perlin::improved(), Perlin::classic(), Perlin::seeded(11)];
    let mut worst = [0.0f64; 4];
    for (i, n) in fields.iter().enumerate() {
        let seed = 100 + i as u64;
        worst[0] = worst[0].max(against_quadrature::<1>(n, 200, 3.0, 0.0, seed));
        worst[1] = worst[1].max(against_quadrature::<2>(n, 120, 3.0, 0.0, seed));
        worst[2] = worst[2].max(against_quadrature::<3>(n, 30, 3.0, 0.0, seed));
        worst[3] = worst[3].max(against_quadrature::<4>(n, 3, 1.5, 0.0, seed));
    }
    eprintln!("worst |moment − quadrature|, 1D–4D: {worst:?}");
}

#[test]
fn second_moments_match_quadrature_far_from_the_origin() {
    let n = Perlin::improved();
    // Near 1e10 the coordinates keep about 1e-6 of a cell, and the quadrature places its
    // nodes by cell residue, so both see the same field.
    against_quadrature::<2>(&n, 40, 2.0, 1e10, 7);
    against_quadrature::<3>(&n, 10, 2.0, -3e9, 8);
}

#[test]
fn periodic_fields_match_quadrature_over_hundreds_of_cells() {
    // Quadrature of the definition over every cell: hundreds along one axis, a few along the
    // others (the reference's cost is the number of cells).
    let mut r = uniform(5);
    for (k, period) in [[3u16, 5, 7, 256], [7, 2, 4, 256], [1, 6, 3, 256]].into_iter().enumerate() {
        let n = Perlin::seeded(k as u64).with_period(period).unwrap();
        for _ in 0..3 {
            let x0 = 50.0 * r() - 25.0;
            let lo = [x0, 10.0 * r()];
            let hi = [x0 + 200.0 + 150.0 * r(), lo[1] + 4.0 * r()];
            let got = n.inoise2_second_moment(lo, hi);
            let want = quad_mean7(lo, hi, n.period(), |p| definition(&n, p).0.powi(2));
            assert!(
                (got - want).abs() <= TOL,
                "period {period:?}: {got:e} vs {want:e}\n lo = [{}]\n hi = [{}]",
                show(lo),
                show(hi)
            );
            let lo1 = [x0];
            let hi1 = [x0 + 300.0 + 500.0 * r()];
            let got = n.inoise1_second_moment(lo1[0], hi1[0]);
            let want = quad_mean7(lo1, hi1, n.period(), |p| definition(&n, p).0.powi(2));
            assert!((got - want).abs() <= TOL, "1D period {}: {got:e} vs {want:e}", period[0]);
        }
    }
}

#[test]
fn point_boxes_are_the_squares_of_the_point_values() {
    let n = Perlin::improved();
    let mut r = uniform(3);
    for _ in 0..200 {
        let p = [20.0 * r() - 10.0, 20.0 * r() - 10.0, 20.0 * r() - 10.0];
        let (v, g) = n.noise3_deriv(p);
        let second: f64 = n.inoise3_second_moment(p, p);
        assert!((second - v * v).abs() <= 1e-15, "{} : {second:e} vs {:e}", show(p), v * v);
        let s: [[f64; 3]; 3] = n.inoise3_slope_moments(p, p);
        for a in 0..3 {
            for b in 0..3 {
                assert!((s[a][b] - g[a] * g[b]).abs() <= 1e-13, "{} [{a}][{b}]", show(p));
            }
        }
    }
}

#[test]
fn whole_periods_give_the_stationary_second_moment() {
    // Any box of whole periods has the period's mean, whatever its position and number of
    // periods: the mean over one period, by quadrature of every cell.
    let n = Perlin::improved().with_period([4, 4, 4, 256]).unwrap();
    let stationary = quad_mean7([0.0; 3], [4.0; 3], n.period(), |p| definition(&n, p).0.powi(2));
    for (lo, hi) in
        [([0.0; 3], [4.0; 3]), ([-8.0, 12.0, 4.0], [4.0, 20.0, 400.0]), ([1e9; 3], [1e9 + 4000.0; 3])]
    {
        let got = n.inoise3_second_moment(lo, hi);
        assert!((got - stationary).abs() <= TOL, "{lo:?}..{hi:?}: {got:e} vs {stationary:e}");
    }
    // The plain 2D field: its whole period, and any whole number of them.
    let n = Perlin::improved();
    let stationary = quad_mean7([0.0; 2], [256.0; 2], n.period(), |p| n.noise2(p).powi(2));
    for (lo, hi) in
        [([0.0; 2], [256.0; 2]), ([-512.0, 256.0], [512.0, 768.0]), ([-1e300, -1e300], [1e300, 1e300])]
    {
        let got = n.inoise2_second_moment(lo, hi);
        assert!((got - stationary).abs() <= TOL, "{lo:?}..{hi:?}: {got:e} vs {stationary:e}");
    }
}

#[test]
fn conventions_reversed_degenerate_non_finite_and_f32() {
    let n = Perlin::improved();
    let (lo, hi) = ([0.3, -1.2, 2.5], [1.9, 0.4, 2.6]);
    let m: f64 = n.inoise3_second_moment(lo, hi);
    assert_eq!(m, n.inoise3_second_moment([lo[0], hi[1], lo[2]], [hi[0], lo[1], hi[2]]));
    assert!(m >= n.inoise3(lo, hi).powi(2));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(n.inoise2_second_moment([0.0, bad], [1.0, 1.0]).is_nan());
        assert!(
            n.inoise3_slope_moments([0.0, 0.0, 0.0], [1.0, bad, 1.0])
                .iter()
                .flatten()
                .all(|v: &f64| v.is_nan())
        );
    }
    // f32 is the f64 result rounded once.
    let m32: f32 = n.inoise2_second_moment([0.25f32, 0.5], [1.75, 2.0]);
    let m64: f64 = n.inoise2_second_moment([0.25, 0.5], [1.75, 2.0]);
    assert_eq!(m32, m64 as f32);
    // Bounded by the square of the value bound, at any size and position.
    for (lo, hi) in [([-1e300; 2], [1e300; 2]), ([1e15, -3.0], [1e15 + 1e5, 1e7])] {
        let v: f64 = n.inoise2_second_moment(lo, hi);
        assert!(
            v.is_finite() && (0.0..=inoise::BOUND_2D * inoise::BOUND_2D).contains(&v),
            "{lo:?}..{hi:?}: {v}"
        );
    }
}
