//! The lane types: `f32x4`, `f32x8` and `f64x4` from `wide`, behind one sealed trait.

use core::ops::{Add, BitAnd, Mul, Sub};
use inoise_core::Float;
use wide::{f32x4, f32x8, f64x4, f64x8};

mod sealed {
    pub trait Sealed {}
    impl Sealed for wide::f32x4 {}
    impl Sealed for wide::f32x8 {}
    impl Sealed for wide::f64x4 {}
    impl Sealed for wide::f64x8 {}
}

/// A SIMD vector of 4 or 8 coordinates, one point or box per lane: `f32x4`, `f32x8`, `f64x4`,
/// `f64x8`.
///
/// Sealed. The vector kernels compute in `f64` lanes whatever the type (see the crate docs);
/// lanes never interact.
///
/// ```
/// use inoise_simd::{wide::f32x8, Lane};
/// let v = f32x8::from_array([0.5; 8]);
/// assert_eq!(v.to_array()[3], 0.5);
/// ```
pub trait Lane:
    sealed::Sealed + Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + BitAnd<Output = Self>
{
    /// The element type.
    type Scalar: Float;
    /// `[Scalar; LANES]`.
    type Array: Copy + AsRef<[Self::Scalar]> + AsMut<[Self::Scalar]>;
    /// Number of lanes.
    const LANES: usize;
    /// Below this magnitude every lane splits into cell and fraction exactly here; beyond
    /// it (and for NaN or ±∞) a lane takes the scalar core's path.
    #[doc(hidden)]
    const SMALL: f64;
    /// All lanes `v` (rounded to the element type).
    #[doc(hidden)]
    fn splat(v: f64) -> Self;
    /// From an array of lanes.
    fn from_array(a: Self::Array) -> Self;
    /// To an array of lanes.
    fn to_array(self) -> Self::Array;
    #[doc(hidden)]
    fn zeros() -> Self::Array;
    /// `floor`, exact for lanes with `|x| < SMALL`: round to an integer by adding and
    /// subtracting `1.5·2^p` (no libm call in any build), then step down where that rounded up.
    #[doc(hidden)]
    fn floor_small(self) -> Self;
    /// Lanes where `a > b` take `then`, others `other`.
    #[doc(hidden)]
    fn select_gt(a: Self, b: Self, then: Self, other: Self) -> Self;
    /// Lanes where `a == b` take `then`, others `other`.
    #[doc(hidden)]
    fn select_eq(a: Self, b: Self, then: Self, other: Self) -> Self;
    /// Bit `i` set where lane `i` of `self` is `≤` that of `o` (NaN: clear).
    #[doc(hidden)]
    fn le_mask(self, o: Self) -> u32;
    /// Bit `i` set where lane `i` is finite with `|x| < SMALL`.
    #[doc(hidden)]
    fn small_mask(self) -> u32;
    #[doc(hidden)]
    fn min(self, o: Self) -> Self;
    #[doc(hidden)]
    fn max(self, o: Self) -> Self;
    #[doc(hidden)]
    fn div(self, o: Self) -> Self;
}

macro_rules! lane {
    ($v:ident, $s:ident, $n:literal, $magic:expr, $small:expr) => {
        impl Lane for $v {
            type Scalar = $s;
            type Array = [$s; $n];
            const LANES: usize = $n;
            const SMALL: f64 = $small;
            #[inline(always)]
            fn splat(v: f64) -> Self {
                $v::splat(<$s as Float>::from_f64(v))
            }
            #[inline(always)]
            fn from_array(a: Self::Array) -> Self {
                $v::new(a)
            }
            #[inline(always)]
            fn to_array(self) -> Self::Array {
                $v::to_array(self)
            }
            #[inline(always)]
            fn zeros() -> Self::Array {
                [0.0; $n]
            }
            #[inline(always)]
            fn floor_small(self) -> Self {
                let magic = $v::splat($magic);
                let r = (self + magic) - magic;
                r - (r.simd_gt(self) & $v::splat(1.0))
            }
            #[inline(always)]
            fn select_gt(a: Self, b: Self, then: Self, other: Self) -> Self {
                a.simd_gt(b).select(then, other)
            }
            #[inline(always)]
            fn select_eq(a: Self, b: Self, then: Self, other: Self) -> Self {
                a.simd_eq(b).select(then, other)
            }
            #[inline(always)]
            fn small_mask(self) -> u32 {
                // NaN compares false, so NaN lanes are not small.
                self.abs().simd_lt($v::splat(<$s as Float>::from_f64($small))).to_bitmask() as u32
            }
            #[inline(always)]
            fn le_mask(self, o: Self) -> u32 {
                self.simd_le(o).to_bitmask() as u32
            }
            #[inline(always)]
            fn min(self, o: Self) -> Self {
                $v::min(self, o)
            }
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                $v::max(self, o)
            }
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                self / o
            }
        }
    };
}

lane!(f32x4, f32, 4, 12_582_912.0, 4_194_304.0);
lane!(f32x8, f32, 8, 12_582_912.0, 4_194_304.0);
lane!(f64x4, f64, 4, 6_755_399_441_055_744.0, 2_251_799_813_685_248.0);
lane!(f64x8, f64, 8, 6_755_399_441_055_744.0, 2_251_799_813_685_248.0);

/// Lane `i` of `v` as `f64`.
#[inline(always)]
pub(crate) fn lane_f64<L: Lane>(v: &L::Array, i: usize) -> f64 {
    v.as_ref().get(i).map_or(f64::NAN, |x| x.to_f64())
}

/// The residue mod 256 of each lane of an integer-valued vector (exact for `|x| < SMALL`).
#[inline(always)]
pub(crate) fn residues<L: Lane>(cell: L) -> [u8; 16] {
    let q = (cell * L::splat(1.0 / 256.0)).floor_small();
    let r = (cell - q * L::splat(256.0)).to_array();
    let mut out = [0u8; 16];
    for (o, v) in out.iter_mut().zip(r.as_ref()) {
        // In [0, 256) for small lanes; other lanes are recomputed by the scalar core.
        *o = v.to_f64() as u8;
    }
    out
}

/// The gradients at the `K^D` lattice points `residue_e + 0..K` of every axis, hashed one lane
/// at a time (the lookups cannot be vectorised), in order with the last axis fastest. `M` is
/// the capacity, at least `K^D`.
#[inline(always)]
pub(crate) fn gather_gradients<L: Lane, const D: usize, const K: u8, const M: usize>(
    perm: &[u8; 256],
    res: &[[u8; 16]; D],
    grad: impl Fn(u8) -> [f64; D],
) -> [[L::Array; D]; M] {
    let points = usize::from(K).pow(D as u32);
    let mut g = [[L::zeros(); D]; M];
    for lane in 0..L::LANES {
        let mut hashes = [0u8; M];
        let mut count = 1;
        for r in res {
            for j in (0..count).rev() {
                let prefix = hashes[j];
                for k in (0..K).rev() {
                    hashes[usize::from(K) * j + usize::from(k)] =
                        perm[usize::from(prefix.wrapping_add(r[lane]).wrapping_add(k))];
                }
            }
            count *= usize::from(K);
        }
        for (gc, &h) in g.iter_mut().zip(&hashes).take(points) {
            for (gk, v) in gc.iter_mut().zip(grad(h)) {
                if let Some(slot) = gk.as_mut().get_mut(lane) {
                    *slot = <L::Scalar as Float>::from_f64(v);
                }
            }
        }
    }
    g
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
