//! Pixel footprints: the plain structs `inoise_footprint2` and `inoise_footprint3`, their two
//! constructors, and the footprint means of a field or an fBm, one at a time or in batches.

use inoise_core::{Footprint, LengthError};
use inoise_simd::batch;

use crate::ffi::{BUG, Handle, buffer, disjoint, exports, pointer, put, put_slope, slice, slice_mut, status};
use crate::fields::{inoise_fbm, inoise_perlin};
use crate::result::inoise_result;

/// A pixel's footprint in 2D texture space (C: `inoise_footprint2`, a plain struct): the
/// texture points seen through the pixel's four corners, in the order `(x0, y0)`, `(x1, y0)`,
/// `(x1, y1)`, `(x0, y1)` of the pixel, and the most box means its mean may take (1 to
/// [`Footprint::MAX_PROBES`]).
#[allow(non_camel_case_types)]
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct inoise_footprint2 {
    /// `corners[k][axis]`, in lattice cells.
    pub corners: [[f64; 2]; 4],
    /// At most this many box means (probes), 1 to [`Footprint::MAX_PROBES`].
    pub max_probes: u32,
}

/// A footprint in 3D texture space (C: `inoise_footprint3`): a surface patch of a solid
/// texture, as [`inoise_footprint2`].
#[allow(non_camel_case_types)]
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct inoise_footprint3 {
    /// `corners[k][axis]`, in lattice cells.
    pub corners: [[f64; 3]; 4],
    /// At most this many box means (probes), 1 to [`Footprint::MAX_PROBES`].
    pub max_probes: u32,
}

/// `max_probes` as the Rust API takes it.
fn probes(max_probes: u32) -> Result<usize, inoise_result> {
    // `with_max_probes` checks the range.
    usize::try_from(max_probes).map_err(|_| inoise_result::INVALID_PROBES)
}

/// The C struct of a footprint and its Rust value.
pub(crate) trait CFootprint: Copy {
    /// The Rust footprint.
    type Rust: Copy;
    /// A footprint to fill arrays with before they are overwritten.
    fn placeholder() -> Self::Rust;
    /// The Rust footprint, or `INOISE_INVALID_PROBES`.
    fn rust(&self) -> Result<Self::Rust, inoise_result>;
}

macro_rules! c_footprint {
    ($c:ident, $d:literal) => {
        impl CFootprint for $c {
            type Rust = Footprint<f64, $d>;
            fn placeholder() -> Self::Rust {
                Footprint::from_corners([[0.0; $d]; 4])
            }
            fn rust(&self) -> Result<Self::Rust, inoise_result> {
                Ok(Footprint::from_corners(self.corners).with_max_probes(probes(self.max_probes)?)?)
            }
        }
    };
}
c_footprint!(inoise_footprint2, 2);
c_footprint!(inoise_footprint3, 3);

/// The footprints a batch converts at a time, on the stack.
const CHUNK: usize = 64;

/// The footprint `*fp` as Rust's, after the pointer checks.
///
/// # Safety
/// `fp` is NULL or points to a readable struct.
unsafe fn read<F: CFootprint>(fp: *const F) -> Result<F::Rust, inoise_result> {
    pointer(fp)?;
    // SAFETY: not NULL and aligned; the caller's struct, copied out (every bit pattern of its
    // fields is a value).
    unsafe { fp.read() }.rust()
}

/// `run(field, footprint)` written to `*out`.
///
/// # Safety
/// `field` is NULL or a live handle, `fp` NULL or readable, `out` NULL or writable.
unsafe fn mean<H: Handle, F: CFootprint>(
    field: *const H,
    fp: *const F,
    out: *mut f64,
    run: impl FnOnce(&H::Field, &F::Rust) -> f64,
) -> inoise_result {
    status(|| {
        // SAFETY: the caller passes NULL or a live handle, and NULL or a readable `fp`.
        let (field, rust) = unsafe { (H::get(field)?, read(fp)?) };
        disjoint(&[&buffer(out, 1)?], &[&buffer(fp, 1)?])?;
        // SAFETY: `out` checked; the caller's.
        unsafe { put(out, run(field, &rust)) };
        Ok(())
    })
}

/// `run(field, footprint)`, a mean and its 2D gradient, written to `*value` and `grad[0..2]`.
///
/// # Safety
/// As [`mean`].
unsafe fn mean_deriv<H: Handle>(
    field: *const H,
    fp: *const inoise_footprint2,
    value: *mut f64,
    grad: *mut f64,
    run: impl FnOnce(&H::Field, &Footprint<f64, 2>) -> (f64, [f64; 2]),
) -> inoise_result {
    status(|| {
        // SAFETY: as in `mean`.
        let (field, rust) = unsafe { (H::get(field)?, read(fp)?) };
        // SAFETY: the caller passes NULL or writable `value` and `grad`.
        unsafe { put_slope(value, grad, &[&buffer(fp, 1)?], || run(field, &rust)) }
    })
}

/// The checks of a footprint batch, then `run(field, chunk, out_chunk, grads_chunk)` over
/// chunks of [`CHUNK`] footprints converted on the stack (`grads_chunk` empty without
/// gradients).
///
/// # Safety
/// `field` NULL or a live handle; each non-NULL buffer holds the elements its length says
/// (`fps` initialised, `values` and `grads` writable).
#[allow(clippy::too_many_arguments)]
unsafe fn means<H: Handle, F: CFootprint>(
    field: *const H,
    fps: *const F,
    n: usize,
    values: *mut f64,
    values_len: usize,
    grads: Option<(*mut f64, usize)>,
    mut run: impl FnMut(&H::Field, &[F::Rust], &mut [f64], &mut [[f64; 2]]) -> Result<(), LengthError>,
) -> inoise_result {
    status(|| {
        // SAFETY: the caller passes NULL or a live handle.
        let field = unsafe { H::get(field) }?;
        let input = buffer(fps, n)?;
        let v = buffer(values, values_len)?;
        // Without gradients: no buffer (an empty range, which overlaps nothing) of no elements.
        let (grads, grads_len, want) = match grads {
            Some((p, len)) => (p, len, n.checked_mul(2)),
            None => (core::ptr::null_mut(), 0, Some(0)),
        };
        let g = buffer(grads, grads_len)?;
        disjoint(&[&v, &g], &[&input])?;
        LengthError::check("values", n, values_len)?;
        if Some(grads_len) != want {
            return Err(inoise_result::LENGTH_MISMATCH);
        }
        // SAFETY: checked (NULL only if empty, aligned, in range, disjoint); sizes are the
        // caller's (`grads_len` is `2 * n` or 0); the outputs may be uninitialised (see
        // `slice_mut`).
        let (fps, values, grads) = unsafe {
            (slice(fps, n), slice_mut(values, n), slice_mut(grads.cast::<[f64; 2]>(), grads_len / 2))
        };
        // Every footprint is checked before anything is written, so that the conversions
        // below cannot fail.
        for fp in fps {
            fp.rust()?;
        }
        // With gradients there are as many chunks of them as of footprints; without, every
        // chunk of footprints gets an empty slice.
        let no_grads = core::iter::repeat_with(|| -> &mut [[f64; 2]] { &mut [] });
        let grad_chunks = grads.chunks_mut(CHUNK).chain(no_grads);
        let mut converted = [F::placeholder(); CHUNK];
        for ((chunk, out), g) in fps.chunks(CHUNK).zip(values.chunks_mut(CHUNK)).zip(grad_chunks) {
            for (c, fp) in converted.iter_mut().zip(chunk) {
                *c = fp.rust().map_err(|_| BUG)?;
            }
            // A chunk holds at most `CHUNK` footprints, and its outputs are as many.
            let converted = converted.get(..chunk.len()).ok_or(BUG)?;
            run(field, converted, out, g).map_err(|_| BUG)?;
        }
        Ok(())
    })
}

/// What every footprint batch says about its errors.
macro_rules! footprint_errors {
    () => {
        "\n\nErrors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for a handle or buffer, `INOISE_TOO_LARGE` if a buffer's size overflows, `INOISE_OVERLAPPING_BUFFERS` if an output overlaps the footprints or the other output, `INOISE_LENGTH_MISMATCH` unless each length is as stated, `INOISE_INVALID_PROBES` if a footprint's `max_probes` is 0 or above `INOISE_MAX_PROBES`."
    };
}

exports! { FOOTPRINTS;
    /// The footprint seen through a pixel's four corners: `corners` holds 8 doubles, the
    /// texture points `(x, y)` traced through the pixel's corners in the order `(x0, y0)`,
    /// `(x1, y0)`, `(x1, y1)`, `(x0, y1)` of the pixel (either orientation), in lattice cells;
    /// the means estimate the mean over the pixel in screen space, the bilinear map of these
    /// corners (Rust: `Footprint::from_corners`). Any corners are accepted: non-finite ones make
    /// the means NaN, four equal ones give the point value. `max_probes` (1 to
    /// `INOISE_MAX_PROBES`; `INOISE_DEFAULT_MAX_PROBES` is the Rust API's default) bounds the
    /// box means a mean takes.
    ///
    /// Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT`, `INOISE_INVALID_PROBES`,
    /// `INOISE_OVERLAPPING_BUFFERS` if `*out` overlaps an input; `*out` is then left as it was.
    fn inoise_footprint2_from_corners(corners: *const f64, max_probes: u32, out: *mut inoise_footprint2) -> inoise_result {
        status(|| {
            let input = buffer(corners, 8)?;
            disjoint(&[&buffer(out, 1)?], &[&input])?;
            // SAFETY: checked; the caller's `corners` holds 8 doubles.
            let c = unsafe { corners.cast::<[[f64; 2]; 4]>().read() };
            let fp = inoise_footprint2 { corners: c, max_probes };
            fp.rust()?;
            // SAFETY: checked; the caller's.
            unsafe { put(out, fp) };
            Ok(())
        })
    }

    /// The parallelogram `center ± dpdx/2 ± dpdy/2`: a pixel's footprint from its centre's
    /// texture coordinates and their screen-space derivatives (GLSL `textureGrad`, OSL
    /// `Dx`/`Dy`); each holds 2 doubles, in lattice cells (per pixel for the derivatives).
    /// Corner k is `center + sx * 0.5 * dpdx + sy * 0.5 * dpdy` with `(sx, sy)` = (−1, −1),
    /// (1, −1), (1, 1), (−1, 1), in double (Rust: `Footprint::from_derivatives`).
    ///
    /// Errors: as `inoise_footprint2_from_corners`.
    fn inoise_footprint2_from_derivatives(
        center: *const f64,
        dpdx: *const f64,
        dpdy: *const f64,
        max_probes: u32,
        out: *mut inoise_footprint2,
    ) -> inoise_result {
        status(|| {
            let inputs = [buffer(center, 2)?, buffer(dpdx, 2)?, buffer(dpdy, 2)?];
            disjoint(&[&buffer(out, 1)?], &[&inputs[0], &inputs[1], &inputs[2]])?;
            // SAFETY: checked; the caller's arrays hold 2 doubles each.
            let (c, dx, dy) = unsafe { (center.cast::<[f64; 2]>().read(), dpdx.cast::<[f64; 2]>().read(), dpdy.cast::<[f64; 2]>().read()) };
            let fp = Footprint::<f64, 2>::from_derivatives(c, dx, dy).with_max_probes(probes(max_probes)?)?;
            // SAFETY: checked; the caller's.
            unsafe { put(out, inoise_footprint2 { corners: fp.corners(), max_probes }) };
            Ok(())
        })
    }

    /// `inoise_footprint2_from_corners` in 3D: `corners` holds 12 doubles, four `(x, y, z)`
    /// points (a surface patch of a solid texture).
    fn inoise_footprint3_from_corners(corners: *const f64, max_probes: u32, out: *mut inoise_footprint3) -> inoise_result {
        status(|| {
            let input = buffer(corners, 12)?;
            disjoint(&[&buffer(out, 1)?], &[&input])?;
            // SAFETY: checked; the caller's `corners` holds 12 doubles.
            let c = unsafe { corners.cast::<[[f64; 3]; 4]>().read() };
            let fp = inoise_footprint3 { corners: c, max_probes };
            fp.rust()?;
            // SAFETY: checked; the caller's.
            unsafe { put(out, fp) };
            Ok(())
        })
    }

    /// `inoise_footprint2_from_derivatives` in 3D: `center`, `dpdx` and `dpdy` hold 3 doubles
    /// each.
    fn inoise_footprint3_from_derivatives(
        center: *const f64,
        dpdx: *const f64,
        dpdy: *const f64,
        max_probes: u32,
        out: *mut inoise_footprint3,
    ) -> inoise_result {
        status(|| {
            let inputs = [buffer(center, 3)?, buffer(dpdx, 3)?, buffer(dpdy, 3)?];
            disjoint(&[&buffer(out, 1)?], &[&inputs[0], &inputs[1], &inputs[2]])?;
            // SAFETY: checked; the caller's arrays hold 3 doubles each.
            let (c, dx, dy) = unsafe { (center.cast::<[f64; 3]>().read(), dpdx.cast::<[f64; 3]>().read(), dpdy.cast::<[f64; 3]>().read()) };
            let fp = Footprint::<f64, 3>::from_derivatives(c, dx, dy).with_max_probes(probes(max_probes)?)?;
            // SAFETY: checked; the caller's.
            unsafe { put(out, inoise_footprint3 { corners: fp.corners(), max_probes }) };
            Ok(())
        })
    }

    /// The mean of `inoise_noise2` over the pixel whose footprint is `*fp` (Rust:
    /// `Perlin::inoise2_footprint`): a weighted sum of at most `fp->max_probes` exact box
    /// means; an axis-aligned rectangle gives `inoise_inoise2`'s bits. NaN if a corner is not
    /// finite. Written to `*out`.
    ///
    /// Errors: `INOISE_NULL_ARGUMENT`, `INOISE_MISALIGNED_ARGUMENT`, `INOISE_INVALID_PROBES`,
    /// `INOISE_OVERLAPPING_BUFFERS` if an output overlaps `*fp` (or, with a gradient, the other
    /// output); nothing is written.
    fn inoise_inoise2_footprint(field: *const inoise_perlin, fp: *const inoise_footprint2, out: *mut f64) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `mean`.
        unsafe { mean(field, fp, out, |n, fp| n.inoise2_footprint(fp)) }
    }

    /// `inoise_inoise2_footprint` and its gradient for a shift of the footprint, to `*value`
    /// and `grad[0..2]` (Rust: `Perlin::inoise2_footprint_deriv`).
    ///
    /// Errors: as `inoise_inoise2_footprint`; nothing is written.
    fn inoise_inoise2_footprint_deriv(field: *const inoise_perlin, fp: *const inoise_footprint2, value: *mut f64, grad: *mut f64) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `mean_deriv`.
        unsafe { mean_deriv(field, fp, value, grad, |n, fp| n.inoise2_footprint_deriv(fp)) }
    }

    /// The mean of `inoise_noise3` over a 3D footprint (Rust: `Perlin::inoise3_footprint`): a
    /// patch in an axis plane is cut as in 2D, a tilted one becomes a grid of boxes.
    ///
    /// Errors: as `inoise_inoise2_footprint`; nothing is written.
    fn inoise_inoise3_footprint(field: *const inoise_perlin, fp: *const inoise_footprint3, out: *mut f64) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `mean`.
        unsafe { mean(field, fp, out, |n, fp| n.inoise3_footprint(fp)) }
    }

    /// The mean of the fBm over the pixel whose footprint is `*fp` (Rust:
    /// `Fbm::ifbm2_footprint`): filtered fBm, the call a renderer makes per pixel. The probes
    /// follow the octaves' cell sizes; an axis-aligned rectangle gives `inoise_ifbm2`'s bits.
    ///
    /// Errors: as `inoise_inoise2_footprint`; nothing is written.
    fn inoise_ifbm2_footprint(fbm: *const inoise_fbm, fp: *const inoise_footprint2, out: *mut f64) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `mean`.
        unsafe { mean(fbm, fp, out, |f, fp| f.ifbm2_footprint(fp)) }
    }

    /// `inoise_ifbm2_footprint` and its gradient, to `*value` and `grad[0..2]`: the normal of
    /// a height field filtered over the pixel (Rust: `Fbm::ifbm2_footprint_deriv`).
    ///
    /// Errors: as `inoise_inoise2_footprint`; nothing is written.
    fn inoise_ifbm2_footprint_deriv(fbm: *const inoise_fbm, fp: *const inoise_footprint2, value: *mut f64, grad: *mut f64) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `mean_deriv`.
        unsafe { mean_deriv(fbm, fp, value, grad, |f, fp| f.ifbm2_footprint_deriv(fp)) }
    }

    /// The mean of the fBm over a 3D footprint (Rust: `Fbm::ifbm3_footprint`).
    ///
    /// Errors: as `inoise_inoise2_footprint`; nothing is written.
    fn inoise_ifbm3_footprint(fbm: *const inoise_fbm, fp: *const inoise_footprint3, out: *mut f64) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `mean`.
        unsafe { mean(fbm, fp, out, |f, fp| f.ifbm3_footprint(fp)) }
    }
}

exports! { FOOTPRINT_BATCHES;
    #[doc = concat!("`inoise_inoise2_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len` must be `n`), the probes of neighbouring footprints evaluated together as batches of box means on `inoise_simd_backend()`: the bits of one call per footprint.", footprint_errors!())]
    fn inoise_inoise2_footprint_batch(field: *const inoise_perlin, fps: *const inoise_footprint2, n: usize, out: *mut f64, out_len: usize) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `means`.
        unsafe { means(field, fps, n, out, out_len, None, |f, fp, o, _| batch::inoise2_footprint(f, fp, o)) }
    }

    #[doc = concat!("`inoise_inoise2_footprint_deriv` of each of the `n` footprints: `values[i]` and `grads[2 * i + axis]` (`values_len` must be `n`, `grads_len` `2 * n`).", footprint_errors!())]
    fn inoise_inoise2_footprint_deriv_batch(field: *const inoise_perlin, fps: *const inoise_footprint2, n: usize, values: *mut f64, values_len: usize, grads: *mut f64, grads_len: usize) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `means`.
        unsafe { means(field, fps, n, values, values_len, Some((grads, grads_len)), batch::inoise2_footprint_deriv) }
    }

    #[doc = concat!("`inoise_inoise3_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len` must be `n`).", footprint_errors!())]
    fn inoise_inoise3_footprint_batch(field: *const inoise_perlin, fps: *const inoise_footprint3, n: usize, out: *mut f64, out_len: usize) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `means`.
        unsafe { means(field, fps, n, out, out_len, None, |f, fp, o, _| batch::inoise3_footprint(f, fp, o)) }
    }

    #[doc = concat!("`inoise_ifbm2_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len` must be `n`): a row of pixels in one call, the bits of one call per footprint.", footprint_errors!())]
    fn inoise_ifbm2_footprint_batch(fbm: *const inoise_fbm, fps: *const inoise_footprint2, n: usize, out: *mut f64, out_len: usize) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `means`.
        unsafe { means(fbm, fps, n, out, out_len, None, |f, fp, o, _| batch::ifbm2_footprint(f, fp, o)) }
    }

    #[doc = concat!("`inoise_ifbm2_footprint_deriv` of each of the `n` footprints: `values[i]` and `grads[2 * i + axis]` (`values_len` must be `n`, `grads_len` `2 * n`).", footprint_errors!())]
    fn inoise_ifbm2_footprint_deriv_batch(fbm: *const inoise_fbm, fps: *const inoise_footprint2, n: usize, values: *mut f64, values_len: usize, grads: *mut f64, grads_len: usize) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `means`.
        unsafe { means(fbm, fps, n, values, values_len, Some((grads, grads_len)), batch::ifbm2_footprint_deriv) }
    }

    #[doc = concat!("`inoise_ifbm3_footprint` of each of the `n` footprints at `fps` into `out[i]` (`out_len` must be `n`).", footprint_errors!())]
    fn inoise_ifbm3_footprint_batch(fbm: *const inoise_fbm, fps: *const inoise_footprint3, n: usize, out: *mut f64, out_len: usize) -> inoise_result {
        // SAFETY: the caller's pointers, checked by `means`.
        unsafe { means(fbm, fps, n, out, out_len, None, |f, fp, o, _| batch::ifbm3_footprint(f, fp, o)) }
    }
}
