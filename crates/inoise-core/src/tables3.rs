//! 3D boxes in O(n): prefix sums of 3D gradient components (compile-time for the reference
//! permutation with feature `tables`, on the heap for `TabledPerlin`), so the two inner axes
//! of a box cost O(1) per outer lattice point, and a box spanning `n` cells on its first axis
//! costs O(min(n, 256)) (docs/MATH.md §5).
//!
//! With `H = P[P[P[x] + y] + z]` and, per axis, boundary points `E` (weights `Ŵ`, `Ψ̂`) and an
//! interior run `R` (weight `Ŵ_R`, `Ψ̂ = 0`), the mean is
//! `Σ_x Ψ̂x·A0(P[x]) + Ŵx·(A1 + A2)(P[x])` where, for `c = P[x]`,
//! `A0 = Σ_{y,z} Ŵy Ŵz g₀`, `A1 = Σ_{y∈E} Ψ̂y Σ_z Ŵz g₁`, `A2 = Σ_y Ŵy Σ_{z∈E} Ψ̂z g₂`. A run of
//! `z` is a window of `S_k[r] = Σ_{i<r} g_k(P[i])` at `P[c + y]`; a run of `y` at fixed `z` is
//! a window of `T_k[z][r] = Σ_{j<r} g_k(P[(P[j] + z) mod 256])` at `c`. Only boundary `x` need
//! `A0` (interior ones have `Ψ̂x = 0`); its run-by-run term loops over the `y` run.
//!
//! Components are ±1 or 0, so every entry is an exact integer (`|T| ≤ 256`, an `i16`), and
//! each sums to zero over a whole period (`grad.rs`), so windows wrap freely. 257 KiB.

use crate::axis::{AxisWeights, Run, Weight};
use crate::grad::grad3;
use crate::prefix::{Row, Rows, fill_row, fill_rows, window};

/// `S_k[r]` for `k = 0, 1`.
pub(crate) type Outer = [Row; 2];
/// `T_k[z][r]` for one component `k`: 128 KiB.
pub(crate) type Inner2 = Rows;

/// The tables of one permutation, wherever they live (read-only data for the reference
/// permutation, the heap for `TabledPerlin`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tables3<'a> {
    perm: &'a [u8; 256],
    s: &'a Outer,
    t0: &'a Inner2,
    t2: &'a Inner2,
}

impl<'a> Tables3<'a> {
    /// The view of filled tables for `perm`.
    pub(crate) const fn new(perm: &'a [u8; 256], s: &'a Outer, t0: &'a Inner2, t2: &'a Inner2) -> Self {
        Self { perm, s, t0, t2 }
    }
}

/// Component `k` of each 3D gradient (±1 or 0) as an integer.
const fn unit(k: usize) -> [i16; 256] {
    let mut comp = [0; 256];
    let mut h = 0;
    while h < 256 {
        #[allow(clippy::cast_possible_truncation)]
        let g = grad3(h as u8)[k];
        comp[h] = if g > 0.0 {
            1
        } else if g < 0.0 {
            -1
        } else {
            0
        };
        h += 1;
    }
    comp
}

const UNIT: [[i16; 256]; 3] = [unit(0), unit(1), unit(2)];

/// Fills `S_0`, `S_1` for `perm`.
pub(crate) const fn fill_outer(perm: &[u8; 256], s: &mut Outer) {
    fill_row(perm, &UNIT[0], &mut s[0]);
    fill_row(perm, &UNIT[1], &mut s[1]);
}

/// Fills `T_k` for `perm` in place.
pub(crate) const fn fill_inner(perm: &[u8; 256], k: usize, t: &mut Inner2) {
    fill_rows(perm, &UNIT[k], t);
}

#[cfg(feature = "tables")]
mod reference {
    use super::{Inner2, Outer, fill_inner, fill_outer};
    use crate::perm::REFERENCE_PERMUTATION;

    pub(super) static S: Outer = {
        let mut s = [[0; 256]; 2];
        fill_outer(&REFERENCE_PERMUTATION, &mut s);
        s
    };

    // Only ever evaluated at compile time, into statics: the large locals never hit a stack.
    #[allow(clippy::large_stack_arrays)]
    pub(super) static T0: Inner2 = {
        let mut t = [[0; 256]; 256];
        fill_inner(&REFERENCE_PERMUTATION, 0, &mut t);
        t
    };

    #[allow(clippy::large_stack_arrays)]
    pub(super) static T2: Inner2 = {
        let mut t = [[0; 256]; 256];
        fill_inner(&REFERENCE_PERMUTATION, 2, &mut t);
        t
    };
}

/// The tables of [`crate::REFERENCE_PERMUTATION`], built at compile time.
#[cfg(feature = "tables")]
pub(crate) const REFERENCE_TABLES3: Tables3<'static> =
    Tables3::new(&crate::perm::REFERENCE_PERMUTATION, &reference::S, &reference::T0, &reference::T2);

impl Tables3<'_> {
    /// `Σ_{j<len} g_k(P[start + j])`, cyclic.
    #[inline(always)]
    fn s_window(&self, k: usize, start: u8, len: u8) -> f64 {
        f64::from(window(&self.s[k & 1], start, len))
    }

    #[inline(always)]
    fn p(&self, i: u8) -> u8 {
        self.perm[usize::from(i)]
    }
}

/// `Σ_{j<len} g_k(P[(P[start + j] + z) mod 256])`, cyclic.
#[inline(always)]
fn t_window(t: &Inner2, z: u8, start: u8, len: u8) -> f64 {
    f64::from(window(&t[usize::from(z)], start, len))
}

/// Rough cost of [`box_mean3`] in the unit of `sum::contract`'s estimates.
pub(crate) fn cost(x: &AxisWeights, y: &AxisWeights, z: &AxisWeights) -> usize {
    let (ey, ez) = (y.edges().len(), z.edges().len());
    let per_x = 10 * ey * ez + 6 * (ey + ez) + 8;
    x.len() * per_x + x.edges().len() * 6 * usize::from(y.run().len)
}

/// The weights of the two inner axes, shared by every outer lattice point.
struct Inner<'a> {
    tables: Tables3<'a>,
    ey: &'a [Weight],
    ry: Run,
    ez: &'a [Weight],
    rz: Run,
}

impl Inner<'_> {
    /// `A1 + A2` at `c = P[x]`: all an interior `x` needs.
    #[inline(always)]
    fn a12(&self, c: u8) -> f64 {
        let mut sum = 0.0;
        for ey in self.ey {
            let q = self.tables.p(c.wrapping_add(ey.residue));
            for ez in self.ez {
                let g = grad3(self.tables.p(q.wrapping_add(ez.residue)));
                sum += ey.psi * ez.w * g[1] + ey.w * ez.psi * g[2];
            }
            if self.rz.len > 0 {
                sum += ey.psi
                    * self.rz.weight
                    * self.tables.s_window(1, q.wrapping_add(self.rz.start), self.rz.len);
            }
        }
        if self.ry.len > 0 {
            let start = c.wrapping_add(self.ry.start);
            for ez in self.ez {
                sum += self.ry.weight * ez.psi * t_window(self.tables.t2, ez.residue, start, self.ry.len);
            }
        }
        sum
    }

    /// `A0` at `c = P[x]`, for the boundary `x`.
    #[inline(always)]
    fn a0(&self, c: u8) -> f64 {
        let mut sum = 0.0;
        for ey in self.ey {
            let q = self.tables.p(c.wrapping_add(ey.residue));
            for ez in self.ez {
                sum += ey.w * ez.w * grad3(self.tables.p(q.wrapping_add(ez.residue)))[0];
            }
            if self.rz.len > 0 {
                sum += ey.w
                    * self.rz.weight
                    * self.tables.s_window(0, q.wrapping_add(self.rz.start), self.rz.len);
            }
        }
        if self.ry.len > 0 {
            let start = c.wrapping_add(self.ry.start);
            for ez in self.ez {
                sum += self.ry.weight * ez.w * t_window(self.tables.t0, ez.residue, start, self.ry.len);
            }
            if self.rz.len > 0 {
                // Run × run: one `S` window per `y` of the run.
                let mut runs = 0.0;
                let mut y = start;
                for _ in 0..self.ry.len {
                    let q = self.tables.p(y);
                    runs += self.tables.s_window(0, q.wrapping_add(self.rz.start), self.rz.len);
                    y = y.wrapping_add(1);
                }
                sum += self.ry.weight * self.rz.weight * runs;
            }
        }
        sum
    }
}

/// The 3D box mean from its three axes, with `tables` built for the field's permutation, in
/// O(len(x) · (edges(y)·edges(z))) plus O(len(y)) per boundary `x`.
pub(crate) fn box_mean3(tables: Tables3<'_>, x: &AxisWeights, y: &AxisWeights, z: &AxisWeights) -> f64 {
    let inner = Inner { tables, ey: y.edges(), ry: y.run(), ez: z.edges(), rz: z.run() };
    let mut sum = 0.0;
    for ex in x.edges() {
        let c = tables.p(ex.residue);
        sum += ex.psi * inner.a0(c) + ex.w * inner.a12(c);
    }
    let rx = x.run();
    if rx.len > 0 {
        let mut run = 0.0;
        let mut r = rx.start;
        for _ in 0..rx.len {
            run += inner.a12(tables.p(r));
            r = r.wrapping_add(1);
        }
        sum += rx.weight * run;
    }
    sum
}

#[cfg(all(test, feature = "tables"))]
mod tests {
    use super::*;
    use crate::fade::Fade;
    use crate::sum;

    /// Against the general contraction on boxes whose axes range from inside a cell to
    /// several periods, in every combination of short and long.
    #[test]
    fn agrees_with_the_general_sums() {
        let mut next = crate::uniform_for_tests(9);
        let widths = [0.0, 0.4, 1.5, 7.3, 40.0, 255.5, 700.25];
        for fade in [Fade::Quintic, Fade::Cubic] {
            for (i, wx) in widths.iter().enumerate() {
                for (j, wy) in widths.iter().enumerate() {
                    for wz in &widths[(i + j) % 3..(i + j) % 3 + 3] {
                        let lo = [next() * 600.0 - 300.0, next() * 600.0 - 300.0, next() * 600.0 - 300.0];
                        let hi = [lo[0] + wx, lo[1] + wy, lo[2] + wz];
                        let axes: [AxisWeights; 3] =
                            core::array::from_fn(|e| AxisWeights::mean(fade, lo[e], hi[e]));
                        let want = sum::contract(&crate::perm::REFERENCE_PERMUTATION, &axes, grad3);
                        let got = box_mean3(REFERENCE_TABLES3, &axes[0], &axes[1], &axes[2]);
                        assert!(
                            (got - want).abs() <= 1e-13,
                            "{lo:?}..{hi:?} ({:x?}..{:x?}): tabled {got:e} general {want:e}",
                            lo.map(f64::to_bits),
                            hi.map(f64::to_bits)
                        );
                    }
                }
            }
        }
    }
}
