//! fBm over slices: each octave's coordinates mapped exactly as the scalar [`Fbm`] maps them
//! ([`inoise_core::Octave::apply`], in `f64`), evaluated a block at a time by the same kernels
//! as the noise, and summed in the same order, so these are `Fbm::fbm*` and `Fbm::ifbm*` bit
//! for bit.

use inoise_core::Fbm;

use super::{check, Batch, BatchFloat};

/// The derivative batch methods of `Batch<Fbm>` and the free functions that call them.
macro_rules! fbm_slope_batches {
    ($(($fbm:ident, $ifbm:ident, $d:literal, $pt:ty, $gt:ty, $example:literal)),* $(,)?) => {
        impl Batch<'_, Fbm> {
            $(
                #[doc = concat!("[`Fbm::", stringify!($fbm), "`] of every `input[i]` into `values[i]` and `grads[i]`, the scalar `Fbm`'s bits.\n\n```\n", $example, "\n```\n\n# Panics\nIf the slices' lengths differ.")]
                pub fn $fbm<T: BatchFloat>(&self, input: &[$pt], values: &mut [T], grads: &mut [$gt]) {
                    check(stringify!($fbm), input.len(), values.len());
                    check(stringify!($fbm), grads.len(), values.len());
                    T::$fbm(self.backend, self.field, input, values, grads);
                }

                #[doc = concat!("[`Fbm::", stringify!($ifbm), "`] of every box `[lo[i], hi[i]]` into `values[i]` and `grads[i]`, the scalar `Fbm`'s bits.\n\n# Panics\nIf the slices' lengths differ.")]
                pub fn $ifbm<T: BatchFloat>(&self, lo: &[$pt], hi: &[$pt], values: &mut [T], grads: &mut [$gt]) {
                    check(stringify!($ifbm), lo.len(), values.len());
                    check(stringify!($ifbm), hi.len(), values.len());
                    check(stringify!($ifbm), grads.len(), values.len());
                    T::$ifbm(self.backend, self.field, lo, hi, values, grads);
                }
            )*
        }

        $(
            #[doc = concat!("[`Fbm::", stringify!($fbm), "`] of every `input[i]` into `values[i]` and `grads[i]`, on [`Backend::active`](crate::Backend::active).\n\n```\n", $example, "\n```\n\n# Panics\nIf the slices' lengths differ.")]
            pub fn $fbm<T: BatchFloat>(fbm: &Fbm, input: &[$pt], values: &mut [T], grads: &mut [$gt]) {
                Batch::new(fbm).$fbm(input, values, grads);
            }

            #[doc = concat!("[`Fbm::", stringify!($ifbm), "`] of every box `[lo[i], hi[i]]` into `values[i]` and `grads[i]`, on [`Backend::active`](crate::Backend::active).\n\n# Panics\nIf the slices' lengths differ.")]
            pub fn $ifbm<T: BatchFloat>(fbm: &Fbm, lo: &[$pt], hi: &[$pt], values: &mut [T], grads: &mut [$gt]) {
                Batch::new(fbm).$ifbm(lo, hi, values, grads);
            }
        )*
    };
}

fbm_slope_batches!(
    (fbm1_deriv, ifbm1_deriv, 1, T, T,
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [0.0f64; 1]);\ninoise_simd::batch::fbm1_deriv(&f, &[0.25], &mut v, &mut g);\nassert_eq!((v[0], g[0]), f.fbm1_deriv(0.25));\n# Ok::<(), inoise_core::FbmError>(())"),
    (fbm2_deriv, ifbm2_deriv, 2, [T; 2], [T; 2],
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f32; 1], [[0.0f32; 2]; 1]);\ninoise_simd::batch::fbm2_deriv(&f, &[[0.3, 0.7]], &mut v, &mut g);\nassert_eq!((v[0], g[0]), f.fbm2_deriv([0.3f32, 0.7]));\n# Ok::<(), inoise_core::FbmError>(())"),
    (fbm3_deriv, ifbm3_deriv, 3, [T; 3], [T; 3],
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 3]; 1]);\ninoise_simd::batch::fbm3_deriv(&f, &[[0.3, 0.7, 1.1]], &mut v, &mut g);\nassert_eq!((v[0], g[0]), f.fbm3_deriv([0.3, 0.7, 1.1]));\n# Ok::<(), inoise_core::FbmError>(())"),
    (fbm4_deriv, ifbm4_deriv, 4, [T; 4], [T; 4],
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [[0.0f64; 4]; 1]);\ninoise_simd::batch::fbm4_deriv(&f, &[[0.3, 0.7, 1.1, -2.0]], &mut v, &mut g);\nassert_eq!((v[0], g[0]), f.fbm4_deriv([0.3, 0.7, 1.1, -2.0]));\n# Ok::<(), inoise_core::FbmError>(())"),
);

/// The batch methods of `Batch<Fbm>` and the free functions that call them.
macro_rules! fbm_batches {
    ($(($fbm:ident, $ifbm:ident, $d:literal, $pt:ty, $example:literal, $box_example:literal)),* $(,)?) => {
        impl Batch<'_, Fbm> {
            $(
                #[doc = concat!("[`Fbm::", stringify!($fbm), "`] of every `input[i]` into `out[i]`.\n\n```\n", $example, "\n```\n\n# Panics\nIf `input.len() != out.len()`.")]
                pub fn $fbm<T: BatchFloat>(&self, input: &[$pt], out: &mut [T]) {
                    check(stringify!($fbm), input.len(), out.len());
                    T::$fbm(self.backend, self.field, input, out);
                }

                #[doc = concat!("[`Fbm::", stringify!($ifbm), "`] of every box `[lo[i], hi[i]]` into `out[i]`.\n\n```\n", $box_example, "\n```\n\n# Panics\nIf the three slices' lengths differ.")]
                pub fn $ifbm<T: BatchFloat>(&self, lo: &[$pt], hi: &[$pt], out: &mut [T]) {
                    check(stringify!($ifbm), lo.len(), out.len());
                    check(stringify!($ifbm), hi.len(), out.len());
                    T::$ifbm(self.backend, self.field, lo, hi, out);
                }
            )*
        }

        $(
            #[doc = concat!("[`Fbm::", stringify!($fbm), "`] of every `input[i]` into `out[i]`, on [`Backend::active`](crate::Backend::active).\n\n```\n", $example, "\n```\n\n# Panics\nIf `input.len() != out.len()`.")]
            pub fn $fbm<T: BatchFloat>(fbm: &Fbm, input: &[$pt], out: &mut [T]) {
                Batch::new(fbm).$fbm(input, out);
            }

            #[doc = concat!("[`Fbm::", stringify!($ifbm), "`] of every box `[lo[i], hi[i]]` into `out[i]`, on [`Backend::active`](crate::Backend::active).\n\n```\n", $box_example, "\n```\n\n# Panics\nIf the three slices' lengths differ.")]
            pub fn $ifbm<T: BatchFloat>(fbm: &Fbm, lo: &[$pt], hi: &[$pt], out: &mut [T]) {
                Batch::new(fbm).$ifbm(lo, hi, out);
            }
        )*
    };
}

fbm_batches!(
    (fbm1, ifbm1, 1, T,
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 3];\ninoise_simd::batch::fbm1(&f, &[0.25, 1.5, -7.75], &mut out);\nassert_eq!(out[2], f.fbm1(-7.75f64));\n# Ok::<(), inoise_core::FbmError>(())",
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 2];\ninoise_simd::batch::ifbm1(&f, &[0.25, 3.0], &[0.75, 3.0], &mut out);\nassert_eq!(out, [f.ifbm1(0.25, 0.75), f.fbm1(3.0)]);\n# Ok::<(), inoise_core::FbmError>(())"),
    (fbm2, ifbm2, 2, [T; 2],
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f32; 1];\ninoise_simd::batch::fbm2(&f, &[[0.3, 0.7]], &mut out);\nassert_eq!(out[0], f.fbm2([0.3f32, 0.7]));\n# Ok::<(), inoise_core::FbmError>(())",
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;\nlet mut out = [0.0f32; 1];\ninoise_simd::batch::ifbm2(&f, &[[0.1, 0.2]], &[[0.35, 0.3]], &mut out);\nassert_eq!(out[0], f.ifbm2([0.1f32, 0.2], [0.35, 0.3]));\n# Ok::<(), inoise_core::FbmError>(())"),
    (fbm3, ifbm3, 3, [T; 3],
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::fbm3(&f, &[[0.3, 0.7, 1.1]], &mut out);\nassert_eq!(out[0], f.fbm3([0.3f64, 0.7, 1.1]));\n# Ok::<(), inoise_core::FbmError>(())",
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 5, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::ifbm3(&f, &[[0.1; 3]], &[[0.4; 3]], &mut out);\nassert_eq!(out[0], f.ifbm3([0.1f64; 3], [0.4; 3]));\n# Ok::<(), inoise_core::FbmError>(())"),
    (fbm4, ifbm4, 4, [T; 4],
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::fbm4(&f, &[[0.3, 0.7, 1.1, -2.0]], &mut out);\nassert_eq!(out[0], f.fbm4([0.3f64, 0.7, 1.1, -2.0]));\n# Ok::<(), inoise_core::FbmError>(())",
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 3, 2.0, 0.5)?;\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::ifbm4(&f, &[[0.1; 4]], &[[0.4; 4]], &mut out);\nassert_eq!(out[0], f.ifbm4([0.1f64; 4], [0.4; 4]));\n# Ok::<(), inoise_core::FbmError>(())"),
);
