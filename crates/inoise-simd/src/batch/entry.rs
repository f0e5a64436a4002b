//! The batch functions' entry points, one per element type, operation and dimension, each a
//! plain (non-generic) function: they, and every backend's kernels under them, are compiled
//! once, in this crate. Were the public generic functions to dispatch themselves, every crate
//! calling them would compile all the backends' kernels again.

use core::marker::PhantomData;

use inoise_core::{Fbm, Grid, Perlin};

use crate::backend::{Backend, Batchable, dispatch};
use crate::drive::{Boxes, Field, GridRows, GridRun, GridSlices, Io, Op, Points, Run, Slices, takes_fbm};

/// Calls `$m!($($args)*; dims)`, `dims` one entry per dimension: its number, element and
/// gradient types (in terms of `Self`), the names of its batch functions and of the scalar
/// `Fbm` methods they match.
macro_rules! with_dims {
    ($m:ident $(, $args:tt)*) => {
        $m!($($args),*;
            (1, Self, Self, noise1, inoise1, noise1_deriv, inoise1_deriv, fbm1, ifbm1, fbm1_deriv, ifbm1_deriv),
            (2, [Self; 2], [Self; 2], noise2, inoise2, noise2_deriv, inoise2_deriv, fbm2, ifbm2, fbm2_deriv, ifbm2_deriv),
            (3, [Self; 3], [Self; 3], noise3, inoise3, noise3_deriv, inoise3_deriv, fbm3, ifbm3, fbm3_deriv, ifbm3_deriv),
            (4, [Self; 4], [Self; 4], noise4, inoise4, noise4_deriv, inoise4_deriv, fbm4, ifbm4, fbm4_deriv, ifbm4_deriv)
        );
    };
}

macro_rules! entry_trait {
    (; $(($d:literal, $pt:ty, $gt:ty, $noise:ident, $inoise:ident, $nd:ident, $id:ident, $fbm:ident, $ifbm:ident, $fd:ident, $ifd:ident)),*) => {
        /// The entry points for one element type (the slices' lengths already checked).
        pub trait Entry: Sized {
            $(
                fn $noise(b: Backend, f: &Perlin, input: &[$pt], out: &mut [Self]);
                fn $inoise(b: Backend, f: &Perlin, lo: &[$pt], hi: &[$pt], out: &mut [Self]);
                fn $nd(b: Backend, f: &Perlin, input: &[$pt], out: &mut [Self], grads: &mut [$gt]);
                fn $id(b: Backend, f: &Perlin, lo: &[$pt], hi: &[$pt], out: &mut [Self], grads: &mut [$gt]);
                fn $fbm(b: Backend, f: &Fbm, input: &[$pt], out: &mut [Self]);
                fn $ifbm(b: Backend, f: &Fbm, lo: &[$pt], hi: &[$pt], out: &mut [Self]);
                fn $fd(b: Backend, f: &Fbm, input: &[$pt], out: &mut [Self], grads: &mut [$gt]);
                fn $ifd(b: Backend, f: &Fbm, lo: &[$pt], hi: &[$pt], out: &mut [Self], grads: &mut [$gt]);
            )*
        }
    };
}

macro_rules! entry_impl {
    ($t:ty; $(($d:literal, $pt:ty, $gt:ty, $noise:ident, $inoise:ident, $nd:ident, $id:ident, $fbm:ident, $ifbm:ident, $fd:ident, $ifd:ident)),*) => {
        impl Entry for $t {
            $(
                fn $noise(b: Backend, f: &Perlin, input: &[$pt], out: &mut [Self]) {
                    let grads: &mut [$gt] = &mut [];
                    run::<Points, $d, 0>(b, Field::Perlin(f), &mut Slices { lo: input, hi: input, out, grads });
                }
                fn $inoise(b: Backend, f: &Perlin, lo: &[$pt], hi: &[$pt], out: &mut [Self]) {
                    let grads: &mut [$gt] = &mut [];
                    run::<Boxes, $d, 0>(b, Field::Perlin(f), &mut Slices { lo, hi, out, grads });
                }
                fn $nd(b: Backend, f: &Perlin, input: &[$pt], out: &mut [Self], grads: &mut [$gt]) {
                    run::<Points, $d, $d>(b, Field::Perlin(f), &mut Slices { lo: input, hi: input, out, grads });
                }
                fn $id(b: Backend, f: &Perlin, lo: &[$pt], hi: &[$pt], out: &mut [Self], grads: &mut [$gt]) {
                    run::<Boxes, $d, $d>(b, Field::Perlin(f), &mut Slices { lo, hi, out, grads });
                }
                fn $fbm(b: Backend, f: &Fbm, input: &[$pt], out: &mut [Self]) {
                    let grads: &mut [$gt] = &mut [];
                    run::<Points, $d, 0>(b, Field::Fbm(f), &mut Slices { lo: input, hi: input, out, grads });
                }
                fn $ifbm(b: Backend, f: &Fbm, lo: &[$pt], hi: &[$pt], out: &mut [Self]) {
                    let grads: &mut [$gt] = &mut [];
                    run::<Boxes, $d, 0>(b, Field::Fbm(f), &mut Slices { lo, hi, out, grads });
                }
                fn $fd(b: Backend, f: &Fbm, input: &[$pt], out: &mut [Self], grads: &mut [$gt]) {
                    run::<Points, $d, $d>(b, Field::Fbm(f), &mut Slices { lo: input, hi: input, out, grads });
                }
                fn $ifd(b: Backend, f: &Fbm, lo: &[$pt], hi: &[$pt], out: &mut [Self], grads: &mut [$gt]) {
                    run::<Boxes, $d, $d>(b, Field::Fbm(f), &mut Slices { lo, hi, out, grads });
                }
            )*
        }
    };
}

/// As `with_dims`, for the grids (2D and 3D): the dimension, the gradient type, the names of
/// the grid entry points.
macro_rules! with_grid_dims {
    ($m:ident $(, $args:tt)*) => {
        $m!($($args),*;
            (2, [Self; 2], noise2_grid, inoise2_grid, noise2_deriv_grid, inoise2_deriv_grid, fbm2_grid, ifbm2_grid, fbm2_deriv_grid, ifbm2_deriv_grid),
            (3, [Self; 3], noise3_grid, inoise3_grid, noise3_deriv_grid, inoise3_deriv_grid, fbm3_grid, ifbm3_grid, fbm3_deriv_grid, ifbm3_deriv_grid)
        );
    };
}

macro_rules! grid_entry_trait {
    (; $(($d:literal, $gt:ty, $noise:ident, $inoise:ident, $nd:ident, $id:ident, $fbm:ident, $ifbm:ident, $fd:ident, $ifd:ident)),*) => {
        /// The grid entry points for one element type (the output lengths already checked).
        pub trait GridEntry: Sized {
            $(
                fn $noise(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self]);
                fn $inoise(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self]);
                fn $nd(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]);
                fn $id(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]);
                fn $fbm(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self]);
                fn $ifbm(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self]);
                fn $fd(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]);
                fn $ifd(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]);
            )*
        }
    };
}

macro_rules! grid_entry_impl {
    ($t:ty; $(($d:literal, $gt:ty, $noise:ident, $inoise:ident, $nd:ident, $id:ident, $fbm:ident, $ifbm:ident, $fd:ident, $ifd:ident)),*) => {
        impl GridEntry for $t {
            $(
                fn $noise(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self]) {
                    let grads: &mut [$gt] = &mut [];
                    grid_points::<$d, 0>(b, Field::Perlin(f), &mut GridSlices { grid, out, grads });
                }
                fn $inoise(_: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self]) {
                    // The separable texel means of the scalar core: the same on every backend
                    // (and faster than the box kernels texel by texel). The caller checked the
                    // length, the one error.
                    let checked = f.$inoise(grid, out);
                    debug_assert!(checked.is_ok());
                }
                fn $nd(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]) {
                    grid_points::<$d, $d>(b, Field::Perlin(f), &mut GridSlices { grid, out, grads });
                }
                fn $id(b: Backend, f: &Perlin, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]) {
                    run::<Boxes, $d, $d>(b, Field::Perlin(f), &mut GridSlices { grid, out, grads });
                }
                fn $fbm(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self]) {
                    let grads: &mut [$gt] = &mut [];
                    let rows = &mut GridSlices { grid, out, grads };
                    if takes_fbm::<$d>(f) {
                        grid_points::<$d, 0>(b, Field::Fbm(f), rows);
                    } else {
                        run::<Points, $d, 0>(b, Field::Fbm(f), rows);
                    }
                }
                fn $ifbm(_: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self]) {
                    let checked = f.$ifbm(grid, out);
                    debug_assert!(checked.is_ok());
                }
                fn $fd(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]) {
                    let rows = &mut GridSlices { grid, out, grads };
                    if takes_fbm::<$d>(f) {
                        grid_points::<$d, $d>(b, Field::Fbm(f), rows);
                    } else {
                        run::<Points, $d, $d>(b, Field::Fbm(f), rows);
                    }
                }
                fn $ifd(b: Backend, f: &Fbm, grid: &Grid<Self, $d>, out: &mut [Self], grads: &mut [$gt]) {
                    run::<Boxes, $d, $d>(b, Field::Fbm(f), &mut GridSlices { grid, out, grads });
                }
            )*
        }
    };
}

/// The noise over a grid on backend `b`, through the grid job (`drive::GridRun`; an fBm one it
/// takes, `drive::takes_fbm`); a field periodic on one of the `D` axes on the scalar core,
/// point by point.
#[inline(never)]
fn grid_points<const D: usize, const G: usize>(b: Backend, field: Field<'_>, rows: &mut dyn GridRows<D>) {
    // A grid without points may still be long on one axis, whose blocks of columns would be
    // prepared for no rows: nothing to do.
    if rows.size().contains(&0) {
        return;
    }
    let job = GridRun::<D, G> { field, rows };
    if field.is_periodic_in::<D>() {
        job.on_scalar();
    } else {
        dispatch(b, job);
    }
}

/// Kernel `K` over `io` on backend `b`: one copy per kernel and dimension, shared by both
/// element types. A field with a period below 256 on one of the `D` axes goes straight to the
/// scalar core: the block kernels evaluate the plain field (see `inoise_core::kernel::Tables`).
#[inline(never)]
fn run<K: Op<D, G>, const D: usize, const G: usize>(b: Backend, field: Field<'_>, io: &mut dyn Io<D>) {
    let job = Run::<K, D, G> { field, io, op: PhantomData };
    if field.is_periodic_in::<D>() {
        job.on_scalar();
    } else {
        dispatch(b, job);
    }
}

with_dims!(entry_trait);
with_dims!(entry_impl, f32);
with_dims!(entry_impl, f64);

with_grid_dims!(grid_entry_trait);
with_grid_dims!(grid_entry_impl, f32);
with_grid_dims!(grid_entry_impl, f64);
