//! 3D boxes in O(n): compile-time prefix sums of 3D gradient components for the reference
//! permutation (feature `tables`), so the two inner axes of a box cost O(1) per outer
//! lattice point, and a box spanning `n` cells on its first axis costs O(min(n, 256))
//! (DESIGN.md §2).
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
//! each sums to zero over a whole period (`grad.rs`), so windows wrap freely. 256.5 KiB.

use crate::axis::{AxisWeights, Run, Weight};
use crate::grad::grad3;
use crate::perm::REFERENCE_PERMUTATION as P;

/// A 3D gradient component (±1 or 0) as an integer.
const fn unit(g: f64) -> i16 {
    if g > 0.0 {
        1
    } else if g < 0.0 {
        -1
    } else {
        0
    }
}

/// `S_k[r]` for `k = 0, 1`.
static S: [[i16; 256]; 2] = {
    let mut s = [[0i16; 256]; 2];
    let mut r = 1;
    while r < 256 {
        let g = grad3(P[r - 1]);
        s[0][r] = s[0][r - 1] + unit(g[0]);
        s[1][r] = s[1][r - 1] + unit(g[1]);
        r += 1;
    }
    s
};

/// `T_k[z][r]` for one component `k` (0 or 2). Only ever evaluated at compile time, into a
/// static: the large local never hits a stack.
#[allow(clippy::large_stack_arrays)]
const fn inner_prefix(k: usize) -> [[i16; 256]; 256] {
    let mut t = [[0i16; 256]; 256];
    let mut z = 0;
    while z < 256 {
        let mut r = 1;
        while r < 256 {
            let h = P[(P[r - 1] as usize + z) & 255];
            t[z][r] = t[z][r - 1] + unit(grad3(h)[k]);
            r += 1;
        }
        z += 1;
    }
    t
}

static T0: [[i16; 256]; 256] = inner_prefix(0);
static T2: [[i16; 256]; 256] = inner_prefix(2);

/// `Σ_{j<len} g_k(P[start + j])`, cyclic.
#[inline(always)]
fn s_window(k: usize, start: u8, len: u8) -> f64 {
    let s = &S[k & 1];
    f64::from(s[usize::from(start.wrapping_add(len))] - s[usize::from(start)])
}

/// `Σ_{j<len} g_k(P[(P[start + j] + z) mod 256])`, cyclic.
#[inline(always)]
fn t_window(t: &[[i16; 256]; 256], z: u8, start: u8, len: u8) -> f64 {
    let row = &t[usize::from(z)];
    f64::from(row[usize::from(start.wrapping_add(len))] - row[usize::from(start)])
}

/// Rough cost of [`box_mean3`] in the unit of `sum::contract`'s estimates.
pub(crate) fn cost(x: &AxisWeights, y: &AxisWeights, z: &AxisWeights) -> usize {
    let (ey, ez) = (y.edges().len(), z.edges().len());
    let per_x = 10 * ey * ez + 6 * (ey + ez) + 8;
    x.len() * per_x + x.edges().len() * 6 * usize::from(y.run().len)
}

/// The weights of the two inner axes, shared by every outer lattice point.
struct Inner<'a> {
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
            let q = P[usize::from(c.wrapping_add(ey.residue))];
            for ez in self.ez {
                let g = grad3(P[usize::from(q.wrapping_add(ez.residue))]);
                sum += ey.psi * ez.w * g[1] + ey.w * ez.psi * g[2];
            }
            if self.rz.len > 0 {
                sum += ey.psi * self.rz.weight * s_window(1, q.wrapping_add(self.rz.start), self.rz.len);
            }
        }
        if self.ry.len > 0 {
            let start = c.wrapping_add(self.ry.start);
            for ez in self.ez {
                sum += self.ry.weight * ez.psi * t_window(&T2, ez.residue, start, self.ry.len);
            }
        }
        sum
    }

    /// `A0` at `c = P[x]`, for the boundary `x`.
    #[inline(always)]
    fn a0(&self, c: u8) -> f64 {
        let mut sum = 0.0;
        for ey in self.ey {
            let q = P[usize::from(c.wrapping_add(ey.residue))];
            for ez in self.ez {
                sum += ey.w * ez.w * grad3(P[usize::from(q.wrapping_add(ez.residue))])[0];
            }
            if self.rz.len > 0 {
                sum += ey.w * self.rz.weight * s_window(0, q.wrapping_add(self.rz.start), self.rz.len);
            }
        }
        if self.ry.len > 0 {
            let start = c.wrapping_add(self.ry.start);
            for ez in self.ez {
                sum += self.ry.weight * ez.w * t_window(&T0, ez.residue, start, self.ry.len);
            }
            if self.rz.len > 0 {
                // Run × run: one `S` window per `y` of the run.
                let mut runs = 0.0;
                let mut y = start;
                for _ in 0..self.ry.len {
                    let q = P[usize::from(y)];
                    runs += s_window(0, q.wrapping_add(self.rz.start), self.rz.len);
                    y = y.wrapping_add(1);
                }
                sum += self.ry.weight * self.rz.weight * runs;
            }
        }
        sum
    }
}

/// The 3D box mean for the reference permutation from its three axes, in
/// O(len(x) · (edges(y)·edges(z))) plus O(len(y)) per boundary `x`.
pub(crate) fn box_mean3(x: &AxisWeights, y: &AxisWeights, z: &AxisWeights) -> f64 {
    let inner = Inner { ey: y.edges(), ry: y.run(), ez: z.edges(), rz: z.run() };
    let mut sum = 0.0;
    for ex in x.edges() {
        let c = P[usize::from(ex.residue)];
        sum += ex.psi * inner.a0(c) + ex.w * inner.a12(c);
    }
    let rx = x.run();
    if rx.len > 0 {
        let mut run = 0.0;
        let mut r = rx.start;
        for _ in 0..rx.len {
            run += inner.a12(P[usize::from(r)]);
            r = r.wrapping_add(1);
        }
        sum += rx.weight * run;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fade::Fade;
    use crate::sum;

    /// Against the general contraction on boxes whose axes range from inside a cell to
    /// several periods, in every combination of short and long.
    #[test]
    fn agrees_with_the_general_sums() {
        let mut seed = 9u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            f64::from(u32::try_from(seed >> 32).unwrap_or(0)) / 4_294_967_296.0
        };
        let widths = [0.0, 0.4, 1.5, 7.3, 40.0, 255.5, 700.25];
        for fade in [Fade::Quintic, Fade::Cubic] {
            for (i, wx) in widths.iter().enumerate() {
                for (j, wy) in widths.iter().enumerate() {
                    for wz in &widths[(i + j) % 3..(i + j) % 3 + 3] {
                        let lo = [next() * 600.0 - 300.0, next() * 600.0 - 300.0, next() * 600.0 - 300.0];
                        let hi = [lo[0] + wx, lo[1] + wy, lo[2] + wz];
                        let axes: [AxisWeights; 3] =
                            core::array::from_fn(|e| AxisWeights::mean(fade, lo[e], hi[e]));
                        let want = sum::contract(&P, &axes, grad3);
                        let got = box_mean3(&axes[0], &axes[1], &axes[2]);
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
