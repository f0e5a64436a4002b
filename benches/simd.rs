//! Batch kernels on every backend this CPU supports against the scalar core, on the same
//! pre-generated random inputs (4096; boxes at most 0.6 cells per axis), in one run:
//! `cargo bench -p inoise-bench --bench simd` (default build flags). The backend of the `batch::` free
//! functions is `Backend::active()`, which `INOISE_SIMD` overrides; these benches name
//! each backend explicitly through `Batch::with_backend`, beside the scalar core called element
//! by element (`scalar core`). `-- --list` shows the groups.

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use inoise::simd::{Backend, Batch, Lane, lanes, wide::f32x8};
use inoise::{Fbm, Perlin};
use inoise_bench::{per_element, per_vector};
use std::hint::black_box;

const N: usize = 4096;

fn inputs<const D: usize>(seed: u64) -> (Vec<[f64; D]>, Vec<[f64; D]>) {
    let mut rng = fastrand::Rng::with_seed(seed);
    let lo: Vec<[f64; D]> = (0..N).map(|_| core::array::from_fn(|_| rng.f64() * 200.0 - 100.0)).collect();
    let hi = lo.iter().map(|p| p.map(|x| x + 0.6 * rng.f64())).collect();
    (lo, hi)
}

fn narrow<const D: usize>(v: &[[f64; D]]) -> Vec<[f32; D]> {
    v.iter().map(|p| p.map(|x| x as f32)).collect()
}

fn backends() -> impl Iterator<Item = Backend> {
    Backend::ALL.into_iter().filter(|b| b.is_supported())
}

/// `noise3`, `inoise2` and `inoise3` in element type `T`, every backend.
fn group<T: inoise::simd::batch::BatchFloat>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    n: &Perlin,
    (p3, h3): &(Vec<[T; 3]>, Vec<[T; 3]>),
    (p2, h2): &(Vec<[T; 2]>, Vec<[T; 2]>),
) {
    let mut out = vec![T::default(); N];
    // The scalar core called element by element, as a loop over the slices would: the
    // baseline a caller compares against (the `scalar` backend adds the batch driver's
    // staging).
    g.bench_function("noise3/scalar core", |bench| {
        bench.iter(|| {
            for (o, p) in out.iter_mut().zip(black_box(p3)) {
                *o = n.noise3(*p);
            }
        })
    });
    g.bench_function("inoise2/scalar core", |bench| {
        bench.iter(|| {
            for ((o, l), h) in out.iter_mut().zip(black_box(p2)).zip(h2) {
                *o = n.inoise2(*l, *h);
            }
        })
    });
    g.bench_function("inoise3/scalar core", |bench| {
        bench.iter(|| {
            for ((o, l), h) in out.iter_mut().zip(black_box(p3)).zip(h3) {
                *o = n.inoise3(*l, *h);
            }
        })
    });
    for b in backends() {
        let batch = Batch::with_backend(n, b).expect("listed as supported");
        g.bench_function(format!("noise3/{b}"), |bench| bench.iter(|| batch.noise3(black_box(p3), &mut out)));
        g.bench_function(format!("inoise2/{b}"), |bench| {
            bench.iter(|| batch.inoise2(black_box(p2), h2, &mut out))
        });
        g.bench_function(format!("inoise3/{b}"), |bench| {
            bench.iter(|| batch.inoise3(black_box(p3), h3, &mut out))
        });
    }
}

fn simd(c: &mut Criterion) {
    let n = Perlin::improved();
    let (p3, h3) = inputs::<3>(1);
    let (p2, h2) = inputs::<2>(2);
    let mut g = c.benchmark_group("simd_f32");
    g.throughput(Throughput::Elements(N as u64));
    group::<f32>(&mut g, &n, &(narrow(&p3), narrow(&h3)), &(narrow(&p2), narrow(&h2)));
    g.finish();
    let mut g = c.benchmark_group("simd_f64");
    g.throughput(Throughput::Elements(N as u64));
    group::<f64>(&mut g, &n, &(p3.clone(), h3.clone()), &(p2.clone(), h2.clone()));
    g.finish();

    // The f32 evaluation's batches (`Batch<Single>`), every backend, against `Single` element by
    // element (`single scalar core`), on the same inputs as `simd_f32`.
    let single = n.single();
    let (s3, t3, s2, t2) = (narrow(&p3), narrow(&h3), narrow(&p2), narrow(&h2));
    let mut out = vec![0.0f32; N];
    let mut g = c.benchmark_group("simd_single");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("noise3/single scalar core", |bench| {
        bench.iter(|| out.iter_mut().zip(black_box(&s3)).for_each(|(o, p)| *o = single.noise3(*p)))
    });
    g.bench_function("inoise2/single scalar core", |bench| {
        bench.iter(|| {
            out.iter_mut().zip(black_box(&s2)).zip(&t2).for_each(|((o, l), h)| *o = single.inoise2(*l, *h))
        })
    });
    g.bench_function("inoise3/single scalar core", |bench| {
        bench.iter(|| {
            out.iter_mut().zip(black_box(&s3)).zip(&t3).for_each(|((o, l), h)| *o = single.inoise3(*l, *h))
        })
    });
    for b in backends() {
        let batch = Batch::with_backend(&single, b).expect("listed as supported");
        g.bench_function(format!("noise3/{b}"), |bench| {
            bench.iter(|| batch.noise3(black_box(&s3), &mut out))
        });
        g.bench_function(format!("inoise2/{b}"), |bench| {
            bench.iter(|| batch.inoise2(black_box(&s2), &t2, &mut out))
        });
        g.bench_function(format!("inoise3/{b}"), |bench| {
            bench.iter(|| batch.inoise3(black_box(&s3), &t3, &mut out))
        });
    }
    g.finish();

    // One `f32x8` at a time through `lanes::noise3` and `lanes::inoise2` (on the active
    // backend) against the scalar core element by element.
    let x: Vec<[f32x8; 3]> = narrow(&p3)
        .chunks_exact(8)
        .map(|c| core::array::from_fn(|e| f32x8::from_array(core::array::from_fn(|i| c[i][e]))))
        .collect();
    let mut g = c.benchmark_group("lanes_f32x8");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("noise3/scalar core", |b| {
        b.iter(|| {
            let mut acc = 0.0f32;
            for v in &x {
                for i in 0..8 {
                    acc += n.noise3(black_box(core::array::from_fn::<f32, 3, _>(|e| v[e].to_array()[i])));
                }
            }
            acc
        })
    });
    g.bench_function(format!("noise3/{}", Backend::active()), |b| {
        // Every lane summed, as the scalar loop sums every point.
        b.iter(|| {
            x.iter().map(|v| lanes::noise3(&n, black_box(*v)).to_array().iter().sum::<f32>()).sum::<f32>()
        })
    });
    // The f32 evaluation: `Single::noise3` element by element and `lanes::single_noise3`.
    let single = n.single();
    g.bench_function("single_noise3/scalar core", |b| {
        b.iter(|| {
            let mut acc = 0.0f32;
            for v in &x {
                for i in 0..8 {
                    acc +=
                        single.noise3(black_box(core::array::from_fn::<f32, 3, _>(|e| v[e].to_array()[i])));
                }
            }
            acc
        })
    });
    g.bench_function(format!("single_noise3/{}", Backend::active()), |b| {
        b.iter(|| {
            x.iter()
                .map(|v| lanes::single_noise3(&single, black_box(*v)).to_array().iter().sum::<f32>())
                .sum::<f32>()
        })
    });
    // Boxes: `lanes::inoise2` on pairs of `f32x8` corners, the same boxes as `simd_f32`.
    let pack = |v: &[[f32; 2]]| -> Vec<[f32x8; 2]> {
        v.chunks_exact(8)
            .map(|c| core::array::from_fn(|e| f32x8::from_array(core::array::from_fn(|i| c[i][e]))))
            .collect()
    };
    let (bl, bh) = (pack(&narrow(&p2)), pack(&narrow(&h2)));
    g.bench_function("inoise2/scalar core", |b| {
        b.iter(|| {
            let mut acc = 0.0f32;
            for (l, h) in bl.iter().zip(&bh) {
                for i in 0..8 {
                    let corner = |v: &[f32x8; 2]| core::array::from_fn::<f32, 2, _>(|e| v[e].to_array()[i]);
                    acc += n.inoise2(black_box(corner(l)), corner(h));
                }
            }
            acc
        })
    });
    g.bench_function(format!("inoise2/{}", Backend::active()), |b| {
        b.iter(|| {
            bl.iter()
                .zip(&bh)
                .map(|(l, h)| lanes::inoise2(&n, black_box(*l), *h).to_array().iter().sum::<f32>())
                .sum::<f32>()
        })
    });
    // The f32 evaluation's boxes: `Single::inoise2`/`inoise3` element by element, their lanes,
    // and the default path's (`Perlin::inoise3` element by element, `lanes::inoise3`).
    let pack3 = |v: &[[f32; 3]]| -> Vec<[f32x8; 3]> {
        v.chunks_exact(8)
            .map(|c| core::array::from_fn(|e| f32x8::from_array(core::array::from_fn(|i| c[i][e]))))
            .collect()
    };
    let (cl, ch) = (pack3(&narrow(&p3)), pack3(&narrow(&h3)));
    g.bench_function("single_inoise2/scalar core", |b| {
        b.iter(|| per_element(&bl, &bh, |l, h| single.inoise2(black_box(l), h)))
    });
    g.bench_function(format!("single_inoise2/{}", Backend::active()), |b| {
        b.iter(|| per_vector(&bl, &bh, |l, h| lanes::single_inoise2(&single, black_box(l), h)))
    });
    g.bench_function("inoise3/scalar core", |b| {
        b.iter(|| per_element(&cl, &ch, |l, h| n.inoise3(black_box(l), h)))
    });
    g.bench_function(format!("inoise3/{}", Backend::active()), |b| {
        b.iter(|| per_vector(&cl, &ch, |l, h| lanes::inoise3(&n, black_box(l), h)))
    });
    g.bench_function("single_inoise3/scalar core", |b| {
        b.iter(|| per_element(&cl, &ch, |l, h| single.inoise3(black_box(l), h)))
    });
    g.bench_function(format!("single_inoise3/{}", Backend::active()), |b| {
        b.iter(|| per_vector(&cl, &ch, |l, h| lanes::single_inoise3(&single, black_box(l), h)))
    });
    g.finish();

    // 8-octave fBm over pixel footprints of at most 1/64 cell (64 pixels per lattice cell at
    // the base octave, so up to 2 cells at the top one).
    let f = Fbm::new(n, 8, 2.0, 0.5).expect("constant fBm parameters are valid");
    let (l2, h2) = (narrow(&p2), narrow(&h2));
    let fine: Vec<[f32; 2]> =
        l2.iter().zip(&h2).map(|(l, h)| [0, 1].map(|e| l[e] + (h[e] - l[e]) / 38.4)).collect();
    let mut out = vec![0.0f32; N];
    let mut g = c.benchmark_group("simd_f32_fbm8");
    g.throughput(Throughput::Elements(N as u64));
    for b in backends() {
        let batch = Batch::with_backend(&f, b).expect("listed as supported");
        g.bench_function(format!("ifbm2/{b}"), |bench| {
            bench.iter(|| batch.ifbm2(black_box(&l2), &fine, &mut out))
        });
    }
    g.finish();

    // Values with gradients, f64, every backend.
    let (p3, h3) = inputs::<3>(3);
    let mut out = vec![0.0f64; N];
    let mut grads = vec![[0.0f64; 3]; N];
    let mut g = c.benchmark_group("simd_f64_deriv");
    g.throughput(Throughput::Elements(N as u64));
    for b in backends() {
        let batch = Batch::with_backend(&n, b).expect("listed as supported");
        g.bench_function(format!("noise3_deriv/{b}"), |bench| {
            bench.iter(|| batch.noise3_deriv(black_box(&p3), &mut out, &mut grads))
        });
        g.bench_function(format!("inoise3_deriv/{b}"), |bench| {
            bench.iter(|| batch.inoise3_deriv(black_box(&p3), &h3, &mut out, &mut grads))
        });
    }
    g.finish();
}

criterion_group!(benches, simd);
criterion_main!(benches);
