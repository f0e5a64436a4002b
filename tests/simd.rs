//! SIMD lanes and batch slices against the scalar core, lane by lane and for every lane
//! width: within 1e-14 for f64 lanes and 1e-6 for f32 lanes, on hand-picked hard inputs
//! first (tiny, degenerate, reversed, lattice-straddling, far, whole-range, NaN among finite
//! lanes) and proptest's random ones after; slices of length 0, 1, 7, 8, 9 and 1001.

use inoise::simd::wide::{f32x4, f32x8, f64x4};
use inoise::simd::{batch, lanes, Lane};
use inoise::{Float, Perlin};
use proptest::prelude::*;

/// Tolerance per lane type: the contract's SIMD-vs-scalar bounds.
fn tol<L: Lane>() -> f64 {
    if core::mem::size_of::<L::Scalar>() == 4 {
        1e-6
    } else {
        1e-14
    }
}

fn same(got: f64, want: f64, tol: f64) -> bool {
    (got.is_nan() && want.is_nan()) || (got - want).abs() <= tol
}

/// Fills lanes from `vals` (cycled), for each lane width, and checks every lane of every
/// point and box function against the scalar core.
fn check_lanes<L: Lane>(n: &Perlin, lo: &[[f64; 4]], hi: &[[f64; 4]]) {
    let t = tol::<L>();
    for start in 0..lo.len() {
        let pick = |src: &[[f64; 4]], e: usize| {
            let mut a = L::zeros();
            for (i, s) in a.as_mut().iter_mut().enumerate() {
                *s = L::Scalar::from_f64(src[(start + i) % src.len()][e]);
            }
            a
        };
        let l: [L::Array; 4] = core::array::from_fn(|e| pick(lo, e));
        let h: [L::Array; 4] = core::array::from_fn(|e| pick(hi, e));
        let v = |a: &[L::Array; 4]| a.map(L::from_array);
        let (lv, hv) = (v(&l), v(&h));
        let results = [
            lanes::noise1(n, lv[0]).to_array(),
            lanes::noise2(n, [lv[0], lv[1]]).to_array(),
            lanes::noise3(n, [lv[0], lv[1], lv[2]]).to_array(),
            lanes::noise4(n, lv).to_array(),
            lanes::inoise1(n, lv[0], hv[0]).to_array(),
            lanes::inoise2(n, [lv[0], lv[1]], [hv[0], hv[1]]).to_array(),
            lanes::inoise3(n, [lv[0], lv[1], lv[2]], [hv[0], hv[1], hv[2]]).to_array(),
            lanes::inoise4(n, lv, hv).to_array(),
        ];
        for lane in 0..L::LANES {
            let p: [L::Scalar; 4] = core::array::from_fn(|e| l[e].as_ref()[lane]);
            let q: [L::Scalar; 4] = core::array::from_fn(|e| h[e].as_ref()[lane]);
            let want = [
                n.noise1(p[0]).to_f64(),
                n.noise2([p[0], p[1]]).to_f64(),
                n.noise3([p[0], p[1], p[2]]).to_f64(),
                n.noise4(p).to_f64(),
                n.inoise1(p[0], q[0]).to_f64(),
                n.inoise2([p[0], p[1]], [q[0], q[1]]).to_f64(),
                n.inoise3([p[0], p[1], p[2]], [q[0], q[1], q[2]]).to_f64(),
                n.inoise4(p, q).to_f64(),
            ];
            for (f, (r, w)) in results.iter().zip(want).enumerate() {
                let got = r.as_ref()[lane].to_f64();
                assert!(
                    same(got, w, t),
                    "{} lanes, function {f}, lane {lane}: {got:e} vs scalar {w:e}\n lo = {:?} ({:?})\n hi = {:?} ({:?})",
                    L::LANES,
                    p.map(|x| x.to_f64()),
                    p.map(|x| x.to_f64().to_bits()),
                    q.map(|x| x.to_f64()),
                    q.map(|x| x.to_f64().to_bits())
                );
            }
        }
    }
}

fn check_all_widths(n: &Perlin, lo: &[[f64; 4]], hi: &[[f64; 4]]) {
    check_lanes::<f32x4>(n, lo, hi);
    check_lanes::<f32x8>(n, lo, hi);
    check_lanes::<f64x4>(n, lo, hi);
}

#[test]
fn hard_inputs_lane_by_lane() {
    let k = 3.0f64;
    let cases: Vec<([f64; 4], [f64; 4])> = vec![
        ([0.1, 0.2, 0.3, 0.4], [0.5, 0.6, 0.7, 0.8]),
        ([0.5; 4], [0.5; 4]),                                              // degenerate
        ([0.7, 0.9, 0.2, 0.1], [0.2, 0.3, 0.1, 0.05]),                     // reversed
        ([k.next_down(); 4], [k.next_up(); 4]),                            // straddling by one ulp
        ([1e-9, -1e-9, 5.0, -5.0], [2e-9, 1e-9, 5.0 + 1e-9, -5.0 + 1e-9]), // tiny
        ([-7.5, 100.25, -0.75, 12.0], [-6.9, 100.75, 0.25, 12.5]),
        ([1e15, -1e15, 3e38, 1e308], [1e15 + 0.5, -1e15 + 0.25, 3e38, 1e308]), // far
        ([-f64::MAX; 4], [f64::MAX; 4]),                                       // whole range
        ([f64::NAN, 0.5, 0.5, 0.5], [0.6, 0.7, 0.8, 0.9]),                     // NaN among finite lanes
        ([0.25, f64::INFINITY, 0.5, 0.5], [0.5, 0.5, 0.5, 0.5]),
        ([-3.3, 2.2, 1.1, 0.0], [40.0, 2.9, 1.2, 0.4]), // a long axis: scalar lane
    ];
    let (lo, hi): (Vec<_>, Vec<_>) = cases.into_iter().unzip();
    for n in [Perlin::improved(), Perlin::classic(), Perlin::seeded(3)] {
        check_all_widths(&n, &lo, &hi);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_boxes_lane_by_lane(
        lo in proptest::collection::vec(proptest::array::uniform4(-1e4f64..1e4), 8),
        w in proptest::collection::vec(proptest::array::uniform4(0f64..1.5), 8),
    ) {
        let hi: Vec<[f64; 4]> = lo.iter().zip(&w).map(|(l, w)| core::array::from_fn(|e| l[e] + w[e])).collect();
        check_all_widths(&Perlin::improved(), &lo, &hi);
    }

    #[test]
    fn arbitrary_bits_lane_by_lane(
        lo in proptest::collection::vec(proptest::array::uniform4(any::<u64>().prop_map(f64::from_bits)), 8),
        hi in proptest::collection::vec(proptest::array::uniform4(any::<u64>().prop_map(f64::from_bits)), 8),
    ) {
        check_all_widths(&Perlin::improved(), &lo, &hi);
    }
}

#[test]
fn batches_of_every_length_match_the_scalar_core() {
    let n = Perlin::improved();
    let mut rng = fastrand::Rng::with_seed(8);
    for len in [0usize, 1, 7, 8, 9, 1001] {
        let lo: Vec<[f64; 3]> = (0..len).map(|_| core::array::from_fn(|_| rng.f64() * 50.0 - 25.0)).collect();
        let hi: Vec<[f64; 3]> = lo.iter().map(|p| p.map(|x| x + rng.f64() * 0.8)).collect();
        let mut out = vec![0.0f64; len];
        batch::noise3(&n, &lo, &mut out);
        for (p, o) in lo.iter().zip(&out) {
            assert!(same(*o, n.noise3(*p), 1e-14), "noise3 len {len}");
        }
        batch::inoise3(&n, &lo, &hi, &mut out);
        for ((a, b), o) in lo.iter().zip(&hi).zip(&out) {
            assert!(same(*o, n.inoise3(*a, *b), 1e-14), "inoise3 len {len}");
        }
        let lo2: Vec<[f32; 2]> = lo.iter().map(|p| [p[0] as f32, p[1] as f32]).collect();
        let hi2: Vec<[f32; 2]> = hi.iter().map(|p| [p[0] as f32, p[1] as f32]).collect();
        let mut out32 = vec![0.0f32; len];
        batch::inoise2(&n, &lo2, &hi2, &mut out32);
        for ((a, b), o) in lo2.iter().zip(&hi2).zip(&out32) {
            assert!(same(f64::from(*o), f64::from(n.inoise2(*a, *b)), 1e-6), "inoise2 f32 len {len}");
        }
        let xs: Vec<f32> = lo.iter().map(|p| p[0] as f32).collect();
        batch::noise1(&n, &xs, &mut out32);
        for (x, o) in xs.iter().zip(&out32) {
            assert!(same(f64::from(*o), f64::from(n.noise1(*x)), 1e-6), "noise1 f32 len {len}");
        }
    }
}

#[test]
#[should_panic(expected = "input has 3 elements but output has 2")]
fn mismatched_lengths_panic_with_a_message() {
    let mut out = [0.0f64; 2];
    batch::noise2(&Perlin::improved(), &[[0.0, 0.0]; 3], &mut out);
}
