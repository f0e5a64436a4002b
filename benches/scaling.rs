//! Cost of one box against its size, 1D–4D, the second moments' (`moments_2d`, `moments_3d`),
//! and `inoise2` against supersampling.
//!
//! Each size cycles through 256 pre-generated boxes of that many cells per axis at random
//! positions. Run: `cargo bench -p inoise-bench --bench scaling`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use inoise::Perlin;
use std::hint::black_box;

const BOXES: usize = 256;
const SIZES: [f64; 7] = [1.0, 4.0, 16.0, 64.0, 256.0, 1024.0, 1e9];

fn boxes<const D: usize>(seed: u64, cells: f64) -> Vec<([f64; D], [f64; D])> {
    let mut rng = fastrand::Rng::with_seed(seed);
    (0..BOXES)
        .map(|_| {
            let lo: [f64; D] = core::array::from_fn(|_| (rng.f64() - 0.5) * 1000.0);
            (lo, core::array::from_fn(|e| lo[e] + cells))
        })
        .collect()
}

fn scaling(c: &mut Criterion) {
    let n = Perlin::improved();
    macro_rules! dim {
        ($d:literal, $f:ident) => {{
            let mut g = c.benchmark_group(concat!("scaling_", stringify!($d), "d"));
            for cells in SIZES {
                let bs = boxes::<$d>($d, cells);
                g.bench_function(BenchmarkId::from_parameter(cells), |b| {
                    let mut i = 0;
                    b.iter(|| {
                        i = (i + 1) % BOXES;
                        let (lo, hi) = bs[i];
                        n.$f(black_box(lo), black_box(hi))
                    })
                });
            }
            g.finish();
        }};
    }
    {
        let mut g = c.benchmark_group("scaling_1d");
        for cells in SIZES {
            let bs = boxes::<1>(1, cells);
            g.bench_function(BenchmarkId::from_parameter(cells), |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % BOXES;
                    let (lo, hi) = bs[i];
                    n.inoise1(black_box(lo[0]), black_box(hi[0]))
                })
            });
        }
        g.finish();
    }
    dim!(2, inoise2);
    dim!(3, inoise3);
    dim!(4, inoise4);

    // A seeded permutation: the table-free path of `Perlin` against `TabledPerlin`.
    let seeded = Perlin::seeded(2001);
    let tabled = inoise::TabledPerlin::new(seeded);
    macro_rules! seeded_dim {
        ($d:literal, $group:literal, $f:ident) => {{
            let mut g = c.benchmark_group($group);
            for cells in SIZES {
                let bs = boxes::<$d>($d, cells);
                g.bench_function(BenchmarkId::new("plain", cells), |b| {
                    let mut i = 0;
                    b.iter(|| {
                        i = (i + 1) % BOXES;
                        seeded.$f(black_box(bs[i].0), black_box(bs[i].1))
                    })
                });
                g.bench_function(BenchmarkId::new("tabled", cells), |b| {
                    let mut i = 0;
                    b.iter(|| {
                        i = (i + 1) % BOXES;
                        tabled.$f(black_box(bs[i].0), black_box(bs[i].1))
                    })
                });
            }
            g
        }};
    }
    let mut g = seeded_dim!(2, "scaling_2d_seeded", inoise2);
    g.bench_function("TabledPerlin::new", |b| b.iter(|| inoise::TabledPerlin::new(black_box(seeded))));
    g.finish();
    seeded_dim!(3, "scaling_3d_seeded", inoise3).finish();
}

/// The second moments of one box against its size: `inoise2_second_moment`,
/// `inoise2_value_stats`, `inoise2_slope_stats` and `inoise3_second_moment`, from inside a cell to whole periods
/// (3D up to 64 cells: its cost grows with the volume below the period).
fn moments(c: &mut Criterion) {
    let n = Perlin::improved();
    let mut g = c.benchmark_group("moments_2d");
    for cells in [0.3, 1.0, 4.0, 16.0, 64.0, 256.0, 1024.0] {
        let bs = boxes::<2>(21, cells);
        g.bench_function(BenchmarkId::new("second_moment", cells), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) % BOXES;
                n.inoise2_second_moment::<f64>(black_box(bs[i].0), black_box(bs[i].1))
            })
        });
        g.bench_function(BenchmarkId::new("value_stats", cells), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) % BOXES;
                n.inoise2_value_stats::<f64>(black_box(bs[i].0), black_box(bs[i].1))
            })
        });
        g.bench_function(BenchmarkId::new("slope_stats", cells), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) % BOXES;
                n.inoise2_slope_stats::<f64>(black_box(bs[i].0), black_box(bs[i].1))
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("moments_3d");
    g.sample_size(10);
    for cells in [0.3, 1.0, 4.0, 16.0, 64.0] {
        let bs = boxes::<3>(23, cells);
        g.bench_function(BenchmarkId::new("second_moment", cells), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) % BOXES;
                n.inoise3_second_moment::<f64>(black_box(bs[i].0), black_box(bs[i].1))
            })
        });
    }
    g.finish();
}

/// `inoise2` over a 4×4-cell box against the mean of k×k point samples at cell-stratified
/// jittered positions, with the smallest k whose error stays within 1e-3 on every box here
/// (found by increasing k; printed once).
fn versus_supersampling(c: &mut Criterion) {
    let n = Perlin::improved();
    let bs = boxes::<2>(7, 4.0);
    let exact: Vec<f64> = bs.iter().map(|&(lo, hi)| n.inoise2(lo, hi)).collect();
    let sampled = |k: usize, lo: [f64; 2], rng: &mut fastrand::Rng| {
        let step = 4.0 / k as f64;
        let mut acc = 0.0;
        for i in 0..k {
            for j in 0..k {
                let x = lo[0] + step * (i as f64 + rng.f64());
                let y = lo[1] + step * (j as f64 + rng.f64());
                acc += n.noise2([x, y]);
            }
        }
        acc / (k * k) as f64
    };
    let mut k = 4;
    loop {
        let mut rng = fastrand::Rng::with_seed(11);
        let worst =
            bs.iter().zip(&exact).map(|(b, e)| (sampled(k, b.0, &mut rng) - e).abs()).fold(0.0, f64::max);
        if worst <= 1e-3 {
            eprintln!("supersampling: {k}×{k} samples reach 1e-3 on every 4×4-cell box (worst {worst:.2e})");
            break;
        }
        k += 4;
    }
    let mut g = c.benchmark_group("inoise2_vs_supersampling_4x4_cells");
    g.bench_function("inoise2", |b| {
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % BOXES;
            let (lo, hi) = bs[i];
            n.inoise2(black_box(lo), black_box(hi))
        })
    });
    g.bench_function(BenchmarkId::new("supersampled", format!("{k}x{k}")), |b| {
        let mut rng = fastrand::Rng::with_seed(3);
        let mut i = 0;
        b.iter(|| {
            i = (i + 1) % BOXES;
            sampled(k, black_box(bs[i].0), &mut rng)
        })
    });
    g.finish();
}

criterion_group!(benches, scaling, moments, versus_supersampling);
criterion_main!(benches);
