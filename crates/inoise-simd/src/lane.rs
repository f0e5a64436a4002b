//! The lane types: `f32x4`, `f32x8`, `f64x4` and `f64x8` from `wide`, behind one sealed trait.

use wide::{f32x4, f32x8, f64x4, f64x8};

use crate::batch::BatchFloat;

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
/// Sealed. The [`lanes`](crate::lanes) functions run the active backend's kernels on the
/// lanes, and the scalar core on the lanes those leave (see the module docs); lanes never
/// interact.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{wide::f32x8, Lane};
/// let v = f32x8::from_array([0.5; 8]);
/// assert_eq!(v.to_array()[3], 0.5);
/// ```
pub trait Lane: sealed::Sealed + Copy {
    /// The element type.
    type Scalar: BatchFloat;
    /// `[Scalar; LANES]`.
    type Array: Copy + AsRef<[Self::Scalar]> + AsMut<[Self::Scalar]>;
    /// Number of lanes.
    const LANES: usize;
    /// From an array of lanes.
    fn from_array(a: Self::Array) -> Self;
    /// To an array of lanes.
    fn to_array(self) -> Self::Array;
    /// All lanes zero, as an array.
    #[doc(hidden)]
    fn zeros() -> Self::Array;
}

macro_rules! lane {
    ($v:ident, $s:ident, $n:literal) => {
        impl Lane for $v {
            type Scalar = $s;
            type Array = [$s; $n];
            const LANES: usize = $n;
            #[inline(always)]
            fn from_array(a: Self::Array) -> Self {
                <$v>::from(a)
            }
            #[inline(always)]
            fn to_array(self) -> Self::Array {
                $v::to_array(self)
            }
            #[inline(always)]
            fn zeros() -> Self::Array {
                [0.0; $n]
            }
        }
    };
}

lane!(f32x4, f32, 4);
lane!(f32x8, f32, 8);
lane!(f64x4, f64, 4);
lane!(f64x8, f64, 8);
