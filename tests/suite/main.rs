//! The integration tests, one module per subject, built as one test binary (`cargo test
//! --test suite`; a module alone: `cargo test --test suite simd::`). One binary rather than
//! one per file: each binary compiles and optimises its own copy of the generic kernels it
//! calls, which made a dozen binaries most of the test build.

mod common;

// What depends on the target: every backend against the scalar core, the scalar core's
// digests and Perlin's published values. CI builds the suite with `--cfg inoise_emulated`
// for the targets it runs under emulation (aarch64 under qemu, wasm32 under Node), where
// only these are run.
mod simd;
mod value_stability;
mod vectors;

#[cfg(not(inoise_emulated))]
mod binding_vectors;
#[cfg(not(inoise_emulated))]
mod derivatives;
#[cfg(not(inoise_emulated))]
mod fbm;
#[cfg(not(inoise_emulated))]
mod figure1;
#[cfg(not(inoise_emulated))]
mod footprint;
#[cfg(not(inoise_emulated))]
mod fuzz_replay;
#[cfg(not(inoise_emulated))]
mod glam_interop;
#[cfg(not(inoise_emulated))]
mod moments;
#[cfg(not(inoise_emulated))]
mod periodic;
#[cfg(not(inoise_emulated))]
mod properties;
#[cfg(not(inoise_emulated))]
mod quadrature;
#[cfg(not(inoise_emulated))]
mod single;
#[cfg(not(inoise_emulated))]
mod texels;
#[cfg(not(inoise_emulated))]
mod tile;
