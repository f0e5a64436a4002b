//! **inoise**: Perlin noise and its **exact box-filtered mean**, for anti-aliased procedural
//! textures without supersampling, after Ian Stephenson's SIGGRAPH 2001 sketch *`AntiAliasing`
//! Perlin Noise*.
//!
//! ```
//! use inoise::{Fbm, Perlin};
//! let n = Perlin::improved();
//! assert_eq!(n.noise3([3.14f64, 42.0, 7.0]), 0.13691995878400012); // Perlin's ImprovedNoise
//! // The exact mean over a pixel's footprint [10, 10.75] × [20, 20.5] in texture space.
//! let pixel: f64 = n.inoise2([10.0, 20.0], [10.75, 20.5]);
//! assert!(pixel.abs() <= inoise::BOUND_2D);
//! // Filtered fBm, and a whole texture of exact texel means on the best SIMD backend.
//! let f = Fbm::new(n, 8, 2.0, 0.5)?;
//! let grid = inoise::Grid::new([0.0f32; 2], [0.125; 2], [64, 64])?;
//! let mut texture = vec![0.0f32; grid.len()];
//! inoise::simd::grid::ifbm2(&f, &grid, &mut texture)?;
//! assert!(texture.iter().all(|v| v.abs() as f64 <= f.bound::<2>()));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Map
//!
//! | item | what |
//! | --- | --- |
//! | [`Perlin`] | a field: `noise1..4` point samples, `inoise1..4` exact box means, `_deriv` forms, `with_period` |
//! | [`Fbm`] | fractal sums of a field: `fbm1..4`, filtered `ifbm1..4`, derivatives |
//! | [`Footprint`] | a pixel's quadrilateral footprint, from corners or derivatives: `inoise2_footprint`, `ifbm2_footprint`, … |
//! | [`Grid`] | a regular grid of points and texels; `Perlin::inoise2_grid` and the other `*_grid` methods |
//! | [`simd::batch`] | every function over slices, on the best backend ([`simd::Backend`]), with the scalar core's bits |
//! | [`simd::grid`] | point grids and texel means over a [`Grid`] on the best backend |
//! | `simd::lanes` | one `wide` vector of points or boxes (feature `lanes`) |
//! | `TabledPerlin` | any permutation with the prefix-sum tables (feature `alloc`) |
//! | [`FbmError`], [`PeriodError`], [`PermutationError`], [`FootprintError`], [`GridError`], [`LengthError`] | what a constructor or batch refused, as values: nothing panics |
//!
//! This crate re-exports [`inoise_core`] (the `no_std` scalar core; its docs state the noise,
//! the conventions and the accuracy contract) and [`inoise_simd`] as [`simd`]. Features:
//! `tables` and `std` (default: compile-time prefix sums, run-time SIMD detection), `alloc`
//! (`TabledPerlin`), `rayon` (`simd::batch::par`), `lanes` (`simd::lanes` on `wide`).
//! Without default features the crate is `no_std` and the SIMD backend is chosen at compile
//! time.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub use inoise_core::*;

/// SIMD lanes and batch slices: [`inoise_simd`].
pub use inoise_simd as simd;

/// The README's code blocks, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
