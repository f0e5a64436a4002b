//! Point noise on lanes: fractions, fades, offsets and the lerp reduction in SIMD; the hash
//! chains (table lookups, one lane at a time) in scalar code.

use crate::lane::{gather_gradients, lane_f64, residues, Lane};
use inoise_core::{Fade, Float, Perlin};

/// The fade curve on lanes (Horner, as the scalar core).
#[inline(always)]
pub(crate) fn fade<L: Lane>(f: Fade, t: L) -> L {
    match f {
        Fade::Quintic => t * t * t * (t * (t * L::splat(6.0) - L::splat(15.0)) + L::splat(10.0)),
        Fade::Cubic => t * t * (L::splat(3.0) - L::splat(2.0) * t),
    }
}

/// Noise of dimension `D` at one point per lane. `grad` is the dimension's gradient set and
/// `scalar` the core's noise, used for lanes outside the exact SIMD range (huge, NaN, ±∞).
#[inline(always)]
pub(crate) fn noise<L: Lane, const D: usize>(
    perlin: &Perlin,
    p: [L; D],
    grad: impl Fn(u8) -> [f64; D],
    scalar: impl Fn([f64; D]) -> f64,
) -> L {
    let perm = perlin.permutation();
    let mut t = [L::splat(0.0); D];
    let mut res = [[0u8; 16]; D];
    let mut small = u32::MAX;
    for e in 0..D {
        small &= p[e].small_mask();
        let cell = p[e].floor_small();
        t[e] = p[e] - cell;
        res[e] = residues(cell);
    }
    // Gradient components per corner: corner `c` has axis `e` at bit `D − 1 − e`, so the
    // last axis alternates fastest and the reduction pairs neighbours.
    let corners = 1usize << D;
    let g = gather_gradients::<L, D, 2, 16>(perm, &res, grad);
    let mut v = [L::splat(0.0); 16];
    for (c, (vc, gc)) in v.iter_mut().zip(&g).take(corners).enumerate() {
        let mut dot = L::splat(0.0);
        for (e, (gk, te)) in gc.iter().zip(&t).enumerate() {
            let high = (c >> (D - 1 - e)) & 1 == 1;
            let d = if high { *te - L::splat(1.0) } else { *te };
            dot = dot + L::from_array(*gk) * d;
        }
        *vc = dot;
    }
    let mut n = corners;
    for e in (0..D).rev() {
        let w1 = fade(perlin.fade(), t[e]);
        let w0 = L::splat(1.0) - w1;
        n /= 2;
        for j in 0..n {
            v[j] = w0 * v[2 * j] + w1 * v[2 * j + 1];
        }
    }
    fix_lanes(v[0], small, |lane| {
        let arrays = p.map(L::to_array);
        scalar(core::array::from_fn(|e| lane_f64::<L>(&arrays[e], lane)))
    })
}

/// Replaces the lanes whose bit is clear in `ok` by `scalar(lane)`.
#[inline(always)]
pub(crate) fn fix_lanes<L: Lane>(v: L, ok: u32, scalar: impl Fn(usize) -> f64) -> L {
    let all = if L::LANES >= 32 { u32::MAX } else { (1u32 << L::LANES) - 1 };
    if ok & all == all {
        return v;
    }
    let mut out = v.to_array();
    for (lane, o) in out.as_mut().iter_mut().enumerate() {
        if ok & (1 << lane) == 0 {
            *o = <L::Scalar as Float>::from_f64(scalar(lane));
        }
    }
    L::from_array(out)
}
