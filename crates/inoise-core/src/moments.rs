//! Second moments over a box: the mean of `n²` and of `∂ₐn ∂ᵦn` over `[lo, hi]`, exactly
//! (docs/MATH.md §10).
//!
//! In a cell the noise is `n = Σ_P C[P] Π_e φ_{P_e}(t_e)` over the cell's per-axis basis
//! `φ = (w_lo, w_hi, ψ_lo, ψ_hi)`, with `C` holding the corner gradients' components. So the
//! integral of `n²` over a piece of the cell is the quadratic form `Cᵀ (⊗_e T_e) C`, with
//! `T_e[p][q]` the integral of `φ_p φ_q` over the piece's extent on axis `e`: the box
//! integral is a sum over the cells it meets of per-cell quadratic forms, each from one
//! small table per axis. Slopes take the basis's derivatives on the differentiated axes.
//! Whole cells share one table per axis; cells are visited by residue, each weighted by how
//! many of the box's cells have it, so a box of any size visits at most `P_e + 2` cells per
//! axis (`P_e` its period).

use crate::fade::{Fade, slope};
use crate::float::{Float, widen};
use crate::grad::grad_of;
use crate::kernel::lanes::Scalar;
use crate::lattice::split;
use crate::period::Period;
use crate::perlin::Perlin;

/// Gauss–Legendre nodes on `[0, 1]`, 7 points: exact for polynomials of degree ≤ 13, and the
/// product of two basis functions of a cell has degree ≤ 12 (quintic fade; 8 for the cubic).
/// Values from the roots of the Legendre polynomial `P₇`, to 30 digits (each literal rounds
/// to the nearest `f64`).
#[allow(clippy::excessive_precision)]
pub(crate) const NODES: [f64; 7] = [
    0.025_446_043_828_620_737_736_905_157_976,
    0.129_234_407_200_302_780_068_067_613_360,
    0.297_077_424_311_301_416_546_696_793_962,
    0.5,
    0.702_922_575_688_698_583_453_303_206_038,
    0.870_765_592_799_697_219_931_932_386_640,
    0.974_553_956_171_379_262_263_094_842_024,
];

/// The Gauss–Legendre weights of [`NODES`], summing to 1.
#[allow(clippy::excessive_precision)]
pub(crate) const WEIGHTS: [f64; 7] = [
    0.064_742_483_084_434_846_635_305_716_340,
    0.139_852_695_744_638_333_950_733_885_712,
    0.190_915_025_252_559_472_475_184_887_744,
    0.208_979_591_836_734_693_877_551_020_408,
    0.190_915_025_252_559_472_475_184_887_744,
    0.139_852_695_744_638_333_950_733_885_712,
    0.064_742_483_084_434_846_635_305_716_340,
];

/// Means over a piece of a cell: `products[p][q]` of the products of two basis functions and
/// `means[p]` of one, indices 0..4 the basis `w_lo, w_hi, ψ_lo, ψ_hi` and 4..8 their
/// derivatives (filled only when slopes are asked for).
#[derive(Clone, Copy, Debug)]
struct Products {
    products: [[f64; 8]; 8],
    means: [f64; 8],
}

impl Products {
    const ZERO: Self = Self { products: [[0.0; 8]; 8], means: [0.0; 8] };
}

/// [`Products`] over `[u0, u1]` (`u0 ≤ u1` in `[0, 1]`) into `out`, from the means of the
/// products of the monomials `(1, t, f, f·t, f′, f′·t)` of the cell coordinate `t` and the fade
/// `f` (at the point for `u0 == u1`, else by Gauss–Legendre on the piece, exact for these
/// polynomials up to rounding, every weight positive): each basis function is a combination of
/// those monomials (`w_lo = 1 − f`, `ψ_lo = t − f·t`, `ψ_lo′ = 1 − f − f′·t`, …), and so each
/// product of two is one of their products. The combinations lose no more than an `f64`'s
/// rounding of their largest term: the box moments' error is absolute, as the contract's.
fn products<const SLOPES: bool>(fade: Fade, u0: f64, u1: f64, out: &mut Products) {
    assemble::<SLOPES>(&monomial_means::<SLOPES>(fade, u0, u1), out);
}

/// The means over `[u0, u1]` of the products of two of the monomials `(1, t, f, f·t, f′, f′·t)`
/// (the first four without `SLOPES`), upper triangle.
// Node and monomial indices into several arrays at once.
#[allow(clippy::needless_range_loop)]
fn monomial_means<const SLOPES: bool>(fade: Fade, u0: f64, u1: f64) -> [[f64; 6]; 6] {
    let n = if SLOPES { 6 } else { 4 };
    // The monomials at each node (at the point for a zero-width piece), then each mean of a
    // product summed over the nodes in one go.
    let mono = |t: f64| {
        let f = fade.eval(t);
        let d = if SLOPES { slope(Scalar, fade, t) } else { 0.0 };
        [1.0, t, f, f * t, d, d * t]
    };
    let mut v = [[0.0; 6]; 7];
    let mut w = [0.0; 7];
    let nodes = if u0 == u1 {
        (v[0], w[0]) = (mono(u0), 1.0);
        1
    } else {
        let h = u1 - u0;
        for k in 0..NODES.len() {
            (v[k], w[k]) = (mono(u0 + h * NODES[k]), WEIGHTS[k]);
        }
        NODES.len()
    };
    let mut x = [[0.0; 6]; 6];
    for i in 0..n {
        let mut wi = [0.0; 7];
        for k in 0..nodes {
            wi[k] = w[k] * v[k][i];
        }
        for j in i..n {
            let mut sum = 0.0;
            for k in 0..nodes {
                sum += wi[k] * v[k][j];
            }
            x[i][j] = sum;
        }
    }
    x
}

/// The basis products and means from the monomials' (see [`products`]).
// Written out from the basis in monomials: each entry a short signed sum.
#[allow(clippy::needless_range_loop)]
fn assemble<const SLOPES: bool>(x: &[[f64; 6]; 6], out: &mut Products) {
    let (b, m) = (&mut out.products, &mut out.means);
    b[0][0] = x[0][0] - 2.0 * x[0][2] + x[2][2];
    b[0][1] = x[0][2] - x[2][2];
    b[0][2] = x[0][1] - x[0][3] - x[1][2] + x[2][3];
    b[0][3] = -x[0][2] + x[0][3] + x[2][2] - x[2][3];
    b[1][1] = x[2][2];
    b[1][2] = x[1][2] - x[2][3];
    b[1][3] = -x[2][2] + x[2][3];
    b[2][2] = x[1][1] - 2.0 * x[1][3] + x[3][3];
    b[2][3] = -x[1][2] + x[1][3] + x[2][3] - x[3][3];
    b[3][3] = x[2][2] - 2.0 * x[2][3] + x[3][3];
    m[0] = x[0][0] - x[0][2];
    m[1] = x[0][2];
    m[2] = x[0][1] - x[0][3];
    m[3] = -x[0][2] + x[0][3];
    if SLOPES {
        b[0][4] = -x[0][4] + x[2][4];
        b[0][5] = x[0][4] - x[2][4];
        b[0][6] = x[0][0] - 2.0 * x[0][2] - x[0][5] + x[2][2] + x[2][5];
        b[0][7] = x[0][2] - x[0][4] + x[0][5] - x[2][2] + x[2][4] - x[2][5];
        b[1][4] = -x[2][4];
        b[1][5] = x[2][4];
        b[1][6] = x[0][2] - x[2][2] - x[2][5];
        b[1][7] = x[2][2] - x[2][4] + x[2][5];
        b[2][4] = -x[1][4] + x[3][4];
        b[2][5] = x[1][4] - x[3][4];
        b[2][6] = x[0][1] - x[0][3] - x[1][2] - x[1][5] + x[2][3] + x[3][5];
        b[2][7] = x[1][2] - x[1][4] + x[1][5] - x[2][3] + x[3][4] - x[3][5];
        b[3][4] = x[2][4] - x[3][4];
        b[3][5] = -x[2][4] + x[3][4];
        b[3][6] = -x[0][2] + x[0][3] + x[2][2] - x[2][3] + x[2][5] - x[3][5];
        b[3][7] = -x[2][2] + x[2][3] + x[2][4] - x[2][5] - x[3][4] + x[3][5];
        b[4][4] = x[4][4];
        b[4][5] = -x[4][4];
        b[4][6] = -x[0][4] + x[2][4] + x[4][5];
        b[4][7] = -x[2][4] + x[4][4] - x[4][5];
        b[5][5] = x[4][4];
        b[5][6] = x[0][4] - x[2][4] - x[4][5];
        b[5][7] = x[2][4] - x[4][4] + x[4][5];
        b[6][6] = x[0][0] - 2.0 * x[0][2] - 2.0 * x[0][5] + x[2][2] + 2.0 * x[2][5] + x[5][5];
        b[6][7] = x[0][2] - x[0][4] + x[0][5] - x[2][2] + x[2][4] - 2.0 * x[2][5] + x[4][5] - x[5][5];
        b[7][7] = x[2][2] - 2.0 * x[2][4] + 2.0 * x[2][5] + x[4][4] - 2.0 * x[4][5] + x[5][5];
        m[4] = -x[0][4];
        m[5] = x[0][4];
        m[6] = x[0][0] - x[0][2] - x[0][5];
        m[7] = x[0][2] - x[0][4] + x[0][5];
    }
    let k = if SLOPES { 8 } else { 4 };
    for p in 0..k {
        for q in 0..p {
            b[p][q] = b[q][p];
        }
    }
}

/// [`basis`] with slopes, in a form constants can use: the same polynomials.
const fn basis_const(quintic: bool, t: f64) -> [f64; 8] {
    let (f, d) = if quintic {
        let u = t * (t - 1.0);
        (t * t * t * (t * (t * 6.0 - 15.0) + 10.0), 30.0 * u * u)
    } else {
        (t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t))
    };
    [1.0 - f, f, t * (1.0 - f), (t - 1.0) * f, -d, d, 1.0 - f - t * d, f + (t - 1.0) * d]
}

/// [`products`] over a whole cell, with slopes, computed once at compile time.
const fn whole_cell(quintic: bool) -> Products {
    let mut out = Products::ZERO;
    let mut k = 0;
    while k < NODES.len() {
        let b = basis_const(quintic, NODES[k]);
        let w = WEIGHTS[k];
        let mut p = 0;
        while p < 8 {
            out.means[p] += w * b[p];
            let mut q = 0;
            while q < 8 {
                out.products[p][q] += w * b[p] * b[q];
                q += 1;
            }
            p += 1;
        }
        k += 1;
    }
    out
}

/// [`whole_cell`] of the quintic and the cubic fade.
const WHOLE: [Products; 2] = [whole_cell(true), whole_cell(false)];

/// A run of consecutive residues along an axis, each cell of it weighing `weight` (its share
/// of the box's width, times how many of the box's cells have that residue), all with the
/// same [`Products`] (`table`: 0 whole cells, 1 and 2 the partial cells).
#[derive(Clone, Copy, Debug)]
struct Segment {
    start: u8,
    len: u16,
    weight: f64,
    table: u8,
}

impl Segment {
    const EMPTY: Self = Self { start: 0, len: 0, weight: 0.0, table: 0 };
}

/// The cells an axis of the box meets: at most two partial cells and the whole cells
/// between, folded by residue into at most two runs.
struct Axis {
    period: Period,
    segments: [Segment; 4],
    /// The tables of whole cells (`table` 0) and of the partial cells (1 and 2).
    whole: &'static Products,
    partial: [Option<Products>; 2],
}

impl Axis {
    const EMPTY: Self = Self {
        period: Period::PLAIN,
        segments: [Segment::EMPTY; 4],
        whole: &WHOLE[0],
        partial: [None, None],
    };

    /// The cells of `[lo, hi]` (finite, `lo ≤ hi`) along an axis of period `period`, into
    /// `self` (fresh from [`Axis::EMPTY`]).
    fn fill<const SLOPES: bool>(&mut self, fade: Fade, period: Period, lo: f64, hi: f64) {
        let residue = |s: &crate::lattice::Split| {
            if period == Period::PLAIN { s.residue } else { period.residue(s.cell) }
        };
        let (a, b) = (split(lo), split(hi));
        self.period = period;
        self.whole = &WHOLE[usize::from(fade == Fade::Cubic)];
        if a.cell == b.cell {
            // One piece, or one point.
            products::<SLOPES>(fade, a.t, b.t, self.partial[0].insert(Products::ZERO));
            self.segments[0] = Segment { start: residue(&a), len: 1, weight: 1.0, table: 1 };
            return;
        }
        let (ra, rb) = (residue(&a), residue(&b));
        // The pieces' lengths, in units of `scale` cells (halves where the number of cells
        // overflows), normalised by their own sum: the weights sum to 1 even where a split
        // rounded a fraction (`lo` just below 0 has `1 − t` a little off `−lo`).
        let scale = if (b.cell - a.cell).is_finite() { 1.0 } else { 0.5 };
        // The whole cells between, an integer-valued float times `scale`.
        let count = scale * b.cell - scale * a.cell - scale;
        let (first_len, last_len) = (scale * (1.0 - a.t), scale * b.t);
        let total = first_len + count + last_len;
        let first = if a.t == 0.0 {
            0
        } else {
            products::<SLOPES>(fade, a.t, 1.0, self.partial[0].insert(Products::ZERO));
            1
        };
        self.segments[0] = Segment { start: ra, len: 1, weight: first_len / total, table: first };
        if b.t > 0.0 {
            products::<SLOPES>(fade, 0.0, b.t, self.partial[1].insert(Products::ZERO));
            self.segments[1] = Segment { start: rb, len: 1, weight: last_len / total, table: 2 };
        }
        // The whole cells: `q` full periods and `m` residues more, from the one above `a`'s
        // cell; `m` from the residues, exact at any magnitude.
        if count >= scale {
            let p = period.len();
            let m = (u16::from(rb) + 2 * p - u16::from(ra) - 1) % p;
            let q = (count - scale * f64::from(m)) / f64::from(p);
            let first = period.add(ra, 1);
            if m > 0 {
                self.segments[2] = Segment { start: first, len: m, weight: (q + scale) / total, table: 0 };
            }
            if q > 0.0 {
                let rest = period.add(first, m);
                self.segments[3] = Segment { start: rest, len: p - m, weight: q / total, table: 0 };
            }
        }
    }

    /// Every cell with a weight: its residue, weight and table.
    fn cells(&self) -> impl Iterator<Item = (u8, f64, &Products)> + '_ {
        self.segments.iter().filter(|s| s.len > 0 && s.weight != 0.0).flat_map(move |s| {
            let table = match s.table {
                0 => self.whole,
                // A segment names a partial table only once `fill` has made it.
                1 => self.partial[0].as_ref().unwrap_or(self.whole),
                _ => self.partial[1].as_ref().unwrap_or(self.whole),
            };
            (0..s.len).map(move |i| (self.period.add(s.start, i), s.weight, table))
        })
    }
}

/// `4^D`, the size of a cell's coefficient tensor (256 at most).
const fn size<const D: usize>() -> usize {
    1 << (2 * D)
}

/// `Cᵀ (⊗_e T_e) C` with `T_e[p][q] = tables[e][p + rows[e]][q + cols[e]]`: each axis's
/// table applied along its axis of `C` (axis 0 the most significant index digit), then the
/// dot product with `C`.
#[inline(always)]
fn quadratic<const D: usize, const N: usize>(
    c: &[f64; N],
    tables: [&Products; D],
    rows: [usize; D],
    cols: [usize; D],
) -> f64 {
    let n = size::<D>();
    let mut y = *c;
    for e in 0..D {
        let stride = 1 << (2 * (D - 1 - e));
        let t = &tables[e].products;
        let (r0, c0) = (rows[e], cols[e]);
        for base in 0..n {
            if !(base / stride).is_multiple_of(4) {
                continue;
            }
            let v = [y[base], y[base + stride], y[base + 2 * stride], y[base + 3 * stride]];
            for (p, row) in t.iter().skip(r0).take(4).enumerate() {
                let mut s = 0.0;
                for (q, &vq) in v.iter().enumerate() {
                    s += row[c0 + q] * vq;
                }
                y[base + p * stride] = s;
            }
        }
    }
    c.iter().zip(&y).take(n).map(|(a, b)| a * b).sum()
}

/// `Σ_P C[P] Π_e means_e[P_e + offset_e]`: the integral of a product of per-axis factors,
/// each the mean of the basis (offset 0) or of its derivative (offset 4).
#[inline(always)]
fn linear<const D: usize, const N: usize>(c: &[f64; N], tables: [&Products; D], offsets: [usize; D]) -> f64 {
    let mut sum = 0.0;
    for (index, &ci) in c.iter().enumerate().take(size::<D>()) {
        if ci == 0.0 {
            continue;
        }
        let mut term = ci;
        for e in 0..D {
            let digit = (index >> (2 * (D - 1 - e))) & 3;
            term *= tables[e].means[digit + offsets[e]];
        }
        sum += term;
    }
    sum
}

/// The moments of one cell with the given per-axis tables into `out`: without `SLOPES`,
/// `∫ n²` in `out[0]`; with `SLOPES`, `∫ ∇n` in `out[..D]` and then the upper triangle of
/// `∫ ∇n ∇nᵀ`, row by row; with `VALUES`, `∫ n` and `∫ n²` in `out[0]` and `out[1]`.
#[inline(always)]
fn cell_moments<const D: usize, const N: usize, const SLOPES: bool, const VALUES: bool>(
    c: &[f64; N],
    tables: [&Products; D],
    out: &mut [f64; 14],
) {
    if VALUES {
        out[0] = linear::<D, N>(c, tables, [0; D]);
        out[1] = quadratic::<D, N>(c, tables, [0; D], [0; D]);
        return;
    }
    if !SLOPES {
        out[0] = quadratic::<D, N>(c, tables, [0; D], [0; D]);
        return;
    }
    for a in 0..D {
        let mut offsets = [0; D];
        offsets[a] = 4;
        out[a] = linear::<D, N>(c, tables, offsets);
    }
    let mut k = D;
    for a in 0..D {
        for b in a..D {
            let (mut rows, mut cols) = ([0; D], [0; D]);
            rows[a] = 4;
            cols[b] = 4;
            out[k] = quadratic::<D, N>(c, tables, rows, cols);
            k += 1;
        }
    }
}

/// The coefficient tensor of the cell whose low corner has residues `low`: for each corner
/// (axis `e` up where bit `D − 1 − e` is set) and gradient component `k`, `g_k` at the index
/// whose digit is `2 + up` on axis `k` (`ψ`) and `up` elsewhere (`w`).
#[inline(always)]
fn coefficients<const D: usize, const N: usize>(
    perm: &[u8; 256],
    periods: &[Period; D],
    low: [u8; D],
) -> [f64; N] {
    let mut c = [0.0; N];
    let high: [u8; D] = core::array::from_fn(|e| periods[e].add(low[e], 1));
    for corner in 0..(1usize << D) {
        let up = |e: usize| (corner >> (D - 1 - e)) & 1;
        let mut hash = 0u8;
        for e in 0..D {
            let r = if up(e) == 1 { high[e] } else { low[e] };
            hash = perm[usize::from(hash.wrapping_add(r))];
        }
        let g = grad_of::<D>(hash);
        for (k, &gk) in g.iter().enumerate() {
            let mut index = 0;
            for e in 0..D {
                index = 4 * index + up(e) + if e == k { 2 } else { 0 };
            }
            if let Some(slot) = c.get_mut(index) {
                *slot = gk;
            }
        }
    }
    c
}

/// A 2D cell's coefficient matrix `C[px][py]` by rows, its zeros taken out: each row has two
/// nonzero columns (a `w` row holds `g_y` under `ψ`, a `ψ` row `g_x` under `w`), for the cell
/// whose corners' gradients are `g` (corner `2·δx + δy`).
type SparseRows = [([usize; 2], [f64; 2]); 4];

fn sparse_rows(g: [[f64; 2]; 4]) -> SparseRows {
    [
        ([2, 3], [g[0][1], g[1][1]]),
        ([2, 3], [g[2][1], g[3][1]]),
        ([0, 1], [g[0][0], g[1][0]]),
        ([0, 1], [g[2][0], g[3][0]]),
    ]
}

/// `Σ C[p][q] C[r][s] X[p][r] Y[q][s]`, `X` from `tx` at offsets `(rx, cx)` (0 the basis, 4
/// its derivative), `Y` from `ty` at `(ry, cy)`: [`quadratic`] in 2D without `C`'s zeros.
#[inline(always)]
fn sparse_form(rows: &SparseRows, tx: &Products, ty: &Products, [rx, cx, ry, cy]: [usize; 4]) -> f64 {
    // K = C Y
    let mut k = [[0.0; 4]; 4];
    for (kp, (cols, vals)) in k.iter_mut().zip(rows) {
        for (s, ks) in kp.iter_mut().enumerate() {
            *ks = vals[0] * ty.products[ry + cols[0]][cy + s] + vals[1] * ty.products[ry + cols[1]][cy + s];
        }
    }
    let mut sum = 0.0;
    for (p, kp) in k.iter().enumerate() {
        for (r, (cols, vals)) in rows.iter().enumerate() {
            sum += tx.products[rx + p][cx + r] * (kp[cols[0]] * vals[0] + kp[cols[1]] * vals[1]);
        }
    }
    sum
}

/// `Σ C[p][q] X[p] Y[q]` with `X`, `Y` the means of `tx`, `ty` at offsets `ox`, `oy`:
/// [`linear`] in 2D without `C`'s zeros.
#[inline(always)]
fn sparse_linear(rows: &SparseRows, tx: &Products, ty: &Products, ox: usize, oy: usize) -> f64 {
    let mut sum = 0.0;
    for (p, (cols, vals)) in rows.iter().enumerate() {
        for (&q, &v) in cols.iter().zip(vals) {
            sum += v * tx.means[ox + p] * ty.means[oy + q];
        }
    }
    sum
}

/// [`cell_moments`] in 2D from the sparse rows of `C`, the same layout.
#[inline(always)]
fn cell_moments2<const SLOPES: bool, const VALUES: bool>(
    rows: &SparseRows,
    tx: &Products,
    ty: &Products,
    out: &mut [f64; 14],
) {
    if VALUES {
        out[0] = sparse_linear(rows, tx, ty, 0, 0);
        out[1] = sparse_form(rows, tx, ty, [0; 4]);
    } else if !SLOPES {
        out[0] = sparse_form(rows, tx, ty, [0; 4]);
    } else {
        // ∫ ∂x n and ∫ ∂y n: the derivative's means on the differentiated axis.
        out[0] = sparse_linear(rows, tx, ty, 4, 0);
        out[1] = sparse_linear(rows, tx, ty, 0, 4);
        out[2] = sparse_form(rows, tx, ty, [4, 4, 0, 0]);
        out[3] = sparse_form(rows, tx, ty, [4, 0, 0, 4]);
        out[4] = sparse_form(rows, tx, ty, [0, 0, 4, 4]);
    }
}

/// The box moments in `f64`, as [`cell_moments`] lays them out, but means over the box. NaN
/// everywhere if a coordinate is not finite.
fn box_moments<const D: usize, const N: usize, const SLOPES: bool, const VALUES: bool>(
    perlin: &Perlin,
    lo: [f64; D],
    hi: [f64; D],
) -> [f64; 14] {
    const { assert!(D >= 1 && D <= 4 && N == size::<D>(), "dimensions are 1 to 4, N = 4^D") };
    if lo.iter().chain(&hi).any(|x| !x.is_finite()) {
        return [f64::NAN; 14];
    }
    let periods = Period::of::<D>(perlin.period());
    let mut axes = [Axis::EMPTY; D];
    for (e, axis) in axes.iter_mut().enumerate() {
        let (a, b) = if lo[e] <= hi[e] { (lo[e], hi[e]) } else { (hi[e], lo[e]) };
        axis.fill::<SLOPES>(perlin.fade(), periods[e], a, b);
    }
    let mut total = [0.0; 14];
    let mut cell = [0.0; 14];
    let perm = perlin.permutation();
    let mut visit = |low: [u8; D], weight: f64, tables: [&Products; D]| {
        if let ([rx, ry], [tx, ty]) = (low.as_slice(), tables.as_slice()) {
            let (px, py) = (periods[0], periods[1 % D]);
            let h = [perm[usize::from(*rx)], perm[usize::from(px.add(*rx, 1))]];
            let y = [*ry, py.add(*ry, 1)];
            let g = [0, 1, 2, 3]
                .map(|c: usize| grad_of::<2>(perm[usize::from(h[c >> 1].wrapping_add(y[c & 1]))]));
            cell_moments2::<SLOPES, VALUES>(&sparse_rows(g), tx, ty, &mut cell);
        } else {
            let c = coefficients::<D, N>(perm, &periods, low);
            cell_moments::<D, N, SLOPES, VALUES>(&c, tables, &mut cell);
        }
        for (t, v) in total.iter_mut().zip(&cell) {
            *t += weight * v;
        }
    };
    for_each_cell::<D>(&axes, &mut visit);
    total
}

/// Calls `visit(residues, weight, tables)` for every tuple of cells, one per axis, the
/// weight the product of the axes' weights.
fn for_each_cell<const D: usize>(axes: &[Axis; D], visit: &mut impl FnMut([u8; D], f64, [&Products; D])) {
    fn walk<'a, const D: usize>(
        axes: &'a [Axis; D],
        e: usize,
        low: &mut [u8; D],
        weight: f64,
        tables: &mut [&'a Products; D],
        visit: &mut impl FnMut([u8; D], f64, [&'a Products; D]),
    ) {
        let Some(axis) = axes.get(e) else {
            visit(*low, weight, *tables);
            return;
        };
        for (r, w, t) in axis.cells() {
            low[e] = r;
            tables[e] = t;
            walk(axes, e + 1, low, weight * w, tables, visit);
        }
    }
    let mut tables = [&WHOLE[0]; D];
    walk(axes, 0, &mut [0; D], 1.0, &mut tables, visit);
}

/// [`box_moments`] with its coefficient tensor's size, `4^D`, chosen for `D` (a match on a
/// constant: only the arm of `D` is kept).
fn moments_of<const D: usize, const SLOPES: bool, const VALUES: bool>(
    perlin: &Perlin,
    lo: [f64; D],
    hi: [f64; D],
) -> [f64; 14] {
    fn to<const D: usize, const E: usize>(x: [f64; D]) -> [f64; E] {
        core::array::from_fn(|e| x.get(e).copied().unwrap_or(0.0))
    }
    match D {
        1 => box_moments::<1, 4, SLOPES, VALUES>(perlin, to(lo), to(hi)),
        2 => box_moments::<2, 16, SLOPES, VALUES>(perlin, to(lo), to(hi)),
        3 => box_moments::<3, 64, SLOPES, VALUES>(perlin, to(lo), to(hi)),
        _ => box_moments::<4, 256, SLOPES, VALUES>(perlin, to(lo), to(hi)),
    }
}

impl Perlin {
    /// The mean of `n²` over the box `[lo, hi]` in `f64`.
    pub(crate) fn second_moment_any<const D: usize>(&self, lo: [f64; D], hi: [f64; D]) -> f64 {
        moments_of::<D, false, false>(self, lo, hi)[0]
    }

    /// The mean gradient and the mean of `∇n ∇nᵀ` over the box `[lo, hi]` in `f64`, the latter
    /// as a symmetric matrix.
    pub(crate) fn slope_stats_any<const D: usize>(
        &self,
        lo: [f64; D],
        hi: [f64; D],
    ) -> ([f64; D], [[f64; D]; D]) {
        let m = moments_of::<D, true, false>(self, lo, hi);
        let mean = core::array::from_fn(|a| m.get(a).copied().unwrap_or(f64::NAN));
        // `m[D..]` is the upper triangle row by row: entry `(a, b)`, `a ≤ b`, is at
        // `D + a·D − a(a−1)/2 + (b − a)`.
        let second = core::array::from_fn(|a| {
            core::array::from_fn(|b| {
                let (i, j) = if a <= b { (a, b) } else { (b, a) };
                m.get(D + i * D - i * i.saturating_sub(1) / 2 + (j - i)).copied().unwrap_or(f64::NAN)
            })
        });
        (mean, second)
    }

    /// The mean and the mean of `n²` over the box `[lo, hi]` in `f64`, in one pass.
    pub(crate) fn value_stats_any<const D: usize>(&self, lo: [f64; D], hi: [f64; D]) -> (f64, f64) {
        let m = moments_of::<D, false, true>(self, lo, hi);
        (m[0], m[1])
    }

    /// The mean of `∇n ∇nᵀ` over the box `[lo, hi]` in `f64`, as a symmetric matrix.
    pub(crate) fn slope_moments_any<const D: usize>(&self, lo: [f64; D], hi: [f64; D]) -> [[f64; D]; D] {
        self.slope_stats_any(lo, hi).1
    }
}

macro_rules! second_moments {
    ($(($name:ident, $d:literal, $mean:ident)),*) => {
        impl Perlin {
            $(
                #[doc = concat!("The exact mean of `n²` over the box `[lo, hi]`, `n` the field's [`noise", stringify!($d), "`](Self::noise", stringify!($d), "): with [`", stringify!($mean), "`](Self::", stringify!($mean), ") it gives the noise's variance over the box, `second_moment − mean²`.\n\nBoxes follow `", stringify!($mean), "`'s conventions: corners in any order, a zero-width axis the value along it, all zero-width the square of the point value, NaN or ±∞ anywhere NaN. Exact up to rounding for any finite box (docs/MATH.md §10). The cost grows with the number of lattice cells the box meets, up to the period plus two per axis, `O(min(n, P)^D)` for `n` cells per axis: bounded, but not cheap for large boxes in 3D and 4D (in 2D about 0.3 µs for a box inside a cell and 4 ms from 256 cells per axis up; in 3D 74 ms at 64 cells per axis and seconds for whole periods; docs/PERFORMANCE.md).\n\n```\n# extern crate inoise_core as inoise;\nlet n = inoise::Perlin::improved();\nlet (lo, hi) = ([0.3; ", stringify!($d), "], [1.7; ", stringify!($d), "]);\nlet (mean, second): (f64, f64) = (n.", stringify!($mean), "(lo, hi), n.", stringify!($name), "(lo, hi));\nassert!(second >= mean * mean);\n// A point box is the square of the point value.\nlet v: f64 = n.noise", stringify!($d), "([0.3; ", stringify!($d), "]);\nassert!((n.", stringify!($name), "([0.3; ", stringify!($d), "], [0.3; ", stringify!($d), "]) - v * v).abs() < 1e-15);\n```")]
                #[must_use]
                pub fn $name<T: Float>(&self, lo: impl Into<[T; $d]>, hi: impl Into<[T; $d]>) -> T {
                    T::from_f64(self.second_moment_any::<$d>(widen(lo.into()), widen(hi.into())))
                }
            )*
        }
    };
}

second_moments!(
    (inoise2_second_moment, 2, inoise2),
    (inoise3_second_moment, 3, inoise3),
    (inoise4_second_moment, 4, inoise4)
);

macro_rules! slope_moments {
    ($(($name:ident, $d:literal, $deriv:ident)),*) => {
        impl Perlin {
            $(
                #[doc = concat!("The exact mean of `∇n ∇nᵀ` over the box `[lo, hi]` (entry `[a][b]` the mean of `∂ₐn · ∂ᵦn`), `n` the field's [`noise", stringify!($d), "`](Self::noise", stringify!($d), "): with the mean gradient of [`", stringify!($deriv), "`](Self::", stringify!($deriv), ") it gives the slopes' covariance over the box, `M − ḡ ḡᵀ` (LEAN mapping's second moments, for filtered bump shading).\n\nThe same conventions, exactness and cost as the second moment of the values (docs/MATH.md §10).\n\n```\n# extern crate inoise_core as inoise;\nlet n = inoise::Perlin::improved();\nlet (lo, hi) = ([0.3; ", stringify!($d), "], [1.7; ", stringify!($d), "]);\nlet m: [[f64; ", stringify!($d), "]; ", stringify!($d), "] = n.", stringify!($name), "(lo, hi);\nlet (_, g) = n.", stringify!($deriv), "(lo, hi);\nfor a in 0..", stringify!($d), " {\n    assert!(m[a][a] >= g[a] * g[a]); // a variance is not negative\n    assert_eq!(m[a][", stringify!($d), " - 1 - a], m[", stringify!($d), " - 1 - a][a]);\n}\n```")]
                #[must_use]
                pub fn $name<T: Float>(&self, lo: impl Into<[T; $d]>, hi: impl Into<[T; $d]>) -> [[T; $d]; $d] {
                    self.slope_moments_any::<$d>(widen(lo.into()), widen(hi.into())).map(|row| row.map(T::from_f64))
                }
            )*
        }
    };
}

slope_moments!((inoise2_slope_moments, 2, inoise2_deriv), (inoise3_slope_moments, 3, inoise3_deriv));

impl Perlin {
    /// The exact mean of `n²` over `[lo, hi]`, `n` the field's [`noise1`](Self::noise1): with
    /// [`inoise1`](Self::inoise1) it gives the noise's variance over the interval. The
    /// conventions, exactness and cost of [`inoise2_second_moment`](Self::inoise2_second_moment).
    ///
    /// ```
    /// # extern crate inoise_core as inoise;
    /// let n = inoise::Perlin::improved();
    /// let (m, s): (f64, f64) = (n.inoise1(0.25, 3.5), n.inoise1_second_moment(0.25, 3.5));
    /// assert!(s >= m * m);
    /// ```
    #[must_use]
    pub fn inoise1_second_moment<T: Float>(&self, lo: T, hi: T) -> T {
        T::from_f64(self.second_moment_any::<1>([lo.to_f64()], [hi.to_f64()]))
    }
}
