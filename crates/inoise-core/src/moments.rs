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

use crate::fade::Fade;
use crate::float::{Float, widen};
use crate::grad::grad_of;
use crate::lattice::split;
use crate::period::Period;
use crate::perlin::Perlin;

/// Gauss–Legendre nodes on `[0, 1]`, 7 points: exact for polynomials of degree ≤ 13, and the
/// product of two basis functions of a cell has degree ≤ 12 (quintic fade; 8 for the cubic).
/// Values from the roots of the Legendre polynomial `P₇`, to 30 digits (each literal rounds
/// to the nearest `f64`).
#[allow(clippy::excessive_precision)]
const NODES: [f64; 7] = [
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
const WEIGHTS: [f64; 7] = [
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

/// The basis (and with `SLOPES` its derivatives) at `t` in a cell.
#[inline(always)]
fn basis<const SLOPES: bool>(fade: Fade, t: f64) -> [f64; 8] {
    let v = fade.at(t).to_array();
    let d = if SLOPES { fade.at_slope(t).to_array() } else { [0.0; 4] };
    [v[0], v[1], v[2], v[3], d[0], d[1], d[2], d[3]]
}

/// [`Products`] over `[u0, u1]` (`u0 ≤ u1` in `[0, 1]`): at the point for `u0 == u1`, else
/// by Gauss–Legendre on the piece, exact for these polynomials up to rounding (every weight
/// positive, so no cancellation).
fn products<const SLOPES: bool>(fade: Fade, u0: f64, u1: f64) -> Products {
    let n = if SLOPES { 8 } else { 4 };
    let mut out = Products::ZERO;
    let mut add = |weight: f64, b: &[f64; 8]| {
        for (p, &bp) in b.iter().enumerate().take(n) {
            out.means[p] += weight * bp;
            // The upper triangle; the lower one is copied below.
            for (o, &bq) in out.products[p].iter_mut().zip(b).skip(p).take(n - p) {
                *o += weight * bp * bq;
            }
        }
    };
    if u0 == u1 {
        add(1.0, &basis::<SLOPES>(fade, u0));
    } else {
        let h = u1 - u0;
        for (&x, &w) in NODES.iter().zip(&WEIGHTS) {
            add(w, &basis::<SLOPES>(fade, u0 + h * x));
        }
    }
    for p in 0..n {
        for q in 0..p {
            out.products[p][q] = out.products[q][p];
        }
    }
    out
}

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
    tables: [Products; 3],
}

impl Axis {
    /// The cells of `[lo, hi]` (finite, `lo ≤ hi`) along an axis of period `period`.
    fn new<const SLOPES: bool>(fade: Fade, period: Period, lo: f64, hi: f64) -> Self {
        let residue = |s: &crate::lattice::Split| {
            if period == Period::PLAIN { s.residue } else { period.residue(s.cell) }
        };
        let (a, b) = (split(lo), split(hi));
        let mut axis = Self { period, segments: [Segment::EMPTY; 4], tables: [Products::ZERO; 3] };
        if a.cell == b.cell {
            // One piece, or one point.
            axis.tables[1] = products::<SLOPES>(fade, a.t, b.t);
            axis.segments[0] = Segment { start: residue(&a), len: 1, weight: 1.0, table: 1 };
            return axis;
        }
        let width = hi - lo;
        let (ra, rb) = (residue(&a), residue(&b));
        axis.tables[0] = products::<SLOPES>(fade, 0.0, 1.0);
        let first = if a.t == 0.0 {
            0
        } else {
            axis.tables[1] = products::<SLOPES>(fade, a.t, 1.0);
            1
        };
        axis.segments[0] = Segment { start: ra, len: 1, weight: (1.0 - a.t) / width, table: first };
        if b.t > 0.0 {
            axis.tables[2] = products::<SLOPES>(fade, 0.0, b.t);
            axis.segments[1] = Segment { start: rb, len: 1, weight: b.t / width, table: 2 };
        }
        // The whole cells between: `q` full periods and `m` residues more, from the one above
        // `a`'s cell. `b.cell − a.cell − 1` is an integer-valued float (any magnitude).
        let count = b.cell - a.cell - 1.0;
        if count >= 1.0 {
            let p = period.len();
            let m = u16::from(period.residue(count));
            let q = (count - f64::from(m)) / f64::from(p);
            let first = period.add(ra, 1);
            if m > 0 {
                axis.segments[2] = Segment { start: first, len: m, weight: (q + 1.0) / width, table: 0 };
            }
            if q > 0.0 {
                let rest = period.add(first, m);
                axis.segments[3] = Segment { start: rest, len: p - m, weight: q / width, table: 0 };
            }
        }
        axis
    }

    /// Every cell with a weight: its residue, weight and table.
    fn cells(&self) -> impl Iterator<Item = (u8, f64, &Products)> + '_ {
        self.segments.iter().filter(|s| s.len > 0 && s.weight != 0.0).flat_map(move |s| {
            let table = &self.tables[usize::from(s.table)];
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
fn quadratic<const D: usize>(
    c: &[f64; 256],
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
fn linear<const D: usize>(c: &[f64; 256], tables: [&Products; D], offsets: [usize; D]) -> f64 {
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
/// `∫ ∇n ∇nᵀ`, row by row.
#[inline(always)]
fn cell_moments<const D: usize, const SLOPES: bool>(
    c: &[f64; 256],
    tables: [&Products; D],
    out: &mut [f64; 14],
) {
    if !SLOPES {
        out[0] = quadratic::<D>(c, tables, [0; D], [0; D]);
        return;
    }
    for a in 0..D {
        let mut offsets = [0; D];
        offsets[a] = 4;
        out[a] = linear::<D>(c, tables, offsets);
    }
    let mut k = D;
    for a in 0..D {
        for b in a..D {
            let (mut rows, mut cols) = ([0; D], [0; D]);
            rows[a] = 4;
            cols[b] = 4;
            out[k] = quadratic::<D>(c, tables, rows, cols);
            k += 1;
        }
    }
}

/// The coefficient tensor of the cell whose low corner has residues `low`: for each corner
/// (axis `e` up where bit `D − 1 − e` is set) and gradient component `k`, `g_k` at the index
/// whose digit is `2 + up` on axis `k` (`ψ`) and `up` elsewhere (`w`).
#[inline(always)]
fn coefficients<const D: usize>(perm: &[u8; 256], periods: &[Period; D], low: [u8; D]) -> [f64; 256] {
    let mut c = [0.0; 256];
    for corner in 0..(1usize << D) {
        let up = |e: usize| (corner >> (D - 1 - e)) & 1;
        let mut hash = 0u8;
        for e in 0..D {
            let r = if up(e) == 1 { periods[e].add(low[e], 1) } else { low[e] };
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

/// The box moments in `f64`, as [`cell_moments`] lays them out, but means over the box. NaN
/// everywhere if a coordinate is not finite.
fn box_moments<const D: usize, const SLOPES: bool>(perlin: &Perlin, lo: [f64; D], hi: [f64; D]) -> [f64; 14] {
    const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
    if lo.iter().chain(&hi).any(|x| !x.is_finite()) {
        return [f64::NAN; 14];
    }
    let periods = Period::of::<D>(perlin.period());
    let axes: [Axis; D] = core::array::from_fn(|e| {
        let (a, b) = if lo[e] <= hi[e] { (lo[e], hi[e]) } else { (hi[e], lo[e]) };
        Axis::new::<SLOPES>(perlin.fade(), periods[e], a, b)
    });
    let mut total = [0.0; 14];
    let mut cell = [0.0; 14];
    let mut visit = |low: [u8; D], weight: f64, tables: [&Products; D]| {
        let c = coefficients::<D>(perlin.permutation(), &periods, low);
        cell_moments::<D, SLOPES>(&c, tables, &mut cell);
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
    let zero = &axes[0].tables[0];
    let mut tables = [zero; D];
    walk(axes, 0, &mut [0; D], 1.0, &mut tables, visit);
}

impl Perlin {
    /// The mean of `n²` over the box `[lo, hi]` in `f64`.
    pub(crate) fn second_moment_any<const D: usize>(&self, lo: [f64; D], hi: [f64; D]) -> f64 {
        box_moments::<D, false>(self, lo, hi)[0]
    }

    /// The mean gradient and the mean of `∇n ∇nᵀ` over the box `[lo, hi]` in `f64`, the latter
    /// as a symmetric matrix.
    pub(crate) fn slope_stats_any<const D: usize>(
        &self,
        lo: [f64; D],
        hi: [f64; D],
    ) -> ([f64; D], [[f64; D]; D]) {
        let m = box_moments::<D, true>(self, lo, hi);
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

    /// The mean of `∇n ∇nᵀ` over the box `[lo, hi]` in `f64`, as a symmetric matrix.
    pub(crate) fn slope_moments_any<const D: usize>(&self, lo: [f64; D], hi: [f64; D]) -> [[f64; D]; D] {
        self.slope_stats_any(lo, hi).1
    }
}

macro_rules! second_moments {
    ($(($name:ident, $d:literal, $mean:ident)),*) => {
        impl Perlin {
            $(
                #[doc = concat!("The exact mean of `n²` over the box `[lo, hi]`, `n` the field's [`noise", stringify!($d), "`](Self::noise", stringify!($d), "): with [`", stringify!($mean), "`](Self::", stringify!($mean), ") it gives the noise's variance over the box, `second_moment − mean²`.\n\nBoxes follow `", stringify!($mean), "`'s conventions: corners in any order, a zero-width axis the value along it, all zero-width the square of the point value, NaN or ±∞ anywhere NaN. Exact up to rounding for any finite box (docs/MATH.md §10). The cost grows with the number of lattice cells the box meets, at most the axis's period plus two per axis, so a box of any size costs a bounded amount.\n\n```\n# extern crate inoise_core as inoise;\nlet n = inoise::Perlin::improved();\nlet (lo, hi) = ([0.3; ", stringify!($d), "], [1.7; ", stringify!($d), "]);\nlet (mean, second): (f64, f64) = (n.", stringify!($mean), "(lo, hi), n.", stringify!($name), "(lo, hi));\nassert!(second >= mean * mean);\n// A point box is the square of the point value.\nlet v: f64 = n.noise", stringify!($d), "([0.3; ", stringify!($d), "]);\nassert!((n.", stringify!($name), "([0.3; ", stringify!($d), "], [0.3; ", stringify!($d), "]) - v * v).abs() < 1e-15);\n```")]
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
