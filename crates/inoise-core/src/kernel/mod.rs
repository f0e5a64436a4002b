//! The noise kernels, written once over a lane type: [`Scalar`] (one `f64`, what every method
//! of [`Perlin`](crate::Perlin) runs) and the SIMD backends of `inoise-simd` (AVX2, AVX-512,
//! NEON, wasm `simd128`), which implement [`Simd`] for their registers and run the same
//! functions on them. Because every backend performs the same IEEE operations in the same
//! order (no fused multiply-add, no reassociation), a backend's result for a lane is the
//! scalar result, bit for bit.
//!
//! You need this module only to write a backend. A kernel call evaluates one *block* of
//! [`Simd::LANES`]` × `[`Simd::CHUNKS`] points or boxes: coordinates come in as one
//! [`Simd::Block`] per axis, results go out as an [`Evaluated`]: values, gradients if asked
//! for, and bit masks of the elements computed exactly and of the boxes of zero width. The
//! other elements (coordinates of magnitude [`Simd::ROUNDABLE`], `2^51` for `f64` lanes, or
//! more, NaN, ±∞, boxes crossing two or
//! more lattice lines on an axis) are for the caller to evaluate with the scalar core
//! ([`scalar_noise`] and the others); zero-width boxes take the point kernel's value.
//!
//! ```
//! # extern crate inoise_core as inoise;
//! use inoise::kernel::{self, Scalar, Tables};
//! use inoise::Perlin;
//! let n = Perlin::improved();
//! let tables = Tables::<Scalar, 3>::new(Scalar, n.permutation(), n.fade());
//! let r = kernel::noise::<_, 3, 0>(Scalar, &tables, &[[0.5], [0.5], [0.5]], 1);
//! assert_eq!((r.value, r.computed), ([-0.25], 1));
//! ```
//!
//! The kernels evaluate the plain field (period 256 on every axis); see [`Tables`]. See
//! `docs/ARCHITECTURE.md` of the repository for how the pieces fit.
//!
//! | module | what |
//! | --- | --- |
//! | `lanes.rs` | the lane type [`Simd`], [`Scalar`], `pick!` |
//! | `tables.rs` | [`Tables`]: a field prepared for a backend |
//! | `output.rs` | [`Evaluated`]: a kernel's results |
//! | `point.rs` | the point kernel [`noise`], and [`noise_scalar_hashes`] for a vector or two |
//! | `grid.rs` | the point kernel on a grid's rows: [`grid_columns`], [`grid_noise`] |
//! | `small_axis.rs` | one axis of a small box: order, split, weights |
//! | `contract.rs` | the contraction of the axes' weights with the gradients (2D–4D) |
//! | `box1.rs` | the 1D box kernel |
//! | `boxes.rs` | the box kernel [`box_mean`] |

mod box1;
mod boxes;
pub(crate) mod contract;
mod grid;
pub(crate) mod lanes;
mod output;
pub(crate) mod point;
pub(crate) mod small_axis;
mod tables;

pub(crate) use boxes::box_mean_with;
pub(crate) use point::noise_with;

pub use crate::grad::Component;
pub use crate::perlin::{
    scalar_box_mean, scalar_box_mean_deriv, scalar_box_mean_deriv_left, scalar_box_mean_left, scalar_noise,
    scalar_noise_deriv,
};
pub use boxes::box_mean;
pub use grid::{GridColumns, grid_columns, grid_noise};
pub use lanes::{Job, Scalar, Simd};
pub use output::Evaluated;
pub use point::{noise, noise_scalar_hashes};
pub use tables::Tables;
