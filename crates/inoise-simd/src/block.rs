//! Batches of 64 points at a time: the hash chains on 64 byte lanes at once (one `u8x64`
//! lookup in the 256-entry permutation per lattice point; two `vpermi2b` with AVX-512 VBMI),
//! everything else in eight `f64x8` vectors, so nothing runs one lane at a time.
//!
//! Agreement with the scalar core: fractions, fades, dots and the lerp reduction are the
//! core's operations in the same order in `f64`; lanes outside the exact range (huge, NaN,
//! ±∞, or the tiny negatives whose fraction rounds up to 1) are recomputed by the core.

use crate::boxes::axis_weights;
use crate::lane::Lane;
use inoise_core::{Fade, Perlin};
use wide::{bytemuck, f64x8, u64x8, u8x64, ShuffleExt};

/// Points per block.
pub(crate) const BLOCK: usize = 64;
const CHUNKS: usize = BLOCK / 8;

/// `1.5 · 2^52`: an integer below 2^51 in magnitude plus this holds the integer in its low
/// mantissa bits (plus `2^51`, ≡ 0 mod 256).
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// The residues mod 256 of eight integer-valued lanes (exact where `|cell| < 2^51`, the
/// lanes [`Lane::small_mask`] admits), into `out[..8]`.
#[inline(always)]
fn residues(cell: f64x8, out: &mut [u8]) {
    let bits = bytemuck::cast::<f64x8, u64x8>(cell + f64x8::splat(ROUNDER));
    for (slot, v) in out.iter_mut().zip(bits.to_array()) {
        *slot = v as u8;
    }
}

/// The fade curve on eight lanes (Horner, as the scalar core).
#[inline(always)]
fn fade(f: Fade, t: f64x8) -> f64x8 {
    let s = f64x8::splat;
    match f {
        Fade::Quintic => t * t * t * (t * (t * s(6.0) - s(15.0)) + s(10.0)),
        Fade::Cubic => t * t * (s(3.0) - s(2.0) * t),
    }
}

/// One axis of a block: fractions, residues mod 256, and which lanes split exactly here.
struct Axis {
    t: [f64x8; CHUNKS],
    residue: u8x64,
    exact: u64,
}

#[inline(always)]
fn chunk(xs: &[f64; BLOCK], k: usize) -> f64x8 {
    let mut lanes = [0.0; 8];
    lanes.copy_from_slice(&xs[8 * k..8 * k + 8]);
    f64x8::new(lanes)
}

/// `x = cell + t` per lane, with the lanes' shared floor.
#[inline(always)]
fn split(xs: &[f64; BLOCK]) -> Axis {
    let mut t = [f64x8::ZERO; CHUNKS];
    let mut residue = [0u8; BLOCK];
    let mut exact = 0u64;
    for (k, tk) in t.iter_mut().enumerate() {
        let x = chunk(xs, k);
        let cell = x.floor_small();
        *tk = x - cell;
        // Not small: huge, NaN, ±∞. A fraction of 1: a tiny negative `x` (the core's split
        // takes it as the lattice point above).
        let ok = x.small_mask() & tk.simd_lt(f64x8::splat(1.0)).to_bitmask();
        exact |= u64::from(ok & 0xff) << (8 * k);
        residues(cell, &mut residue[8 * k..]);
    }
    Axis { t, residue: u8x64::new(residue), exact }
}

/// What a block needs from the field, built once per batch: the permutation as four
/// `u8x64` (a 256-entry byte table) and each gradient component as a 32-entry `f64` table
/// (the sets of 16 or 8 repeat).
pub(crate) struct Kernel<const D: usize> {
    perm: [u8x64; 4],
    grad: [[f64x8; 4]; D],
    fade: Fade,
}

impl<const D: usize> Kernel<D> {
    pub(crate) fn new(perlin: &Perlin, grad: impl Fn(u8) -> [f64; D]) -> Self {
        let p = perlin.permutation();
        let mut perm = [u8x64::splat(0); 4];
        for (v, chunk) in perm.iter_mut().zip(p.chunks_exact(64)) {
            let mut bytes = [0u8; 64];
            bytes.copy_from_slice(chunk);
            *v = u8x64::new(bytes);
        }
        let mut table = [[[0.0; 8]; 4]; D];
        for h in 0..32u8 {
            for (e, g) in grad(h).into_iter().enumerate() {
                if let Some(t) = table.get_mut(e) {
                    t[usize::from(h / 8)][usize::from(h % 8)] = g;
                }
            }
        }
        Self { perm, grad: table.map(|t| t.map(f64x8::new)), fade: perlin.fade() }
    }

    /// Noise at 64 points, `coords[e][i]` the coordinate `e` of point `i`. `scalar` is the
    /// core's noise, for lanes outside the exact range.
    #[inline(always)]
    pub(crate) fn noise(&self, coords: &[[f64; BLOCK]; D], scalar: impl Fn([f64; D]) -> f64) -> [f64; BLOCK] {
        let mut axes = [const { Axis { t: [f64x8::ZERO; CHUNKS], residue: u8x64::ZERO, exact: 0 } }; D];
        for (axis, xs) in axes.iter_mut().zip(coords) {
            *axis = split(xs);
        }
        // Corner `c` has axis `e` at bit `D − 1 − e` (the last axis alternates fastest), as
        // the lerp reduction below pairs neighbours.
        let corners = 1usize << D;
        let mut hash = [u8x64::ZERO; 16];
        let mut count = 1;
        for axis in &axes {
            for j in (0..count).rev() {
                let base = hash[j] + axis.residue;
                hash[2 * j] = self.perm.shuffle(base);
                hash[2 * j + 1] = self.perm.shuffle(base + u8x64::splat(1));
            }
            count *= 2;
        }
        let mut hash_bytes = [[0u8; BLOCK]; 16];
        for (b, h) in hash_bytes.iter_mut().zip(&hash).take(corners) {
            // Reduced to a gradient index here, once for all 64 lanes.
            *b = (*h & u8x64::splat(if D == 4 { 31 } else { 15 })).to_array();
        }
        let one = f64x8::splat(1.0);
        let mut out = [0.0; BLOCK];
        for k in 0..CHUNKS {
            let mut v = [f64x8::ZERO; 16];
            for (c, vc) in v.iter_mut().enumerate().take(corners) {
                let mut lanes = [0u64; 8];
                for (l, b) in lanes.iter_mut().zip(&hash_bytes[c][8 * k..]) {
                    *l = u64::from(*b);
                }
                let h = u64x8::new(lanes);
                let mut dot = f64x8::ZERO;
                for (e, (axis, tab)) in axes.iter().zip(&self.grad).enumerate() {
                    let g = if D == 4 { tab.shuffle(h) } else { [tab[0], tab[1]].shuffle(h) };
                    let high = (c >> (D - 1 - e)) & 1 == 1;
                    let d = if high { axis.t[k] - one } else { axis.t[k] };
                    // The first product on its own, as the core (`0 + x` is not `x` for −0).
                    dot = if e == 0 { g * d } else { dot + g * d };
                }
                *vc = dot;
            }
            let mut n = corners;
            for axis in axes.iter().rev() {
                let w1 = fade(self.fade, axis.t[k]);
                let w0 = one - w1;
                n /= 2;
                for j in 0..n {
                    v[j] = w0 * v[2 * j] + w1 * v[2 * j + 1];
                }
            }
            for (o, r) in out[8 * k..].iter_mut().zip(v[0].to_array()) {
                *o = r;
            }
        }
        let exact = axes.iter().fold(u64::MAX, |m, a| m & a.exact);
        if exact != u64::MAX {
            for (i, o) in out.iter_mut().enumerate() {
                if exact & (1 << i) == 0 {
                    let mut p = [0.0; D];
                    for (pe, c) in p.iter_mut().zip(coords) {
                        *pe = c[i];
                    }
                    *o = scalar(p);
                }
            }
        }
        out
    }
}

impl<const D: usize> Kernel<D> {
    /// Box means of 64 boxes between `lo` and `hi` (either order per axis), each crossing at
    /// most one lattice line per axis: 3 lattice points per axis, `3^D ≤ 27` per box, so
    /// `D ≤ 3`. Other lanes (larger, huge or non-finite boxes) go to `scalar`, the core.
    #[inline(always)]
    pub(crate) fn box_mean(
        &self,
        lo: &[[f64; BLOCK]; D],
        hi: &[[f64; BLOCK]; D],
        scalar: impl Fn([f64; D], [f64; D]) -> f64,
    ) -> [f64; BLOCK] {
        const MIXED: usize = 4;
        if D > 3 {
            // 81 points per box: beyond the arrays here (and the core's own kernel is fast).
            let mut out = [0.0; BLOCK];
            for (i, o) in out.iter_mut().enumerate() {
                *o = scalar(core::array::from_fn(|e| lo[e][i]), core::array::from_fn(|e| hi[e][i]));
            }
            return out;
        }
        let zero3 = [f64x8::ZERO; 3];
        let mut w = [[zero3; CHUNKS]; D];
        let mut psi = [[zero3; CHUNKS]; D];
        let mut residue = [u8x64::ZERO; D];
        let mut exact = u64::MAX;
        for e in 0..D {
            let mut bytes = [0u8; BLOCK];
            let mut ok = 0u64;
            for k in 0..CHUNKS {
                let axis = axis_weights(self.fade, chunk(&lo[e], k), chunk(&hi[e], k));
                (w[e][k], psi[e][k]) = (axis.w, axis.psi);
                ok |= u64::from(axis.ok & 0xff) << (8 * k);
                residues(axis.cell, &mut bytes[8 * k..]);
            }
            residue[e] = u8x64::new(bytes);
            exact &= ok;
        }
        // Leaves in order with the last axis fastest.
        let leaves = 3usize.pow(D as u32);
        let mut hash = [u8x64::ZERO; 27];
        let mut count = 1;
        for r in &residue {
            for j in (0..count).rev() {
                let base = hash[j] + *r;
                for i in (0..3u8).rev() {
                    if let Some(h) = hash.get_mut(3 * j + usize::from(i)) {
                        *h = self.perm.shuffle(base + u8x64::splat(i));
                    }
                }
            }
            count *= 3;
        }
        let mut hash_bytes = [[0u8; BLOCK]; 27];
        for (b, h) in hash_bytes.iter_mut().zip(&hash).take(leaves) {
            // Reduced to a gradient index here, once for all 64 lanes.
            *b = (*h & u8x64::splat(15)).to_array();
        }
        let mut out = [0.0; BLOCK];
        for k in 0..CHUNKS {
            // Rows as in the core's sums, `[Σ g_j Π Ŵ for outer j…, mixed]`, starting with the
            // innermost axis contracted straight from the gradients (no row per leaf).
            let last = D - 1;
            let (wl, pl) = (&w[last][k], &psi[last][k]);
            let mut rows = [[f64x8::ZERO; 5]; 9];
            for (j, row) in rows.iter_mut().enumerate().take(leaves / 3) {
                for i in 0..3 {
                    let mut lanes = [0u64; 8];
                    for (l, b) in lanes.iter_mut().zip(&hash_bytes[3 * j + i][8 * k..]) {
                        *l = u64::from(*b);
                    }
                    let h = u64x8::new(lanes);
                    for (c, tab) in self.grad.iter().enumerate() {
                        let g = [tab[0], tab[1]].shuffle(h);
                        if c == last {
                            row[MIXED] = pl[i].mul_add(g, row[MIXED]);
                        } else {
                            row[c] = wl[i].mul_add(g, row[c]);
                        }
                    }
                }
            }
            let mut n = leaves / 3;
            for e in (0..last).rev() {
                n /= 3;
                for j in 0..n {
                    let mut acc = [f64x8::ZERO; 5];
                    for i in 0..3 {
                        // By reference: a copied row is a 320-byte `memcpy` call.
                        let sub = &rows[3 * j + i];
                        let (wi, pi) = (w[e][k][i], psi[e][k][i]);
                        for kk in 0..e {
                            acc[kk] = wi.mul_add(sub[kk], acc[kk]);
                        }
                        acc[MIXED] = wi.mul_add(sub[MIXED], pi.mul_add(sub[e], acc[MIXED]));
                    }
                    rows[j] = acc;
                }
            }
            for (o, r) in out[8 * k..].iter_mut().zip(rows[0][MIXED].to_array()) {
                *o = r;
            }
        }
        if exact != u64::MAX {
            for (i, o) in out.iter_mut().enumerate() {
                if exact & (1 << i) == 0 {
                    let (mut a, mut b) = ([0.0; D], [0.0; D]);
                    for e in 0..D {
                        (a[e], b[e]) = (lo[e][i], hi[e][i]);
                    }
                    *o = scalar(a, b);
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use inoise_core::gradients::{grad1, grad2, grad3, grad4};

    /// Hard coordinates first (lattice points, ±0, tiny negatives whose fraction rounds to 1,
    /// both sides of 2^51 and 2^52, far, non-finite), then pseudo-random ones at every scale.
    fn coordinate(i: usize, seed: &mut u64) -> f64 {
        const ROUNDABLE: f64 = <f64x8 as Lane>::SMALL; // 2^51
        const HARD: [f64; 20] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            -1e-300,
            -1e-17,
            255.5,
            -256.25,
            ROUNDABLE - 0.5,
            -ROUNDABLE + 0.5,
            ROUNDABLE,
            4_503_599_627_370_495.5,
            4_503_599_627_370_496.0,
            1e15 + 0.125,
            9.3e18,
            1e308,
            f64::MAX,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        if let Some(&x) = HARD.get(i) {
            return x;
        }
        *seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        let u = (*seed >> 11) as f64 / 9_007_199_254_740_992.0;
        let scale = [1.0, 300.0, 1e6, 1e12][(*seed >> 3) as usize & 3];
        (u - 0.5) * scale
    }

    fn agrees<const D: usize>(
        perlin: &Perlin,
        grad: impl Fn(u8) -> [f64; D] + Copy,
        scalar: impl Fn([f64; D]) -> f64,
    ) {
        let kernel = Kernel::new(perlin, grad);
        let mut seed = 0x5EED;
        for round in 0..40 {
            let mut coords = [[0.0; BLOCK]; D];
            for (e, axis) in coords.iter_mut().enumerate() {
                for (i, x) in axis.iter_mut().enumerate() {
                    // Hard values move between lanes and axes from round to round.
                    *x = coordinate((i + 7 * e + 13 * round) % (BLOCK + 30), &mut seed);
                }
            }
            let got = kernel.noise(&coords, &scalar);
            for i in 0..BLOCK {
                let p: [f64; D] = core::array::from_fn(|e| coords[e][i]);
                let want = scalar(p);
                let ok = if want.is_nan() { got[i].is_nan() } else { (got[i] - want).abs() <= 1e-14 };
                assert!(
                    ok,
                    "{D}D lane {i}: block {:e} core {want:e} at {p:?} ({:x?})",
                    got[i],
                    p.map(f64::to_bits)
                );
            }
        }
    }

    #[test]
    fn blocks_agree_with_the_core_in_every_dimension() {
        for perlin in [Perlin::improved(), Perlin::classic(), Perlin::seeded(99)] {
            agrees(&perlin, grad1, |p| perlin.noise1(p[0]));
            agrees(&perlin, grad2, |p| perlin.noise2(p));
            agrees(&perlin, grad3, |p| perlin.noise3(p));
            agrees(&perlin, grad4, |p| perlin.noise4(p));
        }
    }

    fn boxes_agree<const D: usize>(
        perlin: &Perlin,
        grad: impl Fn(u8) -> [f64; D] + Copy,
        scalar: impl Fn([f64; D], [f64; D]) -> f64,
    ) {
        let kernel = Kernel::new(perlin, grad);
        let mut seed = 0xB0C5_u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / 9_007_199_254_740_992.0
        };
        for round in 0..40 {
            let (mut lo, mut hi) = ([[0.0; BLOCK]; D], [[0.0; BLOCK]; D]);
            for e in 0..D {
                for i in 0..BLOCK {
                    let x = coordinate((i + 5 * e + 11 * round) % (BLOCK + 40), &mut seed_of(round, i, e));
                    // Widths: zero, tiny, subnormal, up to 0.6 cells, across 1 or 2 lines,
                    // reversed.
                    let w = [0.0, 1e-9, 5e-310, 0.6 * next(), 1.0 + next(), -0.6 * next(), 2.5]
                        [(i + e + round) % 7];
                    (lo[e][i], hi[e][i]) = (x, x + w);
                }
            }
            let got = kernel.box_mean(&lo, &hi, &scalar);
            for i in 0..BLOCK {
                let a: [f64; D] = core::array::from_fn(|e| lo[e][i]);
                let b: [f64; D] = core::array::from_fn(|e| hi[e][i]);
                let want = scalar(a, b);
                let ok = if want.is_nan() { got[i].is_nan() } else { (got[i] - want).abs() <= 1e-14 };
                assert!(
                    ok,
                    "{D}D box lane {i}: block {:e} core {want:e}\n lo {a:?} ({:x?})\n hi {b:?} ({:x?})",
                    got[i],
                    a.map(f64::to_bits),
                    b.map(f64::to_bits)
                );
            }
        }
    }

    /// A per-lane generator state, so box corners vary independently of the widths.
    fn seed_of(round: usize, i: usize, e: usize) -> u64 {
        (round * 4099 + i * 67 + e * 7 + 1) as u64
    }

    #[test]
    fn box_blocks_agree_with_the_core() {
        for perlin in [Perlin::improved(), Perlin::classic(), Perlin::seeded(5)] {
            boxes_agree(&perlin, grad1, |a, b| perlin.inoise1(a[0], b[0]));
            boxes_agree(&perlin, grad2, |a, b| perlin.inoise2(a, b));
            boxes_agree(&perlin, grad3, |a, b| perlin.inoise3(a, b));
            boxes_agree(&perlin, grad4, |a, b| perlin.inoise4(a, b));
        }
    }
}
