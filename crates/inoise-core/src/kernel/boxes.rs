//! Box means over a block, for boxes crossing at most one lattice line per axis (most pixel
//! footprints): per-axis mean weights `Ŵ`, `Ψ̂` of the (at most 3) lattice points each axis
//! touches, then the contraction `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` (docs/MATH.md).
//!
//! The contraction, [`contract`], also serves the scalar core's boxes of a few cells
//! (`corners.rs`, up to 8 lattice points per axis).

use core::ops::{Add, Mul};

use super::{noise, noise_deriv, pick, Simd, Tables};
use crate::fade::{at, at_slope, mean, mean_from_zero, mean_slope, CornerWeights, Fade};

/// Table rows: one `Σ g_k Π Ŵ` per outer gradient component (at most 3, in 4D) and the mixed
/// sum in slot [`MIXED`].
const ROW: usize = 5;
const MIXED: usize = 4;

/// One axis of a block of boxes: up to `N` consecutive lattice points from `residue` (mod
/// 256), `points` of them used, with their mean weights per element.
#[derive(Clone, Copy)]
pub(crate) struct AxisBlock<S: Simd, const N: usize> {
    pub residue: S::U8,
    pub points: usize,
    pub w: [S::Block; N],
    pub psi: [S::Block; N],
}

/// The 1D box mean: `Σ g Ψ̂` alone (no weights to carry), over the 2 lattice points of a cell
/// or 3 across one line, and a box within one cell needs one split; with `SLOPE`, also its
/// derivative for a shift of the interval, `Σ g Ψ̂′` with the weights' derivatives' means.
#[inline(always)]
fn box_mean1_with<S: Simd, const Q: bool, const SLOPE: bool>(
    s: S,
    tables: &Tables<'_, S, 1>,
    lo: &S::Block,
    hi: &S::Block,
    chunks: usize,
) -> (S::Block, [S::Block; 1], u64) {
    let (a, b, degenerate) = order(s, lo, hi, chunks);
    if degenerate == super::lanes_mask(S::LANES * chunks) {
        return points::<S, 1, SLOPE>(s, tables, &[*lo], chunks);
    }
    let sa = s.split(&a, chunks);
    let table = &tables.grad[0];
    let mut g = [S::GradBytes::default(); 3];
    let mut lattice = sa.residue;
    for gi in &mut g {
        *gi = s.grad_lookup(table, s.lookup(&tables.perm, lattice));
        lattice = s.u8_add(lattice, s.u8_splat(1));
    }
    let (zero, one, two) = (s.splat(0.0), s.splat(1.0), s.splat(2.0));
    let mut out = s.block(zero);
    let mut slope = [out];
    let mut small = 0;
    for k in 0..chunks {
        let (ta, cell, b) = (sa.t.as_ref()[k], sa.cell.as_ref()[k], b.as_ref()[k]);
        let [g0, g1, g2] =
            [s.grad_chunk(table, &g[0], k), s.grad_chunk(table, &g[1], k), s.grad_chunk(table, &g[2], k)];
        // `b − cell` is `b`'s fraction whenever `b` is in the same cell (exact there, as in the
        // split), so the common case needs one split.
        let tb = b - cell;
        let within = s.lt(tb, one);
        small |= s.bits(s.lt(tb, two)) << (k * S::LANES);
        let [v, d] = pick!(
            s,
            within,
            {
                let m = mean::<S, Q>(s, ta, tb);
                let d = if SLOPE {
                    let m = mean_slope::<S, Q>(s, ta, tb);
                    g0 * m.psi_lo + g1 * m.psi_hi
                } else {
                    zero
                };
                [g0 * m.psi_lo + g1 * m.psi_hi, d]
            },
            {
                // One line crossed. `b − next` is `b`'s own fraction, exact, except when `tb`
                // rounded up to 1 from below: then it is a tiny negative, a piece of length 0.
                let la = one - ta;
                let lb = b - (cell + one);
                let lb = s.select(s.lt(lb, zero), zero, lb);
                let (ma, mb) = (mean::<S, Q>(s, ta, one), mean_from_zero::<S, Q>(s, lb));
                let sum = la * (g0 * ma.psi_lo + g1 * ma.psi_hi) + lb * (g1 * mb.psi_lo + g2 * mb.psi_hi);
                let d = if SLOPE {
                    let (ma, mb) = (mean_slope::<S, Q>(s, ta, one), mean_slope::<S, Q>(s, zero, lb));
                    (la * (g0 * ma.psi_lo + g1 * ma.psi_hi) + lb * (g1 * mb.psi_lo + g2 * mb.psi_hi))
                        / (la + lb)
                } else {
                    zero
                };
                [sum / (la + lb), d]
            }
        );
        out.as_mut()[k] = v;
        slope[0].as_mut()[k] = d;
    }
    with_points::<S, 1, SLOPE>(s, tables, &[*lo], (out, slope, sa.ok & small), degenerate, chunks)
}

/// The mean of `noise{D}` over the box between `lo` and `hi` (either order per axis) for every
/// element of a block, and the bit mask of the elements computed here: boxes crossing at most
/// one lattice line per axis, with `|x| < 2^51` everywhere (the others are for the scalar
/// core). An all-degenerate box is the point value, bit for bit.
///
/// ```
/// use inoise_core::kernel::{self, Scalar, Tables};
/// let n = inoise_core::Perlin::improved();
/// let (v, _) = kernel::box_mean(Scalar, &Tables::new(Scalar, &n), &[[0.25]], &[[0.5]], 1);
/// assert_eq!(v[0], n.inoise1(0.25, 0.5));
/// let n = inoise_core::Perlin::classic();
/// let tables = Tables::<Scalar, 3>::new(Scalar, &n);
/// let (v, ok) = kernel::box_mean(Scalar, &tables, &[[0.1], [0.2], [0.3]], &[[0.6], [1.5], [0.3]], 1);
/// assert_eq!((v[0], ok), (n.inoise3([0.1, 0.2, 0.3], [0.6, 1.5, 0.3]), 1));
/// ```
#[inline(always)]
pub fn box_mean<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> (S::Block, u64) {
    let (v, _, ok) = box_mean_any::<S, D, false>(s, tables, lo, hi, chunks);
    (v, ok & tables.exact)
}

/// [`box_mean`] and its gradient: the derivative of the mean for a shift of the box along each
/// axis, `∂/∂t mean over [lo + t·e, hi + t·e]` at `t = 0` (for an axis of zero width, the
/// derivative of the lower-dimensional mean along it). The value is [`box_mean`]'s, bit for
/// bit.
///
/// ```
/// use inoise_core::kernel::{self, Scalar, Tables};
/// let n = inoise_core::Perlin::improved();
/// let t = Tables::<Scalar, 2>::new(Scalar, &n);
/// let (v, [dx, dy], ok) = kernel::box_mean_deriv(Scalar, &t, &[[0.1], [0.2]], &[[0.6], [0.5]], 1);
/// assert_eq!((v[0], ok), (n.inoise2([0.1, 0.2], [0.6, 0.5]), 1));
/// assert_eq!([dx[0], dy[0]], n.inoise2_deriv([0.1, 0.2], [0.6, 0.5]).1);
/// ```
#[inline(always)]
pub fn box_mean_deriv<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    let (v, g, ok) = box_mean_any::<S, D, true>(s, tables, lo, hi, chunks);
    (v, g, ok & tables.exact)
}

/// [`box_mean`] (and with `SLOPE` [`box_mean_deriv`]) for every dimension.
#[inline(always)]
fn box_mean_any<S: Simd, const D: usize, const SLOPE: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    let chunks = chunks.clamp(1, S::CHUNKS);
    if let ([lo], [hi], [grad]) = (lo.as_slice(), hi.as_slice(), tables.grad.as_slice()) {
        let tables = Tables { perm: tables.perm, grad: [*grad], fade: tables.fade, exact: tables.exact };
        let (v, [d], ok) = match tables.fade {
            Fade::Quintic => box_mean1_with::<S, true, SLOPE>(s, &tables, lo, hi, chunks),
            Fade::Cubic => box_mean1_with::<S, false, SLOPE>(s, &tables, lo, hi, chunks),
        };
        return (v, [d; D], ok);
    }
    match tables.fade {
        Fade::Quintic => box_mean_with::<S, D, true, SLOPE>(s, tables, lo, hi, chunks),
        Fade::Cubic => box_mean_with::<S, D, false, SLOPE>(s, tables, lo, hi, chunks),
    }
}

#[inline(always)]
fn box_mean_with<S: Simd, const D: usize, const Q: bool, const SLOPE: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    let zero = s.block(s.splat(0.0));
    let mut degenerate = u64::MAX;
    let mut ok = u64::MAX;
    let empty = AxisBlock { residue: s.u8_splat(0), points: 0, w: [zero; 3], psi: [zero; 3] };
    let (mut axes, mut slopes) = ([empty; D], [empty; D]);
    for (e, (axis, slope)) in axes.iter_mut().zip(&mut slopes).enumerate() {
        let (a, b, deg) = order(s, &lo[e], &hi[e], chunks);
        degenerate &= deg;
        let axis_ok;
        (*axis, *slope, axis_ok) = small_axis::<S, Q, SLOPE>(s, &a, &b, chunks);
        ok &= axis_ok;
    }
    if degenerate == super::lanes_mask(S::LANES * chunks) {
        return points::<S, D, SLOPE>(s, tables, lo, chunks);
    }
    if ok & !degenerate == 0 {
        // Nothing for the contraction (every box large, huge or non-finite).
        return with_points::<S, D, SLOPE>(s, tables, lo, (zero, [zero; D], 0), degenerate, chunks);
    }
    let (value, grad) = match D {
        2 => contract::<S, D, 3, 9, SLOPE>(s, tables, &axes, &slopes, chunks),
        3 => contract::<S, D, 3, 27, SLOPE>(s, tables, &axes, &slopes, chunks),
        _ => contract::<S, D, 3, 81, SLOPE>(s, tables, &axes, &slopes, chunks),
    };
    with_points::<S, D, SLOPE>(s, tables, lo, (value, grad, ok), degenerate, chunks)
}

/// The point noise at `p` (with `SLOPE` and its gradient) as a box kernel's result.
#[inline(always)]
fn points<S: Simd, const D: usize, const SLOPE: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    p: &[S::Block; D],
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    if SLOPE {
        noise_deriv(s, tables, p, chunks)
    } else {
        let (v, ok) = noise(s, tables, p, chunks);
        (v, [s.block(s.splat(0.0)); D], ok)
    }
}

/// Replaces the elements whose bit is set in `degenerate` (every axis of the box of zero
/// width) by the point noise at `p` (and its gradient), bit for bit as the scalar core has it.
#[inline(always)]
fn with_points<S: Simd, const D: usize, const SLOPE: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    p: &[S::Block; D],
    (mut value, mut grad, ok): (S::Block, [S::Block; D], u64),
    degenerate: u64,
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    if degenerate == 0 {
        return (value, grad, ok);
    }
    let (point, point_grad, point_ok) = points::<S, D, SLOPE>(s, tables, p, chunks);
    let mask = super::lanes_mask(S::LANES);
    for k in 0..chunks {
        let deg = (degenerate >> (k * S::LANES)) & mask;
        if deg != 0 {
            // Rebuild the lane mask from the bits (rare: zero-width boxes only).
            let m = s.lt(s.splat(0.0), lane_bits(s, deg));
            value.as_mut()[k] = s.select(m, point.as_ref()[k], value.as_ref()[k]);
            if SLOPE {
                for (g, pg) in grad.iter_mut().zip(&point_grad) {
                    g.as_mut()[k] = s.select(m, pg.as_ref()[k], g.as_ref()[k]);
                }
            }
        }
    }
    (value, grad, (ok & !degenerate) | (point_ok & degenerate))
}

/// A vector whose lane `i` is 1 where bit `i` of `bits` is set, else 0.
#[inline(always)]
fn lane_bits<S: Simd>(s: S, bits: u64) -> S::F {
    let mut lanes = [0.0; 64];
    for (i, l) in lanes.iter_mut().enumerate().take(S::LANES) {
        *l = if (bits >> i) & 1 == 1 { 1.0 } else { 0.0 };
    }
    s.load(&lanes[..S::LANES])
}

/// Each element's interval in order (`a ≤ b` where both are numbers; the scalar core's
/// `lo <= hi` test, so NaN keeps the swapped order) and the bit mask of degenerate ones.
#[inline(always)]
fn order<S: Simd>(s: S, lo: &S::Block, hi: &S::Block, chunks: usize) -> (S::Block, S::Block, u64) {
    let (mut a, mut b) = (*lo, *hi);
    let mut degenerate = 0;
    let parts = a.as_mut().iter_mut().zip(b.as_mut()).zip(lo.as_ref().iter().zip(hi.as_ref()));
    for (k, ((a, b), (&l, &h))) in parts.enumerate().take(chunks) {
        let le = s.le(l, h);
        (*a, *b) = (s.select(le, l, h), s.select(le, h, l));
        degenerate |= s.bits(s.eq(l, h)) << (k * S::LANES);
    }
    (a, b, degenerate)
}

/// One axis `[a, b]` (`a ≤ b`) of a block of boxes, if it crosses at most one lattice line;
/// with `SLOPE`, also the derivatives of its weights for a shift of the interval (else
/// zeros); and the bit mask of the elements for which that holds and the split was exact.
///
/// Inside one cell it is the two corners' means over `[ta, tb]` (the point weights when
/// `a == b`); across one line, the pieces `[ta, 1]` and `[0, tb]` weighted by length, the
/// shared lattice point taking a share from each. The derivatives are the same means of the
/// weights' derivatives (`(w(b) − w(a)) / (b − a)` without the cancellation; the point
/// derivatives when `a == b`). An axis within one cell for every element uses 2 points;
/// otherwise 3, with zero weights at the third for the elements within one cell (which adds
/// exactly nothing: every row sum starts at `+0` and so is never `−0`).
#[inline(always)]
fn small_axis<S: Simd, const Q: bool, const SLOPE: bool>(
    s: S,
    a: &S::Block,
    b: &S::Block,
    chunks: usize,
) -> (AxisBlock<S, 3>, AxisBlock<S, 3>, u64) {
    let (sa, sb) = (s.split(a, chunks), s.split(b, chunks));
    let (zero, one) = (s.splat(0.0), s.splat(1.0));
    let zeros = s.block(zero);
    let mut axis = AxisBlock { residue: sa.residue, points: 2, w: [zeros; 3], psi: [zeros; 3] };
    let mut slope = AxisBlock { residue: sa.residue, points: 2, w: [zeros; 3], psi: [zeros; 3] };
    let (mut within, mut small) = (0, 0);
    for k in 0..chunks {
        let (ca, cb) = (sa.cell.as_ref()[k], sb.cell.as_ref()[k]);
        let (ta, tb) = (sa.t.as_ref()[k], sb.t.as_ref()[k]);
        let same = s.eq(ca, cb);
        within |= s.bits(same) << (k * S::LANES);
        small |= s.bits(same | s.eq(cb - ca, one)) << (k * S::LANES);
        let weights = pick!(
            s,
            same,
            in_cell(
                zero,
                pick!(s, s.eq(ta, tb), at::<S, Q>(s, ta).to_array(), mean::<S, Q>(s, ta, tb).to_array())
            ),
            {
                let (ma, mb) = (mean::<S, Q>(s, ta, one), mean_from_zero::<S, Q>(s, tb));
                across_line(s, ta, tb, ma, mb)
            }
        );
        put_weights(&mut axis, k, weights);
        if SLOPE {
            let slopes = pick!(
                s,
                same,
                in_cell(
                    zero,
                    pick!(
                        s,
                        s.eq(ta, tb),
                        at_slope::<S, Q>(s, ta).to_array(),
                        mean_slope::<S, Q>(s, ta, tb).to_array()
                    )
                ),
                {
                    let (ma, mb) = (mean_slope::<S, Q>(s, ta, one), mean_slope::<S, Q>(s, zero, tb));
                    across_line(s, ta, tb, ma, mb)
                }
            );
            put_weights(&mut slope, k, slopes);
        }
    }
    let all = super::lanes_mask(S::LANES * chunks);
    if within & all != all {
        (axis.points, slope.points) = (3, 3);
    }
    (axis, slope, sa.ok & sb.ok & small)
}

/// The three lattice points' `[w; 3]` and `[ψ; 3]` of an interval within one cell, from its two
/// corners' (means of) weights.
#[inline(always)]
fn in_cell<F: Copy>(zero: F, m: [F; 4]) -> [F; 6] {
    let m = CornerWeights::from_array(m);
    [m.w_lo, m.w_hi, zero, m.psi_lo, m.psi_hi, zero]
}

/// The three lattice points' `[w; 3]` and `[ψ; 3]` of an interval across one line, from the
/// two pieces' corner means `ma` (over `[ta, 1]`) and `mb` (over `[0, tb]`), weighted by length.
#[inline(always)]
fn across_line<S: Simd>(
    s: S,
    ta: S::F,
    tb: S::F,
    ma: CornerWeights<S::F>,
    mb: CornerWeights<S::F>,
) -> [S::F; 6] {
    let (la, lb) = (s.splat(1.0) - ta, tb);
    let inv = s.splat(1.0) / (la + lb);
    let (fa, fb) = (la * inv, lb * inv);
    [
        fa * ma.w_lo,
        fa * ma.w_hi + fb * mb.w_lo,
        fb * mb.w_hi,
        fa * ma.psi_lo,
        fa * ma.psi_hi + fb * mb.psi_lo,
        fb * mb.psi_hi,
    ]
}

/// Stores chunk `k`'s `[w; 3]` and `[ψ; 3]` into `axis`.
#[inline(always)]
fn put_weights<S: Simd>(axis: &mut AxisBlock<S, 3>, k: usize, [w0, w1, w2, p0, p1, p2]: [S::F; 6]) {
    for (slot, v) in axis.w.iter_mut().zip([w0, w1, w2]) {
        let slot: &mut S::Block = slot;
        slot.as_mut()[k] = v;
    }
    for (slot, v) in axis.psi.iter_mut().zip([p0, p1, p2]) {
        let slot: &mut S::Block = slot;
        slot.as_mut()[k] = v;
    }
}

/// The hash chains of every lattice point of the boxes, as leaf gradient components: leaf
/// `((i₀·N + i₁)·N + i₂)…` for point `i_e` of axis `e`.
macro_rules! leaves {
    ($s:ident, $tables:ident, $leaves:ident, $idx:expr, $h:expr, ) => {{
        if let Some(leaf) = $leaves.get_mut($idx) {
            for (g, table) in leaf.iter_mut().zip(&$tables.grad) {
                *g = $s.grad_lookup(table, $h);
            }
        }
    }};
    ($s:ident, $tables:ident, $leaves:ident, $idx:expr, $h:expr, $ax:expr $(, $rest:expr)*) => {{
        let mut lattice = $s.u8_add($h, $ax.residue);
        for i in 0..$ax.points.min(N) {
            let h = $s.lookup(&$tables.perm, lattice);
            leaves!($s, $tables, $leaves, $idx * N + i, h, $($rest),*);
            lattice = $s.u8_add(lattice, $s.u8_splat(1));
        }
    }};
}

/// `row += (w, ψ) ⊗ sub` for a level `e` above the innermost: the outer components' sums by `w`,
/// and the mixed sum by `w` and, for component `e`, by `ψ`.
#[inline(always)]
fn accumulate<F: Copy + Add<Output = F> + Mul<Output = F>>(
    row: &mut [F; ROW],
    sub: &[F; ROW],
    w: F,
    psi: F,
    e: usize,
) {
    for (r, s) in row.iter_mut().zip(sub).take(e) {
        *r = *r + w * *s;
    }
    row[MIXED] = row[MIXED] + (w * sub[MIXED] + psi * sub[e]);
}

/// [`accumulate`] at the innermost level `e`, straight from a lattice point's gradient `g`.
#[inline(always)]
fn accumulate_leaf<F: Copy + Add<Output = F> + Mul<Output = F>, const D: usize>(
    row: &mut [F; ROW],
    g: &[F; D],
    w: F,
    psi: F,
    e: usize,
) {
    for (j, gj) in g.iter().enumerate() {
        if j < e {
            row[j] = row[j] + w * *gj;
        } else if j == e {
            row[MIXED] = row[MIXED] + psi * *gj;
        }
    }
}

/// The contraction for chunk `$k`, depth first: each level returns rows, for the axes below
/// it, `Σ g_j Π Ŵ` for every outer component `j` and the mixed sum `Σ_j g_j Ψ̂_j Π_{e≠j} Ŵ_e`,
/// `D` multiply-adds per lattice point, no division and no cancellation. Row 0 is the mean;
/// with `SLOPES`, row `k + 1` is its derivative along axis `k`: the same sums with axis `k`'s
/// weights replaced by their derivatives (`$sl`), which each level computes for its own axis
/// from row 0 below it and carries up for the axes below it.
///
/// `$h` is the node's hash prefix. A one-chunk block (the scalar core) follows the hash chain
/// down the nest itself; wider blocks read the leaves computed once for all their chunks.
macro_rules! nest {
    // The innermost axis, straight from the leaves' gradients.
    ($s:ident, $tables:ident, $leaves:ident, $k:ident, $idx:expr, $h:expr, ($ax:expr, $sl:expr, $e:literal)) => {{
        let zero = $s.splat(0.0);
        let mut rows = [[zero; ROW]; 5];
        let mut lattice = $s.u8_add($h, $ax.residue);
        let weights = $ax.w.iter().zip(&$ax.psi).zip($sl.w.iter().zip(&$sl.psi));
        for (i, ((w, psi), (dw, dpsi))) in weights.enumerate().take($ax.points) {
            let inline: [S::GradBytes; D];
            let leaf = if S::CHUNKS == 1 {
                let h = $s.lookup(&$tables.perm, lattice);
                lattice = $s.u8_add(lattice, $s.u8_splat(1));
                inline = core::array::from_fn(|j| $s.grad_lookup(&$tables.grad[j], h));
                Some(&inline)
            } else {
                $leaves.get($idx * N + i)
            };
            if let Some(leaf) = leaf {
                let mut g = [zero; D];
                for ((gj, bytes), table) in g.iter_mut().zip(leaf).zip(&$tables.grad) {
                    *gj = $s.grad_chunk(table, bytes, $k);
                }
                accumulate_leaf(&mut rows[0], &g, w.as_ref()[$k], psi.as_ref()[$k], $e);
                if SLOPES {
                    accumulate_leaf(&mut rows[$e + 1], &g, dw.as_ref()[$k], dpsi.as_ref()[$k], $e);
                }
            }
        }
        rows
    }};
    ($s:ident, $tables:ident, $leaves:ident, $k:ident, $idx:expr, $h:expr, ($ax:expr, $sl:expr, $e:literal) $(, ($rest:expr, $rsl:expr, $re:literal))+) => {{
        let mut rows = [[$s.splat(0.0); ROW]; 5];
        let mut lattice = $s.u8_add($h, $ax.residue);
        let weights = $ax.w.iter().zip(&$ax.psi).zip($sl.w.iter().zip(&$sl.psi));
        for (i, ((w, psi), (dw, dpsi))) in weights.enumerate().take($ax.points) {
            let h = if S::CHUNKS == 1 { $s.lookup(&$tables.perm, lattice) } else { lattice };
            lattice = $s.u8_add(lattice, $s.u8_splat(1));
            let subs = nest!($s, $tables, $leaves, $k, $idx * N + i, h $(, ($rest, $rsl, $re))+);
            let (w, psi) = (w.as_ref()[$k], psi.as_ref()[$k]);
            accumulate(&mut rows[0], &subs[0], w, psi, $e);
            if SLOPES {
                accumulate(&mut rows[$e + 1], &subs[0], dw.as_ref()[$k], dpsi.as_ref()[$k], $e);
                for r in $e + 2..=D {
                    accumulate(&mut rows[r], &subs[r], w, psi, $e);
                }
            }
        }
        rows
    }};
}

/// Chunk `k` of the contraction's results from its top rows.
#[inline(always)]
fn put<S: Simd, const D: usize, const SLOPES: bool>(
    out: &mut S::Block,
    grad: &mut [S::Block; D],
    k: usize,
    rows: &[[S::F; ROW]; 5],
) {
    out.as_mut()[k] = rows[0][MIXED];
    if SLOPES {
        for (g, row) in grad.iter_mut().zip(&rows[1..]) {
            g.as_mut()[k] = row[MIXED];
        }
    }
}

/// `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over the lattice points of the axes, `D` = 2
/// to 4, for every element of a block, and with `SLOPES` its derivative along each axis (the
/// same sum with that axis's weights from `slopes`); without, `slopes` is not read and the
/// derivatives are zero. `L` is the number of leaves, `N^D`.
#[inline(always)]
#[allow(clippy::reversed_empty_ranges)]
pub(crate) fn contract<S: Simd, const D: usize, const N: usize, const L: usize, const SLOPES: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: &[AxisBlock<S, N>; D],
    slopes: &[AxisBlock<S, N>; D],
    chunks: usize,
) -> (S::Block, [S::Block; D]) {
    let mut leaves = [[S::GradBytes::default(); D]; L];
    let mut out = s.block(s.splat(0.0));
    let mut grad = [out; D];
    let root = s.u8_splat(0);
    let wide = S::CHUNKS > 1;
    match (axes.as_slice(), slopes.as_slice()) {
        ([x, y], [sx, sy]) => {
            if wide {
                leaves!(s, tables, leaves, 0, root, x, y);
            }
            for k in 0..chunks {
                let rows = nest!(s, tables, leaves, k, 0, root, (x, sx, 0), (y, sy, 1));
                put::<S, D, SLOPES>(&mut out, &mut grad, k, &rows);
            }
        }
        ([x, y, z], [sx, sy, sz]) => {
            if wide {
                leaves!(s, tables, leaves, 0, root, x, y, z);
            }
            for k in 0..chunks {
                let rows = nest!(s, tables, leaves, k, 0, root, (x, sx, 0), (y, sy, 1), (z, sz, 2));
                put::<S, D, SLOPES>(&mut out, &mut grad, k, &rows);
            }
        }
        ([x, y, z, w], [sx, sy, sz, sw]) => {
            if wide {
                leaves!(s, tables, leaves, 0, root, x, y, z, w);
            }
            for k in 0..chunks {
                let rows =
                    nest!(s, tables, leaves, k, 0, root, (x, sx, 0), (y, sy, 1), (z, sz, 2), (w, sw, 3));
                put::<S, D, SLOPES>(&mut out, &mut grad, k, &rows);
            }
        }
        // 1D boxes have their own kernel (`box_mean1_with`, `sum::contract`).
        _ => {}
    }
    (out, grad)
}
