//! **inoise-simd**: [`inoise_core`]'s noise and exact box means on SIMD lanes — 4 or 8 points
//! or boxes per call — and over whole slices.
//!
//! - [`lanes`]: one point or box per lane of `f32x4`, `f32x8` or `f64x4` ([`Lane`]). Lanes are
//!   independent: each gets its own exact mean, a lane whose box crosses two or more lattice
//!   lines on some axis (or has huge or non-finite coordinates) is computed by the scalar
//!   core, and a NaN lane gives NaN in that lane only. Points (1D–4D) and boxes (1D, 2D) run
//!   in SIMD with the lattice hashing done one lane at a time; 3D and 4D boxes run each lane
//!   through the scalar core, which measured faster.
//! - [`batch`]: slices of `f32` or `f64` points and boxes, any length, no allocation
//!   (`f32` runs 8 lanes at a time, `f64` 4); `batch::par` (feature `rayon`) splits large
//!   slices across threads.
//!
//! Agreement with the scalar core, tested lane by lane: within 1e-14 for `f64` lanes and
//! 1e-6 for `f32` lanes. All lanes compute in `f64` (`f32` lanes four at a time): in `f32`
//! the fades and box weights lose up to 1e-6.
//!
//! ```
//! use inoise_simd::{batch, lanes, wide::f32x8, Lane};
//! use inoise_core::Perlin;
//! let n = Perlin::improved();
//! let x = f32x8::from_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
//! let v = lanes::noise3(&n, [x, x, x]).to_array();
//! assert!((v[4] - n.noise3([0.5f32, 0.5, 0.5])).abs() <= 1e-6);
//!
//! let pts = vec![[0.5f64, 0.5, 0.5]; 10];
//! let mut out = vec![0.0; 10];
//! batch::noise3(&n, &pts, &mut out);
//! assert!(out.iter().all(|&v| (v + 0.25).abs() < 1e-14));
//! ```
//!
//! # Building for the host CPU
//!
//! `wide` picks SSE2, AVX, AVX2 or AVX-512 code at compile time only, so build with
//! `RUSTFLAGS="-C target-cpu=native"` to use what the machine has. The default build is fast
//! too: cells are split with an add-and-subtract rounding trick, not per-lane `floor` calls.
//!
//! # Features
//!
//! - `std`: `wide`'s std support. Off by default: the crate is `no_std`.
//! - `rayon` (implies `std`): `batch::par`.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

pub mod batch;
mod block;
mod boxes;
mod lane;
pub mod lanes;
mod point;

pub use lane::Lane;
pub use wide;
