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

#[test]
fn slope_stats_are_the_mean_gradient_and_the_moments_less_its_square() {
    let mut r = uniform(21);
    for n in [Perlin::improved(), Perlin::seeded(3).with_period([5, 7]).unwrap()] {
        for _ in 0..100 {
            let lo = [20.0 * r() - 10.0, 20.0 * r() - 10.0];
            let hi = [lo[0] + 3.0 * r(), lo[1] + 3.0 * r()];
            let s = n.inoise2_slope_stats(lo, hi);
            let (_, g): (f64, [f64; 2]) = n.inoise2_deriv(lo, hi);
            let m: [[f64; 2]; 2] = n.inoise2_slope_moments(lo, hi);
            for a in 0..2 {
                assert!(
                    (s.mean[a] - g[a]).abs() <= TOL,
                    "mean[{a}] {:e} vs {:e}: {} .. {}",
                    s.mean[a],
                    g[a],
                    show(lo),
                    show(hi)
                );
                for b in 0..2 {
                    let want = m[a][b] - g[a] * g[b];
                    assert!(
                        (s.covariance[a][b] - want).abs() <= TOL,
                        "cov[{a}][{b}]: {} .. {}",
                        show(lo),
                        show(hi)
                    );
                }
            }
        }
    }
}

/// Quadrature nodes and weights on axis `e` of `[lo, hi]` for the fBm `f`: the axis split at
/// every octave's lattice lines (where `frequency · x + shift` is an integer), each piece in
/// `split` equal parts, 7-point Gauss–Legendre on each part; the weights sum to 1.
fn octave_nodes(f: &inoise::Fbm, lo: [f64; 2], hi: [f64; 2], e: usize, split: usize) -> Vec<(f64, f64)> {
    let mut cuts = vec![lo[e], hi[e]];
    for o in f.octaves() {
        let s = o.shift::<2>()[e];
        let (a, b) = (lo[e] * o.frequency + s, hi[e] * o.frequency + s);
        let mut k = a.floor() + 1.0;
        while k < b {
            cuts.push((k - s) / o.frequency);
            k += 1.0;
        }
    }
    cuts.sort_by(f64::total_cmp);
    let width = hi[e] - lo[e];
    let mut out = Vec::new();
    for w in cuts.windows(2) {
        let h = (w[1] - w[0]) / split as f64;
        for i in 0..split {
            let a = w[0] + h * i as f64;
            for (x, wt) in inoise_props::reference::GL7 {
                out.push((a + 0.5 * h * (1.0 + x), 0.5 * wt * h / width));
            }
        }
    }
    out
}

/// The fBm's gradient covariance over a box by quadrature of `fbm2_deriv`, each axis split at
/// every octave's lattice lines (where `frequency · x + shift` is an integer) and 7-point
/// Gauss–Legendre on each piece: every octave is a polynomial of degree ≤ 6 per axis there,
/// so the products integrate exactly. Also the mean gradient.
fn fbm_slope_reference(f: &inoise::Fbm, lo: [f64; 2], hi: [f64; 2]) -> ([f64; 2], [[f64; 2]; 2]) {
    let (nx, ny) = (octave_nodes(f, lo, hi, 0, 1), octave_nodes(f, lo, hi, 1, 1));
    let (mut mean, mut second) = ([0.0; 2], [[0.0; 2]; 2]);
    for &(x, wx) in &nx {
        for &(y, wy) in &ny {
            let g = f.fbm2_deriv([x, y]).1;
            for a in 0..2 {
                mean[a] += wx * wy * g[a];
                for b in 0..2 {
                    second[a][b] += wx * wy * g[a] * g[b];
                }
            }
        }
    }
    let mut cov = second;
    for a in 0..2 {
        for b in 0..2 {
            cov[a][b] -= mean[a] * mean[b];
        }
    }
    (mean, cov)
}

#[test]
fn fbm_slopes_over_footprints_against_quadrature() {
    // Rectangles (one probe each) of the sizes a pixel of Figure 1 spans, from well inside a
    // coarse cell to many fine ones, on the figure's fBm. With `far` beyond every octave the
    // mean is exact and the covariance exact but for the octaves' cross-covariances, which
    // are modelled; with the default threshold the far octaves are stationary too.
    let f = inoise::Fbm::new(Perlin::improved(), 8, 2.0, 0.5).unwrap();
    let exact = inoise::FbmFilter::new(f).with_far_cells(1e300).unwrap();
    let default = inoise::FbmFilter::new(f);
    let mut r = uniform(9);
    let (mut worst_exact, mut worst_default): (f64, f64) = (0.0, 0.0);
    for size in [0.003, 0.01, 0.03, 0.1, 0.3, 1.0] {
        for _ in 0..4 {
            let lo = [100.0 * r(), 100.0 * r()];
            let hi = [lo[0] + size * (0.5 + r()), lo[1] + size * (0.5 + r())];
            let fp = inoise::Footprint::from_corners([lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]]);
            let (mean, cov) = fbm_slope_reference(&f, lo, hi);
            let s = exact.slopes(&fp);
            let (_, g): (f64, [f64; 2]) = f.ifbm2_deriv(lo, hi);
            for a in 0..2 {
                assert!(
                    (s.mean[a] - g[a]).abs() <= 1e-10,
                    "mean[{a}] {:e} vs ifbm2_deriv {:e}",
                    s.mean[a],
                    g[a]
                );
                assert!(
                    (s.mean[a] - mean[a]).abs() <= 1e-10,
                    "mean[{a}] {:e} vs quadrature {:e}",
                    s.mean[a],
                    mean[a]
                );
            }
            let trace = cov[0][0] + cov[1][1];
            let rel =
                |s: &inoise::SlopeStats<2>| ((s.covariance[0][0] + s.covariance[1][1]) - trace).abs() / trace;
            worst_exact = worst_exact.max(rel(&s));
            worst_default = worst_default.max(rel(&default.slopes(&fp)));
        }
    }
    eprintln!(
        "worst relative error of the slope variance: cross terms modelled {worst_exact:.4}, with stationary far octaves {worst_default:.4}"
    );
    // The documented bound (docs/MATH.md §10) on what modelling the octaves' cross-covariances
    // costs (worst 0.41 over these boxes; the stationary far octaves add little to it).
    assert!(worst_exact <= 0.5, "octaves' cross terms modelled: {worst_exact}");
    assert!(worst_default <= 0.5, "with stationary far octaves: {worst_default}");
}

#[test]
fn lambert_from_slope_stats() {
    let light: [f64; 3] = [-0.55, 0.45, 0.7];
    let shade = |s: [f64; 2], a: f64| {
        let n = [-a * s[0], -a * s[1], 1.0];
        let nl = (n[0] * n[0] + n[1] * n[1] + 1.0).sqrt();
        let ll = (light[0] * light[0] + light[1] * light[1] + light[2] * light[2]).sqrt();
        ((n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / (nl * ll)).max(0.0)
    };
    // No spread: the shading of the mean slope.
    let s = inoise::SlopeStats { mean: [0.7, -1.3], covariance: [[0.0; 2]; 2] };
    assert!((s.lambert(0.12, light) - shade(s.mean, 0.12)).abs() < 1e-14);
    // A spread: the Gaussian expectation by dense quadrature (a 400 × 400 grid over ±6σ of
    // the decorrelated variables), against the 5 × 5 Gauss–Hermite rule.
    for (mean, cov, amp) in [
        ([0.2, 0.1], [[2.0, 0.3], [0.3, 1.0]], 0.12),
        ([0.0, 0.0], [[8.0, 0.0], [0.0, 8.0]], 0.12),
        ([1.0, -2.0], [[0.5, -0.2], [-0.2, 0.3]], 0.5),
    ] {
        let s = inoise::SlopeStats { mean, covariance: cov };
        let l00 = cov[0][0].sqrt();
        let l10 = cov[1][0] / l00;
        let l11 = (cov[1][1] - l10 * l10).sqrt();
        let (k, span) = (400, 6.0);
        let mut acc = 0.0;
        let pdf = |z: f64| (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let h = 2.0 * span / k as f64;
        for i in 0..k {
            let z0 = -span + h * (i as f64 + 0.5);
            for j in 0..k {
                let z1 = -span + h * (j as f64 + 0.5);
                acc += pdf(z0)
                    * pdf(z1)
                    * h
                    * h
                    * shade([mean[0] + l00 * z0, mean[1] + l10 * z0 + l11 * z1], amp);
            }
        }
        let got = s.lambert(amp, light);
        assert!((got - acc).abs() <= 2e-3, "mean {mean:?} cov {cov:?}: Gauss-Hermite {got} vs {acc}");
    }
    assert!(
        inoise::SlopeStats { mean: [f64::NAN, 0.0], covariance: [[0.0; 2]; 2] }.lambert(1.0, light).is_nan()
    );
    assert!(inoise::SlopeStats::<2>::FLAT.lambert(1.0, [0.0; 3]).is_nan());
}

/// `E[f(X)]` for `X` normal by a dense midpoint rule over ±10 standard deviations.
fn gaussian_mean(mean: f64, var: f64, f: impl Fn(f64) -> f64) -> f64 {
    let s = var.sqrt();
    let k = 200_000;
    let h = 20.0 / k as f64;
    let mut acc = 0.0;
    for i in 0..k {
        let z = -10.0 + h * (i as f64 + 0.5);
        acc += h * (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt() * f(mean + s * z);
    }
    acc
}

#[test]
fn value_stats_functions_are_the_gaussian_expectations() {
    let ramp = [(-0.6, 0.1), (-0.1, 0.3), (0.1, 0.3), (0.45, 0.95), (0.45, 0.2), (0.8, 0.6)];
    let curve = |x: f64| {
        if x <= ramp[0].0 {
            return ramp[0].1;
        }
        for w in ramp.windows(2) {
            if x <= w[1].0 && w[1].0 > w[0].0 {
                return w[0].1 + (w[1].1 - w[0].1) * (x - w[0].0) / (w[1].0 - w[0].0);
            }
        }
        ramp[ramp.len() - 1].1
    };
    for (mean, var) in [(0.0, 0.04), (0.3, 0.01), (-0.7, 0.2), (0.45, 1e-6), (2.0, 5.0)] {
        let v = inoise::ValueStats { mean, variance: var };
        let abs = gaussian_mean(mean, var, f64::abs);
        assert!((v.abs() - abs).abs() < 1e-9, "abs {mean} {var}: {} vs {abs}", v.abs());
        let sin = gaussian_mean(mean, var, |x| (0.7 + x).sin());
        assert!((v.sin(0.7) - sin).abs() < 1e-9, "sin {mean} {var}");
        let r = gaussian_mean(mean, var, curve);
        // The midpoint rule meets the curve's jump at 0.45 with an error of its step.
        assert!((v.ramp(&ramp) - r).abs() < 1e-5, "ramp {mean} {var}: {} vs {r}", v.ramp(&ramp));
    }
    // A colour ramp: each channel the Gaussian expectation of its own curve.
    let colors: Vec<(f64, [f64; 3])> =
        ramp.iter().enumerate().map(|(i, &(x, y))| (x, [y, 1.0 - y, 0.1 * i as f64])).collect();
    for (mean, var) in [(0.0, 0.04), (0.45, 1e-6), (2.0, 5.0)] {
        let v = inoise::ValueStats { mean, variance: var };
        let rgb = v.ramp_colors(&colors);
        for c in 0..3 {
            let channel: Vec<(f64, f64)> = colors.iter().map(|&(x, y)| (x, y[c])).collect();
            let want = gaussian_mean(mean, var, |x| {
                let at = |k: usize| channel[k];
                if x <= at(0).0 {
                    return at(0).1;
                }
                (1..channel.len())
                    .find(|&k| x <= at(k).0 && at(k).0 > at(k - 1).0)
                    .map_or(at(channel.len() - 1).1, |k| {
                        at(k - 1).1 + (at(k).1 - at(k - 1).1) * (x - at(k - 1).0) / (at(k).0 - at(k - 1).0)
                    })
            });
            assert!((rgb[c] - want).abs() < 1e-5, "channel {c} at {mean} {var}: {} vs {want}", rgb[c]);
        }
    }
    let point = inoise::ValueStats { mean: 0.3, variance: 0.0 };
    assert_eq!(point.ramp(&ramp), curve(0.3));
    assert_eq!(point.ramp_colors(&colors)[0], curve(0.3));
    assert!(point.ramp_colors::<3>(&[]).iter().all(|c| c.is_nan()));
    assert!(point.ramp(&[]).is_nan() && point.ramp(&[(1.0, 0.0), (0.0, 1.0)]).is_nan());
    assert!(inoise::ValueStats { mean: f64::NAN, variance: 0.1 }.abs().is_nan());
}

/// The fBm's mean and variance and turbulence `Σ aᵢ|nᵢ|`'s mean and variance over a box by
/// quadrature split at every octave's lattice lines (exact for the fBm; for `|n|` converged,
/// with 4 × 4 sub-pieces per piece, to well below the models' error).
fn fbm_value_reference(f: &inoise::Fbm, lo: [f64; 2], hi: [f64; 2]) -> (f64, f64, f64, f64) {
    let (nx, ny) = (octave_nodes(f, lo, hi, 0, 4), octave_nodes(f, lo, hi, 1, 4));
    let octaves: Vec<_> = f.octaves().map(|o| (o, f.octave_noise(&o))).collect();
    let (mut mean, mut second, mut turb, mut turb_second) = (0.0, 0.0, 0.0, 0.0);
    for &(x, wx) in &nx {
        for &(y, wy) in &ny {
            let w = wx * wy;
            let v = f.fbm2([x, y]);
            mean += w * v;
            second += w * v * v;
            let t = octaves
                .iter()
                .map(|(o, n)| o.amplitude * n.noise2::<f64>(o.apply([x, y])).abs())
                .sum::<f64>();
            turb += w * t;
            turb_second += w * t * t;
        }
    }
    (mean, second - mean * mean, turb, turb_second - turb * turb)
}

#[test]
fn fbm_values_and_turbulence_over_footprints_against_quadrature() {
    let f = inoise::Fbm::new(Perlin::improved(), 6, 2.0, 0.5).unwrap();
    let filter = inoise::FbmFilter::new(f);
    let exact = filter.with_far_cells(1e300).unwrap();
    let mut r = uniform(31);
    let (mut worst_var, mut worst_turb, mut worst_turb_var): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for size in [0.01, 0.03, 0.1, 0.3, 1.0] {
        for _ in 0..3 {
            let lo = [100.0 * r(), 100.0 * r()];
            let hi = [lo[0] + size * (0.5 + r()), lo[1] + size * (0.5 + r())];
            let fp = inoise::Footprint::from_corners([lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]]);
            let (mean, var, turb, turb_var) = fbm_value_reference(&f, lo, hi);
            // With no octave stationary the mean is the exact box mean.
            let m = exact.values(&fp).mean;
            assert!((m - mean).abs() <= 1e-10, "mean {m:e} vs {mean:e}: {} .. {}", show(lo), show(hi));
            let v = filter.values(&fp);
            worst_var = worst_var.max((v.variance - var).abs() / var);
            let t = filter.turbulence_stats(&fp);
            assert_eq!(t.mean.to_bits(), filter.turbulence(&fp).to_bits());
            worst_turb = worst_turb.max((t.mean - turb).abs() / turb);
            worst_turb_var = worst_turb_var.max((t.variance - turb_var).abs() / turb_var);
        }
    }
    eprintln!(
        "worst relative error over pixel-sized boxes: variance {worst_var:.4}, turbulence \
         {worst_turb:.4}, its variance {worst_turb_var:.4}"
    );
    // The documented bounds (docs/MATH.md §10) of the models: the octaves' cross terms for
    // the variance (worst 1.24 here: the cross terms between the coarse octaves, about linear,
    // and those of a cell or more are left out), the normal value with the field's own tails
    // for turbulence (worst 0.029: no cross terms there).
    assert!(worst_var <= 1.5, "variance: {worst_var}");
    assert!(worst_turb <= 0.05, "turbulence: {worst_turb}");
    // Turbulence's variance: each octave's own from its exact second moment and modelled
    // `E|n|`, the cross terms from the octaves' linear parts (worst 0.75 here, most within
    // 0.25; without the cross terms 2.4).
    assert!(worst_turb_var <= 0.8, "turbulence variance: {worst_turb_var}");
    // A point-sized footprint is the point: the value, no variance, turbulence Σ aᵢ|nᵢ|.
    let p = [31.7, -8.2];
    let point = inoise::Footprint::from_corners([p; 4]);
    let v = filter.values(&point);
    assert!((v.mean - f.fbm2(p)).abs() < 1e-12 && v.variance.abs() < 1e-12);
    let want: f64 =
        f.octaves().map(|o| o.amplitude * f.octave_noise(&o).noise2::<f64>(o.apply(p)).abs()).sum();
    assert!((filter.turbulence(&point) - want).abs() < 1e-12);
    // Far beyond every octave's cells: the stationary moments, which frequency clamping
    // would have faded to nothing.
    let huge = inoise::Footprint::from_corners([[0.0, 0.0], [4096.0, 0.0], [4096.0, 4096.0], [0.0, 4096.0]]);
    assert!(filter.turbulence(&huge) > 0.15 && filter.values(&huge).variance > 0.05);
    assert!(filter.values(&inoise::Footprint::from_corners([[f64::NAN, 0.0]; 4])).mean.is_nan());
}

#[test]
fn boxes_across_zero_and_wider_than_f64_max() {
    let n = Perlin::improved();
    // A box straddling a lattice line just below it: the split rounds `1 + lo`, and the
    // pieces' weights must still sum to 1.
    for (lo, hi) in [(-1e-16, -5e-17), (-1e-16, 1e-16), (-1e-12, 1e-12), (-1e-12, 0.0), (-0.3, 1e-17)] {
        let want = quad_mean7([lo, 0.3], [hi, 0.3], n.period(), |p| n.noise2(p).powi(2));
        let got: f64 = n.inoise2_second_moment([lo, 0.3], [hi, 0.3]);
        assert!((got - want).abs() <= TOL, "[{lo:e}, {hi:e}]: {got:e} vs {want:e}");
        let v = n.inoise2_value_stats([lo, 0.3], [hi, 0.3]);
        assert!((v.mean - n.inoise2::<f64>([lo, 0.3], [hi, 0.3])).abs() <= TOL && v.variance >= -TOL);
    }
    // Finite boxes whose width overflows: the stationary moments, not NaN.
    let whole: f64 = n.inoise1_second_moment(0.0, 256.0);
    for (lo, hi) in [(-1e308, 1e308), (-f64::MAX, f64::MAX), (f64::MAX, -f64::MAX)] {
        let got: f64 = n.inoise1_second_moment(lo, hi);
        assert!((got - whole).abs() <= 1e-12, "[{lo:e}, {hi:e}]: {got:e} vs {whole:e}");
        let m: [[f64; 2]; 2] = n.inoise2_slope_moments([lo, 0.0], [hi, 1.0]);
        assert!(m.iter().flatten().all(|v| v.is_finite()), "[{lo:e}, {hi:e}]: {m:?}");
    }
}

#[test]
fn filter_statistics_stay_variances_and_nan_propagates() {
    // Thin diagonal footprints, where a bounding box's spread would overstate the cross terms.
    let f = inoise::Fbm::new(Perlin::improved(), 3, 2.0, 0.9).unwrap();
    let filter = inoise::FbmFilter::new(f);
    for fp in [
        inoise::Footprint::from_derivatives([6.35, 40.1], [0.1, 0.1], [-0.001, 0.001]),
        inoise::Footprint::from_derivatives([33.5, 81.5], [-0.071, 0.071], [-0.00071, -0.00071]),
    ] {
        let s = filter.slopes(&fp);
        let c = s.covariance;
        assert!(
            c[0][0] >= 0.0 && c[1][1] >= 0.0 && c[0][1] * c[0][1] <= c[0][0] * c[1][1] * (1.0 + 1e-12),
            "{c:?}"
        );
        assert!(filter.values(&fp).variance >= 0.0);
    }
    // Far octaves keep their mean: with every octave far, the mean is the box mean.
    let rect = inoise::Footprint::from_corners([[10.3, 20.7], [11.3, 20.7], [11.3, 21.7], [10.3, 21.7]]);
    let far = inoise::FbmFilter::new(inoise::Fbm::new(Perlin::improved(), 6, 2.0, 0.5).unwrap())
        .with_far_cells(1e-9)
        .unwrap();
    let (m, g): (f64, [f64; 2]) = far.fbm().ifbm2_deriv([10.3, 20.7], [11.3, 21.7]);
    assert!((far.values(&rect).mean - m).abs() < 1e-12);
    let s = far.slopes(&rect);
    assert!((s.mean[0] - g[0]).abs() < 1e-12 && (s.mean[1] - g[1]).abs() < 1e-12);
    // NaN in any statistic, or the amplitude, is NaN out.
    let nan = inoise::ValueStats { mean: 0.2, variance: f64::NAN };
    assert!(nan.abs().is_nan() && nan.sin(1.0).is_nan() && nan.ramp(&[(0.0, 0.0), (1.0, 1.0)]).is_nan());
    assert!(inoise::SlopeStats::<2>::FLAT.lambert(f64::NAN, [0.0, 0.0, 1.0]).is_nan());
}

#[test]
fn filter_batches_are_the_calls_and_check_their_output_first() {
    let f = inoise::Fbm::new(Perlin::improved(), 5, 2.0, 0.5).unwrap();
    let filter = inoise::FbmFilter::new(f);
    let mut r = uniform(47);
    let mut fps: Vec<inoise::Footprint<f64, 2>> = (0..6)
        .map(|_| {
            inoise::Footprint::from_derivatives([50.0 * r(), 50.0 * r()], [0.2 * r(), 0.0], [0.05, 0.3 * r()])
        })
        .collect();
    fps[3] = inoise::Footprint::from_corners([[f64::NAN, 0.0]; 4]);
    let light = [-0.55, 0.45, 0.7];
    let mut values = [inoise::ValueStats { mean: 7.0, variance: 7.0 }; 6];
    let mut stats = values;
    let mut slopes = [inoise::SlopeStats::<2>::FLAT; 6];
    let (mut turb, mut shade) = ([7.0f64; 6], [7.0f64; 6]);
    filter.values_batch(&fps, &mut values).unwrap();
    filter.turbulence_stats_batch(&fps, &mut stats).unwrap();
    filter.slopes_batch(&fps, &mut slopes).unwrap();
    filter.turbulence_batch(&fps, &mut turb).unwrap();
    filter.lambert_batch(&fps, 0.1, light, &mut shade).unwrap();
    for (i, fp) in fps.iter().enumerate() {
        if i == 3 {
            assert!(
                values[i].mean.is_nan()
                    && stats[i].variance.is_nan()
                    && turb[i].is_nan()
                    && shade[i].is_nan()
            );
            assert!(slopes[i].mean[0].is_nan());
        } else {
            assert_eq!(
                (values[i], stats[i], slopes[i]),
                (filter.values(fp), filter.turbulence_stats(fp), filter.slopes(fp))
            );
            assert_eq!(turb[i].to_bits(), filter.turbulence(fp).to_bits(), "{i}");
            assert_eq!(shade[i].to_bits(), filter.lambert(fp, 0.1, light).to_bits(), "{i}");
        }
    }
    // f32 footprints: the f64 results rounded once.
    let narrow: Vec<inoise::Footprint<f32, 2>> = fps
        .iter()
        .map(|fp| inoise::Footprint::from_corners(fp.corners().map(|c| c.map(|v| v as f32))))
        .collect();
    let mut t32 = [0.0f32; 6];
    filter.turbulence_batch(&narrow, &mut t32).unwrap();
    for (t, fp) in t32.iter().zip(&narrow) {
        let want = filter.turbulence(fp) as f32;
        assert!(t.to_bits() == want.to_bits() || (t.is_nan() && want.is_nan()));
    }
    // A gain of 0 leaves silent octaves, which add nothing (not NaN) to turbulence's variance.
    let flat = inoise::FbmFilter::new(inoise::Fbm::new(Perlin::improved(), 4, 2.0, 0.0).unwrap());
    let (t, one) = (
        flat.turbulence_stats(&fps[0]),
        inoise::FbmFilter::new(inoise::Fbm::new(Perlin::improved(), 1, 2.0, 0.5).unwrap())
            .turbulence_stats(&fps[0]),
    );
    assert!(t.variance.is_finite() && (t.variance - one.variance).abs() < 1e-15, "{t:?} vs {one:?}");
    // A short output is refused before anything is written.
    let mut short = [7.0f64; 5];
    assert_eq!(
        filter.lambert_batch(&fps, 0.1, light, &mut short),
        Err(inoise::LengthError { argument: "out", expected: 6, found: 5 })
    );
    assert!(short.iter().all(|&v| v == 7.0));
}
