//! The backends: one module per instruction set, each a token type implementing
//! [`inoise_core::kernel::Simd`]. All of this crate's `unsafe` code is here.

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;
#[cfg(target_arch = "x86_64")]
pub(crate) mod avx512;
#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
pub(crate) mod neon;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) mod wasm;

/// The permutation cut into 16 rows of 16, each row XOR the one before it except rows 0 and
/// 8: the `vpshufb` tables of the AVX2 lookup (see `avx2.rs`).
#[cfg(target_arch = "x86_64")]
pub(crate) fn xor_rows(table: &[u8; 256]) -> [[u8; 16]; 16] {
    let mut rows = [[0u8; 16]; 16];
    for (row, src) in rows.iter_mut().zip(table.chunks_exact(16)) {
        row.copy_from_slice(src);
    }
    // From the end, so the rows XORed in are still the originals.
    for k in (1..16).rev() {
        if k != 8 {
            let prev = rows[k - 1];
            for (b, p) in rows[k].iter_mut().zip(prev) {
                *b ^= p;
            }
        }
    }
    rows
}
