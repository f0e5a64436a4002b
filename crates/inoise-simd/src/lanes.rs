//! One point or box per lane, for code that already works in `wide` vectors. Each function
//! is the scalar method of the same name on [`Perlin`], lane by lane and bit for bit.
//!
//! The lanes go straight to the active backend's point or box kernel, one block holding the
//! vector, with no batch driver. On AVX2, whose 256-entry lookup costs as much for 8 elements
//! as for its blocks of 32, that block holds 8 elements and the lookups are scalar: the points'
//! corners are hashed on the scalar core ([`kernel::noise_scalar_hashes`]), the boxes' lattice
//! points looked up byte by byte. The elements a kernel leaves (non-finite or huge
//! coordinates, boxes crossing two lattice lines) and every lane of a field periodic on one of
//! the used axes take the scalar core.

use inoise_core::kernel::{self, Job, Simd, Tables};
use inoise_core::{Fade, Float, Perlin, Single};
use wide::f32x8;

use crate::backend::Backend;
use crate::lane::Lane;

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

/// Element `i` of lanes `x`.
#[inline(always)]
fn element<const D: usize>(x: &[[f64; 8]; D], i: usize) -> [f64; D] {
    let mut p = [0.0; D];
    for (pe, axis) in p.iter_mut().zip(x) {
        *pe = axis.get(i).copied().unwrap_or(0.0);
    }
    p
}

/// What a vector's kernel call gave: the values, and the bit masks of the elements computed
/// and of the boxes of zero width (whose mean is the point value).
type VectorResult = ([f64; 8], u64, u64);

/// The noise at the lanes' points (`hi` `None`) or the means over their boxes: the kernel's
/// values where `computed` has the lane's bit, the scalar core's elsewhere.
#[inline(always)]
fn finish<L: Lane, const D: usize>(
    perlin: &Perlin,
    lo: &[[f64; 8]; D],
    hi: Option<&[[f64; 8]; D]>,
    (values, computed, degenerate): VectorResult,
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
        let v = match hi {
            _ if computed >> i & 1 == 1 => v,
            Some(hi) if degenerate >> i & 1 == 0 => {
                kernel::scalar_box_mean_left(perlin, element(lo, i), element(hi, i))
            }
            // A point, or a box of zero width on every axis: the point value, bit for bit.
            _ => kernel::scalar_noise(perlin, element(lo, i)),
        };
        *o = L::Scalar::from_f64(v);
    }
    L::from_array(out)
}

/// The first `n` (at most 8) points `lo` or, `BOXES`, boxes `lo`–`hi` on the active
/// backend's kernel. Not generic over the lane type (its callers below are not), so the
/// kernels are compiled once, in this crate, whatever lane types its users call.
fn vector<const D: usize, const BOXES: bool>(
    perlin: &Perlin,
    lo: &[[f64; 8]; D],
    hi: &[[f64; 8]; D],
    n: usize,
) -> VectorResult {
    let mut out = ([0.0; 8], 0, 0);
    // The kernels evaluate the plain field only (see `Tables`).
    if perlin.period().iter().take(D).all(|&p| p == 256) {
        let job = VectorJob::<D, BOXES> { perm: perlin.permutation(), fade: perlin.fade(), lo, hi, n };
        // Each backend's token, as `dispatch` would pick it, except that AVX2 takes its blocks
        // of 8 with scalar lookups (so its 32-element kernels are not compiled for this job).
        match Backend::active() {
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => {
                if let Some(s) = crate::arch::avx2::Avx2Eight::new() {
                    out = s.run(job);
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

macro_rules! vector_d {
    ($($points:ident, $boxes:ident: $d:literal;)*) => {
        $(
            #[inline(never)]
            fn $points(perlin: &Perlin, x: &[[f64; 8]; $d], n: usize) -> VectorResult {
                vector::<$d, false>(perlin, x, x, n)
            }
            #[inline(never)]
            fn $boxes(perlin: &Perlin, lo: &[[f64; 8]; $d], hi: &[[f64; 8]; $d], n: usize) -> VectorResult {
                vector::<$d, true>(perlin, lo, hi, n)
            }
        )*
    };
}
vector_d!(
    vector_noise1, vector_box1: 1;
    vector_noise2, vector_box2: 2;
    vector_noise3, vector_box3: 3;
    vector_noise4, vector_box4: 4;
);

/// The point (or, `BOXES`, box) kernel on the first `n` elements, one block, the field's
/// tables prepared in the same call; `hi` is read for boxes only.
struct VectorJob<'a, 'x, const D: usize, const BOXES: bool> {
    perm: &'a [u8; 256],
    fade: Fade,
    lo: &'x [[f64; 8]; D],
    hi: &'x [[f64; 8]; D],
    n: usize,
}

/// The first `n` elements of lanes `x` as blocks.
#[inline(always)]
fn blocks<S: Simd, const D: usize>(s: S, x: &[[f64; 8]; D], n: usize) -> [S::Block; D] {
    let mut out = [s.block(s.splat(0.0)); D];
    for (b, axis) in out.iter_mut().zip(x) {
        for (c, xs) in b.as_mut().iter_mut().zip(axis.get(..n).unwrap_or(axis).chunks(S::LANES)) {
            *c = s.load(xs);
        }
    }
    out
}

impl<S: Simd, const D: usize, const BOXES: bool> Job<S> for VectorJob<'_, '_, D, BOXES> {
    type Output = VectorResult;
    #[inline(always)]
    fn run(self, s: S) -> VectorResult {
        let tables = Tables::<S, D>::new(s, self.perm, self.fade);
        let n = self.n.min(8);
        let chunks = n.div_ceil(S::LANES);
        let lo = blocks(s, self.lo, n);
        // A block of one vector (AVX2's `Avx2Eight`) hashes its points' corners on the scalar
        // core; wider blocks keep the backend's lookups.
        let r = if BOXES {
            kernel::box_mean::<S, D, 0>(s, &tables, &lo, &blocks(s, self.hi, n), chunks)
        } else if S::LANES * S::CHUNKS <= 8 {
            kernel::noise_scalar_hashes::<S, D, 0>(s, &tables, &lo, chunks)
        } else {
            kernel::noise::<S, D, 0>(s, &tables, &lo, chunks)
        };
        let mut values = [0.0; 8];
        for (c, o) in r.value.as_ref().iter().zip(values.chunks_mut(S::LANES)) {
            s.store(*c, o);
        }
        let mask = (1 << n) - 1;
        (values, r.computed & mask, r.degenerate & mask)
    }
}

/// [`Perlin::noise1`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f64x4, Lane};
/// let n = inoise::Perlin::improved();
/// let v = lanes::noise1(&n, f64x4::from_array([0.25, 1.0, -3.5, 7.75])).to_array();
/// assert_eq!(v, [n.noise1(0.25), 0.0, n.noise1(-3.5), n.noise1(7.75)]);
/// ```
#[must_use]
#[inline]
pub fn noise1<L: Lane>(perlin: &Perlin, x: L) -> L {
    let x = coordinates([x]);
    finish::<L, 1>(perlin, &x, None, vector_noise1(perlin, &x, L::LANES))
}

/// [`Perlin::noise2`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x4, Lane};
/// let n = inoise::Perlin::improved();
/// let x = f32x4::from_array([0.25, 1.5, -3.5, f32::NAN]);
/// let v = lanes::noise2(&n, [x, x]).to_array();
/// assert!(v[0] == n.noise2([0.25f32, 0.25]) && v[3].is_nan());
/// ```
#[must_use]
#[inline]
pub fn noise2<L: Lane>(perlin: &Perlin, p: [L; 2]) -> L {
    let x = coordinates(p);
    finish::<L, 2>(perlin, &x, None, vector_noise2(perlin, &x, L::LANES))
}

/// [`Perlin::noise3`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x8, Lane};
/// let n = inoise::Perlin::improved();
/// let h = f32x8::from_array([0.5; 8]);
/// assert_eq!(lanes::noise3(&n, [h, h, h]).to_array(), [-0.25; 8]);
/// ```
#[must_use]
#[inline]
pub fn noise3<L: Lane>(perlin: &Perlin, p: [L; 3]) -> L {
    let x = coordinates(p);
    finish::<L, 3>(perlin, &x, None, vector_noise3(perlin, &x, L::LANES))
}

/// [`Perlin::noise4`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f64x4, Lane};
/// let n = inoise::Perlin::improved();
/// let x = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let v = lanes::noise4(&n, [x, x, x, x]).to_array();
/// assert_eq!(v[2], n.noise4([0.3f64; 4]));
/// ```
#[must_use]
#[inline]
pub fn noise4<L: Lane>(perlin: &Perlin, p: [L; 4]) -> L {
    let x = coordinates(p);
    finish::<L, 4>(perlin, &x, None, vector_noise4(perlin, &x, L::LANES))
}

/// [`Perlin::inoise1`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f64x4, Lane};
/// let n = inoise::Perlin::improved();
/// let lo = f64x4::from_array([0.25, 1.0, -3.5, 0.0]);
/// let hi = f64x4::from_array([0.5, 1.0, 300.0, 256.0]);
/// let v = lanes::inoise1(&n, lo, hi).to_array();
/// assert_eq!(v[2], n.inoise1(-3.5f64, 300.0)); // a long box: the scalar core's lane
/// ```
#[must_use]
#[inline]
pub fn inoise1<L: Lane>(perlin: &Perlin, lo: L, hi: L) -> L {
    let (lo, hi) = (coordinates([lo]), coordinates([hi]));
    finish::<L, 1>(perlin, &lo, Some(&hi), vector_box1(perlin, &lo, &hi, L::LANES))
}

/// [`Perlin::inoise2`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x8, Lane};
/// let n = inoise::Perlin::improved();
/// let lo = f32x8::from_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
/// let hi = lo + f32x8::splat(0.5);
/// let v = lanes::inoise2(&n, [lo, lo], [hi, hi]).to_array();
/// assert_eq!(v[0], n.inoise2([0.1f32, 0.1], [0.6, 0.6]));
/// ```
#[must_use]
#[inline]
pub fn inoise2<L: Lane>(perlin: &Perlin, lo: [L; 2], hi: [L; 2]) -> L {
    let (lo, hi) = (coordinates(lo), coordinates(hi));
    finish::<L, 2>(perlin, &lo, Some(&hi), vector_box2(perlin, &lo, &hi, L::LANES))
}

/// [`Perlin::inoise3`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f64x4, Lane};
/// let n = inoise::Perlin::improved();
/// let lo = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let hi = f64x4::from_array([0.6, 0.2, 9.3, 0.45]);
/// let v = lanes::inoise3(&n, [lo; 3], [hi; 3]).to_array();
/// assert_eq!(v[2], n.inoise3([0.3f64; 3], [9.3; 3]));
/// ```
#[must_use]
#[inline]
pub fn inoise3<L: Lane>(perlin: &Perlin, lo: [L; 3], hi: [L; 3]) -> L {
    let (lo, hi) = (coordinates(lo), coordinates(hi));
    finish::<L, 3>(perlin, &lo, Some(&hi), vector_box3(perlin, &lo, &hi, L::LANES))
}

/// [`Perlin::inoise4`] per lane.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f64x4, Lane};
/// let n = inoise::Perlin::improved();
/// let lo = f64x4::from_array([0.1, 0.2, 0.3, 0.4]);
/// let hi = f64x4::from_array([0.6, 0.7, 0.8, 0.9]);
/// let v = lanes::inoise4(&n, [lo; 4], [hi; 4]).to_array();
/// assert_eq!(v[0], n.inoise4([0.1f64; 4], [0.6; 4]));
/// ```
#[must_use]
#[inline]
pub fn inoise4<L: Lane>(perlin: &Perlin, lo: [L; 4], hi: [L; 4]) -> L {
    let (lo, hi) = (coordinates(lo), coordinates(hi));
    finish::<L, 4>(perlin, &lo, Some(&hi), vector_box4(perlin, &lo, &hi, L::LANES))
}

/// The `f32` evaluation's point kernel ([`Single`]) on eight points: on the `avx2` and
/// `avx512vbmi` backends the eight `f32` lanes at once ([`single_run`]), their values and the mask
/// of the lanes computed; elsewhere, and for fields periodic on one of the used axes, `None`
/// (the caller's scalar loop computes every lane).
fn single_vector<const D: usize>(single: &Single, x: &[[f32; 8]; D]) -> Option<([f32; 8], u64)> {
    let perlin = single.perlin();
    #[cfg(target_arch = "x86_64")]
    if perlin.period().iter().take(D).all(|&p| p == 256) {
        let job = SingleJob::<D> { perm: perlin.permutation(), fade: perlin.fade(), x };
        return single_run(job);
    }
    let _ = (perlin, x);
    None
}

#[cfg(target_arch = "x86_64")]
use crate::arch::avx2::{Avx2Single, Lookups};

/// `job` on the active backend's eight-lane `f32` backend: [`Avx2Single`] with VBMI's
/// lookups on the `avx512vbmi` backend, byte by byte on `avx2`; `None` on the others.
#[cfg(target_arch = "x86_64")]
fn single_run<J>(job: J) -> Option<([f32; 8], u64)>
where
    J: Job<Avx2Single, Output = ([f32; 8], u64)>
        + Job<Avx2Single<crate::arch::avx2::Vbmi>, Output = ([f32; 8], u64)>,
{
    match Backend::active() {
        Backend::Avx512Vbmi => {
            if let Some(s) = Avx2Single::vbmi() {
                return Some(s.run(job));
            }
            Avx2Single::new().map(|s| s.run(job))
        }
        Backend::Avx2 => Avx2Single::new().map(|s| s.run(job)),
        _ => None,
    }
}

/// The `f32` point kernel on one vector of [`Avx2Single`], its
/// corners hashed on the scalar core.
#[cfg(target_arch = "x86_64")]
struct SingleJob<'a, 'x, const D: usize> {
    perm: &'a [u8; 256],
    fade: Fade,
    x: &'x [[f32; 8]; D],
}

#[cfg(target_arch = "x86_64")]
impl<L: Lookups, const D: usize> Job<Avx2Single<L>> for SingleJob<'_, '_, D> {
    type Output = ([f32; 8], u64);
    #[inline(always)]
    fn run(self, s: Avx2Single<L>) -> Self::Output {
        let tables = Tables::<_, D>::new(s, self.perm, self.fade);
        let x = self.x.map(|axis| s.lanes(&axis));
        // VBMI's lookups cost as little for eight bytes as the scalar hashes.
        let r = if L::VBMI {
            kernel::noise::<_, D, 0>(s, &tables, &x, 1)
        } else {
            kernel::noise_scalar_hashes::<_, D, 0>(s, &tables, &x, 1)
        };
        (s.to_array(r.value), r.computed & 0xff)
    }
}

/// The `f32` evaluation's small-box kernel ([`Single::inoise2`]) on eight boxes, as
/// [`single_vector`]: the lanes computed (at most one lattice line crossed per axis, not of
/// zero width) and their mask; `None` where the vector kernel does not run.
fn single_box_vector<const D: usize>(
    single: &Single,
    lo: &[[f32; 8]; D],
    hi: &[[f32; 8]; D],
) -> Option<([f32; 8], u64)> {
    let perlin = single.perlin();
    #[cfg(target_arch = "x86_64")]
    if perlin.period().iter().take(D).all(|&p| p == 256) {
        return single_run(SingleBoxJob::<D> { perm: perlin.permutation(), fade: perlin.fade(), lo, hi });
    }
    let _ = (perlin, lo, hi);
    None
}

/// The `f32` small-box kernel on one vector of [`Avx2Single`].
#[cfg(target_arch = "x86_64")]
struct SingleBoxJob<'a, 'x, const D: usize> {
    perm: &'a [u8; 256],
    fade: Fade,
    lo: &'x [[f32; 8]; D],
    hi: &'x [[f32; 8]; D],
}

#[cfg(target_arch = "x86_64")]
impl<L: Lookups, const D: usize> Job<Avx2Single<L>> for SingleBoxJob<'_, '_, D> {
    type Output = ([f32; 8], u64);
    #[inline(always)]
    fn run(self, s: Avx2Single<L>) -> Self::Output {
        let tables = Tables::<_, D>::new(s, self.perm, self.fade);
        let lo = self.lo.map(|axis| s.lanes(&axis));
        let hi = self.hi.map(|axis| s.lanes(&axis));
        let r = kernel::box_mean::<_, D, 0>(s, &tables, &lo, &hi, 1);
        (s.to_array(r.value), r.computed & 0xff)
    }
}

/// The eight lanes of `p` as arrays.
#[inline(always)]
fn single_lanes<const D: usize>(p: [f32x8; D]) -> [[f32; 8]; D] {
    p.map(|v| v.to_array())
}

/// The vector kernel's lanes where it computed them, `scalar`'s elsewhere.
#[inline(always)]
fn single_finish(vector: Option<([f32; 8], u64)>, scalar: impl Fn(usize) -> f32) -> f32x8 {
    let (values, computed) = vector.unwrap_or(([0.0; 8], 0));
    if computed == 0xff {
        return f32x8::from(values);
    }
    let mut out = values;
    for (i, o) in out.iter_mut().enumerate() {
        if computed >> i & 1 == 0 {
            *o = scalar(i);
        }
    }
    f32x8::from(out)
}

/// [`Single::noise2`] per lane: the `f32` evaluation, its bits, eight points at a time on
/// AVX2.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x8};
/// let single = inoise::Perlin::improved().single();
/// let x = f32x8::from([0.25, 1.5, -3.5, f32::NAN, 7.0, 1e9, 0.5, 2.75]);
/// let v = lanes::single_noise2(&single, [x, x]).to_array();
/// assert_eq!(v[0].to_bits(), single.noise2([0.25, 0.25]).to_bits());
/// assert!(v[3].is_nan());
/// ```
#[must_use]
#[inline]
pub fn single_noise2(single: &Single, p: [f32x8; 2]) -> f32x8 {
    let a = single_lanes(p);
    single_finish(single_vector::<2>(single, &a), |i| single.noise2([a[0][i], a[1][i]]))
}

/// [`Single::noise3`] per lane: the `f32` evaluation, its bits, eight points at a time on
/// AVX2.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x8};
/// let single = inoise::Perlin::improved().single();
/// let h = f32x8::from([0.5; 8]);
/// assert_eq!(lanes::single_noise3(&single, [h, h, h]).to_array(), [-0.25; 8]);
/// ```
#[must_use]
#[inline]
pub fn single_noise3(single: &Single, p: [f32x8; 3]) -> f32x8 {
    let a = single_lanes(p);
    single_finish(single_vector::<3>(single, &a), |i| single.noise3([a[0][i], a[1][i], a[2][i]]))
}

/// [`Single::inoise2`] per lane: the `f32` evaluation's box means, their bits, eight boxes
/// at a time on AVX2 (boxes crossing at most one lattice line per axis; the others, and
/// boxes of zero width, through [`Single::inoise2`] lane by lane).
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x8};
/// let single = inoise::Perlin::improved().single();
/// let lo = f32x8::from([0.25, 1.5, -3.5, f32::NAN, 7.0, 1e9, 0.5, 2.75]);
/// let hi = lo + f32x8::from([0.5, 0.25, 3.0, 0.5, 0.0, 1.0, 0.125, 1e-3]);
/// let v = lanes::single_inoise2(&single, [lo, lo], [hi, hi]).to_array();
/// assert_eq!(v[0].to_bits(), single.inoise2([0.25, 0.25], [0.75, 0.75]).to_bits());
/// assert_eq!(v[2].to_bits(), single.inoise2([-3.5, -3.5], [-0.5, -0.5]).to_bits());
/// assert!(v[3].is_nan());
/// ```
#[must_use]
#[inline]
pub fn single_inoise2(single: &Single, lo: [f32x8; 2], hi: [f32x8; 2]) -> f32x8 {
    let (l, h) = (single_lanes(lo), single_lanes(hi));
    single_finish(single_box_vector::<2>(single, &l, &h), |i| {
        single.inoise2([l[0][i], l[1][i]], [h[0][i], h[1][i]])
    })
}

/// [`Single::inoise3`] per lane, as [`single_inoise2`] in 2D.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{lanes, wide::f32x8};
/// let single = inoise::Perlin::improved().single();
/// let lo = f32x8::from([0.25, 1.5, -3.5, 0.0, 7.0, 1e9, 0.5, 2.75]);
/// let hi = lo + f32x8::from([0.5; 8]);
/// let v = lanes::single_inoise3(&single, [lo; 3], [hi; 3]).to_array();
/// assert_eq!(v[1].to_bits(), single.inoise3([1.5; 3], [2.0; 3]).to_bits());
/// ```
#[must_use]
#[inline]
pub fn single_inoise3(single: &Single, lo: [f32x8; 3], hi: [f32x8; 3]) -> f32x8 {
    let (l, h) = (single_lanes(lo), single_lanes(hi));
    single_finish(single_box_vector::<3>(single, &l, &h), |i| {
        single.inoise3([l[0][i], l[1][i], l[2][i]], [h[0][i], h[1][i], h[2][i]])
    })
}
