//! A tileable fBm texture: one period of a periodic field, each texel the exact mean of the
//! fBm over its square (`ifbm2`, baked over a `Grid`), or for comparison a point sample at its center or a
//! supersampled mean. Shared by `examples/tile` and `tests/suite/tile.rs`.

use inoise::{Fbm, Grid, Perlin};

/// What the texture is made of.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// Texels per side.
    pub size: usize,
    /// The field's period on both axes, in lattice cells: the texture spans one period.
    pub period: u16,
    pub octaves: u32,
    /// `None`: Perlin's reference permutation; else [`Perlin::seeded`].
    pub seed: Option<u64>,
    pub gain: f64,
}

impl Spec {
    /// The fBm (lacunarity 2, so it tiles with the field).
    pub fn fbm(&self) -> Result<Fbm, String> {
        let base = self.seed.map_or_else(Perlin::improved, Perlin::seeded);
        let field = base.with_period([self.period, self.period, 256, 256]).map_err(|e| e.to_string())?;
        let fbm = Fbm::new(field, self.octaves, 2.0, self.gain).map_err(|e| e.to_string())?;
        debug_assert!(fbm.tiles());
        Ok(fbm)
    }

    /// The texture's grid: `size × size` texels from the origin, `P/N` cells apart, so the
    /// texels tile one period (to within the rounding of `P/N`).
    pub fn grid(&self) -> Result<Grid<f64, 2>, String> {
        let step = f64::from(self.period) / self.size as f64;
        Grid::new([0.0; 2], [step; 2], [self.size; 2]).map_err(|e| e.to_string())
    }

    /// Texel `i`'s extent along an axis, `[i·s, (i + 1)·s]` with `s = P/N`, as the grid's
    /// cells are; `i` may run past the last texel (the next period).
    pub fn texel(&self, i: usize) -> (f64, f64) {
        let s = f64::from(self.period) / self.size as f64;
        (i as f64 * s, (i + 1) as f64 * s)
    }

    /// Texel `(x, y)` (row `y`, column `x`) by `f(lo, hi)` of its square.
    fn texels(&self, f: impl Fn([f64; 2], [f64; 2]) -> f64) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.size * self.size);
        for y in 0..self.size {
            let (y0, y1) = self.texel(y);
            for x in 0..self.size {
                let (x0, x1) = self.texel(x);
                out.push(f([x0, y0], [x1, y1]));
            }
        }
        out
    }

    /// Each texel the exact mean of the fBm over its square, baked over the texture's grid
    /// (`inoise::simd::grid::ifbm2`).
    pub fn box_filtered(&self, fbm: &Fbm) -> Result<Vec<f64>, String> {
        let grid = self.grid()?;
        let mut out = vec![0.0; grid.len()];
        inoise::simd::grid::ifbm2(fbm, &grid, &mut out).map_err(|e| e.to_string())?;
        Ok(out)
    }

    /// [`Spec::box_filtered`] texel by texel through `Fbm::ifbm2`: the same values, to rounding.
    pub fn box_filtered_per_texel(&self, fbm: &Fbm) -> Vec<f64> {
        self.texels(|lo, hi| fbm.ifbm2(lo, hi))
    }

    /// Each texel the fBm at its center.
    pub fn point_sampled(&self, fbm: &Fbm) -> Vec<f64> {
        self.texels(|lo, hi| fbm.fbm2([0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])]))
    }

    /// Each texel the mean of `k × k` point samples at the centers of a regular grid over it:
    /// the ground truth the other two are measured against.
    pub fn supersampled(&self, fbm: &Fbm, k: usize) -> Vec<f64> {
        self.texels(|lo, hi| {
            let mut sum = 0.0;
            for j in 0..k {
                let v = lo[1] + (hi[1] - lo[1]) * (j as f64 + 0.5) / k as f64;
                for i in 0..k {
                    let u = lo[0] + (hi[0] - lo[0]) * (i as f64 + 0.5) / k as f64;
                    sum += fbm.fbm2([u, v]);
                }
            }
            sum / (k * k) as f64
        })
    }
}

/// A texture value as a 16-bit grey level: 0 at mid-grey, ±1 near the ends.
pub fn grey16(v: f64) -> u16 {
    ((0.5 + 0.45 * v).clamp(0.0, 1.0) * 65535.0).round() as u16
}

/// Root-mean-square difference.
pub fn rmse(a: &[f64], b: &[f64]) -> f64 {
    let sum: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    (sum / a.len().max(1) as f64).sqrt()
}

/// `values` (`size × size`) repeated 2 × 2.
pub fn tiled(values: &[f64], size: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(4 * size * size);
    for y in 0..2 * size {
        let row = &values[(y % size) * size..][..size];
        out.extend_from_slice(row);
        out.extend_from_slice(row);
    }
    out
}

#[allow(dead_code)] // used by the example, not by tests/suite/tile.rs
/// Writes 16-bit grey panels of `w × h` side by side with a 4-pixel white gutter.
pub fn write_png16(path: &std::path::Path, panels: &[&[f64]], w: usize, h: usize) -> Result<(), String> {
    let gutter = 4;
    let gw = panels.len() * w + (panels.len().saturating_sub(1)) * gutter;
    let mut bytes = vec![0xFFu8; gw * h * 2];
    for (k, panel) in panels.iter().enumerate() {
        for y in 0..h {
            for x in 0..w {
                let at = 2 * (y * gw + k * (w + gutter) + x);
                bytes[at..at + 2].copy_from_slice(&grey16(panel[y * w + x]).to_be_bytes());
            }
        }
    }
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), gw as u32, h as u32);
    enc.set_color(png::ColorType::Grayscale);
    enc.set_depth(png::BitDepth::Sixteen);
    enc.set_compression(png::Compression::High);
    let mut writer = enc.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&bytes).map_err(|e| e.to_string())
}
