//! Scalar core benches: point noise against the `noise` crate, box means against point
//! samples, and the worst-case cost of one box. Inputs are 4096 pre-generated random
//! values cycled through; results go through `black_box`.
//!
//! Run: `cargo bench -p inoise-bench --bench core` (add `-- --quick` for a short run).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use inoise::Perlin;
use noise::NoiseFn;
use std::hint::black_box;

const N: usize = 4096;

fn points<const D: usize>(seed: u64, range: f64) -> Vec<[f64; D]> {
    let mut rng = fastrand::Rng::with_seed(seed);
    (0..N).map(|_| core::array::from_fn(|_| (rng.f64() * 2.0 - 1.0) * range)).collect()
}

/// Boxes of at most 0.6 cells per axis (a pixel footprint at texture scale).
fn small_boxes<const D: usize>(seed: u64) -> Vec<([f64; D], [f64; D])> {
    let mut rng = fastrand::Rng::with_seed(seed);
    points::<D>(seed, 100.0)
        .into_iter()
        .map(|lo| (lo, core::array::from_fn(|e| lo[e] + 0.6 * rng.f64())))
        .collect()
}

fn noise3_vs_noise_crate(c: &mut Criterion) {
    let pts = points::<3>(1, 100.0);
    let ours = Perlin::improved();
    let theirs = noise::Perlin::new(0);
    let mut g = c.benchmark_group("noise3_f64");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("inoise::noise3", |b| {
        b.iter(|| pts.iter().map(|&p| ours.noise3(black_box(p))).sum::<f64>())
    });
    g.bench_function("noise-0.9::Perlin::get", |b| {
        b.iter(|| pts.iter().map(|&p| theirs.get(black_box(p))).sum::<f64>())
    });
    g.finish();
}

fn box_vs_point(c: &mut Criterion) {
    let n = Perlin::improved();
    let mut g = c.benchmark_group("box_vs_point");
    g.throughput(Throughput::Elements(N as u64));
    macro_rules! dim {
        ($d:literal, $point:ident, $mean:ident) => {
            let pts = points::<$d>(10 + $d, 100.0);
            let boxes = small_boxes::<$d>(20 + $d);
            g.bench_function(BenchmarkId::new("point", $d), |b| {
                b.iter(|| pts.iter().map(|&p| n.$point(black_box(p))).sum::<f64>())
            });
            g.bench_function(BenchmarkId::new("box<=0.6", $d), |b| {
                b.iter(|| boxes.iter().map(|&(lo, hi)| n.$mean(black_box(lo), black_box(hi))).sum::<f64>())
            });
        };
    }
    let pts1: Vec<f64> = points::<1>(11, 100.0).into_iter().map(|p| p[0]).collect();
    let boxes1: Vec<(f64, f64)> = small_boxes::<1>(21).into_iter().map(|(a, b)| (a[0], b[0])).collect();
    g.bench_function(BenchmarkId::new("point", 1), |b| {
        b.iter(|| pts1.iter().map(|&x| n.noise1(black_box(x))).sum::<f64>())
    });
    g.bench_function(BenchmarkId::new("box<=0.6", 1), |b| {
        b.iter(|| boxes1.iter().map(|&(lo, hi)| n.inoise1(black_box(lo), black_box(hi))).sum::<f64>())
    });
    dim!(2, noise2, inoise2);
    dim!(3, noise3, inoise3);
    dim!(4, noise4, inoise4);
    g.finish();
}

/// The most expensive boxes: every axis long enough for 256 interior residues plus four
/// boundary points, and the whole range.
fn worst_case_box(c: &mut Criterion) {
    let n = Perlin::improved();
    let mut g = c.benchmark_group("worst_box");
    g.sample_size(20);
    let (lo, hi) = (0.37, 1000.61);
    g.bench_function("3D [0.37, 1000.61]^3", |b| {
        b.iter(|| n.inoise3(black_box([lo; 3]), black_box([hi; 3])))
    });
    g.bench_function("3D whole range", |b| {
        b.iter(|| n.inoise3(black_box([-f64::MAX; 3]), black_box([f64::MAX; 3])))
    });
    g.bench_function("4D [0.37, 1000.61]^4", |b| {
        b.iter(|| n.inoise4(black_box([lo; 4]), black_box([hi; 4])))
    });
    g.finish();
}

/// A periodic field (period 7 on every axis) against the plain one: points and small boxes
/// (which the plain field runs through the small-box kernels and a periodic one through the
/// per-axis sums), and huge boxes, which should cost no more on the periodic field.
fn periodic_vs_plain(c: &mut Criterion) {
    let plain = Perlin::seeded(5);
    let seven = plain.with_period([7; 4]).expect("7 is a valid period");
    let pts = points::<3>(7, 100.0);
    let boxes = small_boxes::<3>(8);
    let mut g = c.benchmark_group("periodic_vs_plain");
    for (name, n) in [("plain", plain), ("period7", seven)] {
        let mut i = 0;
        g.bench_function(BenchmarkId::new("noise3", name), |b| {
            b.iter(|| {
                i = (i + 1) % N;
                n.noise3(black_box(pts[i]))
            })
        });
        g.bench_function(BenchmarkId::new("inoise3 box<=0.6", name), |b| {
            b.iter(|| {
                i = (i + 1) % N;
                let (lo, hi) = boxes[i];
                n.inoise3(black_box(lo), black_box(hi))
            })
        });
        g.bench_function(BenchmarkId::new("inoise3 [0.37, 1000.61]^3", name), |b| {
            b.iter(|| n.inoise3(black_box([0.37; 3]), black_box([1000.61; 3])))
        });
        g.bench_function(BenchmarkId::new("inoise4 [0.37, 1000.61]^4", name), |b| {
            b.iter(|| n.inoise4(black_box([0.37; 4]), black_box([1000.61; 4])))
        });
        g.bench_function(BenchmarkId::new("inoise3 [0.37, 1e12]^3", name), |b| {
            b.iter(|| n.inoise3(black_box([0.37; 3]), black_box([1e12; 3])))
        });
        g.bench_function(BenchmarkId::new("inoise3 whole range", name), |b| {
            b.iter(|| n.inoise3(black_box([-f64::MAX; 3]), black_box([f64::MAX; 3])))
        });
    }
    g.finish();
}

/// Values with their gradients against values alone, 2D and 3D, points and boxes ≤ 0.6 cells.
fn deriv_vs_value(c: &mut Criterion) {
    let n = Perlin::improved();
    let mut g = c.benchmark_group("deriv_vs_value");
    g.throughput(Throughput::Elements(N as u64));
    macro_rules! dim {
        ($d:literal, $point:ident, $point_deriv:ident, $mean:ident, $mean_deriv:ident) => {
            let pts = points::<$d>(30 + $d, 100.0);
            let boxes = small_boxes::<$d>(40 + $d);
            g.bench_function(BenchmarkId::new(stringify!($point), $d), |b| {
                b.iter(|| pts.iter().map(|&p| n.$point(black_box(p))).sum::<f64>())
            });
            g.bench_function(BenchmarkId::new(stringify!($point_deriv), $d), |b| {
                b.iter(|| pts.iter().map(|&p| n.$point_deriv(black_box(p)).1[0]).sum::<f64>())
            });
            g.bench_function(BenchmarkId::new(stringify!($mean), $d), |b| {
                b.iter(|| boxes.iter().map(|&(lo, hi)| n.$mean(black_box(lo), black_box(hi))).sum::<f64>())
            });
            g.bench_function(BenchmarkId::new(stringify!($mean_deriv), $d), |b| {
                b.iter(|| {
                    boxes
                        .iter()
                        .map(|&(lo, hi)| n.$mean_deriv(black_box(lo), black_box(hi)).1[0])
                        .sum::<f64>()
                })
            });
        };
    }
    dim!(2, noise2, noise2_deriv, inoise2, inoise2_deriv);
    dim!(3, noise3, noise3_deriv, inoise3, inoise3_deriv);
    g.finish();
}

criterion_group!(
    benches,
    noise3_vs_noise_crate,
    box_vs_point,
    worst_case_box,
    deriv_vs_value,
    periodic_vs_plain
);
criterion_main!(benches);
