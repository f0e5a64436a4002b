//! Grids of points and of exact texel means, in FastNoise2's shape (origin, step and count per
//! axis, one output buffer in row-major order) plus the output's length.

use inoise_core::{Float, Grid, GridError};
use inoise_simd::grid;

use crate::ffi::{Elem, Handle, buffer, disjoint, elements, exports, slice_mut, status};
use crate::fields::{inoise_fbm, inoise_perlin};
use crate::result::inoise_result;

/// `run(field, grid, out)` after every check: [`slopes`] with no gradient buffer, whose checks
/// an empty buffer passes.
///
/// # Safety
/// `field` is NULL or a live handle; `out`, if not NULL, holds `out_len` writable elements.
unsafe fn values<H: Handle, T: Float + Elem<Scalar = T>, const D: usize>(
    field: *const H,
    origin: [T; D],
    step: [T; D],
    size: [usize; D],
    out: *mut T,
    out_len: usize,
    run: impl FnOnce(&H::Field, &Grid<T, D>, &mut [T]) -> Result<(), GridError>,
) -> inoise_result {
    let no_grads = core::ptr::null_mut();
    // SAFETY: the caller's contract, and an empty gradient buffer.
    unsafe { slopes(field, origin, step, size, out, out_len, no_grads, 0, |f, g, v, _| run(f, g, v)) }
}

/// `run(field, grid, values, grads)` after every check.
///
/// # Safety
/// As [`values`].
#[allow(clippy::too_many_arguments)]
unsafe fn slopes<H: Handle, T: Float + Elem<Scalar = T>, const D: usize>(
    field: *const H,
    origin: [T; D],
    step: [T; D],
    size: [usize; D],
    values: *mut T,
    values_len: usize,
    grads: *mut T,
    grads_len: usize,
    run: impl FnOnce(&H::Field, &Grid<T, D>, &mut [T], &mut [[T; D]]) -> Result<(), GridError>,
) -> inoise_result {
    status(|| {
        // SAFETY: the caller passes NULL or a live handle.
        let field = unsafe { H::get(field) }?;
        let v = buffer(values, values_len)?;
        let g = buffer(grads, grads_len)?;
        disjoint(&[&v, &g], &[])?;
        let grid = Grid::new(origin, step, size)?;
        let grad_elems = elements::<[T; D]>(grads_len)?;
        // SAFETY: checked (NULL only if empty, aligned, in range, disjoint); the lengths are
        // the caller's; `[T; D]` is `D` consecutive `T`. Both may be uninitialised (see
        // `slice_mut`).
        let (values, grads) =
            unsafe { (slice_mut(values, values_len), slice_mut(grads.cast::<[T; D]>(), grad_elems)) };
        Ok(run(field, &grid, values, grads)?)
    })
}

/// What every grid says, with the formulas of its dimension (`2` or `3`) and its errors
/// (`values`: one output, `slopes`: two).
macro_rules! grid_doc {
    ($what:literal, 2, $outputs:tt) => {
        grid_doc!(@ $what, "(i, j)", "(x0 + dx * i, y0 + dy * j)", "i + nx * j", "a row-major image (`[y][x]`)", $outputs)
    };
    ($what:literal, 3, $outputs:tt) => {
        grid_doc!(@ $what, "(i, j, k)", "(x0 + dx * i, y0 + dy * j, z0 + dz * k)", "i + nx * (j + ny * k)", "a row-major volume (`[z][y][x]`)", $outputs)
    };
    (@ $what:literal, $point:literal, $coords:literal, $index:literal, $shape:literal, $outputs:tt) => {
        concat!(
            $what,
            " The grid has `nx` points on the x axis from `x0` by `dx` (and so on): point `", $point, "` is `", $coords,
            "`, computed in the grid's type, one multiplication and one addition each, rounded (no fused multiply-add); a negative step runs the axis backwards. Element `", $index,
            "` of the output is point (or texel) `", $point, "`: x fastest, ", $shape,
            ". A grid with a count of 0 has no points and returns at once (its outputs may be NULL, with lengths of 0). Runs on `inoise_simd_backend()`.\n\nErrors (nothing is written on any): `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for the handle or an output, `INOISE_INVALID_GRID_STEP` for a step of zero, NaN or ±∞, `INOISE_TOO_LARGE` if the number of points or a buffer's size overflows, ",
            grid_doc!(@overlap $outputs),
            "`INOISE_LENGTH_MISMATCH` unless each length is as stated."
        )
    };
    (@overlap values) => { "" };
    (@overlap slopes) => { "`INOISE_OVERLAPPING_BUFFERS` if the two outputs overlap, " };
}

/// Grids of values: `$o` the origin, `$s` the step and `$n` the count of each axis.
macro_rules! value_grids {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, [$($o:ident),+], [$($s:ident),+], [$($n:ident),+], $rust:path, $d:tt, $what:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = grid_doc!($what, $d, values)]
            fn $name64(field: *const $h, $($o: f64,)+ $($s: f64,)+ $($n: usize,)+ out: *mut f64, out_len: usize) -> inoise_result {
                // SAFETY: the caller's pointers, checked by `values`.
                unsafe { values(field, [$($o),+], [$($s),+], [$($n),+], out, out_len, $rust) }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float`: origin and step are floats and each point's coordinates are computed in `float` (`out_len` counts floats).")]
            fn $name32(field: *const $h, $($o: f32,)+ $($s: f32,)+ $($n: usize,)+ out: *mut f32, out_len: usize) -> inoise_result {
                // SAFETY: as in the double version.
                unsafe { values(field, [$($o),+], [$($s),+], [$($n),+], out, out_len, $rust) }
            }
        )* }
    };
}

/// Grids of values and gradients.
macro_rules! slope_grids {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, [$($o:ident),+], [$($s:ident),+], [$($n:ident),+], $rust:path, $d:tt, $what:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = grid_doc!($what, $d, slopes)]
            fn $name64(field: *const $h, $($o: f64,)+ $($s: f64,)+ $($n: usize,)+ values: *mut f64, values_len: usize, grads: *mut f64, grads_len: usize) -> inoise_result {
                // SAFETY: the caller's pointers, checked by `slopes`.
                unsafe { slopes(field, [$($o),+], [$($s),+], [$($n),+], values, values_len, grads, grads_len, $rust) }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float`: origin and step are floats and each point's coordinates are computed in `float`.")]
            fn $name32(field: *const $h, $($o: f32,)+ $($s: f32,)+ $($n: usize,)+ values: *mut f32, values_len: usize, grads: *mut f32, grads_len: usize) -> inoise_result {
                // SAFETY: as in the double version.
                unsafe { slopes(field, [$($o),+], [$($s),+], [$($n),+], values, values_len, grads, grads_len, $rust) }
            }
        )* }
    };
}

value_grids! { VALUE_GRIDS;
    (inoise_noise2_grid, inoise_noise2_gridf, inoise_perlin, [x0, y0], [dx, dy], [nx, ny], grid::noise2, 2,
     "`inoise_noise2` at every point of a grid into `out` (`out_len` must be `nx * ny`): the bits of one call per point."),
    (inoise_noise3_grid, inoise_noise3_gridf, inoise_perlin, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::noise3, 3,
     "`inoise_noise3` at every point of a grid into `out` (`out_len` must be `nx * ny * nz`): the bits of one call per point."),
    (inoise_inoise2_grid, inoise_inoise2_gridf, inoise_perlin, [x0, y0], [dx, dy], [nx, ny], grid::inoise2, 2,
     "The exact mean of `inoise_noise2` over every texel of a grid into `out` (`out_len` must be `nx * ny`): texel `(i, j)` is the box from point `(i, j)` to point `(i + 1, j + 1)`, so neighbouring texels share their edges to the bit. Rows share their sums: within 1e-13 of `inoise_inoise2` of each texel in double (the same bits on every backend and platform), that value or a neighbour in float."),
    (inoise_inoise3_grid, inoise_inoise3_gridf, inoise_perlin, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::inoise3, 3,
     "The exact mean of `inoise_noise3` over every texel of a grid into `out` (`out_len` must be `nx * ny * nz`), texels as in `inoise_inoise2_grid`."),
    (inoise_fbm2_grid, inoise_fbm2_gridf, inoise_fbm, [x0, y0], [dx, dy], [nx, ny], grid::fbm2, 2,
     "`inoise_fbm2` at every point of a grid into `out` (`out_len` must be `nx * ny`): the bits of one call per point."),
    (inoise_fbm3_grid, inoise_fbm3_gridf, inoise_fbm, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::fbm3, 3,
     "`inoise_fbm3` at every point of a grid into `out` (`out_len` must be `nx * ny * nz`): the bits of one call per point."),
    (inoise_ifbm2_grid, inoise_ifbm2_gridf, inoise_fbm, [x0, y0], [dx, dy], [nx, ny], grid::ifbm2, 2,
     "The exact mean of the fBm over every texel of a grid into `out` (`out_len` must be `nx * ny`), texels as in `inoise_inoise2_grid`: a texture without aliasing (within the sum of the amplitudes times 1e-12 of `inoise_ifbm2` per texel)."),
    (inoise_ifbm3_grid, inoise_ifbm3_gridf, inoise_fbm, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::ifbm3, 3,
     "The exact mean of the fBm over every texel of a 3D grid into `out` (`out_len` must be `nx * ny * nz`), texels as in `inoise_inoise2_grid`."),
}

slope_grids! { SLOPE_GRIDS;
    (inoise_noise2_deriv_grid, inoise_noise2_deriv_gridf, inoise_perlin, [x0, y0], [dx, dy], [nx, ny], grid::noise2_deriv, 2,
     "`inoise_noise2_deriv` at every point of a grid: `values[p]` and `grads[2 * p + axis]` for element `p` (`values_len` must be `nx * ny`, `grads_len` twice that)."),
    (inoise_noise3_deriv_grid, inoise_noise3_deriv_gridf, inoise_perlin, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::noise3_deriv, 3,
     "`inoise_noise3_deriv` at every point of a grid: `values[p]` and `grads[3 * p + axis]` (`values_len` must be `nx * ny * nz`, `grads_len` three times that)."),
    (inoise_inoise2_deriv_grid, inoise_inoise2_deriv_gridf, inoise_perlin, [x0, y0], [dx, dy], [nx, ny], grid::inoise2_deriv, 2,
     "`inoise_inoise2_deriv` of every texel of a grid (texels as in `inoise_inoise2_grid`): `values[p]` and `grads[2 * p + axis]` (`values_len` must be `nx * ny`, `grads_len` twice that)."),
    (inoise_inoise3_deriv_grid, inoise_inoise3_deriv_gridf, inoise_perlin, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::inoise3_deriv, 3,
     "`inoise_inoise3_deriv` of every texel of a grid: `values[p]` and `grads[3 * p + axis]` (`values_len` must be `nx * ny * nz`, `grads_len` three times that)."),
    (inoise_fbm2_deriv_grid, inoise_fbm2_deriv_gridf, inoise_fbm, [x0, y0], [dx, dy], [nx, ny], grid::fbm2_deriv, 2,
     "`inoise_fbm2_deriv` at every point of a grid: `values[p]` and `grads[2 * p + axis]` (`values_len` must be `nx * ny`, `grads_len` twice that)."),
    (inoise_fbm3_deriv_grid, inoise_fbm3_deriv_gridf, inoise_fbm, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::fbm3_deriv, 3,
     "`inoise_fbm3_deriv` at every point of a grid: `values[p]` and `grads[3 * p + axis]` (`values_len` must be `nx * ny * nz`, `grads_len` three times that)."),
    (inoise_ifbm2_deriv_grid, inoise_ifbm2_deriv_gridf, inoise_fbm, [x0, y0], [dx, dy], [nx, ny], grid::ifbm2_deriv, 2,
     "`inoise_ifbm2_deriv` of every texel of a grid: `values[p]` and `grads[2 * p + axis]` (`values_len` must be `nx * ny`, `grads_len` twice that)."),
    (inoise_ifbm3_deriv_grid, inoise_ifbm3_deriv_gridf, inoise_fbm, [x0, y0, z0], [dx, dy, dz], [nx, ny, nz], grid::ifbm3_deriv, 3,
     "`inoise_ifbm3_deriv` of every texel of a grid: `values[p]` and `grads[3 * p + axis]` (`values_len` must be `nx * ny * nz`, `grads_len` three times that)."),
}
