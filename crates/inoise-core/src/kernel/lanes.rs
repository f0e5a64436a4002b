//! The lane abstraction every kernel is written over: [`Simd`], its one-lane implementation
//! [`Scalar`] (what every method of `Perlin` runs), and the per-lane choice [`pick!`]. A leaf
//! module: it depends on nothing else in the crate but the gradient tables' layout.

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};

use crate::grad::Component;

/// A lane type: the operations the kernels are made of.
///
/// Implementations must give IEEE double results lane by lane for the arithmetic (`+`, `−`,
/// `×`, `÷` correctly rounded, no contraction into fused multiply-adds) and the exact
/// semantics documented on each method; that is what makes every backend's bits the scalar
/// ones. A value of a backend's types should exist only where its instructions run (a
/// token type proves it), so the methods can be safe.
pub trait Simd: Copy + 'static {
    /// [`Self::LANES`] lanes of `f64` (of `f32` for the `f32` evaluation's backends, which
    /// run the point kernels only).
    type F: Copy
        + Add<Output = Self::F>
        + Sub<Output = Self::F>
        + Mul<Output = Self::F>
        + Div<Output = Self::F>;
    /// One boolean per lane of [`Self::F`].
    type M: Copy + BitAnd<Output = Self::M> + BitOr<Output = Self::M> + Not<Output = Self::M>;
    /// One byte per element of a block: lattice residues and hash values.
    type U8: Copy;
    /// [`Self::CHUNKS`] values of [`Self::F`]: one coordinate of every element of a block.
    type Block: Copy + AsRef<[Self::F]> + AsMut<[Self::F]>;
    /// The 256-entry permutation, prepared for [`Self::lookup`].
    type Perm<'a>: Copy
    where
        Self: 'a;
    /// One component of a dimension's gradients, prepared for [`Self::grad_lookup`].
    type Grad<'a>: Copy
    where
        Self: 'a;
    /// One gradient component for every element of a block, as [`Self::grad_lookup`] leaves
    /// it for [`Self::grad_chunk`] to read.
    type GradBytes: Copy + Default;

    /// Lanes of [`Self::F`].
    const LANES: usize;
    /// `1.5 · 2^m` for the lanes' `m`-bit mantissa: adding it to `|x| < ` [`Self::ROUNDABLE`]
    /// rounds `x` to an integer held in the sum's low mantissa bits (docs/MATH.md §6). The
    /// default is `f64`'s.
    const ROUNDER: f64 = crate::lattice::ROUNDER;
    /// Below this magnitude the rounding split is exact: `2^(m − 1)`, `f64`'s by default.
    const ROUNDABLE: f64 = crate::lattice::ROUNDABLE;
    /// Whether a point's fade weights come from the nearer side of the cell, `f(t)` and
    /// `1 − f(t)` for `t < ½` and `1 − f(1 − t)` and `f(1 − t)` above (the same polynomial
    /// values, the fades being symmetric), rather than `f(t)` and `1 − f(t)` throughout: in
    /// `f32` the quintic's Horner form cancels near `t = 1` (`t(6t − 15) + 10`), about 16 ulps
    /// of 1 in both weights; from the nearer side the small weight is accurate relative to
    /// itself and the large one to about an ulp. `f64` keeps the one-sided form (and its bits).
    const FADE_BOTH_SIDES: bool = false;
    /// [`Self::F`] values per [`Self::Block`]; a block holds `LANES × CHUNKS` elements.
    const CHUNKS: usize;

    /// Every lane `v`.
    fn splat(self, v: f64) -> Self::F;
    /// Lanes from `x[..LANES]`; lanes past the end of `x` are NaN.
    fn load(self, x: &[f64]) -> Self::F;
    /// Writes the lanes to `out[..LANES]` (as many as fit).
    fn store(self, v: Self::F, out: &mut [f64]);
    /// Every chunk `v`.
    fn block(self, v: Self::F) -> Self::Block;
    /// `|a|`.
    fn abs(self, a: Self::F) -> Self::F;
    /// `a < b` (false where either is NaN).
    fn lt(self, a: Self::F, b: Self::F) -> Self::M;
    /// `a ≤ b` (false where either is NaN).
    fn le(self, a: Self::F, b: Self::F) -> Self::M;
    /// `a == b` (false where either is NaN; `−0 == +0`).
    fn eq(self, a: Self::F, b: Self::F) -> Self::M;
    /// Lanes whose sign bit is set (`−0.0` included).
    fn sign(self, a: Self::F) -> Self::M;
    /// `m ? a : b`, lane by lane.
    fn select(self, m: Self::M, a: Self::F, b: Self::F) -> Self::F;
    /// `m ? a : +0.0`, lane by lane, without a branch: for conditions no predictor can guess.
    fn mask(self, m: Self::M, a: Self::F) -> Self::F;
    /// Bit `i` set where lane `i` of `m` is.
    fn bits(self, m: Self::M) -> u64;

    /// Every byte `v`.
    fn u8_splat(self, v: u8) -> Self::U8;
    /// `a + b` mod 256, byte by byte.
    fn u8_add(self, a: Self::U8, b: Self::U8) -> Self::U8;
    /// Byte `i` of the result is the low byte of the bits of element `i` of `v`: the
    /// residue mod 256 of a lattice cell `c` when `v` holds `c +` [`Self::ROUNDER`] with
    /// `|c| <` [`Self::ROUNDABLE`].
    fn low_bytes(self, v: &Self::Block) -> Self::U8;
    /// Writes byte `i` of `v` to `out[i]`, as many as fit (for tests, and for the grid
    /// kernel's look at a block's cells once per block of columns).
    fn store_bytes(self, v: Self::U8, out: &mut [u8]);
    /// Byte `i` is `bytes[i]` for `i` below 16 (as many as the register holds), the others 0:
    /// the hashes of a few elements, computed on the scalar core.
    fn load_bytes(self, bytes: &[u8; 16]) -> Self::U8;
    /// The permutation prepared for lookups.
    fn perm(self, table: &[u8; 256]) -> Self::Perm<'_>;
    /// `table[i]` for every byte `i`.
    fn lookup(self, table: &Self::Perm<'_>, i: Self::U8) -> Self::U8;
    /// `table[i]` for every byte `i` below 16 (from 16 up, some byte): a table small enough for
    /// one register, such as the hashes of a grid row's few cells.
    fn lookup16(self, table: &[u8; 16], i: Self::U8) -> Self::U8;
    /// A gradient component prepared for lookups.
    fn grad(self, component: &'static Component) -> Self::Grad<'static>;
    /// Component `e` of the `d`-dimensional gradients prepared for lookups: [`Self::grad`] of
    /// it (`d` in `1..=4`, `e < d`; the kernels pass constants).
    #[inline(always)]
    fn grad_at(self, d: usize, e: usize) -> Self::Grad<'static> {
        let c = &crate::grad::COMPONENTS;
        self.grad(c.get(d.wrapping_sub(1)).and_then(|t| t.get(e)).unwrap_or(&c[0][0]))
    }
    /// The gradient component of every hash byte `h` (taken mod 32).
    fn grad_lookup(self, table: &Self::Grad<'_>, h: Self::U8) -> Self::GradBytes;
    /// Chunk `k` of a [`Self::grad_lookup`] result as lanes (the table's values exactly).
    /// `integers` is [`Component::integers`] of the component `table` was prepared from: the
    /// kernels pass it as a compile-time constant (it follows from the dimension), so a backend
    /// whose tables hold integers as they are can branch on it for free.
    fn grad_chunk(self, table: &Self::Grad<'_>, g: &Self::GradBytes, k: usize, integers: bool) -> Self::F;

    /// A one-element block split at the lattice, for every input (the one-lane backends'
    /// split; lanes take the rounding split of docs/MATH.md §6 and leave huge and
    /// non-finite elements to the scalar core): `(cell, t, cell mod 256)`. The default goes
    /// through [`f64`] and its far path.
    #[inline(always)]
    fn split_one(self, x: Self::F) -> (Self::F, Self::F, u8) {
        let mut v = [0.0];
        self.store(x, &mut v);
        let one = crate::lattice::split(v[0]);
        (self.load(&[one.cell]), self.load(&[one.t]), one.residue)
    }

    /// Whether every lane of `m` is set.
    #[inline(always)]
    fn all(self, m: Self::M) -> bool {
        self.bits(m) == lanes_mask(Self::LANES)
    }

    /// Runs `job` with this backend's instructions enabled. The default runs it in place (the
    /// right thing for [`Scalar`] and for backends enabled at compile time); a backend detected
    /// at run time runs it in a `#[target_feature]` function of its own, not inlined into the
    /// caller. The kernels run their larger stages through this, so each stage is compiled
    /// once per backend rather than once in every kernel that uses it.
    #[inline(always)]
    fn run<J: Job<Self>>(self, job: J) -> J::Output {
        job.run(self)
    }
}

/// Work for one backend, generic over the lane type so one source serves them all: a kernel
/// over a block, or one of its stages ([`Simd::run`]).
pub trait Job<S> {
    /// What the job returns.
    type Output;
    /// Runs on `s`, with `s`'s instructions enabled.
    fn run(self, s: S) -> Self::Output;
}

/// The low `n` bits set.
#[inline(always)]
pub(crate) const fn lanes_mask(n: usize) -> u64 {
    if n >= 64 { u64::MAX } else { (1 << n) - 1 }
}

/// The byte operations of a one-lane backend ([`Scalar`], [`Scalar32`]): one byte per block,
/// the permutation indexed directly.
macro_rules! one_lane_bytes {
    () => {
        #[inline(always)]
        fn u8_splat(self, v: u8) -> u8 {
            v
        }
        #[inline(always)]
        fn u8_add(self, a: u8, b: u8) -> u8 {
            a.wrapping_add(b)
        }
        #[inline(always)]
        fn store_bytes(self, v: u8, out: &mut [u8]) {
            if let Some(o) = out.first_mut() {
                *o = v;
            }
        }
        #[inline(always)]
        fn load_bytes(self, bytes: &[u8; 16]) -> u8 {
            bytes[0]
        }
        #[inline(always)]
        fn perm(self, table: &[u8; 256]) -> &[u8; 256] {
            table
        }
        #[inline(always)]
        fn lookup(self, table: &&[u8; 256], i: u8) -> u8 {
            table[usize::from(i)]
        }
        #[inline(always)]
        fn lookup16(self, table: &[u8; 16], i: u8) -> u8 {
            table[usize::from(i & 15)]
        }
    };
}

/// The one-lane backend: plain `f64` arithmetic and the permutation indexed directly. Its
/// blocks are split with the far path too (`lattice::split_block`), so every input is
/// handled here.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Scalar;

impl Simd for Scalar {
    type F = f64;
    /// All ones or all zeros: [`Simd::mask`] is bitwise, [`Simd::select`] a plain `if`
    /// (a branch or a conditional move, whichever the compiler finds cheaper).
    type M = u64;
    type U8 = u8;
    type Block = [f64; 1];
    type Perm<'a> = &'a [u8; 256];
    type Grad<'a> = &'a [f64; 32];
    /// The hash itself: the component is read from the table directly.
    type GradBytes = u8;
    const LANES: usize = 1;
    const CHUNKS: usize = 1;

    #[inline(always)]
    fn splat(self, v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn load(self, x: &[f64]) -> f64 {
        x.first().copied().unwrap_or(f64::NAN)
    }
    #[inline(always)]
    fn store(self, v: f64, out: &mut [f64]) {
        if let Some(o) = out.first_mut() {
            *o = v;
        }
    }
    #[inline(always)]
    fn block(self, v: f64) -> [f64; 1] {
        [v]
    }
    #[inline(always)]
    fn abs(self, a: f64) -> f64 {
        a.abs()
    }
    #[inline(always)]
    fn lt(self, a: f64, b: f64) -> u64 {
        u64::from(a < b).wrapping_neg()
    }
    #[inline(always)]
    fn le(self, a: f64, b: f64) -> u64 {
        u64::from(a <= b).wrapping_neg()
    }
    #[inline(always)]
    fn eq(self, a: f64, b: f64) -> u64 {
        u64::from(a == b).wrapping_neg()
    }
    #[inline(always)]
    #[allow(clippy::cast_possible_wrap, clippy::cast_sign_loss)]
    fn sign(self, a: f64) -> u64 {
        ((a.to_bits() as i64) >> 63) as u64
    }
    #[inline(always)]
    fn select(self, m: u64, a: f64, b: f64) -> f64 {
        if m == 0 { b } else { a }
    }
    #[inline(always)]
    fn mask(self, m: u64, a: f64) -> f64 {
        f64::from_bits(a.to_bits() & m)
    }
    #[inline(always)]
    fn bits(self, m: u64) -> u64 {
        m & 1
    }
    one_lane_bytes!();
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn low_bytes(self, v: &[f64; 1]) -> u8 {
        v[0].to_bits() as u8
    }
    #[inline(always)]
    fn grad(self, component: &'static Component) -> &'static [f64; 32] {
        &component.values
    }
    #[inline(always)]
    fn grad_lookup(self, _table: &&[f64; 32], h: u8) -> u8 {
        h
    }
    #[inline(always)]
    fn grad_chunk(self, table: &&[f64; 32], g: &u8, _k: usize, _integers: bool) -> f64 {
        table[usize::from(g & 31)]
    }
}

/// The one-lane backend of the `f32` evaluation ([`crate::Single`]): plain `f32` arithmetic,
/// the same point and small-box kernels as [`Scalar`] in single precision (and the grid
/// kernel's split of a row shared by every lane of an `f32` backend). Constants and inputs arrive as `f64`
/// and are rounded to `f32` once (the kernels' constants are exact in `f32`); gradient
/// components from their own `f32` tables, so no `f64` operation runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Scalar32;

/// `1.5 · 2^23`, [`Simd::ROUNDER`] for `f32`.
const ROUNDER32: f32 = 12_582_912.0;
/// `2^22`, [`Simd::ROUNDABLE`] for `f32`.
const ROUNDABLE32: f32 = 4_194_304.0;

impl Simd for Scalar32 {
    type F = f32;
    /// All ones or all zeros.
    type M = u32;
    type U8 = u8;
    type Block = [f32; 1];
    type Perm<'a> = &'a [u8; 256];
    type Grad<'a> = &'a [f32; 32];
    type GradBytes = u8;
    const LANES: usize = 1;
    const CHUNKS: usize = 1;
    const ROUNDER: f64 = 12_582_912.0;
    const ROUNDABLE: f64 = 4_194_304.0;
    const FADE_BOTH_SIDES: bool = true;

    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn splat(self, v: f64) -> f32 {
        v as f32
    }
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn load(self, x: &[f64]) -> f32 {
        x.first().map_or(f32::NAN, |&v| v as f32)
    }
    #[inline(always)]
    fn store(self, v: f32, out: &mut [f64]) {
        if let Some(o) = out.first_mut() {
            *o = f64::from(v);
        }
    }
    #[inline(always)]
    fn block(self, v: f32) -> [f32; 1] {
        [v]
    }
    #[inline(always)]
    fn abs(self, a: f32) -> f32 {
        a.abs()
    }
    #[inline(always)]
    fn lt(self, a: f32, b: f32) -> u32 {
        u32::from(a < b).wrapping_neg()
    }
    #[inline(always)]
    fn le(self, a: f32, b: f32) -> u32 {
        u32::from(a <= b).wrapping_neg()
    }
    #[inline(always)]
    fn eq(self, a: f32, b: f32) -> u32 {
        u32::from(a == b).wrapping_neg()
    }
    #[inline(always)]
    #[allow(clippy::cast_possible_wrap, clippy::cast_sign_loss)]
    fn sign(self, a: f32) -> u32 {
        ((a.to_bits() as i32) >> 31) as u32
    }
    /// Bitwise, without a branch: the kernels' selects here (the fade's nearer side) are coin
    /// flips for random input.
    #[inline(always)]
    fn select(self, m: u32, a: f32, b: f32) -> f32 {
        f32::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
    }
    #[inline(always)]
    fn mask(self, m: u32, a: f32) -> f32 {
        f32::from_bits(a.to_bits() & m)
    }
    #[inline(always)]
    fn bits(self, m: u32) -> u64 {
        u64::from(m & 1)
    }
    one_lane_bytes!();
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn low_bytes(self, v: &[f32; 1]) -> u8 {
        v[0].to_bits() as u8
    }
    /// The `f32` table of the same dimension and axis as `component` (the kernels ask by
    /// position, [`Simd::grad_at`]; this finds the position); the first table for a
    /// component not among the crate's.
    #[inline]
    fn grad(self, component: &'static Component) -> &'static [f32; 32] {
        let t = &crate::grad::SINGLES;
        for (d, dim) in crate::grad::COMPONENTS.iter().enumerate() {
            for (e, c) in dim.iter().enumerate() {
                if c == component {
                    return t.get(d).and_then(|t| t.get(e)).unwrap_or(&t[0][0]);
                }
            }
        }
        &t[0][0]
    }
    /// Straight to the `f32` table: the kernels' `d` and `e` are constants.
    #[inline(always)]
    fn grad_at(self, d: usize, e: usize) -> &'static [f32; 32] {
        let t = &crate::grad::SINGLES;
        t.get(d.wrapping_sub(1)).and_then(|t| t.get(e)).unwrap_or(&t[0][0])
    }
    #[inline(always)]
    fn grad_lookup(self, _table: &&[f32; 32], h: u8) -> u8 {
        h
    }
    #[inline(always)]
    fn grad_chunk(self, table: &&[f32; 32], g: &u8, _k: usize, _integers: bool) -> f32 {
        table[usize::from(g & 31)]
    }

    /// The lanes' rounding split (docs/MATH.md §6) in `f32` below `2^22`, so the one-lane
    /// split is the lanes' own there; beyond, every `f32` is a multiple of ½, so `floor` and
    /// `x − floor(x)` are exact, and the residue comes from an exact `fmod`.
    #[inline(always)]
    fn split_one(self, x: f32) -> (f32, f32, u8) {
        if x.abs() < ROUNDABLE32 {
            let (cell, t) = crate::lattice::split_near(self, x);
            #[allow(clippy::cast_possible_truncation)]
            let residue = (cell + ROUNDER32).to_bits() as u8;
            return (cell, t, residue);
        }
        if !x.is_finite() {
            return (x, f32::NAN, 0);
        }
        let cell = libm::floorf(x);
        let r = libm::fmodf(cell, 256.0);
        let r = if r < 0.0 { r + 256.0 } else { r };
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let residue = r as u8;
        (cell, x - cell, residue)
    }
}

/// `m ? a : b` lane by lane, evaluating only the side some lane needs: for [`Scalar`] a
/// branch, for wider backends both sides and a select where the lanes disagree. `a` and `b`
/// are expressions of arrays `[S::F; K]`, each written out once; a macro, not a function of
/// closures, because a closure's body is compiled outside the backend's `#[target_feature]`
/// function.
macro_rules! pick {
    ($s:ident, $m:expr, $a:expr, $b:expr) => {{
        let m = $m;
        let bits = $s.bits(m);
        let b = if bits != $crate::kernel::lanes::lanes_mask(S::LANES) { Some($b) } else { None };
        match b {
            Some(b) if bits == 0 => b,
            b => {
                let mut a = $a;
                if let Some(b) = b {
                    for (ai, bi) in a.iter_mut().zip(b) {
                        *ai = $s.select(m, *ai, bi);
                    }
                }
                a
            }
        }
    }};
}
pub(crate) use pick;
