//! **inoise-simd**: [`inoise_core`]'s noise and exact box means on SIMD lanes — 4 or 8 points
//! or boxes per call — and over whole slices.
//!
//! - [`lanes`]: one point or box per lane of `f32x4`, `f32x8`, `f64x4` or `f64x8` ([`Lane`]).
//!   Lanes are independent: each gets its own exact mean, and a NaN lane gives NaN in that
//!   lane only. Small 2D boxes (at most one lattice line crossed per axis) run in SIMD with
//!   the lattice hashing one lane at a time; points, 1D/3D/4D boxes and every lane with a
//!   larger, huge or non-finite box go through the scalar core lane by lane, which measured
//!   faster than hashing lane by lane in a vector kernel.
//! - [`batch`]: slices of `f32` or `f64` points and boxes, any length, no allocation. With
//!   AVX-512 VBMI enabled at compile time, points (1D–4D) and small boxes (1D–3D) run 64 at a
//!   time through a block kernel whose hash lookups are 64 bytes per instruction pair
//!   (`vpermi2b`), the arithmetic in `f64x8`: 5.4× the scalar core for 3D points and 4.6×
//!   for small 3D boxes on this project's test machine (README). `batch::fbm1..4` and
//!   `batch::ifbm1..4` do the same for an [`inoise_core::Fbm`], octave by octave (2.8× the
//!   scalar `ifbm2` for 8-octave pixel footprints with VBMI, the scalar `Fbm` without).
//!   `batch::par` (feature `rayon`) splits large slices across threads.
//!
//! Agreement with the scalar core, tested lane by lane: within 1e-14 for `f64` lanes and
//! 1e-6 for `f32` lanes. All vector arithmetic is in `f64` (`f32` inputs widen exactly): in
//! `f32` the fades and box weights lose up to 1e-6.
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
//! `RUSTFLAGS="-C target-cpu=native"` to use what the machine has. The default build is never
//! slower than the scalar core (each batch takes the faster path measured there), and cells
//! are split with an add-and-subtract rounding trick, never per-lane `floor` calls.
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

pub use lane::Lane;
pub use wide;
