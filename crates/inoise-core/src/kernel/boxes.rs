//! Box means over a block, for boxes crossing at most one lattice line per axis (most pixel
//! footprints): per-axis mean weights `Ŵ`, `Ψ̂` of the (at most 3) lattice points each axis
//! touches, then the contraction `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` (docs/MATH.md).
//!
//! The contraction, [`contract`], also serves the scalar core's boxes of a few cells
//! (`corners.rs`, up to 8 lattice points per axis).

use super::{noise, pick, Simd, Tables};
use crate::fade::{at, mean, mean_from_zero, CornerWeights, Fade};

/// Table rows: one `Σ g_k Π Ŵ` per outer gradient component (at most 3, in 4D) and the mixed
/// sum in slot [`MIXED`].
const ROW: usize = 5;
const MIXED: usize = 4;

/// One axis of a block of boxes: up to `N` consecutive lattice points from `residue` (mod
/// 256), `points` of them used, with their mean weights per element.
pub(crate) struct AxisBlock<S: Simd, const N: usize> {
    pub residue: S::U8,
    pub points: usize,
    pub w: [S::Block; N],
    pub psi: [S::Block; N],
}

/// The 1D box mean: `Σ g Ψ̂` alone (no weights to carry), over the 2 lattice points of a cell
/// or 3 across one line, and a box within one cell needs one split.
#[inline(always)]
fn box_mean1_with<S: Simd, const Q: bool>(
    s: S,
    tables: &Tables<'_, S, 1>,
    lo: &S::Block,
    hi: &S::Block,
    chunks: usize,
) -> (S::Block, u64) {
    let (a, b, degenerate) = order(s, lo, hi, chunks);
    if degenerate == super::lanes_mask(S::LANES * chunks) {
        return noise(s, tables, &[*lo], chunks);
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
    let mut small = 0;
    for (k, o) in out.as_mut().iter_mut().enumerate().take(chunks) {
        let (ta, cell, b) = (sa.t.as_ref()[k], sa.cell.as_ref()[k], b.as_ref()[k]);
        let [g0, g1, g2] =
            [s.grad_chunk(table, &g[0], k), s.grad_chunk(table, &g[1], k), s.grad_chunk(table, &g[2], k)];
        // `b − cell` is `b`'s fraction whenever `b` is in the same cell (exact there, as in the
        // split), so the common case needs one split.
        let tb = b - cell;
        let within = s.lt(tb, one);
        small |= s.bits(s.lt(tb, two)) << (k * S::LANES);
        [*o] = pick!(
            s,
            within,
            {
                let m = mean::<S, Q>(s, ta, tb);
                [g0 * m.psi_lo + g1 * m.psi_hi]
            },
            {
                // One line crossed. `b − next` is `b`'s own fraction, exact, except when `tb`
                // rounded up to 1 from below: then it is a tiny negative, a piece of length 0.
                let la = one - ta;
                let lb = b - (cell + one);
                let lb = s.select(s.lt(lb, zero), zero, lb);
                let (ma, mb) = (mean::<S, Q>(s, ta, one), mean_from_zero::<S, Q>(s, lb));
                let sum = la * (g0 * ma.psi_lo + g1 * ma.psi_hi) + lb * (g1 * mb.psi_lo + g2 * mb.psi_hi);
                [sum / (la + lb)]
            }
        );
    }
    with_points(s, tables, &[*lo], (out, sa.ok & small), degenerate, chunks)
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
    let chunks = chunks.clamp(1, S::CHUNKS);
    if let ([lo], [hi], [grad]) = (lo.as_slice(), hi.as_slice(), tables.grad.as_slice()) {
        let tables = Tables { perm: tables.perm, grad: [*grad], fade: tables.fade };
        return match tables.fade {
            Fade::Quintic => box_mean1_with::<S, true>(s, &tables, lo, hi, chunks),
            Fade::Cubic => box_mean1_with::<S, false>(s, &tables, lo, hi, chunks),
        };
    }
    match tables.fade {
        Fade::Quintic => box_mean_with::<S, D, true>(s, tables, lo, hi, chunks),
        Fade::Cubic => box_mean_with::<S, D, false>(s, tables, lo, hi, chunks),
    }
}

#[inline(always)]
fn box_mean_with<S: Simd, const D: usize, const Q: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> (S::Block, u64) {
    let zero = s.block(s.splat(0.0));
    let mut degenerate = u64::MAX;
    let mut ok = u64::MAX;
    let mut axes: [AxisBlock<S, 3>; D] = core::array::from_fn(|_| AxisBlock {
        residue: s.u8_splat(0),
        points: 0,
        w: [zero; 3],
        psi: [zero; 3],
    });
    for (e, axis) in axes.iter_mut().enumerate() {
        let (a, b, deg) = order(s, &lo[e], &hi[e], chunks);
        degenerate &= deg;
        let axis_ok;
        (*axis, axis_ok) = small_axis::<S, Q>(s, &a, &b, chunks);
        ok &= axis_ok;
    }
    if degenerate == super::lanes_mask(S::LANES * chunks) {
        return noise(s, tables, lo, chunks);
    }
    if ok & !degenerate == 0 {
        // Nothing for the contraction (every box large, huge or non-finite).
        return with_points(s, tables, lo, (zero, 0), degenerate, chunks);
    }
    let value = match D {
        2 => contract::<S, D, 3, 9>(s, tables, &axes, chunks),
        3 => contract::<S, D, 3, 27>(s, tables, &axes, chunks),
        _ => contract::<S, D, 3, 81>(s, tables, &axes, chunks),
    };
    with_points(s, tables, lo, (value, ok), degenerate, chunks)
}

/// Replaces the elements whose bit is set in `degenerate` (every axis of the box of zero
/// width) by the point noise at `p`, bit for bit as the scalar core has it.
#[inline(always)]
fn with_points<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    p: &[S::Block; D],
    (mut value, ok): (S::Block, u64),
    degenerate: u64,
    chunks: usize,
) -> (S::Block, u64) {
    if degenerate == 0 {
        return (value, ok);
    }
    let (point, point_ok) = noise(s, tables, p, chunks);
    let mask = super::lanes_mask(S::LANES);
    for (k, (v, pv)) in value.as_mut().iter_mut().zip(point.as_ref()).enumerate() {
        let deg = (degenerate >> (k * S::LANES)) & mask;
        if deg != 0 {
            // Rebuild the lane mask from the bits (rare: zero-width boxes only).
            let m = s.lt(s.splat(0.0), lane_bits(s, deg));
            *v = s.select(m, *pv, *v);
        }
    }
    (value, (ok & !degenerate) | (point_ok & degenerate))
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

/// One axis `[a, b]` (`a ≤ b`) of a block of boxes, if it crosses at most one lattice line,
/// and the bit mask of the elements for which that holds and the split was exact.
///
/// Inside one cell it is the two corners' means over `[ta, tb]` (the point weights when
/// `a == b`); across one line, the pieces `[ta, 1]` and `[0, tb]` weighted by length, the
/// shared lattice point taking a share from each. An axis within one cell for every element
/// uses 2 points; otherwise 3, with zero weights at the third for the elements within one
/// cell (which adds exactly nothing: every row sum starts at `+0` and so is never `−0`).
#[inline(always)]
fn small_axis<S: Simd, const Q: bool>(
    s: S,
    a: &S::Block,
    b: &S::Block,
    chunks: usize,
) -> (AxisBlock<S, 3>, u64) {
    let (sa, sb) = (s.split(a, chunks), s.split(b, chunks));
    let (zero, one) = (s.splat(0.0), s.splat(1.0));
    let zeros = s.block(zero);
    let mut axis = AxisBlock { residue: sa.residue, points: 2, w: [zeros; 3], psi: [zeros; 3] };
    let (mut within, mut small) = (0, 0);
    for k in 0..chunks {
        let (ca, cb) = (sa.cell.as_ref()[k], sb.cell.as_ref()[k]);
        let (ta, tb) = (sa.t.as_ref()[k], sb.t.as_ref()[k]);
        let same = s.eq(ca, cb);
        within |= s.bits(same) << (k * S::LANES);
        small |= s.bits(same | s.eq(cb - ca, one)) << (k * S::LANES);
        let [w0, w1, w2, p0, p1, p2] = pick!(
            s,
            same,
            {
                let m =
                    pick!(s, s.eq(ta, tb), at::<S, Q>(s, ta).to_array(), mean::<S, Q>(s, ta, tb).to_array());
                let m = CornerWeights::from_array(m);
                [m.w_lo, m.w_hi, zero, m.psi_lo, m.psi_hi, zero]
            },
            {
                let (la, lb) = (one - ta, tb);
                let inv = one / (la + lb);
                let (fa, fb) = (la * inv, lb * inv);
                let (ma, mb) = (mean::<S, Q>(s, ta, one), mean_from_zero::<S, Q>(s, tb));
                [
                    fa * ma.w_lo,
                    fa * ma.w_hi + fb * mb.w_lo,
                    fb * mb.w_hi,
                    fa * ma.psi_lo,
                    fa * ma.psi_hi + fb * mb.psi_lo,
                    fb * mb.psi_hi,
                ]
            }
        );
        for (slot, v) in axis.w.iter_mut().zip([w0, w1, w2]) {
            let slot: &mut S::Block = slot;
            slot.as_mut()[k] = v;
        }
        for (slot, v) in axis.psi.iter_mut().zip([p0, p1, p2]) {
            let slot: &mut S::Block = slot;
            slot.as_mut()[k] = v;
        }
    }
    let all = super::lanes_mask(S::LANES * chunks);
    if within & all != all {
        axis.points = 3;
    }
    (axis, sa.ok & sb.ok & small)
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

/// The contraction for chunk `$k`, depth first: each level returns a row, for the axes below
/// it, `Σ g_j Π Ŵ` for every outer component `j` and the mixed sum `Σ_j g_j Ψ̂_j Π_{e≠j} Ŵ_e`,
/// `D` multiply-adds per lattice point, no division and no cancellation.
///
/// `$h` is the node's hash prefix. A one-chunk block (the scalar core) follows the hash chain
/// down the nest itself; wider blocks read the leaves computed once for all their chunks.
macro_rules! nest {
    // The innermost axis, straight from the leaves' gradients.
    ($s:ident, $tables:ident, $leaves:ident, $k:ident, $idx:expr, $h:expr, ($ax:expr, $e:literal)) => {{
        let mut row = [$s.splat(0.0); ROW];
        let mut lattice = $s.u8_add($h, $ax.residue);
        for (i, (w, psi)) in $ax.w.iter().zip(&$ax.psi).enumerate().take($ax.points) {
            let (w, psi) = (w.as_ref()[$k], psi.as_ref()[$k]);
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
                for (j, (g, table)) in leaf.iter().zip(&$tables.grad).enumerate() {
                    let g = $s.grad_chunk(table, g, $k);
                    if j < $e {
                        row[j] = row[j] + w * g;
                    } else if j == $e {
                        row[MIXED] = row[MIXED] + psi * g;
                    }
                }
            }
        }
        row
    }};
    ($s:ident, $tables:ident, $leaves:ident, $k:ident, $idx:expr, $h:expr, ($ax:expr, $e:literal) $(, ($rest:expr, $re:literal))+) => {{
        let mut row = [$s.splat(0.0); ROW];
        let mut lattice = $s.u8_add($h, $ax.residue);
        for (i, (w, psi)) in $ax.w.iter().zip(&$ax.psi).enumerate().take($ax.points) {
            let h = if S::CHUNKS == 1 { $s.lookup(&$tables.perm, lattice) } else { lattice };
            lattice = $s.u8_add(lattice, $s.u8_splat(1));
            let sub = nest!($s, $tables, $leaves, $k, $idx * N + i, h $(, ($rest, $re))+);
            let (w, psi) = (w.as_ref()[$k], psi.as_ref()[$k]);
            for j in 0..$e {
                row[j] = row[j] + w * sub[j];
            }
            row[MIXED] = row[MIXED] + (w * sub[MIXED] + psi * sub[$e]);
        }
        row
    }};
}

/// `Σ_L Σ_k g_k(L) Ψ̂_k(L_k) Π_{e≠k} Ŵ_e(L_e)` over the lattice points of the axes, `D` = 2
/// to 4, for every element of a block. `L` is the number of leaves, `N^D`.
#[inline(always)]
#[allow(clippy::reversed_empty_ranges)]
pub(crate) fn contract<S: Simd, const D: usize, const N: usize, const L: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: &[AxisBlock<S, N>; D],
    chunks: usize,
) -> S::Block {
    let mut leaves = [[S::GradBytes::default(); D]; L];
    let mut out = s.block(s.splat(0.0));
    let root = s.u8_splat(0);
    let wide = S::CHUNKS > 1;
    match axes.as_slice() {
        [x, y] => {
            if wide {
                leaves!(s, tables, leaves, 0, root, x, y);
            }
            for k in 0..chunks {
                out.as_mut()[k] = nest!(s, tables, leaves, k, 0, root, (x, 0), (y, 1))[MIXED];
            }
        }
        [x, y, z] => {
            if wide {
                leaves!(s, tables, leaves, 0, root, x, y, z);
            }
            for k in 0..chunks {
                out.as_mut()[k] = nest!(s, tables, leaves, k, 0, root, (x, 0), (y, 1), (z, 2))[MIXED];
            }
        }
        [x, y, z, w] => {
            if wide {
                leaves!(s, tables, leaves, 0, root, x, y, z, w);
            }
            for k in 0..chunks {
                out.as_mut()[k] = nest!(s, tables, leaves, k, 0, root, (x, 0), (y, 1), (z, 2), (w, 3))[MIXED];
            }
        }
        // 1D boxes have their own kernel (`box_mean1`, `sum::contract`).
        _ => {}
    }
    out
}
