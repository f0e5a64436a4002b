//! AVX2 (x86-64, Haswell and later, Zen and later): `f64` lanes in 256-bit registers, blocks of
//! 32 elements whose hash bytes fill one 256-bit register.
//!
//! The 256-entry permutation lookup has no AVX2 instruction. `vpshufb` looks up 16 entries
//! (the low 4 bits of each index; an index with bit 7 set gives 0), so the table is cut into
//! 16 rows and chained: the row `k` term is looked up at `index − 16k`, which has bit 7 clear
//! exactly when the index is in `16k .. 16k + 128`. Storing each row XOR the previous one
//! makes the terms of rows `0..8` telescope to the right entry for indices below 128, and
//! rows `8..16` likewise above; bit 7 of the index picks between the two chains. 16 shuffles,
//! 15 subtractions, 14 XORs and a blend per 32 lookups.
//!
//! Every value of this module's vector types comes from an [`Avx2`] token, which exists only
//! once AVX2 has been detected: that is what each `unsafe` block relies on.

#![allow(unsafe_code)]

use core::arch::x86_64::{
    __m128i, __m256d, __m256i, _CMP_EQ_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _mm_cvtepi8_epi32, _mm_cvtsi32_si128,
    _mm_loadu_si128, _mm256_add_epi8, _mm256_add_pd, _mm256_and_pd, _mm256_and_si256, _mm256_blendv_epi8,
    _mm256_blendv_pd, _mm256_broadcastsi128_si256, _mm256_castpd_si256, _mm256_castsi256_pd, _mm256_cmp_pd,
    _mm256_cvtepi32_pd, _mm256_div_pd, _mm256_loadu_pd, _mm256_loadu_si256, _mm256_movemask_pd,
    _mm256_mul_pd, _mm256_or_pd, _mm256_or_si256, _mm256_permute4x64_epi64, _mm256_set1_epi8,
    _mm256_set1_epi64x, _mm256_set1_pd, _mm256_shuffle_epi8, _mm256_slli_epi16, _mm256_storeu_pd,
    _mm256_storeu_si256, _mm256_sub_epi8, _mm256_sub_pd, _mm256_xor_pd, _mm256_xor_si256,
    _mm256_zextsi128_si256,
};
use core::arch::x86_64::{
    __m256, _mm_cvtsi64_si128, _mm_cvtsi128_si64, _mm256_add_ps, _mm256_and_ps, _mm256_blendv_ps,
    _mm256_castps_si256, _mm256_castsi256_ps, _mm256_castsi256_si128, _mm256_cmp_ps, _mm256_cvtepi8_epi32,
    _mm256_cvtepi32_ps, _mm256_div_ps, _mm256_loadu_ps, _mm256_movemask_ps, _mm256_mul_ps, _mm256_or_ps,
    _mm256_permutevar8x32_epi32, _mm256_set1_epi32, _mm256_set1_ps, _mm256_setr_epi32, _mm256_storeu_ps,
    _mm256_sub_ps, _mm256_xor_ps,
};
use core::ops::Not;

use inoise_core::kernel::{Component, Job, Simd};

/// Proof that this CPU runs AVX2: only [`Avx2::new`] makes one.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx2 {
    _private: (),
}

impl Avx2 {
    /// The token, if this CPU has AVX2 (at run time with `std`, at compile time without).
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        #[cfg(feature = "std")]
        let ok = std::is_x86_feature_detected!("avx2");
        #[cfg(not(feature = "std"))]
        let ok = cfg!(target_feature = "avx2");
        ok.then_some(Self { _private: () })
    }
}

/// A job compiled for AVX2: one function per job type, never inlined (into a caller without
/// AVX2 it cannot be; into a kernel it must not be, or each kernel would compile its stages
/// again), so each kernel and stage is compiled once, on its own.
#[inline(never)]
#[target_feature(enable = "avx2")]
fn run_avx2<J: Job<Avx2>>(s: Avx2, job: J) -> J::Output {
    job.run(s)
}

/// Four `f64` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x4(__m256d);

/// Four lane conditions, in the sign bit of each lane (what `vblendvpd` and `vmovmskpd` read;
/// comparisons set every bit).
#[derive(Clone, Copy)]
pub(crate) struct Mask4(__m256d);

/// Calls AVX2 intrinsics on values of this module's types.
macro_rules! avx2 {
    ($e:expr) => {
        // SAFETY: a value of this module's types exists only once an `Avx2` token does, so
        // AVX2 was detected on this CPU (`Avx2::new`).
        unsafe { $e }
    };
}

binary_ops!(F64x4, avx2: (Add, add, _mm256_add_pd), (Sub, sub, _mm256_sub_pd), (Mul, mul, _mm256_mul_pd), (Div, div, _mm256_div_pd));
binary_ops!(Mask4, avx2: (BitAnd, bitand, _mm256_and_pd), (BitOr, bitor, _mm256_or_pd));

impl Not for Mask4 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(avx2!(_mm256_xor_pd(self.0, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)))))
    }
}

/// `vpshufb` controls moving the low byte of each 64-bit lane of chunk `k` to bytes `2k` and
/// `2k + 1` of its 128-bit half (every other byte cleared: bit 7 set).
const LOW_BYTES: [[u8; 32]; 8] = {
    let mut c = [[0x80; 32]; 8];
    let mut k = 0;
    while k < 8 {
        let mut half = 0;
        while half < 2 {
            c[k][16 * half + 2 * k] = 0;
            c[k][16 * half + 2 * k + 1] = 8;
            half += 1;
        }
        k += 1;
    }
    c
};

/// After the quarters are swapped (`[q0, q2, q1, q3]`), each half holds its 16 elements in
/// the order `0 1 4 5 8 9 12 13 | 2 3 6 7 10 11 14 15`; this `vpshufb` control undoes that.
const ELEMENT_ORDER: [u8; 32] = {
    let half = [0, 1, 8, 9, 2, 3, 10, 11, 4, 5, 12, 13, 6, 7, 14, 15];
    let mut c = [0; 32];
    let mut i = 0;
    while i < 16 {
        c[i] = half[i];
        c[16 + i] = half[i];
        i += 1;
    }
    c
};

/// Byte `i` the low byte of element `i` of the chunks `v` (at most 8), in element order.
#[inline(always)]
fn low_bytes(s: Avx2, v: &[F64x4]) -> __m256i {
    // Chunk `k`'s low bytes go to bytes `2k, 2k + 1` of each 128-bit half (its lanes 0, 1 in
    // the low half, 2, 3 in the high half); the halves' 64-bit quarters and then the bytes
    // within each half are put back in element order.
    let mut packed = s.u8_splat(0);
    for (chunk, control) in v.iter().zip(&LOW_BYTES) {
        // SAFETY: AVX2 was detected (the token `s`), and `control` holds 32 bytes.
        let c = unsafe { _mm256_loadu_si256(control.as_ptr().cast()) };
        packed = avx2!(_mm256_or_si256(packed, _mm256_shuffle_epi8(_mm256_castpd_si256(chunk.0), c)));
    }
    let quarters = avx2!(_mm256_permute4x64_epi64::<0b11_01_10_00>(packed));
    // SAFETY: AVX2 was detected (the token `s`), and `ELEMENT_ORDER` holds 32 bytes.
    let order = unsafe { _mm256_loadu_si256(ELEMENT_ORDER.as_ptr().cast()) };
    avx2!(_mm256_shuffle_epi8(quarters, order))
}

/// A gradient component table: bytes `g` where every entry is an integer (3D, 4D), else `8·g`
/// (components are multiples of 1/8 in `[−1, 1]`, so exact either way); entries 0–15 and
/// 16–31, each in both 128-bit halves.
#[derive(Clone, Copy)]
pub(crate) struct GradTable {
    halves: [__m256i; 2],
}

/// One gradient component per element of a block, four bytes per chunk of four lanes.
#[derive(Clone, Copy, Default)]
pub(crate) struct Bytes32([i32; 8]);

impl Simd for Avx2 {
    type F = F64x4;
    type M = Mask4;
    type U8 = __m256i;
    type Block = [F64x4; 8];
    /// The 16 rows of the permutation, each XOR the previous one within its half (see the
    /// module docs), in both 128-bit halves of a register.
    type Perm<'a> = [__m256i; 16];
    type Grad<'a> = GradTable;
    type GradBytes = Bytes32;
    const LANES: usize = 4;
    const CHUNKS: usize = 8;

    #[inline(always)]
    fn splat(self, v: f64) -> F64x4 {
        F64x4(avx2!(_mm256_set1_pd(v)))
    }
    #[inline(always)]
    fn load(self, x: &[f64]) -> F64x4 {
        let mut lanes = [f64::NAN; 4];
        if let Some(first) = x.first_chunk::<4>() {
            lanes = *first;
        } else {
            for (l, v) in lanes.iter_mut().zip(x) {
                *l = *v;
            }
        }
        // SAFETY: AVX2 was detected (the token `self`), and `lanes` holds 4 `f64`.
        F64x4(unsafe { _mm256_loadu_pd(lanes.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, v: F64x4, out: &mut [f64]) {
        if let Some(full) = out.first_chunk_mut::<4>() {
            // SAFETY: AVX2 was detected (the token `self`), and `full` holds 4 `f64`.
            unsafe { _mm256_storeu_pd(full.as_mut_ptr(), v.0) };
            return;
        }
        let mut lanes = [0.0; 4];
        // SAFETY: AVX2 was detected (the token `self`), and `lanes` holds 4 `f64`.
        unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), v.0) };
        for (o, l) in out.iter_mut().zip(lanes) {
            *o = l;
        }
    }
    #[inline(always)]
    fn block(self, v: F64x4) -> [F64x4; 8] {
        [v; 8]
    }
    #[inline(always)]
    fn abs(self, a: F64x4) -> F64x4 {
        F64x4(avx2!(_mm256_and_pd(a.0, _mm256_castsi256_pd(_mm256_set1_epi64x(i64::MAX)))))
    }
    #[inline(always)]
    fn lt(self, a: F64x4, b: F64x4) -> Mask4 {
        Mask4(avx2!(_mm256_cmp_pd::<_CMP_LT_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn le(self, a: F64x4, b: F64x4) -> Mask4 {
        Mask4(avx2!(_mm256_cmp_pd::<_CMP_LE_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn eq(self, a: F64x4, b: F64x4) -> Mask4 {
        Mask4(avx2!(_mm256_cmp_pd::<_CMP_EQ_OQ>(a.0, b.0)))
    }
    #[inline(always)]
    fn sign(self, a: F64x4) -> Mask4 {
        Mask4(a.0)
    }
    #[inline(always)]
    fn select(self, m: Mask4, a: F64x4, b: F64x4) -> F64x4 {
        F64x4(avx2!(_mm256_blendv_pd(b.0, a.0, m.0)))
    }
    #[inline(always)]
    fn mask(self, m: Mask4, a: F64x4) -> F64x4 {
        F64x4(avx2!(_mm256_blendv_pd(_mm256_set1_pd(0.0), a.0, m.0)))
    }
    #[inline(always)]
    fn bits(self, m: Mask4) -> u64 {
        #[allow(clippy::cast_sign_loss)]
        let b = avx2!(_mm256_movemask_pd(m.0)) as u64;
        b
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> __m256i {
        #[allow(clippy::cast_possible_wrap)]
        let v = v as i8;
        avx2!(_mm256_set1_epi8(v))
    }
    #[inline(always)]
    fn u8_add(self, a: __m256i, b: __m256i) -> __m256i {
        avx2!(_mm256_add_epi8(a, b))
    }
    #[inline(always)]
    fn store_bytes(self, v: __m256i, out: &mut [u8]) {
        let mut bytes = [0u8; 32];
        // SAFETY: AVX2 was detected (the token `self`), and `bytes` holds 32 bytes.
        unsafe { _mm256_storeu_si256(bytes.as_mut_ptr().cast(), v) };
        for (o, b) in out.iter_mut().zip(bytes) {
            *o = b;
        }
    }
    #[inline(always)]
    fn load_bytes(self, bytes: &[u8; 16]) -> __m256i {
        // SAFETY: AVX2 was detected (the token `self`), and `bytes` holds 16 bytes.
        unsafe { _mm256_zextsi128_si256(_mm_loadu_si128(bytes.as_ptr().cast())) }
    }
    #[inline(always)]
    fn low_bytes(self, v: &[F64x4; 8]) -> __m256i {
        low_bytes(self, v)
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> [__m256i; 16] {
        let rows = crate::arch::xor_rows(table);
        let mut out = [self.u8_splat(0); 16];
        for (o, row) in out.iter_mut().zip(&rows) {
            // SAFETY: AVX2 was detected (the token `self`), and `row` holds 16 bytes.
            *o = unsafe { _mm256_broadcastsi128_si256(_mm_loadu_si128(row.as_ptr().cast::<__m128i>())) };
        }
        out
    }
    #[inline(always)]
    fn lookup(self, table: &[__m256i; 16], i: __m256i) -> __m256i {
        let (low, high) = xor_chain_lookup!(
            avx2,
            table,
            i,
            self.u8_splat(16),
            _mm256_shuffle_epi8,
            _mm256_sub_epi8,
            _mm256_xor_si256
        );
        avx2!(_mm256_blendv_epi8(low, high, i))
    }
    #[inline(always)]
    fn lookup16(self, table: &[u8; 16], i: __m256i) -> __m256i {
        // SAFETY: AVX2 was detected (the token `self`), and `table` holds 16 bytes.
        let t = unsafe { _mm256_broadcastsi128_si256(_mm_loadu_si128(table.as_ptr().cast::<__m128i>())) };
        avx2!(_mm256_shuffle_epi8(t, i))
    }
    #[inline(always)]
    fn grad(self, component: &'static Component) -> GradTable {
        // Integers as they are (3D and 4D), else eighths: exact either way.
        let integers = component.integers;
        let mut bytes = [[0u8; 16]; 2];
        for (half, src) in bytes.iter_mut().zip(component.eighths.chunks_exact(16)) {
            for (b, e) in half.iter_mut().zip(src) {
                #[allow(clippy::cast_sign_loss)]
                let v = if integers { e / 8 } else { *e } as u8;
                *b = v;
            }
        }
        let mut halves = [self.u8_splat(0); 2];
        for (o, half) in halves.iter_mut().zip(&bytes) {
            // SAFETY: AVX2 was detected (the token `self`), and `half` holds 16 bytes.
            *o = unsafe { _mm256_broadcastsi128_si256(_mm_loadu_si128(half.as_ptr().cast::<__m128i>())) };
        }
        GradTable { halves }
    }
    #[inline(always)]
    fn grad_lookup(self, table: &GradTable, h: __m256i) -> Bytes32 {
        let g = grad_bytes(self, table, h);
        let mut out = Bytes32::default();
        // SAFETY: AVX2 was detected (the token `self`), and `out` holds 32 bytes.
        unsafe { _mm256_storeu_si256(out.0.as_mut_ptr().cast(), g) };
        out
    }
    #[inline(always)]
    fn grad_chunk(self, _table: &GradTable, g: &Bytes32, k: usize, integers: bool) -> F64x4 {
        // `k < CHUNKS = 8`: the mask only spares a bounds check.
        let v = F64x4(avx2!(_mm256_cvtepi32_pd(_mm_cvtepi8_epi32(_mm_cvtsi32_si128(g.0[k & 7])))));
        if integers { v } else { v * self.splat(0.125) }
    }
    /// Runs `job` compiled for AVX2.
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        // SAFETY: `self` exists, so AVX2 was detected on this CPU (`Avx2::new`).
        unsafe { run_avx2(self, job) }
    }
}

/// AVX2 on blocks of 8 elements (two chunks): one `f32x8` or `f64x8` of the `lanes`
/// functions. The same registers and operations as [`Avx2`], but blocks a quarter the size, so
/// a kernel on one vector does not move 32 elements' worth of data; its permutation lookup is
/// the table indexed byte by byte, since the 16-shuffle chain costs as much for 8 elements as
/// for 32 (kernels for so few elements hash on the scalar core anyway,
/// [`kernel::noise_scalar_hashes`](inoise_core::kernel::noise_scalar_hashes)).
#[cfg(feature = "lanes")]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx2Eight {
    _private: (),
}

#[cfg(feature = "lanes")]
impl Avx2Eight {
    /// The token, if this CPU has AVX2.
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        Avx2::new().map(|_| Self { _private: () })
    }

    /// The full-width token: this one exists only once AVX2 was detected.
    #[inline(always)]
    fn wide(self) -> Avx2 {
        Avx2 { _private: () }
    }
}

/// The first 8 bytes of `i` looked up in `table` one by one, the rest 0: the lookup of the
/// blocks of 8 ([`Avx2Eight`], [`Avx2Single`]), for which the 16-shuffle chain costs as much
/// as for 32.
#[cfg(feature = "lanes")]
#[inline(always)]
fn lookup_eight(s: Avx2, table: &[u8; 256], i: __m256i) -> __m256i {
    let mut bytes = [0u8; 32];
    s.store_bytes(i, &mut bytes);
    let mut out = [0u8; 16];
    for (o, b) in out.iter_mut().zip(&bytes).take(8) {
        *o = table[usize::from(*b)];
    }
    s.load_bytes(&out)
}

/// A job compiled for AVX2 on blocks of 8, as [`run_avx2`].
#[cfg(feature = "lanes")]
#[inline(never)]
#[target_feature(enable = "avx2")]
fn run_avx2_eight<J: Job<Avx2Eight>>(s: Avx2Eight, job: J) -> J::Output {
    job.run(s)
}

#[cfg(feature = "lanes")]
impl Simd for Avx2Eight {
    type F = F64x4;
    type M = Mask4;
    type U8 = __m256i;
    type Block = [F64x4; 2];
    type Perm<'a> = &'a [u8; 256];
    type Grad<'a> = GradTable;
    /// The low 8 bytes of [`Avx2`]'s.
    type GradBytes = [i32; 2];
    const LANES: usize = 4;
    const CHUNKS: usize = 2;

    #[inline(always)]
    fn splat(self, v: f64) -> F64x4 {
        self.wide().splat(v)
    }
    #[inline(always)]
    fn load(self, x: &[f64]) -> F64x4 {
        self.wide().load(x)
    }
    #[inline(always)]
    fn store(self, v: F64x4, out: &mut [f64]) {
        self.wide().store(v, out);
    }
    #[inline(always)]
    fn block(self, v: F64x4) -> [F64x4; 2] {
        [v; 2]
    }
    #[inline(always)]
    fn abs(self, a: F64x4) -> F64x4 {
        self.wide().abs(a)
    }
    #[inline(always)]
    fn lt(self, a: F64x4, b: F64x4) -> Mask4 {
        self.wide().lt(a, b)
    }
    #[inline(always)]
    fn le(self, a: F64x4, b: F64x4) -> Mask4 {
        self.wide().le(a, b)
    }
    #[inline(always)]
    fn eq(self, a: F64x4, b: F64x4) -> Mask4 {
        self.wide().eq(a, b)
    }
    #[inline(always)]
    fn sign(self, a: F64x4) -> Mask4 {
        self.wide().sign(a)
    }
    #[inline(always)]
    fn select(self, m: Mask4, a: F64x4, b: F64x4) -> F64x4 {
        self.wide().select(m, a, b)
    }
    #[inline(always)]
    fn mask(self, m: Mask4, a: F64x4) -> F64x4 {
        self.wide().mask(m, a)
    }
    #[inline(always)]
    fn bits(self, m: Mask4) -> u64 {
        self.wide().bits(m)
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> __m256i {
        self.wide().u8_splat(v)
    }
    #[inline(always)]
    fn u8_add(self, a: __m256i, b: __m256i) -> __m256i {
        self.wide().u8_add(a, b)
    }
    #[inline(always)]
    fn low_bytes(self, v: &[F64x4; 2]) -> __m256i {
        low_bytes(self.wide(), v)
    }
    #[inline(always)]
    fn store_bytes(self, v: __m256i, out: &mut [u8]) {
        self.wide().store_bytes(v, out);
    }
    #[inline(always)]
    fn load_bytes(self, bytes: &[u8; 16]) -> __m256i {
        self.wide().load_bytes(bytes)
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> &[u8; 256] {
        table
    }
    /// The bytes of this token's 8 elements looked up one by one, the rest 0.
    #[inline(always)]
    fn lookup(self, table: &&[u8; 256], i: __m256i) -> __m256i {
        lookup_eight(self.wide(), table, i)
    }
    #[inline(always)]
    fn lookup16(self, table: &[u8; 16], i: __m256i) -> __m256i {
        self.wide().lookup16(table, i)
    }
    #[inline(always)]
    fn grad(self, component: &'static Component) -> GradTable {
        self.wide().grad(component)
    }
    #[inline(always)]
    fn grad_lookup(self, table: &GradTable, h: __m256i) -> [i32; 2] {
        let Bytes32(all) = self.wide().grad_lookup(table, h);
        [all[0], all[1]]
    }
    #[inline(always)]
    fn grad_chunk(self, _table: &GradTable, g: &[i32; 2], k: usize, integers: bool) -> F64x4 {
        // `k < CHUNKS = 2`: the mask only spares a bounds check.
        let v = F64x4(avx2!(_mm256_cvtepi32_pd(_mm_cvtepi8_epi32(_mm_cvtsi32_si128(g[k & 1])))));
        if integers { v } else { v * self.splat(0.125) }
    }
    /// Runs `job` compiled for AVX2.
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        // SAFETY: `self` exists, so AVX2 was detected on this CPU (`Avx2Eight::new`).
        unsafe { run_avx2_eight(self, job) }
    }
}

/// Eight `f32` lanes, for the `f32` evaluation ([`inoise_core::Single`]).
#[derive(Clone, Copy)]
pub(crate) struct F32x8(__m256);

/// Eight lane conditions, in the sign bit of each lane (what `vblendvps` and `vmovmskps` read;
/// comparisons set every bit).
#[derive(Clone, Copy)]
pub(crate) struct Mask8(__m256);

binary_ops!(F32x8, avx2: (Add, add, _mm256_add_ps), (Sub, sub, _mm256_sub_ps), (Mul, mul, _mm256_mul_ps), (Div, div, _mm256_div_ps));
binary_ops!(Mask8, avx2: (BitAnd, bitand, _mm256_and_ps), (BitOr, bitor, _mm256_or_ps));

impl Not for Mask8 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(avx2!(_mm256_xor_ps(self.0, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))))
    }
}

/// The low bytes of a register's eight `f32` lanes, in its first eight bytes: each half's
/// four gathered to its first dword (`LOW_BYTES_32`), then the halves' first dwords side by
/// side.
#[inline(always)]
fn low_bytes_of(v: F32x8) -> __m256i {
    // SAFETY: AVX2 was detected (a value of `F32x8` exists only through an AVX2 token), and
    // `LOW_BYTES_32` holds 32 bytes.
    let c = unsafe { _mm256_loadu_si256(LOW_BYTES_32.as_ptr().cast()) };
    let packed = avx2!(_mm256_shuffle_epi8(_mm256_castps_si256(v.0), c));
    avx2!(_mm256_permutevar8x32_epi32(packed, _mm256_setr_epi32(0, 4, 2, 3, 1, 5, 6, 7)))
}

/// The gradient component byte of every hash byte of `h` (taken mod 32).
#[inline(always)]
fn grad_bytes(_token: Avx2, table: &GradTable, h: __m256i) -> __m256i {
    let low4 = avx2!(_mm256_and_si256(h, _mm256_set1_epi8(15)));
    let [t0, t1] = table.halves;
    let (a, b) = avx2!((_mm256_shuffle_epi8(t0, low4), _mm256_shuffle_epi8(t1, low4)));
    // Bit 4 of each byte moved to bit 7, where `vpblendvb` reads it.
    avx2!(_mm256_blendv_epi8(a, b, _mm256_slli_epi16::<3>(h)))
}

/// Chunk `k`'s eight component bytes (of eight lanes) of a [`Bytes32`].
#[inline(always)]
fn eight_bytes(g: &Bytes32, k: usize) -> i64 {
    // `k < 4`: the mask only spares a bounds check.
    let k = k & 3;
    #[allow(clippy::cast_sign_loss)]
    let low = i64::from(g.0[2 * k] as u32);
    low | (i64::from(g.0[2 * k + 1]) << 32)
}

/// Eight component bytes as `f32` lanes: the table's integers as they are, eighths divided
/// by 8 (exact either way).
#[inline(always)]
fn f32_components(_token: Avx2, eight: i64, integers: bool) -> F32x8 {
    let v = F32x8(avx2!(_mm256_cvtepi32_ps(_mm256_cvtepi8_epi32(_mm_cvtsi64_si128(eight)))));
    if integers { v } else { v * F32x8(avx2!(_mm256_set1_ps(0.125))) }
}

/// The operations the eight-lane `f32` backends ([`Avx2Single`], [`Avx2Single32`]) share: IEEE
/// single precision on one AVX2 register, lane by lane, and [`Avx2`]'s byte operations and
/// gradient tables.
macro_rules! f32x8_ops {
    () => {
        #[inline(always)]
        #[allow(clippy::cast_possible_truncation)]
        fn splat(self, v: f64) -> F32x8 {
            F32x8(avx2!(_mm256_set1_ps(v as f32)))
        }
        #[inline(always)]
        #[allow(clippy::cast_possible_truncation)]
        fn load(self, x: &[f64]) -> F32x8 {
            let mut lanes = [f32::NAN; 8];
            for (l, v) in lanes.iter_mut().zip(x) {
                *l = *v as f32;
            }
            // SAFETY: AVX2 was detected (the token `self`), and `lanes` holds 8 `f32`.
            F32x8(unsafe { _mm256_loadu_ps(lanes.as_ptr()) })
        }
        #[inline(always)]
        fn store(self, v: F32x8, out: &mut [f64]) {
            let mut lanes = [0.0f32; 8];
            // SAFETY: AVX2 was detected (the token `self`), and `lanes` holds 8 `f32`.
            unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), v.0) };
            for (o, l) in out.iter_mut().zip(lanes) {
                *o = f64::from(l);
            }
        }
        #[inline(always)]
        fn abs(self, a: F32x8) -> F32x8 {
            F32x8(avx2!(_mm256_and_ps(a.0, _mm256_castsi256_ps(_mm256_set1_epi32(i32::MAX)))))
        }
        #[inline(always)]
        fn lt(self, a: F32x8, b: F32x8) -> Mask8 {
            Mask8(avx2!(_mm256_cmp_ps::<_CMP_LT_OQ>(a.0, b.0)))
        }
        #[inline(always)]
        fn le(self, a: F32x8, b: F32x8) -> Mask8 {
            Mask8(avx2!(_mm256_cmp_ps::<_CMP_LE_OQ>(a.0, b.0)))
        }
        #[inline(always)]
        fn eq(self, a: F32x8, b: F32x8) -> Mask8 {
            Mask8(avx2!(_mm256_cmp_ps::<_CMP_EQ_OQ>(a.0, b.0)))
        }
        #[inline(always)]
        fn sign(self, a: F32x8) -> Mask8 {
            Mask8(a.0)
        }
        #[inline(always)]
        fn select(self, m: Mask8, a: F32x8, b: F32x8) -> F32x8 {
            F32x8(avx2!(_mm256_blendv_ps(b.0, a.0, m.0)))
        }
        #[inline(always)]
        fn mask(self, m: Mask8, a: F32x8) -> F32x8 {
            F32x8(avx2!(_mm256_blendv_ps(_mm256_set1_ps(0.0), a.0, m.0)))
        }
        #[inline(always)]
        fn bits(self, m: Mask8) -> u64 {
            #[allow(clippy::cast_sign_loss)]
            let b = avx2!(_mm256_movemask_ps(m.0)) as u64;
            b
        }
        #[inline(always)]
        fn u8_splat(self, v: u8) -> __m256i {
            self.wide().u8_splat(v)
        }
        #[inline(always)]
        fn u8_add(self, a: __m256i, b: __m256i) -> __m256i {
            self.wide().u8_add(a, b)
        }
        #[inline(always)]
        fn store_bytes(self, v: __m256i, out: &mut [u8]) {
            self.wide().store_bytes(v, out);
        }
        #[inline(always)]
        fn load_bytes(self, bytes: &[u8; 16]) -> __m256i {
            self.wide().load_bytes(bytes)
        }
        #[inline(always)]
        fn lookup16(self, table: &[u8; 16], i: __m256i) -> __m256i {
            self.wide().lookup16(table, i)
        }
        #[inline(always)]
        fn grad(self, component: &'static Component) -> GradTable {
            self.wide().grad(component)
        }
    };
}

/// AVX2 in `f32`: one `f32x8` of the `f32` evaluation's `lanes` functions, eight lanes in one
/// chunk, the point kernels' operations in single precision (those of the `f32` evaluation's
/// one-lane backend, so its bits). Its bytes and gradient tables are [`Avx2`]'s. Its
/// permutation lookups are byte by byte, as [`Avx2Eight`]'s ([`Bytewise`]), or on a CPU with
/// AVX-512 VBMI ([`Vbmi`]) two `vpermi2b` over the whole table, which cost the same for 8 bytes
/// as for 64.
#[cfg(feature = "lanes")]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx2Single<L = Bytewise> {
    _lookups: L,
}

/// How an [`Avx2Single`] looks up the permutation, and what its jobs are compiled for.
#[cfg(feature = "lanes")]
pub(crate) trait Lookups: Copy + core::fmt::Debug + 'static {
    /// Whether the lookups are VBMI's.
    const VBMI: bool;
    /// Runs `job` in a function compiled for these lookups' instructions.
    fn run<J: Job<Avx2Single<Self>>>(s: Avx2Single<Self>, job: J) -> J::Output;
}

/// Byte-by-byte lookups, AVX2 only.
#[cfg(feature = "lanes")]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bytewise(());

/// VBMI's lookups: made only once AVX-512 F, BW and VBMI were detected.
#[cfg(feature = "lanes")]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Vbmi(());

#[cfg(feature = "lanes")]
impl Lookups for Bytewise {
    const VBMI: bool = false;
    #[inline]
    fn run<J: Job<Avx2Single<Self>>>(s: Avx2Single<Self>, job: J) -> J::Output {
        // SAFETY: `s` exists, so AVX2 was detected on this CPU (`Avx2Single::new`).
        unsafe { run_avx2_single(s, job) }
    }
}

#[cfg(feature = "lanes")]
impl Lookups for Vbmi {
    const VBMI: bool = true;
    #[inline]
    fn run<J: Job<Avx2Single<Self>>>(s: Avx2Single<Self>, job: J) -> J::Output {
        // SAFETY: `s` exists with `Vbmi`, so AVX2 and AVX-512 F, BW and VBMI were detected
        // (`Avx2Single::vbmi`).
        unsafe { run_vbmi_single(s, job) }
    }
}

#[cfg(feature = "lanes")]
impl Avx2Single {
    /// The token, if this CPU has AVX2.
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        Avx2::new().map(|_| Self { _lookups: Bytewise(()) })
    }

    /// The token with VBMI's lookups, if this CPU has AVX2 and AVX-512 F, BW and VBMI.
    #[cfg(feature = "lanes")]
    #[inline]
    pub(crate) fn vbmi() -> Option<Avx2Single<Vbmi>> {
        let vbmi = super::avx512::Avx512Vbmi::new().is_some();
        Avx2::new().filter(|_| vbmi).map(|_| Avx2Single { _lookups: Vbmi(()) })
    }
}

#[cfg(feature = "lanes")]
impl<L: Lookups> Avx2Single<L> {
    /// The `f64` token: this one exists only once AVX2 was detected.
    #[inline(always)]
    fn wide(self) -> Avx2 {
        Avx2 { _private: () }
    }

    /// Eight `f32` lanes as they are (no `f64` round trip).
    #[inline(always)]
    pub(crate) fn lanes(self, x: &[f32; 8]) -> [F32x8; 1] {
        // SAFETY: AVX2 was detected (the token `self`), and `x` holds 8 `f32`.
        [F32x8(unsafe { _mm256_loadu_ps(x.as_ptr()) })]
    }

    /// The lanes of `v`.
    #[inline(always)]
    pub(crate) fn to_array(self, v: [F32x8; 1]) -> [f32; 8] {
        let mut out = [0.0f32; 8];
        // SAFETY: AVX2 was detected (the token `self`), and `out` holds 8 `f32`.
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), v[0].0) };
        out
    }
}

/// A job compiled for AVX2 in `f32`, as [`run_avx2`].
#[cfg(feature = "lanes")]
#[inline(never)]
#[target_feature(enable = "avx2")]
fn run_avx2_single<J: Job<Avx2Single<Bytewise>>>(s: Avx2Single<Bytewise>, job: J) -> J::Output {
    job.run(s)
}

/// A job compiled for AVX2 in `f32` with AVX-512 VBMI's lookups.
#[cfg(feature = "lanes")]
#[inline(never)]
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vbmi")]
fn run_vbmi_single<J: Job<Avx2Single<Vbmi>>>(s: Avx2Single<Vbmi>, job: J) -> J::Output {
    job.run(s)
}

/// `vpshufb` control moving the low byte of each 32-bit lane of a 128-bit half to its first
/// four bytes (the rest cleared).
const LOW_BYTES_32: [u8; 32] = {
    let mut c = [0x80; 32];
    let mut i = 0;
    while i < 4 {
        c[i] = 4 * i as u8;
        c[16 + i] = 4 * i as u8;
        i += 1;
    }
    c
};

#[cfg(feature = "lanes")]
impl<L: Lookups> Simd for Avx2Single<L> {
    type F = F32x8;
    type M = Mask8;
    type U8 = __m256i;
    type Block = [F32x8; 1];
    type Perm<'a> = &'a [u8; 256];
    type Grad<'a> = GradTable;
    /// The eight elements' component bytes.
    type GradBytes = i64;
    const LANES: usize = 8;
    const CHUNKS: usize = 1;
    const ROUNDER: f64 = 12_582_912.0;
    const ROUNDABLE: f64 = 4_194_304.0;
    const FADE_BOTH_SIDES: bool = true;

    f32x8_ops!();
    #[inline(always)]
    fn block(self, v: F32x8) -> [F32x8; 1] {
        [v]
    }
    /// Each half's four low bytes gathered to its first four, then the halves' first dwords
    /// side by side.
    #[inline(always)]
    fn low_bytes(self, v: &[F32x8; 1]) -> __m256i {
        low_bytes_of(v[0])
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> &[u8; 256] {
        table
    }
    /// The bytes of this token's 8 elements looked up one by one, the rest 0; with VBMI,
    /// every byte through the whole table.
    #[inline(always)]
    fn lookup(self, table: &&[u8; 256], i: __m256i) -> __m256i {
        if L::VBMI {
            // SAFETY: an `Avx2Single<Vbmi>` exists only once AVX-512 F, BW and VBMI were
            // detected (`Avx2Single::vbmi`).
            return unsafe { super::avx512::lookup_vbmi_256(table, i) };
        }
        lookup_eight(self.wide(), table, i)
    }
    /// The eight lanes' bytes moved to a general register, not stored and reloaded.
    #[inline(always)]
    fn grad_lookup(self, table: &GradTable, h: __m256i) -> i64 {
        avx2!(_mm_cvtsi128_si64(_mm256_castsi256_si128(grad_bytes(self.wide(), table, h))))
    }
    #[inline(always)]
    fn grad_chunk(self, _table: &GradTable, g: &i64, _k: usize, integers: bool) -> F32x8 {
        f32_components(self.wide(), *g, integers)
    }
    /// Runs `job` compiled for AVX2 (and with VBMI, for AVX-512 VBMI too).
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        L::run(self, job)
    }
}

/// AVX2 in `f32` on blocks of four registers (32 elements, as [`Avx2`]'s blocks of eight
/// `f64` registers), for the `f32` evaluation's batches: [`Avx2Single`]'s operations, with
/// [`Avx2`]'s 16-shuffle permutation lookup, which costs the same for 32 bytes as for 8.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx2Single32 {
    _private: (),
}

impl Avx2Single32 {
    /// The token, if this CPU has AVX2.
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        Avx2::new().map(|_| Self { _private: () })
    }

    /// The `f64` token: this one exists only once AVX2 was detected.
    #[inline(always)]
    fn wide(self) -> Avx2 {
        Avx2 { _private: () }
    }

    /// Eight `f32` lanes as they are.
    #[inline(always)]
    pub(crate) fn lanes(self, x: &[f32; 8]) -> F32x8 {
        // SAFETY: AVX2 was detected (the token `self`), and `x` holds 8 `f32`.
        F32x8(unsafe { _mm256_loadu_ps(x.as_ptr()) })
    }

    /// The lanes of `v`.
    #[inline(always)]
    pub(crate) fn to_array(self, v: F32x8) -> [f32; 8] {
        let mut out = [0.0f32; 8];
        // SAFETY: AVX2 was detected (the token `self`), and `out` holds 8 `f32`.
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), v.0) };
        out
    }
}

/// A job compiled for AVX2 in `f32` on blocks of 32.
#[inline(never)]
#[target_feature(enable = "avx2")]
fn run_avx2_single32<J: Job<Avx2Single32>>(s: Avx2Single32, job: J) -> J::Output {
    job.run(s)
}

impl Simd for Avx2Single32 {
    type F = F32x8;
    type M = Mask8;
    type U8 = __m256i;
    type Block = [F32x8; 4];
    type Perm<'a> = [__m256i; 16];
    type Grad<'a> = GradTable;
    type GradBytes = Bytes32;
    const LANES: usize = 8;
    const CHUNKS: usize = 4;
    const ROUNDER: f64 = 12_582_912.0;
    const ROUNDABLE: f64 = 4_194_304.0;
    const FADE_BOTH_SIDES: bool = true;

    f32x8_ops!();
    #[inline(always)]
    fn block(self, v: F32x8) -> [F32x8; 4] {
        [v; 4]
    }
    /// Each chunk's eight low bytes ([`Avx2Single`]'s gather), side by side.
    #[inline(always)]
    fn low_bytes(self, v: &[F32x8; 4]) -> __m256i {
        let mut eights = [0i64; 4];
        for (e, chunk) in eights.iter_mut().zip(v) {
            *e = avx2!(_mm_cvtsi128_si64(_mm256_castsi256_si128(low_bytes_of(*chunk))));
        }
        // SAFETY: AVX2 was detected (the token `self`), and `eights` holds 32 bytes.
        unsafe { _mm256_loadu_si256(eights.as_ptr().cast()) }
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> [__m256i; 16] {
        self.wide().perm(table)
    }
    #[inline(always)]
    fn lookup(self, table: &[__m256i; 16], i: __m256i) -> __m256i {
        self.wide().lookup(table, i)
    }
    #[inline(always)]
    fn grad_lookup(self, table: &GradTable, h: __m256i) -> Bytes32 {
        self.wide().grad_lookup(table, h)
    }
    /// Chunk `k`'s eight component bytes as `f32` (the table's integers, or eighths divided
    /// by 8: exact).
    #[inline(always)]
    fn grad_chunk(self, _table: &GradTable, g: &Bytes32, k: usize, integers: bool) -> F32x8 {
        f32_components(self.wide(), eight_bytes(g, k), integers)
    }
    /// Runs `job` compiled for AVX2.
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        // SAFETY: `self` exists, so AVX2 was detected on this CPU (`Avx2Single32::new`).
        unsafe { run_avx2_single32(self, job) }
    }
}
