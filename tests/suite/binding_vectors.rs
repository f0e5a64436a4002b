//! The binding vectors: inputs and the Rust API's outputs, bit for bit, for every value
//! function of the C ABI (`crates/inoise-c/include/inoise.h`), written to
//! `target/tmp/binding-vectors.txt` (the path is printed) for the C tests and the bindings of
//! other languages to check themselves against.
//!
//! # Format
//!
//! A text file, one record per line; lines starting with `#` are comments. A record is
//! whitespace-separated tokens:
//!
//! ```text
//! <function> <field> <dtype> <input tokens…> -> <output tokens…>
//! ```
//!
//! - `function`: the C function's name (`inoise_noise3`, `inoise_ifbm2_batchf`, …).
//! - `field`: the field the function is called on, `-` for the footprint constructors.
//!   `base[/period:PX:PY:PZ:PW][/fbm:OCTAVES:LACUNARITY:GAIN]`, where `base` is `improved`,
//!   `classic`, `seeded:SEED` (decimal `u64`) or `perm:HEX` (the 256 permutation bytes as 512
//!   hex digits); `period:` applies `inoise_perlin_with_period`; `fbm:` makes an fBm of that
//!   field with `inoise_fbm_new` (lacunarity and gain as `f64` tokens). Functions on an
//!   `inoise_fbm` have a field with `fbm:`, the others none.
//! - `dtype`: `f64` or `f32`, the precision of the function (`f32` for the `…f` functions).
//! - Tokens: `0x` and 16 hex digits is an `f64`'s bits, `0x` and 8 hex digits an `f32`'s;
//!   a decimal number is an integer. In C, `strtoull(token, NULL, 0)` reads both kinds; in
//!   Python, `int(token, 0)`.
//! - Inputs: first the count `n` of a batch (an integer), then the C function's other
//!   arguments after the handle, in order, each array flattened (point `i`'s coordinates at
//!   `D * i .. D * i + D`), with every output argument and output length left out (the
//!   lengths are the numbers of outputs). A footprint (`inoise_footprint2`, `3`) is its
//!   corners (8 or 12 `f64`, corner by corner) and then `max_probes`.
//! - Outputs: every output argument flattened, in order (a value and then its gradient;
//!   `values` and then `grads`); a footprint constructor's output is the footprint's corners and
//!   `max_probes`. An output matches when its bits are equal, or when both are NaN (NaN
//!   payloads are not part of the contract).
//!
//! Example: `inoise_noise3 improved f64 0x40091eb851eb851f 0x4045000000000000
//! 0x401c000000000000 -> 0x3fc186…` is Perlin's published `noise3(3.14, 42, 7)`.

// 3.14 is Perlin's published input, not an approximation of π.
#![allow(clippy::approx_constant)]

use std::fmt::Write as _;
use std::io::Write as _;

use inoise::{Fbm, Footprint, Perlin, simd::batch, simd::grid};

/// A token of a record.
#[derive(Clone, Copy)]
enum Tok {
    F64(f64),
    F32(f32),
    Int(u64),
}

impl std::fmt::Display for Tok {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Tok::F64(v) => write!(f, "0x{:016x}", v.to_bits()),
            Tok::F32(v) => write!(f, "0x{:08x}", v.to_bits()),
            Tok::Int(v) => write!(f, "{v}"),
        }
    }
}

/// `f32` or `f64`: its token, its dtype, and its inputs made from `f64` values.
trait Real: inoise::Float + Default + Send + Sync + inoise::simd::batch::BatchFloat {
    const DTYPE: &'static str;
    /// The largest finite value.
    const MAX: Self;
    fn tok(self) -> Tok;
    fn of(v: f64) -> Self;
    /// Edge coordinates of this type: huge, tiny, exact integers past the mantissa, non-finite.
    fn edges() -> Vec<Self>;
}

impl Real for f64 {
    const DTYPE: &'static str = "f64";
    const MAX: Self = f64::MAX;
    fn tok(self) -> Tok {
        Tok::F64(self)
    }
    fn of(v: f64) -> Self {
        v
    }
    fn edges() -> Vec<Self> {
        let two52 = 4_503_599_627_370_496.0;
        vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            3.14,
            42.0,
            7.0,
            255.75,
            1e10,
            -1e10,
            1e300,
            -1e300,
            two52,
            two52 + 1.0,
            -two52,
            2.0 * two52,
            f64::MAX,
            -f64::MAX,
            1e-300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]
    }
}

impl Real for f32 {
    const DTYPE: &'static str = "f32";
    const MAX: Self = f32::MAX;
    fn tok(self) -> Tok {
        Tok::F32(self)
    }
    #[allow(clippy::cast_possible_truncation)]
    fn of(v: f64) -> Self {
        v as f32
    }
    fn edges() -> Vec<Self> {
        vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            3.14,
            42.0,
            7.0,
            255.75,
            1e10,
            -1e10,
            3e38,
            -3e38,
            8_388_608.0,
            8_388_609.0,
            16_777_216.0,
            f32::MAX,
            -f32::MAX,
            1e-38,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ]
    }
}

/// The records.
struct Out {
    text: String,
}

impl Out {
    fn record(&mut self, name: &'static str, field: &str, dtype: &str, inputs: &[Tok], outputs: &[Tok]) {
        let join = |t: &[Tok]| t.iter().map(ToString::to_string).collect::<Vec<_>>().join(" ");
        let _ = writeln!(self.text, "{name} {field} {dtype} {} -> {}", join(inputs), join(outputs));
    }
}

fn toks<T: Real>(v: &[T]) -> Vec<Tok> {
    v.iter().map(|x| x.tok()).collect()
}

/// The fields of the records: the reference ones, seeded, a user permutation, periodic.
fn perlin_fields() -> Vec<(String, Perlin)> {
    let perm: Vec<u8> = (0..256u32).map(|i| u8::try_from((i * 167 + 13) % 256).unwrap_or(0)).collect();
    let hex: String = perm.iter().map(|b| format!("{b:02x}")).collect();
    let user =
        Perlin::from_permutation(&perm).expect("167 is odd, so i -> 167 i + 13 is a permutation mod 256");
    let periodic = |base: Perlin, p: [u16; 4]| base.with_period(p).expect("periods in 1..=256");
    vec![
        ("improved".into(), Perlin::improved()),
        ("classic".into(), Perlin::classic()),
        ("seeded:42".into(), Perlin::seeded(42)),
        (format!("perm:{hex}"), user),
        ("improved/period:8:8:8:8".into(), periodic(Perlin::improved(), [8; 4])),
        ("seeded:7/period:5:7:3:256".into(), periodic(Perlin::seeded(7), [5, 7, 3, 256])),
    ]
}

/// The fBm fields: tiling and not, classic, negative gain, a user permutation.
fn fbm_fields() -> Vec<(String, Fbm)> {
    let fields = perlin_fields();
    let make = |(spec, n): &(String, Perlin), octaves: u32, lacunarity: f64, gain: f64| {
        let f = Fbm::new(*n, octaves, lacunarity, gain).expect("valid fBm parameters");
        (format!("{spec}/fbm:{octaves}:{}:{}", Tok::F64(lacunarity), Tok::F64(gain)), f)
    };
    vec![
        make(&fields[0], 8, 2.0, 0.5),
        make(&fields[1], 3, 1.9, -0.4),
        make(&fields[3], 5, 2.5, 0.6),
        make(&fields[4], 4, 2.0, 0.5),
    ]
}

/// The points of each point batch and the boxes of each box batch: above a block of the widest
/// backend (64) and not a multiple of it, so that a partial block (the tail) is compared too.
const BATCH_POINTS: usize = 131;
const BATCH_BOXES: usize = 101;
/// The footprints of each footprint batch: more than two of the C layer's chunks of 64 and not
/// a multiple of them, so that its chunk loop and its last partial chunk are compared.
const BATCH_FOOTPRINTS: usize = 150;
const _: () = assert!(BATCH_POINTS > 64 && !BATCH_POINTS.is_multiple_of(64));
const _: () = assert!(BATCH_BOXES > 64 && !BATCH_BOXES.is_multiple_of(64));
const _: () = assert!(BATCH_FOOTPRINTS > 128 && !BATCH_FOOTPRINTS.is_multiple_of(64));

/// Points: the edge coordinates cycled across the axes, and random ones.
fn points<T: Real, const D: usize>(rng: &mut fastrand::Rng) -> Vec<[T; D]> {
    let edges = T::edges();
    let mut out: Vec<[T; D]> =
        (0..edges.len()).map(|i| std::array::from_fn(|a| edges[(i + 5 * a) % edges.len()])).collect();
    out.extend((0..10).map(|_| std::array::from_fn(|_| T::of(rng.f64() * 600.0 - 300.0))));
    out
}

/// Boxes: random small and large ones, zero-width and reversed axes, edge corners, the whole
/// line.
fn boxes<T: Real, const D: usize>(rng: &mut fastrand::Rng) -> Vec<([T; D], [T; D])> {
    let pts = points::<T, D>(rng);
    let mut out = Vec::new();
    for (i, lo) in pts.iter().enumerate() {
        let width = |a: usize| -> f64 {
            match (i + a) % 6 {
                0 => 0.0,
                1 => -0.7,
                2 => 1e3,
                3 => 2.5,
                _ => 0.4,
            }
        };
        let hi: [T; D] = std::array::from_fn(|a| T::of(lo[a].to_f64() + width(a)));
        out.push((*lo, hi));
    }
    out.push(([T::of(-T::MAX.to_f64()); D], [T::MAX; D]));
    out.push(([T::of(0.25); D], [T::of(0.25); D]));
    out
}

/// Footprints: rectangles, sheared and rotated ones, from derivatives, degenerate, huge and
/// non-finite ones, with several probe budgets.
fn footprints<const D: usize>(rng: &mut fastrand::Rng) -> Vec<Footprint<f64, D>> {
    let mut out = Vec::new();
    let budgets = [1usize, 6, 16, 64];
    for k in 0..12 {
        let c: [f64; D] = std::array::from_fn(|_| rng.f64() * 40.0 - 20.0);
        let scale = [0.05, 0.6, 3.0, 40.0][k % 4];
        let dx: [f64; D] = std::array::from_fn(|a| if a == 0 { scale } else { scale * (rng.f64() - 0.5) });
        let dy: [f64; D] =
            std::array::from_fn(|a| if a == 1 { scale } else { scale * (rng.f64() - 0.5) * 0.3 });
        let fp = Footprint::from_derivatives(c, dx, dy);
        out.push(fp.with_max_probes(budgets[k % 4]).unwrap_or(fp));
        let quad: [[f64; D]; 4] = std::array::from_fn(|j| {
            std::array::from_fn(|a| {
                c[a] + scale * (rng.f64() * 2.0 - 1.0) + if j == a + 1 { scale } else { 0.0 }
            })
        });
        let fp = Footprint::from_corners(quad);
        out.push(fp.with_max_probes(budgets[(k + 1) % 4]).unwrap_or(fp));
    }
    let rect = |lo: f64, hi: f64| -> [[f64; D]; 4] {
        let mut corners = [[lo; D]; 4];
        corners[1][0] = hi;
        corners[2][0] = hi;
        corners[2][1] = hi;
        corners[3][1] = hi;
        corners
    };
    out.push(Footprint::from_corners(rect(0.1, 0.9)));
    out.push(Footprint::from_corners(rect(1e10, 1e10 + 3.5)));
    out.push(Footprint::from_corners(rect(-1e200, 1e200)));
    out.push(Footprint::from_corners([[2.5; D]; 4]));
    let mut bad = rect(0.0, 1.0);
    bad[2][0] = f64::NAN;
    out.push(Footprint::from_corners(bad));
    bad[2][0] = f64::INFINITY;
    out.push(Footprint::from_corners(bad));
    out
}

fn footprint_toks<const D: usize>(fp: &Footprint<f64, D>) -> Vec<Tok> {
    let mut t: Vec<Tok> = fp.corners().iter().flatten().map(|&v| Tok::F64(v)).collect();
    t.push(Tok::Int(fp.max_probes() as u64));
    t
}

/// One call of a `D`-dimensional function of points or boxes: `$f.$m(p)`, or with the plain
/// coordinate in 1D, where the Rust API takes and returns scalars.
macro_rules! call {
    (1, $f:ident . $m:ident ($p:expr)) => {
        $f.$m($p[0])
    };
    ($d:literal, $f:ident . $m:ident ($p:expr)) => {
        $f.$m($p)
    };
    (1, $f:ident . $m:ident ($lo:expr, $hi:expr)) => {
        $f.$m($lo[0], $hi[0])
    };
    ($d:literal, $f:ident . $m:ident ($lo:expr, $hi:expr)) => {
        $f.$m($lo, $hi)
    };
}

/// A gradient as an array, whatever the dimension.
macro_rules! grad {
    (1, $e:expr) => {{
        let (v, d) = $e;
        (v, [d])
    }};
    ($d:literal, $e:expr) => {
        $e
    };
}

/// A batch's input slice, plain coordinates in 1D.
macro_rules! elems {
    (1, $s:expr) => {
        $s.as_flattened()
    };
    (m1, $s:expr) => {
        $s.as_flattened_mut()
    };
    ($d:tt, $s:expr) => {
        $s
    };
}

/// Records of the value, derivative and batch functions of one dimension, for one precision.
macro_rules! dimension {
    ($out:ident, $rng:ident, $t:ty, $fields:expr, $d:tt, $dm:tt;
     $value:expr, $deriv:expr, $batch:expr, $deriv_batch:expr, $m:ident, $md:ident,
     $bm:path, $bmd:path, points) => {{
        let inputs = points::<$t, $d>(&mut $rng);
        let extra: Vec<[$t; $d]> = std::iter::repeat_with(|| points::<$t, $d>(&mut $rng))
            .flatten()
            .take(BATCH_POINTS - inputs.len())
            .collect();
        for (spec, f) in $fields {
            for p in &inputs {
                let v: $t = call!($d, f.$m(*p));
                $out.record($value, spec, <$t>::DTYPE, &toks(p), &[v.tok()]);
                let (v, g): ($t, [$t; $d]) = grad!($d, call!($d, f.$md(*p)));
                $out.record(
                    $deriv,
                    spec,
                    <$t>::DTYPE,
                    &toks(p),
                    &[&[v][..], &g[..]].concat().iter().map(|x| x.tok()).collect::<Vec<_>>(),
                );
            }
            // `BATCH_POINTS` points: whole blocks and a tail.
            let inputs: Vec<[$t; $d]> = inputs.iter().copied().chain(extra.iter().copied()).collect();
            let n = inputs.len() as u64;
            let mut values = vec![<$t>::default(); inputs.len()];
            $bm(f, elems!($d, &inputs[..]), &mut values).expect("lengths match");
            let input: Vec<Tok> = std::iter::once(Tok::Int(n)).chain(toks(inputs.as_flattened())).collect();
            $out.record($batch, spec, <$t>::DTYPE, &input, &toks(&values));
            let mut grads = vec![[<$t>::default(); $d]; inputs.len()];
            $bmd(f, elems!($d, &inputs[..]), &mut values, elems!($dm, &mut grads[..]))
                .expect("lengths match");
            let outputs: Vec<Tok> = toks(&values).into_iter().chain(toks(grads.as_flattened())).collect();
            $out.record($deriv_batch, spec, <$t>::DTYPE, &input, &outputs);
        }
    }};
    ($out:ident, $rng:ident, $t:ty, $fields:expr, $d:tt, $dm:tt;
     $value:expr, $deriv:expr, $batch:expr, $deriv_batch:expr, $m:ident, $md:ident,
     $bm:path, $bmd:path, boxes) => {{
        let inputs = boxes::<$t, $d>(&mut $rng);
        let extra: Vec<([$t; $d], [$t; $d])> = std::iter::repeat_with(|| boxes::<$t, $d>(&mut $rng))
            .flatten()
            .take(BATCH_BOXES - inputs.len())
            .collect();
        for (spec, f) in $fields {
            for (lo, hi) in &inputs {
                let args = [toks(lo), toks(hi)].concat();
                let v: $t = call!($d, f.$m(*lo, *hi));
                $out.record($value, spec, <$t>::DTYPE, &args, &[v.tok()]);
                let (v, g): ($t, [$t; $d]) = grad!($d, call!($d, f.$md(*lo, *hi)));
                $out.record(
                    $deriv,
                    spec,
                    <$t>::DTYPE,
                    &args,
                    &[&[v][..], &g[..]].concat().iter().map(|x| x.tok()).collect::<Vec<_>>(),
                );
            }
            // `BATCH_BOXES` boxes: whole blocks and a tail.
            let (lo, hi): (Vec<[$t; $d]>, Vec<[$t; $d]>) = inputs.iter().chain(&extra).copied().unzip();
            let n = lo.len() as u64;
            let mut values = vec![<$t>::default(); lo.len()];
            $bm(f, elems!($d, &lo[..]), elems!($d, &hi[..]), &mut values).expect("lengths match");
            let input: Vec<Tok> = std::iter::once(Tok::Int(n))
                .chain(toks(lo.as_flattened()))
                .chain(toks(hi.as_flattened()))
                .collect();
            $out.record($batch, spec, <$t>::DTYPE, &input, &toks(&values));
            let mut grads = vec![[<$t>::default(); $d]; lo.len()];
            $bmd(f, elems!($d, &lo[..]), elems!($d, &hi[..]), &mut values, elems!($dm, &mut grads[..]))
                .expect("lengths match");
            let outputs: Vec<Tok> = toks(&values).into_iter().chain(toks(grads.as_flattened())).collect();
            $out.record($deriv_batch, spec, <$t>::DTYPE, &input, &outputs);
        }
    }};
}

/// Records of every point and box function of a field type, in both precisions.
macro_rules! all_dimensions {
    ($out:ident, $rng:ident, $fields:expr;
     $(($d:tt, $dm:tt, $kind:ident, $m:ident, $md:ident)),* $(,)?) => {
        $(
            dimension!($out, $rng, f64, $fields, $d, $dm;
                concat!("inoise_", stringify!($m)), concat!("inoise_", stringify!($md)),
                concat!("inoise_", stringify!($m), "_batch"), concat!("inoise_", stringify!($md), "_batch"),
                $m, $md, batch::$m, batch::$md, $kind);
            dimension!($out, $rng, f32, $fields, $d, $dm;
                concat!("inoise_", stringify!($m), "f"), concat!("inoise_", stringify!($md), "f"),
                concat!("inoise_", stringify!($m), "_batchf"), concat!("inoise_", stringify!($md), "_batchf"),
                $m, $md, batch::$m, batch::$md, $kind);
        )*
    };
}

/// The grids of the records: origins near zero, huge and NaN; steps of fractions of a cell,
/// of several cells, negative.
fn grids2<T: Real>() -> Vec<inoise::Grid<T, 2>> {
    let g = |o: [f64; 2], s: [f64; 2], n: [usize; 2]| {
        inoise::Grid::new(o.map(T::of), s.map(T::of), n).expect("valid grid")
    };
    vec![
        g([0.1, -3.7], [0.125, 0.3], [9, 7]),
        g([5.5, 1e10], [-0.75, 2.5], [6, 5]),
        g([0.3, 0.2], [1.7, 3.1], [5, 4]),
        g([f64::NAN, 0.0], [0.5, 0.5], [3, 2]),
        g([-250.0, 17.25], [0.0625, 0.0625], [40, 3]),
    ]
}

fn grids3<T: Real>() -> Vec<inoise::Grid<T, 3>> {
    let g = |o: [f64; 3], s: [f64; 3], n: [usize; 3]| {
        inoise::Grid::new(o.map(T::of), s.map(T::of), n).expect("valid grid")
    };
    vec![
        g([0.1, 0.2, 0.3], [0.25, 0.5, 0.4], [5, 4, 3]),
        g([-7.5, 1e6, 3.0], [1.5, -0.25, 2.0], [4, 3, 3]),
        g([0.0, 0.0, 0.0], [0.125, 0.125, 0.125], [9, 2, 2]),
    ]
}

fn grid_toks<T: Real, const D: usize>(g: &inoise::Grid<T, D>) -> Vec<Tok> {
    toks(&g.origin())
        .into_iter()
        .chain(toks(&g.step()))
        .chain(g.size().iter().map(|&s| Tok::Int(s as u64)))
        .collect()
}

/// Records of one grid function pair (values, then values and gradients), both precisions.
macro_rules! grids {
    ($out:ident, $fields:expr, $make:ident, $d:literal; $(($value:ident, $deriv:ident)),* $(,)?) => {
        $(
            grids!(@one $out, $fields, $make, $d, f64, $value, concat!("inoise_", stringify!($value), "_grid"),
                   $deriv, concat!("inoise_", stringify!($deriv), "_grid"));
            grids!(@one $out, $fields, $make, $d, f32, $value, concat!("inoise_", stringify!($value), "_gridf"),
                   $deriv, concat!("inoise_", stringify!($deriv), "_gridf"));
        )*
    };
    (@one $out:ident, $fields:expr, $make:ident, $d:literal, $t:ty, $value:ident, $vn:expr, $deriv:ident, $dn:expr) => {
        for (spec, f) in $fields {
            for g in $make::<$t>() {
                let mut values = vec![<$t>::default(); g.len()];
                grid::$value(f, &g, &mut values).expect("lengths match");
                $out.record($vn, spec, <$t>::DTYPE, &grid_toks(&g), &toks(&values));
                let mut grads = vec![[<$t>::default(); $d]; g.len()];
                grid::$deriv(f, &g, &mut values, &mut grads).expect("lengths match");
                let outputs: Vec<Tok> = toks(&values).into_iter().chain(toks(grads.as_flattened())).collect();
                $out.record($dn, spec, <$t>::DTYPE, &grid_toks(&g), &outputs);
            }
        }
    };
}

/// Records of the footprint constructors and means.
fn footprint_records(
    out: &mut Out,
    rng: &mut fastrand::Rng,
    perlins: &[(String, Perlin)],
    fbms: &[(String, Fbm)],
) {
    for k in 0..16 {
        let pick = |rng: &mut fastrand::Rng| {
            let edges = f64::edges();
            if k % 4 == 3 { edges[rng.usize(..edges.len())] } else { rng.f64() * 20.0 - 10.0 }
        };
        let probes = [1u64, 6, 16, 64][k % 4];
        let c: [f64; 3] = std::array::from_fn(|_| pick(rng));
        let dx: [f64; 3] = std::array::from_fn(|_| pick(rng));
        let dy: [f64; 3] = std::array::from_fn(|_| pick(rng));
        let p = usize::try_from(probes).unwrap_or(16);
        let f2 = Footprint::from_derivatives([c[0], c[1]], [dx[0], dx[1]], [dy[0], dy[1]])
            .with_max_probes(p)
            .expect("1 to 64");
        let input: Vec<Tok> = [c[0], c[1], dx[0], dx[1], dy[0], dy[1]]
            .map(Tok::F64)
            .into_iter()
            .chain([Tok::Int(probes)])
            .collect();
        out.record("inoise_footprint2_from_derivatives", "-", "f64", &input, &footprint_toks(&f2));
        let f3 = Footprint::from_derivatives(c, dx, dy).with_max_probes(p).expect("1 to 64");
        let input: Vec<Tok> =
            c.iter().chain(&dx).chain(&dy).map(|&v| Tok::F64(v)).chain([Tok::Int(probes)]).collect();
        out.record("inoise_footprint3_from_derivatives", "-", "f64", &input, &footprint_toks(&f3));
        let corners2 = [c[0], c[1], dx[0], dx[1], dy[0], dy[1], c[2], dx[2]];
        let fc2 = Footprint::from_corners([
            [corners2[0], corners2[1]],
            [corners2[2], corners2[3]],
            [corners2[4], corners2[5]],
            [corners2[6], corners2[7]],
        ])
        .with_max_probes(p)
        .expect("1 to 64");
        out.record(
            "inoise_footprint2_from_corners",
            "-",
            "f64",
            &footprint_toks(&fc2),
            &footprint_toks(&fc2),
        );
        let fc3 =
            Footprint::from_corners([c, dx, dy, [dy[2], c[0], dx[1]]]).with_max_probes(p).expect("1 to 64");
        out.record(
            "inoise_footprint3_from_corners",
            "-",
            "f64",
            &footprint_toks(&fc3),
            &footprint_toks(&fc3),
        );
    }
    // The single calls take the first set of footprints; the batches more sets of them.
    let fp2 = footprints::<2>(rng);
    let fp3 = footprints::<3>(rng);
    let b2: Vec<Footprint<f64, 2>> = fp2
        .iter()
        .copied()
        .chain(std::iter::repeat_with(|| footprints::<2>(rng)).flatten())
        .take(BATCH_FOOTPRINTS)
        .collect();
    let b3: Vec<Footprint<f64, 3>> = fp3
        .iter()
        .copied()
        .chain(std::iter::repeat_with(|| footprints::<3>(rng)).flatten())
        .take(BATCH_FOOTPRINTS)
        .collect();
    let flat = |fps: &[Vec<Tok>]| -> Vec<Tok> { fps.iter().flatten().copied().collect() };
    let t2: Vec<Vec<Tok>> = fp2.iter().map(footprint_toks).collect();
    let t3: Vec<Vec<Tok>> = fp3.iter().map(footprint_toks).collect();
    let bt2: Vec<Vec<Tok>> = b2.iter().map(footprint_toks).collect();
    let bt3: Vec<Vec<Tok>> = b3.iter().map(footprint_toks).collect();
    let count = |n: usize, t: &[Vec<Tok>]| -> Vec<Tok> {
        std::iter::once(Tok::Int(n as u64)).chain(flat(t)).collect()
    };
    // The means of one kind of field: `$m2` and `$m3` one footprint at a time, their batches,
    // and `$m2d` with gradients.
    macro_rules! means {
        ($fields:expr; $m2:ident, $m2d:ident, $m3:ident) => {
            for (spec, f) in $fields {
                for (fp, t) in fp2.iter().zip(&t2) {
                    out.record(concat!("inoise_", stringify!($m2)), spec, "f64", t, &[Tok::F64(f.$m2(fp))]);
                    let (v, g) = f.$m2d(fp);
                    out.record(
                        concat!("inoise_", stringify!($m2d)),
                        spec,
                        "f64",
                        t,
                        &[v, g[0], g[1]].map(Tok::F64),
                    );
                }
                for (fp, t) in fp3.iter().zip(&t3) {
                    out.record(concat!("inoise_", stringify!($m3)), spec, "f64", t, &[Tok::F64(f.$m3(fp))]);
                }
                let mut v2 = vec![0.0; b2.len()];
                batch::$m2(f, &b2, &mut v2).expect("lengths match");
                out.record(
                    concat!("inoise_", stringify!($m2), "_batch"),
                    spec,
                    "f64",
                    &count(b2.len(), &bt2),
                    &toks(&v2),
                );
                let mut g2 = vec![[0.0; 2]; b2.len()];
                batch::$m2d(f, &b2, &mut v2, &mut g2).expect("lengths match");
                let outputs: Vec<Tok> = toks(&v2).into_iter().chain(toks(g2.as_flattened())).collect();
                out.record(
                    concat!("inoise_", stringify!($m2d), "_batch"),
                    spec,
                    "f64",
                    &count(b2.len(), &bt2),
                    &outputs,
                );
                let mut v3 = vec![0.0; b3.len()];
                batch::$m3(f, &b3, &mut v3).expect("lengths match");
                out.record(
                    concat!("inoise_", stringify!($m3), "_batch"),
                    spec,
                    "f64",
                    &count(b3.len(), &bt3),
                    &toks(&v3),
                );
            }
        };
    }
    means!(perlins; inoise2_footprint, inoise2_footprint_deriv, inoise3_footprint);
    means!(fbms; ifbm2_footprint, ifbm2_footprint_deriv, ifbm3_footprint);
}

/// Writes the vector file, then reads it back: every record has the documented shape, and
/// every value function of the header has records.
#[test]
fn binding_vectors_cover_every_function() {
    let mut rng = fastrand::Rng::with_seed(0x1b1d_0033);
    let mut out = Out { text: String::new() };
    out.text += "# inoise binding vectors: see tests/suite/binding_vectors.rs for the format\n";
    let perlins = perlin_fields();
    let fbms = fbm_fields();
    // Perlin's published value, first.
    out.record(
        "inoise_noise3",
        "improved",
        "f64",
        &[3.14, 42.0, 7.0].map(Tok::F64),
        &[Tok::F64(Perlin::improved().noise3([3.14, 42.0, 7.0]))],
    );
    all_dimensions!(out, rng, &perlins;
        (1, m1, points, noise1, noise1_deriv),
        (2, 2, points, noise2, noise2_deriv),
        (3, 3, points, noise3, noise3_deriv),
        (4, 4, points, noise4, noise4_deriv),
        (1, m1, boxes, inoise1, inoise1_deriv),
        (2, 2, boxes, inoise2, inoise2_deriv),
        (3, 3, boxes, inoise3, inoise3_deriv),
        (4, 4, boxes, inoise4, inoise4_deriv),
    );
    all_dimensions!(out, rng, &fbms;
        (1, m1, points, fbm1, fbm1_deriv),
        (2, 2, points, fbm2, fbm2_deriv),
        (3, 3, points, fbm3, fbm3_deriv),
        (4, 4, points, fbm4, fbm4_deriv),
        (1, m1, boxes, ifbm1, ifbm1_deriv),
        (2, 2, boxes, ifbm2, ifbm2_deriv),
        (3, 3, boxes, ifbm3, ifbm3_deriv),
        (4, 4, boxes, ifbm4, ifbm4_deriv),
    );
    footprint_records(&mut out, &mut rng, &perlins, &fbms);
    grids!(out, &perlins, grids2, 2;
        (noise2, noise2_deriv),
        (inoise2, inoise2_deriv),
    );
    grids!(out, &perlins, grids3, 3;
        (noise3, noise3_deriv),
        (inoise3, inoise3_deriv),
    );
    grids!(out, &fbms, grids2, 2;
        (fbm2, fbm2_deriv),
        (ifbm2, ifbm2_deriv),
    );
    grids!(out, &fbms, grids3, 3;
        (fbm3, fbm3_deriv),
        (ifbm3, ifbm3_deriv),
    );

    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("binding-vectors.txt");
    std::fs::write(&path, &out.text).unwrap_or_else(|e| panic!("writing {}: {e}", path.display()));

    // Read back: the documented grammar, line by line.
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let mut names = std::collections::BTreeSet::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let tokens: Vec<&str> = line.split_whitespace().collect();
        assert!(tokens.len() >= 5, "short record: {line}");
        assert!(tokens[0].starts_with("inoise_"), "{line}");
        assert!(tokens[2] == "f64" || tokens[2] == "f32", "{line}");
        let arrow = tokens.iter().position(|t| *t == "->").unwrap_or_else(|| panic!("no -> in {line}"));
        assert!(arrow > 3 && arrow + 1 < tokens.len(), "no inputs or outputs: {line}");
        for t in tokens[3..].iter().filter(|t| **t != "->") {
            let ok = match t.strip_prefix("0x") {
                Some(hex) => (hex.len() == 16 || hex.len() == 8) && u64::from_str_radix(hex, 16).is_ok(),
                None => t.parse::<u64>().is_ok(),
            };
            assert!(ok, "bad token {t:?} in {line}");
        }
        names.insert(tokens[0].to_string());
    }
    // Straight to stderr, past the test harness's capture: the path is for the C tests.
    let _ = writeln!(
        std::io::stderr(),
        "binding vectors: {} records of {} functions in {}",
        out.text.lines().count() - 1,
        names.len(),
        path.display()
    );
    // The 176 value functions of the header: 64 point and box functions (noise, inoise, fbm,
    // ifbm in 1D to 4D, values and gradients, f64 and f32), 64 batches of them, 32 grids, 4
    // footprint constructors and 12 footprint means (6 functions, one at a time and batched).
    assert_eq!(names.len(), 64 + 64 + 32 + 4 + 12, "functions with records: {names:?}");
    assert_eq!(
        text.lines().nth(1).map(|l| l.rsplit(' ').next().unwrap_or("")),
        Some(format!("0x{:016x}", 0.13691995878400012f64.to_bits()).as_str()),
        "Perlin's published noise3(3.14, 42, 7), bit for bit"
    );
}
