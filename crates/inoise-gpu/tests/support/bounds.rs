//! The shaders' error bounds against the default `f64` path (docs/GPU.md), from the `f32`
//! evaluation's first-order bounds (`inoise_core::testing`): shared by the conformance tests
//! and examples/gpu_figure1.rs.

#![allow(dead_code)]

use inoise_core::testing::{F32_UNIT, single_box_bound, tolerance::second_derivative_bound};
use inoise_core::{BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D, Fade, Fbm};

/// The dimension's value bound.
fn value_bound(d: usize) -> f64 {
    [BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D][d - 1]
}

/// A box mean's bound (value, gradient component): the `f32` path's (`k = 20 + 4d` rounded
/// operations along the chain) with four more for each axis's weight's division, which WGSL
/// allows 2.5 ulp instead of ½ (a term multiplies `d` weights). A fused multiply-add rounds
/// once where the CPU rounds twice, so contraction only removes terms from the first-order
/// sum.
pub fn box_bound(d: usize, fade: Fade) -> (f64, f64) {
    let df = d as f64;
    let k = 20.0 + 4.0 * df;
    let (v, g) = single_box_bound(d, fade);
    (v * (k + 4.0 * df) / k, g * (k + 4.0 * df) / k)
}

/// A box fBm's bound at coordinates up to `p_max`, as `single_fbm_bound` is for points: per
/// octave the box's bound, the rounding of both corners' `p · f + s` times the slope (the
/// second derivative for gradients) and of the amplitude, and the sum's rounding.
pub fn ifbm_bound(fbm: &Fbm, d: usize, p_max: f64) -> (f64, f64) {
    let fade = fbm.noise().fade();
    let b = value_bound(d);
    let (slope, second) = (fade.slope_bound(b), second_derivative_bound(fade, b));
    let (bv, bg) = box_bound(d, fade);
    let u = F32_UNIT;
    let (mut value, mut gradient, mut value_terms, mut gradient_terms) = (0.0, 0.0, 0.0, 0.0);
    for o in fbm.octaves() {
        let (a, f) = (o.amplitude.abs(), o.frequency.abs());
        let s = o.shift::<4>().iter().take(d).fold(0.0f64, |m, v| m.max(v.abs()));
        let coordinates = d as f64 * u * (3.0 * p_max * f + 2.0 * s);
        value += a * (bv + slope * coordinates + u * b);
        gradient += a * f * (bg + second * coordinates + 2.0 * u * slope);
        value_terms += a * b;
        gradient_terms += a * f * slope;
    }
    let steps = f64::from(fbm.octave_count()) * u;
    (value + steps * value_terms, gradient + steps * gradient_terms)
}

/// A footprint fBm's bound at corners up to `p_max` that were themselves computed in `f32`
/// with at most `corner_ops` rounded operations (0: given exactly): the probes' box fBm bound,
/// their boxes' corners (about 12 operations from the footprint's: the patch, a piece, the
/// slab's ends and extent) and the corners' own rounding moving each box by
/// `(12 + corner_ops) · u · p_max` per axis, times the fBm's slope; the weights' rounding
/// (about 12 operations, relative) times the fBm's bound.
pub fn footprint_bound(fbm: &Fbm, p_max: f64, corner_ops: f64) -> f64 {
    let u = F32_UNIT;
    let moved = (12.0 + corner_ops) * u * p_max;
    ifbm_bound(fbm, 2, p_max).0 + 2.0 * fbm.slope_bound::<2>() * moved + 12.0 * u * fbm.bound::<2>()
}
