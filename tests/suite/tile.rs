//! The `tile` example's texture: it wraps (the texel past its last column is its first, as
//! the field is periodic), and each box-filtered texel is the exact mean of the fBm over its
//! square (against quadrature of the point fBm), where point sampling and supersampling are not.

use crate::common;
#[path = "../../examples/tile/texture.rs"]
mod texture;

use common::{check_box, quad_mean_split};
use inoise::Fbm;
use inoise_core::testing::tolerance;
use texture::{Spec, rmse, tiled};

#[test]
fn the_texture_wraps() {
    for (period, seed) in [(1u16, None), (5, Some(3)), (8, None), (100, Some(11))] {
        let spec = Spec { size: 24, period, octaves: 5, seed, gain: 0.5 };
        let fbm = spec.fbm().unwrap();
        let values = spec.box_filtered(&fbm).unwrap();
        // The grid bake is the per-texel `ifbm2` to rounding (separable sums, another order).
        let per_texel = spec.box_filtered_per_texel(&fbm);
        for (k, (a, b)) in values.iter().zip(&per_texel).enumerate() {
            assert!(
                (a - b).abs() <= tolerance::ROUNDING,
                "period {period} texel {k}: grid {a:e} vs ifbm2 {b:e}"
            );
        }
        // The column after the last one (x from P to P + P/N) is the first column.
        for y in 0..spec.size {
            let (y0, y1) = spec.texel(y);
            let (x0, x1) = spec.texel(spec.size);
            let next: f64 = fbm.ifbm2([x0, y0], [x1, y1]);
            let first = values[y * spec.size];
            assert!(
                (next - first).abs() <= tolerance::MEAN_F64,
                "period {period} row {y}: {next:e} vs {first:e}"
            );
            // And across the bottom edge.
            let (x0, x1) = spec.texel(y);
            let (y0, y1) = spec.texel(spec.size);
            let below: f64 = fbm.ifbm2([x0, y0], [x1, y1]);
            assert!(
                (below - values[y]).abs() <= tolerance::MEAN_F64,
                "period {period} column {y}: {below:e} vs {:e}",
                values[y]
            );
        }
        // The tiled preview is the texture twice in each direction.
        let t = tiled(&values, spec.size);
        assert_eq!(t[spec.size * 2 * spec.size + spec.size + 3], values[3]);
    }
}

/// Where `x ∈ (lo, hi)` crosses a lattice line of some octave of `fbm` along `axis`: octave
/// `o` samples the field at `x · o.frequency + shift`, a polynomial in `x` between two such
/// lines. Sorted, with `lo` and `hi` at the ends, so each piece between two cuts is one
/// polynomial of degree ≤ 6 per axis for every octave at once.
fn breakpoints(fbm: &Fbm, lo: f64, hi: f64, axis: usize) -> Vec<f64> {
    let mut cuts = vec![lo, hi];
    for o in fbm.octaves() {
        let (freq, shift) = (o.frequency, o.shift::<2>()[axis]);
        let mut k = (lo * freq + shift).floor() + 1.0;
        while k < hi * freq + shift {
            let x = (k - shift) / freq;
            // A line that rounds onto or past an end adds nothing (and must not move the end).
            if lo < x && x < hi {
                cuts.push(x);
            }
            k += 1.0;
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts
}

/// Every texel of the `tile` example's box-filtered texture (`Spec::box_filtered`) against
/// an independent exact mean of the fBm over the texel's box (`Spec::texel` per axis): 4-point
/// Gauss–Legendre quadrature of the point fBm (`fbm2`), each axis split at every lattice line
/// of every octave ([`breakpoints`]), so that each piece is a polynomial of degree ≤ 6 per
/// axis and the quadrature (exact to degree 7) is the exact mean of the point values.
///
/// The bound is derived from the definition of `Fbm` (crates/inoise-core/src/fbm.rs): there
/// is no normalisation, `ifbm2(lo, hi) = Σᵢ aᵢ · mᵢ` with `aᵢ = gainⁱ` (`Octave::amplitude`,
/// by repeated multiplication) and `mᵢ = inoise2` of octave `i`'s field over the box mapped
/// by `x · lacunarityⁱ + i·s` (the affine map keeps means). Each `mᵢ` is within
/// `tolerance::MEAN_F64` of its exact mean (the accuracy contract, stated against quadrature
/// of the point noise, so the point values' own error is inside it), and the exact fBm mean
/// is `Σᵢ aᵢ` × the exact octave means, so `|ifbm2 − exact| ≤ MEAN_F64 · Σᵢ |aᵢ|`. On top
/// comes the rounding of the two sums: the six terms of `Σᵢ aᵢ · mᵢ` and the quadrature's
/// few thousand weighted point values per texel (weights summing to 1, values at most
/// `fbm.bound::<2>()`; the rounding typically grows as `√n · ε · bound`, about 1e-14, far
/// from the worst case `n · ε · bound`), both within `tolerance::ROUNDING`. So each texel:
/// `MEAN_F64 · Σᵢ |aᵢ| + ROUNDING` (2.07e-12 for 6 octaves of gain 0.5, 2.48e-12 for 6
/// octaves of gain −0.6).
///
/// The original intent, box filtering beats sampling, is kept against the same exact means:
/// the point-sampled texture and a 4 × 4 supersampled one both miss the per-texel bound,
/// and both have a larger RMSE than the box-filtered texture.
#[test]
fn box_filtered_texels_are_the_exact_texel_means() {
    // Reference permutation: 16 texels over 4 cells, 6 octaves (the finest has 8 cells per
    // texel). Seeded: a period of 3 cells over 20 texels (texel edges off the binary grid),
    // negative gain. The quadrature's cost grows with (period · Σ frequencies)², not the size.
    let specs = [
        Spec { size: 16, period: 4, octaves: 6, seed: None, gain: 0.5 },
        Spec { size: 20, period: 3, octaves: 6, seed: Some(7), gain: -0.6 },
    ];
    for spec in specs {
        let fbm = spec.fbm().unwrap();
        let amplitudes: f64 = fbm.octaves().map(|o| o.amplitude.abs()).sum();
        let tol = tolerance::MEAN_F64 * amplitudes + tolerance::ROUNDING;
        let boxed = spec.box_filtered(&fbm).unwrap();
        // Texel i's cuts along x (axis 0) and along y (axis 1): the octave shifts differ.
        let cuts: [Vec<Vec<f64>>; 2] = [0, 1].map(|axis| {
            (0..spec.size)
                .map(|i| {
                    let (lo, hi) = spec.texel(i);
                    breakpoints(&fbm, lo, hi, axis)
                })
                .collect()
        });
        let mut exact = Vec::with_capacity(boxed.len());
        let mut worst = (0.0f64, 0, 0);
        for y in 0..spec.size {
            let (y0, y1) = spec.texel(y);
            for x in 0..spec.size {
                let (x0, x1) = spec.texel(x);
                let want = quad_mean_split(&[cuts[0][x].clone(), cuts[1][y].clone()], |p| fbm.fbm2(p));
                let what = format!("{spec:?}: texel (x {x}, y {y})");
                let err = check_box(&what, [x0, y0], [x1, y1], boxed[y * spec.size + x], want, tol);
                if err > worst.0 {
                    worst = (err, x, y);
                }
                exact.push(want);
            }
        }
        let point = spec.point_sampled(&fbm);
        let supersampled = spec.supersampled(&fbm, 4);
        let max_err = |v: &[f64]| v.iter().zip(&exact).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let (box_rmse, point_rmse, super_rmse) =
            (rmse(&boxed, &exact), rmse(&point, &exact), rmse(&supersampled, &exact));
        eprintln!(
            "{spec:?}: worst |box-filtered − exact| {:e} at texel (x {}, y {}) (bound {tol:e}); \
             RMSE box-filtered {box_rmse:e}, 4x4 supersampled {super_rmse:e}, point-sampled {point_rmse:e}",
            worst.0, worst.1, worst.2
        );
        assert!(
            max_err(&point) > tol,
            "{spec:?}: point samples within the bound: the check would not see them"
        );
        assert!(max_err(&supersampled) > tol, "{spec:?}: 4x4 supersampling within the bound");
        assert!(
            box_rmse < super_rmse && box_rmse < point_rmse,
            "{spec:?}: RMSE box {box_rmse:e}, supersampled {super_rmse:e}, point {point_rmse:e}"
        );
    }
}

#[test]
fn octave_periods_grow_with_the_lacunarity() {
    let spec = Spec { size: 8, period: 8, octaves: 7, seed: None, gain: 0.5 };
    let fbm = spec.fbm().unwrap();
    let periods: Vec<u16> = fbm.octaves().map(|o| o.period()[0]).collect();
    assert_eq!(periods, [8, 16, 32, 64, 128, 256, 256]);
    assert_eq!(fbm.octaves().map(|o| o.period()[2]).max(), Some(256));
}
