//! `ifbm` against Gauss–Legendre quadrature of `fbm` itself: each axis is split at the lattice
//! lines of every octave (where fBm stops being one polynomial), 4 nodes per piece.

use crate::common;

use common::{quad_mean_split, show, uniform};
use inoise::{Fbm, Perlin};
use inoise_core::testing::tolerance;

fn breakpoints(lo: f64, hi: f64, axis: usize, octaves: u32, lacunarity: f64) -> Vec<f64> {
    let mut lines = vec![lo, hi];
    let mut freq = 1.0;
    for i in 0..octaves {
        let shift = f64::from(i) * Fbm::OCTAVE_SHIFT[axis];
        let (a, b) = (lo * freq + shift, hi * freq + shift);
        let mut k = a.floor() + 1.0;
        while k < b {
            lines.push((k - shift) / freq);
            k += 1.0;
        }
        freq *= lacunarity;
    }
    lines.sort_by(f64::total_cmp);
    lines.dedup();
    lines
}

#[test]
fn ifbm_matches_quadrature_of_fbm_on_small_boxes() {
    let mut rng = fastrand::Rng::with_seed(55);
    let mut worst = [0.0f64; 3];
    for (octaves, lacunarity, gain) in [(5, 2.0, 0.5), (4, 2.7, 0.6), (3, 1.9, -0.4)] {
        let f = Fbm::new(Perlin::improved(), octaves, lacunarity, gain).expect("valid fBm");
        for _ in 0..40 {
            let lo = [uniform(&mut rng, -10.0, 10.0), uniform(&mut rng, -10.0, 10.0)];
            let hi = [lo[0] + uniform(&mut rng, 0.0, 0.4), lo[1] + uniform(&mut rng, 0.0, 0.4)];
            let cuts = [0, 1].map(|e| breakpoints(lo[e], hi[e], e, octaves, lacunarity));
            let want = quad_mean_split(&cuts, |p| f.fbm2(p));
            let got: f64 = f.ifbm2(lo, hi);
            let err = (got - want).abs();
            assert!(err <= tolerance::MEAN_F64, "ifbm2: {err:e}\n lo = [{}]\n hi = [{}]", show(lo), show(hi));
            worst[1] = worst[1].max(err);
        }
        for _ in 0..40 {
            let lo = [uniform(&mut rng, -10.0, 10.0)];
            let hi = [lo[0] + uniform(&mut rng, 0.0, 1.5)];
            let want =
                quad_mean_split(&[breakpoints(lo[0], hi[0], 0, octaves, lacunarity)], |p| f.fbm1(p[0]));
            let got: f64 = f.ifbm1(lo[0], hi[0]);
            assert!((got - want).abs() <= tolerance::MEAN_F64, "ifbm1 [{}]..[{}]", show(lo), show(hi));
            worst[0] = worst[0].max((got - want).abs());
        }
        for _ in 0..8 {
            let lo: [f64; 3] = core::array::from_fn(|_| uniform(&mut rng, -10.0, 10.0));
            let hi: [f64; 3] = core::array::from_fn(|e| lo[e] + uniform(&mut rng, 0.0, 0.2));
            let cuts = [0, 1, 2].map(|e| breakpoints(lo[e], hi[e], e, octaves, lacunarity));
            let want = quad_mean_split(&cuts, |p| f.fbm3(p));
            let got: f64 = f.ifbm3(lo, hi);
            assert!((got - want).abs() <= tolerance::MEAN_F64, "ifbm3 [{}]..[{}]", show(lo), show(hi));
            worst[2] = worst[2].max((got - want).abs());
        }
    }
    eprintln!("worst |ifbm − quadrature of fbm| 1D..3D: {worst:?}");
}

#[test]
fn wide_footprints_fade_out_without_clamping() {
    // Octave i of a box w cells wide averages over w·2^i cells: the mean shrinks with width.
    let f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5).expect("valid fBm");
    let mut last = f64::INFINITY;
    for width in [1.0, 8.0, 64.0, 512.0] {
        let mut rng = fastrand::Rng::with_seed(5);
        let rms = (0..200)
            .map(|_| {
                let lo = [uniform(&mut rng, -1e3, 1e3), uniform(&mut rng, -1e3, 1e3)];
                let m: f64 = f.ifbm2(lo, [lo[0] + width, lo[1] + width]);
                m * m
            })
            .sum::<f64>()
            .sqrt();
        assert!(rms < last, "width {width}: rms {rms} did not shrink (was {last})");
        last = rms;
    }
}
