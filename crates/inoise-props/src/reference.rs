//! An independent reference for box means: Gauss–Legendre quadrature of point noise per
//! cell (docs/MATH.md §1), the noise of a periodic field from its definition, and replayable
//! failure output. Used by the tests and the fuzzers.

use inoise::gradients::{grad1, grad2, grad3, grad4};
use inoise::{Fade, Perlin};

/// 4-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun, Table 25.4):
/// exact for polynomials of degree ≤ 7, and noise is degree ≤ 6 per axis inside a cell.
pub const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// 7-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun, Table 25.4):
/// exact for polynomials of degree ≤ 13, and the square of the noise, or a product of two of
/// its slopes, is degree ≤ 12 per axis inside a cell.
pub const GL7: [(f64, f64); 7] = [
    (-0.949_107_912_342_759, 0.129_484_966_168_870),
    (-0.741_531_185_599_394, 0.279_705_391_489_277),
    (-0.405_845_151_377_397, 0.381_830_050_505_119),
    (0.0, 0.417_959_183_673_469),
    (0.405_845_151_377_397, 0.381_830_050_505_119),
    (0.741_531_185_599_394, 0.279_705_391_489_277),
    (0.949_107_912_342_759, 0.129_484_966_168_870),
];

/// Quadrature nodes for the mean over `[lo, hi]` along one axis of period `period` (256 for
/// a plain field): `(x, weight)`, weights summing to 1. The interval is split at lattice
/// lines and each piece integrated in its cell's local coordinate, placed at
/// `cell mod period` (the field repeats with its period) so node positions round by at most
/// ulp(256)/2 ≈ 3e-14. A degenerate interval is the single node `lo`.
pub fn axis_nodes(lo: f64, hi: f64, period: u16) -> Vec<(f64, f64)> {
    axis_nodes_with(lo, hi, period, &GL4)
}

/// [`axis_nodes`] with the rule `rule` in each piece.
pub fn axis_nodes_with(lo: f64, hi: f64, period: u16, rule: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
    if lo == hi {
        return vec![(lo, 1.0)];
    }
    let first = lo.floor();
    let cells = hi.floor() - first;
    assert!(cells <= 4096.0, "quadrature reference only for boxes of a few thousand cells");
    // (cell mod 256, local start, length): lengths from the exact endpoints, since a local
    // start such as `-5e-324 - (-1)` rounds to 1.
    let mut pieces = Vec::new();
    let mut c = first;
    while c <= hi.floor() {
        let start = if c == first { lo } else { c };
        let end = if c == hi.floor() { hi } else { c + 1.0 };
        if end > start {
            pieces.push((c.rem_euclid(f64::from(period)), start - c, end - start));
        }
        c += 1.0;
    }
    let total: f64 = pieces.iter().map(|p| p.2).sum();
    // The weights of a 15-digit rule sum to 1 only to about 1e-15: normalised, so that a
    // constant integrates to itself.
    let sum: f64 = rule.iter().map(|r| r.1).sum();
    let mut nodes = Vec::with_capacity(rule.len() * pieces.len());
    for (base, u0, len) in pieces {
        // Share before halving: a subnormal piece's half-length may round to 0.
        let share = len / total;
        for &(xi, w) in rule {
            nodes.push((base + (u0 + 0.5 * len * (1.0 + xi)), w / sum * share));
        }
    }
    nodes
}

/// Nodes for the mean over `[cuts[0], cuts[last]]` split at every given (sorted) cut.
pub fn nodes_between(cuts: &[f64]) -> Vec<(f64, f64)> {
    let (lo, hi) = (cuts[0], cuts[cuts.len() - 1]);
    if lo == hi {
        return vec![(lo, 1.0)];
    }
    let mut nodes = Vec::new();
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let share = (b - a) / (hi - lo);
        for (xi, wt) in GL4 {
            nodes.push((a + 0.5 * (b - a) * (1.0 + xi), 0.5 * wt * share));
        }
    }
    nodes
}

/// Tensor-product quadrature mean of `f` with each axis split at its cuts.
pub fn quad_mean_split<const D: usize>(cuts: &[Vec<f64>; D], f: impl Fn([f64; D]) -> f64) -> f64 {
    let axes: Vec<Vec<(f64, f64)>> = cuts.iter().map(|c| nodes_between(c)).collect();
    tensor_sum(&axes, f)
}

/// Tensor-product quadrature mean of `f` over the box, for a field of the given periods.
pub fn quad_mean<const D: usize>(
    lo: [f64; D],
    hi: [f64; D],
    period: [u16; 4],
    f: impl Fn([f64; D]) -> f64,
) -> f64 {
    let axes: Vec<Vec<(f64, f64)>> = (0..D).map(|e| axis_nodes(lo[e], hi[e], period[e])).collect();
    tensor_sum(&axes, f)
}

/// The second-moment reference: the tensor-product 7-point quadrature mean of `f` over the
/// box, for a field of the given periods.
pub fn quad_mean7<const D: usize>(
    lo: [f64; D],
    hi: [f64; D],
    period: [u16; 4],
    f: impl Fn([f64; D]) -> f64,
) -> f64 {
    let axes: Vec<Vec<(f64, f64)>> = (0..D).map(|e| axis_nodes_with(lo[e], hi[e], period[e], &GL7)).collect();
    tensor_sum(&axes, f)
}

/// The mean of `n²` over the box by 7-point quadrature of the point noise (of [`definition`]
/// for a periodic field), and the mean of each product of two slope components
/// (`[a][b]`), independent of the crate's moments.
pub fn reference_moments<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [[f64; D]; D]) {
    let point = |p: [f64; D]| if periodic(n) { definition(n, p) } else { noise_deriv(n, p) };
    let second = quad_mean7(lo, hi, n.period(), |p| {
        let v = point(p).0;
        v * v
    });
    let mut slopes = [[0.0; D]; D];
    for a in 0..D {
        for b in a..D {
            let m = quad_mean7(lo, hi, n.period(), |p| {
                let g = point(p).1;
                g[a] * g[b]
            });
            slopes[a][b] = m;
            slopes[b][a] = m;
        }
    }
    (second, slopes)
}

/// `Σ Π w_e · f(x)` over the tensor product of per-axis nodes.
fn tensor_sum<const D: usize>(axes: &[Vec<(f64, f64)>], f: impl Fn([f64; D]) -> f64) -> f64 {
    let mut idx = [0usize; D];
    let mut acc = 0.0;
    loop {
        let mut p = [0.0; D];
        let mut w = 1.0;
        for e in 0..D {
            let (x, we) = axes[e][idx[e]];
            p[e] = x;
            w *= we;
        }
        acc += w * f(p);
        let mut e = 0;
        loop {
            if e == D {
                return acc;
            }
            idx[e] += 1;
            if idx[e] < axes[e].len() {
                break;
            }
            idx[e] = 0;
            e += 1;
        }
    }
}

/// Whether any axis of `n` has a period other than 256.
fn periodic(n: &Perlin) -> bool {
    n.period().iter().any(|&p| p != 256)
}

/// The quadrature mean of the noise of dimension `D` of `n`: of the crate's point noise for a
/// plain field (checked against Perlin's published values), of [`definition`] for a periodic
/// one (independent of the crate's periodic evaluation).
pub fn reference<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    if periodic(n) {
        quad_mean(lo, hi, n.period(), |p| definition(n, p).0)
    } else {
        quad_mean(lo, hi, n.period(), |p| noise(n, p))
    }
}

/// The fade's slope from its polynomial, independent of the crate's.
fn fade_slope(fade: Fade, t: f64) -> f64 {
    match fade {
        Fade::Quintic => 30.0 * t * t * (1.0 - t) * (1.0 - t),
        Fade::Cubic => 6.0 * t * (1.0 - t),
    }
}

/// The noise and its gradient at `p` from the definition, independent of the crate's
/// evaluation: corners `L` of the cell, gradient `grad(P[… P[P[X] + Y] …])` with
/// `X = L_0 mod period_0` and so on, weight `Π (1 − f(|p_e − L_e|))`, value
/// `Σ weight · g·(p − L)`, and the gradient by the product rule.
pub fn definition<const D: usize>(n: &Perlin, p: [f64; D]) -> (f64, [f64; D]) {
    let perm = n.permutation();
    let period = n.period();
    let fade = n.fade();
    let (mut value, mut grad) = (0.0, [0.0; D]);
    for corner in 0..(1usize << D) {
        let mut hash = 0u8;
        let mut w = [1.0; D];
        let mut dw = [0.0; D];
        let mut d = [0.0; D];
        for e in 0..D {
            let l = p[e].floor() + ((corner >> e) & 1) as f64;
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let residue = l.rem_euclid(f64::from(period[e])) as u8;
            hash = perm[usize::from(hash.wrapping_add(residue))];
            d[e] = p[e] - l;
            w[e] = 1.0 - fade.eval(d[e].abs());
            // d/dp of 1 − f(|d|): −f′(|d|)·sign(d).
            dw[e] = -fade_slope(fade, d[e].abs()) * d[e].signum();
        }
        let mut g = [0.0; D];
        let src: &[f64] = match D {
            1 => &grad1(hash),
            2 => &grad2(hash),
            3 => &grad3(hash),
            _ => &grad4(hash),
        };
        g.copy_from_slice(&src[..D]);
        let dot: f64 = g.iter().zip(&d).map(|(g, d)| g * d).sum();
        let weight: f64 = w.iter().product();
        value += weight * dot;
        for k in 0..D {
            let others: f64 = (0..D).filter(|&e| e != k).map(|e| w[e]).product();
            grad[k] += dw[k] * others * dot + weight * g[k];
        }
    }
    (value, grad)
}

/// `noise1`..`noise4` by dimension.
pub fn noise<const D: usize>(n: &Perlin, p: [f64; D]) -> f64 {
    match D {
        1 => n.noise1(p[0]),
        2 => n.noise2([p[0], p[1]]),
        3 => n.noise3([p[0], p[1], p[2]]),
        4 => n.noise4([p[0], p[1], p[2], p[3]]),
        _ => unreachable!(),
    }
}

/// `inoise1`..`inoise4` by dimension.
pub fn inoise<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> f64 {
    match D {
        1 => n.inoise1(lo[0], hi[0]),
        2 => n.inoise2([lo[0], lo[1]], [hi[0], hi[1]]),
        3 => n.inoise3([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]),
        4 => n.inoise4([lo[0], lo[1], lo[2], lo[3]], [hi[0], hi[1], hi[2], hi[3]]),
        _ => unreachable!(),
    }
}

/// `f32` versions, widened back for comparison.
pub fn inoise_f32<const D: usize>(n: &Perlin, lo: [f32; D], hi: [f32; D]) -> f64 {
    f64::from(match D {
        1 => n.inoise1(lo[0], hi[0]),
        2 => n.inoise2([lo[0], lo[1]], [hi[0], hi[1]]),
        3 => n.inoise3([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]),
        4 => n.inoise4([lo[0], lo[1], lo[2], lo[3]], [hi[0], hi[1], hi[2], hi[3]]),
        _ => unreachable!(),
    })
}

/// Decimal and bit pattern of each coordinate, for replaying a failure.
pub fn show<const D: usize>(v: [f64; D]) -> String {
    v.iter().map(|x| format!("{x:e} ({:#018x})", x.to_bits())).collect::<Vec<_>>().join(", ")
}

/// `show` for `f32`.
pub fn show32<const D: usize>(v: [f32; D]) -> String {
    v.iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ")
}

/// `noise1_deriv`..`noise4_deriv` by dimension.
pub fn noise_deriv<const D: usize>(n: &Perlin, p: [f64; D]) -> (f64, [f64; D]) {
    let mut g = [0.0; D];
    let v = match D {
        1 => {
            let (v, d) = n.noise1_deriv(p[0]);
            g[0] = d;
            v
        }
        2 => put(&mut g, n.noise2_deriv([p[0], p[1]])),
        3 => put(&mut g, n.noise3_deriv([p[0], p[1], p[2]])),
        4 => put(&mut g, n.noise4_deriv([p[0], p[1], p[2], p[3]])),
        _ => unreachable!(),
    };
    (v, g)
}

/// `inoise1_deriv`..`inoise4_deriv` by dimension.
pub fn inoise_deriv<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D]) -> (f64, [f64; D]) {
    let mut g = [0.0; D];
    let v = match D {
        1 => {
            let (v, d) = n.inoise1_deriv(lo[0], hi[0]);
            g[0] = d;
            v
        }
        2 => put(&mut g, n.inoise2_deriv([lo[0], lo[1]], [hi[0], hi[1]])),
        3 => put(&mut g, n.inoise3_deriv([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]])),
        4 => put(&mut g, n.inoise4_deriv([lo[0], lo[1], lo[2], lo[3]], [hi[0], hi[1], hi[2], hi[3]])),
        _ => unreachable!(),
    };
    (v, g)
}

fn put<const D: usize, const K: usize>(g: &mut [f64; D], (v, src): (f64, [f64; K])) -> f64 {
    for (o, s) in g.iter_mut().zip(src) {
        *o = s;
    }
    v
}

/// The quadrature mean of the point gradient's component `k` over the box: by the
/// divergence theorem the gradient of the box mean (for a shift), computed independently.
/// For a periodic field, of [`definition`]'s gradient.
pub fn reference_slope<const D: usize>(n: &Perlin, lo: [f64; D], hi: [f64; D], k: usize) -> f64 {
    if periodic(n) {
        quad_mean(lo, hi, n.period(), |p| definition(n, p).1[k])
    } else {
        quad_mean(lo, hi, n.period(), |p| noise_deriv(n, p).1[k])
    }
}
