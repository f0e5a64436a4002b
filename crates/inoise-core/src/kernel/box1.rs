//! The 1D box mean over a block: `Σ g Ψ̂` alone (no weights to carry), over the 2 lattice
//! points of a cell or 3 across one line; a box within one cell needs one split.

use super::lanes::{Simd, lanes_mask, pick};
use super::output::Evaluated;
use super::small_axis::order;
use super::tables::Tables;
use crate::fade::{
    Curve, mean, mean_from_zero, mean_slope, mean_slope_from_zero, mean_slope_to_one, mean_to_one,
};
use crate::lattice::split_block;

/// The 1D box mean of every element of a block, with `G = 1` also its derivative for a shift
/// of the interval, `Σ g Ψ̂′` with the means of the weights' derivatives. Intervals of zero
/// width are left to the caller (`degenerate`), as are those crossing two or more lattice
/// lines and huge or non-finite ones.
#[inline(always)]
pub(crate) fn box_mean1<S: Simd, C: Curve, const G: usize>(
    s: S,
    c: C,
    tables: &Tables<'_, S, 1>,
    lo: &S::Block,
    hi: &S::Block,
    chunks: usize,
) -> Evaluated<S, G> {
    let (a, b, degenerate) = order(s, lo, hi, chunks);
    if degenerate == lanes_mask(S::LANES * chunks) {
        return Evaluated::none(s, degenerate);
    }
    let sa = split_block(s, &a, chunks);
    let table = &tables.grad[0];
    let mut g = [S::GradBytes::default(); 3];
    let mut lattice = sa.residue;
    for gi in &mut g {
        *gi = s.grad_lookup(table, s.lookup(&tables.perm, lattice));
        lattice = s.u8_add(lattice, s.u8_splat(1));
    }
    let (zero, one, two) = (s.splat(0.0), s.splat(1.0), s.splat(2.0));
    let mut out = Evaluated::none(s, degenerate);
    let mut small = 0;
    for k in 0..chunks {
        let (ta, cell, b) = (sa.t.as_ref()[k], sa.cell.as_ref()[k], b.as_ref()[k]);
        let [g0, g1, g2] = g.each_ref().map(|gi| s.grad_chunk(table, gi, k, crate::grad::integers::<1>(0)));
        // `b − cell` is `b`'s fraction whenever `b` is in the same cell (exact there, as in the
        // split), so the common case needs one split.
        let tb = b - cell;
        let within = s.lt(tb, one);
        small |= s.bits(s.lt(tb, two)) << (k * S::LANES);
        let [v, d] = pick!(
            s,
            within,
            {
                let m = mean(s, c, ta, tb);
                let d = if G > 0 {
                    let m = mean_slope(s, c, ta, tb);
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
                let (ma, mb) = (mean_to_one(s, c, ta), mean_from_zero(s, c, lb));
                let sum = la * (g0 * ma.psi_lo + g1 * ma.psi_hi) + lb * (g1 * mb.psi_lo + g2 * mb.psi_hi);
                let d = if G > 0 {
                    let (ma, mb) = (mean_slope_to_one(s, c, ta), mean_slope_from_zero(s, c, lb));
                    (la * (g0 * ma.psi_lo + g1 * ma.psi_hi) + lb * (g1 * mb.psi_lo + g2 * mb.psi_hi))
                        / (la + lb)
                } else {
                    zero
                };
                [sum / (la + lb), d]
            }
        );
        out.value.as_mut()[k] = v;
        if let Some(slope) = out.grad.first_mut() {
            slope.as_mut()[k] = d;
        }
    }
    out.computed = sa.ok & small & !degenerate & lanes_mask(S::LANES * chunks);
    out
}
