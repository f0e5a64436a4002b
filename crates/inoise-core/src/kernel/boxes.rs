//! Box means over a block, for boxes crossing at most one lattice line per axis (most pixel
//! footprints): per-axis mean weights `Ŵ`, `Ψ̂` of the (at most 3) lattice points each axis
//! touches (`small_axis.rs`), then the contraction (`contract.rs`; 1D: `box1.rs`).

use super::box1::box_mean1;
use super::contract::contract;
use super::lanes::{Simd, lanes_mask};
use super::output::Evaluated;
use super::small_axis::{AxisBlock, SmallAxisJob};
use super::tables::Tables;
use crate::fade::Curve;

/// The mean of the noise of dimension `D` over the box between `lo` and `hi` (either order
/// per axis) for every element of a block, with `G = D` also its gradient: the derivative of
/// the mean for a shift of the box along each axis, `∂/∂t mean over [lo + t·e, hi + t·e]` at
/// `t = 0` (for an axis of zero width, the derivative of the lower-dimensional mean along it).
///
/// Computed here: boxes crossing at most one lattice line per axis with `|x| < 2^51`
/// everywhere. The others are for the scalar core: larger, huge or non-finite boxes, and those
/// of zero width on every axis (`degenerate`), whose mean is the point value, bit for bit as
/// [`noise`](super::noise) gives it.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::{self, Scalar, Tables};
/// let n = inoise::Perlin::classic();
/// let t = Tables::<Scalar, 3>::new(Scalar, n.permutation(), n.fade());
/// let r = kernel::box_mean::<_, 3, 0>(Scalar, &t, &[[0.1], [0.2], [0.3]], &[[0.6], [1.5], [0.3]], 1);
/// assert_eq!((r.value[0], r.computed), (n.inoise3([0.1, 0.2, 0.3], [0.6, 1.5, 0.3]), 1));
/// let r = kernel::box_mean::<_, 2, 2>(Scalar, &Tables::new(Scalar, n.permutation(), n.fade()), &[[0.1], [0.2]], &[[0.6], [0.5]], 1);
/// assert_eq!([r.grad[0][0], r.grad[1][0]], n.inoise2_deriv([0.1, 0.2], [0.6, 0.5]).1);
/// let r = kernel::box_mean::<_, 1, 0>(Scalar, &Tables::new(Scalar, n.permutation(), n.fade()), &[[0.5]], &[[0.5]], 1);
/// assert_eq!((r.computed, r.degenerate), (0, 1));
/// ```
#[inline(always)]
pub fn box_mean<S: Simd, const D: usize, const G: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    box_mean_with(s, tables.fade, tables, lo, hi, chunks)
}

/// [`box_mean`] on the fade `c` (a compile-time choice for the scalar core).
#[inline(always)]
pub(crate) fn box_mean_with<S: Simd, C: Curve, const D: usize, const G: usize>(
    s: S,
    c: C,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    const { assert!(G == 0 || G == D, "gradients: none or one per axis") };
    let chunks = chunks.clamp(1, S::CHUNKS);
    match D {
        1 => one_axis(s, c, tables, lo, hi, chunks),
        _ => axes::<S, C, D, G>(s, c, tables, lo, hi, chunks),
    }
}

/// [`box_mean1`] on the one axis of a 1D box.
#[inline(always)]
fn one_axis<S: Simd, C: Curve, const D: usize, const G: usize>(
    s: S,
    c: C,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    let (Some(lo), Some(hi), Some(&grad)) = (lo.first(), hi.first(), tables.grad.first()) else {
        return Evaluated::none(s, 0);
    };
    let tables = Tables { perm: tables.perm, raw: tables.raw, grad: [grad], fade: tables.fade };
    let r = box_mean1::<S, C, 1>(s, c, &tables, lo, hi, chunks);
    let [slope] = r.grad;
    Evaluated { value: r.value, grad: [slope; G], computed: r.computed, degenerate: r.degenerate }
}

/// 2D to 4D: every axis's weights, then the contraction.
#[inline(always)]
fn axes<S: Simd, C: Curve, const D: usize, const G: usize>(
    s: S,
    c: C,
    tables: &Tables<'_, S, D>,
    lo: &[S::Block; D],
    hi: &[S::Block; D],
    chunks: usize,
) -> Evaluated<S, G> {
    let (mut degenerate, mut ok) = (u64::MAX, u64::MAX);
    // Without gradients there are no slopes to keep: `G = 0` blocks of them.
    let (mut axes, mut slopes) = ([AxisBlock::empty(s); D], [AxisBlock::empty(s); G]);
    let mut slots = slopes.iter_mut();
    for ((l, h), weights) in lo.iter().zip(hi).zip(&mut axes) {
        let slopes = slots.next();
        let a = s.run(SmallAxisJob::<S, C, G> { c, lo: l, hi: h, chunks, weights, slopes });
        degenerate &= a.degenerate;
        ok &= a.ok;
        if ok == 0 {
            // No element left for the contraction; none of them is a degenerate box the point
            // kernel could take either (those have every axis within a cell), so the rest is for
            // the scalar core. The scalar core itself stops at its first large axis here.
            return Evaluated::none(s, 0);
        }
    }
    let all = lanes_mask(S::LANES * chunks);
    let computed = ok & !degenerate & all;
    if computed == 0 {
        // Nothing for the contraction (every box degenerate, large, huge or non-finite).
        return Evaluated::none(s, degenerate & all);
    }
    // Without gradients the slopes are not read: the weights stand in.
    let sl = <&[AxisBlock<S, 3>; D]>::try_from(slopes.as_slice()).unwrap_or(&axes);
    let (value, grad) = match D {
        2 => contract::<S, D, 3, 9, G>(s, tables, &axes, sl, chunks),
        3 => contract::<S, D, 3, 27, G>(s, tables, &axes, sl, chunks),
        _ => contract::<S, D, 3, 81, G>(s, tables, &axes, sl, chunks),
    };
    let mut g = [value; G];
    for (o, ge) in g.iter_mut().zip(grad) {
        *o = ge;
    }
    Evaluated { value, grad: g, computed, degenerate: degenerate & all }
}
