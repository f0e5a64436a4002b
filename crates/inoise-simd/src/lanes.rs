//! One point or box per lane. Each function matches the scalar method of the same name on
//! [`Perlin`], lane by lane (see the crate docs for the tolerance).

use crate::boxes::box_mean;
use crate::lane::lane_f64;
use crate::lane::Lane;
use inoise_core::gradients::grad2;
use inoise_core::Perlin;
use wide::f64x4;

/// [`Perlin::noise1`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let v = lanes::noise1(&n, f64x4::from_array([0.25, 1.0, -3.5, 7.75])).to_array();
/// assert_eq!(v[1], 0.0);
/// assert!((v[2] - n.noise1(-3.5f64)).abs() < 1e-14);
/// ```
#[must_use]
#[inline]
pub fn noise1<L: Lane>(perlin: &Perlin, x: L) -> L {
    per_lane([x], [x], |p, _| perlin.noise1(p[0]))
}

/// [`Perlin::noise2`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f32x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let x = f32x4::from_array([0.25, 1.5, -3.5, f32::NAN]);
/// let v = lanes::noise2(&n, [x, x]).to_array();
/// assert!((v[0] - n.noise2([0.25f32, 0.25])).abs() < 1e-6 && v[3].is_nan());
/// ```
#[must_use]
#[inline]
pub fn noise2<L: Lane>(perlin: &Perlin, p: [L; 2]) -> L {
    per_lane(p, p, |q, _| perlin.noise2(q))
}

/// [`Perlin::noise3`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f32x8, Lane};
/// let n = inoise_core::Perlin::improved();
/// let h = f32x8::from_array([0.5; 8]);
/// assert_eq!(lanes::noise3(&n, [h, h, h]).to_array(), [-0.25; 8]);
/// ```
#[must_use]
#[inline]
pub fn noise3<L: Lane>(perlin: &Perlin, p: [L; 3]) -> L {
    per_lane(p, p, |q, _| perlin.noise3(q))
}

/// [`Perlin::noise4`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let x = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let v = lanes::noise4(&n, [x, x, x, x]).to_array();
/// assert!((v[2] - n.noise4([0.3f64; 4])).abs() < 1e-14);
/// ```
#[must_use]
#[inline]
pub fn noise4<L: Lane>(perlin: &Perlin, p: [L; 4]) -> L {
    per_lane(p, p, |q, _| perlin.noise4(q))
}

/// [`Perlin::inoise1`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f64x4::from_array([0.25, 1.0, -3.5, 0.0]);
/// let hi = f64x4::from_array([0.5, 1.0, 300.0, 256.0]);
/// let v = lanes::inoise1(&n, lo, hi).to_array();
/// assert!((v[2] - n.inoise1(-3.5f64, 300.0)).abs() < 1e-14); // a long box: scalar lane
/// ```
#[must_use]
#[inline]
pub fn inoise1<L: Lane>(perlin: &Perlin, lo: L, hi: L) -> L {
    per_lane([lo], [hi], |a, b| perlin.inoise1(a[0], b[0]))
}

/// [`Perlin::inoise2`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f32x8, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f32x8::from_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
/// let hi = lo + f32x8::splat(0.5);
/// let v = lanes::inoise2(&n, [lo, lo], [hi, hi]).to_array();
/// assert!((v[0] - n.inoise2([0.1f32, 0.1], [0.6, 0.6])).abs() < 1e-6);
/// ```
#[must_use]
#[inline]
pub fn inoise2<L: Lane>(perlin: &Perlin, lo: [L; 2], hi: [L; 2]) -> L {
    in_f64_lanes(lo, hi, |a, b| box_mean(perlin, a, b, grad2, |a, b| perlin.inoise2(a, b)))
}

/// Runs a kernel on `f64x4` lanes, four of `L`'s lanes at a time. Fades and box weights are
/// sums of polynomial terms up to ~15 in size, which `f32` arithmetic cannot hold to 1e-6
/// (measured: 1e-6 errors in 4D at |x| ≈ 5000); `f64` lanes can, and `f32` inputs widen
/// exactly.
#[inline(always)]
fn in_f64_lanes<L: Lane, const D: usize>(
    lo: [L; D],
    hi: [L; D],
    f: impl Fn([f64x4; D], [f64x4; D]) -> f64x4,
) -> L {
    let (l, h) = (lo.map(L::to_array), hi.map(L::to_array));
    let mut out = L::zeros();
    for (c, chunk) in out.as_mut().chunks_mut(4).enumerate() {
        let wide = |src: &[L::Array; D]| -> [f64x4; D] {
            core::array::from_fn(|e| f64x4::new(core::array::from_fn(|i| lane_f64::<L>(&src[e], 4 * c + i))))
        };
        let r = f(wide(&l), wide(&h)).to_array();
        for (o, v) in chunk.iter_mut().zip(r) {
            *o = inoise_core::Float::from_f64(v);
        }
    }
    L::from_array(out)
}

/// [`Perlin::inoise3`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let hi = f64x4::from_array([0.6, 0.2, 9.3, 0.45]);
/// let v = lanes::inoise3(&n, [lo; 3], [hi; 3]).to_array();
/// assert!((v[2] - n.inoise3([0.3f64; 3], [9.3; 3])).abs() < 1e-14);
/// ```
#[must_use]
#[inline]
pub fn inoise3<L: Lane>(perlin: &Perlin, lo: [L; 3], hi: [L; 3]) -> L {
    per_lane(lo, hi, |a, b| perlin.inoise3(a, b))
}

/// [`Perlin::inoise4`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let hi = f64x4::from_array([0.6, 0.7, 0.8, 0.9]);
/// let v = lanes::inoise4(&n, [lo; 4], [hi; 4]).to_array();
/// assert!((v[0] - n.inoise4([0.1f64; 4], [0.6; 4])).abs() < 1e-14);
/// ```
#[must_use]
#[inline]
pub fn inoise4<L: Lane>(perlin: &Perlin, lo: [L; 4], hi: [L; 4]) -> L {
    per_lane(lo, hi, |a, b| perlin.inoise4(a, b))
}

/// Each lane through the scalar core. For points in every dimension and for 3D and 4D boxes,
/// a vector kernel that hashes one lane at a time measured slower than the core itself (3D
/// points, `f32x8`, default build and native alike); the hash
/// lookups, not the arithmetic, are the cost. Batches of 64 use [`crate::batch`]'s block
/// kernel instead where the lookups vectorise.
#[inline(always)]
fn per_lane<L: Lane, const D: usize>(
    lo: [L; D],
    hi: [L; D],
    scalar: impl Fn([f64; D], [f64; D]) -> f64,
) -> L {
    crate::lane::fix_lanes(lo[0], 0, |lane| {
        let (l, h) = (lo.map(L::to_array), hi.map(L::to_array));
        let at = |v: &L::Array| crate::lane::lane_f64::<L>(v, lane);
        scalar(core::array::from_fn(|e| at(&l[e])), core::array::from_fn(|e| at(&h[e])))
    })
}
