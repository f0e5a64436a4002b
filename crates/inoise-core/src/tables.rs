//! Prefix sums of 2D gradients along the hash sequence, so a run of interior lattice points
//! of any length costs O(1) and a 2D box of any size costs O(1) (docs/MATH.md §5).
//!
//! Gradient components in 2D are `±1` and `±½`, so twice them are small integers and every
//! sum here is an exact integer (`|sum| ≤ 512`, an `i16`). Over a whole period each sum is 0
//! (`grad.rs`), so the tables need only positions `0..256` and windows may wrap freely.

use crate::axis::AxisWeights;
use crate::grad::grad2;
use crate::prefix::{Row, Rows, fill_row, fill_row_at, fill_rows, window};

/// `s0[r] = Σ_{i<r} 2·g₀(P[i])`, one entry per residue.
pub(crate) type Prefix0 = Row;
/// `t1[y][r] = Σ_{x<r} 2·g₁(P[(P[x] + y) mod 256])`: 128 KiB.
pub(crate) type Prefix1 = Rows;

/// `points[i] = (Σ_{j<i} g₀(P[j]), g₀(P[i]), g₁(P[i]))` for `i = P[x] + y`: the prefix sum of
/// a column `x` up to row `y` and the gradient of lattice point `(x, y)`, the three things the
/// texel grids' corner values read there, in one entry (6 KiB).
pub(crate) type Points2 = [[f64; 3]; 256];

/// A view of the tables of one permutation, wherever they live (read-only data for the
/// reference permutation, the heap for [`crate::TabledPerlin`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tables2<'a> {
    s0: &'a Prefix0,
    t1: &'a Prefix1,
    /// The reference permutation's only: the texel grids, its one reader, take the reference
    /// tables alone.
    points: Option<&'a Points2>,
}

/// Twice component `k` of each 2D gradient, as an integer (components are ±1 and ±½).
const fn twice(k: usize) -> [i16; 256] {
    let mut comp = [0; 256];
    let mut h = 0;
    while h < 256 {
        #[allow(clippy::cast_possible_truncation)]
        let g = grad2(h as u8)[k];
        comp[h] = if g == 1.0 {
            2
        } else if g == 0.5 {
            1
        } else if g == -0.5 {
            -1
        } else {
            -2
        };
        h += 1;
    }
    comp
}

const TWICE: [[i16; 256]; 2] = [twice(0), twice(1)];

/// Fills `s0` for `perm` (`const`, so the reference table costs nothing at run time).
pub(crate) const fn fill_prefix0(perm: &[u8; 256], s0: &mut Prefix0) {
    fill_row(perm, &TWICE[0], s0);
}

/// Fills `points` for `perm` from its filled `s0`.
#[cfg(feature = "tables")]
const fn fill_points2(perm: &[u8; 256], s0: &Prefix0, points: &mut Points2) {
    let mut i = 0;
    while i < 256 {
        let g = grad2(perm[i]);
        points[i] = [0.5 * s0[i] as f64, g[0], g[1]];
        i += 1;
    }
}

/// Fills row `y` of `t1` for `perm` alone (for a permutation without tables, the rows it
/// needs).
pub(crate) const fn fill_prefix1_row(perm: &[u8; 256], y: u8, row: &mut Row) {
    fill_row_at(perm, &TWICE[1], y, row);
}

/// Fills `t1` for `perm` in place.
pub(crate) const fn fill_prefix1(perm: &[u8; 256], t1: &mut Prefix1) {
    fill_rows(perm, &TWICE[1], t1);
}

impl<'a> Tables2<'a> {
    /// The view of filled tables.
    pub(crate) const fn new(s0: &'a Prefix0, t1: &'a Prefix1, points: Option<&'a Points2>) -> Self {
        Self { s0, t1, points }
    }

    /// `Σ_{j<len} g₀(P[start + j])`, cyclic.
    #[inline(always)]
    pub(crate) fn run0(self, start: u8, len: u8) -> f64 {
        0.5 * f64::from(window(self.s0, start, len))
    }

    /// `Σ_{j<len} g₁(P[(P[start + j] + y) mod 256])`, cyclic.
    #[inline(always)]
    pub(crate) fn run1(self, y: u8, start: u8, len: u8) -> f64 {
        0.5 * f64::from(window(&self.t1[usize::from(y)], start, len))
    }

    /// The [`Points2`] table, where these tables have one.
    #[inline(always)]
    pub(crate) fn points(self) -> Option<&'a Points2> {
        self.points
    }

    /// `Σ_{x<r} g₁(P[(P[x] + y) mod 256])`: a run from 0, where [`Self::run1`] is the
    /// difference of two.
    #[inline(always)]
    pub(crate) fn prefix1(self, y: u8, r: u8) -> f64 {
        0.5 * f64::from(self.t1[usize::from(y)][usize::from(r)])
    }
}

#[cfg(feature = "tables")]
mod reference {
    use super::{Points2, Prefix0, Prefix1, fill_points2, fill_prefix0, fill_prefix1};
    use crate::perm::REFERENCE_PERMUTATION;

    pub(super) static S0: Prefix0 = {
        let mut s0 = [0; 256];
        fill_prefix0(&REFERENCE_PERMUTATION, &mut s0);
        s0
    };

    pub(super) static POINTS: Points2 = {
        let mut points = [[0.0; 3]; 256];
        fill_points2(&REFERENCE_PERMUTATION, &S0, &mut points);
        points
    };

    // Only ever evaluated at compile time, into a static: the large local never hits a stack.
    #[allow(clippy::large_stack_arrays)]
    pub(super) static T1: Prefix1 = {
        let mut t1 = [[0; 256]; 256];
        fill_prefix1(&REFERENCE_PERMUTATION, &mut t1);
        t1
    };
}

/// The tables of [`crate::REFERENCE_PERMUTATION`], built at compile time.
#[cfg(feature = "tables")]
pub(crate) const REFERENCE_TABLES2: Tables2<'static> =
    Tables2::new(&reference::S0, &reference::T1, Some(&reference::POINTS));

/// The 2D box mean from its two axes in O(1), with `perm` the permutation `tables` was built
/// for: `Σ_{x,y} g₀(H) Ψ̂x Ŵy + g₁(H) Ŵx Ψ̂y`, `H = P[(P[x] + y) mod 256]`, where `Ψ̂` is
/// non-zero only at the (≤ 4) edge points of each axis and each axis's interior run is one
/// table window.
pub(crate) fn box_mean2(perm: &[u8; 256], tables: Tables2<'_>, x: &AxisWeights, y: &AxisWeights) -> f64 {
    let hash = |a: u8, b: u8| perm[usize::from(perm[usize::from(a)].wrapping_add(b))];
    let (run_x, run_y) = (x.run(), y.run());
    let mut sum = 0.0;
    // g₀ terms: x at its edges, y over edges and run.
    for ex in x.edges() {
        let mut inner = 0.0;
        for ey in y.edges() {
            inner += ey.w * grad2(hash(ex.residue, ey.residue))[0];
        }
        let base = perm[usize::from(ex.residue)].wrapping_add(run_y.start);
        inner += run_y.weight * tables.run0(base, run_y.len);
        sum += ex.psi * inner;
    }
    // g₁ terms: y at its edges, x over edges and run.
    for ey in y.edges() {
        let mut inner = 0.0;
        for ex in x.edges() {
            inner += ex.w * grad2(hash(ex.residue, ey.residue))[1];
        }
        inner += run_x.weight * tables.run1(ey.residue, run_x.start, run_x.len);
        sum += ey.psi * inner;
    }
    sum
}

#[cfg(all(test, feature = "tables"))]
mod tests {
    use super::*;

    #[test]
    fn windows_match_direct_sums() {
        let perm = &crate::perm::REFERENCE_PERMUTATION;
        let t = REFERENCE_TABLES2;
        for (start, len) in [(0u8, 0u8), (0, 255), (17, 40), (250, 20), (255, 255), (128, 1)] {
            let mut direct0 = 0.0;
            let mut direct1 = [0.0; 3];
            for j in 0..len {
                let i = start.wrapping_add(j);
                direct0 += grad2(perm[usize::from(i)])[0];
                for (d, y) in direct1.iter_mut().zip([0u8, 77, 255]) {
                    *d += grad2(perm[usize::from(perm[usize::from(i)].wrapping_add(y))])[1];
                }
            }
            assert_eq!(t.run0(start, len), direct0, "run0({start}, {len})");
            for (d, y) in direct1.iter().zip([0u8, 77, 255]) {
                assert_eq!(t.run1(y, start, len), *d, "run1({y}, {start}, {len})");
            }
        }
    }
}
