//! The noise kernels, written once over a lane type: [`Scalar`] (one `f64`, what every method
//! of [`Perlin`] runs) and the SIMD backends of `inoise-simd` (AVX2, AVX-512, NEON), which
//! implement [`Simd`] for their registers and run the same functions on them. Because every
//! backend performs the same IEEE operations in the same order (no fused multiply-add, no
//! reassociation), a backend's result for a lane is the scalar result, bit for bit.
//!
//! You need this module only to write a backend. A kernel call evaluates one *block* of
//! [`Simd::LANES`]` × `[`Simd::CHUNKS`] points or boxes: coordinates come in as one
//! [`Simd::Block`] per axis, results go out as one block plus a bit mask of the lanes computed
//! exactly; the other lanes (coordinates of magnitude `2^51` or more, NaN, ±∞, boxes crossing
//! two or more lattice lines on an axis) are for the caller to evaluate with the scalar core.
//! The scalar backend handles every input itself, so its mask is always set.
//!
//! ```
//! use inoise_core::kernel::{self, Scalar, Tables};
//! use inoise_core::Perlin;
//! let n = Perlin::improved();
//! let tables = Tables::<Scalar, 3>::new(Scalar, &n);
//! let (v, ok) = kernel::noise(Scalar, &tables, &[[0.5], [0.5], [0.5]], 1);
//! assert_eq!((v, ok), ([-0.25], 1));
//! ```
//!
//! See `docs/ARCHITECTURE.md` of the repository for how the pieces fit.

pub(crate) mod boxes;
mod point;

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};

use crate::fade::Fade;
pub use crate::grad::Component;
use crate::grad::COMPONENTS;
use crate::lattice;
use crate::perlin::Perlin;

pub use boxes::{box_mean, box_mean_deriv};
pub use point::{noise, noise_deriv};

/// A lane type: the operations the kernels are made of.
///
/// Implementations must give IEEE double results lane by lane for the arithmetic (`+`, `−`,
/// `×`, `÷` correctly rounded, no contraction into fused multiply-adds) and the exact
/// semantics documented on each method; that is what makes every backend's bits the scalar
/// ones. A value of a backend's types should exist only where its instructions run (a
/// token type proves it), so the methods can be safe.
pub trait Simd: Copy + 'static {
    /// [`Self::LANES`] `f64` lanes.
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
    /// residue mod 256 of a lattice cell `c` when `v` holds `c + 1.5·2^52` with `|c| < 2^51`.
    fn low_bytes(self, v: &Self::Block) -> Self::U8;
    /// The permutation prepared for lookups.
    fn perm(self, table: &[u8; 256]) -> Self::Perm<'_>;
    /// `table[i]` for every byte `i`.
    fn lookup(self, table: &Self::Perm<'_>, i: Self::U8) -> Self::U8;
    /// A gradient component prepared for lookups.
    fn grad(self, component: &'static Component) -> Self::Grad<'static>;
    /// The gradient component of every hash byte `h` (taken mod 32).
    fn grad_lookup(self, table: &Self::Grad<'_>, h: Self::U8) -> Self::GradBytes;
    /// Chunk `k` of a [`Self::grad_lookup`] result as `f64` lanes (the table's values exactly).
    fn grad_chunk(self, table: &Self::Grad<'_>, g: &Self::GradBytes, k: usize) -> Self::F;

    /// Splits each coordinate of the first `chunks` chunks of a block at the lattice,
    /// `x = cell + t`. The default is exact for `|x| < 2^51` and marks the other lanes as not
    /// `ok`; [`Scalar`] handles every input.
    #[inline(always)]
    fn split(self, x: &Self::Block, chunks: usize) -> Split<Self> {
        split_lanes(self, x, chunks)
    }

    /// Whether every lane of `m` is set.
    #[inline(always)]
    fn all(self, m: Self::M) -> bool {
        self.bits(m) == lanes_mask(Self::LANES)
    }
}

/// The low `n` bits set.
#[inline(always)]
pub(crate) const fn lanes_mask(n: usize) -> u64 {
    if n >= 64 {
        u64::MAX
    } else {
        (1 << n) - 1
    }
}

/// One axis of a block split at the lattice: `x = cell + t`, `t` in `[0, 1)`.
#[derive(Clone, Copy)]
pub struct Split<S: Simd> {
    /// `floor(x)` (an integer-valued float).
    pub cell: S::Block,
    /// `x − cell`.
    pub t: S::Block,
    /// `cell mod 256`, per element.
    pub residue: S::U8,
    /// Bit `i` set where element `i` was split exactly (and so can be computed here).
    pub ok: u64,
}

/// `1.5 · 2^52`: for `|x| < 2^51`, `x + ROUNDER` lies in `[2^52, 2^53)`, where the spacing of
/// doubles is 1, so the addition rounds `x` to the nearest integer and the low mantissa bits
/// hold that integer plus `2^51` (≡ 0 mod 256).
pub(crate) const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// Below `2^51` in magnitude the rounding addition is exact up to its intended rounding.
pub(crate) const ROUNDABLE: f64 = 2_251_799_813_685_248.0;

/// `x = cell + t` for `|x| < 2^51`: `cell` from the rounding addition, branch-free and without
/// a float–integer conversion, one lower where that rounded up.
///
/// The one inexact case: for `x` in `(−2^−54, 0)`, `x + 1` rounds to 1, so the fraction would
/// be 1; `x` is taken as the lattice point 0, a displacement below `2^−54`. `−0.0` is 0.
#[inline(always)]
pub fn split_near<S: Simd>(s: S, x: S::F) -> (S::F, S::F) {
    let (one, zero, rounder) = (s.splat(1.0), s.splat(0.0), s.splat(ROUNDER));
    let nearest = (x + rounder) - rounder;
    // The sign bit, not `x < nearest`: it also catches −0.0 (fixed by the carry below). A
    // coin flip for random input, so a mask, never a branch.
    let below = s.sign(x - nearest);
    let cell = nearest - s.mask(below, one);
    let t = x - cell;
    let carry = s.le(one, t);
    (s.select(carry, cell + one, cell), s.select(carry, zero, t))
}

/// [`Simd::split`] for lanes: [`split_near`] on the first `chunks` chunks, the residues from
/// the cells' bits, and `ok` for the lanes with `|x| < 2^51` (not NaN, not ±∞).
#[inline(always)]
pub fn split_lanes<S: Simd>(s: S, x: &S::Block, chunks: usize) -> Split<S> {
    let (mut cell, mut t, mut biased) = (*x, *x, *x);
    let mut ok = 0;
    let parts = cell.as_mut().iter_mut().zip(t.as_mut()).zip(biased.as_mut());
    for (k, ((c, f), b)) in parts.enumerate().take(chunks) {
        let xk = *b;
        let (ck, tk) = split_near(s, xk);
        ok |= s.bits(s.lt(s.abs(xk), s.splat(ROUNDABLE))) << (k * S::LANES);
        *b = ck + s.splat(ROUNDER);
        *c = ck;
        *f = tk;
    }
    Split { cell, t, residue: s.low_bytes(&biased), ok }
}

/// The scalar core's noise at `p` in dimension `D` (1 to 4): `perlin.noise3(p)` for `D = 3`
/// and so on. Backends use it for the lanes their kernels leave.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// assert_eq!(inoise_core::kernel::scalar_noise(&n, [0.3, 0.7]), n.noise2([0.3, 0.7]));
/// ```
#[must_use]
#[inline]
pub fn scalar_noise<const D: usize>(perlin: &Perlin, p: [f64; D]) -> f64 {
    perlin.point(p)
}

/// The scalar core's mean over the box `[lo, hi]` in dimension `D` (1 to 4), any box:
/// `perlin.inoise3(lo, hi)` for `D = 3` and so on.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let (lo, hi) = ([0.3, 0.7, 2.0], [9.5, 0.8, 2.5]);
/// assert_eq!(inoise_core::kernel::scalar_box_mean(&n, lo, hi), n.inoise3(lo, hi));
/// ```
#[must_use]
#[inline]
pub fn scalar_box_mean<const D: usize>(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    // The reference tables serve 2D and 3D only; `inoise1` and `inoise4` take none, and
    // neither does this in those dimensions (the large-box path ignores them there).
    perlin.box_mean(lo, hi, perlin.reference_accel())
}

/// The scalar core's noise and gradient at `p` in dimension `D` (1 to 4): `noise3_deriv` for
/// `D = 3` and so on.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// assert_eq!(inoise_core::kernel::scalar_noise_deriv(&n, [0.3, 0.7]), n.noise2_deriv([0.3, 0.7]));
/// ```
#[must_use]
#[inline]
pub fn scalar_noise_deriv<const D: usize>(perlin: &Perlin, p: [f64; D]) -> (f64, [f64; D]) {
    perlin.point_deriv(p)
}

/// The scalar core's box mean and gradient over `[lo, hi]` in dimension `D` (1 to 4), any
/// box: `inoise3_deriv` for `D = 3` and so on.
///
/// ```
/// let n = inoise_core::Perlin::improved();
/// let (lo, hi) = ([0.3, 0.7, 2.0], [9.5, 0.8, 2.5]);
/// assert_eq!(inoise_core::kernel::scalar_box_mean_deriv(&n, lo, hi), n.inoise3_deriv(lo, hi));
/// ```
#[must_use]
#[inline]
pub fn scalar_box_mean_deriv<const D: usize>(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; D]) {
    perlin.box_mean_deriv(lo, hi, perlin.reference_accel())
}

/// What a kernel needs from a field: the permutation and gradients prepared for the backend,
/// and the fade.
///
/// The kernels step through lattice residues mod 256, so they compute no element of a field
/// with a period below 256 ([`Perlin::with_period`]): for such a field every kernel's mask is
/// 0, for every backend, and the caller evaluates each element with the scalar core (which
/// handles periods), as it does for the other lanes a kernel leaves.
pub struct Tables<'a, S: Simd + 'a, const D: usize> {
    perm: S::Perm<'a>,
    grad: [S::Grad<'static>; D],
    fade: Fade,
    /// The mask of elements a kernel may report as computed: all, or none for a periodic field.
    exact: u64,
}

impl<'a, S: Simd + 'a, const D: usize> Tables<'a, S, D> {
    /// The tables of `perlin` for dimension `D` (1 to 4).
    #[inline(always)]
    pub fn new(s: S, perlin: &'a Perlin) -> Self {
        const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
        let components = &COMPONENTS[D - 1];
        let mut grad = [s.grad(&components[0]); D];
        for (g, component) in grad.iter_mut().zip(components).skip(1) {
            *g = s.grad(component);
        }
        let exact = if perlin.is_periodic() { 0 } else { u64::MAX };
        Self { perm: s.perm(perlin.permutation()), grad, fade: perlin.fade(), exact }
    }
}

/// The one-lane backend: plain `f64` arithmetic, the permutation indexed directly, and the
/// lattice split with its far path, so every input is handled here.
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
        if m == 0 {
            b
        } else {
            a
        }
    }
    #[inline(always)]
    fn mask(self, m: u64, a: f64) -> f64 {
        f64::from_bits(a.to_bits() & m)
    }
    #[inline(always)]
    fn bits(self, m: u64) -> u64 {
        m & 1
    }
    #[inline(always)]
    fn u8_splat(self, v: u8) -> u8 {
        v
    }
    #[inline(always)]
    fn u8_add(self, a: u8, b: u8) -> u8 {
        a.wrapping_add(b)
    }
    #[inline(always)]
    #[allow(clippy::cast_possible_truncation)]
    fn low_bytes(self, v: &[f64; 1]) -> u8 {
        v[0].to_bits() as u8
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
    fn grad(self, component: &'static Component) -> &'static [f64; 32] {
        &component.values
    }
    #[inline(always)]
    fn grad_lookup(self, _table: &&[f64; 32], h: u8) -> u8 {
        h
    }
    #[inline(always)]
    fn grad_chunk(self, table: &&[f64; 32], g: &u8, _k: usize) -> f64 {
        table[usize::from(g & 31)]
    }
    #[inline(always)]
    fn split(self, x: &[f64; 1], _chunks: usize) -> Split<Self> {
        let s = lattice::split(x[0]);
        Split { cell: [s.cell], t: [s.t], residue: s.residue, ok: 1 }
    }
}

/// `m ? a : b` lane by lane, evaluating only the side some lane needs: for [`Scalar`] a
/// branch, for wider backends both sides and a select where the lanes disagree. `a` and `b`
/// are expressions of arrays `[S::F; K]`; a macro, not a function of closures, because a
/// closure's body is compiled outside the backend's `#[target_feature]` function.
macro_rules! pick {
    ($s:ident, $m:expr, $a:expr, $b:expr) => {{
        let m = $m;
        let bits = $s.bits(m);
        if bits == $crate::kernel::lanes_mask(S::LANES) {
            $a
        } else if bits == 0 {
            $b
        } else {
            let (mut x, y) = ($a, $b);
            for (xi, yi) in x.iter_mut().zip(y) {
                *xi = $s.select(m, *xi, yi);
            }
            x
        }
    }};
}
pub(crate) use pick;
