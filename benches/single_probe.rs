//! The `f32` evaluation's lanes (`lanes::single_noise3`, `single_inoise2`, `single_inoise3`)
//! against the scalar cores per element, timed in one process with the calls alternating: 30
//! rounds, each timing every function over the same 4096 random points or boxes (corners in
//! ±100, widths up to `--width` cells, 0.6 by default), the ratio to the default scalar core
//! taken per round, so each ratio saw one clock, and its median printed. The backend is the
//! active one (`INOISE_SIMD=avx2` to cap it).

use std::hint::black_box;
use std::time::Instant;

use inoise::Perlin;
use inoise::simd::{Backend, Batch, lanes, wide::f32x8};
use inoise_bench::{per_element, per_vector};

const N: usize = 4096;
const ROUNDS: usize = 30;
/// Rows per function (see `main`).
const GROUP: usize = 6;

/// One timed function: its name and the call that returns a sum of its results.
type Row<'a> = (&'static str, Box<dyn FnMut() -> f32 + 'a>);

fn pack<const D: usize>(v: &[[f32; D]]) -> Vec<[f32x8; D]> {
    v.chunks_exact(8)
        .map(|c| core::array::from_fn(|e| f32x8::from(core::array::from_fn::<f32, 8, _>(|i| c[i][e]))))
        .collect()
}

/// `Fbm::fbm2` point by point into `out`.
fn scalar_fbm(f: &inoise::Fbm, p: &[[f32; 2]], out: &mut [f32]) -> Result<(), inoise::LengthError> {
    for (o, q) in out.iter_mut().zip(black_box(p)) {
        *o = f.fbm2(*q);
    }
    Ok(())
}

/// `SingleFbm::fbm2` point by point into `out`.
fn single_fbm(f: &inoise::SingleFbm, p: &[[f32; 2]], out: &mut [f32]) -> Result<(), inoise::LengthError> {
    for (o, q) in out.iter_mut().zip(black_box(p)) {
        *o = f.fbm2(*q);
    }
    Ok(())
}

/// A batch into an output of its own, its results summed as the other rows sum theirs (NaN
/// on a length error, which these inputs never give).
fn batch_row<'a>(
    mut f: impl FnMut(&mut [f32]) -> Result<(), inoise::LengthError> + 'a,
) -> Box<dyn FnMut() -> f32 + 'a> {
    let mut out = vec![0.0f32; N];
    Box::new(move || if f(&mut out).is_ok() { out.iter().sum() } else { f32::NAN })
}

fn seconds(f: &mut dyn FnMut() -> f32) -> f64 {
    let t = Instant::now();
    for _ in 0..20 {
        black_box(f());
    }
    t.elapsed().as_secs_f64() / 20.0
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1).filter(|a| a != "--bench");
    let (mut width, mut box_point_probe) = (0.6f32, false);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--box-point" => box_point_probe = true,
            "--width" => match args.next().and_then(|w| w.parse().ok()) {
                Some(w) => width = w,
                None => return eprintln!("--width needs a number of cells"),
            },
            "--help" | "-h" => {
                return println!(
                    "single_probe [--width CELLS] [--box-point]: the f32 lanes against the scalar cores, \
                     alternating; with --box-point, the default scalar core's small box against its point \
                     in 1D to 4D instead"
                );
            }
            other => return eprintln!("unknown argument {other}; see --help"),
        }
    }
    if box_point_probe {
        return box_point(f64::from(width));
    }
    let mut rng = fastrand::Rng::with_seed(7);
    let (n, s) = (Perlin::improved(), Perlin::improved().single());
    let lo3: Vec<[f32; 3]> = (0..N).map(|_| core::array::from_fn(|_| rng.f32() * 200.0 - 100.0)).collect();
    let hi3: Vec<[f32; 3]> = lo3.iter().map(|p| p.map(|x| x + width * rng.f32())).collect();
    let two = |v: &[[f32; 3]]| -> Vec<[f32; 2]> { v.iter().map(|p| [p[0], p[1]]).collect() };
    let (a2, b2, a3, b3) = (pack(&two(&lo3)), pack(&two(&hi3)), pack(&lo3), pack(&hi3));
    let single_batch = Batch::new(&s);
    let batch = Batch::new(&n);
    let (l2, h2, l3, h3) = (two(&lo3), two(&hi3), lo3.clone(), hi3.clone());
    let f = inoise::Fbm::new(n, 8, 2.0, 0.5).expect("constant fBm parameters are valid");
    let sf = f.single();
    let (fbm_batch, fbm_single_batch) = (Batch::new(&f), Batch::new(&sf));
    // Groups of GROUP: the default scalar core first (the ratios' base), then `Single`'s
    // scalar core, the f32 lanes, the default path's lanes, the f32 evaluation's batch and the
    // default path's batch (on `f32` slices).
    let rows: Vec<Row<'_>> = vec![
        ("inoise2, default scalar", Box::new(|| per_element(&a2, &b2, |l, h| n.inoise2(black_box(l), h)))),
        ("inoise2, Single scalar", Box::new(|| per_element(&a2, &b2, |l, h| s.inoise2(black_box(l), h)))),
        (
            "lanes::single_inoise2",
            Box::new(|| per_vector(&a2, &b2, |l, h| lanes::single_inoise2(&s, black_box(l), h))),
        ),
        ("lanes::inoise2", Box::new(|| per_vector(&a2, &b2, |l, h| lanes::inoise2(&n, black_box(l), h)))),
        ("Batch<Single>::inoise2", batch_row(|out| single_batch.inoise2(black_box(&l2), &h2, out))),
        ("Batch::inoise2", batch_row(|out| batch.inoise2(black_box(&l2), &h2, out))),
        ("inoise3, default scalar", Box::new(|| per_element(&a3, &b3, |l, h| n.inoise3(black_box(l), h)))),
        ("inoise3, Single scalar", Box::new(|| per_element(&a3, &b3, |l, h| s.inoise3(black_box(l), h)))),
        (
            "lanes::single_inoise3",
            Box::new(|| per_vector(&a3, &b3, |l, h| lanes::single_inoise3(&s, black_box(l), h))),
        ),
        ("lanes::inoise3", Box::new(|| per_vector(&a3, &b3, |l, h| lanes::inoise3(&n, black_box(l), h)))),
        ("Batch<Single>::inoise3", batch_row(|out| single_batch.inoise3(black_box(&l3), &h3, out))),
        ("Batch::inoise3", batch_row(|out| batch.inoise3(black_box(&l3), &h3, out))),
        ("noise3, default scalar", Box::new(|| per_element(&a3, &b3, |l, _| n.noise3(black_box(l))))),
        ("noise3, Single scalar", Box::new(|| per_element(&a3, &b3, |l, _| s.noise3(black_box(l))))),
        (
            "lanes::single_noise3",
            Box::new(|| per_vector(&a3, &b3, |l, _| lanes::single_noise3(&s, black_box(l)))),
        ),
        ("lanes::noise3", Box::new(|| per_vector(&a3, &b3, |l, _| lanes::noise3(&n, black_box(l))))),
        ("Batch<Single>::noise3", batch_row(|out| single_batch.noise3(black_box(&l3), out))),
        ("Batch::noise3", batch_row(|out| batch.noise3(black_box(&l3), out))),
        // 8-octave fBm at the 2D points: the default scalar core, `SingleFbm`'s, their batches
        // (the last two rows of the group repeat the batches, to keep the groups' shape).
        ("fbm2 8 octaves, default scalar", batch_row(|out| scalar_fbm(&f, &l2, out))),
        ("fbm2 8 octaves, Single scalar", batch_row(|out| single_fbm(&sf, &l2, out))),
        ("Batch<SingleFbm>::fbm2", batch_row(|out| fbm_single_batch.fbm2(black_box(&l2), out))),
        ("Batch::fbm2", batch_row(|out| fbm_batch.fbm2(black_box(&l2), out))),
        ("Batch<SingleFbm>::fbm2 (again)", batch_row(|out| fbm_single_batch.fbm2(black_box(&l2), out))),
        ("Batch::fbm2 (again)", batch_row(|out| fbm_batch.fbm2(black_box(&l2), out))),
    ];
    let (names, mut fs): (Vec<&str>, Vec<_>) = rows.into_iter().unzip();
    let mut t = vec![Vec::with_capacity(ROUNDS); fs.len()];
    for _ in 0..ROUNDS {
        for (ti, f) in t.iter_mut().zip(fs.iter_mut()) {
            ti.push(seconds(f.as_mut()));
        }
    }
    println!("backend {}, widths up to {width} cells, {ROUNDS} rounds, medians", Backend::active());
    for (i, name) in names.iter().enumerate() {
        let base = i - i % GROUP;
        let ratio = median((0..ROUNDS).map(|k| t[base][k] / t[i][k]).collect());
        let ns = median(t[i].clone()) * 1e9 / N as f64;
        println!("{name:26} {ns:7.1} ns per element, {ratio:.2}x the default scalar core");
    }
}

/// The sketch's cost measure: the default scalar core's box mean over boxes up to `width`
/// cells against its point sample at their low corners, `f64`, 1D to 4D, the eight calls
/// alternating over 200 rounds, the ratio taken per round and its median printed.
fn box_point(width: f64) {
    const BOX_ROUNDS: usize = 200;
    let mut rng = fastrand::Rng::with_seed(11);
    let lo: Vec<[f64; 4]> = (0..N).map(|_| core::array::from_fn(|_| rng.f64() * 200.0 - 100.0)).collect();
    let hi: Vec<[f64; 4]> = lo.iter().map(|p| p.map(|x| x + width * rng.f64())).collect();
    let n = Perlin::improved();
    let (two, three) = (|p: &[f64; 4]| [p[0], p[1]], |p: &[f64; 4]| [p[0], p[1], p[2]]);
    let mut ratios: [Vec<f64>; 4] = core::array::from_fn(|_| Vec::with_capacity(BOX_ROUNDS));
    // Each call's own loop, so nothing is called through a pointer per element.
    macro_rules! pair {
        ($r:expr, |$l:ident, $h:ident| $point:expr, $mean:expr) => {{
            let t = Instant::now();
            black_box(
                lo.iter()
                    .zip(&hi)
                    .map(|($l, $h)| {
                        let _ = $h;
                        $point
                    })
                    .sum::<f64>(),
            );
            let p = t.elapsed().as_secs_f64();
            let t = Instant::now();
            black_box(lo.iter().zip(&hi).map(|($l, $h)| $mean).sum::<f64>());
            $r.push(t.elapsed().as_secs_f64() / p);
        }};
    }
    for _ in 0..BOX_ROUNDS {
        pair!(ratios[0], |l, h| n.noise1(black_box(l[0])), n.inoise1(black_box(l[0]), h[0]));
        pair!(ratios[1], |l, h| n.noise2(black_box(two(l))), n.inoise2(black_box(two(l)), two(h)));
        pair!(ratios[2], |l, h| n.noise3(black_box(three(l))), n.inoise3(black_box(three(l)), three(h)));
        pair!(ratios[3], |l, h| n.noise4(black_box(*l)), n.inoise4(black_box(*l), *h));
    }
    println!("the default scalar core, f64, boxes up to {width:.2} cells, {BOX_ROUNDS} rounds, medians");
    for (d, r) in ratios.into_iter().enumerate() {
        println!("{}D box / point: {:.2}", d + 1, median(r));
    }
}
