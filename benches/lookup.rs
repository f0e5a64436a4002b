//! What a 256-entry byte-table lookup costs on this CPU, the operation the hash chains are
//! made of (14 per 3D point, 39 per small 3D box): scalar loads, the AVX2 backend's `vpshufb`
//! chain (32 lanes), and `vpgatherdd` from a 32-bit table (8 lanes), over 32 768 pre-generated
//! random indices, each result fed back as the next index so nothing is hoisted.
//! `cargo bench -p inoise-bench --bench lookup`; x86-64 with AVX2 only (elsewhere it measures scalar alone).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

const LEN: usize = 32 * 1024;

fn scalar(table: &[u8; 256], idx: &mut [u8]) {
    for b in idx.iter_mut() {
        *b = table[usize::from(*b)];
    }
}

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod avx2 {
    use core::arch::x86_64::*;

    /// The AVX2 backend's lookup (see `inoise-simd/src/arch/avx2.rs`): 16 `vpshufb` over rows
    /// XORed with their predecessors, a blend on bit 7.
    #[target_feature(enable = "avx2")]
    pub fn shuffle(table: &[u8; 256], idx: &mut [u8]) {
        let mut rows = [[0u8; 16]; 16];
        for (r, s) in rows.iter_mut().zip(table.chunks_exact(16)) {
            r.copy_from_slice(s);
        }
        for k in (1..16).rev() {
            if k != 8 {
                let prev = rows[k - 1];
                for (b, p) in rows[k].iter_mut().zip(prev) {
                    *b ^= p;
                }
            }
        }
        // SAFETY: each row holds 16 bytes; AVX2 is enabled in this function.
        let t: [__m256i; 16] =
            rows.map(|r| unsafe { _mm256_broadcastsi128_si256(_mm_loadu_si128(r.as_ptr().cast())) });
        let sixteen = _mm256_set1_epi8(16);
        for chunk in idx.chunks_exact_mut(32) {
            // SAFETY: `chunk` holds 32 bytes.
            let i = unsafe { _mm256_loadu_si256(chunk.as_ptr().cast()) };
            let mut index = i;
            let mut low = _mm256_shuffle_epi8(t[0], index);
            for row in &t[1..8] {
                index = _mm256_sub_epi8(index, sixteen);
                low = _mm256_xor_si256(low, _mm256_shuffle_epi8(*row, index));
            }
            index = _mm256_sub_epi8(index, sixteen);
            let mut high = _mm256_shuffle_epi8(t[8], index);
            for row in &t[9..] {
                index = _mm256_sub_epi8(index, sixteen);
                high = _mm256_xor_si256(high, _mm256_shuffle_epi8(*row, index));
            }
            // SAFETY: `chunk` holds 32 bytes.
            unsafe { _mm256_storeu_si256(chunk.as_mut_ptr().cast(), _mm256_blendv_epi8(low, high, i)) };
        }
    }

    /// `vpgatherdd` of 8 entries of a 32-bit copy of the table, packed back to bytes.
    #[target_feature(enable = "avx2")]
    pub fn gather(table: &[i32; 256], idx: &mut [u8]) {
        for chunk in idx.chunks_exact_mut(8) {
            // SAFETY: `chunk` holds 8 bytes.
            let i = _mm256_cvtepu8_epi32(unsafe { _mm_loadl_epi64(chunk.as_ptr().cast()) });
            // SAFETY: every index is a byte, below 256, the table's length.
            let g = unsafe { _mm256_i32gather_epi32::<4>(table.as_ptr(), i) };
            let words = _mm256_packus_epi32(g, g);
            let bytes = _mm256_packus_epi16(words, words);
            let r = _mm_unpacklo_epi32(_mm256_castsi256_si128(bytes), _mm256_extracti128_si256::<1>(bytes));
            // SAFETY: `chunk` holds 8 bytes.
            unsafe { _mm_storel_epi64(chunk.as_mut_ptr().cast(), r) };
        }
    }
}

fn lookups(c: &mut Criterion) {
    let table = inoise::REFERENCE_PERMUTATION;
    let mut rng = fastrand::Rng::with_seed(3);
    let start: Vec<u8> = (0..LEN).map(|_| rng.u8(..)).collect();
    let mut idx = start.clone();
    let mut g = c.benchmark_group("lookup256");
    g.throughput(Throughput::Elements(LEN as u64));
    g.bench_function("scalar", |b| b.iter(|| scalar(black_box(&table), &mut idx)));
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        let mut check = start.clone();
        // SAFETY: AVX2 was detected just above.
        unsafe { avx2::shuffle(&table, &mut check) };
        let mut want = start.clone();
        scalar(&table, &mut want);
        assert_eq!(check, want, "the vpshufb chain disagrees with the table");
        let wide: [i32; 256] = table.map(i32::from);
        // SAFETY: AVX2 was detected just above.
        g.bench_function("avx2 vpshufb x32", |b| {
            b.iter(|| unsafe { avx2::shuffle(black_box(&table), &mut idx) })
        });
        // SAFETY: AVX2 was detected just above.
        g.bench_function("avx2 vpgatherdd x8", |b| {
            b.iter(|| unsafe { avx2::gather(black_box(&wide), &mut idx) })
        });
    }
    g.finish();
}

criterion_group!(benches, lookups);
criterion_main!(benches);
