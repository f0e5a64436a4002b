//! Value tests against `data/vectors.txt`, written by `scripts/vectors.py`: an independent
//! Python implementation, in exact rational arithmetic, of the documented noise of every
//! dimension, the seeded shuffle and the exact box mean, plus Ken Perlin's `ImprovedNoise`
//! in double arithmetic. These also pin the output of the seeded fields (value stability).

// 3.14 is Perlin's published input, not an approximation of π.
#![allow(clippy::approx_constant)]

use crate::common;

use common::{check_box, inoise, noise, show};
use inoise::{Fade, Perlin};
use inoise_core::testing::tolerance;

const DATA: &str = include_str!("../data/vectors.txt");

fn rows(kind: &str) -> impl Iterator<Item = Vec<&'static str>> + '_ {
    DATA.lines().filter(move |l| l.split(' ').next() == Some(kind)).map(|l| l.split(' ').skip(1).collect())
}

fn num(s: &str) -> f64 {
    s.parse().unwrap_or_else(|_| panic!("bad number {s:?} in vectors.txt"))
}

fn field(name: &str) -> Perlin {
    match name {
        "improved" => Perlin::improved(),
        "classic" => Perlin::classic(),
        "seeded42" => Perlin::seeded(42),
        "seeded0" => Perlin::seeded(0).with_fade(Fade::Quintic),
        _ => panic!("unknown field {name}"),
    }
}

fn fixed<const D: usize>(v: &[f64]) -> [f64; D] {
    core::array::from_fn(|i| v[i])
}

#[test]
fn seeded_shuffle_is_the_documented_one() {
    let mut n = 0;
    for r in rows("perm") {
        let seed: u64 = r[0].parse().unwrap_or_default();
        let want: Vec<u8> = r[1..].iter().map(|s| s.parse().unwrap_or_default()).collect();
        assert_eq!(&Perlin::seeded(seed).permutation()[..16], &want[..], "seed {seed}");
        n += 1;
    }
    assert_eq!(n, 3);
}

#[test]
fn noise3_matches_perlins_improved_noise() {
    let n = Perlin::improved();
    let mut worst = (0.0f64, 0.0f64);
    let mut count = 0;
    for r in rows("java") {
        let v: Vec<f64> = r.iter().map(|s| num(s)).collect();
        let p = fixed::<3>(&v);
        let got: f64 = n.noise3(p);
        let err = (got - v[3]).abs();
        assert!(err <= tolerance::POINT_F64, "noise3 at [{}]: {got} vs Perlin {}", show(p), v[3]);
        worst.0 = worst.0.max(err);
        count += 1;
    }
    // f32: the reference evaluated at points that are exactly f32 values.
    for r in rows("java32") {
        let v: Vec<f64> = r.iter().map(|s| num(s)).collect();
        let p32 = fixed::<3>(&v).map(|x| x as f32);
        let got: f32 = n.noise3(p32);
        let err32 = (f64::from(got) - v[3]).abs();
        assert!(err32 <= tolerance::POINT_F32, "f32 noise3 at {p32:?}: {got} vs Perlin {}", v[3]);
        worst.1 = worst.1.max(err32);
    }
    // Published values (from Perlin's ImprovedNoise.java).
    for (p, want) in [
        ([3.14, 42.0, 7.0], 0.13691995878400012),
        ([0.5, 0.5, 0.5], -0.25),
        ([-3.14, -42.5, 7.25], -0.7063475021053753),
    ] {
        let got: f64 = n.noise3(p);
        assert!((got - want).abs() <= tolerance::POINT_F64, "noise3({p:?}) = {got}");
    }
    assert_eq!(count, 200);
    eprintln!("worst |noise3 − ImprovedNoise|: f64 {:e}, f32 {:e}", worst.0, worst.1);
}

#[test]
fn noise_of_every_dimension_matches_the_exact_definition() {
    let mut count = 0;
    for r in rows("noise") {
        let n = field(r[0]);
        let dim: usize = r[1].parse().unwrap_or_default();
        let v: Vec<f64> = r[2..].iter().map(|s| num(s)).collect();
        let want = v[dim];
        let got = match dim {
            1 => noise(&n, fixed::<1>(&v)),
            2 => noise(&n, fixed::<2>(&v)),
            3 => noise(&n, fixed::<3>(&v)),
            _ => noise(&n, fixed::<4>(&v)),
        };
        assert!(
            (got - want).abs() <= tolerance::POINT_F64,
            "{} {dim}D at {:?}: {got} vs exact {want}",
            r[0],
            &v[..dim]
        );
        count += 1;
    }
    assert_eq!(count, 400);
}

#[test]
fn box_means_match_exact_rational_integration() {
    let mut worst = [0.0f64; 4];
    for r in rows("mean") {
        let n = field(r[0]);
        let dim: usize = r[1].parse().unwrap_or_default();
        let v: Vec<f64> = r[2..].iter().map(|s| num(s)).collect();
        let (lo, hi, want) = (&v[..dim], &v[dim..2 * dim], v[2 * dim]);
        let err = match dim {
            1 => check_box(
                "exact 1D",
                fixed::<1>(lo),
                fixed(hi),
                inoise(&n, fixed::<1>(lo), fixed(hi)),
                want,
                tolerance::MEAN_F64,
            ),
            2 => check_box(
                "exact 2D",
                fixed::<2>(lo),
                fixed(hi),
                inoise(&n, fixed::<2>(lo), fixed(hi)),
                want,
                tolerance::MEAN_F64,
            ),
            3 => check_box(
                "exact 3D",
                fixed::<3>(lo),
                fixed(hi),
                inoise(&n, fixed::<3>(lo), fixed(hi)),
                want,
                tolerance::MEAN_F64,
            ),
            _ => check_box(
                "exact 4D",
                fixed::<4>(lo),
                fixed(hi),
                inoise(&n, fixed::<4>(lo), fixed(hi)),
                want,
                tolerance::MEAN_F64,
            ),
        };
        worst[dim - 1] = worst[dim - 1].max(err);
    }
    eprintln!("worst |inoise − exact rational mean| 1D..4D: {worst:?}");
}
