//! NEON (aarch64: Apple silicon, Graviton, phones): `f64` lanes in 128-bit registers, blocks
//! of 16 elements whose hash bytes fill one 128-bit register.
//!
//! `tbl` looks up 64 bytes of a four-register table (an index past the end gives 0) and `tbx`
//! likewise but keeps the destination byte, so a 256-entry permutation lookup is one `tbl`
//! and three `tbx` at `index − 64k`; a 32-entry gradient table is one two-register `tbl`.
//!
//! This module is compiled only where NEON is enabled at compile time (every aarch64 Linux,
//! macOS and Android target), which is what each `unsafe` block relies on.

#![allow(unsafe_code)]

use core::arch::aarch64::{
    float64x2_t, uint8x16_t, uint8x16x2_t, uint8x16x4_t, uint64x2_t, vabsq_f64, vaddq_f64, vaddq_u8,
    vandq_u8, vandq_u64, vbslq_f64, vceqq_f64, vcleq_f64, vcltq_f64, vcltzq_s64, vdivq_f64, vdupq_n_f64,
    vdupq_n_u8, vdupq_n_u64, veorq_u64, vgetq_lane_u64, vld1q_f64, vld1q_u8, vmulq_f64, vorrq_u64,
    vqtbl1q_u8, vqtbl2q_u8, vqtbl4q_u8, vqtbx4q_u8, vreinterpretq_f64_u64, vreinterpretq_s64_f64,
    vreinterpretq_u64_f64, vst1q_f64, vst1q_u8, vsubq_f64, vsubq_u8,
};
use core::ops::Not;

use inoise_core::kernel::{Component, Job, Simd};

/// The NEON backend (always available where this module is compiled).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Neon {
    _private: (),
}

impl Neon {
    /// The token.
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        Some(Self { _private: () })
    }
}

/// A job in a function of its own, as on the x86 backends (`run_avx2`): each kernel compiled
/// once, not inlined into the driver.
#[inline(never)]
fn run_neon<J: Job<Neon>>(s: Neon, job: J) -> J::Output {
    job.run(s)
}

/// Two `f64` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x2(float64x2_t);

/// Two lane conditions, all bits of a lane set or clear.
#[derive(Clone, Copy)]
pub(crate) struct Mask2(uint64x2_t);

/// Calls NEON intrinsics.
macro_rules! neon {
    ($e:expr) => {
        // SAFETY: this module is compiled only with NEON enabled at compile time
        // (`target_feature = "neon"`), so every CPU this code runs on has it.
        unsafe { $e }
    };
}

binary_ops!(F64x2, neon: (Add, add, vaddq_f64), (Sub, sub, vsubq_f64), (Mul, mul, vmulq_f64), (Div, div, vdivq_f64));
binary_ops!(Mask2, neon: (BitAnd, bitand, vandq_u64), (BitOr, bitor, vorrq_u64));

impl Not for Mask2 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(neon!(veorq_u64(self.0, vdupq_n_u64(u64::MAX))))
    }
}

/// One gradient component per element of a block.
#[derive(Clone, Copy, Default)]
pub(crate) struct Bytes16([[i8; 2]; 8]);

impl Simd for Neon {
    type F = F64x2;
    type M = Mask2;
    type U8 = uint8x16_t;
    type Block = [F64x2; 8];
    type Perm<'a> = [uint8x16x4_t; 4];
    /// The table as bytes `8·g` (exact: components are multiples of 1/8 in `[−1, 1]`).
    type Grad<'a> = uint8x16x2_t;
    type GradBytes = Bytes16;
    const LANES: usize = 2;
    const CHUNKS: usize = 8;

    #[inline(always)]
    fn splat(self, v: f64) -> F64x2 {
        F64x2(neon!(vdupq_n_f64(v)))
    }
    #[inline(always)]
    fn load(self, x: &[f64]) -> F64x2 {
        let mut lanes = [f64::NAN; 2];
        for (l, v) in lanes.iter_mut().zip(x) {
            *l = *v;
        }
        // SAFETY: NEON is enabled (module docs), and `lanes` holds 2 `f64`.
        F64x2(unsafe { vld1q_f64(lanes.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, v: F64x2, out: &mut [f64]) {
        if let Some(full) = out.first_chunk_mut::<2>() {
            // SAFETY: NEON is enabled (module docs), and `full` holds 2 `f64`.
            unsafe { vst1q_f64(full.as_mut_ptr(), v.0) };
            return;
        }
        let mut lanes = [0.0; 2];
        // SAFETY: NEON is enabled (module docs), and `lanes` holds 2 `f64`.
        unsafe { vst1q_f64(lanes.as_mut_ptr(), v.0) };
        for (o, l) in out.iter_mut().zip(lanes) {
            *o = l;
        }
    }
    #[inline(always)]
    fn block(self, v: F64x2) -> [F64x2; 8] {
        [v; 8]
    }
    #[inline(always)]
    fn abs(self, a: F64x2) -> F64x2 {
        F64x2(neon!(vabsq_f64(a.0)))
    }
    #[inline(always)]
    fn lt(self, a: F64x2, b: F64x2) -> Mask2 {
        Mask2(neon!(vcltq_f64(a.0, b.0)))
    }
    #[inline(always)]
    fn le(self, a: F64x2, b: F64x2) -> Mask2 {
        Mask2(neon!(vcleq_f64(a.0, b.0)))
    }
    #[inline(always)]
    fn eq(self, a: F64x2, b: F64x2) -> Mask2 {
        Mask2(neon!(vceqq_f64(a.0, b.0)))
    }
    #[inline(always)]
    fn sign(self, a: F64x2) -> Mask2 {
        Mask2(neon!(vcltzq_s64(vreinterpretq_s64_f64(a.0))))
    }
    #[inline(always)]
    fn select(self, m: Mask2, a: F64x2, b: F64x2) -> F64x2 {
        F64x2(neon!(vbslq_f64(m.0, a.0, b.0)))
    }
    #[inline(always)]
    fn mask(self, m: Mask2, a: F64x2) -> F64x2 {
        F64x2(neon!(vreinterpretq_f64_u64(vandq_u64(m.0, vreinterpretq_u64_f64(a.0)))))
    }
    #[inline(always)]
    fn bits(self, m: Mask2) -> u64 {
        neon!((vgetq_lane_u64::<0>(m.0) & 1) | ((vgetq_lane_u64::<1>(m.0) & 1) << 1))
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> uint8x16_t {
        neon!(vdupq_n_u8(v))
    }
    #[inline(always)]
    fn u8_add(self, a: uint8x16_t, b: uint8x16_t) -> uint8x16_t {
        neon!(vaddq_u8(a, b))
    }
    #[inline(always)]
    fn store_bytes(self, v: uint8x16_t, out: &mut [u8]) {
        let mut bytes = [0u8; 16];
        // SAFETY: NEON is enabled at compile time, and `bytes` holds 16 bytes.
        unsafe { vst1q_u8(bytes.as_mut_ptr(), v) };
        for (o, b) in out.iter_mut().zip(bytes) {
            *o = b;
        }
    }
    #[inline(always)]
    fn load_bytes(self, bytes: &[u8; 16]) -> uint8x16_t {
        // SAFETY: NEON is enabled at compile time, and `bytes` holds 16 bytes.
        unsafe { vld1q_u8(bytes.as_ptr()) }
    }
    #[inline(always)]
    fn low_bytes(self, v: &[F64x2; 8]) -> uint8x16_t {
        let mut bytes = [0u8; 16];
        for (chunk, out) in v.iter().zip(bytes.chunks_exact_mut(2)) {
            let bits = neon!(vreinterpretq_u64_f64(chunk.0));
            #[allow(clippy::cast_possible_truncation)]
            let pair = neon!([vgetq_lane_u64::<0>(bits) as u8, vgetq_lane_u64::<1>(bits) as u8]);
            out.copy_from_slice(&pair);
        }
        // SAFETY: NEON is enabled (module docs), and `bytes` holds 16 bytes.
        unsafe { vld1q_u8(bytes.as_ptr()) }
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> [uint8x16x4_t; 4] {
        let row = |i: usize| {
            let mut r = [0u8; 16];
            if let Some(src) = table.get(16 * i..16 * i + 16) {
                r.copy_from_slice(src);
            }
            // SAFETY: NEON is enabled (module docs), and `r` holds 16 bytes.
            unsafe { vld1q_u8(r.as_ptr()) }
        };
        core::array::from_fn(|q| uint8x16x4_t(row(4 * q), row(4 * q + 1), row(4 * q + 2), row(4 * q + 3)))
    }
    #[inline(always)]
    fn lookup(self, table: &[uint8x16x4_t; 4], i: uint8x16_t) -> uint8x16_t {
        let sixty_four = neon!(vdupq_n_u8(64));
        let mut index = i;
        let mut out = neon!(vqtbl4q_u8(table[0], index));
        for quarter in &table[1..] {
            index = neon!(vsubq_u8(index, sixty_four));
            out = neon!(vqtbx4q_u8(out, *quarter, index));
        }
        out
    }
    #[inline(always)]
    fn lookup16(self, table: &[u8; 16], i: uint8x16_t) -> uint8x16_t {
        // SAFETY: NEON is enabled at compile time, and `table` holds 16 bytes.
        let t = unsafe { vld1q_u8(table.as_ptr()) };
        neon!(vqtbl1q_u8(t, i))
    }
    #[inline(always)]
    fn grad(self, component: &'static Component) -> uint8x16x2_t {
        let mut bytes = [[0u8; 16]; 2];
        for (half, src) in bytes.iter_mut().zip(component.eighths.chunks_exact(16)) {
            for (b, e) in half.iter_mut().zip(src) {
                #[allow(clippy::cast_sign_loss)]
                let v = *e as u8;
                *b = v;
            }
        }
        // SAFETY: NEON is enabled (module docs), and each half holds 16 bytes.
        unsafe { uint8x16x2_t(vld1q_u8(bytes[0].as_ptr()), vld1q_u8(bytes[1].as_ptr())) }
    }
    #[inline(always)]
    fn grad_lookup(self, table: &uint8x16x2_t, h: uint8x16_t) -> Bytes16 {
        let g = neon!(vqtbl2q_u8(*table, vandq_u8(h, vdupq_n_u8(31))));
        let mut bytes = [0u8; 16];
        // SAFETY: NEON is enabled (module docs), and `bytes` holds 16 bytes.
        unsafe { vst1q_u8(bytes.as_mut_ptr(), g) };
        let mut out = Bytes16::default();
        for (o, pair) in out.0.iter_mut().zip(bytes.chunks_exact(2)) {
            #[allow(clippy::cast_possible_wrap)]
            let p = [pair[0] as i8, pair[1] as i8];
            *o = p;
        }
        out
    }
    #[inline(always)]
    fn grad_chunk(self, _table: &uint8x16x2_t, g: &Bytes16, k: usize, _integers: bool) -> F64x2 {
        let [a, b] = g.0.get(k).copied().unwrap_or([0, 0]);
        self.load(&[f64::from(a), f64::from(b)]) * self.splat(0.125)
    }
    /// Runs `job` (the instructions are enabled at compile time, so any function can).
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        run_neon(self, job)
    }
}
