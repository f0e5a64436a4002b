//! Point noise over a block: the classic lerp form over the `2^D` corners of each element's
//! cell, `Σ_x w_x Σ_y w_y … g(L)·(p − L)`, and with it, if asked, the gradient.

use super::lanes::Simd;
use super::output::Evaluated;
use super::tables::Tables;
use crate::fade::{Curve, curve, slope};
use crate::grad::integers;
use crate::lattice::{BlockSplit, split_block};

/// Corners of a 4D cell, the most any dimension has.
pub(crate) const CORNERS: usize = 16;

/// `$body` once for each corner index 0 to 15, bound to the constant `$c`.
macro_rules! each_corner {
    ($c:ident, $body:block) => {
        each_corner!(@ $c, $body, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)
    };
    (@ $c:ident, $body:block, $($n:literal),+) => {
        $({
            const $c: usize = $n;
            $body
        })+
    };
}

/// `Σ_corners Π_e w_e · dots[corner]`, one axis per level, the first axis outermost (corner
/// index bits from the first axis down), as nested lerps on constant indices, so the corner
/// values stay in registers. `$w` holds `(w₀, w₁, f′)` per axis; the axes are listed by index.
macro_rules! lerp {
    ($dots:ident, $c:expr, $w:ident; $e:literal) => {
        $w[$e].0 * $dots[2 * $c] + $w[$e].1 * $dots[2 * $c + 1]
    };
    ($dots:ident, $c:expr, $w:ident; $e:literal $(, $rest:literal)+) => {
        $w[$e].0 * lerp!($dots, 2 * $c, $w; $($rest),+) + $w[$e].1 * lerp!($dots, 2 * $c + 1, $w; $($rest),+)
    };
}

/// The noise of dimension `D` at every element of a block (`x[e]` holds coordinate `e`), with
/// `G = D` also its gradient (`G = 0`: none), on the field's fade. Only the first `chunks`
/// chunks are computed (at least 1, at most [`Simd::CHUNKS`]); the others are left at zero.
/// Elements with a coordinate of magnitude [`Simd::ROUNDABLE`] (`2^51` for `f64` lanes) or
/// more, NaN or ±∞ are not computed (except
/// on [`Scalar`](super::Scalar), which computes every element).
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::{self, Scalar, Tables};
/// let n = inoise::Perlin::improved();
/// let t = Tables::<Scalar, 2>::new(Scalar, n.permutation(), n.fade());
/// let r = kernel::noise::<_, 2, 0>(Scalar, &t, &[[1.25], [3.5]], 1);
/// assert_eq!((r.value[0], r.computed), (n.noise2([1.25, 3.5]), 1));
/// let r = kernel::noise::<_, 2, 2>(Scalar, &t, &[[1.25], [3.5]], 1);
/// assert_eq!([r.grad[0][0], r.grad[1][0]], n.noise2_deriv([1.25, 3.5]).1);
/// ```
#[inline(always)]
pub fn noise<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    noise_with(s, tables.fade, tables, x, chunks)
}

/// [`noise`] on the fade `c` (a compile-time choice for the scalar core).
#[inline(always)]
pub(crate) fn noise_with<S: Simd, C: Curve, const D: usize, const G: usize>(
    s: S,
    c: C,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    let chunks = chunks.clamp(1, S::CHUNKS);
    let axes = point_axes::<S, C, D, G>(s, c, x, chunks);
    let first = first_hashes(s, tables, &axes[0]);
    noise_of_axes(s, tables, axes.each_ref(), first, chunks)
}

/// [`noise`] with each element's corner hashes chained on the scalar core (14 table loads
/// for a 3D element) in place of the vector chain, whose lookups cost as much for a few
/// elements as for a full block on some backends (AVX2's 16-shuffle chain): for a block of a
/// vector or two. The same bits as [`noise`], for the first 16 elements; any after those are
/// not computed.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::{self, Scalar, Tables};
/// let n = inoise::Perlin::improved();
/// let t = Tables::<Scalar, 3>::new(Scalar, n.permutation(), n.fade());
/// let r = kernel::noise_scalar_hashes::<_, 3, 0>(Scalar, &t, &[[1.25], [3.5], [-0.75]], 1);
/// assert_eq!((r.value[0], r.computed), (n.noise3([1.25, 3.5, -0.75]), 1));
/// ```
#[inline(always)]
pub fn noise_scalar_hashes<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    let chunks = chunks.clamp(1, S::CHUNKS);
    let axes = point_axes::<S, _, D, G>(s, tables.fade, x, chunks);
    let elements = (chunks * S::LANES).min(16);
    // Each axis's residues, then each element's corners' hashes, 16 bytes per corner.
    let mut residues = [[0u8; 16]; D];
    for (r, axis) in residues.iter_mut().zip(&axes) {
        s.store_bytes(axis.residue, r);
    }
    let rest = 1 << (D - 1);
    let mut bytes = [[0u8; 16]; CORNERS];
    for i in 0..elements {
        let mut at = [0u8; D];
        for (a, r) in at.iter_mut().zip(&residues) {
            *a = r.get(i).copied().unwrap_or(0);
        }
        for (side, lattice) in [at[0], at[0].wrapping_add(1)].into_iter().enumerate() {
            let chain = chain_rest::<D>(tables.raw, tables.raw[usize::from(lattice)], &at);
            for (row, &h) in bytes.iter_mut().skip(side * rest).zip(&chain).take(rest) {
                if let Some(b) = row.get_mut(i) {
                    *b = h;
                }
            }
        }
    }
    let mut hash = [s.u8_splat(0); CORNERS];
    for (h, row) in hash.iter_mut().zip(&bytes).take(1 << D) {
        *h = s.load_bytes(row);
    }
    let mut out = noise_of_hashes(s, tables, axes.each_ref(), &hash, chunks);
    out.computed &= super::lanes::lanes_mask(elements);
    out
}

/// The hashes of the `2^(D − 1)` corners of a cell that share its lattice point on the first
/// axis, whose first level `P[X]` is `first`: the chains `P[… P[first + Y] …]` over the other
/// axes' residues `residue[1..]` (`residue[0]` is not read), on the scalar core, in the order of
/// the corners (bit `D − 2 − e'` for the `e'`-th axis after the first).
#[inline(always)]
pub(crate) fn chain_rest<const D: usize>(raw: &[u8; 256], first: u8, residue: &[u8; D]) -> [u8; CORNERS / 2] {
    let mut hash = [0u8; CORNERS / 2];
    hash[0] = first;
    let mut count = 1;
    for &r in residue.iter().skip(1) {
        for j in (0..count).rev() {
            let base = hash[j].wrapping_add(r);
            hash[2 * j] = raw[usize::from(base)];
            hash[2 * j + 1] = raw[usize::from(base.wrapping_add(1))];
        }
        count *= 2;
    }
    hash
}

/// One axis of a block of points split at the lattice, with its fade weights: everything of
/// the point kernel that depends on one coordinate alone, so a grid computes it once per row
/// or column ([`noise_of_gradients`]).
#[derive(Clone, Copy)]
pub(crate) struct PointAxis<S: Simd> {
    /// The fraction `t` in the cell.
    pub(crate) t: S::Block,
    /// `1 − f(t)`, the weight of the cell's low side.
    pub(crate) w0: S::Block,
    /// `f(t)`, the weight of the high side.
    pub(crate) w1: S::Block,
    /// `f′(t)` (gradients only; else 1).
    pub(crate) slope: S::Block,
    /// The cell's residue mod 256.
    pub(crate) residue: S::U8,
    /// The elements split exactly.
    pub(crate) ok: u64,
}

/// Every axis of a block of points ([`point_axis`]). (Not `array::from_fn`, which made the
/// scalar core far slower.)
#[inline(always)]
pub(crate) fn point_axes<S: Simd, C: Curve, const D: usize, const G: usize>(
    s: S,
    c: C,
    x: &[S::Block; D],
    chunks: usize,
) -> [PointAxis<S>; D] {
    let mut axes = [point_axis::<S, C, G>(s, c, &x[0], chunks); D];
    for e in 1..D {
        axes[e] = point_axis::<S, C, G>(s, c, &x[e], chunks);
    }
    axes
}

/// The first `chunks` chunks of `x` split, with the fade `c`'s weights (and, for `G > 0`,
/// slopes).
#[inline(always)]
pub(crate) fn point_axis<S: Simd, C: Curve, const G: usize>(
    s: S,
    c: C,
    x: &S::Block,
    chunks: usize,
) -> PointAxis<S> {
    let split: BlockSplit<S> = split_block(s, x, chunks);
    let one = s.splat(1.0);
    let (mut w0, mut w1, mut slopes) = (split.t, split.t, split.t);
    let parts = w0.as_mut().iter_mut().zip(w1.as_mut()).zip(slopes.as_mut()).zip(split.t.as_ref());
    for (((w0k, w1k), sk), &t) in parts.take(chunks) {
        if S::FADE_BOTH_SIDES {
            // The fade from the nearer side of the cell (`1 − t` is exact for `t ≥ ½`), its
            // complement for the other weight.
            let near = s.lt(t, s.splat(0.5));
            let f = curve(s, c, s.select(near, t, one - t));
            (*w1k, *w0k) = (s.select(near, f, one - f), s.select(near, one - f, f));
        } else {
            let f = curve(s, c, t);
            *w1k = f;
            *w0k = one - f;
        }
        *sk = if G > 0 { slope(s, c, t) } else { one };
    }
    PointAxis { t: split.t, w0, w1, slope: slopes, residue: split.residue, ok: split.ok }
}

/// The first level of the hash chain, `P[X]` and `P[X + 1]`, from the first axis: it depends
/// on that axis alone.
#[inline(always)]
pub(crate) fn first_hashes<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axis: &PointAxis<S>,
) -> [S::U8; 2] {
    [s.lookup(&tables.perm, axis.residue), s.lookup(&tables.perm, s.u8_add(axis.residue, s.u8_splat(1)))]
}

/// The point kernel from its axes ([`point_axis`]) and first hashes ([`first_hashes`] of
/// `axes[0]`): the rest of the hash chain, the gradients' dot products and the lerps.
#[inline(always)]
pub(crate) fn noise_of_axes<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: [&PointAxis<S>; D],
    first: [S::U8; 2],
    chunks: usize,
) -> Evaluated<S, G> {
    let hash = corner_hashes(s, tables, first, axes);
    noise_of_hashes(s, tables, axes, &hash, chunks)
}

/// The point kernel from its axes and the hashes of every element's corners (in the order of
/// [`corner_hashes`]): the gradients' dot products and the lerps.
#[inline(always)]
pub(crate) fn noise_of_hashes<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: [&PointAxis<S>; D],
    hash: &[S::U8; CORNERS],
    chunks: usize,
) -> Evaluated<S, G> {
    noise_of_gradients(s, tables, axes, &corner_gradients(s, tables, hash), chunks)
}

/// [`noise_of_hashes`] from the corners' gradient components ([`corner_gradients`]).
#[inline(always)]
pub(crate) fn noise_of_gradients<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: [&PointAxis<S>; D],
    grads: &Gradients<S, D>,
    chunks: usize,
) -> Evaluated<S, G> {
    const { assert!(G == 0 || G == D, "gradients: none or one per axis") };
    let chunks = chunks.clamp(1, S::CHUNKS);
    let one = s.splat(1.0);
    let mut out = Evaluated::none(s, 0);
    for k in 0..chunks {
        let mut t = [one; D];
        let mut w = [(one, one, one); D];
        for ((te, we), axis) in t.iter_mut().zip(&mut w).zip(axes) {
            *te = axis.t.as_ref()[k];
            *we = (axis.w0.as_ref()[k], axis.w1.as_ref()[k], axis.slope.as_ref()[k]);
        }
        // `g·(p − L)` at corner `c`, whose bit `D − 1 − e` says whether axis `e` is at the
        // cell's high side; for the gradient, each corner's `g` is kept too.
        let mut dots = [one; CORNERS];
        let mut g = [[one; D]; CORNERS];
        if S::CHUNKS == 1 {
            // Unrolled by the macro (16 corners are too many for the compiler to unroll on
            // its own), so each corner's offsets are chosen at compile time.
            each_corner!(CORNER, {
                if CORNER < (1 << D) {
                    dots[CORNER] =
                        corner_dot::<S, D, G>(s, tables, &grads[CORNER], k, &t, CORNER, &mut g[CORNER]);
                }
            });
        } else {
            for (corner, (dot, gc)) in dots.iter_mut().zip(&mut g).enumerate().take(1 << D) {
                *dot = corner_dot::<S, D, G>(s, tables, &grads[corner], k, &t, corner, gc);
            }
        }
        if G == 0 {
            out.value.as_mut()[k] = match D {
                1 => lerp!(dots, 0, w; 0),
                2 => lerp!(dots, 0, w; 0, 1),
                3 => lerp!(dots, 0, w; 0, 1, 2),
                _ => lerp!(dots, 0, w; 0, 1, 2, 3),
            };
        } else {
            let (v, grad) = lerp_slope::<S, D, G>(dots, g, &w);
            out.value.as_mut()[k] = v;
            for (o, ge) in out.grad.iter_mut().zip(grad) {
                o.as_mut()[k] = ge;
            }
        }
    }
    out.computed = axes.iter().fold(u64::MAX, |m, a| m & a.ok) & super::lanes::lanes_mask(S::LANES * chunks);
    out
}

/// `g·(p − L)` at `corner`, whose bit `D − 1 − e` says whether axis `e` is at the cell's high
/// side, for chunk `k`; with `G > 0` the corner's gradient goes to `g`.
#[inline(always)]
fn corner_dot<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    bytes: &[S::GradBytes; D],
    k: usize,
    t: &[S::F; D],
    corner: usize,
    g: &mut [S::F; D],
) -> S::F {
    let one = s.splat(1.0);
    let mut dot = one;
    for e in 0..D {
        let ge = s.grad_chunk(&tables.grad[e], &bytes[e], k, integers::<D>(e));
        if G > 0 {
            g[e] = ge;
        }
        let d = if (corner >> (D - 1 - e)) & 1 == 1 { t[e] - one } else { t[e] };
        // The first product on its own: `0 + x` is not `x` for `x = −0`.
        dot = if e == 0 { ge * d } else { dot + ge * d };
    }
    dot
}

/// [`lerp!`] with the gradient, level by level from the last axis up (the same operations on
/// the same operands, so the value is [`lerp!`]'s bit for bit): corners `2j` and `2j + 1`
/// become corner `j` by the lerp along axis `e` with `w = (w₀, w₁, f′)`, and that lerp adds
/// `f′(t_e)·(b − a)` to the derivative along `e`. Returns `(value, gradient)`.
#[inline(always)]
fn lerp_slope<S: Simd, const D: usize, const G: usize>(
    mut dots: [S::F; CORNERS],
    mut g: [[S::F; D]; CORNERS],
    w: &[(S::F, S::F, S::F); D],
) -> (S::F, [S::F; G]) {
    for (e, we) in w.iter().enumerate().rev() {
        // `j < 2^e ≤ 8`, so `2j + 1 < CORNERS`: the indices are in bounds.
        for j in 0..(1 << e) {
            let (a, b) = (dots[2 * j], dots[2 * j + 1]);
            let gb = g[2 * j + 1];
            let mut grad = g[2 * j];
            for (i, (gi, gbi)) in grad.iter_mut().zip(gb).enumerate() {
                *gi = we.0 * *gi + we.1 * gbi;
                if i == e {
                    *gi = *gi + we.2 * (b - a);
                }
            }
            g[j] = grad;
            dots[j] = we.0 * a + we.1 * b;
        }
    }
    let mut grad = [dots[0]; G];
    for (o, gi) in grad.iter_mut().zip(g[0]) {
        *o = gi;
    }
    (dots[0], grad)
}

/// The hash of every corner of every element's cell: the chains `P[… P[P[X] + Y] …]` on whole
/// blocks of bytes from the first level `first` ([`first_hashes`]). Corner `c`'s bit
/// `D − 1 − e` says whether axis `e` is at the cell's high side.
#[inline(always)]
pub(crate) fn corner_hashes<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    first: [S::U8; 2],
    axes: [&PointAxis<S>; D],
) -> [S::U8; CORNERS] {
    let mut hash = [s.u8_splat(0); CORNERS];
    [hash[0], hash[1]] = first;
    let mut count = 2;
    let one = s.u8_splat(1);
    for axis in axes.iter().skip(1) {
        for j in (0..count).rev() {
            let base = s.u8_add(hash[j], axis.residue);
            hash[2 * j] = s.lookup(&tables.perm, base);
            hash[2 * j + 1] = s.lookup(&tables.perm, s.u8_add(base, one));
        }
        count *= 2;
    }
    hash
}

/// Each corner's gradient components for every element of a block, as
/// [`Simd::grad_lookup`] leaves them.
pub(crate) type Gradients<S, const D: usize> = [[<S as Simd>::GradBytes; D]; CORNERS];

/// The gradient components of the `2^D` corners' hashes.
#[inline(always)]
pub(crate) fn corner_gradients<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    hash: &[S::U8; CORNERS],
) -> Gradients<S, D> {
    let mut grads = [[S::GradBytes::default(); D]; CORNERS];
    corner_gradients_into(s, tables, hash, &mut grads);
    grads
}

/// [`corner_gradients`] into `grads`.
#[inline(always)]
pub(crate) fn corner_gradients_into<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    hash: &[S::U8; CORNERS],
    grads: &mut Gradients<S, D>,
) {
    for (g, &h) in grads.iter_mut().zip(hash).take(1 << D) {
        for (ge, table) in g.iter_mut().zip(&tables.grad) {
            *ge = s.grad_lookup(table, h);
        }
    }
}
