//! The C ABI against the Rust API it wraps, in one process: `libinoise.so` (build it first with
//! `cargo build --release -p inoise-c`; `INOISE_C_LIB` names another path) is loaded with
//! `dlopen` and its functions called through the pointers `dlsym` gives, as a C program's
//! calls into the shared library go; the Rust calls are the same functions on the same inputs.
//!
//! `cargo bench -p inoise-bench --bench abi` first runs both sides alternately (21 rounds,
//! the order swapped every round, so that a change in the machine's speed reaches both) and
//! prints each case's medians and their ratio, then the criterion benches of the same calls.
//! Cases (f64, 4096 random boxes of at most 0.6 cells per axis, pre-generated): `inoise2` one
//! call per box; `inoise2_batch` of the 4096 boxes; `noise2_grid` and `inoise2_grid` of
//! 512 × 512 at a step of 1/8 cell.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use inoise::{Grid, Perlin, simd::batch, simd::grid};

unsafe extern "C" {
    fn dlopen(filename: *const c_char, flags: c_int) -> *mut c_void;
    fn dlsym(handle: *mut c_void, symbol: *const c_char) -> *mut c_void;
    fn dlerror() -> *const c_char;
}

const RTLD_NOW: c_int = 2;

/// The C ABI's opaque field handle.
#[repr(C)]
struct CPerlin {
    _private: [u8; 0],
}

type Improved = unsafe extern "C" fn() -> *mut CPerlin;
type Inoise2 = unsafe extern "C" fn(*const CPerlin, f64, f64, f64, f64) -> f64;
type Inoise2Batch =
    unsafe extern "C" fn(*const CPerlin, *const f64, *const f64, usize, *mut f64, usize) -> i32;
type Grid2 = unsafe extern "C" fn(*const CPerlin, f64, f64, f64, f64, usize, usize, *mut f64, usize) -> i32;

/// The library's functions this bench calls.
struct Abi {
    field: *const CPerlin,
    inoise2: Inoise2,
    inoise2_batch: Inoise2Batch,
    noise2_grid: Grid2,
    inoise2_grid: Grid2,
}

fn load() -> Result<Abi, String> {
    let path = std::env::var("INOISE_C_LIB")
        .unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../target/release/libinoise.so").into());
    let c_path = CString::new(path.clone()).map_err(|e| e.to_string())?;
    // SAFETY: a NUL-terminated path; dlopen has no other precondition.
    let lib = unsafe { dlopen(c_path.as_ptr(), RTLD_NOW) };
    if lib.is_null() {
        // SAFETY: dlerror returns NULL or a NUL-terminated message.
        let why = unsafe { dlerror() };
        let why = if why.is_null() {
            String::new()
        } else {
            // SAFETY: not NULL, so a NUL-terminated message.
            unsafe { CStr::from_ptr(why) }.to_string_lossy().into()
        };
        return Err(format!("cannot load {path} ({why}): run `cargo build --release -p inoise-c` first"));
    }
    let symbol = |name: &str| -> Result<*mut c_void, String> {
        let c = CString::new(name).map_err(|e| e.to_string())?;
        // SAFETY: `lib` is a live handle from dlopen, `c` a NUL-terminated name.
        let p = unsafe { dlsym(lib, c.as_ptr()) };
        if p.is_null() { Err(format!("{path} has no {name}")) } else { Ok(p) }
    };
    // SAFETY: each symbol is the function the header declares with this signature (inoise.h).
    unsafe {
        let improved = std::mem::transmute::<*mut c_void, Improved>(symbol("inoise_perlin_improved")?);
        Ok(Abi {
            field: improved(),
            inoise2: std::mem::transmute::<*mut c_void, Inoise2>(symbol("inoise_inoise2")?),
            inoise2_batch: std::mem::transmute::<*mut c_void, Inoise2Batch>(symbol("inoise_inoise2_batch")?),
            noise2_grid: std::mem::transmute::<*mut c_void, Grid2>(symbol("inoise_noise2_grid")?),
            inoise2_grid: std::mem::transmute::<*mut c_void, Grid2>(symbol("inoise_inoise2_grid")?),
        })
    }
}

const N: usize = 4096;
const SIDE: usize = 512;

struct Inputs {
    lo: Vec<[f64; 2]>,
    hi: Vec<[f64; 2]>,
    origin: [f64; 2],
}

fn inputs() -> Inputs {
    let mut rng = fastrand::Rng::with_seed(33);
    let lo: Vec<[f64; 2]> = (0..N).map(|_| [rng.f64() * 200.0 - 100.0, rng.f64() * 200.0 - 100.0]).collect();
    let hi = lo.iter().map(|p| [p[0] + rng.f64() * 0.6, p[1] + rng.f64() * 0.6]).collect();
    Inputs { lo, hi, origin: [rng.f64() * 100.0, rng.f64() * 100.0] }
}

/// One case: a Rust call and the ABI call doing the same work of `elements` elements.
struct Case<'a> {
    name: &'static str,
    elements: usize,
    rust: Box<dyn FnMut() + 'a>,
    abi: Box<dyn FnMut() + 'a>,
}

fn cases<'a>(abi: &'a Abi, n: &'a Perlin, input: &'a Inputs, out: &'a mut [Vec<f64>; 6]) -> Vec<Case<'a>> {
    let [o1, o2, o3, o4, o5, o6] = out;
    let step = 0.125;
    let g = Grid::new(input.origin, [step; 2], [SIDE; 2]).expect("a valid grid");
    let [x0, y0] = input.origin;
    let (lo, hi) = (&input.lo, &input.hi);
    vec![
        Case {
            name: "inoise2, one call per box",
            elements: N,
            rust: Box::new(move || {
                let mut sum = 0.0;
                for (a, b) in lo.iter().zip(hi) {
                    sum += n.inoise2(black_box(*a), black_box(*b));
                }
                black_box(sum);
            }),
            abi: Box::new(move || {
                let mut sum = 0.0;
                for (a, b) in lo.iter().zip(hi) {
                    let (a, b) = (black_box(*a), black_box(*b));
                    // SAFETY: a live handle; no pointers otherwise.
                    sum += unsafe { (abi.inoise2)(abi.field, a[0], a[1], b[0], b[1]) };
                }
                black_box(sum);
            }),
        },
        Case {
            name: "inoise2_batch, 4096 boxes",
            elements: N,
            rust: Box::new(move || {
                batch::inoise2(n, black_box(lo), black_box(hi), black_box(&mut o1[..])).expect("lengths")
            }),
            abi: Box::new(move || {
                let out = black_box(&mut o2[..]);
                // SAFETY: `lo`, `hi` hold N boxes, `out` N doubles.
                let r = unsafe {
                    (abi.inoise2_batch)(
                        abi.field,
                        lo.as_ptr().cast(),
                        hi.as_ptr().cast(),
                        N,
                        out.as_mut_ptr(),
                        N,
                    )
                };
                assert_eq!(r, 0);
            }),
        },
        Case {
            name: "noise2_grid, 512 x 512 points",
            elements: SIDE * SIDE,
            rust: Box::new(move || grid::noise2(n, black_box(&g), black_box(&mut o3[..])).expect("lengths")),
            abi: Box::new(move || {
                let out = black_box(&mut o4[..]);
                // SAFETY: `out` holds SIDE² doubles.
                let r = unsafe {
                    (abi.noise2_grid)(abi.field, x0, y0, step, step, SIDE, SIDE, out.as_mut_ptr(), out.len())
                };
                assert_eq!(r, 0);
            }),
        },
        Case {
            name: "inoise2_grid, 512 x 512 texels",
            elements: SIDE * SIDE,
            rust: Box::new(move || grid::inoise2(n, black_box(&g), black_box(&mut o5[..])).expect("lengths")),
            abi: Box::new(move || {
                let out = black_box(&mut o6[..]);
                // SAFETY: `out` holds SIDE² doubles.
                let r = unsafe {
                    (abi.inoise2_grid)(abi.field, x0, y0, step, step, SIDE, SIDE, out.as_mut_ptr(), out.len())
                };
                assert_eq!(r, 0);
            }),
        },
    ]
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The alternating rounds: ns per element of each side, medians, and the ratio.
fn alternate(cases: &mut [Case<'_>]) {
    const ROUNDS: usize = 21;
    println!(
        "C ABI (libinoise.so through dlsym) against the Rust API, {ROUNDS} alternating rounds, medians:"
    );
    println!(
        "{:<34} {:>12} {:>12} {:>10} {:>14}",
        "case", "Rust ns/elem", "ABI ns/elem", "ABI/Rust", "per-round med"
    );
    for case in cases.iter_mut() {
        // Each round runs for at least 20 ms per side.
        let start = Instant::now();
        (case.rust)();
        let once = start.elapsed().as_secs_f64().max(1e-7);
        let reps = ((0.02 / once).ceil() as usize).max(1);
        let (mut rust, mut abi, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
        for round in 0..ROUNDS {
            let time = |f: &mut Box<dyn FnMut() + '_>| {
                let start = Instant::now();
                for _ in 0..reps {
                    f();
                }
                start.elapsed().as_secs_f64() * 1e9 / (reps * case.elements) as f64
            };
            let (r, a) = if round % 2 == 0 {
                let r = time(&mut case.rust);
                (r, time(&mut case.abi))
            } else {
                let a = time(&mut case.abi);
                (time(&mut case.rust), a)
            };
            rust.push(r);
            abi.push(a);
            ratios.push(a / r);
        }
        let (r, a) = (median(&mut rust), median(&mut abi));
        println!("{:<34} {:>12.3} {:>12.3} {:>9.3}x {:>13.3}x", case.name, r, a, a / r, median(&mut ratios));
    }
}

fn main() {
    // Criterion's `--test` mode (each benchmark once, as CI runs the README's bench commands):
    // no timed rounds, and a library not built yet is a skip, not a failure.
    let test_mode = std::env::args().any(|a| a == "--test");
    let abi = match load() {
        Ok(abi) => abi,
        Err(e) if test_mode => {
            println!("SKIPPED: abi bench: {e}");
            return;
        }
        Err(e) => {
            eprintln!("abi bench: {e}");
            std::process::exit(1);
        }
    };
    let n = Perlin::improved();
    let input = inputs();
    let mut out = [
        vec![0.0; N],
        vec![0.0; N],
        vec![0.0; SIDE * SIDE],
        vec![0.0; SIDE * SIDE],
        vec![0.0; SIDE * SIDE],
        vec![0.0; SIDE * SIDE],
    ];
    if let Ok(cpu) = std::fs::read_to_string("/proc/cpuinfo")
        && let Some(model) = cpu.lines().find(|l| l.starts_with("model name"))
    {
        println!("{model}");
    }
    {
        let mut cases = cases(&abi, &n, &input, &mut out);
        if !test_mode {
            alternate(&mut cases);
        }
        let mut c = Criterion::default().configure_from_args();
        let mut group = c.benchmark_group("abi");
        for case in &mut cases {
            group.bench_function(format!("{} / rust", case.name), |b| b.iter(|| (case.rust)()));
            group.bench_function(format!("{} / abi", case.name), |b| b.iter(|| (case.abi)()));
        }
        group.finish();
        c.final_summary();
    }
    // The two sides computed the same bits.
    assert_eq!(out[0], out[1], "inoise2_batch through the ABI differs from the Rust batch");
    assert_eq!(out[2], out[3], "noise2_grid through the ABI differs from the Rust grid");
    assert_eq!(out[4], out[5], "inoise2_grid through the ABI differs from the Rust grid");
}
