//! inoise's `f32` grids beside FastNoise2's uniform grids, in one process with the calls
//! alternating: each round times every row once, in an order that alternates between rounds,
//! and each ratio to FastNoise2 is taken within a round (one clock), then the medians printed.
//!
//! The cases are the issue's: a 64³ `noise3` grid, a 512² `noise2` grid and a 256² 8-octave
//! `fbm2` grid, all at 1/8-cell steps, each at the best SIMD level both libraries have on this
//! CPU and with both capped at AVX2. The rows are inoise's `f32` evaluation (`Single`,
//! `SingleFbm`), inoise's default `f32` grids (the `f64` path rounded) and FastNoise2's
//! `Perlin` and `FractalFBm` at feature scale 1.

use std::hint::black_box;
use std::os::raw::{c_int, c_void};
use std::time::Instant;

use inoise::simd::{Backend, Batch};
use inoise::{Fbm, Grid, Perlin};

unsafe extern "C" {
    fn fn2_perlin(avx2_only: c_int) -> *mut c_void;
    fn fn2_fbm(avx2_only: c_int, octaves: c_int) -> *mut c_void;
    fn fn2_level(node: *const c_void) -> u32;
    fn fn2_free(node: *mut c_void);
    fn fn2_grid2(node: *const c_void, out: *mut f32, x0: f32, y0: f32, nx: c_int, ny: c_int, step: f32);
    fn fn2_grid3(
        node: *const c_void,
        out: *mut f32,
        x0: f32,
        y0: f32,
        z0: f32,
        nx: c_int,
        ny: c_int,
        nz: c_int,
        step: f32,
    );
}

/// A FastNoise2 node, freed when dropped.
struct Node(*mut c_void);

impl Node {
    fn new(node: *mut c_void) -> Option<Self> {
        (!node.is_null()).then_some(Self(node))
    }
    fn level(&self) -> u32 {
        // SAFETY: `self.0` is a live node made by the shim.
        unsafe { fn2_level(self.0) }
    }
    fn grid2(&self, out: &mut [f32], origin: [f32; 2], n: usize, step: f32) {
        assert_eq!(out.len(), n * n);
        // SAFETY: a live node, and `out` holds the n × n floats the call writes.
        unsafe { fn2_grid2(self.0, out.as_mut_ptr(), origin[0], origin[1], n as c_int, n as c_int, step) }
    }
    fn grid3(&self, out: &mut [f32], origin: [f32; 3], n: usize, step: f32) {
        assert_eq!(out.len(), n * n * n);
        // SAFETY: a live node, and `out` holds the n³ floats the call writes.
        unsafe {
            fn2_grid3(
                self.0,
                out.as_mut_ptr(),
                origin[0],
                origin[1],
                origin[2],
                n as c_int,
                n as c_int,
                n as c_int,
                step,
            )
        }
    }
}

impl Drop for Node {
    fn drop(&mut self) {
        // SAFETY: made by the shim, freed once.
        unsafe { fn2_free(self.0) }
    }
}

/// An output buffer starting on a 64-byte boundary, so neither library's vector stores split
/// cache lines (a large `Vec`'s allocation is 16 bytes past a page boundary), which made
/// FastNoise2's time vary by half from one run to the next.
struct Aligned {
    buf: Vec<f32>,
    start: usize,
    len: usize,
}

impl Aligned {
    fn new(len: usize) -> Self {
        let buf = vec![0.0f32; len + 16];
        let start = buf.as_ptr().align_offset(64).min(16);
        Self { buf, start, len }
    }
    fn get(&mut self) -> &mut [f32] {
        &mut self.buf[self.start..self.start + self.len]
    }
}

/// One timed call: a name and the call (its output kept from the optimiser by `black_box`).
type Row<'a> = (String, Box<dyn FnMut() + 'a>);

/// A case's three rows (inoise's `f32` evaluation, inoise's default `f32` grid, FastNoise2),
/// each call writing `points` values into an aligned buffer of its own.
fn rows3<'a>(
    name: &'a str,
    single: &str,
    points: usize,
    mut a: impl FnMut(&mut [f32]) + 'a,
    mut b: impl FnMut(&mut [f32]) + 'a,
    mut c: impl FnMut(&mut [f32]) + 'a,
) -> (&'a str, usize, Vec<Row<'a>>) {
    let (mut oa, mut ob, mut oc) = (Aligned::new(points), Aligned::new(points), Aligned::new(points));
    let rows: Vec<Row<'a>> = vec![
        (
            single.into(),
            Box::new(move || {
                a(oa.get());
                black_box(&oa);
            }),
        ),
        (
            "inoise default f32".into(),
            Box::new(move || {
                b(ob.get());
                black_box(&ob);
            }),
        ),
        (
            "FastNoise2".into(),
            Box::new(move || {
                c(oc.get());
                black_box(&oc);
            }),
        ),
    ];
    (name, points, rows)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mut rounds = 41;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--rounds" => match args.next().and_then(|r| r.parse().ok()) {
                Some(r) if r > 0 => rounds = r,
                _ => {
                    eprintln!("--rounds takes a positive number");
                    std::process::exit(2);
                }
            },
            "-h" | "--help" => {
                println!(
                    "inoise-fastnoise2 [--rounds N]\n\nTimes inoise's f32 grids beside FastNoise2's (64³ noise3, 512² noise2, 256² fbm2 of\n8 octaves, 1/8-cell steps) at the best SIMD level and at AVX2, the calls alternating,\nN rounds (41 by default); prints the medians of the times per point and of the ratios\nto FastNoise2 taken round by round. FN2_RAW=1 also prints every round's times."
                );
                return;
            }
            other => {
                eprintln!("unknown argument {other:?}; see --help");
                std::process::exit(2);
            }
        }
    }
    let perlin = Perlin::improved();
    let single = perlin.single();
    let fbm = Fbm::new(perlin, 8, 2.0, 0.5).expect("8 octaves, lacunarity 2, gain 0.5 is a valid fBm");
    let single_fbm = fbm.single();
    let step = 0.125f32;
    let (o3, o2) = ([-3.7f32, 1.3, 5.1], [-3.7f32, 1.3]);
    let g3 = Grid::new(o3, [step; 3], [64; 3]).expect("a valid grid");
    let g2 = Grid::new(o2, [step; 2], [512; 2]).expect("a valid grid");
    let gf = Grid::new(o2, [step; 2], [256; 2]).expect("a valid grid");
    let best = Backend::active();
    println!("inoise's best backend: {best}; rounds: {rounds}");

    for (level_name, backend, fn2_cap) in [("best", best, 0), ("avx2", Backend::Avx2, 1)] {
        // SAFETY: the shim's constructors take any feature set and return null if unsupported.
        let (Some(p), Some(f)) =
            (Node::new(unsafe { fn2_perlin(fn2_cap) }), Node::new(unsafe { fn2_fbm(fn2_cap, 8) }))
        else {
            println!("{level_name}: FastNoise2 has no node at this level; skipped");
            continue;
        };
        let (Ok(b_single), Ok(b_fbm), Ok(b_perlin), Ok(b_dfbm)) = (
            Batch::with_backend(&single, backend),
            Batch::with_backend(&single_fbm, backend),
            Batch::with_backend(&perlin, backend),
            Batch::with_backend(&fbm, backend),
        ) else {
            println!("{level_name}: inoise's {backend} backend does not run here; skipped");
            continue;
        };
        println!("\n{level_name}: inoise {backend}, FastNoise2 feature set {:#x}", p.level());
        let (p, f) = (&p, &f);
        let cases: Vec<(&str, usize, Vec<Row<'_>>)> = vec![
            rows3(
                "noise3 64³",
                "inoise Single",
                g3.len(),
                move |o| b_single.noise3_grid(black_box(&g3), o).expect("sized"),
                move |o| b_perlin.noise3_grid(black_box(&g3), o).expect("sized"),
                move |o| p.grid3(o, black_box(o3), 64, step),
            ),
            rows3(
                "noise2 512²",
                "inoise Single",
                g2.len(),
                move |o| b_single.noise2_grid(black_box(&g2), o).expect("sized"),
                move |o| b_perlin.noise2_grid(black_box(&g2), o).expect("sized"),
                move |o| p.grid2(o, black_box(o2), 512, step),
            ),
            rows3(
                "fbm2 256², 8 octaves",
                "inoise SingleFbm",
                gf.len(),
                move |o| b_fbm.fbm2_grid(black_box(&gf), o).expect("sized"),
                move |o| b_dfbm.fbm2_grid(black_box(&gf), o).expect("sized"),
                move |o| f.grid2(o, black_box(o2), 256, step),
            ),
        ];
        for (name, points, mut rows) in cases {
            let k = rows.len();
            let mut times = vec![Vec::new(); k];
            let mut ratios = vec![Vec::new(); k];
            for round in 0..rounds + 1 {
                let mut t = vec![0.0; k];
                let order: Vec<usize> =
                    if round % 2 == 0 { (0..k).collect() } else { (0..k).rev().collect() };
                for &r in &order {
                    let start = Instant::now();
                    (rows[r].1)();
                    t[r] = start.elapsed().as_secs_f64();
                }
                if round == 0 {
                    continue; // warm-up
                }
                for r in 0..k {
                    times[r].push(t[r] * 1e9 / points as f64);
                    ratios[r].push(t[r] / t[k - 1]);
                }
            }
            if std::env::var_os("FN2_RAW").is_some() {
                for r in 0..k {
                    println!(
                        "    raw {}: {:?}",
                        rows[r].0,
                        times[r].iter().map(|t| (t * 100.0).round() / 100.0).collect::<Vec<_>>()
                    );
                }
            }
            println!("  {name}:");
            for r in 0..k {
                println!(
                    "    {:<20} {:>7.3} ns/point   {:>5.2}× FastNoise2's time",
                    rows[r].0,
                    median(&mut times[r]),
                    median(&mut ratios[r])
                );
            }
        }
    }
}
