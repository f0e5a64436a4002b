//! Perlin gradient noise and its **exact box-filtered mean**, after Ian Stephenson's
//! SIGGRAPH 2001 sketch *`AntiAliasing` Perlin Noise*: the `no_std`, allocation-free,
//! `forbid(unsafe_code)` scalar core of the `inoise` crate.
//!
//! ```
//! # extern crate inoise_core as inoise;
//! use inoise::{Fbm, Perlin};
//! let n = Perlin::improved();
//! // Point noise reproduces Ken Perlin's ImprovedNoise.
//! assert_eq!(n.noise3([3.14f64, 42.0, 7.0]), 0.13691995878400012);
//! // The mean over a box; a zero-width box is the point value.
//! let m: f64 = n.inoise3([0.2, 0.3, 0.4], [0.9, 1.7, 0.45]);
//! assert!(m.abs() <= inoise::BOUND_3D);
//! assert_eq!(n.inoise3([0.5; 3], [0.5; 3]), n.noise3([0.5; 3]));
//! // Filtered fBm: octaves finer than the box average out by themselves.
//! let f = Fbm::new(n, 8, 2.0, 0.5)?;
//! assert!(f.ifbm2([0.0f64, 0.0], [300.0, 300.0]).abs() < 0.01);
//! # Ok::<(), inoise::FbmError>(())
//! ```
//!
//! The examples use the paths of the `inoise` facade, which re-exports this crate: with
//! `inoise-core` alone, `inoise::X` is `inoise_core::X`.
//!
//! # Map
//!
//! | item | what |
//! | --- | --- |
//! | [`Perlin`] | a field: `noise1..4`, exact box means `inoise1..4`, `_deriv` forms, [`Perlin::with_period`], texel grids `inoise2_grid`, `inoise3_grid` |
//! | [`Fbm`], [`Octave`] | fBm: `fbm1..4`, filtered `ifbm1..4`, derivatives, texel grids; each octave's frequency, amplitude, shift |
//! | [`Footprint`], [`Probe`] | a pixel's footprint from corners or derivatives, and the box means that estimate its mean |
//! | [`Grid`] | a regular grid of points and texels, the layout of the grid functions |
//! | [`Fade`], [`Float`] | the fade curves; `f32` and `f64` |
//! | [`gradients`], [`REFERENCE_PERMUTATION`], `BOUND_*`, `SLOPE_*` | the gradient sets, Perlin's table, value and slope bounds |
//! | [`kernel`] | the kernels, generic over a lane type, that `inoise-simd` runs on every backend |
//! | `TabledPerlin` | any permutation with the prefix-sum tables on the heap (feature `alloc`) |
//! | [`FbmError`], [`PeriodError`], [`PermutationError`], [`FootprintError`], [`GridError`], [`LengthError`] | refused configurations and mismatched slices, as values |
//!
//! # The noise
//!
//! `n(p) = Σ_L g(L)·(p − L)·Π_e w(p_e − L_e)` over integer lattice points `L`, with
//! `w(s) = 1 − f(|s|)` for `|s| ≤ 1` (else 0) and `f` the [`Fade`] curve. The gradient `g(L)`
//! is chosen by the nested hash `P[… P[P[X] + Y] …]` with every index mod 256, on a
//! 256-entry permutation `P`: Perlin's reference table ([`Perlin::improved`],
//! [`Perlin::classic`]), a documented shuffle of it ([`Perlin::seeded`]), or a table of
//! your own ([`Perlin::from_permutation`]). So the field has period 256 on every axis,
//! for every finite input however large.
//!
//! | dim | gradients | `|n| ≤` |
//! | --- | --- | --- |
//! | 1 | `±1/8, ±2/8, …, ±1` by `h & 15` | [`BOUND_1D`] = 1 |
//! | 2 | `(±1, ±½)`, `(±½, ±1)` by `h & 7` | [`BOUND_2D`] = 1.5 |
//! | 3 | Perlin's reference `grad()`: 12 cube edges, 4 repeated, by `h & 15` | [`BOUND_3D`] = 2 |
//! | 4 | the 32 tesseract edges (one zero, three `±1`) by `h & 31` | [`BOUND_4D`] = 3 |
//!
//! The bounds follow from `|g·(p − L)| ≤ ‖g‖₁` for the corners that contribute and
//! `Σ_L Π_e w = 1`; they hold for box means too. They are safe, not tight.
//!
//! # Periodic fields
//!
//! [`Perlin::with_period`] makes axis `e` repeat every `period[e]` cells (1 to 256): the
//! gradient at lattice point `L` is the plain field's at `(L_e mod period_e)`, so
//! `noise(p + k·period_e·ê) == noise(p)` bit for bit wherever the shift is exact, and every
//! box mean, fBm (with a whole-number lacunarity, [`Fbm::tiles`]) and batch inherits it. Box
//! means stay exact at any size: whole periods fold into one weight per residue. A texture
//! baked from texel means over one period tiles without a seam and without aliasing.
//!
//! ```
//! # extern crate inoise_core as inoise;
//! use inoise::{Fbm, Perlin};
//! let field = Perlin::improved().with_period([4, 4])?;
//! let tile = Fbm::new(field, 5, 2.0, 0.5)?;
//! // The texel left of the origin is the texel at the far edge of the period.
//! let (a, b): (f64, f64) = (tile.ifbm2([-0.25, 0.0], [0.0, 0.25]), tile.ifbm2([3.75, 0.0], [4.0, 0.25]));
//! assert!((a - b).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Conventions
//!
//! - Every function takes `f32` or `f64` ([`Float`]), points as arrays (`glam` vectors
//!   convert with `.into()`/`to_array()`). The methods are generic, so a result computed
//!   from untyped literals needs a type (`let v: f64 = n.noise1(0.5);`) before calling
//!   methods on it. Kernels run in `f64`; `f32` is widened exactly
//!   and rounded once at the end.
//! - A box is `[lo, hi]` per axis. `lo > hi` on an axis gives the same mean as the swapped
//!   box; `lo == hi` gives the point value along that axis; all-degenerate gives `noise`.
//! - NaN or ±∞ in any coordinate gives NaN. Nothing panics, for any input.
//! - Deterministic: the same inputs give the same bits on every platform with IEEE `f64`
//!   (no FMA contraction, no platform math beyond `libm`'s `floor`, `ceil`, `round` and
//!   the correctly rounded `sqrt`).
//!
//! # Accuracy (tested, see `tests/` of the workspace)
//!
//! | | `f64` | `f32` |
//! | --- | --- | --- |
//! | `inoise` against the exact mean, any finite box | ≤ 1e-12 | ≤ 1e-5 |
//! | `noise3` against Perlin's reference, `|x| < 2³¹` | ≤ 1e-14 | ≤ 1e-6 |
//!
//! # Cost
//!
//! A box crossing at most one lattice line per axis (most pixel footprints) costs a few
//! point samples. Larger boxes never loop over their lattice cells (whole periods fold away,
//! runs of residues are windows of prefix sums), so every box up to `[-f64::MAX, f64::MAX]`
//! costs a bounded amount. With the `tables` feature and the reference permutation, 2D boxes
//! of any size cost O(1) and 3D boxes O(min(n, 256)) in their first axis's length `n`; boxes
//! spanning many cells in 3D and 4D otherwise use four 10 KiB tables on the stack.
//!
//! # `no_std` and features
//!
//! This crate is `#![no_std]`, uses no allocation and no `unsafe`, and depends only on
//! `libm` (for `floor`). Feature `tables` (default): 391.5 KiB of prefix-summed gradients for
//! the reference permutation (134.5 KiB for 2D, 257 KiB for 3D), built at compile time into
//! read-only data. Without it the same results (within the accuracy contract, tested) come
//! from the table-free path and the state is 266 bytes. Feature `alloc`: `TabledPerlin`,
//! the 2D and 3D tables of any permutation on the heap.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs, clippy::pedantic)]
#![allow(clippy::many_single_char_names, clippy::similar_names, clippy::module_name_repetitions)]
// Exact float comparisons are the point here (lattice cells, degenerate intervals), and the
// hot kernels are forced inline so each dimension's loops specialise.
#![allow(clippy::float_cmp, clippy::inline_always)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(test)]
extern crate std;

mod axis;
mod corners;
mod fade;
mod fbm;
mod float;
mod footprint;
mod grad;
mod grid;
pub mod kernel;
mod lattice;
mod length;
mod moments;
mod period;
mod perlin;
mod perm;
#[cfg_attr(not(any(feature = "tables", feature = "alloc")), allow(dead_code))]
mod prefix;
mod single;
mod single_boxes;
mod slopes;
mod sum;
#[cfg(feature = "alloc")]
mod tabled;
// Always compiled (a few small functions); the tables themselves exist only with the
// `tables` (static, reference permutation) or `alloc` (heap, any permutation) feature.
#[cfg_attr(not(any(feature = "tables", feature = "alloc")), allow(dead_code))]
mod tables;
#[cfg_attr(not(any(feature = "tables", feature = "alloc")), allow(dead_code))]
mod tables3;
#[cfg(any(test, feature = "testing"))]
pub mod testing;
mod texels;

pub use fade::Fade;
pub use fbm::{Fbm, FbmError, Octave, Octaves};
pub use float::Float;
pub use footprint::{Footprint, FootprintError, Probe, Probes};
pub use grid::{Grid, GridError};
pub use length::LengthError;
pub use period::PeriodError;
pub use perlin::Perlin;
pub use perm::{PermutationError, REFERENCE_PERMUTATION};
pub use single::{Single, SingleFbm};
pub use slopes::{FarCellsError, FbmFilter, SlopeStats, ValueStats};
#[cfg(feature = "alloc")]
pub use tabled::TabledPerlin;

/// The gradient of each dimension as a function of the final hash value (the tables in the
/// crate docs), for code that evaluates this noise its own way, such as `inoise-simd`.
///
/// ```
/// # extern crate inoise_core as inoise;
/// assert_eq!(inoise::gradients::grad3(0), [1.0, 1.0, 0.0]);
/// ```
pub mod gradients {
    pub use crate::grad::{grad1, grad2, grad3, grad4};
}

/// `|noise1| ≤ BOUND_1D`, and so for every `inoise1`.
pub const BOUND_1D: f64 = grad::L1_BOUND[0];
/// `|noise2| ≤ BOUND_2D`, and so for every `inoise2`.
pub const BOUND_2D: f64 = grad::L1_BOUND[1];
/// `|noise3| ≤ BOUND_3D`, and so for every `inoise3`.
pub const BOUND_3D: f64 = grad::L1_BOUND[2];
/// `|noise4| ≤ BOUND_4D`, and so for every `inoise4`.
pub const BOUND_4D: f64 = grad::L1_BOUND[3];

/// `|∂noise1/∂x| ≤ SLOPE_1D`, for both fades, and so for the derivative of every `inoise1`.
///
/// Each gradient component of the `D`-dimensional noise is bounded by `1 + 2·f′max·B` with `B`
/// the dimension's value bound (`BOUND_1D`…) and `f′max` the fade's steepest slope, `15/8`
/// (quintic) or `3/2` (cubic): the gradients' components are at most 1 in magnitude and the
/// weights' derivatives sum to `2 f′` in magnitude (see the crate docs). These constants are
/// the quintic values; [`Fade::slope_bound`] gives either.
pub const SLOPE_1D: f64 = 1.0 + 2.0 * 1.875 * BOUND_1D;
/// `|∂noise2/∂x_e| ≤ SLOPE_2D` for each axis, both fades, points and box means alike.
pub const SLOPE_2D: f64 = 1.0 + 2.0 * 1.875 * BOUND_2D;
/// `|∂noise3/∂x_e| ≤ SLOPE_3D` for each axis, both fades, points and box means alike.
pub const SLOPE_3D: f64 = 1.0 + 2.0 * 1.875 * BOUND_3D;
/// `|∂noise4/∂x_e| ≤ SLOPE_4D` for each axis, both fades, points and box means alike.
pub const SLOPE_4D: f64 = 1.0 + 2.0 * 1.875 * BOUND_4D;

/// A seeded uniform generator on `[0, 1)` for the unit tests (an LCG's high bits), so their
/// inputs are the same every run.
#[cfg(test)]
pub(crate) fn uniform_for_tests(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        f64::from(u32::try_from(seed >> 32).unwrap_or(0)) / 4_294_967_296.0
    }
}

/// The crate README's code blocks, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
