//! The box mean as a contraction of per-axis weights with the lattice gradients:
//! `Σ_L Σ_k g_k(L) · Ψ̂_k(L_k) · Π_{e≠k} Ŵ_e(L_e)` (DESIGN.md §2).

use crate::axis::AxisWeights;

/// A dimension's gradient set, indexed by the final hash. Passed as a function item (a
/// zero-sized type), so every kernel is monomorphised with its gradients inlined.
pub(crate) trait Grad<const D: usize>: Fn(u8) -> [f64; D] + Copy {}
impl<const D: usize, F: Fn(u8) -> [f64; D] + Copy> Grad<D> for F {}

/// Widest table row: one pure-`Ŵ` sum per outer gradient component (≤ 3 in 4D, padded to
/// 4) plus the mixed sum in slot [`MIXED`].
pub(crate) const ROW: usize = 5;
pub(crate) const MIXED: usize = 4;
pub(crate) type Row = [f64; ROW];
type Table = [Row; 256];

/// Contracts the axes by whichever of the two strategies is cheaper for these sizes.
pub(crate) fn contract<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
) -> f64 {
    let direct = axes.iter().fold(D, |acc, a| acc.saturating_mul(a.len()));
    let tabled = axes.iter().enumerate().skip(1).fold(0usize, |acc, (e, a)| {
        acc.saturating_add(256 * (e + 1) * a.len())
    });
    if direct <= tabled {
        direct_sum(perm, axes, grad)
    } else {
        tabled_sum(perm, axes, grad)
    }
}

/// Nested loops over every combination of entries: cost `Π len`, best for small boxes.
pub(crate) fn direct_sum<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
) -> f64 {
    let mut acc = 0.0;
    walk(perm, axes, grad, 0, 0, 1.0, [0.0; D], &mut acc);
    acc
}

/// Depth-first over axes. `pure_w` is `Π Ŵ` of the axes so far and `mixed[k]` is
/// `Ψ̂_k Π_{e≠k} Ŵ_e` over them; at the leaf the gradient is dotted with `mixed`.
#[allow(clippy::too_many_arguments)]
fn walk<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
    depth: usize,
    hash: u8,
    pure_w: f64,
    mixed: [f64; D],
    acc: &mut f64,
) {
    let Some(axis) = axes.get(depth) else {
        let g = grad(hash);
        *acc += g.iter().zip(&mixed).map(|(g, m)| g * m).sum::<f64>();
        return;
    };
    axis.for_each(|e| {
        let next = perm[usize::from(hash.wrapping_add(e.residue))];
        let mut m = mixed;
        for v in m.iter_mut().take(depth) {
            *v *= e.w;
        }
        if let Some(v) = m.get_mut(depth) {
            *v = pure_w * e.psi;
        }
        walk(perm, axes, grad, depth + 1, next, pure_w * e.w, m, acc);
    });
}

/// Innermost axis first, one table row per hash prefix (256 of them): cost
/// `256 · Σ_{e≥1} len_e`, independent of the product of sizes. Row `A` at level `e` holds,
/// for the axes `e..D` below prefix `A`, the sums `Σ g_k Π Ŵ` for each outer component
/// `k < e` and the mixed sum `Σ_{k≥e} g_k Ψ̂_k Π_{j≠k} Ŵ_j`.
pub(crate) fn tabled_sum<const D: usize>(
    perm: &[u8; 256],
    axes: &[AxisWeights; D],
    grad: impl Grad<D>,
) -> f64 {
    // Level D: the gradients themselves, no mixed part yet.
    let leaf = |h: u8| {
        let mut row = [0.0; ROW];
        for (r, g) in row.iter_mut().zip(grad(h)) {
            *r = g;
        }
        row
    };
    let mut below: Table = [[0.0; ROW]; 256];
    for (e, axis) in axes.iter().enumerate().skip(1).rev() {
        let mut level: Table = [[0.0; ROW]; 256];
        for (prefix, row) in (0..=255u8).zip(level.iter_mut()) {
            axis.for_each(|en| {
                let h = perm[usize::from(prefix.wrapping_add(en.residue))];
                let sub = if e + 1 == D {
                    leaf(h)
                } else {
                    below[usize::from(h)]
                };
                for (r, s) in row.iter_mut().zip(&sub).take(e) {
                    *r += en.w * s;
                }
                row[MIXED] += en.w * sub[MIXED] + en.psi * sub[e];
            });
        }
        below = level;
    }
    let mut acc = 0.0;
    if let Some(first) = axes.first() {
        first.for_each(|en| {
            let h = perm[usize::from(en.residue)];
            let sub = if D == 1 {
                leaf(h)
            } else {
                below[usize::from(h)]
            };
            acc += en.w * sub[MIXED] + en.psi * sub[0];
        });
    }
    acc
}
