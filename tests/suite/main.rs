//! The integration tests, one module per subject, built as one test binary (`cargo test
//! --test suite`; a module alone: `cargo test --test suite simd::`). One binary rather than
//! one per file: each binary compiles and optimises its own copy of the generic kernels it
//! calls, which made a dozen binaries most of the test build.

mod common;

mod derivatives;
mod fbm;
mod figure1;
mod fuzz_replay;
mod glam_interop;
mod periodic;
mod properties;
mod quadrature;
mod simd;
mod tile;
mod value_stability;
mod vectors;
