//! Point noise: the sum over the 2^D corners of the cell containing the point.

use crate::fade::Fade;
use crate::lattice::split;
use crate::sum::Grad;

/// `n(p) = Σ_corners g(L)·(p − L) · Π_e w(p_e − L_e)` over the cell's 2^D corners.
///
/// The corner loops have constant bounds, so they unroll and shared hash prefixes are
/// loaded once. Non-finite coordinates give a NaN fraction, hence a NaN result.
#[inline(always)]
pub(crate) fn noise<const D: usize>(perm: &[u8; 256], fade: Fade, p: [f64; D], grad: Grad<D>) -> f64 {
    let cells = p.map(split);
    let weights = cells.map(|c| fade.at(c.t));
    let mut sum = 0.0;
    for corner in 0..(1usize << D) {
        let mut h = 0u8;
        let mut weight = 1.0;
        let mut offset = [0.0; D];
        for (e, (cell, w)) in cells.iter().zip(&weights).enumerate() {
            let high = (corner >> e) & 1 == 1;
            let lattice = cell.residue.wrapping_add(u8::from(high));
            h = perm[usize::from(h.wrapping_add(lattice))];
            if high {
                weight *= w.w_hi;
                offset[e] = cell.t - 1.0;
            } else {
                weight *= w.w_lo;
                offset[e] = cell.t;
            }
        }
        let g = grad(h);
        let dot: f64 = g.iter().zip(&offset).map(|(g, d)| g * d).sum();
        sum += weight * dot;
    }
    sum
}
