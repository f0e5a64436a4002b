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
pub(crate) fn contract<const D: usize>(perm: &[u8; 256], axes: &[AxisWeights; D], grad: impl Grad<D>) -> f64 {
    let direct = axes.iter().fold(D, |acc, a| acc.saturating_mul(a.len()));
    // Per table level: 256 rows of (≤ 4 edges + 1 window), plus a 256-row prefix sum.
    let windowed = 256 * 7 * D * D;
    if direct <= windowed {
        direct_sum(perm, axes, grad)
    } else {
        windowed_sum(perm, axes, grad)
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

/// The sum over a run of `len` consecutive positions from `start` (cyclic, mod 256) of a
/// sequence whose prefix sums are `prefix` (`prefix[i] = Σ_{j<i} q_j`, 257 rows).
#[inline(always)]
fn window(prefix: &[Row; 257], start: u8, len: u8) -> Row {
    let (s, l) = (usize::from(start), usize::from(len));
    let mut out = [0.0; ROW];
    for (k, o) in out.iter_mut().enumerate() {
        let at = |i: usize| prefix.get(i).map_or(0.0, |r| r[k]);
        *o = if s + l <= 256 { at(s + l) - at(s) } else { at(256) - at(s) + at(s + l - 256) };
    }
    out
}

/// Innermost axis first, one table row per hash prefix (256 of them). Row `A` at level `e`
/// holds, for the axes `e..D` below prefix `A`, the sums `Σ g_k Π Ŵ` for each outer component
/// `k < e` and the mixed sum `Σ_{k≥e} g_k Ψ̂_k Π_{j≠k} Ŵ_j`.
///
/// An axis's interior run needs the rows below at `P[A + start + j]` for `j < len`: prefix
/// sums of the rows below in the order `P[0], P[1], …` make that one window, so each level
/// costs 256 rows of (edges + 1 window) whatever the box: the cost of any box is bounded by
/// a constant, about `256 · 7 · D²` operations.
pub(crate) fn windowed_sum<const D: usize>(perm: &[u8; 256], axes: &[AxisWeights; D], grad: impl Grad<D>) -> f64 {
    // Level D: the gradients themselves, no mixed part yet.
    let leaf = |h: u8| {
        let mut row = [0.0; ROW];
        for (r, g) in row.iter_mut().zip(grad(h)) {
            *r = g;
        }
        row
    };
    let mut below: Table = [[0.0; ROW]; 256];
    let mut prefix: [Row; 257] = [[0.0; ROW]; 257];
    // Row `A` of level `e` (only components `k < e` and the mixed one are kept).
    let level_row = |axis: &AxisWeights, e: usize, a: u8, below: &Table, prefix: &[Row; 257]| {
        let sub = |h: u8| if e + 1 == D { leaf(h) } else { below[usize::from(h)] };
        let mut row = [0.0; ROW];
        for en in axis.edges() {
            let s = sub(perm[usize::from(a.wrapping_add(en.residue))]);
            for (r, v) in row.iter_mut().zip(&s).take(e) {
                *r += en.w * v;
            }
            row[MIXED] += en.w * s[MIXED] + en.psi * s[e];
        }
        let run = axis.run();
        if run.len > 0 {
            let s = window(prefix, a.wrapping_add(run.start), run.len);
            for (r, v) in row.iter_mut().zip(&s).take(e) {
                *r += run.weight * v;
            }
            row[MIXED] += run.weight * s[MIXED];
        }
        row
    };
    for (e, axis) in axes.iter().enumerate().rev() {
        // Prefix sums of the rows below, in hash order P[0], P[1], ….
        let mut acc = [0.0; ROW];
        for (i, p) in prefix.iter_mut().enumerate() {
            *p = acc;
            if let Some(&h) = perm.get(i) {
                let r = if e + 1 == D { leaf(h) } else { below[usize::from(h)] };
                for (a, v) in acc.iter_mut().zip(&r) {
                    *a += v;
                }
            }
        }
        if e == 0 {
            return level_row(axis, 0, 0, &below, &prefix)[MIXED];
        }
        let mut level: Table = [[0.0; ROW]; 256];
        for (a, row) in (0..=255u8).zip(level.iter_mut()) {
            *row = level_row(axis, e, a, &below, &prefix);
        }
        below = level;
    }
    0.0
}
