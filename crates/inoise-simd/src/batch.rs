//! Noise, box means and fBm over slices of `f32` or `f64`, any length, no allocation, on the
//! best backend this CPU supports ([`Backend::active`]) or one you choose ([`Batch`]). Every
//! backend gives the scalar core's results bit for bit. Each function checks its slices'
//! lengths before it writes anything and returns [`LengthError`] if they differ; it never
//! panics.
//!
//! Elements run a block at a time through the core's kernels (32 elements with AVX2, 64
//! with AVX-512 VBMI, 16 with NEON); the elements a kernel leaves, boxes crossing two or more
//! lattice lines on some axis and huge or non-finite inputs, take the scalar core (with its
//! prefix-sum tables). fBm (`fbm1..4`, `ifbm1..4`) goes octave by octave through the same
//! kernels and sums the octaves in the scalar `Fbm`'s order.

pub(crate) mod entry;
mod footprint;
mod single;

pub use footprint::{
    ifbm2_footprint, ifbm2_footprint_deriv, ifbm3_footprint, inoise2_footprint, inoise2_footprint_deriv,
    inoise3_footprint,
};

use inoise_core::{Fbm, Float, LengthError, Perlin};

use crate::backend::{Backend, Unsupported};

/// `f32` or `f64`: the element type of the batch functions.
pub trait BatchFloat: Float + entry::Entry + entry::GridEntry + Default + Send + Sync {}

impl BatchFloat for f32 {}
impl BatchFloat for f64 {}

/// The batch functions on one field and one backend, for code that must not depend on the
/// process's choice ([`Backend::active`], which `INOISE_SIMD` can override): the methods of
/// `Batch<Perlin>` are the free functions `noise1..4` and `inoise1..4`, those of `Batch<Fbm>`
/// the free functions `fbm1..4` and `ifbm1..4`, with the same results.
///
/// ```
/// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
/// use inoise::simd::{Backend, Batch};
/// let n = inoise::Perlin::improved();
/// let pts = [[0.5f64, 0.5, 0.5], [1.25, 2.5, -3.75]];
/// let mut fast = [0.0; 2];
/// Batch::new(&n).noise3(&pts, &mut fast)?;
/// let mut plain = [0.0; 2];
/// Batch::with_backend(&n, Backend::Scalar)?.noise3(&pts, &mut plain)?;
/// assert_eq!(fast, plain);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a, F = Perlin> {
    pub(crate) field: &'a F,
    pub(crate) backend: Backend,
}

impl<'a, F> Batch<'a, F> {
    /// Batches on `field` with [`Backend::active`].
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// let n = inoise::Perlin::improved();
    /// assert_eq!(inoise::simd::Batch::new(&n).backend(), inoise::simd::Backend::active());
    /// ```
    #[must_use]
    pub fn new(field: &'a F) -> Self {
        Self { field, backend: Backend::active() }
    }

    /// Batches on `field` with `backend`.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// use inoise::simd::{Backend, Batch};
    /// let n = inoise::Perlin::improved();
    /// assert_eq!(Batch::with_backend(&n, Backend::Scalar)?.backend(), Backend::Scalar);
    /// # Ok::<(), inoise::simd::Unsupported>(())
    /// ```
    ///
    /// # Errors
    /// [`Unsupported`] if this CPU or build cannot run `backend`.
    pub fn with_backend(field: &'a F, backend: Backend) -> Result<Self, Unsupported> {
        if backend.is_supported() { Ok(Self { field, backend }) } else { Err(Unsupported(backend)) }
    }

    /// The backend these batches run on.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// let n = inoise::Perlin::improved();
    /// assert!(inoise::simd::Batch::new(&n).backend().is_supported());
    /// ```
    #[must_use]
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The field.
    ///
    /// ```
    /// # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
    /// let n = inoise::Perlin::classic();
    /// assert_eq!(inoise::simd::Batch::new(&n).field(), &n);
    /// ```
    #[must_use]
    pub fn field(&self) -> &'a F {
        self.field
    }
}

/// The derivative batch methods of `Batch<$field>` and the free functions that call them,
/// for a `Perlin` or an `Fbm`: `$what` says whose bits the results are.
macro_rules! slope_batches {
    ($field:ident, $what:literal; $(($noise:ident, $inoise:ident, $d:literal, $pt:ty, $gt:ty, $example:literal, $box_example:literal)),* $(,)?) => {
        impl Batch<'_, $field> {
            $(
                #[doc = concat!("[`", stringify!($field), "::", stringify!($noise), "`] of every `input[i]`: the value into `values[i]`, the gradient into `grads[i]`, ", $what, ".\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `values` or `grads` is not as long as `input` (nothing is written).")]
                pub fn $noise<T: BatchFloat>(&self, input: &[$pt], values: &mut [T], grads: &mut [$gt]) -> Result<(), LengthError> {
                    LengthError::check("values", input.len(), values.len())?;
                    LengthError::check("grads", input.len(), grads.len())?;
                    T::$noise(self.backend, self.field, input, values, grads);
                    Ok(())
                }

                #[doc = concat!("[`", stringify!($field), "::", stringify!($inoise), "`] of every box `[lo[i], hi[i]]`: the mean into `values[i]`, its gradient into `grads[i]`, ", $what, ".\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $box_example, "\n```\n\n# Errors\n[`LengthError`] if `hi`, `values` or `grads` is not as long as `lo` (nothing is written).")]
                pub fn $inoise<T: BatchFloat>(&self, lo: &[$pt], hi: &[$pt], values: &mut [T], grads: &mut [$gt]) -> Result<(), LengthError> {
                    check_boxes(lo.len(), hi.len())?;
                    LengthError::check("values", lo.len(), values.len())?;
                    LengthError::check("grads", lo.len(), grads.len())?;
                    T::$inoise(self.backend, self.field, lo, hi, values, grads);
                    Ok(())
                }
            )*
        }

        $(
            #[doc = concat!("[`", stringify!($field), "::", stringify!($noise), "`] of every `input[i]` into `values[i]` and `grads[i]`, on [`Backend::active`].\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `values` or `grads` is not as long as `input` (nothing is written).")]
            pub fn $noise<T: BatchFloat>(field: &$field, input: &[$pt], values: &mut [T], grads: &mut [$gt]) -> Result<(), LengthError> {
                Batch::new(field).$noise(input, values, grads)
            }

            #[doc = concat!("[`", stringify!($field), "::", stringify!($inoise), "`] of every box `[lo[i], hi[i]]` into `values[i]` and `grads[i]`, on [`Backend::active`].\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $box_example, "\n```\n\n# Errors\n[`LengthError`] if `hi`, `values` or `grads` is not as long as `lo` (nothing is written).")]
            pub fn $inoise<T: BatchFloat>(field: &$field, lo: &[$pt], hi: &[$pt], values: &mut [T], grads: &mut [$gt]) -> Result<(), LengthError> {
                Batch::new(field).$inoise(lo, hi, values, grads)
            }
        )*
    };
}

slope_batches!(Perlin, "the scalar core's bits";
    (noise1_deriv, inoise1_deriv, 1, T, T,
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 2], [0.0f64; 2]);\ninoise_simd::batch::noise1_deriv(&n, &[0.5, 2.25], &mut v, &mut g)?;\nassert_eq!((v[1], g[1]), n.noise1_deriv(2.25));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 1], [0.0f64; 1]);\ninoise_simd::batch::inoise1_deriv(&n, &[0.25], &[1.5], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.inoise1_deriv(0.25, 1.5));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (noise2_deriv, inoise2_deriv, 2, [T; 2], [T; 2],
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f32; 1], [[0.0f32; 2]; 1]);\ninoise_simd::batch::noise2_deriv(&n, &[[0.3, 0.7]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.noise2_deriv([0.3f32, 0.7]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 2]; 1]);\ninoise_simd::batch::inoise2_deriv(&n, &[[0.1, 0.2]], &[[0.6, 0.5]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.inoise2_deriv([0.1, 0.2], [0.6, 0.5]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (noise3_deriv, inoise3_deriv, 3, [T; 3], [T; 3],
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 3]; 1]);\ninoise_simd::batch::noise3_deriv(&n, &[[0.3, 0.7, 1.9]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.noise3_deriv([0.3, 0.7, 1.9]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 3]; 1]);\ninoise_simd::batch::inoise3_deriv(&n, &[[0.1; 3]], &[[0.4; 3]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.inoise3_deriv([0.1; 3], [0.4; 3]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (noise4_deriv, inoise4_deriv, 4, [T; 4], [T; 4],
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 4]; 1]);\ninoise_simd::batch::noise4_deriv(&n, &[[0.3, 0.7, 1.9, -2.0]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.noise4_deriv([0.3, 0.7, 1.9, -2.0]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 4]; 1]);\ninoise_simd::batch::inoise4_deriv(&n, &[[0.1; 4]], &[[0.4; 4]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.inoise4_deriv([0.1; 4], [0.4; 4]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

/// `hi` must hold one corner per corner of `lo`.
pub(crate) const fn check_boxes(lo: usize, hi: usize) -> Result<(), LengthError> {
    LengthError::check("hi", lo, hi)
}

/// The batch methods of `Batch<$field>` and the free functions that call them, for a
/// `Perlin` or an `Fbm`.
macro_rules! value_batches {
    ($field:ident, $what:literal; $(($noise:ident, $inoise:ident, $d:literal, $pt:ty, $example:literal, $box_example:literal)),* $(,)?) => {
        impl Batch<'_, $field> {
            $(
                #[doc = concat!("[`", stringify!($field), "::", stringify!($noise), "`] of every `input[i]` into `out[i]`.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `out.len() != input.len()` (nothing is written).")]
                pub fn $noise<T: BatchFloat>(&self, input: &[$pt], out: &mut [T]) -> Result<(), LengthError> {
                    LengthError::check("out", input.len(), out.len())?;
                    T::$noise(self.backend, self.field, input, out);
                    Ok(())
                }

                #[doc = concat!("[`", stringify!($field), "::", stringify!($inoise), "`] of every box `[lo[i], hi[i]]` into `out[i]`.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $box_example, "\n```\n\n# Errors\n[`LengthError`] if `hi` or `out` is not as long as `lo` (nothing is written).")]
                pub fn $inoise<T: BatchFloat>(&self, lo: &[$pt], hi: &[$pt], out: &mut [T]) -> Result<(), LengthError> {
                    check_boxes(lo.len(), hi.len())?;
                    LengthError::check("out", lo.len(), out.len())?;
                    T::$inoise(self.backend, self.field, lo, hi, out);
                    Ok(())
                }
            )*
        }

        $(
            #[doc = concat!("[`", stringify!($field), "::", stringify!($noise), "`] of every `input[i]` into `out[i]`, on [`Backend::active`].\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `out.len() != input.len()` (nothing is written).")]
            pub fn $noise<T: BatchFloat>(field: &$field, input: &[$pt], out: &mut [T]) -> Result<(), LengthError> {
                Batch::new(field).$noise(input, out)
            }

            #[doc = concat!("[`", stringify!($field), "::", stringify!($inoise), "`] of every box `[lo[i], hi[i]]` into `out[i]`, on [`Backend::active`].\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $box_example, "\n```\n\n# Errors\n[`LengthError`] if `hi` or `out` is not as long as `lo` (nothing is written).")]
            pub fn $inoise<T: BatchFloat>(field: &$field, lo: &[$pt], hi: &[$pt], out: &mut [T]) -> Result<(), LengthError> {
                Batch::new(field).$inoise(lo, hi, out)
            }
        )*
    };
}

value_batches!(Perlin, "the scalar core's bits";
    (noise1, inoise1, 1, T,
     "let n = inoise::Perlin::improved();\nlet mut out = [0.0f32; 3];\ninoise_simd::batch::noise1(&n, &[0.5f32, 1.0, 2.25], &mut out)?;\nassert_eq!(out, [n.noise1(0.5f32), 0.0, n.noise1(2.25f32)]);\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet mut out = [1.0f64; 2];\ninoise_simd::batch::inoise1(&n, &[0.0, 0.25], &[256.0, 0.25], &mut out)?;\nassert_eq!(out, [n.inoise1(0.0, 256.0), n.noise1(0.25)]);\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (noise2, inoise2, 2, [T; 2],
     "let n = inoise::Perlin::improved();\nlet mut out = [0.0f64; 2];\ninoise_simd::batch::noise2(&n, &[[0.5, 0.5], [3.0, 4.0]], &mut out)?;\nassert_eq!(out, [n.noise2([0.5, 0.5]), 0.0]);\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet mut out = [0.0f32; 1];\ninoise_simd::batch::inoise2(&n, &[[0.1, 0.2]], &[[0.6, 0.5]], &mut out)?;\nassert_eq!(out[0], n.inoise2([0.1f32, 0.2], [0.6, 0.5]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (noise3, inoise3, 3, [T; 3],
     "let n = inoise::Perlin::improved();\nlet mut out = [0.0f32; 9];\ninoise_simd::batch::noise3(&n, &[[0.5f32; 3]; 9], &mut out)?;\nassert_eq!(out, [-0.25; 9]);\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::inoise3(&n, &[[0.1; 3]], &[[0.4; 3]], &mut out)?;\nassert_eq!(out[0], n.inoise3([0.1f64; 3], [0.4; 3]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (noise4, inoise4, 4, [T; 4],
     "let n = inoise::Perlin::improved();\nlet mut out = [1.0f64; 1];\ninoise_simd::batch::noise4(&n, &[[2.0, 3.0, 4.0, 5.0]], &mut out)?;\nassert_eq!(out, [0.0]);\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "let n = inoise::Perlin::improved();\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::inoise4(&n, &[[0.1; 4]], &[[0.4; 4]], &mut out)?;\nassert_eq!(out[0], n.inoise4([0.1f64; 4], [0.4; 4]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

// fBm over slices: each octave's coordinates mapped exactly as the scalar `Fbm` maps them
// (`Octave::apply`, in `f64`), evaluated a block at a time by the same kernels as the noise,
// and summed in the same order, so these are `Fbm::fbm*` and `Fbm::ifbm*` bit for bit.

slope_batches!(Fbm, "the scalar `Fbm`'s bits";
    (fbm1_deriv, ifbm1_deriv, 1, T, T,
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [0.0f64; 1]);\ninoise_simd::batch::fbm1_deriv(&f, &[0.25], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.fbm1_deriv(0.25));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [0.0f64; 1]);\ninoise_simd::batch::ifbm1_deriv(&f, &[0.25], &[1.5], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.ifbm1_deriv(0.25, 1.5));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (fbm2_deriv, ifbm2_deriv, 2, [T; 2], [T; 2],
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f32; 1], [[0.0f32; 2]; 1]);\ninoise_simd::batch::fbm2_deriv(&f, &[[0.3, 0.7]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.fbm2_deriv([0.3f32, 0.7]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 2]; 1]);\ninoise_simd::batch::ifbm2_deriv(&f, &[[0.1; 2]], &[[0.4; 2]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.ifbm2_deriv([0.1; 2], [0.4; 2]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (fbm3_deriv, ifbm3_deriv, 3, [T; 3], [T; 3],
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 3]; 1]);\ninoise_simd::batch::fbm3_deriv(&f, &[[0.3, 0.7, 1.1]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.fbm3_deriv([0.3, 0.7, 1.1]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 3]; 1]);\ninoise_simd::batch::ifbm3_deriv(&f, &[[0.1; 3]], &[[0.4; 3]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.ifbm3_deriv([0.1; 3], [0.4; 3]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (fbm4_deriv, ifbm4_deriv, 4, [T; 4], [T; 4],
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 4]; 1]);\ninoise_simd::batch::fbm4_deriv(&f, &[[0.3, 0.7, 1.1, -2.0]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.fbm4_deriv([0.3, 0.7, 1.1, -2.0]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 4]; 1]);\ninoise_simd::batch::ifbm4_deriv(&f, &[[0.1; 4]], &[[0.4; 4]], &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.ifbm4_deriv([0.1; 4], [0.4; 4]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

value_batches!(Fbm, "the scalar `Fbm`'s bits";
    (fbm1, ifbm1, 1, T,
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 3];\ninoise_simd::batch::fbm1(&f, &[0.25, 1.5, -7.75], &mut out)?;\nassert_eq!(out[2], f.fbm1(-7.75f64));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 2];\ninoise_simd::batch::ifbm1(&f, &[0.25, 3.0], &[0.75, 3.0], &mut out)?;\nassert_eq!(out, [f.ifbm1(0.25, 0.75), f.fbm1(3.0)]);\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (fbm2, ifbm2, 2, [T; 2],
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f32; 1];\ninoise_simd::batch::fbm2(&f, &[[0.3, 0.7]], &mut out)?;\nassert_eq!(out[0], f.fbm2([0.3f32, 0.7]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;\nlet mut out = [0.0f32; 1];\ninoise_simd::batch::ifbm2(&f, &[[0.1, 0.2]], &[[0.35, 0.3]], &mut out)?;\nassert_eq!(out[0], f.ifbm2([0.1f32, 0.2], [0.35, 0.3]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (fbm3, ifbm3, 3, [T; 3],
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::fbm3(&f, &[[0.3, 0.7, 1.1]], &mut out)?;\nassert_eq!(out[0], f.fbm3([0.3f64, 0.7, 1.1]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 5, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::ifbm3(&f, &[[0.1; 3]], &[[0.4; 3]], &mut out)?;\nassert_eq!(out[0], f.ifbm3([0.1f64; 3], [0.4; 3]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (fbm4, ifbm4, 4, [T; 4],
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::fbm4(&f, &[[0.3, 0.7, 1.1, -2.0]], &mut out)?;\nassert_eq!(out[0], f.fbm4([0.3f64, 0.7, 1.1, -2.0]));\n# Ok::<(), Box<dyn std::error::Error>>(())",
     "use inoise::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 3, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::ifbm4(&f, &[[0.1; 4]], &[[0.4; 4]], &mut out)?;\nassert_eq!(out[0], f.ifbm4([0.1f64; 4], [0.4; 4]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

/// Parallel versions of the batch functions (feature `rayon`): the slices are cut into
/// chunks of [`par::CHUNK`] elements processed on rayon's thread pool, each on
/// [`Backend::active`]. Same results as the sequential functions, element for element.
#[cfg(feature = "rayon")]
pub mod par {
    use super::BatchFloat;
    use inoise_core::{Fbm, LengthError, Perlin};
    use rayon::prelude::*;

    /// Elements per parallel task.
    pub const CHUNK: usize = 4096;

    // `$field` is the field type the sequential function takes, `$make` a doc-test line
    // that builds one as `n`.
    macro_rules! par_points {
        ($name:ident, $field:ty, $make:literal, $in:ty) => {
            #[doc = concat!("[`super::", stringify!($name), "`] across threads.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $make, "\nlet input = vec![Default::default(); 10_000];\nlet mut a = vec![0.0f64; 10_000];\nlet mut b = a.clone();\ninoise_simd::batch::par::", stringify!($name), "(&n, &input, &mut a)?;\ninoise_simd::batch::", stringify!($name), "(&n, &input, &mut b)?;\nassert_eq!(a, b);\n# Ok::<(), Box<dyn std::error::Error>>(())\n```\n\n# Errors\n[`LengthError`] if `out.len() != input.len()` (nothing is written).")]
            pub fn $name<T: BatchFloat + Send + Sync>(field: &$field, input: &[$in], out: &mut [T]) -> Result<(), LengthError> {
                LengthError::check("out", input.len(), out.len())?;
                input.par_chunks(CHUNK).zip(out.par_chunks_mut(CHUNK)).try_for_each(|(i, o)| super::$name(field, i, o))
            }
        };
    }
    macro_rules! par_boxes {
        ($name:ident, $field:ty, $make:literal, $in:ty) => {
            #[doc = concat!("[`super::", stringify!($name), "`] across threads.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $make, "\nlet lo = vec![Default::default(); 10_000];\nlet hi = lo.clone();\nlet mut a = vec![0.0f64; 10_000];\nlet mut b = a.clone();\ninoise_simd::batch::par::", stringify!($name), "(&n, &lo, &hi, &mut a)?;\ninoise_simd::batch::", stringify!($name), "(&n, &lo, &hi, &mut b)?;\nassert_eq!(a, b);\n# Ok::<(), Box<dyn std::error::Error>>(())\n```\n\n# Errors\n[`LengthError`] if `hi` or `out` is not as long as `lo` (nothing is written).")]
            pub fn $name<T: BatchFloat + Send + Sync>(field: &$field, lo: &[$in], hi: &[$in], out: &mut [T]) -> Result<(), LengthError> {
                super::check_boxes(lo.len(), hi.len())?;
                LengthError::check("out", lo.len(), out.len())?;
                lo.par_chunks(CHUNK)
                    .zip(hi.par_chunks(CHUNK))
                    .zip(out.par_chunks_mut(CHUNK))
                    .try_for_each(|((l, h), o)| super::$name(field, l, h, o))
            }
        };
    }
    par_points!(noise1, Perlin, "let n = inoise::Perlin::improved();", T);
    par_points!(noise2, Perlin, "let n = inoise::Perlin::improved();", [T; 2]);
    par_points!(noise3, Perlin, "let n = inoise::Perlin::improved();", [T; 3]);
    par_points!(noise4, Perlin, "let n = inoise::Perlin::improved();", [T; 4]);
    par_boxes!(inoise1, Perlin, "let n = inoise::Perlin::improved();", T);
    par_boxes!(inoise2, Perlin, "let n = inoise::Perlin::improved();", [T; 2]);
    par_boxes!(inoise3, Perlin, "let n = inoise::Perlin::improved();", [T; 3]);
    par_boxes!(inoise4, Perlin, "let n = inoise::Perlin::improved();", [T; 4]);
    par_points!(fbm1, Fbm, "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();", T);
    par_points!(
        fbm2,
        Fbm,
        "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 2]
    );
    par_points!(
        fbm3,
        Fbm,
        "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 3]
    );
    par_points!(
        fbm4,
        Fbm,
        "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 4]
    );
    par_boxes!(ifbm1, Fbm, "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();", T);
    par_boxes!(
        ifbm2,
        Fbm,
        "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 2]
    );
    par_boxes!(
        ifbm3,
        Fbm,
        "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 3]
    );
    par_boxes!(
        ifbm4,
        Fbm,
        "let n = inoise::Fbm::new(inoise::Perlin::improved(), 6, 2.0, 0.5).unwrap();",
        [T; 4]
    );
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use core::marker::PhantomData;

    use crate::arch::avx512::Avx512;
    use crate::backend::Batchable;
    use crate::drive::{Boxes, Element, Field, Op, Points, Run, Slices};
    use inoise_core::Perlin;

    /// Kernel `K` on the AVX-512 backend without VBMI, over `lo..hi` (points: `lo`).
    fn run<K: Op<D, G>, E: Element<f64, D>, const D: usize, const G: usize>(
        token: Avx512<false>,
        perlin: &Perlin,
        (lo, hi): (&[E], &[E]),
        out: &mut [f64],
        grads: &mut [[f64; D]],
    ) {
        let io = &mut Slices { lo, hi, out, grads };
        Run::<K, D, G> { field: Field::Perlin(perlin), io, op: PhantomData }.on(token);
    }

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// The AVX-512 backend with its lookups done without VBMI: on CPUs with AVX-512 F and BW
    /// but no VBMI this checks everything of that backend but its two VBMI instructions.
    #[test]
    fn avx512_kernels_without_vbmi_give_the_scalar_bits() {
        // Skipped only where the CPU's own flags say so, not on the detection's word.
        let listed = std::fs::read_to_string("/proc/cpuinfo").ok().map(|info| {
            let flags = info.lines().find(|l| l.starts_with("flags")).unwrap_or_default();
            ["avx512f", "avx512bw"].iter().all(|f| flags.split_whitespace().any(|g| g == *f))
        });
        let token = Avx512::<false>::new();
        if let Some(listed) = listed {
            assert_eq!(token.is_some(), listed, "AVX-512 F and BW detection disagrees with /proc/cpuinfo");
        }
        let Some(token) = token else {
            std::eprintln!("SKIPPED: this CPU has no AVX-512 F and BW");
            return;
        };
        let mut seed = 0x2545_F491_4F6C_DD1D_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            #[allow(clippy::cast_precision_loss)]
            let u = (seed >> 11) as f64 / 9_007_199_254_740_992.0;
            u
        };
        // The shared edge cases, interleaved with random coordinates.
        let hard: std::vec::Vec<f64> = inoise_core::testing::edge_coordinates().collect();
        for perlin in [Perlin::improved(), Perlin::classic(), Perlin::seeded(7)] {
            for len in [1usize, 13, 64, 65, 200] {
                let lo: std::vec::Vec<[f64; 3]> = (0..len)
                    .map(|i| {
                        core::array::from_fn(|e| {
                            hard.get((i * 7 + e) % (2 * hard.len())).copied().unwrap_or(next() * 80.0 - 40.0)
                        })
                    })
                    .collect();
                let hi: std::vec::Vec<[f64; 3]> = lo.iter().map(|p| p.map(|x| x + next() * 1.4)).collect();
                let mut out = std::vec![0.0f64; len];
                let mut grads = std::vec![[0.0f64; 3]; len];
                run::<Points, _, 3, 0>(token, &perlin, (&lo, &lo), &mut out, &mut []);
                for (p, o) in lo.iter().zip(&out) {
                    assert!(same(*o, perlin.noise3(*p)), "noise3 {p:?}: {o}");
                }
                run::<Boxes, _, 3, 0>(token, &perlin, (&lo, &hi), &mut out, &mut []);
                for ((a, b), o) in lo.iter().zip(&hi).zip(&out) {
                    assert!(same(*o, perlin.inoise3(*a, *b)), "inoise3 {a:?}..{b:?}: {o}");
                }
                run::<Points, _, 3, 3>(token, &perlin, (&lo, &lo), &mut out, &mut grads);
                for ((p, o), g) in lo.iter().zip(&out).zip(&grads) {
                    let (v, d) = perlin.noise3_deriv(*p);
                    assert!(same(*o, v) && (0..3).all(|e| same(g[e], d[e])), "noise3_deriv {p:?}");
                }
                run::<Boxes, _, 3, 3>(token, &perlin, (&lo, &hi), &mut out, &mut grads);
                for (((a, b), o), g) in lo.iter().zip(&hi).zip(&out).zip(&grads) {
                    let (v, d) = perlin.inoise3_deriv(*a, *b);
                    assert!(same(*o, v) && (0..3).all(|e| same(g[e], d[e])), "inoise3_deriv {a:?}..{b:?}");
                }
                let (l2, h2): (std::vec::Vec<[f64; 2]>, std::vec::Vec<[f64; 2]>) =
                    lo.iter().zip(&hi).map(|(a, b)| ([a[0], a[1]], [b[0], b[1]])).unzip();
                run::<Boxes, _, 2, 0>(token, &perlin, (&l2, &h2), &mut out, &mut []);
                for ((a, b), o) in l2.iter().zip(&h2).zip(&out) {
                    assert!(same(*o, perlin.inoise2(*a, *b)), "inoise2 {a:?}..{b:?}: {o}");
                }
                let (l1, h1): (std::vec::Vec<f64>, std::vec::Vec<f64>) =
                    lo.iter().zip(&hi).map(|(a, b)| (a[0], b[0])).unzip();
                run::<Boxes, _, 1, 0>(token, &perlin, (&l1, &h1), &mut out, &mut []);
                for ((a, b), o) in l1.iter().zip(&h1).zip(&out) {
                    assert!(same(*o, perlin.inoise1(*a, *b)), "inoise1 {a}..{b}: {o}");
                }
                let p4: std::vec::Vec<[f64; 4]> =
                    lo.iter().map(|a| [a[0], a[1], a[2], a[0] - a[1]]).collect();
                run::<Points, _, 4, 0>(token, &perlin, (&p4, &p4), &mut out, &mut []);
                for (p, o) in p4.iter().zip(&out) {
                    assert!(same(*o, perlin.noise4(*p)), "noise4 {p:?}: {o}");
                }
            }
        }
        std::eprintln!("RAN: the AVX-512 kernels without VBMI gave the scalar bits");
    }
}
