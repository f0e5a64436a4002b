//! The backends: one module per instruction set, each a token type implementing
//! [`inoise_core::kernel::Simd`]. All of this crate's `unsafe` code is here.

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
pub(crate) mod neon;
