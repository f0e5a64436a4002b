//! Gradient sets per dimension, all with integer (or dyadic) components so lattice sums of
//! them are exact.
//!
//! | dim | gradients | hash bits | `max ‖g‖₁` |
//! | --- | --- | --- | --- |
//! | 1 | `±1/8, ±2/8, …, ±8/8` (none zero) | `h & 15` | 1 |
//! | 2 | `(±1, ±½)`, `(±½, ±1)`: 8 directions of equal length | `h & 7` | 1.5 |
//! | 3 | Perlin's reference `grad()`: the 12 cube edges, 4 repeated | `h & 15` | 2 |
//! | 4 | the 32 edges of the tesseract: one zero, three `±1` | `h & 31` | 3 |

/// 1D: `h & 7` picks the magnitude `(1 + (h & 7)) / 8`, bit 3 the sign.
const GRAD1: [f64; 16] = {
    let mut g = [0.0; 16];
    let mut h = 0;
    while h < 16 {
        #[allow(clippy::cast_precision_loss)]
        let m = (1 + (h & 7)) as f64 * 0.125;
        g[h] = if h & 8 == 0 { m } else { -m };
        h += 1;
    }
    g
};

/// 1D gradients, by table so the hot loop has no data-dependent branch.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::gradients::grad1;
/// assert_eq!((grad1(0), grad1(7), grad1(8)), ([0.125], [1.0], [-0.125]));
/// ```
#[must_use]
#[inline(always)]
pub fn grad1(h: u8) -> [f64; 1] {
    [GRAD1[usize::from(h & 15)]]
}

const GRAD2: [[f64; 2]; 8] =
    [[1.0, 0.5], [-1.0, 0.5], [1.0, -0.5], [-1.0, -0.5], [0.5, 1.0], [-0.5, 1.0], [0.5, -1.0], [-0.5, -1.0]];

/// 2D: eight directions at alternating 36.9° and 53.1° spacing, all of length √5/2.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::gradients::grad2;
/// assert_eq!((grad2(0), grad2(7), grad2(8)), ([1.0, 0.5], [-0.5, -1.0], [1.0, 0.5]));
/// ```
#[must_use]
#[inline(always)]
pub const fn grad2(h: u8) -> [f64; 2] {
    GRAD2[(h & 7) as usize]
}

/// Perlin's `grad(hash, x, y, z)` of `ImprovedNoise` (2002) written out as vectors:
/// `u = h < 8 ? x : y`, `v = h < 4 ? y : (h == 12 || h == 14 ? x : z)`, negated by bits 0, 1.
const GRAD3: [[f64; 3]; 16] = [
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [-1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [-1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, -1.0, 1.0],
    [0.0, 1.0, -1.0],
    [0.0, -1.0, -1.0],
    [1.0, 1.0, 0.0],
    [0.0, -1.0, 1.0],
    [-1.0, 1.0, 0.0],
    [0.0, -1.0, -1.0],
];

/// 3D: Perlin's reference gradients, so `noise3` reproduces `ImprovedNoise`.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::gradients::grad3;
/// assert_eq!((grad3(13), grad3(14)), ([0.0, -1.0, 1.0], [-1.0, 1.0, 0.0]));
/// ```
#[must_use]
#[inline(always)]
pub const fn grad3(h: u8) -> [f64; 3] {
    GRAD3[(h & 15) as usize]
}

/// 4D: `h & 31` — bits 3–4 choose the zero axis, bits 0–2 the signs of the other three.
const GRAD4: [[f64; 4]; 32] = {
    let mut g = [[0.0; 4]; 32];
    let mut h = 0;
    while h < 32 {
        let mut signs = [0.0; 3];
        let mut k = 0;
        while k < 3 {
            signs[k] = if h & (1 << k) == 0 { 1.0 } else { -1.0 };
            k += 1;
        }
        let zero = (h >> 3) & 3;
        let mut axis = 0;
        let mut next = 0;
        while axis < 4 {
            if axis != zero {
                g[h][axis] = signs[next];
                next += 1;
            }
            axis += 1;
        }
        h += 1;
    }
    g
};

/// 4D gradients, by table so the hot loop has no data-dependent branch.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::gradients::grad4;
/// assert_eq!((grad4(0), grad4(31)), ([0.0, 1.0, 1.0, 1.0], [-1.0, -1.0, -1.0, 0.0]));
/// ```
#[must_use]
#[inline(always)]
pub fn grad4(h: u8) -> [f64; 4] {
    GRAD4[usize::from(h & 31)]
}

/// One component of a dimension's gradients as a function of the final hash `h` (mod 32; every
/// set repeats with period 32 or less), in the forms the backends load: the values, and the
/// same as bytes `8·g` (exact: every component is a multiple of 1/8 in `[−1, 1]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Component {
    /// `values[h]`: the component of the gradient of hash `h`.
    pub values: [f64; 32],
    /// `eighths[h] = 8 · values[h]`, exactly.
    pub eighths: [i8; 32],
    /// Whether every value is an integer (`−1`, `0` or `1`: 3D and 4D), so `values[h]` is
    /// `eighths[h] / 8` and also simply `values[h] as i8`.
    pub integers: bool,
}

impl Component {
    /// From the values (multiples of 1/8 in `[−1, 1]`, which every gradient set here has).
    const fn new(values: [f64; 32]) -> Self {
        let mut eighths = [0; 32];
        let mut integers = true;
        let mut h = 0;
        while h < 32 {
            #[allow(clippy::cast_possible_truncation)]
            let e = (values[h] * 8.0) as i8;
            eighths[h] = e;
            integers &= e % 8 == 0;
            h += 1;
        }
        Self { values, eighths, integers }
    }
}

/// Whether component `e` of the `D`-dimensional gradients has integer values only
/// ([`Component::integers`]): a constant the kernels pass to [`Simd::grad_chunk`](crate::kernel::Simd::grad_chunk).
#[inline(always)]
pub(crate) fn integers<const D: usize>(e: usize) -> bool {
    COMPONENTS.get(D.wrapping_sub(1)).and_then(|c| c.get(e)).is_some_and(|c| c.integers)
}

/// `COMPONENTS[D − 1][e]` is component `e` of the `D`-dimensional gradients, so kernels on any
/// lane type look up exactly these values. Unused components are zero.
pub(crate) const COMPONENTS: [[Component; 4]; 4] = {
    let mut t = [[[0.0; 32]; 4]; 4];
    let mut h = 0;
    while h < 32 {
        #[allow(clippy::cast_possible_truncation)]
        let b = h as u8;
        t[0][0][h] = GRAD1[h & 15];
        let (g2, g3, g4) = (grad2(b), grad3(b), GRAD4[h]);
        let mut e = 0;
        while e < 4 {
            if e < 2 {
                t[1][e][h] = g2[e];
            }
            if e < 3 {
                t[2][e][h] = g3[e];
            }
            t[3][e][h] = g4[e];
            e += 1;
        }
        h += 1;
    }
    let mut out = [[Component::new([0.0; 32]); 4]; 4];
    let mut d = 0;
    while d < 4 {
        let mut e = 0;
        while e < 4 {
            out[d][e] = Component::new(t[d][e]);
            e += 1;
        }
        d += 1;
    }
    out
};

/// `SINGLES[D − 1][e]` is [`COMPONENTS`]`[D − 1][e]`'s values as `f32` (exact: multiples of
/// 1/8), the `f32` evaluation's gradient tables.
pub(crate) static SINGLES: [[[f32; 32]; 4]; 4] = {
    let mut out = [[[0.0; 32]; 4]; 4];
    let mut d = 0;
    while d < 4 {
        let mut e = 0;
        while e < 4 {
            let mut h = 0;
            while h < 32 {
                #[allow(clippy::cast_possible_truncation)]
                let v = COMPONENTS[d][e].values[h] as f32;
                out[d][e][h] = v;
                h += 1;
            }
            e += 1;
        }
        d += 1;
    }
    out
};

/// The gradient of hash `h` in dimension `D` (1 to 4), from [`COMPONENTS`].
#[inline(always)]
pub(crate) fn grad_of<const D: usize>(h: u8) -> [f64; D] {
    const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
    let mut g = [0.0; D];
    for (ge, component) in g.iter_mut().zip(&COMPONENTS[D - 1]) {
        *ge = component.values[usize::from(h & 31)];
    }
    g
}

/// The bound `max ‖g‖₁` of each dimension's gradients, which bounds the noise (see crate docs).
pub(crate) const L1_BOUND: [f64; 4] = [1.0, 1.5, 2.0, 3.0];

/// [`L1_BOUND`] of dimension `D`, 1 to 4 (a compile-time error otherwise).
pub(crate) const fn l1_bound<const D: usize>() -> f64 {
    const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
    L1_BOUND[D - 1]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn perlin_grad(h: u8, x: f64, y: f64, z: f64) -> f64 {
        // Straight transcription of the branchy reference, to check the table against.
        let h = h & 15;
        let u = if h < 8 { x } else { y };
        let v = if h < 4 {
            y
        } else if h == 12 || h == 14 {
            x
        } else {
            z
        };
        (if h & 1 == 0 { u } else { -u }) + (if h & 2 == 0 { v } else { -v })
    }

    #[test]
    fn grad3_is_perlins() {
        for h in 0..=255u8 {
            let g = grad3(h);
            let (x, y, z) = (0.3, -1.7, 2.9);
            assert_eq!(g[0] * x + g[1] * y + g[2] * z, perlin_grad(h, x, y, z), "h = {h}");
        }
    }

    #[test]
    fn every_component_sums_to_zero_over_all_hashes() {
        // This is why whole periods of a box drop out (axis.rs, `Run`).
        let mut sums = [[0.0f64; 4]; 4];
        for h in 0..=255u8 {
            for (k, g) in grad1(h).iter().enumerate() {
                sums[0][k] += g;
            }
            for (k, g) in grad2(h).iter().enumerate() {
                sums[1][k] += g;
            }
            for (k, g) in grad3(h).iter().enumerate() {
                sums[2][k] += g;
            }
            for (k, g) in grad4(h).iter().enumerate() {
                sums[3][k] += g;
            }
        }
        assert_eq!(sums, [[0.0; 4]; 4]);
    }

    #[test]
    fn bounds_hold_and_no_gradient_vanishes() {
        for h in 0..=255u8 {
            let norms = [
                grad1(h).iter().map(|v| v.abs()).sum::<f64>(),
                grad2(h).iter().map(|v| v.abs()).sum(),
                grad3(h).iter().map(|v| v.abs()).sum(),
                grad4(h).iter().map(|v| v.abs()).sum(),
            ];
            for (n, b) in norms.iter().zip(L1_BOUND) {
                assert!(*n > 0.0 && *n <= b);
            }
        }
        let mut dirs: [[f64; 4]; 32] = [[0.0; 4]; 32];
        for (h, d) in (0u8..).zip(dirs.iter_mut()) {
            *d = grad4(h);
        }
        for i in 0..32 {
            for j in 0..i {
                assert_ne!(dirs[i], dirs[j], "4D gradients {i} and {j} coincide");
            }
        }
    }
}
