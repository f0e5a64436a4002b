//! AVX-512 with VBMI (x86-64, Ice Lake and later Intel, Zen 4 and later AMD): `f64` lanes in
//! 512-bit registers, blocks of 64 elements whose hash bytes fill one 512-bit register.
//!
//! `vpermi2b` looks up 128 bytes of a two-register table by the low 7 bits of each index, so a
//! 256-entry permutation lookup is two of them and a blend on bit 7; `vpermb` looks up a
//! 64-byte table, which holds a 32-entry gradient table twice.
//!
//! Every value of this module's vector types comes from an [`Avx512`] token, which exists
//! only once AVX-512 F, BW (and, for the backend, VBMI) have been detected: that is what each
//! `unsafe` block relies on.
//!
//! The unit tests also run these kernels with the lookups done without VBMI (a `vpshufb`
//! chain, as in the AVX2 backend), so that CPUs with AVX-512 F and BW but no VBMI check all
//! the rest of this backend.

#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m512, __m512d, __m512i, __mmask8, __mmask16, _CMP_EQ_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _mm_cvtsi64_si128,
    _mm_cvtsi128_si64, _mm_loadu_si128, _mm_storeu_si128, _mm256_cvtepi8_epi32, _mm512_abs_pd, _mm512_abs_ps,
    _mm512_add_epi8, _mm512_add_pd, _mm512_add_ps, _mm512_and_si512, _mm512_broadcast_i32x4,
    _mm512_castpd_si512, _mm512_castps_si512, _mm512_cmp_pd_mask, _mm512_cmp_ps_mask,
    _mm512_cmplt_epi32_mask, _mm512_cmplt_epi64_mask, _mm512_cvtepi32_epi8, _mm512_cvtepi32_pd,
    _mm512_cvtepi64_epi8, _mm512_cvtepu8_epi32, _mm512_div_pd, _mm512_div_ps, _mm512_loadu_pd,
    _mm512_loadu_ps, _mm512_loadu_si512, _mm512_mask_blend_epi8, _mm512_mask_blend_pd, _mm512_mask_blend_ps,
    _mm512_maskz_mov_pd, _mm512_maskz_mov_ps, _mm512_movepi8_mask, _mm512_mul_pd, _mm512_mul_ps,
    _mm512_permutex2var_epi8, _mm512_permutex2var_ps, _mm512_permutexvar_epi8, _mm512_set1_epi8,
    _mm512_set1_pd, _mm512_set1_ps, _mm512_setzero_si512, _mm512_shuffle_epi8, _mm512_storeu_pd,
    _mm512_storeu_ps, _mm512_storeu_si512, _mm512_sub_epi8, _mm512_sub_pd, _mm512_sub_ps,
    _mm512_test_epi8_mask, _mm512_xor_si512, _mm512_zextsi128_si512,
};
use core::ops::{BitAnd, BitOr, Not};

use inoise_core::kernel::{Component, Job, Simd};

/// Proof that this CPU runs AVX-512 F and BW, and VBMI if `VBMI`: only [`Avx512::new`] makes
/// one. The backend is `Avx512<true>`; `Avx512<false>` exists for the tests.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx512<const VBMI: bool> {
    _private: (),
}

/// The `avx512vbmi` backend.
pub(crate) type Avx512Vbmi = Avx512<true>;

impl<const VBMI: bool> Avx512<VBMI> {
    /// The token, if this CPU has AVX-512 F and BW, and VBMI if `VBMI` (at run time with `std`,
    /// at compile time without).
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        #[cfg(feature = "std")]
        let ok = std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512bw")
            && (!VBMI || std::is_x86_feature_detected!("avx512vbmi"));
        #[cfg(not(feature = "std"))]
        let ok = cfg!(all(target_feature = "avx512f", target_feature = "avx512bw"))
            && (!VBMI || cfg!(target_feature = "avx512vbmi"));
        ok.then_some(Self { _private: () })
    }
}

/// A job compiled for AVX-512 with VBMI: one function per job type (see `run_avx2`).
#[inline(never)]
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vbmi")]
fn run_vbmi<J: Job<Avx512<VBMI>>, const VBMI: bool>(s: Avx512<VBMI>, job: J) -> J::Output {
    job.run(s)
}

/// A job compiled for AVX-512 F and BW.
#[inline(never)]
#[target_feature(enable = "avx2,avx512f,avx512bw")]
fn run_bw<J: Job<Avx512<VBMI>>, const VBMI: bool>(s: Avx512<VBMI>, job: J) -> J::Output {
    job.run(s)
}

/// Eight `f64` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x8(__m512d);

/// Eight lane conditions, one bit each.
#[derive(Clone, Copy)]
pub(crate) struct Mask8(__mmask8);

/// Calls AVX-512 intrinsics on values of this module's types.
macro_rules! avx512 {
    ($e:expr) => {
        // SAFETY: a value of this module's types exists only once an `Avx512` token does, so
        // AVX-512 F and BW were detected on this CPU (`Avx512::new`); the VBMI instructions
        // run only with an `Avx512<true>`, which also needs VBMI detected.
        unsafe { $e }
    };
}

binary_ops!(F64x8, avx512: (Add, add, _mm512_add_pd), (Sub, sub, _mm512_sub_pd), (Mul, mul, _mm512_mul_pd), (Div, div, _mm512_div_pd));

impl BitAnd for Mask8 {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        Self(self.0 & o.0)
    }
}

impl BitOr for Mask8 {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        Self(self.0 | o.0)
    }
}

impl Not for Mask8 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(!self.0)
    }
}

/// One gradient component per element of a block, eight bytes per chunk of eight lanes.
#[derive(Clone, Copy, Default)]
pub(crate) struct Bytes64([i64; 8]);

impl<const VBMI: bool> Simd for Avx512<VBMI> {
    type F = F64x8;
    type M = Mask8;
    type U8 = __m512i;
    type Block = [F64x8; 8];
    /// With VBMI, the permutation in four registers of 64 entries (the first four); without,
    /// its 16 rows XOR-chained as in the AVX2 backend, each in all four 128-bit lanes.
    type Perm<'a> = [__m512i; 16];
    /// The table as bytes `8·g` (exact: components are multiples of 1/8 in `[−1, 1]`): with
    /// VBMI all 32 entries twice (the first register); without, entries 0–15 and 16–31, each
    /// in all four 128-bit lanes.
    type Grad<'a> = [__m512i; 2];
    type GradBytes = Bytes64;
    const LANES: usize = 8;
    const CHUNKS: usize = 8;

    #[inline(always)]
    fn splat(self, v: f64) -> F64x8 {
        F64x8(avx512!(_mm512_set1_pd(v)))
    }
    #[inline(always)]
    fn load(self, x: &[f64]) -> F64x8 {
        let mut lanes = [f64::NAN; 8];
        if let Some(first) = x.first_chunk::<8>() {
            lanes = *first;
        } else {
            for (l, v) in lanes.iter_mut().zip(x) {
                *l = *v;
            }
        }
        // SAFETY: AVX-512 F was detected (the token `self`), and `lanes` holds 8 `f64`.
        F64x8(unsafe { _mm512_loadu_pd(lanes.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, v: F64x8, out: &mut [f64]) {
        if let Some(full) = out.first_chunk_mut::<8>() {
            // SAFETY: AVX-512 F was detected (the token `self`), and `full` holds 8 `f64`.
            unsafe { _mm512_storeu_pd(full.as_mut_ptr(), v.0) };
            return;
        }
        let mut lanes = [0.0; 8];
        // SAFETY: AVX-512 F was detected (the token `self`), and `lanes` holds 8 `f64`.
        unsafe { _mm512_storeu_pd(lanes.as_mut_ptr(), v.0) };
        for (o, l) in out.iter_mut().zip(lanes) {
            *o = l;
        }
    }
    #[inline(always)]
    fn block(self, v: F64x8) -> [F64x8; 8] {
        [v; 8]
    }
    #[inline(always)]
    fn abs(self, a: F64x8) -> F64x8 {
        F64x8(avx512!(_mm512_abs_pd(a.0)))
    }
    #[inline(always)]
    fn lt(self, a: F64x8, b: F64x8) -> Mask8 {
        Mask8(avx512!(_mm512_cmp_pd_mask::<_CMP_LT_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn le(self, a: F64x8, b: F64x8) -> Mask8 {
        Mask8(avx512!(_mm512_cmp_pd_mask::<_CMP_LE_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn eq(self, a: F64x8, b: F64x8) -> Mask8 {
        Mask8(avx512!(_mm512_cmp_pd_mask::<_CMP_EQ_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn sign(self, a: F64x8) -> Mask8 {
        Mask8(avx512!(_mm512_cmplt_epi64_mask(_mm512_castpd_si512(a.0), _mm512_setzero_si512())))
    }
    #[inline(always)]
    fn select(self, m: Mask8, a: F64x8, b: F64x8) -> F64x8 {
        F64x8(avx512!(_mm512_mask_blend_pd(m.0, b.0, a.0)))
    }
    #[inline(always)]
    fn mask(self, m: Mask8, a: F64x8) -> F64x8 {
        F64x8(avx512!(_mm512_maskz_mov_pd(m.0, a.0)))
    }
    #[inline(always)]
    fn bits(self, m: Mask8) -> u64 {
        u64::from(m.0)
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> __m512i {
        #[allow(clippy::cast_possible_wrap)]
        let v = v as i8;
        avx512!(_mm512_set1_epi8(v))
    }
    #[inline(always)]
    fn u8_add(self, a: __m512i, b: __m512i) -> __m512i {
        avx512!(_mm512_add_epi8(a, b))
    }
    #[inline(always)]
    fn store_bytes(self, v: __m512i, out: &mut [u8]) {
        let mut bytes = [0u8; 64];
        // SAFETY: AVX-512 F was detected (the token `self`), and `bytes` holds 64 bytes.
        unsafe { _mm512_storeu_si512(bytes.as_mut_ptr().cast(), v) };
        for (o, b) in out.iter_mut().zip(bytes) {
            *o = b;
        }
    }
    #[inline(always)]
    fn load_bytes(self, bytes: &[u8; 16]) -> __m512i {
        // SAFETY: AVX-512 F was detected (the token `self`), and `bytes` holds 16 bytes.
        unsafe { _mm512_zextsi128_si512(_mm_loadu_si128(bytes.as_ptr().cast())) }
    }
    #[inline(always)]
    fn low_bytes(self, v: &[F64x8; 8]) -> __m512i {
        let mut bytes = [0i64; 8];
        for (chunk, out) in v.iter().zip(&mut bytes) {
            // `vpmovqb`: the low byte of each 64-bit lane, eight bytes.
            *out = avx512!(_mm_cvtsi128_si64(_mm512_cvtepi64_epi8(_mm512_castpd_si512(chunk.0))));
        }
        // SAFETY: AVX-512 F was detected (the token `self`), and `bytes` holds 64 bytes.
        unsafe { _mm512_loadu_si512(bytes.as_ptr().cast()) }
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> [__m512i; 16] {
        let mut out = [avx512!(_mm512_setzero_si512()); 16];
        if VBMI {
            for (o, chunk) in out.iter_mut().zip(table.chunks_exact(64)) {
                // SAFETY: AVX-512 F was detected (the token `self`), and `chunk` holds 64 bytes.
                *o = unsafe { _mm512_loadu_si512(chunk.as_ptr().cast()) };
            }
        } else {
            for (o, row) in out.iter_mut().zip(&crate::arch::xor_rows(table)) {
                // SAFETY: AVX-512 F was detected (the token `self`), and `row` holds 16 bytes.
                *o = unsafe { _mm512_broadcast_i32x4(_mm_loadu_si128(row.as_ptr().cast())) };
            }
        }
        out
    }
    #[inline(always)]
    fn lookup(self, table: &[__m512i; 16], i: __m512i) -> __m512i {
        let high_half = avx512!(_mm512_movepi8_mask(i));
        if VBMI {
            let low = avx512!(_mm512_permutex2var_epi8(table[0], i, table[1]));
            let high = avx512!(_mm512_permutex2var_epi8(table[2], i, table[3]));
            return avx512!(_mm512_mask_blend_epi8(high_half, low, high));
        }
        let (low, high) = xor_chain_lookup!(
            avx512,
            table,
            i,
            self.u8_splat(16),
            _mm512_shuffle_epi8,
            _mm512_sub_epi8,
            _mm512_xor_si512
        );
        avx512!(_mm512_mask_blend_epi8(high_half, low, high))
    }
    #[inline(always)]
    fn lookup16(self, table: &[u8; 16], i: __m512i) -> __m512i {
        // SAFETY: AVX-512 F and BW were detected (the token `self`), and `table` holds 16 bytes.
        let t = unsafe { _mm512_broadcast_i32x4(_mm_loadu_si128(table.as_ptr().cast())) };
        avx512!(_mm512_shuffle_epi8(t, i))
    }
    #[inline(always)]
    fn grad(self, component: &'static Component) -> [__m512i; 2] {
        let mut bytes = [0u8; 64];
        for (b, e) in bytes.iter_mut().zip(component.eighths.iter().chain(&component.eighths)) {
            #[allow(clippy::cast_sign_loss)]
            let v = *e as u8;
            *b = v;
        }
        let mut out = [avx512!(_mm512_setzero_si512()); 2];
        if VBMI {
            // SAFETY: AVX-512 F was detected (the token `self`), and `bytes` holds 64 bytes.
            out[0] = unsafe { _mm512_loadu_si512(bytes.as_ptr().cast()) };
        } else {
            for (o, half) in out.iter_mut().zip(bytes.chunks_exact(16)) {
                // SAFETY: AVX-512 F was detected (the token `self`), and `half` holds 16 bytes.
                *o = unsafe { _mm512_broadcast_i32x4(_mm_loadu_si128(half.as_ptr().cast())) };
            }
        }
        out
    }
    #[inline(always)]
    fn grad_lookup(self, table: &[__m512i; 2], h: __m512i) -> Bytes64 {
        let g = if VBMI {
            // `vpermb` reads the low 6 bits of each index: the 32 entries twice cover them.
            avx512!(_mm512_permutexvar_epi8(h, table[0]))
        } else {
            let low4 = avx512!(_mm512_and_si512(h, _mm512_set1_epi8(15)));
            let (a, b) = avx512!((_mm512_shuffle_epi8(table[0], low4), _mm512_shuffle_epi8(table[1], low4)));
            avx512!(_mm512_mask_blend_epi8(_mm512_test_epi8_mask(h, _mm512_set1_epi8(16)), a, b))
        };
        let mut out = Bytes64::default();
        // SAFETY: AVX-512 F was detected (the token `self`), and `out` holds 64 bytes.
        unsafe { _mm512_storeu_si512(out.0.as_mut_ptr().cast(), g) };
        out
    }
    #[inline(always)]
    fn grad_chunk(self, _table: &[__m512i; 2], g: &Bytes64, k: usize, _integers: bool) -> F64x8 {
        // `k < CHUNKS = 8`: the mask only spares a bounds check.
        let eight = g.0[k & 7];
        let v = avx512!(_mm512_cvtepi32_pd(_mm256_cvtepi8_epi32(_mm_cvtsi64_si128(eight))));
        F64x8(v) * self.splat(0.125)
    }
    /// Runs `job` compiled for AVX-512 (with VBMI if `VBMI`).
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        if VBMI {
            // SAFETY: `self` exists, so AVX-512 F, BW and VBMI were detected (`Avx512::new`).
            unsafe { run_vbmi(self, job) }
        } else {
            // SAFETY: `self` exists, so AVX-512 F and BW were detected (`Avx512::new`).
            unsafe { run_bw(self, job) }
        }
    }
}

/// `table[i]` for each of the 32 bytes of `i`: two `vpermi2b` over the table's halves, the
/// high bit of each byte choosing between them. For the eight-lane `f32` backend
/// ([`Avx2Single`](super::avx2::Avx2Single)) on CPUs with VBMI.
///
/// # Safety
/// AVX-512 F, BW and VBMI must have been detected on this CPU; inlined into a function
/// compiled for them.
#[cfg(feature = "lanes")]
#[inline(always)]
pub(crate) unsafe fn lookup_vbmi_256(
    table: &[u8; 256],
    i: core::arch::x86_64::__m256i,
) -> core::arch::x86_64::__m256i {
    use core::arch::x86_64::{_mm512_castsi256_si512, _mm512_castsi512_si256};
    // SAFETY: the caller's contract: AVX-512 F, BW and VBMI were detected; `table` holds 256
    // bytes, four 64-byte loads.
    unsafe {
        // Four loads written out: a closure's body would not be compiled for AVX-512.
        let at = |o: usize| table.as_ptr().add(o).cast();
        let (t0, t1) = (_mm512_loadu_si512(at(0)), _mm512_loadu_si512(at(64)));
        let (t2, t3) = (_mm512_loadu_si512(at(128)), _mm512_loadu_si512(at(192)));
        let idx = _mm512_castsi256_si512(i);
        let low = _mm512_permutex2var_epi8(t0, idx, t1);
        let high = _mm512_permutex2var_epi8(t2, idx, t3);
        _mm512_castsi512_si256(_mm512_mask_blend_epi8(_mm512_movepi8_mask(idx), low, high))
    }
}

/// AVX-512 with VBMI in `f32`: sixteen `f32` lanes per register and blocks of four (64
/// elements, as [`Avx512Vbmi`]'s blocks of eight `f64` registers), for the `f32` evaluation's
/// batches. Its operations are the `f32` evaluation's one-lane backend's on sixteen lanes, so
/// its bits; its bytes and permutation lookups are [`Avx512Vbmi`]'s, its gradient tables `f32`
/// (one `vpermi2ps` per chunk, [`GradStore`]). With `FLOAT_GRADS` it keeps the gradients it
/// looks up as `f32` ([`GradsAs`]), for the grids.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx512Single<const FLOAT_GRADS: bool = false> {
    _private: (),
}

impl<const FLOAT_GRADS: bool> Avx512Single<FLOAT_GRADS> {
    /// The token, if this CPU has AVX-512 F, BW and VBMI.
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        Avx512Vbmi::new().map(|_| Self { _private: () })
    }

    /// This backend keeping its gradients as `f32`: it exists once this one does.
    #[inline(always)]
    pub(crate) fn with_float_grads(self) -> Avx512Single<true> {
        Avx512Single { _private: () }
    }

    /// The `f64` backend's token, for the byte operations: it exists once this one does.
    #[inline(always)]
    fn bytes(self) -> Avx512Vbmi {
        Avx512 { _private: () }
    }

    /// Sixteen `f32` lanes as they are.
    #[inline(always)]
    pub(crate) fn lanes(self, x: &[f32; 16]) -> F32x16 {
        // SAFETY: AVX-512 F was detected (the token `self`), and `x` holds 16 `f32`.
        F32x16(unsafe { _mm512_loadu_ps(x.as_ptr()) })
    }

    /// The lanes of `v`.
    #[inline(always)]
    pub(crate) fn to_array(self, v: F32x16) -> [f32; 16] {
        let mut out = [0.0f32; 16];
        // SAFETY: AVX-512 F was detected (the token `self`), and `out` holds 16 `f32`.
        unsafe { _mm512_storeu_ps(out.as_mut_ptr(), v.0) };
        out
    }
}

/// A job compiled for AVX-512 VBMI in `f32`.
#[inline(never)]
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vbmi")]
fn run_vbmi_f32<const FLOAT_GRADS: bool, J: Job<Avx512Single<FLOAT_GRADS>>>(
    s: Avx512Single<FLOAT_GRADS>,
    job: J,
) -> J::Output {
    job.run(s)
}

/// Sixteen `f32` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F32x16(__m512);

/// Sixteen lane conditions, one bit each.
#[derive(Clone, Copy)]
pub(crate) struct Mask16(__mmask16);

binary_ops!(F32x16, avx512: (Add, add, _mm512_add_ps), (Sub, sub, _mm512_sub_ps), (Mul, mul, _mm512_mul_ps), (Div, div, _mm512_div_ps));

impl BitAnd for Mask16 {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        Self(self.0 & o.0)
    }
}

impl BitOr for Mask16 {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        Self(self.0 | o.0)
    }
}

impl Not for Mask16 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(!self.0)
    }
}

/// How [`Avx512Single`] keeps a lattice point's gradient components from the lookup to the
/// dot products. The gradient tables are `f32` (32 entries in two registers, indexed by the
/// hash's low five bits: every dimension's set), so a chunk's components are one `vpermi2ps`
/// of its hashes. `GradsAs<false>` (the batches, which read each once) keeps the hashes and
/// looks the components up at each read; `GradsAs<true>` (the grids, whose rows in the cells
/// of the row before read them again) keeps the components.
pub(crate) struct GradsAs<const FLOATS: bool>;

/// A store of one gradient component for the 64 lanes ([`GradsAs`]).
pub(crate) trait GradStore {
    /// The store.
    type Store: Copy + Default;
    /// The store of the components `table` gives the 64 hashes `h`.
    fn store<const F: bool>(s: Avx512Single<F>, table: &[F32x16; 2], h: __m512i) -> Self::Store;
    /// Chunk `k`'s sixteen components (`k < 4`).
    fn chunk<const F: bool>(s: Avx512Single<F>, table: &[F32x16; 2], g: &Self::Store, k: usize) -> F32x16;
}

/// The components `table` gives the sixteen hashes `h[16k..16k + 16]` (`k < 4`).
#[inline(always)]
fn components<const F: bool>(_: Avx512Single<F>, table: &[F32x16; 2], h: &[u8; 64], k: usize) -> F32x16 {
    // `k < CHUNKS = 4`: the mask only spares a bounds check.
    let k = k & 3;
    // SAFETY: AVX-512 F was detected (the token), and `h[16k..]` holds 16 bytes.
    let bytes = unsafe { _mm_loadu_si128(h[16 * k..].as_ptr().cast()) };
    F32x16(avx512!(_mm512_permutex2var_ps(table[0].0, _mm512_cvtepu8_epi32(bytes), table[1].0)))
}

/// The 64 bytes of `h`.
#[inline(always)]
fn hash_bytes<const F: bool>(_: Avx512Single<F>, h: __m512i) -> [u8; 64] {
    let mut out = [0u8; 64];
    // SAFETY: AVX-512 F was detected (the token), and `out` holds 64 bytes.
    unsafe { _mm512_storeu_si512(out.as_mut_ptr().cast(), h) };
    out
}

impl GradStore for GradsAs<false> {
    type Store = Hashes64;
    #[inline(always)]
    fn store<const F: bool>(s: Avx512Single<F>, _: &[F32x16; 2], h: __m512i) -> Hashes64 {
        Hashes64(hash_bytes(s, h))
    }
    #[inline(always)]
    fn chunk<const F: bool>(s: Avx512Single<F>, table: &[F32x16; 2], g: &Hashes64, k: usize) -> F32x16 {
        components(s, table, &g.0, k)
    }
}

impl GradStore for GradsAs<true> {
    type Store = [[f32; 16]; 4];
    #[inline(always)]
    fn store<const F: bool>(s: Avx512Single<F>, table: &[F32x16; 2], h: __m512i) -> [[f32; 16]; 4] {
        let h = hash_bytes(s, h);
        let mut out = [[0.0; 16]; 4];
        for (k, o) in out.iter_mut().enumerate() {
            *o = s.to_array(components(s, table, &h, k));
        }
        out
    }
    #[inline(always)]
    fn chunk<const F: bool>(s: Avx512Single<F>, _: &[F32x16; 2], g: &[[f32; 16]; 4], k: usize) -> F32x16 {
        // `k < CHUNKS = 4`: the mask only spares a bounds check.
        s.lanes(&g[k & 3])
    }
}

/// The 64 hashes of a lattice point's lanes, for [`GradsAs<false>`].
#[derive(Clone, Copy)]
pub(crate) struct Hashes64([u8; 64]);

impl Default for Hashes64 {
    fn default() -> Self {
        Self([0; 64])
    }
}

impl<const FLOAT_GRADS: bool> Simd for Avx512Single<FLOAT_GRADS>
where
    GradsAs<FLOAT_GRADS>: GradStore,
{
    type F = F32x16;
    type M = Mask16;
    type U8 = __m512i;
    type Block = [F32x16; 4];
    type Perm<'a> = [__m512i; 16];
    type Grad<'a> = [F32x16; 2];
    type GradBytes = <GradsAs<FLOAT_GRADS> as GradStore>::Store;
    const LANES: usize = 16;
    const CHUNKS: usize = 4;
    const ROUNDER: f64 = 12_582_912.0;
    const ROUNDABLE: f64 = 4_194_304.0;
    const FADE_BOTH_SIDES: bool = true;

    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn splat(self, v: f64) -> F32x16 {
        F32x16(avx512!(_mm512_set1_ps(v as f32)))
    }
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn load(self, x: &[f64]) -> F32x16 {
        let mut lanes = [f32::NAN; 16];
        for (l, v) in lanes.iter_mut().zip(x) {
            *l = *v as f32;
        }
        self.lanes(&lanes)
    }
    #[inline(always)]
    fn store(self, v: F32x16, out: &mut [f64]) {
        for (o, l) in out.iter_mut().zip(self.to_array(v)) {
            *o = f64::from(l);
        }
    }
    #[inline(always)]
    fn block(self, v: F32x16) -> [F32x16; 4] {
        [v; 4]
    }
    #[inline(always)]
    fn abs(self, a: F32x16) -> F32x16 {
        F32x16(avx512!(_mm512_abs_ps(a.0)))
    }
    #[inline(always)]
    fn lt(self, a: F32x16, b: F32x16) -> Mask16 {
        Mask16(avx512!(_mm512_cmp_ps_mask::<_CMP_LT_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn le(self, a: F32x16, b: F32x16) -> Mask16 {
        Mask16(avx512!(_mm512_cmp_ps_mask::<_CMP_LE_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn eq(self, a: F32x16, b: F32x16) -> Mask16 {
        Mask16(avx512!(_mm512_cmp_ps_mask::<_CMP_EQ_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn sign(self, a: F32x16) -> Mask16 {
        Mask16(avx512!(_mm512_cmplt_epi32_mask(_mm512_castps_si512(a.0), _mm512_setzero_si512())))
    }
    #[inline(always)]
    fn select(self, m: Mask16, a: F32x16, b: F32x16) -> F32x16 {
        F32x16(avx512!(_mm512_mask_blend_ps(m.0, b.0, a.0)))
    }
    #[inline(always)]
    fn mask(self, m: Mask16, a: F32x16) -> F32x16 {
        F32x16(avx512!(_mm512_maskz_mov_ps(m.0, a.0)))
    }
    #[inline(always)]
    fn bits(self, m: Mask16) -> u64 {
        u64::from(m.0)
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> __m512i {
        self.bytes().u8_splat(v)
    }
    #[inline(always)]
    fn u8_add(self, a: __m512i, b: __m512i) -> __m512i {
        self.bytes().u8_add(a, b)
    }
    #[inline(always)]
    fn store_bytes(self, v: __m512i, out: &mut [u8]) {
        self.bytes().store_bytes(v, out);
    }
    #[inline(always)]
    fn load_bytes(self, bytes: &[u8; 16]) -> __m512i {
        self.bytes().load_bytes(bytes)
    }
    /// Each chunk's sixteen low bytes (`vpmovdb`), side by side.
    #[inline(always)]
    fn low_bytes(self, v: &[F32x16; 4]) -> __m512i {
        let mut bytes = [0u8; 64];
        for (chunk, out) in v.iter().zip(bytes.chunks_exact_mut(16)) {
            let low = avx512!(_mm512_cvtepi32_epi8(_mm512_castps_si512(chunk.0)));
            // SAFETY: AVX-512 F was detected (the token `self`), and `out` holds 16 bytes.
            unsafe { _mm_storeu_si128(out.as_mut_ptr().cast(), low) };
        }
        // SAFETY: AVX-512 F was detected (the token `self`), and `bytes` holds 64 bytes.
        unsafe { _mm512_loadu_si512(bytes.as_ptr().cast()) }
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> [__m512i; 16] {
        self.bytes().perm(table)
    }
    #[inline(always)]
    fn lookup(self, table: &[__m512i; 16], i: __m512i) -> __m512i {
        self.bytes().lookup(table, i)
    }
    #[inline(always)]
    fn lookup16(self, table: &[u8; 16], i: __m512i) -> __m512i {
        self.bytes().lookup16(table, i)
    }
    #[inline(always)]
    /// The component's 32 values as `f32` (exact: multiples of 1/8).
    fn grad(self, component: &'static Component) -> [F32x16; 2] {
        let mut values = [0.0f32; 32];
        for (v, &e) in values.iter_mut().zip(&component.values) {
            #[allow(clippy::cast_possible_truncation)]
            let x = e as f32;
            *v = x;
        }
        let (low, high) = values.split_at(16);
        let half = |h: &[f32]| {
            let mut lanes = [0.0; 16];
            lanes.copy_from_slice(h);
            self.lanes(&lanes)
        };
        [half(low), half(high)]
    }
    #[inline(always)]
    fn grad_lookup(self, table: &[F32x16; 2], h: __m512i) -> Self::GradBytes {
        GradsAs::<FLOAT_GRADS>::store(self, table, h)
    }
    /// Chunk `k`'s sixteen gradient components.
    #[inline(always)]
    fn grad_chunk(self, table: &[F32x16; 2], g: &Self::GradBytes, k: usize, _integers: bool) -> F32x16 {
        GradsAs::<FLOAT_GRADS>::chunk(self, table, g, k)
    }
    /// Runs `job` compiled for AVX-512 VBMI.
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        // SAFETY: `self` exists, so AVX-512 F, BW and VBMI were detected (`Avx512Single::new`).
        unsafe { run_vbmi_f32(self, job) }
    }
}
