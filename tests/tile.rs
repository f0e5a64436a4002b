//! The `tile` example's texture: it wraps (the texel past its last column is its first, as
//! the field is periodic), and box filtering beats point sampling against supersampling.

#[path = "../examples/tile/texture.rs"]
mod texture;

use inoise_core::testing::tolerance;
use texture::{Spec, rmse, tiled};

#[test]
fn the_texture_wraps() {
    for (period, seed) in [(1u16, None), (5, Some(3)), (8, None), (100, Some(11))] {
        let spec = Spec { size: 24, period, octaves: 5, seed, gain: 0.5 };
        let fbm = spec.fbm().unwrap();
        let values = spec.box_filtered(&fbm);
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

#[test]
fn box_filtering_beats_point_sampling() {
    // 32 texels over 8 cells, 7 octaves: the finest octave has 16 cells per texel.
    let spec = Spec { size: 32, period: 8, octaves: 7, seed: None, gain: 0.5 };
    let fbm = spec.fbm().unwrap();
    let truth = spec.supersampled(&fbm, 16);
    let (boxed, point) = (rmse(&spec.box_filtered(&fbm), &truth), rmse(&spec.point_sampled(&fbm), &truth));
    assert!(boxed < 0.25 * point, "box-filtered RMSE {boxed:e}, point-sampled {point:e}");
}

#[test]
fn octave_periods_grow_with_the_lacunarity() {
    let spec = Spec { size: 8, period: 8, octaves: 7, seed: None, gain: 0.5 };
    let fbm = spec.fbm().unwrap();
    let periods: Vec<u16> = fbm.octaves().map(|o| o.period()[0]).collect();
    assert_eq!(periods, [8, 16, 32, 64, 128, 256, 256]);
    assert_eq!(fbm.octaves().map(|o| o.period()[2]).max(), Some(256));
}
