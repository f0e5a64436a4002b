//! The `f32` evaluation (`Perlin::single`) against the default `f64` path at the same `f32`
//! coordinates, within the first-order bounds of docs/MATH.md §11
//! (`inoise_core::testing::single_value_bound`); its special values,
//! periodic fields and derivatives. Its bits are pinned in `value_stability.rs`.

use inoise::{Fade, Perlin};
use inoise_core::testing::{
    F32_UNIT as U, single_gradient_bound as gradient_bound, single_guard, single_value_bound as value_bound,
};

fn bits2((v, g): (f32, [f32; 2])) -> [u32; 3] {
    [v.to_bits(), g[0].to_bits(), g[1].to_bits()]
}

fn show(p: &[f32]) -> String {
    p.iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ")
}

/// Random `f32` coordinates at several scales, from inside a cell to where `f32` no longer
/// resolves it (beyond `2^22` a cell holds two values, beyond `2^23` one).
fn points(count: usize, seed: u64) -> Vec<[f32; 4]> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let scales = [1.0f32, 8.0, 256.0, 65_536.0, 4.0e6, 1.6e7, 1e9, 1e30];
    (0..count)
        .map(|i| {
            let scale = scales[i % scales.len()];
            core::array::from_fn(|_| (rng.f32() - 0.5) * 2.0 * scale)
        })
        .collect()
}

fn fields() -> [(&'static str, Perlin); 5] {
    [
        ("improved", Perlin::improved()),
        ("classic", Perlin::classic()),
        ("seeded cubic", Perlin::seeded(9).with_fade(Fade::Cubic)),
        ("periodic", Perlin::improved().with_period([7, 16, 100, 255]).expect("valid periods")),
        ("periodic 1", Perlin::seeded(3).with_period([1, 2, 3, 5]).expect("valid periods")),
    ]
}

#[test]
fn values_are_within_the_f32_bound_of_the_f64_path() {
    for (name, n) in fields() {
        let s = n.single();
        let bounds: [f64; 4] = core::array::from_fn(|d| value_bound(d + 1, n.fade()));
        let mut worst = [0.0f64; 4];
        for p in points(40_000, 1) {
            let q = p.map(f64::from);
            let got = [s.noise1(p[0]), s.noise2([p[0], p[1]]), s.noise3([p[0], p[1], p[2]]), s.noise4(p)];
            let want =
                [n.noise1(q[0]), n.noise2([q[0], q[1]]), n.noise3([q[0], q[1], q[2]]), n.noise4::<f64>(q)];
            for d in 0..4 {
                let err = (f64::from(got[d]) - want[d]).abs();
                assert!(
                    err <= bounds[d],
                    "{name} noise{} at [{}]: f32 {:e}, f64 {:e}, error {err:e} > {:e}",
                    d + 1,
                    show(&p[..=d]),
                    got[d],
                    want[d],
                    bounds[d]
                );
                worst[d] = worst[d].max(err);
            }
        }
        // The bound is first order and loose; the guard is what a lost digit would fail.
        for (d, w) in worst.iter().enumerate() {
            let guard = single_guard::VALUE_ULPS * U;
            assert!(*w <= guard, "{name} noise{}: worst error {w:e}, over {guard:e}", d + 1);
        }
    }
}

#[test]
fn gradients_are_within_the_f32_bound_and_values_are_the_points() {
    for (name, n) in fields() {
        let s = n.single();
        let (b2, b3) = (gradient_bound(2, n.fade()), gradient_bound(3, n.fade()));
        let mut worst = 0.0f64;
        for p in points(20_000, 2) {
            let q = p.map(f64::from);
            let (v2, g2) = s.noise2_deriv([p[0], p[1]]);
            let (v3, g3) = s.noise3_deriv([p[0], p[1], p[2]]);
            assert_eq!(v2.to_bits(), s.noise2([p[0], p[1]]).to_bits(), "{name} at [{}]", show(&p[..2]));
            assert_eq!(v3.to_bits(), s.noise3([p[0], p[1], p[2]]).to_bits(), "{name} at [{}]", show(&p[..3]));
            let (_, w2): (f64, [f64; 2]) = n.noise2_deriv([q[0], q[1]]);
            let (_, w3): (f64, [f64; 3]) = n.noise3_deriv([q[0], q[1], q[2]]);
            for (e, (&g, &w)) in g2.iter().zip(&w2).enumerate() {
                let err = (f64::from(g) - w).abs();
                assert!(
                    err <= b2,
                    "{name} ∂{e} noise2 at [{}]: {g:e} vs {w:e}, {err:e} > {b2:e}",
                    show(&p[..2])
                );
                worst = worst.max(err);
            }
            for (e, (&g, &w)) in g3.iter().zip(&w3).enumerate() {
                let err = (f64::from(g) - w).abs();
                assert!(
                    err <= b3,
                    "{name} ∂{e} noise3 at [{}]: {g:e} vs {w:e}, {err:e} > {b3:e}",
                    show(&p[..3])
                );
                worst = worst.max(err);
            }
        }
        let guard = single_guard::GRADIENT_ULPS * U;
        assert!(worst <= guard, "{name}: worst gradient error {worst:e}, over {guard:e}");
    }
}

#[test]
fn special_values() {
    for (name, n) in fields() {
        let s = n.single();
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            assert!(s.noise1(bad).is_nan(), "{name} {bad}");
            assert!(s.noise2([0.5, bad]).is_nan(), "{name} {bad}");
            assert!(s.noise3([bad, 0.5, 0.25]).is_nan(), "{name} {bad}");
            assert!(s.noise4([0.5, 0.25, 0.125, bad]).is_nan(), "{name} {bad}");
            let (v, g) = s.noise3_deriv([0.5, bad, 0.25]);
            assert!(v.is_nan() && g.iter().all(|g| g.is_nan()), "{name} {bad}");
        }
        // Lattice points, at any magnitude (every f32 beyond 2^23 is one): exactly 0.
        for x in [0.0f32, -0.0, 3.0, -7.0, 8_388_608.0, -1e20, f32::MAX] {
            assert_eq!(s.noise3([x, -x, 5.0]), 0.0, "{name} at {x:e}");
        }
        // Just below a lattice line from the negative side: `x + 1` rounds to 1, taken as the
        // line itself, as the lanes' split does.
        let tiny = -1e-30f32;
        assert_eq!(s.noise2([tiny, 0.5]).to_bits(), s.noise2([0.0, 0.5]).to_bits(), "{name}");
    }
}

#[test]
fn periodic_fields_repeat_bit_for_bit() {
    let n = Perlin::improved().with_period([7, 16, 100, 255]).expect("valid periods");
    let s = n.single();
    let mut rng = fastrand::Rng::with_seed(3);
    for _ in 0..5000 {
        // Multiples of 1/64 up to ±512: shifting by whole periods keeps them exact, so the
        // fraction in the cell, and every bit, must repeat.
        let p: [f32; 3] = core::array::from_fn(|_| (rng.i32(-32_768..32_768) as f32) / 64.0);
        let k: [f32; 3] = core::array::from_fn(|_| rng.i32(-20..20) as f32);
        let shifted = [p[0] + 7.0 * k[0], p[1] + 16.0 * k[1], p[2] + 100.0 * k[2]];
        assert_eq!(
            s.noise3(p).to_bits(),
            s.noise3(shifted).to_bits(),
            "at [{}] and [{}]",
            show(&p),
            show(&shifted)
        );
    }
}

#[test]
fn fbm_values_are_within_the_f32_bound_of_the_f64_path() {
    use inoise::Fbm;
    use inoise_core::testing::single_fbm_bound;
    let tile = Perlin::improved().with_period([8, 8, 256, 256]).expect("valid periods");
    let fbms = [
        ("8 octaves", Fbm::new(Perlin::improved(), 8, 2.0, 0.5)),
        ("seeded, lacunarity 1.9", Fbm::new(Perlin::seeded(4), 6, 1.9, 0.6)),
        ("tiling", Fbm::new(tile, 5, 2.0, 0.5)),
    ];
    let mut rng = fastrand::Rng::with_seed(8);
    for (name, f) in fbms {
        let f = f.expect("valid fBm");
        let s = f.single();
        let mut worst = 0.0f64;
        for i in 0..20_000 {
            let scale = [1.0f32, 16.0, 300.0, 1e4][i % 4];
            let p: [f32; 3] = core::array::from_fn(|_| (rng.f32() - 0.5) * 2.0 * scale);
            let q = p.map(f64::from);
            let m = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (d, got, want) in
                [(2, s.fbm2([p[0], p[1]]), f.fbm2::<f64>([q[0], q[1]])), (3, s.fbm3(p), f.fbm3::<f64>(q))]
            {
                let (err, (bound, _)) = ((f64::from(got) - want).abs(), single_fbm_bound(&f, d, m));
                assert!(
                    err <= bound,
                    "{name} fbm{d} at [{}]: {got:e} vs {want:e}, {err:e} > {bound:e}",
                    show(&p[..d])
                );
                if m <= 1.0 {
                    worst = worst.max(err);
                }
            }
            let (v, g) = s.fbm3_deriv(p);
            assert_eq!(v.to_bits(), s.fbm3(p).to_bits(), "{name} at [{}]", show(&p));
            let (_, w): (f64, [f64; 3]) = f.fbm3_deriv(q);
            let (_, gb) = single_fbm_bound(&f, 3, m);
            for (e, (&ge, &we)) in g.iter().zip(&w).enumerate() {
                let err = (f64::from(ge) - we).abs();
                assert!(err <= gb, "{name} ∂{e} fbm3 at [{}]: {ge:e} vs {we:e}, {err:e} > {gb:e}", show(&p));
            }
        }
        let guard = single_guard::FBM_NEAR_ULPS * U;
        assert!(worst <= guard, "{name}: worst error {worst:e} near the origin, over {guard:e}");
    }
    let f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5).expect("valid fBm").single();
    assert!(f.fbm2([f32::NAN, 0.0]).is_nan() && f.fbm3([0.0, f32::INFINITY, 0.0]).is_nan());
}

/// Boxes at the scales of [`points`]: corners `p` and `p + w`, each axis's width 0 (a tenth of
/// them), tiny (up to 1e-4), or up to 1.5 cells (within a cell, across one line, across two).
fn boxes(count: usize, seed: u64) -> Vec<([f32; 3], [f32; 3])> {
    let mut rng = fastrand::Rng::with_seed(seed);
    points(count, seed ^ 0x5eed)
        .into_iter()
        .map(|p| {
            let lo = [p[0], p[1], p[2]];
            let hi = core::array::from_fn(|e| {
                let u = rng.f32();
                let w = if u < 0.1 {
                    0.0
                } else if u < 0.3 {
                    u * 1e-4
                } else {
                    u * 1.5
                };
                lo[e] + w
            });
            (lo, hi)
        })
        .collect()
}

#[test]
fn box_means_are_within_the_f32_bound_of_the_f64_path() {
    use inoise_core::testing::single_box_bound;
    for (name, n) in fields() {
        let s = n.single();
        let (mut worst_value, mut worst_gradient) = (0.0f64, 0.0f64);
        let bounds =
            [single_box_bound(1, n.fade()), single_box_bound(2, n.fade()), single_box_bound(3, n.fade())];
        for (lo, hi) in boxes(30_000, 11) {
            let (l, h) = (lo.map(f64::from), hi.map(f64::from));
            let case = format!("{name} box [{}] to [{}]", show(&lo), show(&hi));
            let (v2, g2) = s.inoise2_deriv([lo[0], lo[1]], [hi[0], hi[1]]);
            let (w2, e2): (f64, [f64; 2]) = n.inoise2_deriv([l[0], l[1]], [h[0], h[1]]);
            let (v3, g3) = s.inoise3_deriv(lo, hi);
            let (w3, e3): (f64, [f64; 3]) = n.inoise3_deriv(l, h);
            let v1 = s.inoise1(lo[0], hi[0]);
            let w1 = n.inoise1::<f64>(l[0], h[0]);
            for (d, got, want) in [(1, v1, w1), (2, v2, w2), (3, v3, w3)] {
                let (err, bound) = ((f64::from(got) - want).abs(), bounds[d - 1].0);
                assert!(err <= bound, "{case}: inoise{d} {got:e} vs {want:e}, error {err:e} > {bound:e}");
                worst_value = worst_value.max(err);
            }
            let grads =
                g2.iter().zip(&e2).map(|(g, e)| (2, g, e)).chain(g3.iter().zip(&e3).map(|(g, e)| (3, g, e)));
            for (d, &got, &want) in grads {
                let (err, bound) = ((f64::from(got) - want).abs(), bounds[d - 1].1);
                assert!(err <= bound, "{case}: ∇inoise{d} {got:e} vs {want:e}, error {err:e} > {bound:e}");
                worst_gradient = worst_gradient.max(err);
            }
            assert_eq!(v2.to_bits(), s.inoise2([lo[0], lo[1]], [hi[0], hi[1]]).to_bits(), "{case}");
            assert_eq!(v3.to_bits(), s.inoise3(lo, hi).to_bits(), "{case}");
        }
        let (gv, gg) = (single_guard::BOX_VALUE_ULPS * U, single_guard::BOX_GRADIENT_ULPS * U);
        assert!(worst_value <= gv, "{name}: worst box mean error {worst_value:e}, over {gv:e}");
        assert!(worst_gradient <= gg, "{name}: worst box gradient error {worst_gradient:e}, over {gg:e}");
    }
}

#[test]
fn box_means_keep_their_identities() {
    for (name, n) in fields() {
        let s = n.single();
        for (lo, hi) in boxes(5000, 12) {
            let case = format!("{name} box [{}] to [{}]", show(&lo), show(&hi));
            // Corners in any order; a box of zero width is the point, bit for bit.
            let m = s.inoise3(lo, hi);
            assert_eq!(m.to_bits(), s.inoise3(hi, lo).to_bits(), "{case}");
            assert_eq!(
                m.to_bits(),
                s.inoise3([hi[0], lo[1], hi[2]], [lo[0], hi[1], lo[2]]).to_bits(),
                "{case}"
            );
            assert_eq!(s.inoise3(lo, lo).to_bits(), s.noise3(lo).to_bits(), "{case}");
            assert_eq!(
                s.inoise2([lo[0], lo[1]], [lo[0], lo[1]]).to_bits(),
                s.noise2([lo[0], lo[1]]).to_bits(),
                "{case}"
            );
            assert_eq!(s.inoise1(lo[0], lo[0]).to_bits(), s.noise1(lo[0]).to_bits(), "{case}");
            // Boxes the f32 kernel does not take (two lines crossed, or a periodic field): the
            // general sums in f32, whose corners too may come in any order.
            let wide = [lo[0] + 2.5, lo[1] + 0.25];
            let m = s.inoise2_deriv([lo[0], lo[1]], wide);
            assert_eq!(bits2(m), bits2(s.inoise2_deriv(wide, [lo[0], lo[1]])), "{case}");
            assert_eq!(bits2(m), bits2(s.inoise2_deriv([wide[0], lo[1]], [lo[0], wide[1]])), "{case}");
            assert_eq!(s.inoise1(lo[0], wide[0]).to_bits(), s.inoise1(wide[0], lo[0]).to_bits(), "{case}");
            let wide3 = [lo[0] + 2.5, lo[1] + 0.25, lo[2] + 3.75];
            let m3 = bits3(s.inoise3_deriv(lo, wide3));
            assert_eq!(m3, bits3(s.inoise3_deriv(wide3, lo)), "{case}");
            assert_eq!(
                m3,
                bits3(s.inoise3_deriv([lo[0], wide3[1], lo[2]], [wide3[0], lo[1], wide3[2]])),
                "{case}"
            );
        }
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            assert!(s.inoise1(0.25, bad).is_nan(), "{name} {bad}");
            assert!(s.inoise2([0.25, bad], [0.5, 0.5]).is_nan(), "{name} {bad}");
            assert!(s.inoise3([0.25, 0.5, 0.5], [bad, 0.5, 0.75]).is_nan(), "{name} {bad}");
            let (v, g) = s.inoise3_deriv([bad, 0.5, 0.5], [0.25, 0.5, 0.75]);
            assert!(v.is_nan() && g.iter().all(|g| g.is_nan()), "{name} {bad}");
        }
    }
}

/// 3D boxes whose axes are each 0, under a cell, or 2 to `10^5` cells wide, at the scales of
/// [`points`].
fn wide_boxes(count: usize, seed: u64) -> Vec<([f32; 3], [f32; 3])> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let widths = [0.0f32, 0.7, 3.0, 12.0, 300.0, 5000.0, 1e5];
    points(count, seed ^ 0xb0c5)
        .into_iter()
        .map(|p| {
            let lo = [p[0], p[1], p[2]];
            let hi = core::array::from_fn(|e| lo[e] + rng.f32() * widths[rng.usize(..widths.len())]);
            (lo, hi)
        })
        .collect()
}

/// How far from 0 a mean over 256 whole cells may come, in `u`: a regression guard (the worst
/// seen is 0.62 in 300 000 boxes per field).
const ZERO_GUARD: f64 = 2.0;

fn bits3((v, g): (f32, [f32; 3])) -> [u32; 4] {
    [v.to_bits(), g[0].to_bits(), g[1].to_bits(), g[2].to_bits()]
}

#[test]
fn wide_box_means_are_within_the_f32_bound_of_the_f64_path() {
    use inoise_core::testing::single_box_bound;
    for (name, n) in fields() {
        let s = n.single();
        let b: [(f64, f64); 3] = core::array::from_fn(|d| single_box_bound(d + 1, n.fade()));
        let (mut worst, mut worst_zero) = ([0.0f64; 2], None);
        for (lo, hi) in wide_boxes(20_000, 21) {
            let (l, h) = (lo.map(f64::from), hi.map(f64::from));
            let case = format!("{name} box [{}] to [{}]", show(&lo), show(&hi));
            let (l2, h2) = ([lo[0], lo[1]], [hi[0], hi[1]]);
            let (v2, g2) = s.inoise2_deriv(l2, h2);
            let (w2, e2): (f64, [f64; 2]) = n.inoise2_deriv([l[0], l[1]], [h[0], h[1]]);
            let (v3, g3) = s.inoise3_deriv(lo, hi);
            let (w3, e3): (f64, [f64; 3]) = n.inoise3_deriv(l, h);
            let v1 = s.inoise1(lo[0], hi[0]);
            let w1: f64 = n.inoise1(l[0], h[0]);
            let values = [(1, v1, w1), (2, v2, w2), (3, v3, w3)].map(|(d, got, want)| (d, 0, got, want));
            let grads = g2
                .iter()
                .zip(&e2)
                .map(|(&g, &e)| (2, 1, g, e))
                .chain(g3.iter().zip(&e3).map(|(&g, &e)| (3, 1, g, e)));
            for (d, kind, got, want) in values.into_iter().chain(grads) {
                let bound = if kind == 0 { b[d - 1].0 } else { b[d - 1].1 };
                let err = (f64::from(got) - want).abs();
                assert!(
                    err <= bound,
                    "{case}: inoise{d} ({kind}) {got:e} vs {want:e}, error {err:e} > {bound:e}"
                );
                worst[kind] = worst[kind].max(err);
            }
            assert_eq!(v2.to_bits(), s.inoise2(l2, h2).to_bits(), "{case}");
            assert_eq!(v3.to_bits(), s.inoise3(lo, hi).to_bits(), "{case}");
            // The plain field integrates to zero over 256 cells along any axis (whole
            // periods), whatever the others: exact corners, a mean within a guard of 0 (a few
            // `u`: the boundary's terms at ~1/256 each; a run's window off by one point or a
            // wrap taken wrongly is hundreds of `u`).
            if n.period() == [256; 4] && lo[0].abs() < 1e3 {
                let x = (lo[0] * 1024.0).round() / 1024.0;
                let means = [
                    s.inoise2([x, lo[1]], [x + 256.0, hi[1]]),
                    s.inoise2([lo[1], x], [hi[1], x - 256.0]),
                    s.inoise3([lo[1], lo[2], x], [hi[1], hi[2], x + 256.0]),
                    s.inoise3([lo[1], x, lo[2]], [hi[1], x + 256.0, hi[2]]),
                ];
                for (k, m) in means.into_iter().enumerate() {
                    assert!(
                        f64::from(m.abs()) <= ZERO_GUARD * U,
                        "{case}: 256 cells from {x}, mean #{k} {m:e}"
                    );
                    worst_zero = Some(worst_zero.unwrap_or(0.0f64).max(f64::from(m.abs())));
                }
            }
            // A periodic field's box moved by whole periods is the same box, bit for bit (the
            // same fractions, residues and widths): corners on a 1/1024 grid, moved exactly.
            let period = n.period();
            if period != [256; 4] && lo.iter().all(|v| v.abs() < 1e3) {
                let on_grid = |v: [f32; 3]| v.map(|c| (c * 1024.0).round() / 1024.0);
                let (a, z) = (on_grid(lo), on_grid(hi.map(|c| c.clamp(-1e4, 1e4))));
                let moved = |v: [f32; 3]| core::array::from_fn(|e| v[e] + 3.0 * f32::from(period[e]));
                assert_eq!(
                    bits3(s.inoise3_deriv(a, z)),
                    bits3(s.inoise3_deriv(moved(a), moved(z))),
                    "{case}: moved by three periods"
                );
            }
        }
        let zero = worst_zero.map_or("n/a (a periodic field)".to_string(), |w| format!("{} u", w / U));
        eprintln!("{name}: worst {:?} u, over 256 cells {zero}", worst.map(|w| w / U));
        let (gv, gg) = (single_guard::BOX_VALUE_ULPS * U, single_guard::BOX_GRADIENT_ULPS * U);
        assert!(worst[0] <= gv, "{name}: worst wide box mean {:e}, over {gv:e}", worst[0]);
        assert!(worst[1] <= gg, "{name}: worst wide box gradient {:e}, over {gg:e}", worst[1]);
    }
}
