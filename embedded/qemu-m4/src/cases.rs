//! The calls, one per named case, each returning the bits of its results. The same list runs
//! on the Cortex-M4 and on the host; `run.sh` compares the two.

use core::hint::black_box;
use inoise_core::{Fbm, FbmFilter, Footprint, Grid, Perlin};

/// A case's results as bits: `f32` ones as 8 hex digits, `f64` ones as 16.
pub struct Bits {
    words: [u64; 8],
    len: usize,
    wide: bool,
}

impl Bits {
    fn of(values: impl IntoIterator<Item = u64>, wide: bool) -> Self {
        let mut bits = Bits { words: [0; 8], len: 0, wide };
        for (slot, v) in bits.words.iter_mut().zip(values) {
            *slot = v;
            bits.len += 1;
        }
        bits
    }

    /// The results, in order.
    pub fn words(&self) -> &[u64] {
        self.words.get(..self.len).unwrap_or(&[])
    }

    /// Whether they are `f64`s.
    pub fn wide(&self) -> bool {
        self.wide
    }
}

/// A NaN's sign and payload are not specified (x86 makes `0.0 * inf` negative, Arm positive),
/// so every NaN is written as the positive quiet one; all other values bit for bit.
fn wide(x: f64) -> u64 {
    if x.is_nan() {
        f64::NAN.to_bits()
    } else {
        x.to_bits()
    }
}

fn narrow(x: f32) -> u64 {
    u64::from(if x.is_nan() { f32::NAN.to_bits() } else { x.to_bits() })
}

fn d(v: &[f64]) -> Bits {
    Bits::of(v.iter().copied().map(wide), true)
}

fn s(v: &[f32]) -> Bits {
    Bits::of(v.iter().copied().map(narrow), false)
}

fn d1<const D: usize>((v, g): (f64, [f64; D])) -> Bits {
    Bits::of(core::iter::once(v).chain(g).map(wide), true)
}

fn s1<const D: usize>((v, g): (f32, [f32; D])) -> Bits {
    Bits::of(core::iter::once(v).chain(g).map(narrow), false)
}

/// Where the cases go: the bare-metal side also measures each call's stack and instructions.
pub trait Probe {
    /// Runs `call` once and reports its results under `name`.
    fn case(&mut self, name: &str, call: &mut dyn FnMut() -> Bits);
}

/// Function families, for the stack and instruction tables: a case named `family/input`.
pub fn run(p: &mut impl Probe) {
    let n = Perlin::improved();
    let seeded = Perlin::seeded(7);
    let periodic = Perlin::improved().with_period([5, 6, 7, 8]).unwrap_or(n);
    let classic = Perlin::classic();
    let huge = 1.0e12 + 0.25;
    let (nan, inf) = (f64::NAN, f64::INFINITY);

    // A baseline for the instruction counts: the probe's own cost.
    p.case("empty/none", &mut || d(&[]));

    // Points.
    p.case("noise1/f64", &mut || d(&[n.noise1(0.37), n.noise1(-1e9 - 0.5)]));
    p.case("noise2/f64", &mut || d(&[n.noise2([0.37, 1.25]), periodic.noise2([-9.1, 13.6])]));
    p.case("noise3/f64", &mut || d(&[n.noise3([0.3, 1.7, -2.2])]));
    p.case("noise3/f32", &mut || s(&[n.noise3(black_box([0.3f32, 1.7, -2.2]))]));
    p.case("noise3/huge", &mut || d(&[n.noise3([huge, -3.0e9 - 0.75, 7.0e15])]));
    p.case("noise3/huge-f32", &mut || s(&[n.noise3([1.0e7f32 + 0.5, -3.0e9, 7.0e15])]));
    p.case("noise3/non-finite", &mut || d(&[n.noise3([nan, 0.0, 0.0]), n.noise3([0.5, inf, 0.0])]));
    p.case("noise3/periodic", &mut || d(&[periodic.noise3([-9.1, 13.6, 27.2])]));
    p.case("noise3/seeded", &mut || d(&[seeded.noise3([0.3, 1.7, -2.2])]));
    p.case("noise3/classic", &mut || d(&[classic.noise3([0.3, 1.7, -2.2])]));
    p.case("noise4/f64", &mut || d(&[n.noise4([0.3, 1.7, -2.2, 4.9])]));
    // The f32 evaluation: the same points in f32 arithmetic (no soft-double routine). Inputs
    // through `black_box`, so that no f32 arithmetic is folded at compile time.
    let single = black_box(n.single());
    p.case("noise2/f32", &mut || s(&[n.noise2(black_box([0.37f32, 1.25]))]));
    p.case("single_noise2/f32", &mut || s(&[single.noise2(black_box([0.37f32, 1.25]))]));
    p.case("single_noise3/f32", &mut || s(&[single.noise3(black_box([0.3f32, 1.7, -2.2]))]));
    p.case("single_noise3/huge-f32", &mut || {
        s(&[single.noise3(black_box([1.0e7f32 + 0.5, -3.0e9, 7.0e15]))])
    });
    p.case("single_noise3/periodic", &mut || {
        s(&[black_box(periodic).single().noise3(black_box([-9.1f32, 13.6, 27.2]))])
    });
    p.case("single_noise3_deriv/f32", &mut || s1(single.noise3_deriv(black_box([0.3f32, 1.7, -2.2]))));
    // Its box means: within a cell and across one line per axis (the small-box kernel), a few
    // and many cells and a periodic field's box (the general sums), all in f32.
    p.case("single_inoise2/small", &mut || {
        s(&[single.inoise2(black_box([0.1f32, 0.2]), black_box([0.6, 0.9]))])
    });
    p.case("single_inoise2/across", &mut || {
        s(&[single.inoise2(black_box([0.7f32, -0.2]), black_box([1.4, 0.3]))])
    });
    p.case("single_inoise2/few", &mut || {
        s(&[single.inoise2(black_box([-3.3f32, 5.1]), black_box([1.7, 12.2]))])
    });
    p.case("single_inoise2/large", &mut || {
        s(&[single.inoise2(black_box([-3.3f32, 5.1]), black_box([120.7, 300.2]))])
    });
    p.case("single_inoise2/periodic", &mut || {
        s(&[black_box(periodic).single().inoise2(black_box([-9.1f32, 13.6]), black_box([-8.7, 14.1]))])
    });
    p.case("single_inoise2_deriv/large", &mut || {
        s1(single.inoise2_deriv(black_box([-3.3f32, 5.1]), black_box([120.7, 300.2])))
    });
    p.case("single_inoise1/large", &mut || s(&[single.inoise1(black_box(-3.3f32), black_box(700.2))]));
    p.case("single_inoise3/small", &mut || {
        s(&[single.inoise3(black_box([0.1f32, 0.2, -0.7]), black_box([0.6, 0.9, -0.2]))])
    });
    p.case("single_inoise3/large", &mut || {
        s(&[single.inoise3(black_box([-3.3f32, 5.1, 0.4]), black_box([40.7, 30.2, 33.9]))])
    });
    p.case("single_inoise3/periodic", &mut || {
        s(&[black_box(periodic).single().inoise3(black_box([-9.1f32, 13.6, 2.2]), black_box([3.7, 14.1, 9.9]))])
    });
    p.case("single_inoise3_deriv/large", &mut || {
        s1(single.inoise3_deriv(black_box([-3.3f32, 5.1, 0.4]), black_box([40.7, 30.2, 33.9])))
    });

    // Point derivatives.
    p.case("noise3_deriv/f64", &mut || d1(n.noise3_deriv([0.3, 1.7, -2.2])));
    p.case("noise3_deriv/f32", &mut || s1(n.noise3_deriv([0.3f32, 1.7, -2.2])));
    p.case("noise3_deriv/huge", &mut || d1(n.noise3_deriv([huge, -3.0e9 - 0.75, 7.0e15])));

    // Box means: inside a cell, over a few cells (the direct sum), over many (the windowed
    // sums), at huge and non-finite coordinates, on a periodic and a seeded field.
    p.case("inoise1/f64", &mut || d(&[n.inoise1(0.1, 0.6), n.inoise1(-3.3, 700.2)]));
    p.case("inoise2/small", &mut || d(&[n.inoise2([0.1, 0.2], [0.6, 0.9])]));
    p.case("inoise2/small-f32", &mut || s(&[n.inoise2([0.1f32, 0.2], [0.6, 0.9])]));
    p.case("inoise2/cells", &mut || d(&[n.inoise2([-1.3, 2.2], [3.7, 9.1])]));
    p.case("inoise2/large", &mut || d(&[n.inoise2([-3.3, 5.1], [120.7, 300.2])]));
    p.case("inoise2/large-f32", &mut || s(&[n.inoise2([-3.3f32, 5.1], [120.7, 300.2])]));
    p.case("inoise2/huge", &mut || d(&[n.inoise2([huge, -huge], [huge + 0.5, -huge + 0.75])]));
    p.case("inoise2/non-finite", &mut || {
        d(&[n.inoise2([nan, 0.0], [1.0, 1.0]), n.inoise2([0.0, 0.0], [inf, 1.0])])
    });
    p.case("inoise2/periodic", &mut || d(&[periodic.inoise2([-3.3, 5.1], [120.7, 300.2])]));
    p.case("inoise2/seeded", &mut || d(&[seeded.inoise2([-3.3, 5.1], [120.7, 300.2])]));
    p.case("inoise3/small", &mut || d(&[n.inoise3([0.1, 0.2, 0.3], [0.6, 0.9, 0.45])]));
    p.case("inoise3/small-f32", &mut || s(&[n.inoise3([0.1f32, 0.2, 0.3], [0.6, 0.9, 0.45])]));
    p.case("inoise3/cells", &mut || d(&[n.inoise3([-1.3, 2.2, 0.4], [1.7, 4.1, 2.6])]));
    p.case("inoise3/large", &mut || d(&[n.inoise3([-3.3, 5.1, -7.0], [40.7, 30.2, 25.5])]));
    p.case("inoise3/large-f32", &mut || s(&[n.inoise3([-3.3f32, 5.1, -7.0], [40.7, 30.2, 25.5])]));
    p.case("inoise3/huge", &mut || d(&[n.inoise3([huge, -huge, 3.5], [huge + 0.5, -huge + 0.75, 9.5])]));
    p.case("inoise3/non-finite", &mut || d(&[n.inoise3([0.0, nan, 0.0], [1.0, 1.0, 1.0])]));
    p.case("inoise3/periodic", &mut || d(&[periodic.inoise3([-3.3, 5.1, -7.0], [40.7, 30.2, 25.5])]));
    p.case("inoise3/seeded-large", &mut || d(&[seeded.inoise3([-3.3, 5.1, -7.0], [40.7, 30.2, 25.5])]));
    p.case("inoise4/periodic", &mut || {
        d(&[periodic.inoise4([-3.3, 5.1, -7.0, 2.0], [20.7, 15.2, 12.5, 9.0])])
    });
    p.case("inoise4/small", &mut || d(&[n.inoise4([0.1, 0.2, 0.3, 0.4], [0.6, 0.9, 0.45, 0.8])]));
    p.case("inoise4/cells", &mut || d(&[n.inoise4([0.1, 0.2, 0.3, 0.4], [2.6, 3.9, 2.45, 3.8])]));
    p.case("inoise4/large", &mut || d(&[n.inoise4([-3.3, 5.1, -7.0, 2.0], [20.7, 15.2, 12.5, 9.0])]));

    p.case("noise4_deriv/f64", &mut || d1(n.noise4_deriv([0.3, 1.7, -2.2, 4.9])));

    // Box-mean derivatives.
    p.case("inoise1_deriv/f64", &mut || {
        let (v, g) = n.inoise1_deriv(-3.3, 700.2);
        d(&[v, g])
    });
    p.case("inoise2_deriv/small", &mut || d1(n.inoise2_deriv([0.1, 0.2], [0.6, 0.9])));
    p.case("inoise2_deriv/large", &mut || d1(n.inoise2_deriv([-3.3, 5.1], [120.7, 300.2])));
    p.case("inoise2_deriv/f32", &mut || s1(n.inoise2_deriv([0.1f32, 0.2], [0.6, 0.9])));
    p.case("inoise3_deriv/small", &mut || d1(n.inoise3_deriv([0.1, 0.2, 0.3], [0.6, 0.9, 0.45])));
    p.case("inoise3_deriv/large", &mut || d1(n.inoise3_deriv([-3.3, 5.1, -7.0], [40.7, 30.2, 25.5])));
    p.case("inoise3_deriv/f32", &mut || s1(n.inoise3_deriv([0.1f32, 0.2, 0.3], [0.6, 0.9, 0.45])));

    p.case("inoise4_deriv/small", &mut || d1(n.inoise4_deriv([0.1, 0.2, 0.3, 0.4], [0.6, 0.9, 0.45, 0.8])));
    p.case("inoise4_deriv/large", &mut || {
        d1(n.inoise4_deriv([-3.3, 5.1, -7.0, 2.0], [20.7, 15.2, 12.5, 9.0]))
    });

    // fBm, 8 octaves.
    let Ok(f) = Fbm::new(n, 8, 2.0, 0.5) else { return };
    let Ok(fp) = Fbm::new(periodic, 8, 2.0, 0.5) else { return };
    p.case("fbm2/f64", &mut || d(&[f.fbm2([0.37, 1.25])]));
    p.case("ifbm2/small", &mut || d(&[f.ifbm2([0.1, 0.2], [0.16, 0.23])]));
    p.case("ifbm2/small-f32", &mut || s(&[f.ifbm2([0.1f32, 0.2], [0.16, 0.23])]));
    p.case("ifbm2/large", &mut || d(&[f.ifbm2([-3.3, 5.1], [120.7, 300.2])]));
    p.case("ifbm2/huge", &mut || d(&[f.ifbm2([huge, -huge], [huge + 0.5, -huge + 0.75])]));
    p.case("ifbm2/periodic", &mut || d(&[fp.ifbm2([-3.3, 5.1], [12.7, 30.2])]));
    p.case("ifbm2_deriv/small", &mut || d1(f.ifbm2_deriv([0.1, 0.2], [0.16, 0.23])));
    p.case("ifbm2_deriv/f32", &mut || s1(f.ifbm2_deriv([0.1f32, 0.2], [0.16, 0.23])));
    p.case("fbm3/f64", &mut || d(&[f.fbm3([0.37, 1.25, -0.5])]));
    p.case("fbm3/f32", &mut || s(&[f.fbm3(black_box([0.37f32, 1.25, -0.5]))]));
    let single_fbm = black_box(f.single());
    p.case("single_fbm3/f32", &mut || s(&[single_fbm.fbm3(black_box([0.37f32, 1.25, -0.5]))]));
    p.case("ifbm3/large", &mut || d(&[f.ifbm3([-3.3, 5.1, -7.0], [40.7, 30.2, 25.5])]));
    p.case("ifbm3_deriv/small", &mut || d1(f.ifbm3_deriv([0.1, 0.2, 0.3], [0.16, 0.23, 0.35])));
    p.case("ifbm3/small", &mut || d(&[f.ifbm3([0.1, 0.2, 0.3], [0.16, 0.23, 0.35])]));

    // Footprints, their filtered functions, and texel grids.
    let pixel = Footprint::from_derivatives([0.3, 1.7], [0.02, 0.004], [-0.003, 0.05]);
    let far = Footprint::from_derivatives([0.3, 1.7], [3.0, 0.4], [-0.3, 9.0]);
    p.case("inoise2_footprint/pixel", &mut || d(&[n.inoise2_footprint(&pixel)]));
    p.case("ifbm2_footprint/pixel", &mut || d(&[f.ifbm2_footprint(&pixel), f.ifbm2_footprint(&far)]));
    let pixel3 = Footprint::from_derivatives([0.3, 1.7, 0.2], [0.02, 0.004, 0.01], [-0.003, 0.05, 0.0]);
    p.case("inoise3_footprint/pixel", &mut || d(&[n.inoise3_footprint(&pixel3)]));
    p.case("ifbm3_footprint/pixel", &mut || d(&[f.ifbm3_footprint(&pixel3)]));
    let filter = FbmFilter::new(f);
    p.case("turbulence/pixel", &mut || d(&[filter.turbulence(&pixel), filter.turbulence(&far)]));
    p.case("turbulence_stats/pixel", &mut || {
        let v = filter.turbulence_stats(&pixel);
        d(&[v.mean, v.variance])
    });
    p.case("lambert/pixel", &mut || d(&[filter.lambert(&pixel, 0.3, [0.3, 0.4, 0.866])]));
    // Grids of several tiles (8 × 8 texels where there is no OS, 32 × 32 elsewhere).
    let Ok(grid) = Grid::new([0.3f32, -1.2], [0.125, 0.25], [20, 12]) else { return };
    let picks = [0, 9, 37, 100, 150, 199, 230, 239];
    p.case("inoise2_grid/20x12-f32", &mut || {
        let mut out = [0.0f32; 240];
        match n.inoise2_grid(&grid, &mut out) {
            Ok(()) => s(&picks.map(|i| out.get(i).copied().unwrap_or(f32::NAN))),
            Err(_) => s(&[]),
        }
    });
    p.case("ifbm2_grid/20x12-f32", &mut || {
        let mut out = [0.0f32; 240];
        match f.ifbm2_grid(&grid, &mut out) {
            Ok(()) => s(&picks.map(|i| out.get(i).copied().unwrap_or(f32::NAN))),
            Err(_) => s(&[]),
        }
    });
    // Texels of a cell or more: the summed path (the corners' integrals).
    let Ok(coarse) = Grid::new([-7.3f64, 2.9], [1.5, 2.25], [20, 12]) else { return };
    p.case("inoise2_grid/coarse", &mut || {
        let mut out = [0.0f64; 240];
        match n.inoise2_grid(&coarse, &mut out) {
            Ok(()) => d(&picks.map(|i| out.get(i).copied().unwrap_or(f64::NAN))),
            Err(_) => d(&[]),
        }
    });
    p.case("ifbm2_grid/coarse", &mut || {
        let mut out = [0.0f64; 240];
        match f.ifbm2_grid(&coarse, &mut out) {
            Ok(()) => d(&picks.map(|i| out.get(i).copied().unwrap_or(f64::NAN))),
            Err(_) => d(&[]),
        }
    });
    let Ok(grid3) = Grid::new([0.3f64, -1.2, 0.7], [0.125, 0.25, 0.5], [10, 9, 3]) else { return };
    p.case("inoise3_grid/10x9x3", &mut || {
        let mut out = [0.0f64; 270];
        match seeded.inoise3_grid(&grid3, &mut out) {
            Ok(()) => d(&picks.map(|i| out.get(i).copied().unwrap_or(f64::NAN))),
            Err(_) => d(&[]),
        }
    });
}
