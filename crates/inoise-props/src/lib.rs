//! The properties `inoise` is fuzzed against (`fuzz/`), as ordinary Rust so that the stable
//! test suite replays the committed corpus and every regression input
//! (`tests/suite/fuzz_replay.rs`). Each property returns `Err` with a replayable description (inputs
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
use inoise::simd::batch::BatchFloat;
use inoise::simd::wide::{f32x4, f32x8, f64x4, f64x8};
use inoise::simd::{Backend, Batch, Lane, lanes};
use inoise::{BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D, Fbm, Float, Footprint, Grid, GridError, Perlin};
use inoise_core::testing::{EDGE_COUNT, edge_coordinates, tolerance};
use reference::{inoise, reference as quadrature_mean, show};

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
    /// Shifts in periods per axis, for `huge_coords`; the scale of the grid steps ([`grid_case`]).
    pub shift: [i16; 4],
    /// A period per axis (`0` standing for 256) to make the field periodic, or the plain field.
    pub period: Option<[u8; 4]>,
}

impl Boxes {
    /// The field, with the input's periods if it has them.
    ///
    /// # Errors
    /// If `with_period` refused a period in `1..=256` (it should not).
    pub fn perlin(&self) -> Result<Perlin, String> {
        let n = self.field.perlin();
        match self.period {
            None => Ok(n),
            Some(p) => {
                n.with_period(p.map(|v| if v == 0 { 256 } else { u16::from(v) })).map_err(|e| e.to_string())
            }
        }
    }
}

fn bits(v: [u64; 4]) -> [f64; 4] {
    v.map(coordinate)
}

/// A fuzzed coordinate: the `k`-th of the shared edge cases
/// ([`inoise_core::testing::edge_coordinates`]) for the bit patterns `k` below their count
/// (subnormals that the edge cases stand for), so one small integer reaches each; any other
/// pattern is that `f64`.
#[must_use]
pub fn coordinate(bits: u64) -> f64 {
    let edge = usize::try_from(bits).ok().filter(|&k| k < EDGE_COUNT);
    edge.and_then(|k| edge_coordinates().nth(k)).unwrap_or_else(|| f64::from_bits(bits))
}

/// `[0, 1)` from a pattern's top 53 bits.
#[allow(clippy::cast_precision_loss)]
fn unit(b: u64) -> f64 {
    (b >> 11) as f64 / 9_007_199_254_740_992.0
}

/// A coordinate near the origin: the `k`-th shared edge case for the patterns `k` below their
/// count, else a position in `[−1000, 1000)` from the top 53 bits.
fn near(b: u64) -> f64 {
    let edge = usize::try_from(b).ok().filter(|&k| k < EDGE_COUNT);
    edge.and_then(|k| edge_coordinates().nth(k)).unwrap_or_else(|| 2000.0 * unit(b) - 1000.0)
}

/// The boxes of a [`Boxes`] input for the SIMD agreement. One input in eight (the low three
/// bits of its first pattern all set) takes any corners ([`coordinate`]): nearly always huge
/// boxes, which every backend hands to the scalar core's large-box path. The others are boxes
/// crossing at most a lattice line or two per axis, where the SIMD kernels do the work: each near corner is one of the
/// shared edge cases for the patterns below their count, else a position in `[−1000, 1000)`
/// from the top 53 bits; each far corner is the near one plus an offset in `[−½, ½)` cells
/// from its pattern's top 53 bits (the pattern 0: zero, a degenerate axis).
#[must_use]
pub fn simd_boxes(input: &Boxes) -> ([[f64; 4]; 8], [[f64; 4]; 8]) {
    if input.lo[0][0] & 7 == 7 {
        return (input.lo.map(bits), input.hi.map(bits));
    }
    let lo = input.lo.map(|p| p.map(near));
    let mut hi = lo;
    for (h, raw) in hi.iter_mut().zip(&input.hi) {
        for (x, &b) in h.iter_mut().zip(raw) {
            if b != 0 {
                *x += unit(b) - 0.5;
            }
        }
    }
    (lo, hi)
}

const BOUNDS: [f64; 4] = [BOUND_1D, BOUND_2D, BOUND_3D, BOUND_4D];

fn first<T: Copy, const D: usize>(v: [T; 4]) -> [T; D] {
    core::array::from_fn(|e| v[e])
}

/// The first `D` of three axes.
fn lead<T: Copy, const D: usize>(v: [T; 3]) -> [T; D] {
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

/// `got` and `want` have the same bits, or are both NaN. (Which NaN an operation on two NaNs
/// returns is left open by IEEE 754 and by the compiler, which may swap an addition's
/// operands; NaN in, NaN out is the contract, not the payload.)
pub fn same_bits(got: f64, want: f64) -> bool {
    got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan())
}

/// Whether a grid's texel mean `got` agrees with the pointwise mean `want` of the same texel:
/// both NaN, or within [`tolerance::ROUNDING`] (two orders of evaluation of one sum; the
/// fields here have amplitudes summing below 2), or in `f32` the same value or a neighbour
/// (each rounds an `f64` mean that close to the other's once; near zero, where an `f32` step
/// is finer than the `f64` rounding, the absolute bound is the one that holds).
#[must_use]
pub fn texel_mean_agrees<T: Float>(got: T, want: T) -> bool {
    let (g, w) = (got.to_f64(), want.to_f64());
    if g.is_nan() || w.is_nan() {
        return g.is_nan() && w.is_nan();
    }
    if (g - w).abs() <= tolerance::ROUNDING {
        return true;
    }
    if core::mem::size_of::<T>() == 8 {
        return false;
    }
    #[allow(clippy::cast_possible_truncation)]
    let order = |v: f64| {
        let bits = i64::from((v as f32).to_bits());
        if bits < 0x8000_0000 { bits } else { 0x8000_0000 - bits }
    };
    (order(g) - order(w)).abs() <= 1
}

/// Every lane of every lane function against the scalar core, bit for bit: lane `i` takes
/// box `(start + i) mod len` of `lo`/`hi` (4D corners; lower dimensions use leading axes).
///
/// # Errors
/// The first disagreement, replayable.
pub fn lanes_agree<L: Lane>(
    n: &Perlin,
    lo: &[[f64; 4]],
    hi: &[[f64; 4]],
    start: usize,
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
            if !same_bits(g, w) {
                return Err(format!(
                    "{}-lane function {f} lane {lane} on {}: {g:e} vs scalar {w:e}\n lo = [{}]\n hi = [{}]",
                    L::LANES,
                    Backend::active(),
                    show(p.map(Float::to_f64)),
                    show(q.map(Float::to_f64))
                ));
            }
        }
    }
    Ok(())
}

/// The `f32` evaluation's lane functions (`lanes::single_noise2`, `single_noise3`,
/// `single_inoise2`, `single_inoise3`, on the active backend) against its scalar core
/// (`Single::noise2` and the others), bit for bit: lane `i` takes the point or box `(start +
/// i) mod len` of `lo` (to `hi`), rounded to `f32`.
///
/// # Errors
/// The first disagreement, replayable.
pub fn single_lanes_agree(n: &Perlin, lo: &[[f64; 4]], hi: &[[f64; 4]], start: usize) -> Result<(), String> {
    let single = n.single();
    let len = lo.len().min(hi.len()).max(1);
    #[allow(clippy::cast_possible_truncation)]
    let axis = |src: &[[f64; 4]], e: usize| -> [f32; 8] {
        core::array::from_fn(|i| src.get((start + i) % len).map_or(0.0, |p| p[e] as f32))
    };
    let (a, b) = ([0, 1, 2].map(|e| axis(lo, e)), [0, 1, 2].map(|e| axis(hi, e)));
    let (v, w) = (a.map(f32x8::from), b.map(f32x8::from));
    let got = [
        lanes::single_noise2(&single, [v[0], v[1]]),
        lanes::single_noise3(&single, v),
        lanes::single_inoise2(&single, [v[0], v[1]], [w[0], w[1]]),
        lanes::single_inoise3(&single, v, w),
    ];
    for lane in 0..8 {
        let (p, q) = (a.map(|x| x[lane]), b.map(|x| x[lane]));
        let want = [
            single.noise2([p[0], p[1]]),
            single.noise3(p),
            single.inoise2([p[0], p[1]], [q[0], q[1]]),
            single.inoise3(p, q),
        ];
        let names = ["single_noise2", "single_noise3", "single_inoise2", "single_inoise3"];
        for (f, (g, w)) in got.iter().map(|g| g.to_array()[lane]).zip(want).enumerate() {
            if !same_bits(f64::from(g), f64::from(w)) {
                let d = if f % 2 == 0 { 2 } else { 3 };
                let show = |c: [f32; 3]| -> String {
                    c[..d]
                        .iter()
                        .map(|x| format!("{x:e} ({:#010x})", x.to_bits()))
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                return Err(format!(
                    "{} lane {lane} on {}: {g:e} vs scalar {w:e} at [{}] (to [{}] for boxes)",
                    names[f],
                    Backend::active(),
                    show(p),
                    show(q)
                ));
            }
        }
    }
    Ok(())
}

/// The `f32` evaluation's batches (`Batch<Single>`: `noise2`, `noise3`, `inoise2`, `inoise3`)
/// on `backend` against `Single` element by element, bit for bit, over the boxes `lo[i]..hi[i]`
/// rounded to `f32` (points are the low corners).
///
/// # Errors
/// The first disagreement, replayable.
pub fn single_batches_agree(
    n: &Perlin,
    backend: Backend,
    lo: &[[f64; 4]],
    hi: &[[f64; 4]],
) -> Result<(), String> {
    let single = n.single();
    let batch = Batch::with_backend(&single, backend).map_err(|e| e.to_string())?;
    let len = lo.len().min(hi.len());
    #[allow(clippy::cast_possible_truncation)]
    let narrow = |v: &[[f64; 4]]| -> Vec<[f32; 4]> { v[..len].iter().map(|p| p.map(|x| x as f32)).collect() };
    let (l, h) = (narrow(lo), narrow(hi));
    let two = |v: &[[f32; 4]]| -> Vec<[f32; 2]> { v.iter().map(|p| [p[0], p[1]]).collect() };
    let three = |v: &[[f32; 4]]| -> Vec<[f32; 3]> { v.iter().map(|p| [p[0], p[1], p[2]]).collect() };
    let (l2, h2, l3, h3) = (two(&l), two(&h), three(&l), three(&h));
    let mut out = vec![0.0f32; len];
    let show =
        |p: &[f32]| p.iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ");
    let check = |what: &str, out: &[f32], want: &dyn Fn(usize) -> f32| -> Result<(), String> {
        for (i, &g) in out.iter().enumerate() {
            let w = want(i);
            if !same_bits(f64::from(g), f64::from(w)) {
                return Err(format!(
                    "Batch<Single>::{what} on {backend}, element {i} of {len}: {g:e} vs Single {w:e}\n lo = [{}]\n hi = [{}]",
                    show(&l[i]),
                    show(&h[i])
                ));
            }
        }
        Ok(())
    };
    batch.noise2(&l2, &mut out).map_err(|e| e.to_string())?;
    check("noise2", &out, &|i| single.noise2(l2[i]))?;
    batch.noise3(&l3, &mut out).map_err(|e| e.to_string())?;
    check("noise3", &out, &|i| single.noise3(l3[i]))?;
    batch.inoise2(&l2, &h2, &mut out).map_err(|e| e.to_string())?;
    check("inoise2", &out, &|i| single.inoise2(l2[i], h2[i]))?;
    batch.inoise3(&l3, &h3, &mut out).map_err(|e| e.to_string())?;
    check("inoise3", &out, &|i| single.inoise3(l3[i], h3[i]))
}

/// The `f32` evaluation's fBm batches (`Batch<SingleFbm>`: `fbm2`, `fbm3`) on `backend`
/// against `SingleFbm` point by point, bit for bit, at the points of `lo` rounded to `f32`.
///
/// # Errors
/// The first disagreement, replayable.
pub fn single_fbm_batches_agree(fbm: &Fbm, backend: Backend, lo: &[[f64; 4]]) -> Result<(), String> {
    let single = fbm.single();
    let batch = Batch::with_backend(&single, backend).map_err(|e| e.to_string())?;
    #[allow(clippy::cast_possible_truncation)]
    let p: Vec<[f32; 4]> = lo.iter().map(|p| p.map(|x| x as f32)).collect();
    let p2: Vec<[f32; 2]> = p.iter().map(|q| [q[0], q[1]]).collect();
    let p3: Vec<[f32; 3]> = p.iter().map(|q| [q[0], q[1], q[2]]).collect();
    let mut out = vec![0.0f32; p.len()];
    let show =
        |q: &[f32]| q.iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ");
    let check = |what: &str, out: &[f32], want: &dyn Fn(usize) -> (f32, String)| -> Result<(), String> {
        for (i, &g) in out.iter().enumerate() {
            let (w, at) = want(i);
            if !same_bits(f64::from(g), f64::from(w)) {
                return Err(format!(
                    "Batch<SingleFbm>::{what} on {backend}, element {i}: {g:e} vs {w:e} at [{at}]"
                ));
            }
        }
        Ok(())
    };
    batch.fbm2(&p2, &mut out).map_err(|e| e.to_string())?;
    check("fbm2", &out, &|i| (single.fbm2(p2[i]), show(&p2[i])))?;
    batch.fbm3(&p3, &mut out).map_err(|e| e.to_string())?;
    check("fbm3", &out, &|i| (single.fbm3(p3[i]), show(&p3[i])))
}

/// All eight batch functions on `backend` against the scalar core, bit for bit, in `f64` and
/// in `f32`, over the boxes `lo[i]..hi[i]` (4D corners; lower dimensions use leading axes;
/// points are the low corners).
///
/// # Errors
/// The first disagreement, replayable.
pub fn batches_agree(n: &Perlin, backend: Backend, lo: &[[f64; 4]], hi: &[[f64; 4]]) -> Result<(), String> {
    let batch = Batch::with_backend(n, backend).map_err(|e| e.to_string())?;
    let len = lo.len().min(hi.len());
    let (lo, hi) = (&lo[..len], &hi[..len]);
    batches_agree_in::<f64>(n, &batch, lo, hi)?;
    let narrow =
        |v: &[[f64; 4]]| -> Vec<[f64; 4]> { v.iter().map(|p| p.map(|x| f64::from(x as f32))).collect() };
    batches_agree_in::<f32>(n, &batch, &narrow(lo), &narrow(hi))
}

fn batches_agree_in<T: inoise::simd::batch::BatchFloat>(
    n: &Perlin,
    batch: &Batch<'_>,
    lo: &[[f64; 4]],
    hi: &[[f64; 4]],
) -> Result<(), String> {
    let len = lo.len();
    let cast = |v: &[[f64; 4]]| -> Vec<[T; 4]> { v.iter().map(|p| p.map(T::from_f64)).collect() };
    let (l, h) = (cast(lo), cast(hi));
    let mut out = vec![T::default(); len];
    let check = |what: &str, out: &[T], scalar: &dyn Fn(usize) -> T| -> Result<(), String> {
        for (i, o) in out.iter().enumerate() {
            let (got, want) = (o.to_f64(), scalar(i).to_f64());
            if !same_bits(got, want) {
                return Err(format!(
                    "batch {what} ({}, {} bits) element {i} of {len}: {got:e} vs scalar {want:e}\n lo = [{}]\n hi = [{}]",
                    batch.backend(),
                    8 * core::mem::size_of::<T>(),
                    show(lo[i]),
                    show(hi[i])
                ));
            }
        }
        Ok(())
    };
    macro_rules! dim {
        ($d:literal, $noise:ident, $inoise:ident) => {{
            let a: Vec<[T; $d]> = l.iter().map(|p| first::<T, $d>(*p)).collect();
            let b: Vec<[T; $d]> = h.iter().map(|p| first::<T, $d>(*p)).collect();
            batch.$noise(&a, &mut out).map_err(|e| e.to_string())?;
            check(stringify!($noise), &out, &|i| n.$noise(a[i]))?;
            batch.$inoise(&a, &b, &mut out).map_err(|e| e.to_string())?;
            check(stringify!($inoise), &out, &|i| n.$inoise(a[i], b[i]))?;
        }};
    }
    let (a, b): (Vec<T>, Vec<T>) = l.iter().zip(&h).map(|(p, q)| (p[0], q[0])).unzip();
    batch.noise1(&a, &mut out).map_err(|e| e.to_string())?;
    check("noise1", &out, &|i| n.noise1(a[i]))?;
    batch.inoise1(&a, &b, &mut out).map_err(|e| e.to_string())?;
    check("inoise1", &out, &|i| n.inoise1(a[i], b[i]))?;
    dim!(2, noise2, inoise2);
    dim!(3, noise3, inoise3);
    dim!(4, noise4, inoise4);
    Ok(())
}

/// The batch fBm functions on `backend` (`fbm1..4`, `ifbm1..4`) against the scalar `Fbm`, bit
/// for bit, in `f64`.
///
/// # Errors
/// The first disagreement, replayable.
pub fn fbm_batches_agree(
    fbm: &Fbm,
    backend: Backend,
    lo: &[[f64; 4]],
    hi: &[[f64; 4]],
) -> Result<(), String> {
    let batch = Batch::with_backend(fbm, backend).map_err(|e| e.to_string())?;
    let len = lo.len().min(hi.len());
    let mut out = vec![0.0f64; len];
    let check = |what: &str, out: &[f64], scalar: &dyn Fn(usize) -> f64| -> Result<(), String> {
        for (i, &got) in out.iter().enumerate() {
            let want = scalar(i);
            if !same_bits(got, want) {
                return Err(format!(
                    "batch {what} ({backend}) element {i} of {len}: {got:e} vs scalar Fbm {want:e}\n lo = [{}]\n hi = [{}]",
                    show(lo[i]),
                    show(hi[i])
                ));
            }
        }
        Ok(())
    };
    macro_rules! dim {
        ($d:literal, $fbm:ident, $ifbm:ident) => {{
            let a: Vec<[f64; $d]> = lo[..len].iter().map(|p| first::<f64, $d>(*p)).collect();
            let b: Vec<[f64; $d]> = hi[..len].iter().map(|p| first::<f64, $d>(*p)).collect();
            batch.$fbm(&a, &mut out).map_err(|e| e.to_string())?;
            check(stringify!($fbm), &out, &|i| fbm.$fbm(a[i]))?;
            batch.$ifbm(&a, &b, &mut out).map_err(|e| e.to_string())?;
            check(stringify!($ifbm), &out, &|i| fbm.$ifbm(a[i], b[i]))?;
        }};
    }
    let (a, b): (Vec<f64>, Vec<f64>) = lo[..len].iter().zip(&hi[..len]).map(|(p, q)| (p[0], q[0])).unzip();
    batch.fbm1(&a, &mut out).map_err(|e| e.to_string())?;
    check("fbm1", &out, &|i| fbm.fbm1(a[i]))?;
    batch.ifbm1(&a, &b, &mut out).map_err(|e| e.to_string())?;
    check("ifbm1", &out, &|i| fbm.ifbm1(a[i], b[i]))?;
    dim!(2, fbm2, ifbm2);
    dim!(3, fbm3, ifbm3);
    dim!(4, fbm4, ifbm4);
    Ok(())
}

/// The derivative batch functions on `backend` (`noise1_deriv..4`, `inoise1_deriv..4`, and
/// for `fbm` its `fbm*_deriv`, `ifbm*_deriv`) against the scalar core, bit for bit, value and
/// gradient, in `f64`.
///
/// # Errors
/// The first disagreement, replayable.
pub fn slope_batches_agree(
    n: &Perlin,
    fbm: &Fbm,
    backend: Backend,
    lo: &[[f64; 4]],
    hi: &[[f64; 4]],
) -> Result<(), String> {
    let batch = Batch::with_backend(n, backend).map_err(|e| e.to_string())?;
    let fbatch = Batch::with_backend(fbm, backend).map_err(|e| e.to_string())?;
    let len = lo.len().min(hi.len());
    let (lo, hi) = (&lo[..len], &hi[..len]);
    let mut values = vec![0.0f64; len];
    let fail = |what: &str, i: usize, got: (f64, &[f64]), want: (f64, &[f64])| {
        format!(
            "batch {what} ({backend}) element {i} of {len}: {got:?} vs scalar {want:?}\n lo = [{}]\n hi = [{}]",
            show(lo[i]),
            show(hi[i])
        )
    };
    let agree = |got: (f64, &[f64]), want: (f64, &[f64])| {
        same_bits(got.0, want.0)
            && got.1.len() == want.1.len()
            && got.1.iter().zip(want.1).all(|(a, b)| same_bits(*a, *b))
    };
    macro_rules! dim {
        ($d:literal, $noise:ident, $inoise:ident, $fbm:ident, $ifbm:ident) => {{
            let a: Vec<[f64; $d]> = lo.iter().map(|p| first::<f64, $d>(*p)).collect();
            let b: Vec<[f64; $d]> = hi.iter().map(|p| first::<f64, $d>(*p)).collect();
            let mut grads = vec![[0.0f64; $d]; len];
            batch.$noise(&a, &mut values, &mut grads).map_err(|e| e.to_string())?;
            for i in 0..len {
                let (v, g) = n.$noise(a[i]);
                if !agree((values[i], &grads[i]), (v, &g)) {
                    return Err(fail(stringify!($noise), i, (values[i], &grads[i]), (v, &g)));
                }
            }
            batch.$inoise(&a, &b, &mut values, &mut grads).map_err(|e| e.to_string())?;
            for i in 0..len {
                let (v, g) = n.$inoise(a[i], b[i]);
                if !agree((values[i], &grads[i]), (v, &g)) {
                    return Err(fail(stringify!($inoise), i, (values[i], &grads[i]), (v, &g)));
                }
            }
            fbatch.$fbm(&a, &mut values, &mut grads).map_err(|e| e.to_string())?;
            for i in 0..len {
                let (v, g) = fbm.$fbm(a[i]);
                if !agree((values[i], &grads[i]), (v, &g)) {
                    return Err(fail(stringify!($fbm), i, (values[i], &grads[i]), (v, &g)));
                }
            }
            fbatch.$ifbm(&a, &b, &mut values, &mut grads).map_err(|e| e.to_string())?;
            for i in 0..len {
                let (v, g) = fbm.$ifbm(a[i], b[i]);
                if !agree((values[i], &grads[i]), (v, &g)) {
                    return Err(fail(stringify!($ifbm), i, (values[i], &grads[i]), (v, &g)));
                }
            }
        }};
    }
    let (a, b): (Vec<f64>, Vec<f64>) = lo.iter().zip(hi).map(|(p, q)| (p[0], q[0])).unzip();
    let mut grads = vec![0.0f64; len];
    batch.noise1_deriv(&a, &mut values, &mut grads).map_err(|e| e.to_string())?;
    for i in 0..len {
        let (v, g) = n.noise1_deriv(a[i]);
        if !agree((values[i], &[grads[i]]), (v, &[g])) {
            return Err(fail("noise1_deriv", i, (values[i], &[grads[i]]), (v, &[g])));
        }
    }
    batch.inoise1_deriv(&a, &b, &mut values, &mut grads).map_err(|e| e.to_string())?;
    for i in 0..len {
        let (v, g) = n.inoise1_deriv(a[i], b[i]);
        if !agree((values[i], &[grads[i]]), (v, &[g])) {
            return Err(fail("inoise1_deriv", i, (values[i], &[grads[i]]), (v, &[g])));
        }
    }
    dim!(2, noise2_deriv, inoise2_deriv, fbm2_deriv, ifbm2_deriv);
    dim!(3, noise3_deriv, inoise3_deriv, fbm3_deriv, ifbm3_deriv);
    dim!(4, noise4_deriv, inoise4_deriv, fbm4_deriv, ifbm4_deriv);
    Ok(())
}

/// A grid of the grid agreement ([`grids_agree`]): origin, step and size per axis (2D grids
/// use the first two).
#[derive(Clone, Copy, Debug)]
pub struct GridCase {
    /// The first point.
    pub origin: [f64; 3],
    /// The spacing (zero or non-finite: [`Grid::new`] must refuse it).
    pub step: [f64; 3],
    /// Points per axis.
    pub size: [usize; 3],
}

impl GridCase {
    /// The case in decimal and bits, to replay it.
    #[must_use]
    pub fn show(&self) -> String {
        format!("origin = [{}], step = [{}], size = {:?}", show(self.origin), show(self.step), self.size)
    }
}

/// The grid of a [`Boxes`] input for [`grids_agree`]: the origin is the second box's low
/// corner as [`simd_boxes`] makes it, the step its width scaled by `2^(shift & 3)` (so steps
/// of a fraction of a cell up to 4 cells, and any step when the box is raw; zero and
/// non-finite ones too), and 1 to 8 points on `x` and 1 or 2 on `y` (from the top bits of the
/// third box's low corner), one on `z`: rows shorter and longer than some backends' blocks.
/// Kept small because every input checks every grid function on every backend; the unit
/// tests (`tests/suite/simd.rs`) cover long rows, many rows and steps of whole periods.
#[must_use]
pub fn grid_case(input: &Boxes) -> GridCase {
    let (lo, hi) = simd_boxes(input);
    let origin = first::<f64, 3>(lo[1]);
    let mut step = [0.0; 3];
    for (a, s) in step.iter_mut().enumerate() {
        *s = (hi[1][a] - lo[1][a]) * f64::from(1u32 << (input.shift[a] & 3));
    }
    let top = |b: u64, n: u64| usize::try_from(1 + (b >> 58) % n).unwrap_or(1);
    let size = [top(input.lo[2][0], 8), top(input.lo[2][1], 2), 1];
    GridCase { origin, step, size }
}

/// Every grid function of `inoise::simd::grid` (values and derivatives, `Perlin` and `Fbm`,
/// 2D and 3D) on `backend`, in `f64` and in `f32` (the case's origin and step rounded to
/// `f32`), against the pointwise functions over [`Grid::points`] and [`Grid::cells`]: bit for
/// bit, except the texel means (`inoise*_grid`, `ifbm*_grid`), separable sums in another
/// order, which must give the scalar backend's bits and agree with the pointwise means as
/// [`texel_mean_agrees`] says. A step [`Grid::new`] refuses must be refused with the axis it
/// names.
///
/// # Errors
/// The first disagreement, replayable.
pub fn grids_agree(n: &Perlin, fbm: &Fbm, backend: Backend, case: &GridCase) -> Result<(), String> {
    grids_agree_in::<f64>(n, fbm, backend, case, case.origin, case.step)?;
    #[allow(clippy::cast_possible_truncation)]
    let narrow = |v: [f64; 3]| v.map(|x| x as f32);
    grids_agree_in::<f32>(n, fbm, backend, case, narrow(case.origin), narrow(case.step))?;
    single_grids_agree(n, fbm, backend, case)
}

/// The `f32` evaluation's grids (`Batch<Single>::noise2_grid`, `noise3_grid`,
/// `Batch<SingleFbm>::fbm2_grid`, `fbm3_grid`) on `backend` against `Single` and `SingleFbm`
/// over [`Grid::points`], bit for bit, on the case's grid rounded to `f32` (a grid
/// [`Grid::new`] refuses is skipped: [`grids_agree`] checks the refusal).
///
/// # Errors
/// The first disagreement, replayable.
pub fn single_grids_agree(n: &Perlin, fbm: &Fbm, backend: Backend, case: &GridCase) -> Result<(), String> {
    #[allow(clippy::cast_possible_truncation)]
    let narrow = |v: [f64; 3]| v.map(|x| x as f32);
    let (origin, step) = (narrow(case.origin), narrow(case.step));
    let (single, single_fbm) = (n.single(), fbm.single());
    let batch = Batch::with_backend(&single, backend).map_err(|e| e.to_string())?;
    let fbatch = Batch::with_backend(&single_fbm, backend).map_err(|e| e.to_string())?;
    let check = |what: &str, out: &[f32], want: &mut dyn Iterator<Item = f32>| -> Result<(), String> {
        for (k, (&got, w)) in out.iter().zip(want).enumerate() {
            if !same_bits(f64::from(got), f64::from(w)) {
                return Err(format!(
                    "{what} on {backend}, element {k} of {}: {got:e} ({:#010x}) vs pointwise {w:e} ({:#010x})\n {}",
                    out.len(),
                    got.to_bits(),
                    w.to_bits(),
                    case.show()
                ));
            }
        }
        Ok(())
    };
    if let Ok(grid) = Grid::new(lead::<f32, 2>(origin), lead::<f32, 2>(step), lead::<usize, 2>(case.size)) {
        let mut out = vec![0.0f32; grid.len()];
        batch.noise2_grid(&grid, &mut out).map_err(|e| e.to_string())?;
        check("Batch<Single>::noise2_grid", &out, &mut grid.points().map(|p| single.noise2(p)))?;
        fbatch.fbm2_grid(&grid, &mut out).map_err(|e| e.to_string())?;
        check("Batch<SingleFbm>::fbm2_grid", &out, &mut grid.points().map(|p| single_fbm.fbm2(p)))?;
    }
    if let Ok(grid) = Grid::new(origin, step, case.size) {
        let mut out = vec![0.0f32; grid.len()];
        batch.noise3_grid(&grid, &mut out).map_err(|e| e.to_string())?;
        check("Batch<Single>::noise3_grid", &out, &mut grid.points().map(|p| single.noise3(p)))?;
        fbatch.fbm3_grid(&grid, &mut out).map_err(|e| e.to_string())?;
        check("Batch<SingleFbm>::fbm3_grid", &out, &mut grid.points().map(|p| single_fbm.fbm3(p)))?;
    }
    Ok(())
}

fn grids_agree_in<T: BatchFloat>(
    n: &Perlin,
    fbm: &Fbm,
    backend: Backend,
    case: &GridCase,
    origin: [T; 3],
    step: [T; 3],
) -> Result<(), String> {
    let bits = 8 * core::mem::size_of::<T>();
    let batch = Batch::with_backend(n, backend).map_err(|e| e.to_string())?;
    let fbatch = Batch::with_backend(fbm, backend).map_err(|e| e.to_string())?;
    let scalar = Batch::with_backend(n, Backend::Scalar).map_err(|e| e.to_string())?;
    let fscalar = Batch::with_backend(fbm, Backend::Scalar).map_err(|e| e.to_string())?;
    macro_rules! dim {
        ($d:literal, $($grid:ident, $b:ident, $scalar:ident, $iter:ident, $kind:tt);* $(;)?) => {{
            let bad = |s: &T| !s.to_f64().is_finite() || s.to_f64() == 0.0;
            let expected = lead::<T, $d>(step).iter().position(bad).map(|a| {
                if step[a].to_f64().is_finite() { GridError::ZeroStep(a) } else { GridError::NonFiniteStep(a) }
            });
            match (Grid::new(lead::<T, $d>(origin), lead::<T, $d>(step), lead::<usize, $d>(case.size)), expected) {
                (Ok(grid), None) => {
                    let len = grid.len();
                    let fail = |what: &str, k: usize, got: String, want: String| {
                        format!("grid::{what} ({backend}, {bits} bits) element {k} ({:?}) of {len}: {got} vs pointwise {want}\n {}", grid.index(k), case.show())
                    };
                    $( dim!(@ $kind, grid, len, fail, $grid, $b, $scalar, $iter, $d); )*
                }
                (Err(e), Some(x)) if e == x => {}
                (r, x) => {
                    return Err(format!("Grid::new ({bits} bits, {}D) gave {:?}, expected {x:?}: {}", $d, r.err(), case.show()));
                }
            }
        }};
        (@ value, $grid:ident, $len:ident, $fail:ident, $name:ident, $b:ident, $scalar:ident, $iter:ident, $d:literal) => {{
            let mut out = vec![T::default(); $len];
            $b.$name(&$grid, &mut out).map_err(|e| e.to_string())?;
            for (k, (x, got)) in $grid.$iter().zip(&out).enumerate() {
                let want = dim!(@ call, $b, $scalar, $iter, x);
                if !same_bits(got.to_f64(), want.to_f64()) {
                    return Err($fail(stringify!($name), k, format!("{:e}", got.to_f64()), format!("{:e}", want.to_f64())));
                }
            }
        }};
        (@ mean, $grid:ident, $len:ident, $fail:ident, $name:ident, $b:ident, $scalar:ident, $iter:ident, $d:literal) => {{
            let mut out = vec![T::default(); $len];
            $b.$name(&$grid, &mut out).map_err(|e| e.to_string())?;
            let mut on_scalar = vec![T::default(); $len];
            dim!(@ scalar, $b).$name(&$grid, &mut on_scalar).map_err(|e| e.to_string())?;
            for (k, ((x, got), reference)) in $grid.$iter().zip(&out).zip(&on_scalar).enumerate() {
                let want = dim!(@ call, $b, $scalar, $iter, x);
                if !same_bits(got.to_f64(), reference.to_f64()) {
                    return Err($fail(stringify!($name), k, format!("{:e}", got.to_f64()), format!("{:e} (the scalar backend's grid)", reference.to_f64())));
                }
                if !texel_mean_agrees(*got, want) {
                    return Err($fail(stringify!($name), k, format!("{:e}", got.to_f64()), format!("{:e}", want.to_f64())));
                }
            }
        }};
        (@ scalar, batch) => { scalar };
        (@ scalar, fbatch) => { fscalar };
        (@ slope, $grid:ident, $len:ident, $fail:ident, $name:ident, $b:ident, $scalar:ident, $iter:ident, $d:literal) => {{
            let (mut values, mut grads) = (vec![T::default(); $len], vec![[T::default(); $d]; $len]);
            $b.$name(&$grid, &mut values, &mut grads).map_err(|e| e.to_string())?;
            for (k, (x, (got, got_grad))) in $grid.$iter().zip(values.iter().zip(&grads)).enumerate() {
                let (want, want_grad) = dim!(@ call, $b, $scalar, $iter, x);
                let same = same_bits(got.to_f64(), want.to_f64())
                    && got_grad.iter().zip(&want_grad).all(|(a, b)| same_bits(a.to_f64(), b.to_f64()));
                if !same {
                    let show = |v: T, g: &[T; $d]| format!("{:e} {:?}", v.to_f64(), g.map(|x| x.to_f64()));
                    return Err($fail(stringify!($name), k, show(*got, got_grad), show(want, &want_grad)));
                }
            }
        }};
        (@ call, batch, $scalar:ident, points, $x:ident) => { n.$scalar($x) };
        (@ call, batch, $scalar:ident, cells, $x:ident) => { n.$scalar($x.0, $x.1) };
        (@ call, fbatch, $scalar:ident, points, $x:ident) => { fbm.$scalar($x) };
        (@ call, fbatch, $scalar:ident, cells, $x:ident) => { fbm.$scalar($x.0, $x.1) };
    }
    dim!(2,
        noise2_grid, batch, noise2, points, value;
        inoise2_grid, batch, inoise2, cells, mean;
        fbm2_grid, fbatch, fbm2, points, value;
        ifbm2_grid, fbatch, ifbm2, cells, mean;
        noise2_deriv_grid, batch, noise2_deriv, points, slope;
        inoise2_deriv_grid, batch, inoise2_deriv, cells, slope;
        fbm2_deriv_grid, fbatch, fbm2_deriv, points, slope;
        ifbm2_deriv_grid, fbatch, ifbm2_deriv, cells, slope;
    );
    dim!(3,
        noise3_grid, batch, noise3, points, value;
        inoise3_grid, batch, inoise3, cells, mean;
        fbm3_grid, fbatch, fbm3, points, value;
        ifbm3_grid, fbatch, ifbm3, cells, mean;
        noise3_deriv_grid, batch, noise3_deriv, points, slope;
        inoise3_deriv_grid, batch, inoise3_deriv, cells, slope;
        fbm3_deriv_grid, fbatch, fbm3_deriv, points, slope;
        ifbm3_deriv_grid, fbatch, ifbm3_deriv, cells, slope;
    );
    Ok(())
}

/// Footprints from the boxes: box `k`'s low and high corners and two of its other coordinates
/// as a quadrilateral (a rectangle where those coincide), in 2D and, lifted by the fourth
/// coordinates, in 3D. At most 4 probes each: agreement does not depend on their number, and
/// every input checks every backend.
fn footprints(lo: &[[f64; 4]; 8], hi: &[[f64; 4]; 8]) -> (Vec<Footprint<f64, 2>>, Vec<Footprint<f64, 3>>) {
    let few = |fp: Footprint<f64, 2>| fp.with_max_probes(4).unwrap_or(fp);
    let few3 = |fp: Footprint<f64, 3>| fp.with_max_probes(4).unwrap_or(fp);
    let mut flat = Vec::new();
    let mut lifted = Vec::new();
    for (a, b) in lo.iter().zip(hi) {
        let quad = [[a[0], a[1]], [b[0], a[1] + (b[2] - a[2])], [b[0], b[1]], [a[0] + (b[3] - a[3]), b[1]]];
        flat.push(few(Footprint::from_corners(quad)));
        let z = [a[2], a[3], b[2], b[3]];
        lifted.push(few3(Footprint::from_corners(core::array::from_fn(|k| [quad[k][0], quad[k][1], z[k]]))));
    }
    (flat, lifted)
}

/// The footprint batches (`inoise2_footprint`, `inoise3_footprint`) on `backend` against the
/// scalar footprint means, bit for bit, and NaN exactly where a corner is not finite.
///
/// # Errors
/// The first disagreement, replayable.
pub fn footprints_agree(
    n: &Perlin,
    backend: Backend,
    lo: &[[f64; 4]; 8],
    hi: &[[f64; 4]; 8],
) -> Result<(), String> {
    let (flat, lifted) = footprints(lo, hi);
    let batch = Batch::with_backend(n, backend).map_err(|e| e.to_string())?;
    let mut out = vec![0.0; flat.len()];
    let check = |what: &str, out: &[f64], want: &dyn Fn(usize) -> f64, corners: &dyn Fn(usize) -> String| {
        for (k, &got) in out.iter().enumerate() {
            if !same_bits(got, want(k)) {
                return Err(format!(
                    "{what} ({backend}) footprint {k}: {got:e} vs scalar {:e}\n corners {}",
                    want(k),
                    corners(k)
                ));
            }
        }
        Ok(())
    };
    let show2 =
        |k: usize| flat[k].corners().iter().map(|c| format!("[{}]", show(*c))).collect::<Vec<_>>().join(", ");
    let show3 = |k: usize| {
        lifted[k].corners().iter().map(|c| format!("[{}]", show(*c))).collect::<Vec<_>>().join(", ")
    };
    batch.inoise2_footprint(&flat, &mut out).map_err(|e| e.to_string())?;
    check("inoise2_footprint", &out, &|k| n.inoise2_footprint(&flat[k]), &show2)?;
    for (k, fp) in flat.iter().enumerate() {
        let finite = fp.corners().iter().flatten().all(|v| v.is_finite());
        if out[k].is_nan() == finite {
            return Err(format!("inoise2_footprint = {} for the corners {}", out[k], show2(k)));
        }
    }
    // fBm footprints share the gathering and combining with these, their boxes being the fBm
    // batches checked beside this; tests/suite/simd.rs compares them too.
    batch.inoise3_footprint(&lifted, &mut out).map_err(|e| e.to_string())?;
    check("inoise3_footprint", &out, &|k| n.inoise3_footprint(&lifted[k]), &show3)
}

/// The backends this CPU and build run, `scalar` first.
pub fn supported_backends() -> impl Iterator<Item = Backend> {
    Backend::ALL.into_iter().filter(|b| b.is_supported())
}

/// Lanes of every width (on the active backend) and the batch functions, batch fBm, grids and
/// footprint batches on every backend this CPU supports give the scalar core's bits, on plain
/// and periodic fields; NaN exactly where an input is NaN or ±∞.
///
/// # Errors
/// The first disagreement, replayable.
pub fn simd_vs_scalar(input: &Boxes) -> Result<(), String> {
    let n = input.perlin()?;
    let (lo, hi) = simd_boxes(input);
    lanes_agree::<f64x4>(&n, &lo, &hi, 0)?;
    lanes_agree::<f64x8>(&n, &lo, &hi, 0)?;
    lanes_agree::<f32x8>(&n, &lo, &hi, 0)?;
    lanes_agree::<f32x4>(&n, &lo, &hi, 0)?;
    single_lanes_agree(&n, &lo, &hi, 0)?;
    // Two octaves check the octave mapping and summation order; more would only widen the
    // boxes into the scalar core's large-box path, which every backend shares.
    let fbm = Fbm::new(n, 2, 2.0, 0.5).map_err(|e| e.to_string())?;
    for backend in supported_backends() {
        batches_agree(&n, backend, &lo, &hi)?;
        single_batches_agree(&n, backend, &lo, &hi)?;
        fbm_batches_agree(&fbm, backend, &lo, &hi)?;
        single_fbm_batches_agree(&fbm, backend, &lo)?;
        slope_batches_agree(&n, &fbm, backend, &lo, &hi)?;
        footprints_agree(&n, backend, &lo, &hi)?;
    }
    let grid = grid_case(input);
    for backend in supported_backends() {
        grids_agree(&n, &fbm, backend, &grid)?;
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

/// A whole number of periods `period·k` (`k ≠ 0`) that shifts both `lo` and `hi` exactly once
/// they are rounded to a grid, and that grid: `(grid, shift)` with `grid` a power of two for
/// which every multiple of it up to `2⁵³·grid` is an `f64`, the shift a multiple of it and
/// `|lo| + |hi| + |shift|` below that. `None` where the box is too near `f64::MAX` for any
/// shift to stay finite.
#[must_use]
pub fn exact_shift(lo: f64, hi: f64, period: u16, k: i16) -> Option<(f64, f64)> {
    let k = if k == 0 { 1.0 } else { f64::from(k) };
    let mut unit = 1.0f64;
    for _ in 0..4 {
        let shift = f64::from(period) * k * unit;
        let reach = lo.abs() + hi.abs() + shift.abs();
        // The smallest power of two above `reach`, and its ulp: multiples of that ulp below
        // it are exact.
        let top = 2.0f64.powi(floor_log2(reach) + 1);
        let grid = top * f64::EPSILON / 2.0;
        if !top.is_finite() {
            return None;
        }
        if grid <= unit {
            return Some((grid, shift));
        }
        unit = grid;
    }
    None
}

/// `⌊log₂ x⌋` for finite positive `x` (0 for `x < 1`).
fn floor_log2(x: f64) -> i32 {
    if x < 1.0 {
        return 0;
    }
    // The biased exponent: 1023 for [1, 2).
    #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32;
    e - 1023
}

/// For finite boxes, on plain and periodic fields: the mean is finite and within the noise's
/// bound and swapping the corners keeps it; and the box rounded to a grid on which a whole
/// number of periods shifts it exactly ([`exact_shift`], every axis moved where it can be,
/// at least one) has the same mean, bit for bit, as its shifted twin. And the `f32`
/// evaluation's points at the same corners ([`single_points`]).
///
/// # Errors
/// The first failure, replayable.
pub fn huge_coords(input: &Boxes) -> Result<(), String> {
    single_points(input)?;
    single_boxes(input)?;
    huge_coords_f64(input)
}

/// The `f32` evaluation's box means (1D to 3D, the 2D gradient) over the boxes rounded to
/// `f32`, any bits and any size: NaN exactly where the `f64` path gives NaN, otherwise within
/// [`inoise_core::testing::single_box_bound`] of it.
///
/// # Errors
/// The first failure, replayable.
pub fn single_boxes(input: &Boxes) -> Result<(), String> {
    use inoise_core::testing::single_box_bound;
    let n = input.perlin()?;
    let s = n.single();
    let bounds: [(f64, f64); 3] = core::array::from_fn(|d| single_box_bound(d + 1, n.fade()));
    for (a, b) in input.lo.iter().zip(&input.hi) {
        #[allow(clippy::cast_possible_truncation)]
        let (p, q) = (bits(*a).map(|x| x as f32), bits(*b).map(|x| x as f32));
        let (l, h) = (p.map(f64::from), q.map(f64::from));
        let (v2, g2) = s.inoise2_deriv([p[0], p[1]], [q[0], q[1]]);
        let (w2, e2): (f64, [f64; 2]) = n.inoise2_deriv([l[0], l[1]], [h[0], h[1]]);
        let checks = [
            ("inoise1", f64::from(s.inoise1(p[0], q[0])), n.inoise1::<f64>(l[0], h[0]), bounds[0].0),
            ("inoise2", f64::from(v2), w2, bounds[1].0),
            ("∂x inoise2", f64::from(g2[0]), e2[0], bounds[1].1),
            ("∂y inoise2", f64::from(g2[1]), e2[1], bounds[1].1),
            (
                "inoise3",
                f64::from(s.inoise3([p[0], p[1], p[2]], [q[0], q[1], q[2]])),
                n.inoise3::<f64>([l[0], l[1], l[2]], [h[0], h[1], h[2]]),
                bounds[2].0,
            ),
        ];
        for (name, got, want, bound) in checks {
            let ok = if want.is_nan() { got.is_nan() } else { (got - want).abs() <= bound };
            if !ok {
                let show = |v: &[f32; 4]| {
                    v.iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ")
                };
                return Err(format!(
                    "{:?} single {name} over [{}] to [{}]: {got:e}, the f64 path {want:e}",
                    input.field,
                    show(&p),
                    show(&q)
                ));
            }
        }
    }
    Ok(())
}

/// The `f32` evaluation ([`Perlin::single`]) at the low corners rounded to `f32`, any bits:
/// NaN exactly where the `f64` path gives NaN, otherwise within
/// [`inoise_core::testing::single_value_bound`] of it (and the gradients within
/// `single_gradient_bound`), a derivative's value the point's bits.
///
/// # Errors
/// The first failure, replayable.
pub fn single_points(input: &Boxes) -> Result<(), String> {
    use inoise_core::testing::{single_gradient_bound, single_value_bound};
    let n = input.perlin()?;
    let s = n.single();
    let fade = n.fade();
    for a in &input.lo {
        #[allow(clippy::cast_possible_truncation)]
        let p = bits(*a).map(|x| x as f32);
        let q = p.map(f64::from);
        let show32 = |d: usize| {
            p[..d].iter().map(|x| format!("{x:e} ({:#010x})", x.to_bits())).collect::<Vec<_>>().join(", ")
        };
        let values = [
            (1, f64::from(s.noise1(p[0])), n.noise1::<f64>(q[0])),
            (2, f64::from(s.noise2([p[0], p[1]])), n.noise2::<f64>([q[0], q[1]])),
            (3, f64::from(s.noise3([p[0], p[1], p[2]])), n.noise3::<f64>([q[0], q[1], q[2]])),
            (4, f64::from(s.noise4(p)), n.noise4::<f64>(q)),
        ];
        for (d, got, want) in values {
            let ok =
                if want.is_nan() { got.is_nan() } else { (got - want).abs() <= single_value_bound(d, fade) };
            if !ok {
                return Err(format!(
                    "{:?} single noise{d} at [{}]: {got:e}, the f64 path {want:e}",
                    input.field,
                    show32(d)
                ));
            }
        }
        let (v, g) = s.noise3_deriv([p[0], p[1], p[2]]);
        let (_, w): (f64, [f64; 3]) = n.noise3_deriv([q[0], q[1], q[2]]);
        if v.to_bits() != s.noise3([p[0], p[1], p[2]]).to_bits() && !v.is_nan() {
            return Err(format!(
                "{:?} single noise3_deriv's value at [{}] is not noise3's",
                input.field,
                show32(3)
            ));
        }
        for (e, (&ge, &we)) in g.iter().zip(&w).enumerate() {
            let ge = f64::from(ge);
            let ok =
                if we.is_nan() { ge.is_nan() } else { (ge - we).abs() <= single_gradient_bound(3, fade) };
            if !ok {
                return Err(format!(
                    "{:?} single noise3_deriv ∂{e} at [{}]: {ge:e}, the f64 path {we:e}",
                    input.field,
                    show32(3)
                ));
            }
        }
    }
    Ok(())
}

/// [`huge_coords`]'s property of the `f64` path.
fn huge_coords_f64(input: &Boxes) -> Result<(), String> {
    let n = input.perlin()?;
    for (a, b) in input.lo.iter().zip(&input.hi) {
        let (lo, hi) = (bits(*a), bits(*b));
        if !lo.iter().chain(&hi).all(|v| v.is_finite()) {
            continue;
        }
        let (mut glo, mut ghi, mut lo2, mut hi2) = (lo, hi, lo, hi);
        let mut moved = [false; 4];
        for e in 0..4 {
            if let Some((grid, s)) = exact_shift(lo[e], hi[e], n.period()[e], input.shift[e]) {
                glo[e] = (lo[e] / grid).round() * grid;
                ghi[e] = (hi[e] / grid).round() * grid;
                lo2[e] = glo[e] + s;
                hi2[e] = ghi[e] + s;
                moved[e] = true;
            }
        }
        macro_rules! dim {
            ($d:literal) => {{
                let (l, h, gl, gh, l2, h2) = (
                    first::<f64, $d>(lo),
                    first::<f64, $d>(hi),
                    first::<f64, $d>(glo),
                    first::<f64, $d>(ghi),
                    first::<f64, $d>(lo2),
                    first::<f64, $d>(hi2),
                );
                let m = inoise(&n, l, h);
                let swapped = inoise(&n, h, l);
                let ctx = || {
                    format!(
                        "{}D {:?} period {:?} lo = [{}], hi = [{}]; on the grid lo = [{}], hi = [{}]; shifted lo = [{}], hi = [{}]",
                        $d,
                        input.field,
                        n.period(),
                        show(l),
                        show(h),
                        show(gl),
                        show(gh),
                        show(l2),
                        show(h2)
                    )
                };
                if !m.is_finite() || m.abs() > BOUNDS[$d - 1] {
                    return Err(format!("mean {m:e} not finite within the bound: {}", ctx()));
                }
                if m.to_bits() != swapped.to_bits() {
                    return Err(format!("swap: {m:e} vs {swapped:e}: {}", ctx()));
                }
                if moved[..$d].iter().any(|&m| m) {
                    let (on_grid, twin) = (inoise(&n, gl, gh), inoise(&n, l2, h2));
                    if on_grid.to_bits() != twin.to_bits() {
                        return Err(format!("period: {on_grid:e} vs shifted {twin:e}: {}", ctx()));
                    }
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
    /// The point: any bits ([`coordinate`]) when the low three bits of the first pattern are
    /// all set, else near the origin (an edge case or a position in `[−1000, 1000)`), where
    /// the boxes shrink inside cells rather than rounding to the point at once.
    pub p: [u64; 4],
    /// Relative shape of the box around it, per axis.
    pub shape: [u8; 4],
}

/// As a box shrinks around a point its mean converges to the point's first-order expansion
/// to second order, `|m − v − ∇v·(mid − c)| ≤ ½·H·reach² + …`
/// (`inoise_core::testing::tolerance::tiny_box`, which `noise(hi)` for the mean would not
/// meet), and the zero-width box is the point's value.
///
/// # Errors
/// The first failure, replayable.
pub fn tiny_boxes(input: &Point) -> Result<(), String> {
    let n = input.field.perlin();
    let p = if input.p[0] & 7 == 7 { bits(input.p) } else { input.p.map(near) };
    if !p.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    macro_rules! dim {
        ($d:literal) => {{
            let c = first::<f64, $d>(p);
            let (v, grad) = reference::noise_deriv(&n, c);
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
                // ∇v·(mid − c), the center's offset from the rounded corners' exact offsets.
                let linear: f64 = (0..$d).map(|e| grad[e] * 0.5 * ((hi[e] - c[e]) + (lo[e] - c[e]))).sum();
                let m = inoise(&n, lo, hi);
                let tol = tolerance::tiny_box(n.fade(), BOUNDS[$d - 1], reach);
                if (m - v - linear).abs() > tol {
                    return Err(format!(
                        "{}D eps 2^-{k}: mean {m:e} vs noise {v:e} + {linear:e} (reach {reach:e}, bound {tol:e}) at [{}]",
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

/// A box near the origin spanning at most 3 cells per axis (the first up to 600 when
/// `long`), on a plain or periodic field, for `quadrature`.
#[derive(Arbitrary, Clone, Debug)]
pub struct SmallBox {
    /// The field.
    pub field: Field,
    /// Low corner, mapped into [-300, 300).
    pub lo: [u32; 3],
    /// Width per axis, mapped into [0, 3].
    pub width: [u32; 3],
    /// A period per axis (`0` standing for 256), or the plain field.
    pub period: Option<[u8; 3]>,
    /// The first axis 200 times as long: hundreds of cells, the large-box paths (1D and 2D).
    pub long: bool,
}

/// `inoise` equals Gauss–Legendre quadrature of `noise` (of the definition, for a periodic
/// field: [`reference::definition`]) within 1e-12 (f64), 1D to 3D, and
/// each component of `inoise*_deriv`'s gradient equals quadrature of the point gradient's
/// (the gradient of the mean is the mean of the gradient) within 1e-12.
///
/// # Errors
/// The first failure, replayable.
pub fn quadrature(input: &SmallBox) -> Result<(), String> {
    let mut n = input.field.perlin();
    if let Some([a, b, c]) = input.period {
        let p = |v: u8| if v == 0 { 256 } else { u16::from(v) };
        n = n.with_period([p(a), p(b), p(c), 256]).map_err(|e| e.to_string())?;
    }
    let lo = input.lo.map(|v| f64::from(v) / f64::from(u32::MAX) * 600.0 - 300.0);
    let mut hi: [f64; 3] =
        core::array::from_fn(|e| lo[e] + f64::from(input.width[e]) / f64::from(u32::MAX) * 3.0);
    let dims = if input.long {
        hi[0] = lo[0] + (hi[0] - lo[0]) * 200.0;
        2
    } else {
        3
    };
    macro_rules! dim {
        ($d:literal) => {{
            let (l, h): ([f64; $d], [f64; $d]) =
                (core::array::from_fn(|e| lo[e]), core::array::from_fn(|e| hi[e]));
            let (got, want) = (inoise(&n, l, h), quadrature_mean(&n, l, h));
            if (got - want).abs() > tolerance::MEAN_F64 {
                return Err(format!(
                    "{}D: {got:e} vs quadrature {want:e}\n lo = [{}]\n hi = [{}]",
                    $d,
                    show(l),
                    show(h)
                ));
            }
            let (value, grad) = reference::inoise_deriv(&n, l, h);
            for (k, g) in grad.iter().enumerate() {
                let want = reference::reference_slope(&n, l, h, k);
                if value.to_bits() != got.to_bits() || (g - want).abs() > tolerance::MEAN_DERIV_F64 {
                    return Err(format!(
                        "{}D gradient {k}: {g:e} vs quadrature {want:e} (value {value:e}, inoise {got:e})\n lo = [{}]\n hi = [{}]",
                        $d,
                        show(l),
                        show(h)
                    ));
                }
            }
        }};
    }
    dim!(1);
    dim!(2);
    if dims == 3 {
        dim!(3);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::exact_shift;

    /// Knuth's TwoSum error of `a + b`: zero exactly when the sum is exact.
    fn error(a: f64, b: f64) -> f64 {
        let sum = a + b;
        let b_part = sum - a;
        (a - (sum - b_part)) + (b - b_part)
    }

    /// The grid and shift make both rounded corners shift exactly, for coordinates of every
    /// magnitude, and a shift exists for all but boxes within a factor 4 of `f64::MAX`.
    #[test]
    fn exact_shifts_are_exact_and_found() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..20_000 {
            let (lo, hi) = (f64::from_bits(next()), f64::from_bits(next()));
            if !lo.is_finite() || !hi.is_finite() {
                continue;
            }
            #[allow(clippy::cast_possible_truncation)]
            let (period, k) = (1 + (next() % 256) as u16, next() as i16);
            match exact_shift(lo, hi, period, k) {
                Some((grid, s)) => {
                    assert!(s != 0.0 && (s / f64::from(period)).fract() == 0.0, "{lo:e} {hi:e}: shift {s:e}");
                    for x in [lo, hi] {
                        let g = (x / grid).round() * grid;
                        assert!(
                            g.is_finite() && (g - x).abs() <= grid / 2.0,
                            "{x:e} on grid {grid:e}: {g:e}"
                        );
                        assert_eq!(error(g, s), 0.0, "{x:e} ({g:e} on grid {grid:e}) + {s:e} rounds");
                    }
                }
                None => assert!(lo.abs().max(hi.abs()) > f64::MAX / 4.0, "no shift for {lo:e}, {hi:e}"),
            }
        }
    }
}
