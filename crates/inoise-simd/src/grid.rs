//! Noise, box means and fBm over a regular [`Grid`]: every point of a heightmap or voxel
//! volume, or every texel of a texture as the exact mean over the texel, into one slice in the
//! grid's storage order (`x` fastest), on [`Backend::active`](crate::Backend::active) or (the
//! `*_grid` methods of [`Batch`]) a backend you choose.
//!
//! The points are the pointwise functions' bits on every backend: `noise3(&n, &grid, out)`
//! gives `out[k] == n.noise3(p)` for the `k`-th point `p` of [`Grid::points`], the same for
//! [`Fbm::fbm3`] and for the derivatives, points and texels. The texel means (`inoise2`,
//! `inoise3`, `ifbm2`, `ifbm3`) are the scalar core's separable sums
//! ([`Perlin::inoise2_grid`], [`Fbm::ifbm2_grid`] and the 3D ones), which share each row's
//! sums between its texels (and, for 2D texels of a cell or more with period 256, each grid
//! corner's integral between the four texels around it): the same bits on every backend and platform, within
//! `inoise_core::testing::tolerance::MEAN_F64` of `n.inoise3(lo, hi)` for the `k`-th texel
//! `(lo, hi)` of [`Grid::cells`] in `f64` (in `f32`, that value or a neighbour). Each
//! function returns [`GridError::OutputLength`] if an output slice's length is not the grid's,
//! before it writes anything, as the core's `*_grid` methods do; it never panics.
//!
//! ```
//! # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
//! use inoise::{Grid, Perlin};
//! let n = Perlin::improved();
//! // A 256 × 256 texture over 32 × 32 cells: each value the exact mean over its texel.
//! let grid = Grid::new([0.0f64; 2], [0.125; 2], [256, 256])?;
//! let mut texture = vec![0.0; grid.len()];
//! inoise::simd::grid::inoise2(&n, &grid, &mut texture)?;
//! let (lo, hi) = grid.cell([17, 3]);
//! assert!((texture[17 + 256 * 3] - n.inoise2(lo, hi)).abs() < 1e-12);
//! # Ok::<(), inoise::GridError>(())
//! ```

use inoise_core::{Fbm, Grid, GridError, Perlin};

use crate::batch::{Batch, BatchFloat};

/// One element of `out` per element of the grid.
const fn check(grid: usize, out: usize) -> Result<(), GridError> {
    if grid == out { Ok(()) } else { Err(GridError::OutputLength { expected: grid, found: out }) }
}

/// The value grids of `$field` (a `Perlin` or an `Fbm`, made by the doc-test line `$make`):
/// the free function `$name`, the method `$method` of `Batch<$field>`, the entry point
/// `$entry`, the pointwise `$scalar` over the grid's `$iter` (`points` or `cells`, bound to
/// `$pat` and passed as `$args`).
macro_rules! value_grids {
    ($field:ident, $make:literal; $(($name:ident, $method:ident, $entry:ident, $d:literal, $scalar:ident, $iter:literal, $pat:literal, $args:literal, $pre:literal, $post:literal)),* $(,)?) => {
        impl Batch<'_, $field> {
            $(
                #[doc = concat!("[`", stringify!($field), "::", stringify!($scalar), "`] over every ", $iter, " of `grid` into `out`, in the grid's order: [`grid::", stringify!($name), "`](crate::grid::", stringify!($name), ") on this backend.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\nuse inoise::{Fbm, Grid, Perlin};\nuse inoise::simd::{Backend, Batch};\n", $make, "\nlet grid = Grid::new([-0.3f64; ", stringify!($d), "], [0.375; ", stringify!($d), "], [7; ", stringify!($d), "])?;\nlet mut out = vec![0.0; grid.len()];\nBatch::with_backend(&n, Backend::Scalar)?.", stringify!($method), "(&grid, &mut out)?;\nassert!(grid.", $iter, "s().zip(&out).all(|(", $pat, ", &v)| ", $pre, "n.", stringify!($scalar), "(", $args, ")", $post, "));\n# Ok::<(), Box<dyn std::error::Error>>(())\n```\n\n# Errors\n[`GridError::OutputLength`] if `out.len() != grid.len()` (nothing is written).")]
                pub fn $method<T: BatchFloat>(&self, grid: &Grid<T, $d>, out: &mut [T]) -> Result<(), GridError> {
                    check(grid.len(), out.len())?;
                    T::$entry(self.backend, self.field, grid, out);
                    Ok(())
                }
            )*
        }

        $(
            #[doc = concat!("[`", stringify!($field), "::", stringify!($scalar), "`] over every ", $iter, " of `grid` into `out`, in the grid's order, on [`Backend::active`](crate::Backend::active).\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\nuse inoise::{Fbm, Grid, Perlin};\n", $make, "\nlet grid = Grid::new([0.1f32; ", stringify!($d), "], [0.125; ", stringify!($d), "], [9; ", stringify!($d), "])?;\nlet mut out = vec![0.0; grid.len()];\ninoise_simd::grid::", stringify!($name), "(&n, &grid, &mut out)?;\nassert!(grid.", $iter, "s().zip(&out).all(|(", $pat, ", &v)| ", $pre, "n.", stringify!($scalar), "(", $args, ")", $post, "));\n# Ok::<(), Box<dyn std::error::Error>>(())\n```\n\n# Errors\n[`GridError::OutputLength`] if `out.len() != grid.len()` (nothing is written).")]
            pub fn $name<T: BatchFloat>(field: &$field, grid: &Grid<T, $d>, out: &mut [T]) -> Result<(), GridError> {
                Batch::new(field).$method(grid, out)
            }
        )*
    };
}

/// As [`value_grids`], with gradients (`values` and `grads`).
macro_rules! slope_grids {
    ($field:ident, $make:literal; $(($name:ident, $method:ident, $entry:ident, $d:literal, $scalar:ident, $iter:literal, $pat:literal, $args:literal)),* $(,)?) => {
        impl Batch<'_, $field> {
            $(
                #[doc = concat!("[`", stringify!($field), "::", stringify!($scalar), "`] over every ", $iter, " of `grid`: the values into `values`, the gradients into `grads`, in the grid's order: [`grid::", stringify!($name), "`](crate::grid::", stringify!($name), ") on this backend.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\nuse inoise::{Fbm, Grid, Perlin};\nuse inoise::simd::{Backend, Batch};\n", $make, "\nlet grid = Grid::new([-0.3f64; ", stringify!($d), "], [0.375; ", stringify!($d), "], [5; ", stringify!($d), "])?;\nlet (mut v, mut g) = (vec![0.0; grid.len()], vec![[0.0; ", stringify!($d), "]; grid.len()]);\nBatch::with_backend(&n, Backend::Scalar)?.", stringify!($method), "(&grid, &mut v, &mut g)?;\nassert!(grid.", $iter, "s().zip(v.iter().zip(&g)).all(|(", $pat, ", (&v, &g))| (v, g) == n.", stringify!($scalar), "(", $args, ")));\n# Ok::<(), Box<dyn std::error::Error>>(())\n```\n\n# Errors\n[`GridError::OutputLength`] if `values` or `grads` is not of the grid's length (nothing is written).")]
                pub fn $method<T: BatchFloat>(&self, grid: &Grid<T, $d>, values: &mut [T], grads: &mut [[T; $d]]) -> Result<(), GridError> {
                    check(grid.len(), values.len())?;
                    check(grid.len(), grads.len())?;
                    T::$entry(self.backend, self.field, grid, values, grads);
                    Ok(())
                }
            )*
        }

        $(
            #[doc = concat!("[`", stringify!($field), "::", stringify!($scalar), "`] over every ", $iter, " of `grid` into `values` and `grads`, in the grid's order, on [`Backend::active`](crate::Backend::active).\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\nuse inoise::{Fbm, Grid, Perlin};\n", $make, "\nlet grid = Grid::new([0.1f32; ", stringify!($d), "], [0.125; ", stringify!($d), "], [6; ", stringify!($d), "])?;\nlet (mut v, mut g) = (vec![0.0; grid.len()], vec![[0.0; ", stringify!($d), "]; grid.len()]);\ninoise_simd::grid::", stringify!($name), "(&n, &grid, &mut v, &mut g)?;\nassert!(grid.", $iter, "s().zip(v.iter().zip(&g)).all(|(", $pat, ", (&v, &g))| (v, g) == n.", stringify!($scalar), "(", $args, ")));\n# Ok::<(), Box<dyn std::error::Error>>(())\n```\n\n# Errors\n[`GridError::OutputLength`] if `values` or `grads` is not of the grid's length (nothing is written).")]
            pub fn $name<T: BatchFloat>(field: &$field, grid: &Grid<T, $d>, values: &mut [T], grads: &mut [[T; $d]]) -> Result<(), GridError> {
                Batch::new(field).$method(grid, values, grads)
            }
        )*
    };
}

value_grids!(Perlin, "let n = Perlin::improved();";
    (noise2, noise2_grid, noise2_grid, 2, noise2, "point", "p", "p", "v == ", ""),
    (noise3, noise3_grid, noise3_grid, 3, noise3, "point", "p", "p", "v == ", ""),
    (inoise2, inoise2_grid, inoise2_grid, 2, inoise2, "cell", "(lo, hi)", "lo, hi", "(v - ", ").abs() < 1e-6"),
    (inoise3, inoise3_grid, inoise3_grid, 3, inoise3, "cell", "(lo, hi)", "lo, hi", "(v - ", ").abs() < 1e-6"),
);

value_grids!(Fbm, "let n = Fbm::new(Perlin::improved(), 5, 2.0, 0.5)?;";
    (fbm2, fbm2_grid, fbm2_grid, 2, fbm2, "point", "p", "p", "v == ", ""),
    (fbm3, fbm3_grid, fbm3_grid, 3, fbm3, "point", "p", "p", "v == ", ""),
    (ifbm2, ifbm2_grid, ifbm2_grid, 2, ifbm2, "cell", "(lo, hi)", "lo, hi", "(v - ", ").abs() < 1e-6"),
    (ifbm3, ifbm3_grid, ifbm3_grid, 3, ifbm3, "cell", "(lo, hi)", "lo, hi", "(v - ", ").abs() < 1e-6"),
);

slope_grids!(Perlin, "let n = Perlin::improved();";
    (noise2_deriv, noise2_deriv_grid, noise2_deriv_grid, 2, noise2_deriv, "point", "p", "p"),
    (noise3_deriv, noise3_deriv_grid, noise3_deriv_grid, 3, noise3_deriv, "point", "p", "p"),
    (inoise2_deriv, inoise2_deriv_grid, inoise2_deriv_grid, 2, inoise2_deriv, "cell", "(lo, hi)", "lo, hi"),
    (inoise3_deriv, inoise3_deriv_grid, inoise3_deriv_grid, 3, inoise3_deriv, "cell", "(lo, hi)", "lo, hi"),
);

slope_grids!(Fbm, "let n = Fbm::new(Perlin::improved(), 4, 2.0, 0.5)?;";
    (fbm2_deriv, fbm2_deriv_grid, fbm2_deriv_grid, 2, fbm2_deriv, "point", "p", "p"),
    (fbm3_deriv, fbm3_deriv_grid, fbm3_deriv_grid, 3, fbm3_deriv, "point", "p", "p"),
    (ifbm2_deriv, ifbm2_deriv_grid, ifbm2_deriv_grid, 2, ifbm2_deriv, "cell", "(lo, hi)", "lo, hi"),
    (ifbm3_deriv, ifbm3_deriv_grid, ifbm3_deriv_grid, 3, ifbm3_deriv, "cell", "(lo, hi)", "lo, hi"),
);
