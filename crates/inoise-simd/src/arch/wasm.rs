//! WebAssembly `simd128` (where the build enables it, `-C target-feature=+simd128`): `f64`
//! lanes in 128-bit registers, blocks of 16 elements whose hash bytes fill one register.
//!
//! `i8x16.swizzle` looks up 16 bytes (an index of 16 or more gives 0), so a 256-entry
//! permutation lookup is 16 swizzles at `index − 16k`, exactly one of which is in range, ORed
//! together; a 32-entry gradient table is two.
//!
//! This module is compiled only with `simd128` enabled at compile time (wasm has no run-time
//! detection), so its intrinsics are safe to call; only loads and stores through pointers
//! need `unsafe`.

#![allow(unsafe_code)]

use core::arch::wasm32::{
    f64x2, f64x2_abs, f64x2_add, f64x2_div, f64x2_eq, f64x2_le, f64x2_lt, f64x2_mul, f64x2_splat, f64x2_sub,
    i8x16_swizzle, i64x2_bitmask, i64x2_shr, u8x16_add, u8x16_splat, u8x16_sub, u64x2_extract_lane, v128,
    v128_and, v128_bitselect, v128_load, v128_not, v128_or, v128_store,
};
use core::ops::Not;

use inoise_core::kernel::{Component, Job, Simd};

/// The `simd128` backend (always available where this module is compiled).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Simd128 {
    _private: (),
}

impl Simd128 {
    /// The token.
    #[inline]
    pub(crate) fn new() -> Option<Self> {
        Some(Self { _private: () })
    }
}

/// A job in a function of its own, as on the x86 backends (`run_avx2`): each kernel compiled
/// once, not inlined into the driver.
#[inline(never)]
fn run_simd128<J: Job<Simd128>>(s: Simd128, job: J) -> J::Output {
    job.run(s)
}

/// Two `f64` lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x2(v128);

/// Two lane conditions, all bits of a lane set or clear.
#[derive(Clone, Copy)]
pub(crate) struct Mask2(v128);

/// Calls `simd128` functions (safe: the instructions are enabled at compile time).
macro_rules! plain {
    ($e:expr) => {
        $e
    };
}

binary_ops!(F64x2, plain: (Add, add, f64x2_add), (Sub, sub, f64x2_sub), (Mul, mul, f64x2_mul), (Div, div, f64x2_div));
binary_ops!(Mask2, plain: (BitAnd, bitand, v128_and), (BitOr, bitor, v128_or));

impl Not for Mask2 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(v128_not(self.0))
    }
}

/// One gradient component per element of a block.
#[derive(Clone, Copy, Default)]
pub(crate) struct Bytes16([[i8; 2]; 8]);

impl Simd for Simd128 {
    type F = F64x2;
    type M = Mask2;
    type U8 = v128;
    type Block = [F64x2; 8];
    /// The permutation's 16 rows of 16.
    type Perm<'a> = [v128; 16];
    /// The table as bytes `8·g` (exact: components are multiples of 1/8 in `[−1, 1]`), entries
    /// 0–15 and 16–31.
    type Grad<'a> = [v128; 2];
    type GradBytes = Bytes16;
    const LANES: usize = 2;
    const CHUNKS: usize = 8;

    #[inline(always)]
    fn splat(self, v: f64) -> F64x2 {
        F64x2(f64x2_splat(v))
    }
    #[inline(always)]
    fn load(self, x: &[f64]) -> F64x2 {
        let mut lanes = [f64::NAN; 2];
        for (l, v) in lanes.iter_mut().zip(x) {
            *l = *v;
        }
        F64x2(f64x2(lanes[0], lanes[1]))
    }
    #[inline(always)]
    fn store(self, v: F64x2, out: &mut [f64]) {
        if let Some(full) = out.first_chunk_mut::<2>() {
            // SAFETY: `simd128` is enabled (module docs), and `full` holds 2 `f64`.
            unsafe { v128_store(full.as_mut_ptr().cast(), v.0) };
            return;
        }
        let mut lanes = [0.0; 2];
        // SAFETY: `simd128` is enabled (module docs), and `lanes` holds 16 bytes.
        unsafe { v128_store(lanes.as_mut_ptr().cast(), v.0) };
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
        F64x2(f64x2_abs(a.0))
    }
    #[inline(always)]
    fn lt(self, a: F64x2, b: F64x2) -> Mask2 {
        Mask2(f64x2_lt(a.0, b.0))
    }
    #[inline(always)]
    fn le(self, a: F64x2, b: F64x2) -> Mask2 {
        Mask2(f64x2_le(a.0, b.0))
    }
    #[inline(always)]
    fn eq(self, a: F64x2, b: F64x2) -> Mask2 {
        Mask2(f64x2_eq(a.0, b.0))
    }
    #[inline(always)]
    fn sign(self, a: F64x2) -> Mask2 {
        Mask2(i64x2_shr(a.0, 63))
    }
    #[inline(always)]
    fn select(self, m: Mask2, a: F64x2, b: F64x2) -> F64x2 {
        F64x2(v128_bitselect(a.0, b.0, m.0))
    }
    #[inline(always)]
    fn mask(self, m: Mask2, a: F64x2) -> F64x2 {
        F64x2(v128_and(m.0, a.0))
    }
    #[inline(always)]
    fn bits(self, m: Mask2) -> u64 {
        u64::from(i64x2_bitmask(m.0))
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> v128 {
        u8x16_splat(v)
    }
    #[inline(always)]
    fn u8_add(self, a: v128, b: v128) -> v128 {
        u8x16_add(a, b)
    }
    #[inline(always)]
    fn store_bytes(self, v: v128, out: &mut [u8]) {
        let mut bytes = [0u8; 16];
        // SAFETY: `bytes` holds 16 bytes, all written by the store.
        unsafe { v128_store(bytes.as_mut_ptr().cast(), v) };
        for (o, b) in out.iter_mut().zip(bytes) {
            *o = b;
        }
    }
    #[inline(always)]
    fn load_bytes(self, bytes: &[u8; 16]) -> v128 {
        // SAFETY: `simd128` is enabled (module docs), and `bytes` holds 16 bytes.
        unsafe { v128_load(bytes.as_ptr().cast()) }
    }
    #[inline(always)]
    fn low_bytes(self, v: &[F64x2; 8]) -> v128 {
        let mut bytes = [0u8; 16];
        for (chunk, out) in v.iter().zip(bytes.chunks_exact_mut(2)) {
            #[allow(clippy::cast_possible_truncation)]
            let pair = [u64x2_extract_lane::<0>(chunk.0) as u8, u64x2_extract_lane::<1>(chunk.0) as u8];
            out.copy_from_slice(&pair);
        }
        // SAFETY: `simd128` is enabled (module docs), and `bytes` holds 16 bytes.
        unsafe { v128_load(bytes.as_ptr().cast()) }
    }
    #[inline(always)]
    fn perm(self, table: &[u8; 256]) -> [v128; 16] {
        let mut out = [self.u8_splat(0); 16];
        for (o, row) in out.iter_mut().zip(table.chunks_exact(16)) {
            // SAFETY: `simd128` is enabled (module docs), and `row` holds 16 bytes.
            *o = unsafe { v128_load(row.as_ptr().cast()) };
        }
        out
    }
    #[inline(always)]
    fn lookup(self, table: &[v128; 16], i: v128) -> v128 {
        let sixteen = self.u8_splat(16);
        let mut index = i;
        let mut out = i8x16_swizzle(table[0], index);
        for row in &table[1..] {
            index = u8x16_sub(index, sixteen);
            out = v128_or(out, i8x16_swizzle(*row, index));
        }
        out
    }
    #[inline(always)]
    fn lookup16(self, table: &[u8; 16], i: v128) -> v128 {
        // SAFETY: `simd128` is enabled (module docs), and `table` holds 16 bytes.
        let t = unsafe { v128_load(table.as_ptr().cast()) };
        i8x16_swizzle(t, i)
    }
    #[inline(always)]
    fn grad(self, component: &'static Component) -> [v128; 2] {
        let mut bytes = [[0u8; 16]; 2];
        for (half, src) in bytes.iter_mut().zip(component.eighths.chunks_exact(16)) {
            for (b, e) in half.iter_mut().zip(src) {
                #[allow(clippy::cast_sign_loss)]
                let v = *e as u8;
                *b = v;
            }
        }
        // SAFETY: `simd128` is enabled (module docs), and each half holds 16 bytes.
        unsafe { [v128_load(bytes[0].as_ptr().cast()), v128_load(bytes[1].as_ptr().cast())] }
    }
    #[inline(always)]
    fn grad_lookup(self, table: &[v128; 2], h: v128) -> Bytes16 {
        let index = v128_and(h, u8x16_splat(31));
        let g = v128_or(
            i8x16_swizzle(table[0], index),
            i8x16_swizzle(table[1], u8x16_sub(index, u8x16_splat(16))),
        );
        let mut bytes = [0u8; 16];
        // SAFETY: `simd128` is enabled (module docs), and `bytes` holds 16 bytes.
        unsafe { v128_store(bytes.as_mut_ptr().cast(), g) };
        let mut out = Bytes16::default();
        for (o, pair) in out.0.iter_mut().zip(bytes.chunks_exact(2)) {
            #[allow(clippy::cast_possible_wrap)]
            let p = [pair[0] as i8, pair[1] as i8];
            *o = p;
        }
        out
    }
    #[inline(always)]
    fn grad_chunk(self, _table: &[v128; 2], g: &Bytes16, k: usize, _integers: bool) -> F64x2 {
        let [a, b] = g.0[k & 7];
        F64x2(f64x2(f64::from(a), f64::from(b))) * self.splat(0.125)
    }
    /// Runs `job` (the instructions are enabled at compile time, so any function can).
    #[inline]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        run_simd128(self, job)
    }
}
