//! Batches over caller buffers, through the SIMD dispatch of `inoise_simd::batch`: the scalar
//! functions' bits on every backend.

use inoise_core::LengthError;
use inoise_simd::batch;

use crate::ffi::{Elem, Handle, buffer, disjoint, elements, exports, slice, slice_mut, status};
use crate::fields::{inoise_fbm, inoise_perlin};
use crate::result::inoise_result;

/// The element of a batch of dimension `$d` over `$t`: the plain coordinate in 1D (the Rust
/// batches take `&[f64]` there), a point `[$t; $d]` otherwise.
macro_rules! elem {
    ($t:ty, 1) => {
        $t
    };
    ($t:ty, $d:tt) => {
        [$t; $d]
    };
}

/// `run(field, points, out)` over the caller's buffers, after every check: [`run_points_deriv`]
/// with no gradient buffer, whose checks an empty buffer passes.
///
/// # Safety
/// `field` is NULL or a live handle; each non-NULL buffer holds the elements its length says
/// (`points` initialised, `out` writable).
pub(crate) unsafe fn run_points<H: Handle, T: Elem<Scalar = T>, E: Elem<Scalar = T>>(
    field: *const H,
    points: *const T,
    n: usize,
    out: *mut T,
    out_len: usize,
    run: impl FnOnce(&H::Field, &[E], &mut [T]) -> Result<(), LengthError>,
) -> inoise_result {
    let no_grads = core::ptr::null_mut();
    // SAFETY: the caller's contract, and an empty gradient buffer.
    unsafe {
        run_points_deriv(field, points, n, out, out_len, no_grads, 0, |f, p, v, _: &mut [E]| run(f, p, v))
    }
}

/// `run(field, lo, hi, out)` over the caller's buffers, after every check: [`run_boxes_deriv`]
/// with no gradient buffer.
///
/// # Safety
/// As [`run_points`].
pub(crate) unsafe fn run_boxes<H: Handle, T: Elem<Scalar = T>, E: Elem<Scalar = T>>(
    field: *const H,
    lo: *const T,
    hi: *const T,
    n: usize,
    out: *mut T,
    out_len: usize,
    run: impl FnOnce(&H::Field, &[E], &[E], &mut [T]) -> Result<(), LengthError>,
) -> inoise_result {
    let no_grads = core::ptr::null_mut();
    // SAFETY: the caller's contract, and an empty gradient buffer.
    unsafe {
        run_boxes_deriv(field, lo, hi, n, out, out_len, no_grads, 0, |f, l, h, v, _: &mut [E]| {
            run(f, l, h, v)
        })
    }
}

/// `run(field, points, values, grads)` over the caller's buffers, after every check.
///
/// # Safety
/// As [`run_points`].
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn run_points_deriv<H: Handle, T: Elem<Scalar = T>, E: Elem<Scalar = T>>(
    field: *const H,
    points: *const T,
    n: usize,
    values: *mut T,
    values_len: usize,
    grads: *mut T,
    grads_len: usize,
    run: impl FnOnce(&H::Field, &[E], &mut [T], &mut [E]) -> Result<(), LengthError>,
) -> inoise_result {
    status(|| {
        // SAFETY: the caller passes NULL or a live handle.
        let field = unsafe { H::get(field) }?;
        let points = points.cast::<E>();
        let input = buffer(points, n)?;
        let (v, g) = (buffer(values, values_len)?, buffer(grads, grads_len)?);
        let grad_elems = elements::<E>(grads_len)?;
        disjoint(&[&v, &g], &[&input])?;
        // SAFETY: checked (NULL only if empty, aligned, in range, disjoint); sizes are the
        // caller's; `E` is `E::D` consecutive `T`. The outputs may be uninitialised: see
        // `slice_mut`.
        let (input, values, grads) = unsafe {
            (slice(points, n), slice_mut(values, values_len), slice_mut(grads.cast::<E>(), grad_elems))
        };
        Ok(run(field, input, values, grads)?)
    })
}

/// `run(field, lo, hi, values, grads)` over the caller's buffers, after every check.
///
/// # Safety
/// As [`run_points`].
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn run_boxes_deriv<H: Handle, T: Elem<Scalar = T>, E: Elem<Scalar = T>>(
    field: *const H,
    lo: *const T,
    hi: *const T,
    n: usize,
    values: *mut T,
    values_len: usize,
    grads: *mut T,
    grads_len: usize,
    run: impl FnOnce(&H::Field, &[E], &[E], &mut [T], &mut [E]) -> Result<(), LengthError>,
) -> inoise_result {
    status(|| {
        // SAFETY: the caller passes NULL or a live handle.
        let field = unsafe { H::get(field) }?;
        let (lo, hi) = (lo.cast::<E>(), hi.cast::<E>());
        let (low, high) = (buffer(lo, n)?, buffer(hi, n)?);
        let (v, g) = (buffer(values, values_len)?, buffer(grads, grads_len)?);
        let grad_elems = elements::<E>(grads_len)?;
        disjoint(&[&v, &g], &[&low, &high])?;
        // SAFETY: as in `run_points_deriv`.
        let (lo, hi, values, grads) = unsafe {
            (
                slice(lo, n),
                slice(hi, n),
                slice_mut(values, values_len),
                slice_mut(grads.cast::<E>(), grad_elems),
            )
        };
        Ok(run(field, lo, hi, values, grads)?)
    })
}

/// What every batch says about its errors.
macro_rules! batch_errors {
    () => {
        "\n\nErrors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows, `INOISE_OVERLAPPING_BUFFERS` if an output overlaps an input or the other output, `INOISE_LENGTH_MISMATCH` unless each length is as stated."
    };
}

/// Point batches: `points` holds `n` points of `$d` interleaved coordinates, `out_len` must be `n`.
macro_rules! point_batches {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, $d:tt, $rust:path, $what:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = concat!("`", $what, "` of every point: `points` holds `n` points of ", stringify!($d), " coordinates each (`points[", stringify!($d), " * i + axis]`), `out[i]` receives point `i`'s value; `out_len` (the doubles at `out`) must be `n`. Runs on `inoise_simd_backend()`, with the bits of one call per point.", batch_errors!())]
            fn $name64(field: *const $h, points: *const f64, n: usize, out: *mut f64, out_len: usize) -> inoise_result {
                // SAFETY: the caller's pointers, checked by `run_points`.
                unsafe { run_points::<$h, f64, elem!(f64, $d)>(field, points, n, out, out_len, $rust) }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float` (`out_len` counts floats).")]
            fn $name32(field: *const $h, points: *const f32, n: usize, out: *mut f32, out_len: usize) -> inoise_result {
                // SAFETY: as in the double version.
                unsafe { run_points::<$h, f32, elem!(f32, $d)>(field, points, n, out, out_len, $rust) }
            }
        )* }
    };
}

/// Box batches: `lo` and `hi` hold `n` corners each.
macro_rules! box_batches {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, $d:tt, $rust:path, $what:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = concat!("`", $what, "` of every box: box `i` spans `lo[", stringify!($d), " * i + axis]` to `hi[", stringify!($d), " * i + axis]` on each axis (`n` corners in each array), `out[i]` receives its mean; `out_len` must be `n`. Runs on `inoise_simd_backend()`, with the bits of one call per box.", batch_errors!())]
            fn $name64(field: *const $h, lo: *const f64, hi: *const f64, n: usize, out: *mut f64, out_len: usize) -> inoise_result {
                // SAFETY: the caller's pointers, checked by `run_boxes`.
                unsafe { run_boxes::<$h, f64, elem!(f64, $d)>(field, lo, hi, n, out, out_len, $rust) }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float` (`out_len` counts floats).")]
            fn $name32(field: *const $h, lo: *const f32, hi: *const f32, n: usize, out: *mut f32, out_len: usize) -> inoise_result {
                // SAFETY: as in the double version.
                unsafe { run_boxes::<$h, f32, elem!(f32, $d)>(field, lo, hi, n, out, out_len, $rust) }
            }
        )* }
    };
}

/// Point batches with gradients.
macro_rules! point_slope_batches {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, $d:tt, $rust:path, $what:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = concat!("`", $what, "` of every point, laid out as in the batch without gradients: `values[i]` receives point `i`'s value and `grads[", stringify!($d), " * i + axis]` its gradient; `values_len` must be `n` and `grads_len` `", stringify!($d), " * n`.", batch_errors!())]
            fn $name64(field: *const $h, points: *const f64, n: usize, values: *mut f64, values_len: usize, grads: *mut f64, grads_len: usize) -> inoise_result {
                // SAFETY: the caller's pointers, checked by `run_points_deriv`.
                unsafe { run_points_deriv::<$h, f64, elem!(f64, $d)>(field, points, n, values, values_len, grads, grads_len, $rust) }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float`.")]
            fn $name32(field: *const $h, points: *const f32, n: usize, values: *mut f32, values_len: usize, grads: *mut f32, grads_len: usize) -> inoise_result {
                // SAFETY: as in the double version.
                unsafe { run_points_deriv::<$h, f32, elem!(f32, $d)>(field, points, n, values, values_len, grads, grads_len, $rust) }
            }
        )* }
    };
}

/// Box batches with gradients.
macro_rules! box_slope_batches {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, $d:tt, $rust:path, $what:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = concat!("`", $what, "` of every box, laid out as in the batch without gradients: `values[i]` receives box `i`'s mean and `grads[", stringify!($d), " * i + axis]` its gradient; `values_len` must be `n` and `grads_len` `", stringify!($d), " * n`.", batch_errors!())]
            fn $name64(field: *const $h, lo: *const f64, hi: *const f64, n: usize, values: *mut f64, values_len: usize, grads: *mut f64, grads_len: usize) -> inoise_result {
                // SAFETY: the caller's pointers, checked by `run_boxes_deriv`.
                unsafe { run_boxes_deriv::<$h, f64, elem!(f64, $d)>(field, lo, hi, n, values, values_len, grads, grads_len, $rust) }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float`.")]
            fn $name32(field: *const $h, lo: *const f32, hi: *const f32, n: usize, values: *mut f32, values_len: usize, grads: *mut f32, grads_len: usize) -> inoise_result {
                // SAFETY: as in the double version.
                unsafe { run_boxes_deriv::<$h, f32, elem!(f32, $d)>(field, lo, hi, n, values, values_len, grads, grads_len, $rust) }
            }
        )* }
    };
}

point_batches! { NOISE_BATCHES;
    (inoise_noise1_batch, inoise_noise1_batchf, inoise_perlin, 1, batch::noise1, "inoise_noise1"),
    (inoise_noise2_batch, inoise_noise2_batchf, inoise_perlin, 2, batch::noise2, "inoise_noise2"),
    (inoise_noise3_batch, inoise_noise3_batchf, inoise_perlin, 3, batch::noise3, "inoise_noise3"),
    (inoise_noise4_batch, inoise_noise4_batchf, inoise_perlin, 4, batch::noise4, "inoise_noise4"),
    (inoise_fbm1_batch, inoise_fbm1_batchf, inoise_fbm, 1, batch::fbm1, "inoise_fbm1"),
    (inoise_fbm2_batch, inoise_fbm2_batchf, inoise_fbm, 2, batch::fbm2, "inoise_fbm2"),
    (inoise_fbm3_batch, inoise_fbm3_batchf, inoise_fbm, 3, batch::fbm3, "inoise_fbm3"),
    (inoise_fbm4_batch, inoise_fbm4_batchf, inoise_fbm, 4, batch::fbm4, "inoise_fbm4"),
}

box_batches! { BOX_BATCHES;
    (inoise_inoise1_batch, inoise_inoise1_batchf, inoise_perlin, 1, batch::inoise1, "inoise_inoise1"),
    (inoise_inoise2_batch, inoise_inoise2_batchf, inoise_perlin, 2, batch::inoise2, "inoise_inoise2"),
    (inoise_inoise3_batch, inoise_inoise3_batchf, inoise_perlin, 3, batch::inoise3, "inoise_inoise3"),
    (inoise_inoise4_batch, inoise_inoise4_batchf, inoise_perlin, 4, batch::inoise4, "inoise_inoise4"),
    (inoise_ifbm1_batch, inoise_ifbm1_batchf, inoise_fbm, 1, batch::ifbm1, "inoise_ifbm1"),
    (inoise_ifbm2_batch, inoise_ifbm2_batchf, inoise_fbm, 2, batch::ifbm2, "inoise_ifbm2"),
    (inoise_ifbm3_batch, inoise_ifbm3_batchf, inoise_fbm, 3, batch::ifbm3, "inoise_ifbm3"),
    (inoise_ifbm4_batch, inoise_ifbm4_batchf, inoise_fbm, 4, batch::ifbm4, "inoise_ifbm4"),
}

point_slope_batches! { NOISE_DERIV_BATCHES;
    (inoise_noise1_deriv_batch, inoise_noise1_deriv_batchf, inoise_perlin, 1, batch::noise1_deriv, "inoise_noise1_deriv"),
    (inoise_noise2_deriv_batch, inoise_noise2_deriv_batchf, inoise_perlin, 2, batch::noise2_deriv, "inoise_noise2_deriv"),
    (inoise_noise3_deriv_batch, inoise_noise3_deriv_batchf, inoise_perlin, 3, batch::noise3_deriv, "inoise_noise3_deriv"),
    (inoise_noise4_deriv_batch, inoise_noise4_deriv_batchf, inoise_perlin, 4, batch::noise4_deriv, "inoise_noise4_deriv"),
    (inoise_fbm1_deriv_batch, inoise_fbm1_deriv_batchf, inoise_fbm, 1, batch::fbm1_deriv, "inoise_fbm1_deriv"),
    (inoise_fbm2_deriv_batch, inoise_fbm2_deriv_batchf, inoise_fbm, 2, batch::fbm2_deriv, "inoise_fbm2_deriv"),
    (inoise_fbm3_deriv_batch, inoise_fbm3_deriv_batchf, inoise_fbm, 3, batch::fbm3_deriv, "inoise_fbm3_deriv"),
    (inoise_fbm4_deriv_batch, inoise_fbm4_deriv_batchf, inoise_fbm, 4, batch::fbm4_deriv, "inoise_fbm4_deriv"),
}

box_slope_batches! { BOX_DERIV_BATCHES;
    (inoise_inoise1_deriv_batch, inoise_inoise1_deriv_batchf, inoise_perlin, 1, batch::inoise1_deriv, "inoise_inoise1_deriv"),
    (inoise_inoise2_deriv_batch, inoise_inoise2_deriv_batchf, inoise_perlin, 2, batch::inoise2_deriv, "inoise_inoise2_deriv"),
    (inoise_inoise3_deriv_batch, inoise_inoise3_deriv_batchf, inoise_perlin, 3, batch::inoise3_deriv, "inoise_inoise3_deriv"),
    (inoise_inoise4_deriv_batch, inoise_inoise4_deriv_batchf, inoise_perlin, 4, batch::inoise4_deriv, "inoise_inoise4_deriv"),
    (inoise_ifbm1_deriv_batch, inoise_ifbm1_deriv_batchf, inoise_fbm, 1, batch::ifbm1_deriv, "inoise_ifbm1_deriv"),
    (inoise_ifbm2_deriv_batch, inoise_ifbm2_deriv_batchf, inoise_fbm, 2, batch::ifbm2_deriv, "inoise_ifbm2_deriv"),
    (inoise_ifbm3_deriv_batch, inoise_ifbm3_deriv_batchf, inoise_fbm, 3, batch::ifbm3_deriv, "inoise_ifbm3_deriv"),
    (inoise_ifbm4_deriv_batch, inoise_ifbm4_deriv_batchf, inoise_fbm, 4, batch::ifbm4_deriv, "inoise_ifbm4_deriv"),
}
