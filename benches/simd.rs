//! SIMD batches against the scalar core on the same pre-generated random inputs (4096).
//! Run for the host CPU: `RUSTFLAGS="-C target-cpu=native" cargo bench --bench simd`
//! (and without RUSTFLAGS for the default build).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use inoise::simd::batch;
use inoise::{Fbm, Perlin};
use std::hint::black_box;

const N: usize = 4096;

fn inputs<const D: usize>(seed: u64) -> (Vec<[f32; D]>, Vec<[f32; D]>) {
    let mut rng = fastrand::Rng::with_seed(seed);
    let lo: Vec<[f32; D]> = (0..N).map(|_| core::array::from_fn(|_| rng.f32() * 200.0 - 100.0)).collect();
    let hi = lo.iter().map(|p| p.map(|x| x + 0.6 * rng.f32())).collect();
    (lo, hi)
}

fn simd(c: &mut Criterion) {
    let n = Perlin::improved();
    let mut out = vec![0.0f32; N];
    let (p3, h3) = inputs::<3>(1);
    let (p2, h2) = inputs::<2>(2);
    let mut g = c.benchmark_group("simd_f32");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("noise3/scalar", |b| {
        b.iter(|| {
            for (o, p) in out.iter_mut().zip(&p3) {
                *o = n.noise3(black_box(*p));
            }
        })
    });
    g.bench_function("noise3/batch", |b| b.iter(|| batch::noise3(&n, black_box(&p3), &mut out)));
    g.bench_function("inoise2<=0.6/scalar", |b| {
        b.iter(|| {
            for ((o, l), h) in out.iter_mut().zip(&p2).zip(&h2) {
                *o = n.inoise2(black_box(*l), *h);
            }
        })
    });
    g.bench_function("inoise2<=0.6/batch", |b| b.iter(|| batch::inoise2(&n, black_box(&p2), &h2, &mut out)));
    g.bench_function("inoise3<=0.6/scalar", |b| {
        b.iter(|| {
            for ((o, l), h) in out.iter_mut().zip(&p3).zip(&h3) {
                *o = n.inoise3(black_box(*l), *h);
            }
        })
    });
    g.bench_function("inoise3<=0.6/batch", |b| b.iter(|| batch::inoise3(&n, black_box(&p3), &h3, &mut out)));
    g.finish();

    // 8-octave fBm over pixel footprints of at most 1/64 cell (64 pixels per lattice cell at
    // the base octave, so up to 2 cells at the top one).
    let f = Fbm::new(n, 8, 2.0, 0.5).expect("constant fBm parameters are valid");
    let fine: Vec<[f32; 2]> =
        p2.iter().zip(&h2).map(|(l, h)| [0, 1].map(|e| l[e] + (h[e] - l[e]) / 38.4)).collect();
    let mut g = c.benchmark_group("simd_f32_fbm8");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("ifbm2/scalar", |b| {
        b.iter(|| {
            for ((o, l), h) in out.iter_mut().zip(&p2).zip(&fine) {
                *o = f.ifbm2(black_box(*l), *h);
            }
        })
    });
    g.bench_function("ifbm2/batch", |b| b.iter(|| batch::ifbm2(&f, black_box(&p2), &fine, &mut out)));
    g.finish();
}

criterion_group!(benches, simd);
criterion_main!(benches);
