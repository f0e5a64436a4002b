//! The properties `inoise` is fuzzed against (`fuzz/`), as ordinary Rust so that the stable
//! test suite replays the committed corpus and every regression input
//! (`tests/fuzz_replay.rs`). Each property returns `Err` with a replayable description (inputs
//! in decimal and bits) when it fails.
//!
//! ```
//! use arbitrary::{Arbitrary, Unstructured};
//! let bytes = [7u8; 256];
//! let input = inoise_props::Boxes::arbitrary(&mut Unstructured::new(&bytes)).unwrap();
//! assert!(inoise_props::huge_coords(&input).is_ok());
//! ```

pub mod reference;

use arbitrary::Arbitrary;
use inoise::simd::wide::{f32x4, f32x8, f64x4, f64x8};
use inoise::simd::{batch, lanes, Lane};
use inoise::{Fbm, Float, Perlin, BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D};
use reference::{inoise, noise, reference as quadrature_mean, show};

/// Which field to test: the reference table with either fade, or a seeded shuffle.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Field {
    /// [`Perlin::improved`].
    Improved,
    /// [`Perlin::classic`].
    Classic,
    /// [`Perlin::seeded`].
    Seeded(u64),
}

impl Field {
    /// The noise field.
    #[must_use]
    pub fn perlin(self) -> Perlin {
        match self {
            Self::Improved => Perlin::improved(),
            Self::Classic => Perlin::classic(),
            Self::Seeded(s) => Perlin::seeded(s),
        }
    }
}

/// Eight boxes in 4D as raw `f64` bit patterns (lower dimensions use the leading axes).
#[derive(Arbitrary, Clone, Debug)]
pub struct Boxes {
    /// The field.
    pub field: Field,
    /// Low corners, any bits.
    pub lo: [[u64; 4]; 8],
    /// High corners, any bits.
    pub hi: [[u64; 4]; 8],
    /// Shifts in periods per axis, for `huge_coords`.
    pub shift: [i16; 4],
}

fn bits(v: [u64; 4]) -> [f64; 4] {
    v.map(f64::from_bits)
}

fn same(got: f64, want: f64, tol: f64) -> bool {
    (got.is_nan() && want.is_nan()) || (got - want).abs() <= tol
}

const BOUNDS: [f64; 4] = [BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D];

fn first<const D: usize>(v: [f64; 4]) -> [f64; D] {
    core::array::from_fn(|e| v[e])
}

/// Scalar results of all eight functions for one lane of input.
fn scalar_all<T: Float>(n: &Perlin, p: [T; 4], q: [T; 4]) -> [f64; 8] {
    [
        n.noise1(p[0]).to_f64(),
        n.noise2([p[0], p[1]]).to_f64(),
        n.noise3([p[0], p[1], p[2]]).to_f64(),
        n.noise4(p).to_f64(),
        n.inoise1(p[0], q[0]).to_f64(),
        n.inoise2([p[0], p[1]], [q[0], q[1]]).to_f64(),
        n.inoise3([p[0], p[1], p[2]], [q[0], q[1], q[2]]).to_f64(),
        n.inoise4(p, q).to_f64(),
    ]
}

fn lanes_all<L: Lane>(n: &Perlin, l: [L; 4], h: [L; 4]) -> [L::Array; 8] {
    [
        lanes::noise1(n, l[0]).to_array(),
        lanes::noise2(n, [l[0], l[1]]).to_array(),
        lanes::noise3(n, [l[0], l[1], l[2]]).to_array(),
        lanes::noise4(n, l).to_array(),
        lanes::inoise1(n, l[0], h[0]).to_array(),
        lanes::inoise2(n, [l[0], l[1]], [h[0], h[1]]).to_array(),
        lanes::inoise3(n, [l[0], l[1], l[2]], [h[0], h[1], h[2]]).to_array(),
        lanes::inoise4(n, l, h).to_array(),
    ]
}

/// Every lane of every lane function against the scalar core, within `tol`: lane `i` takes
/// box `(start + i) mod len` of `lo`/`hi` (4D corners; lower dimensions use leading axes).
///
/// # Errors
/// The first disagreement, replayable.
pub fn lanes_agree<L: Lane>(
    n: &Perlin,
    lo: &[[f64; 4]],
    hi: &[[f64; 4]],
    start: usize,
    tol: f64,
) -> Result<(), String> {
    let len = lo.len().min(hi.len()).max(1);
    let fill = |src: &[[f64; 4]], e: usize| {
        let mut a = L::zeros();
        for (i, s) in a.as_mut().iter_mut().enumerate() {
            *s = L::Scalar::from_f64(src.get((start + i) % len).map_or(0.0, |p| p[e]));
        }
        a
    };
    let la: [L::Array; 4] = core::array::from_fn(|e| fill(lo, e));
    let ha: [L::Array; 4] = core::array::from_fn(|e| fill(hi, e));
    let got = lanes_all(n, la.map(L::from_array), ha.map(L::from_array));
    for lane in 0..L::LANES {
        let p: [L::Scalar; 4] = core::array::from_fn(|e| la[e].as_ref()[lane]);
        let q: [L::Scalar; 4] = core::array::from_fn(|e| ha[e].as_ref()[lane]);
        let want = scalar_all(n, p, q);
        for (f, (g, w)) in got.iter().zip(want).enumerate() {
            let g = g.as_ref()[lane].to_f64();
            if !same(g, w, tol) {
                return Err(format!(
                    "{}-lane function {f} lane {lane}: {g:e} vs scalar {w:e}\n lo = [{}]\n hi = [{}]",
                    L::LANES,
                    show(p.map(Float::to_f64)),
                    show(q.map(Float::to_f64))
                ));
            }
        }
    }
    Ok(())
}

/// Lanes of every width and the batch functions agree with the scalar core within the
/// contract (1e-14 f64, 1e-6 f32), batch fBm with the scalar `Fbm` within 1e-14 per unit of
/// amplitude, NaN exactly where the scalar core gives NaN, which is exactly where an input is
/// NaN or ±∞.
///
/// # Errors
/// The first disagreement, replayable.
pub fn simd_vs_scalar(input: &Boxes) -> Result<(), String> {
    let n = input.field.perlin();
    let lo = input.lo.map(bits);
    let hi = input.hi.map(bits);
    lanes_agree::<f64x4>(&n, &lo, &hi, 0, 1e-14)?;
    lanes_agree::<f64x8>(&n, &lo, &hi, 0, 1e-14)?;
    lanes_agree::<f32x8>(&n, &lo, &hi, 0, 1e-6)?;
    lanes_agree::<f32x4>(&n, &lo, &hi, 0, 1e-6)?;
    // Batches, 7 elements (a partial vector) of 3D points and 2D boxes, f64 and f32.
    let pts: Vec<[f64; 3]> = lo.iter().take(7).map(|p| first::<3>(*p)).collect();
    let mut out = vec![0.0; 7];
    batch::noise3(&n, &pts, &mut out);
    let (l2, h2): (Vec<[f32; 2]>, Vec<[f32; 2]>) = lo
        .iter()
        .zip(&hi)
        .take(7)
        .map(|(a, b)| ([a[0] as f32, a[1] as f32], [b[0] as f32, b[1] as f32]))
        .unzip();
    let mut out32 = vec![0.0f32; 7];
    batch::inoise2(&n, &l2, &h2, &mut out32);
    for i in 0..7 {
        let w = n.noise3(pts[i]);
        if !same(out[i], w, 1e-14) {
            return Err(format!("batch noise3[{i}]: {:e} vs {w:e} at [{}]", out[i], show(pts[i])));
        }
        let w = f64::from(n.inoise2(l2[i], h2[i]));
        if !same(f64::from(out32[i]), w, 1e-6) {
            return Err(format!("batch inoise2 f32[{i}]: {} vs {w:e}: {:?}..{:?}", out32[i], l2[i], h2[i]));
        }
    }
    // Batch fBm (4 octaves) over the 3D boxes: each octave within 1e-14 of the core's.
    let fbm = Fbm::new(n, 4, 2.0, 0.5).map_err(|e| e.to_string())?;
    let (l3, h3): (Vec<[f64; 3]>, Vec<[f64; 3]>) =
        lo.iter().zip(&hi).map(|(a, b)| (first::<3>(*a), first::<3>(*b))).unzip();
    let mut out = vec![0.0; l3.len()];
    batch::ifbm3(&fbm, &l3, &h3, &mut out);
    for (i, o) in out.iter().enumerate() {
        let w: f64 = fbm.ifbm3(l3[i], h3[i]);
        if !same(*o, w, 1.875e-14) {
            return Err(format!("batch ifbm3[{i}]: {o:e} vs {w:e}: [{}]..[{}]", show(l3[i]), show(h3[i])));
        }
    }
    // NaN iff an input is not finite.
    for (a, b) in lo.iter().zip(&hi) {
        let m = n.inoise4(*a, *b);
        let finite = a.iter().chain(b).all(|v| v.is_finite());
        if m.is_nan() == finite {
            return Err(format!("inoise4 = {m} for lo = [{}], hi = [{}]", show(*a), show(*b)));
        }
    }
    Ok(())
}

/// For finite boxes: the twin shifted by whole periods (where the shift is exact) has the
/// same mean; the mean is finite and within the noise's bound; swapping the corners keeps it.
///
/// # Errors
/// The first failure, replayable.
pub fn huge_coords(input: &Boxes) -> Result<(), String> {
    let n = input.field.perlin();
    for (a, b) in input.lo.iter().zip(&input.hi) {
        let (lo, hi) = (bits(*a), bits(*b));
        if !lo.iter().chain(&hi).all(|v| v.is_finite()) {
            continue;
        }
        let (mut lo2, mut hi2) = (lo, hi);
        for e in 0..4 {
            let s = 256.0 * f64::from(input.shift[e]);
            // Only where both ends shift exactly (otherwise it is another box).
            if (lo[e] + s) - s == lo[e]
                && (hi[e] + s) - s == hi[e]
                && (lo[e] + s).is_finite()
                && (hi[e] + s).is_finite()
            {
                lo2[e] = lo[e] + s;
                hi2[e] = hi[e] + s;
            }
        }
        macro_rules! dim {
            ($d:literal) => {{
                let (l, h, l2, h2) = (first::<$d>(lo), first::<$d>(hi), first::<$d>(lo2), first::<$d>(hi2));
                let m = inoise(&n, l, h);
                let twin = inoise(&n, l2, h2);
                let swapped = inoise(&n, h, l);
                let ctx =
                    || format!("{}D lo = [{}], hi = [{}], shifted lo = [{}]", $d, show(l), show(h), show(l2));
                if !m.is_finite() || m.abs() > BOUNDS[$d - 1] {
                    return Err(format!("mean {m:e} not finite within the bound: {}", ctx()));
                }
                if (m - twin).abs() > 1e-12 {
                    return Err(format!("period: {m:e} vs shifted {twin:e}: {}", ctx()));
                }
                if m.to_bits() != swapped.to_bits() {
                    return Err(format!("swap: {m:e} vs {swapped:e}: {}", ctx()));
                }
            }};
        }
        dim!(1);
        dim!(2);
        dim!(3);
        dim!(4);
    }
    Ok(())
}

/// A point and a shrink schedule, for `tiny_boxes`.
#[derive(Arbitrary, Clone, Debug)]
pub struct Point {
    /// The field.
    pub field: Field,
    /// The point, any bits.
    pub p: [u64; 4],
    /// Relative shape of the box around it, per axis.
    pub shape: [u8; 4],
}

/// As a box shrinks around a point its mean converges to the point value, within the
/// Lipschitz bound `D·12.5·ε` (see `tests/properties.rs`), and the zero-width box is it.
///
/// # Errors
/// The first failure, replayable.
pub fn tiny_boxes(input: &Point) -> Result<(), String> {
    let n = input.field.perlin();
    let p = bits(input.p);
    if !p.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    macro_rules! dim {
        ($d:literal) => {{
            let c = first::<$d>(p);
            let v = noise(&n, c);
            let zero = inoise(&n, c, c);
            if zero.to_bits() != v.to_bits() {
                return Err(format!("zero-width box {zero:e} vs noise {v:e} at [{}]", show(c)));
            }
            for k in [4, 12, 20, 30] {
                let eps = 0.5f64.powi(k);
                let lo: [f64; $d] = core::array::from_fn(|e| c[e] - eps * f64::from(input.shape[e]) / 255.0);
                let hi: [f64; $d] = core::array::from_fn(|e| c[e] + eps);
                // The box as rounded: its half-widths bound the distance to the point.
                let reach: f64 = (0..$d).map(|e| (hi[e] - c[e]).max(c[e] - lo[e])).sum();
                let m = inoise(&n, lo, hi);
                if (m - v).abs() > 12.5 * reach + 1e-13 {
                    return Err(format!(
                        "{}D eps 2^-{k}: mean {m:e} vs noise {v:e} (reach {reach:e}) at [{}]",
                        $d,
                        show(c)
                    ));
                }
            }
        }};
    }
    dim!(1);
    dim!(2);
    dim!(3);
    dim!(4);
    Ok(())
}

/// A box near the origin spanning at most 3 cells per axis, for `quadrature`.
#[derive(Arbitrary, Clone, Debug)]
pub struct SmallBox {
    /// The field.
    pub field: Field,
    /// Low corner, mapped into [-300, 300).
    pub lo: [u32; 3],
    /// Width per axis, mapped into [0, 3].
    pub width: [u32; 3],
}

/// `inoise` equals Gauss–Legendre quadrature of `noise` within 1e-12 (f64), 1D to 3D.
///
/// # Errors
/// The first failure, replayable.
pub fn quadrature(input: &SmallBox) -> Result<(), String> {
    let n = input.field.perlin();
    let lo = input.lo.map(|v| f64::from(v) / f64::from(u32::MAX) * 600.0 - 300.0);
    let hi: [f64; 3] =
        core::array::from_fn(|e| lo[e] + f64::from(input.width[e]) / f64::from(u32::MAX) * 3.0);
    macro_rules! dim {
        ($d:literal) => {{
            let (l, h): ([f64; $d], [f64; $d]) =
                (core::array::from_fn(|e| lo[e]), core::array::from_fn(|e| hi[e]));
            let (got, want) = (inoise(&n, l, h), quadrature_mean(&n, l, h));
            if (got - want).abs() > 1e-12 {
                return Err(format!(
                    "{}D: {got:e} vs quadrature {want:e}\n lo = [{}]\n hi = [{}]",
                    $d,
                    show(l),
                    show(h)
                ));
            }
        }};
    }
    dim!(1);
    dim!(2);
    dim!(3);
    Ok(())
}
