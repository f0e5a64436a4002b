//! One point or box per lane, for code that already works in `wide` vectors. Each function
//! is the scalar method of the same name on [`Perlin`], lane by lane and bit for bit.
//!
//! Points go straight to the active backend's point kernel, one block holding the vector,
//! with no batch driver; on AVX2, whose 256-entry lookup costs as much for 8 elements as for
//! its blocks of 32, each element's corners are hashed on the scalar core instead
//! ([`kernel::noise_scalar_hashes`]). Boxes run one block of the active backend's batch
//! kernels, or the scalar core lane by lane where that is faster for so few elements (AVX2).

use inoise_core::kernel::{self, Job, Simd, Tables};
use inoise_core::{Fade, Float, Perlin};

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

/// The lanes' coordinates in `f64`, axis by axis.
#[inline(always)]
fn coordinates<L: Lane, const D: usize>(p: [L; D]) -> [[f64; 8]; D] {
    let mut out = [[0.0; 8]; D];
    for (o, axis) in out.iter_mut().zip(p) {
        for (x, v) in o.iter_mut().zip(axis.to_array().as_ref()) {
            *x = v.to_f64();
        }
    }
    out
}

/// The noise at the lanes' points: the kernel's values where `computed` has the lane's bit,
/// the scalar core's elsewhere.
#[inline(always)]
fn finish<L: Lane, const D: usize>(
    perlin: &Perlin,
    x: &[[f64; 8]; D],
    (values, computed): ([f64; 8], u64),
) -> L {
    let mut out = L::zeros();
    let all = (1 << L::LANES) - 1;
    if computed & all == all {
        // The usual case, as a loop the compiler vectorises.
        for (o, v) in out.as_mut().iter_mut().zip(values) {
            *o = L::Scalar::from_f64(v);
        }
        return L::from_array(out);
    }
    for (i, (o, v)) in out.as_mut().iter_mut().zip(values).enumerate() {
        let v = if computed >> i & 1 == 1 {
            v
        } else {
            let mut p = [0.0; D];
            for (pe, axis) in p.iter_mut().zip(x) {
                *pe = axis.get(i).copied().unwrap_or(0.0);
            }
            kernel::scalar_noise(perlin, p)
        };
        *o = L::Scalar::from_f64(v);
    }
    L::from_array(out)
}

/// The first `n` (at most 8) points `x` on the active backend's point kernel: the values,
/// and the bit mask of the elements computed. Not generic over the lane type, so the kernels
/// are compiled once, in this crate, whatever lane types its users call.
fn vector_noise<const D: usize>(perlin: &Perlin, x: &[[f64; 8]; D], n: usize) -> ([f64; 8], u64) {
    let mut out = ([0.0; 8], 0);
    // The kernels evaluate the plain field only (see `Tables`).
    if perlin.period().iter().take(D).all(|&p| p == 256) {
        let job =
            VectorPoints { perm: perlin.permutation(), fade: perlin.fade(), x, n, scalar_hashes: false };
        // Each backend's token, as `dispatch` would pick it, except that AVX2 takes its blocks
        // of 8 with the hashes on the scalar core (so its 32-element kernels are not compiled
        // for this job).
        match Backend::active() {
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => {
                if let Some(s) = crate::arch::avx2::Avx2Eight::new() {
                    out = s.run(VectorPoints { scalar_hashes: true, ..job });
                }
            }
            #[cfg(target_arch = "x86_64")]
            Backend::Avx512Vbmi => {
                if let Some(s) = crate::arch::avx512::Avx512Vbmi::new() {
                    out = s.run(job);
                }
            }
            #[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
            Backend::Neon => {
                if let Some(s) = crate::arch::neon::Neon::new() {
                    out = s.run(job);
                }
            }
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            Backend::Simd128 => {
                if let Some(s) = crate::arch::wasm::Simd128::new() {
                    out = s.run(job);
                }
            }
            _ => {}
        }
    }
    out
}

macro_rules! vector_noise_d {
    ($($name:ident: $d:literal),*) => {
        $(
            #[inline(never)]
            fn $name(perlin: &Perlin, x: &[[f64; 8]; $d], n: usize) -> ([f64; 8], u64) {
                vector_noise(perlin, x, n)
            }
        )*
    };
}
vector_noise_d!(vector_noise1: 1, vector_noise2: 2, vector_noise3: 3, vector_noise4: 4);

/// The point kernel on the first `n` points of `x`, one block, the field's tables prepared in
/// the same call.
struct VectorPoints<'a, 'x, const D: usize> {
    perm: &'a [u8; 256],
    fade: Fade,
    x: &'x [[f64; 8]; D],
    n: usize,
    scalar_hashes: bool,
}

impl<S: Simd, const D: usize> Job<S> for VectorPoints<'_, '_, D> {
    type Output = ([f64; 8], u64);
    #[inline(always)]
    fn run(self, s: S) -> ([f64; 8], u64) {
        let tables = Tables::<S, D>::new(s, self.perm, self.fade);
        let n = self.n.min(8);
        let mut x = [s.block(s.splat(0.0)); D];
        for (b, axis) in x.iter_mut().zip(self.x) {
            for (c, xs) in b.as_mut().iter_mut().zip(axis.get(..n).unwrap_or(axis).chunks(S::LANES)) {
                *c = s.load(xs);
            }
        }
        let chunks = n.div_ceil(S::LANES);
        let r = if self.scalar_hashes {
            kernel::noise_scalar_hashes::<S, D, 0>(s, &tables, &x, chunks)
        } else {
            kernel::noise::<S, D, 0>(s, &tables, &x, chunks)
        };
        let mut values = [0.0; 8];
        for (c, o) in r.value.as_ref().iter().zip(values.chunks_mut(S::LANES)) {
            s.store(*c, o);
        }
        (values, r.computed & ((1 << n) - 1))
    }
}

/// `$f` (a batch box function and the `Perlin` method of the same name) on the vectors'
/// lanes: one block of the active backend's kernel where that pays for so few elements, else
/// the scalar core lane by lane, directly (the batch machinery costs more than it saves on 8).
macro_rules! run {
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
    let x = coordinates([x]);
    finish::<L, 1>(perlin, &x, vector_noise1(perlin, &x, L::LANES))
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
    let x = coordinates(p);
    finish::<L, 2>(perlin, &x, vector_noise2(perlin, &x, L::LANES))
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
    let x = coordinates(p);
    finish::<L, 3>(perlin, &x, vector_noise3(perlin, &x, L::LANES))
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
    let x = coordinates(p);
    finish::<L, 4>(perlin, &x, vector_noise4(perlin, &x, L::LANES))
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
