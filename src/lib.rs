//! **inoise**: Perlin noise and its exact box-filtered mean, for anti-aliased procedural
//! textures without supersampling.
//!
//! This facade re-exports [`inoise_core`]; see there for the noise definition, the
//! accuracy contract and the conventions.
//!
//! ```
//! use inoise::Perlin;
//! let n = Perlin::improved();
//! let pixel: f64 = n.inoise2([10.0, 20.0], [10.75, 20.5]);
//! assert!(pixel.abs() <= inoise::BOUND_2D);
//! ```

#![no_std]
#![forbid(unsafe_code)]

pub use inoise_core::*;

/// SIMD lanes and batch slices: [`inoise_simd`].
pub use inoise_simd as simd;

/// The README's code blocks, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
