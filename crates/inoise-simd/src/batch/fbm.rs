//! fBm over slices: each octave's coordinates mapped exactly as the scalar [`Fbm`] maps them
//! ([`inoise_core::Octave::apply`], in `f64`), evaluated a block at a time by the same kernels
//! as the noise, and summed in the same order, so these are `Fbm::fbm*` and `Fbm::ifbm*` bit
//! for bit.

use inoise_core::kernel::Simd;
use inoise_core::Fbm;

use super::{check, Batch, BatchFloat};
use crate::backend::{dispatch, Job};
use crate::drive::{self, Element, GradElement};

/// fBm at `input[i]` into `out[i]`; `scalar` is the scalar `Fbm`'s value.
struct Points<'a, T, E, F, const D: usize> {
    fbm: &'a Fbm,
    input: &'a [E],
    out: &'a mut [T],
    scalar: F,
}

impl<T: BatchFloat, E: Element<T, D>, F: Fn([T; D]) -> T, const D: usize> Job for Points<'_, T, E, F, D> {
    type Output = ();
    #[inline(always)]
    fn run<S: Simd>(self, s: S) {
        drive::fbm_points(s, self.fbm, self.input, self.out, self.scalar);
    }
}

/// fBm box means over `[lo[i], hi[i]]` into `out[i]`; `scalar` is the scalar `Fbm`'s value.
struct Boxes<'a, T, E, F, const D: usize> {
    fbm: &'a Fbm,
    lo: &'a [E],
    hi: &'a [E],
    out: &'a mut [T],
    scalar: F,
}

impl<T: BatchFloat, E: Element<T, D>, F: Fn([T; D], [T; D]) -> T, const D: usize> Job
    for Boxes<'_, T, E, F, D>
{
    type Output = ();
    #[inline(always)]
    fn run<S: Simd>(self, s: S) {
        drive::fbm_boxes(s, self.fbm, self.lo, self.hi, self.out, self.scalar);
    }
}

/// fBm and its gradient at `input[i]` into `out[i]`, `grads[i]`; `scalar` is the scalar
/// `Fbm`'s.
struct PointSlopes<'a, T, E, G, F, const D: usize> {
    fbm: &'a Fbm,
    input: &'a [E],
    out: &'a mut [T],
    grads: &'a mut [G],
    scalar: F,
}

impl<T: BatchFloat, E: Element<T, D>, G: GradElement<T, D>, F: Fn([T; D]) -> (T, [T; D]), const D: usize> Job
    for PointSlopes<'_, T, E, G, F, D>
{
    type Output = ();
    #[inline(always)]
    fn run<S: Simd>(self, s: S) {
        drive::fbm_points_deriv(s, self.fbm, self.input, (self.out, self.grads), self.scalar);
    }
}

/// fBm box means and gradients over `[lo[i], hi[i]]` into `out[i]`, `grads[i]`; `scalar` is
/// the scalar `Fbm`'s.
struct BoxSlopes<'a, T, E, G, F, const D: usize> {
    fbm: &'a Fbm,
    lo: &'a [E],
    hi: &'a [E],
    out: &'a mut [T],
    grads: &'a mut [G],
    scalar: F,
}

impl<
        T: BatchFloat,
        E: Element<T, D>,
        G: GradElement<T, D>,
        F: Fn([T; D], [T; D]) -> (T, [T; D]),
        const D: usize,
    > Job for BoxSlopes<'_, T, E, G, F, D>
{
    type Output = ();
    #[inline(always)]
    fn run<S: Simd>(self, s: S) {
        drive::fbm_boxes_deriv(s, self.fbm, (self.lo, self.hi), (self.out, self.grads), self.scalar);
    }
}

/// The derivative batch methods of `Batch<Fbm>` and the free functions that call them.
macro_rules! fbm_slope_batches {
    ($(($fbm:ident, $ifbm:ident, $d:literal, $pt:ty, $gt:ty, $example:literal)),* $(,)?) => {
        impl Batch<'_, Fbm> {
            $(
                #[doc = concat!("[`Fbm::", stringify!($fbm), "`] of every `input[i]` into `values[i]` and `grads[i]`, the scalar `Fbm`'s bits.\n\n```\n", $example, "\n```\n\n# Panics\nIf the slices' lengths differ.")]
                pub fn $fbm<T: BatchFloat>(&self, input: &[$pt], values: &mut [T], grads: &mut [$gt]) {
                    check(stringify!($fbm), input.len(), values.len());
                    check(stringify!($fbm), grads.len(), values.len());
                    let fbm = self.field;
                    let scalar = |p: [T; $d]| fbm.$fbm(p);
                    dispatch(self.backend, PointSlopes::<T, $pt, $gt, _, $d> { fbm, input, out: values, grads, scalar });
                }

                #[doc = concat!("[`Fbm::", stringify!($ifbm), "`] of every box `[lo[i], hi[i]]` into `values[i]` and `grads[i]`, the scalar `Fbm`'s bits.\n\n# Panics\nIf the slices' lengths differ.")]
                pub fn $ifbm<T: BatchFloat>(&self, lo: &[$pt], hi: &[$pt], values: &mut [T], grads: &mut [$gt]) {
                    check(stringify!($ifbm), lo.len(), values.len());
                    check(stringify!($ifbm), hi.len(), values.len());
                    check(stringify!($ifbm), grads.len(), values.len());
                    let fbm = self.field;
                    let scalar = |a: [T; $d], b: [T; $d]| fbm.$ifbm(a, b);
                    dispatch(self.backend, BoxSlopes::<T, $pt, $gt, _, $d> { fbm, lo, hi, out: values, grads, scalar });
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
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet (mut v, mut g) = ([0.0f64; 1], [0.0f64; 1]);\ninoise_simd::batch::fbm1_deriv(&f, &[0.25], &mut v, &mut g);\nassert_eq!((v[0], [g[0]]), f.fbm1_deriv([0.25]));\n# Ok::<(), inoise_core::FbmError>(())"),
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
                    let fbm = self.field;
                    dispatch(self.backend, Points::<T, $pt, _, $d> { fbm, input, out, scalar: |p| fbm.$fbm(p) });
                }

                #[doc = concat!("[`Fbm::", stringify!($ifbm), "`] of every box `[lo[i], hi[i]]` into `out[i]`.\n\n```\n", $box_example, "\n```\n\n# Panics\nIf the three slices' lengths differ.")]
                pub fn $ifbm<T: BatchFloat>(&self, lo: &[$pt], hi: &[$pt], out: &mut [T]) {
                    check(stringify!($ifbm), lo.len(), out.len());
                    check(stringify!($ifbm), hi.len(), out.len());
                    let fbm = self.field;
                    dispatch(self.backend, Boxes::<T, $pt, _, $d> { fbm, lo, hi, out, scalar: |a, b| fbm.$ifbm(a, b) });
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
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 3];\ninoise_simd::batch::fbm1(&f, &[0.25, 1.5, -7.75], &mut out);\nassert_eq!(out[2], f.fbm1([-7.75f64]));\n# Ok::<(), inoise_core::FbmError>(())",
     "use inoise_core::{Fbm, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet mut out = [0.0f64; 2];\ninoise_simd::batch::ifbm1(&f, &[0.25, 3.0], &[0.75, 3.0], &mut out);\nassert_eq!(out, [f.ifbm1([0.25], [0.75]), f.fbm1([3.0])]);\n# Ok::<(), inoise_core::FbmError>(())"),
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
