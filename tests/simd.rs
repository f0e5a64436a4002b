//! SIMD lanes and batch slices against the scalar core, lane by lane and for every lane
//! width (the check is `inoise_props::lanes_agree`, shared with the fuzzer): within 1e-14 for f64 lanes and 1e-6 for f32 lanes, on hand-picked hard inputs
//! first (tiny, degenerate, reversed, lattice-straddling, far, whole-range, NaN among finite
//! lanes) and proptest's random ones after; slices of length 0, 1, 7, 8, 9 and 1001.

use inoise::simd::batch;
use inoise::simd::wide::{f32x4, f32x8, f64x4, f64x8};
use inoise::{Fbm, Perlin};
use inoise_props::lanes_agree;
use proptest::prelude::*;

fn check_all_widths(n: &Perlin, lo: &[[f64; 4]], hi: &[[f64; 4]]) {
    for start in 0..lo.len() {
        for result in [
            lanes_agree::<f32x4>(n, lo, hi, start, 1e-6),
            lanes_agree::<f32x8>(n, lo, hi, start, 1e-6),
            lanes_agree::<f64x4>(n, lo, hi, start, 1e-14),
            lanes_agree::<f64x8>(n, lo, hi, start, 1e-14),
        ] {
            if let Err(failure) = result {
                panic!("{failure}");
            }
        }
    }
}

fn same(got: f64, want: f64, tol: f64) -> bool {
    (got.is_nan() && want.is_nan()) || (got - want).abs() <= tol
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
        ([-2.7e-11, 1e-320, 0.0, 0.0], [-3.8e-260, -1.9e-303, 5e-310, 5e-324]), // subnormal widths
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

/// Batch fBm against the scalar `Fbm`, element by element: within `1e-14 · Σ|gain|ⁱ` in f64
/// (each octave is a batch evaluation within 1e-14 of the core, summed in the same order)
/// and 1e-6 in f32, NaN elements only where the input has them.
#[test]
fn fbm_batches_match_the_scalar_fbm() {
    let mut rng = fastrand::Rng::with_seed(21);
    let mut hard: Vec<([f64; 4], [f64; 4])> = vec![
        ([0.5; 4], [0.5; 4]),                                                    // degenerate
        ([0.7, 0.9, 0.2, 0.1], [0.2, 0.3, 0.1, 0.05]),                           // reversed
        ([f64::NAN, 0.5, 0.5, 0.5], [0.6, 0.7, 0.8, 0.9]),                       // NaN among finite elements
        ([1e15, -1e15, 3e10, 7.0], [1e15 + 0.5, -1e15 + 0.25, 3e10 + 1.0, 7.5]), // far
        ([-3.3, 2.2, 1.1, 0.0], [40.0, 2.9, 1.2, 0.4]), // wide: the scalar path per octave
    ];
    for len in [0usize, 1, 63, 64, 65, 1001] {
        let mut lo: Vec<[f64; 4]> =
            (0..len).map(|_| core::array::from_fn(|_| rng.f64() * 40.0 - 20.0)).collect();
        let mut hi: Vec<[f64; 4]> = lo.iter().map(|p| p.map(|x| x + rng.f64() * 0.3)).collect();
        for (k, (a, b)) in hard.iter().enumerate().take(len) {
            // Spread the hard cases over the slice, so they land in different blocks.
            let at = (k * 211) % len;
            (lo[at], hi[at]) = (*a, *b);
        }
        for (octaves, lacunarity, gain, field) in
            [(8, 2.0, 0.5, Perlin::improved()), (5, 2.7, -0.6, Perlin::seeded(9))]
        {
            let f = Fbm::new(field, octaves, lacunarity, gain).expect("valid fBm");
            let tol = 1e-14 * (0..octaves).map(|i| gain.abs().powi(i as i32)).sum::<f64>();
            macro_rules! dim {
                ($d:literal, $fbm:ident, $ifbm:ident) => {{
                    let a: Vec<[f64; $d]> = lo.iter().map(|p| core::array::from_fn(|e| p[e])).collect();
                    let b: Vec<[f64; $d]> = hi.iter().map(|p| core::array::from_fn(|e| p[e])).collect();
                    let mut out = vec![0.0f64; len];
                    batch::$fbm(&f, &a, &mut out);
                    for (p, o) in a.iter().zip(&out) {
                        assert!(same(*o, f.$fbm(*p), tol), "{} len {len} at {p:?}: {o:e}", stringify!($fbm));
                    }
                    batch::$ifbm(&f, &a, &b, &mut out);
                    for ((p, q), o) in a.iter().zip(&b).zip(&out) {
                        assert!(
                            same(*o, f.$ifbm(*p, *q), tol),
                            "{} len {len} on {p:?}..{q:?}: {o:e}",
                            stringify!($ifbm)
                        );
                    }
                    let a32: Vec<[f32; $d]> = a.iter().map(|p| p.map(|x| x as f32)).collect();
                    let b32: Vec<[f32; $d]> = b.iter().map(|p| p.map(|x| x as f32)).collect();
                    let mut out32 = vec![0.0f32; len];
                    batch::$ifbm(&f, &a32, &b32, &mut out32);
                    for ((p, q), o) in a32.iter().zip(&b32).zip(&out32) {
                        let want: f32 = f.$ifbm(*p, *q);
                        assert!(
                            same(f64::from(*o), f64::from(want), 1e-6),
                            "{} f32 len {len} on {p:?}..{q:?}",
                            stringify!($ifbm)
                        );
                    }
                }};
            }
            dim!(2, fbm2, ifbm2);
            dim!(3, fbm3, ifbm3);
            dim!(4, fbm4, ifbm4);
            let (a, b): (Vec<f64>, Vec<f64>) = lo.iter().zip(&hi).map(|(p, q)| (p[0], q[0])).unzip();
            let mut out = vec![0.0f64; len];
            batch::fbm1(&f, &a, &mut out);
            for (x, o) in a.iter().zip(&out) {
                assert!(same(*o, f.fbm1([*x]), tol), "fbm1 len {len} at {x:e}");
            }
            batch::ifbm1(&f, &a, &b, &mut out);
            for ((x, y), o) in a.iter().zip(&b).zip(&out) {
                assert!(same(*o, f.ifbm1([*x], [*y]), tol), "ifbm1 len {len} on {x:e}..{y:e}");
            }
        }
        hard.rotate_left(1);
    }
}

#[test]
#[should_panic(expected = "input has 3 elements but output has 2")]
fn mismatched_lengths_panic_with_a_message() {
    let mut out = [0.0f64; 2];
    batch::noise2(&Perlin::improved(), &[[0.0, 0.0]; 3], &mut out);
}
