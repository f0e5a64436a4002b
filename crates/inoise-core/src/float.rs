//! The two float types the public API accepts.

pub(crate) mod sealed {
    /// What only this crate can implement, and the arithmetic it needs in the type itself.
    pub trait Sealed: Sized {
        /// `origin + step * (i as Self)`, each operation rounded in `Self` (a grid's point).
        fn grid_coordinate(origin: Self, step: Self, i: usize) -> Self;
    }
    impl Sealed for f32 {
        #[inline(always)]
        #[allow(clippy::cast_precision_loss)]
        fn grid_coordinate(origin: f32, step: f32, i: usize) -> f32 {
            origin + step * i as f32
        }
    }
    impl Sealed for f64 {
        #[inline(always)]
        #[allow(clippy::cast_precision_loss)]
        fn grid_coordinate(origin: f64, step: f64, i: usize) -> f64 {
            origin + step * i as f64
        }
    }
}

/// `f32` or `f64`: the coordinate and result type of every noise function.
///
/// Sealed: it cannot be implemented outside this crate. Every kernel computes in `f64`;
/// `f32` inputs are widened exactly and the result is rounded once to `f32`, so both
/// types see the same noise field and `f32` results are correctly rounded to within
/// the `f64` kernel's error.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::{Float, Perlin};
/// fn sample<T: Float>(p: [T; 3]) -> T {
///     Perlin::improved().noise3(p)
/// }
/// assert_eq!(sample([0.5f32, 0.5, 0.5]), -0.25f32);
/// assert_eq!(sample([0.5f64, 0.5, 0.5]), -0.25f64);
/// ```
pub trait Float: sealed::Sealed + Copy + PartialOrd {
    /// Widens (or keeps) the value as `f64`; exact for both types.
    fn to_f64(self) -> f64;
    /// Rounds an `f64` result to this type.
    fn from_f64(v: f64) -> Self;
}

impl Float for f64 {
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v
    }
}

impl Float for f32 {
    #[inline(always)]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn from_f64(v: f64) -> Self {
        v as f32
    }
}

/// Widens every coordinate of a point to `f64`. A plain loop: `<[T; N]>::map` is not
/// always inlined, and a call per coordinate costs as much as the noise itself.
#[inline(always)]
pub(crate) fn widen<T: Float, const D: usize>(p: [T; D]) -> [f64; D] {
    let mut out = [0.0; D];
    for (o, v) in out.iter_mut().zip(p) {
        *o = v.to_f64();
    }
    out
}
