//! One axis of a block of small boxes: the interval put in order, split at the lattice, and
//! the mean weights `Ŵ`, `Ψ̂` (and, for gradients, their derivatives) of the at most 3 lattice
//! points it touches, when it crosses at most one lattice line (docs/MATH.md §3, §7).

use super::lanes::{Job, Simd, lanes_mask, pick};
use crate::fade::{
    CornerWeights, Curve, at, at_slope, mean, mean_from_zero, mean_slope, mean_slope_from_zero,
    mean_slope_to_one, mean_to_one,
};
use crate::lattice::split_block;

/// One axis of a block of boxes: up to `N` consecutive lattice points from `residue` (mod
/// 256), `points` of them used, with their mean weights per element.
#[derive(Clone, Copy)]
pub(crate) struct AxisBlock<S: Simd, const N: usize> {
    pub residue: S::U8,
    pub points: usize,
    pub w: [S::Block; N],
    pub psi: [S::Block; N],
}

impl<S: Simd, const N: usize> AxisBlock<S, N> {
    /// No points.
    #[inline(always)]
    pub(crate) fn empty(s: S) -> Self {
        let zero = s.block(s.splat(0.0));
        Self { residue: s.u8_splat(0), points: 0, w: [zero; N], psi: [zero; N] }
    }
}

/// Which elements of a block one axis holds.
#[derive(Clone, Copy)]
pub(crate) struct SmallAxis {
    /// Bit `i` set where element `i` crosses at most one lattice line and was split exactly.
    pub ok: u64,
    /// Bit `i` set where element `i`'s interval has zero width.
    pub degenerate: u64,
}

/// [`small_axis`] as a stage of its own ([`Simd::run`]): one copy per backend and gradient
/// count, shared by the box kernels of every dimension, rather than one per axis of each.
pub(crate) struct SmallAxisJob<'a, S: Simd, C, const G: usize> {
    pub c: C,
    pub lo: &'a S::Block,
    pub hi: &'a S::Block,
    pub chunks: usize,
    pub weights: &'a mut AxisBlock<S, 3>,
    /// Where `G > 0`, the weights' derivatives (none without gradients, so no block of them
    /// is made).
    pub slopes: Option<&'a mut AxisBlock<S, 3>>,
}

impl<S: Simd, C: Curve, const G: usize> Job<S> for SmallAxisJob<'_, S, C, G> {
    type Output = SmallAxis;
    #[inline(always)]
    fn run(self, s: S) -> SmallAxis {
        small_axis::<S, C, G>(s, self.c, self.lo, self.hi, self.chunks, self.weights, self.slopes)
    }
}

/// Each element's interval in order (`a ≤ b` where both are numbers; the scalar core's
/// `lo <= hi` test, so NaN keeps the swapped order) and the bit mask of degenerate ones.
#[inline(always)]
pub(crate) fn order<S: Simd>(s: S, lo: &S::Block, hi: &S::Block, chunks: usize) -> (S::Block, S::Block, u64) {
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

/// The interval between `lo` and `hi` (either order) of every element of a block, if it
/// crosses at most one lattice line: its weights into `axis`, with `G > 0` their derivatives
/// for a shift of the interval into `slope` (untouched otherwise, or where `None`).
///
/// Inside one cell it is the two corners' means over `[ta, tb]` (the point weights when
/// `a == b`); across one line, the pieces `[ta, 1]` and `[0, tb]` weighted by length, the
/// shared lattice point taking a share from each. The derivatives are the same means of the
/// weights' derivatives (`(w(b) − w(a)) / (b − a)` without the cancellation; the point
/// derivatives when `a == b`). An axis within one cell for every element uses 2 points;
/// otherwise 3, with zero weights at the third for the elements within one cell (which adds
/// exactly nothing: every row sum starts at `+0` and so is never `−0`).
#[inline(always)]
pub(crate) fn small_axis<S: Simd, C: Curve, const G: usize>(
    s: S,
    c: C,
    lo: &S::Block,
    hi: &S::Block,
    chunks: usize,
    axis: &mut AxisBlock<S, 3>,
    mut slope: Option<&mut AxisBlock<S, 3>>,
) -> SmallAxis {
    let (a, b, degenerate) = order(s, lo, hi, chunks);
    let (sa, sb) = (split_block(s, &a, chunks), split_block(s, &b, chunks));
    let (zero, one) = (s.splat(0.0), s.splat(1.0));
    (axis.residue, axis.points) = (sa.residue, 2);
    let (mut within, mut small) = (0, 0);
    for k in 0..chunks {
        let (ca, cb) = (sa.cell.as_ref()[k], sb.cell.as_ref()[k]);
        let same = s.eq(ca, cb);
        within |= s.bits(same) << (k * S::LANES);
        small |= s.bits(same | s.eq(cb - ca, one)) << (k * S::LANES);
    }
    let ok = sa.ok & sb.ok & small;
    if ok == 0 {
        // Every element crosses two lines or more (or is huge): no weights are read.
        return SmallAxis { ok, degenerate };
    }
    for k in 0..chunks {
        let (ca, cb) = (sa.cell.as_ref()[k], sb.cell.as_ref()[k]);
        let (ta, tb) = (sa.t.as_ref()[k], sb.t.as_ref()[k]);
        let same = s.eq(ca, cb);
        let weights = pick!(
            s,
            same,
            in_cell(zero, pick!(s, s.eq(ta, tb), at(s, c, ta).to_array(), mean(s, c, ta, tb).to_array())),
            {
                let (ma, mb) = (mean_to_one(s, c, ta), mean_from_zero(s, c, tb));
                across_line(s, ta, tb, ma, mb)
            }
        );
        put_weights(axis, k, weights);
        if G > 0
            && let Some(slope) = slope.as_deref_mut()
        {
            let slopes = pick!(
                s,
                same,
                in_cell(
                    zero,
                    pick!(
                        s,
                        s.eq(ta, tb),
                        at_slope(s, c, ta).to_array(),
                        mean_slope(s, c, ta, tb).to_array()
                    )
                ),
                {
                    let (ma, mb) = (mean_slope_to_one(s, c, ta), mean_slope_from_zero(s, c, tb));
                    across_line(s, ta, tb, ma, mb)
                }
            );
            put_weights(slope, k, slopes);
        }
    }
    let all = lanes_mask(S::LANES * chunks);
    if within & all != all {
        axis.points = 3;
    }
    if G > 0
        && let Some(slope) = slope
    {
        (slope.residue, slope.points) = (axis.residue, axis.points);
    }
    SmallAxis { ok, degenerate }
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
