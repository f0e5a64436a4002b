//! Property tests (proptest) of the accuracy contract (README, "Accuracy contract"): periodicity, swap symmetry,
//! the degenerate limit, continuity as the width shrinks, bounds, NaN propagation and
//! freedom from panics for arbitrary bit patterns (run with overflow checks on).

use crate::common;

use common::{inoise, noise, noise_deriv, show};
use inoise::{BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D, Perlin};
use inoise_core::testing::tolerance;
use proptest::prelude::*;

const BOUNDS: [f64; 4] = [BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D];

fn perlin() -> impl Strategy<Value = Perlin> + Clone {
    prop_oneof![Just(Perlin::improved()), Just(Perlin::classic()), any::<u64>().prop_map(Perlin::seeded)]
}

/// Multiples of 1/1024 in ±2^20: adding 256·k stays exact, so the shifted box is the same box.
fn dyadic() -> impl Strategy<Value = f64> + Clone {
    (-(1i64 << 30)..(1i64 << 30)).prop_map(|k| k as f64 / 1024.0)
}

/// Any finite f64 at all, from raw bits.
fn finite() -> impl Strategy<Value = f64> + Clone {
    any::<u64>().prop_map(f64::from_bits).prop_filter("finite", |x| x.is_finite())
}

/// Any f64 bit pattern, NaN and infinities included, half the time one of the shared edge
/// cases (`inoise_core::testing::edge_coordinates`).
fn any_bits() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        any::<u64>().prop_map(f64::from_bits),
        prop::sample::select(inoise_core::testing::edge_coordinates().collect::<Vec<_>>()),
    ]
}

fn boxes<const D: usize>(
    coord: impl Strategy<Value = f64> + Clone,
) -> impl Strategy<Value = ([f64; D], [f64; D])> {
    (proptest::array::uniform(coord.clone()), proptest::array::uniform(coord))
}

macro_rules! per_dimension {
    ($name:ident, $d:literal) => {
        mod $name {
            use super::*;

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(256))]

                #[test]
                fn period_256_on_every_axis((lo, hi) in boxes::<$d>(dyadic()), k in -4i32..=4, axis in 0usize..$d, n in perlin()) {
                    let (mut lo2, mut hi2) = (lo, hi);
                    lo2[axis] += 256.0 * f64::from(k);
                    hi2[axis] += 256.0 * f64::from(k);
                    prop_assert_eq!(inoise(&n, lo, hi).to_bits(), inoise(&n, lo2, hi2).to_bits(),
                        "lo = [{}], hi = [{}]", show(lo), show(hi));
                    prop_assert_eq!(noise(&n, lo).to_bits(), noise(&n, lo2).to_bits());
                }

                #[test]
                fn swapping_ends_keeps_the_mean((lo, hi) in boxes::<$d>(finite()), axis in 0usize..$d, n in perlin()) {
                    let (mut lo2, mut hi2) = (lo, hi);
                    core::mem::swap(&mut lo2[axis], &mut hi2[axis]);
                    prop_assert_eq!(inoise(&n, lo, hi).to_bits(), inoise(&n, lo2, hi2).to_bits(),
                        "lo = [{}], hi = [{}]", show(lo), show(hi));
                }

                #[test]
                fn zero_width_box_is_the_point_value(p in proptest::array::uniform::<_, $d>(finite()), n in perlin()) {
                    prop_assert_eq!(inoise(&n, p, p).to_bits(), noise(&n, p).to_bits(), "p = [{}]", show(p));
                }

                #[test]
                fn shrinking_boxes_converge_to_the_point(p in proptest::array::uniform::<_, $d>(-1e6f64..1e6), n in perlin()) {
                    // Second order: the mean is the point's first-order expansion about the
                    // box's center within ½·H·reach² (`tolerance::tiny_box`).
                    let (v, grad) = noise_deriv(&n, p);
                    for eps in [1e-2, 1e-4, 1e-6, 1e-8] {
                        let lo = p.map(|x| x - eps);
                        let hi = p.map(|x| x + eps);
                        let reach: f64 = (0..$d).map(|e| (hi[e] - p[e]).max(p[e] - lo[e])).sum();
                        let linear: f64 = (0..$d).map(|e| grad[e] * 0.5 * ((hi[e] - p[e]) + (lo[e] - p[e]))).sum();
                        let bound = tolerance::tiny_box(n.fade(), BOUNDS[$d - 1], reach);
                        let err = (inoise(&n, lo, hi) - v - linear).abs();
                        prop_assert!(err <= bound, "p = [{}], eps = {eps:e}: {err:e} > {bound:e}", show(p));
                    }
                }

                #[test]
                fn means_and_points_respect_the_bound((lo, hi) in boxes::<$d>(finite()), n in perlin()) {
                    let m = inoise(&n, lo, hi);
                    prop_assert!(m.is_finite() && m.abs() <= BOUNDS[$d - 1], "lo = [{}], hi = [{}]: {m}", show(lo), show(hi));
                    let v = noise(&n, lo);
                    prop_assert!(v.is_finite() && v.abs() <= BOUNDS[$d - 1], "p = [{}]: {v}", show(lo));
                }

                #[test]
                fn nan_exactly_when_an_input_is_not_finite((lo, hi) in boxes::<$d>(any_bits()), n in perlin()) {
                    let finite = lo.iter().chain(&hi).all(|x| x.is_finite());
                    let m = inoise(&n, lo, hi);
                    prop_assert_eq!(m.is_nan(), !finite, "lo = [{}], hi = [{}]: {}", show(lo), show(hi), m);
                    let v = noise(&n, lo);
                    prop_assert_eq!(v.is_nan(), !lo.iter().all(|x| x.is_finite()), "p = [{}]: {}", show(lo), v);
                }
            }
        }
    };
}

per_dimension!(d1, 1);
per_dimension!(d2, 2);
per_dimension!(d3, 3);
per_dimension!(d4, 4);

proptest! {
    #[test]
    fn f32_agrees_with_f64_at_the_same_point(p in proptest::array::uniform3(any::<u32>().prop_map(f32::from_bits)), w in proptest::array::uniform3(0f32..2.0)) {
        let n = Perlin::improved();
        let lo = p;
        let hi: [f32; 3] = core::array::from_fn(|e| lo[e] + w[e]);
        let (m32, m64): (f32, f64) = (n.inoise3(lo, hi), n.inoise3(lo.map(f64::from), hi.map(f64::from)));
        if m64.is_nan() {
            prop_assert!(m32.is_nan());
        } else {
            // The kernels compute in f64 from the exactly widened input and round once.
            prop_assert_eq!(m32.to_bits(), (m64 as f32).to_bits(), "{:?}..{:?}: {} vs {}", lo, hi, m32, m64);
        }
    }
}
