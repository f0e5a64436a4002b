//! One point or box per lane, for code that already works in `wide` vectors. Each function
//! is the scalar method of the same name on [`Perlin`], lane by lane and bit for bit, computed
//! by the kernels of [`Backend::active`] on one block, or by the scalar core lane by lane where
//! that is faster for so few elements (with AVX2, whose lookups cost as much for 8 elements
//! as for its blocks of 32).

use inoise_core::Perlin;

use crate::backend::Backend;
use crate::batch::Batch;
use crate::lane::Lane;

/// The lanes as points, lane `i` the point of element `i`.
#[inline(always)]
fn elements<L: Lane, const D: usize>(p: [L; D]) -> [[L::Scalar; D]; 8] {
    let mut out = [[L::Scalar::default(); D]; 8];
    for (e, axis) in p.into_iter().enumerate() {
        for (o, x) in out.iter_mut().zip(axis.to_array().as_ref()) {
            o[e] = *x;
        }
    }
    out
}

/// `$f` (a batch function and the `Perlin` method of the same name) on the vector's lanes:
/// one block of the active backend's kernel where that pays for so few elements, else the
/// scalar core lane by lane, directly (the batch machinery costs more than it saves on 8).
macro_rules! run {
    ($perlin:expr, $f:ident, $a:expr) => {{
        let (perlin, a) = ($perlin, $a);
        let mut out = L::zeros();
        let active = Backend::active();
        let batch = Batch::with_backend(perlin, active).ok().filter(|_| active.takes_single_vectors());
        if let Some(batch) = batch {
            batch.$f(a.as_ref().get(..L::LANES).unwrap_or(&[]), out.as_mut());
        } else {
            for (o, x) in out.as_mut().iter_mut().zip(a.as_ref()) {
                *o = perlin.$f(*x);
            }
        }
        L::from_array(out)
    }};
    ($perlin:expr, $f:ident, $a:expr, $b:expr) => {{
        let (perlin, a, b) = ($perlin, $a, $b);
        let mut out = L::zeros();
        let active = Backend::active();
        let batch = Batch::with_backend(perlin, active).ok().filter(|_| active.takes_single_vectors());
        if let Some(batch) = batch {
            let n = L::LANES;
            batch.$f(a.as_ref().get(..n).unwrap_or(&[]), b.as_ref().get(..n).unwrap_or(&[]), out.as_mut());
        } else {
            for ((o, x), y) in out.as_mut().iter_mut().zip(a.as_ref()).zip(b.as_ref()) {
                *o = perlin.$f(*x, *y);
            }
        }
        L::from_array(out)
    }};
}

/// [`Perlin::noise1`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let v = lanes::noise1(&n, f64x4::from_array([0.25, 1.0, -3.5, 7.75])).to_array();
/// assert_eq!(v, [n.noise1(0.25), 0.0, n.noise1(-3.5), n.noise1(7.75)]);
/// ```
#[must_use]
#[inline]
pub fn noise1<L: Lane>(perlin: &Perlin, x: L) -> L {
    run!(perlin, noise1, x.to_array())
}

/// [`Perlin::noise2`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f32x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let x = f32x4::from_array([0.25, 1.5, -3.5, f32::NAN]);
/// let v = lanes::noise2(&n, [x, x]).to_array();
/// assert!(v[0] == n.noise2([0.25f32, 0.25]) && v[3].is_nan());
/// ```
#[must_use]
#[inline]
pub fn noise2<L: Lane>(perlin: &Perlin, p: [L; 2]) -> L {
    run!(perlin, noise2, elements(p))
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
    run!(perlin, noise3, elements(p))
}

/// [`Perlin::noise4`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let x = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let v = lanes::noise4(&n, [x, x, x, x]).to_array();
/// assert_eq!(v[2], n.noise4([0.3f64; 4]));
/// ```
#[must_use]
#[inline]
pub fn noise4<L: Lane>(perlin: &Perlin, p: [L; 4]) -> L {
    run!(perlin, noise4, elements(p))
}

/// [`Perlin::inoise1`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f64x4::from_array([0.25, 1.0, -3.5, 0.0]);
/// let hi = f64x4::from_array([0.5, 1.0, 300.0, 256.0]);
/// let v = lanes::inoise1(&n, lo, hi).to_array();
/// assert_eq!(v[2], n.inoise1(-3.5f64, 300.0)); // a long box: the scalar core's lane
/// ```
#[must_use]
#[inline]
pub fn inoise1<L: Lane>(perlin: &Perlin, lo: L, hi: L) -> L {
    run!(perlin, inoise1, lo.to_array(), hi.to_array())
}

/// [`Perlin::inoise2`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f32x8, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f32x8::from_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
/// let hi = lo + f32x8::splat(0.5);
/// let v = lanes::inoise2(&n, [lo, lo], [hi, hi]).to_array();
/// assert_eq!(v[0], n.inoise2([0.1f32, 0.1], [0.6, 0.6]));
/// ```
#[must_use]
#[inline]
pub fn inoise2<L: Lane>(perlin: &Perlin, lo: [L; 2], hi: [L; 2]) -> L {
    run!(perlin, inoise2, elements(lo), elements(hi))
}

/// [`Perlin::inoise3`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let hi = f64x4::from_array([0.6, 0.2, 9.3, 0.45]);
/// let v = lanes::inoise3(&n, [lo; 3], [hi; 3]).to_array();
/// assert_eq!(v[2], n.inoise3([0.3f64; 3], [9.3; 3]));
/// ```
#[must_use]
#[inline]
pub fn inoise3<L: Lane>(perlin: &Perlin, lo: [L; 3], hi: [L; 3]) -> L {
    run!(perlin, inoise3, elements(lo), elements(hi))
}

/// [`Perlin::inoise4`] per lane.
///
/// ```
/// use inoise_simd::{lanes, wide::f64x4, Lane};
/// let n = inoise_core::Perlin::improved();
/// let lo = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let hi = f64x4::from_array([0.6, 0.7, 0.8, 0.9]);
/// let v = lanes::inoise4(&n, [lo; 4], [hi; 4]).to_array();
/// assert_eq!(v[0], n.inoise4([0.1f64; 4], [0.6; 4]));
/// ```
#[must_use]
#[inline]
pub fn inoise4<L: Lane>(perlin: &Perlin, lo: [L; 4], hi: [L; 4]) -> L {
    run!(perlin, inoise4, elements(lo), elements(hi))
}
