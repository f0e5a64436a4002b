//! **inoise-simd**: the noise, exact box means, fBm, derivatives and footprint means of
//! `inoise-core` over whole slices ([`batch`]), over regular grids of points and texels
//! ([`grid`]) and, with feature `lanes`, on `wide` vectors (`lanes`), on the fastest
//! instruction set the CPU has, with the scalar core's results bit for bit. The `inoise`
//! crate re-exports it as `inoise::simd`; the examples use those paths.
//!
//! ```
//! # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
//! use inoise::{Grid, Perlin, simd::{batch, grid}};
//! let n = Perlin::improved();
//! let pts = vec![[0.5f64, 0.5, 0.5]; 10];
//! let mut out = vec![0.0; 10];
//! batch::noise3(&n, &pts, &mut out)?;
//! assert!(out.iter().all(|&v| v == n.noise3([0.5, 0.5, 0.5])));
//! // A 64 × 64 texture of exact texel means.
//! let g = Grid::new([0.0f32; 2], [0.25; 2], [64, 64])?;
//! let mut texture = vec![0.0f32; g.len()];
//! grid::inoise2(&n, &g, &mut texture)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! With `lanes`:
//!
//! ```
//! # mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }
//! # #[cfg(feature = "lanes")] {
//! use inoise::simd::{lanes, wide::f32x8, Lane};
//! let n = inoise::Perlin::improved();
//! let x = f32x8::from_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
//! let v = lanes::noise3(&n, [x, x, x]).to_array();
//! assert_eq!(v[4], n.noise3([0.5f32, 0.5, 0.5]));
//! # }
//! ```
//!
//! # Map
//!
//! | item | what |
//! | --- | --- |
//! | [`batch`] | `noise1..4`, `inoise1..4`, `fbm1..4`, `ifbm1..4`, their `_deriv` forms and the footprint means over slices; `batch::par` with feature `rayon` |
//! | [`grid`] | point grids and exact texel means over an [`inoise_core::Grid`] |
//! | `lanes`, `Lane` | one `wide` vector of points or boxes (feature `lanes`) |
//! | [`Batch`] | the batch and grid functions on a backend you choose; `Batch<`[`inoise_core::Single`]`>` and `Batch<`[`inoise_core::SingleFbm`]`>` the `f32` evaluation's (`noise2`, `noise3`, `inoise2`, `inoise3` and the `noise2_grid`, `noise3_grid`; `fbm2`, `fbm3`, `fbm2_grid`, `fbm3_grid`), with its bits |
//! | [`Backend`], [`Unsupported`], [`UnknownBackend`] | the backends, which one runs, and why one cannot |
//!
//! Every batch and grid function checks its slices' lengths before it writes anything and
//! returns [`inoise_core::LengthError`] (batches) or [`inoise_core::GridError`] (grids) on a
//! mismatch; none panics.
//!
//! # Backends
//!
//! | [`Backend`] | CPUs | block |
//! | --- | --- | --- |
//! | `avx512vbmi` | x86-64 with AVX-512 F, BW, VBMI: Intel Ice Lake and later, AMD Zen 4 and later | 64 |
//! | `avx2` | x86-64 with AVX2: Intel Haswell and later, AMD Zen and later | 32 |
//! | `neon` | aarch64 | 16 |
//! | `simd128` | wasm32 built with `-C target-feature=+simd128` | 16 |
//! | `scalar` | every CPU: the scalar core element by element | 1 |
//!
//! With the `std` feature (default) the batch functions pick the best backend this CPU has
//! once per process ([`Backend::active`]); a plain `cargo build` reaches AVX2 and AVX-512, no
//! `RUSTFLAGS` needed. The environment variable `INOISE_SIMD` (one of the names above)
//! overrides the choice for the process, where the CPU supports it; [`Batch::with_backend`]
//! fixes it for one handle. Without `std` there is no detection: the choice is made at compile
//! time from the enabled target features.
//!
//! Each backend runs the same kernels, written once in [`inoise_core::kernel`] over a lane
//! type, so a lane's operations are the scalar core's operations in the same order: `f64` and
//! `f32` results (all kernels compute in `f64` and round once) are the scalar core's bits on
//! every backend. Elements a kernel does not take (boxes crossing two or more lattice lines on
//! an axis, coordinates of magnitude `2^51` or more, NaN, ±∞) go to the scalar core, and so
//! does every element of a periodic field ([`inoise_core::Perlin::with_period`] below 256):
//! its results are the scalar core's bits too, at the scalar core's speed.
//!
//! # Features
//!
//! - `std` (default): run-time CPU detection and `INOISE_SIMD`. Without it the crate is
//!   `no_std`.
//! - `rayon` (implies `std`): `batch::par`.
//! - `lanes`: the `lanes` functions on `wide`'s `f32x4`, `f32x8`, `f64x4` and `f64x8`, the
//!   `Lane` trait, and `wide` re-exported. Off by default: compiling `wide` takes longer than
//!   this crate, and the batches do not need it.

#![no_std]
#![deny(unsafe_code, unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
#![warn(missing_docs)]
// The batch driver's vector path (jobs, kernels, dispatch) is dead on targets with no vector
// backend (thumbv7em): only the scalar core runs there.
#![cfg_attr(
    not(any(
        target_arch = "x86_64",
        all(target_arch = "aarch64", target_feature = "neon"),
        all(target_arch = "wasm32", target_feature = "simd128")
    )),
    allow(dead_code)
)]

#[cfg(any(feature = "std", test))]
extern crate std;

mod arch;
mod backend;
pub mod batch;
mod drive;
pub mod grid;
#[cfg(feature = "lanes")]
mod lane;
#[cfg(feature = "lanes")]
pub mod lanes;

pub use backend::{Backend, UnknownBackend, Unsupported};
pub use batch::Batch;
#[cfg(feature = "lanes")]
pub use lane::Lane;
#[cfg(feature = "lanes")]
pub use wide;

/// The crate README's code blocks, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
