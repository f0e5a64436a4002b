//! Grids (`inoise::simd::grid`) on every backend this CPU supports against the scalar core
//! point by point (texel by texel) over the same grid, in one run, `f32`:
//! `cargo bench -p inoise-bench --bench grid` (default build flags). The grids' origins are
//! random (seeded), their steps 1/8 cell, the sizes those of the README's "Grids" table.
//! The `f32` evaluation's grids (`Batch<Single>`, `Batch<SingleFbm>`) are rows of the point
//! grids' groups. `-- --list` shows the cases.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use inoise::simd::{Backend, Batch};
use inoise::{Fbm, Grid, Perlin};
use std::hint::black_box;

fn backends() -> impl Iterator<Item = Backend> {
    Backend::ALL.into_iter().filter(|b| b.is_supported())
}

fn origin<const D: usize>(rng: &mut fastrand::Rng) -> [f32; D] {
    core::array::from_fn(|_| rng.f32() * 200.0 - 100.0)
}

fn grid(c: &mut Criterion) {
    let mut rng = fastrand::Rng::with_seed(17);
    let n = Perlin::improved();

    let g3 = Grid::new(origin::<3>(&mut rng), [0.125; 3], [64, 64, 64]).expect("valid grid");
    let mut out = vec![0.0f32; g3.len()];
    let mut g = c.benchmark_group("grid_noise3_64^3");
    g.throughput(Throughput::Elements(g3.len() as u64));
    g.sample_size(20);
    g.bench_function("scalar core per point", |b| {
        b.iter(|| g3.points().zip(out.iter_mut()).for_each(|(p, o)| *o = n.noise3(black_box(p))))
    });
    for backend in backends() {
        let batch = Batch::with_backend(&n, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| {
            b.iter(|| batch.noise3_grid(black_box(&g3), &mut out))
        });
    }
    let single = n.single();
    for backend in backends() {
        let batch = Batch::with_backend(&single, backend).expect("listed as supported");
        g.bench_function(format!("Single grid/{backend}"), |b| {
            b.iter(|| batch.noise3_grid(black_box(&g3), &mut out))
        });
    }
    g.finish();

    let g2 = Grid::new(origin::<2>(&mut rng), [0.125; 2], [512, 512]).expect("valid grid");
    let mut out = vec![0.0f32; g2.len()];
    let mut g = c.benchmark_group("grid_noise2_512^2");
    g.throughput(Throughput::Elements(g2.len() as u64));
    g.sample_size(20);
    g.bench_function("scalar core per point", |b| {
        b.iter(|| g2.points().zip(out.iter_mut()).for_each(|(p, o)| *o = n.noise2(black_box(p))))
    });
    for backend in backends() {
        let batch = Batch::with_backend(&n, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| {
            b.iter(|| batch.noise2_grid(black_box(&g2), &mut out))
        });
    }
    for backend in backends() {
        let batch = Batch::with_backend(&single, backend).expect("listed as supported");
        g.bench_function(format!("Single grid/{backend}"), |b| {
            b.iter(|| batch.noise2_grid(black_box(&g2), &mut out))
        });
    }
    g.finish();

    let mut grads = vec![[0.0f32; 2]; g2.len()];
    let mut g = c.benchmark_group("grid_noise2_deriv_512^2");
    g.throughput(Throughput::Elements(g2.len() as u64));
    g.sample_size(20);
    g.bench_function("scalar core per point", |b| {
        b.iter(|| {
            for ((p, o), d) in g2.points().zip(out.iter_mut()).zip(grads.iter_mut()) {
                (*o, *d) = n.noise2_deriv(black_box(p));
            }
        })
    });
    for backend in backends() {
        let batch = Batch::with_backend(&n, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| {
            b.iter(|| batch.noise2_deriv_grid(black_box(&g2), &mut out, &mut grads))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("grid_inoise2_512^2");
    g.throughput(Throughput::Elements(g2.len() as u64));
    g.sample_size(20);
    g.bench_function("scalar core per texel", |b| {
        b.iter(|| g2.cells().zip(out.iter_mut()).for_each(|((lo, hi), o)| *o = n.inoise2(black_box(lo), hi)))
    });
    for backend in backends() {
        let batch = Batch::with_backend(&n, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| {
            b.iter(|| batch.inoise2_grid(black_box(&g2), &mut out))
        });
    }
    g.finish();

    let mut out = vec![0.0f32; g3.len()];
    let mut g = c.benchmark_group("grid_inoise3_64^3");
    g.throughput(Throughput::Elements(g3.len() as u64));
    g.sample_size(10);
    g.bench_function("scalar core per texel", |b| {
        b.iter(|| g3.cells().zip(out.iter_mut()).for_each(|((lo, hi), o)| *o = n.inoise3(black_box(lo), hi)))
    });
    g.bench_function("scalar core noise3 per point", |b| {
        b.iter(|| g3.points().zip(out.iter_mut()).for_each(|(p, o)| *o = n.noise3(black_box(p))))
    });
    for backend in backends() {
        let batch = Batch::with_backend(&n, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| {
            b.iter(|| batch.inoise3_grid(black_box(&g3), &mut out))
        });
    }
    g.finish();

    let f = Fbm::new(n, 8, 2.0, 0.5).expect("constant fBm parameters are valid");
    let t2 = Grid::new(origin::<2>(&mut rng), [0.125; 2], [256, 256]).expect("valid grid");
    let mut out = vec![0.0f32; t2.len()];
    let mut g = c.benchmark_group("grid_ifbm2_256^2_8_octaves");
    g.throughput(Throughput::Elements(t2.len() as u64));
    g.sample_size(10);
    g.bench_function("scalar Fbm per texel", |b| {
        b.iter(|| t2.cells().zip(out.iter_mut()).for_each(|((lo, hi), o)| *o = f.ifbm2(black_box(lo), hi)))
    });
    for backend in backends() {
        let batch = Batch::with_backend(&f, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| {
            b.iter(|| batch.ifbm2_grid(black_box(&t2), &mut out))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("grid_fbm2_256^2_8_octaves");
    g.throughput(Throughput::Elements(t2.len() as u64));
    g.sample_size(10);
    g.bench_function("scalar Fbm per point", |b| {
        b.iter(|| t2.points().zip(out.iter_mut()).for_each(|(p, o)| *o = f.fbm2(black_box(p))))
    });
    for backend in backends() {
        let batch = Batch::with_backend(&f, backend).expect("listed as supported");
        g.bench_function(format!("grid/{backend}"), |b| b.iter(|| batch.fbm2_grid(black_box(&t2), &mut out)));
    }
    let single_fbm = f.single();
    for backend in backends() {
        let batch = Batch::with_backend(&single_fbm, backend).expect("listed as supported");
        g.bench_function(format!("SingleFbm grid/{backend}"), |b| {
            b.iter(|| batch.fbm2_grid(black_box(&t2), &mut out))
        });
    }
    g.finish();
}

criterion_group!(benches, grid);
criterion_main!(benches);
