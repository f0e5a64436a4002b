//! The scalar core's texel grids (`Perlin::inoise2_grid`, `inoise3_grid`, `Fbm::ifbm2_grid`,
//! `ifbm3_grid`): separable sums, against the texel-by-texel means of the same cells
//! (`inoise_props::texel_mean_agrees`: two orders of one sum), for steps on both sides of the
//! switch from the separable form, on plain, periodic and seeded fields of both fades, in
//! `f64` and `f32`, across tiles, past the merged entries, and the one error.

use inoise::{Fbm, Grid, GridError, Perlin};
use inoise_props::texel_mean_agrees;

/// Steps in cells: fractions, near the separable limit of 2 cells (both sides), several cells,
/// whole periods plus a bit, negative, tiny.
const STEPS: [f64; 9] = [0.125, 0.37, -0.9, 1.99, 2.01, -3.5, 11.0, 256.25, 1e-4];

fn fields(rng: &mut fastrand::Rng) -> Vec<Perlin> {
    vec![
        Perlin::improved(),
        Perlin::classic(),
        Perlin::seeded(rng.u64(..)),
        Perlin::improved().with_period([5, 12, 3, 256]).unwrap(),
        Perlin::seeded(rng.u64(..)).with_period([256, 7, 64, 256]).unwrap(),
    ]
}

/// Every texel of `grid` against `pointwise` of its cell, replayable on failure.
fn check<T: inoise::Float + std::fmt::Debug, const D: usize>(
    what: &str,
    grid: &Grid<T, D>,
    out: &[T],
    pointwise: impl Fn([T; D], [T; D]) -> T,
) {
    for (k, ((lo, hi), &got)) in grid.cells().zip(out).enumerate() {
        let want = pointwise(lo, hi);
        assert!(
            texel_mean_agrees(got, want),
            "{what} texel {k} of {grid:?}: {:e} vs pointwise {:e}\n lo = {lo:?} = {:x?}\n hi = {hi:?} = {:x?}",
            got.to_f64(),
            want.to_f64(),
            lo.map(|v| v.to_f64().to_bits()),
            hi.map(|v| v.to_f64().to_bits()),
        );
    }
}

#[test]
fn texel_grids_agree_with_the_pointwise_means() {
    let mut rng = fastrand::Rng::with_seed(77);
    for n in fields(&mut rng) {
        let f = Fbm::new(n, 4, 2.0, 0.5).unwrap();
        for (k, &sx) in STEPS.iter().enumerate() {
            let sy = STEPS[(k + 3) % STEPS.len()];
            let sz = STEPS[(k + 5) % STEPS.len()];
            let origin = [rng.f64() * 600.0 - 300.0, rng.f64() * 600.0 - 300.0, rng.f64() * 20.0];
            // Rows past one tile (32 × 32) on x and y.
            let g2 = Grid::new([origin[0], origin[1]], [sx, sy], [35, 34]).unwrap();
            let mut out = vec![0.0; g2.len()];
            n.inoise2_grid(&g2, &mut out).unwrap();
            check("inoise2_grid", &g2, &out, |lo, hi| n.inoise2(lo, hi));
            f.ifbm2_grid(&g2, &mut out).unwrap();
            check("ifbm2_grid", &g2, &out, |lo, hi| f.ifbm2(lo, hi));
            let g3 = Grid::new(origin, [sx, sy, sz], [17, 3, 4]).unwrap();
            let mut out = vec![0.0; g3.len()];
            n.inoise3_grid(&g3, &mut out).unwrap();
            check("inoise3_grid", &g3, &out, |lo, hi| n.inoise3(lo, hi));
            f.ifbm3_grid(&g3, &mut out).unwrap();
            check("ifbm3_grid", &g3, &out, |lo, hi| f.ifbm3(lo, hi));
            #[allow(clippy::cast_possible_truncation)]
            let narrow = |v: f64| v as f32;
            let g2f =
                Grid::new([narrow(origin[0]), narrow(origin[1])], [narrow(sx), narrow(sy)], [21, 5]).unwrap();
            let mut out = vec![0.0f32; g2f.len()];
            n.inoise2_grid(&g2f, &mut out).unwrap();
            check("inoise2_grid f32", &g2f, &out, |lo, hi| n.inoise2(lo, hi));
            f.ifbm2_grid(&g2f, &mut out).unwrap();
            check("ifbm2_grid f32", &g2f, &out, |lo, hi| f.ifbm2(lo, hi));
        }
    }
}

#[test]
fn texel_grids_across_tiles_and_past_the_merged_entries() {
    let n = Perlin::improved();
    let f = Fbm::new(n, 3, 2.0, 0.5).unwrap();
    // 3D texels within 2 cells (the separable sums on every axis), 7 · 5 = 35 rows: past one
    // tile of 32, so rows of a tile span several `z`.
    let g3 = Grid::new([0.3, -7.7, 2.2], [0.125, 0.37, -0.9], [35, 7, 5]).unwrap();
    let mut out = vec![0.0; g3.len()];
    n.inoise3_grid(&g3, &mut out).unwrap();
    check("inoise3_grid", &g3, &out, |lo, hi| n.inoise3(lo, hi));
    f.ifbm3_grid(&g3, &mut out).unwrap();
    check("ifbm3_grid", &g3, &out, |lo, hi| f.ifbm3(lo, hi));
    // A step of 2 cells in f32 at 2^26, where f32 steps by 8: the step takes the separable
    // form, but the texels are 0 or 8 cells wide, more entries than are kept merged.
    let g2 = Grid::new([67_108_864.0f32, 0.5], [2.0, 2.0], [21, 18]).unwrap();
    let mut out = vec![0.0f32; g2.len()];
    n.inoise2_grid(&g2, &mut out).unwrap();
    check("inoise2_grid", &g2, &out, |lo, hi| n.inoise2(lo, hi));
    let g2 = Grid::new([0.5f32, 67_108_864.0], [2.0, 2.0], [21, 18]).unwrap();
    n.inoise2_grid(&g2, &mut out).unwrap();
    check("inoise2_grid", &g2, &out, |lo, hi| n.inoise2(lo, hi));
    assert!(g2.cells().any(|(lo, hi)| (hi[1] - lo[1]).abs() == 8.0), "texels 8 cells high");
}

#[test]
fn texels_of_a_cell_or_more_as_corner_differences() {
    // 2D texels of at least a cell on both axes are differences of corner values, from the
    // reference tables (the improved and the classic permutation) or from sums computed per
    // tile (a seeded one): near the origin, far from it, negative steps, whole periods, tiles
    // past the first on both axes; and an 8-octave fBm at 1/8 cell, whose octaves from the
    // fourth on take that form and the first three the row sums.
    let mut rng = fastrand::Rng::with_seed(3);
    for n in [Perlin::improved(), Perlin::classic(), Perlin::seeded(rng.u64(..))] {
        for (origin, step) in [
            ([0.3, -7.7], [1.0, 1.0]),
            ([rng.f64() * 600.0 - 300.0, rng.f64() * 600.0 - 300.0], [-1.37, 4.5]),
            ([1e6 + 0.5, -3e7 - 0.25], [16.0, -2.75]),
            ([1e13 + 0.375, 2.5], [1.5, 300.25]),
            ([-2.5, 0.75], [256.25, 1.0]),
        ] {
            let g = Grid::new(origin, step, [35, 34]).unwrap();
            let mut out = vec![0.0; g.len()];
            n.inoise2_grid(&g, &mut out).unwrap();
            check("inoise2_grid", &g, &out, |lo, hi| n.inoise2(lo, hi));
        }
        let f = Fbm::new(n, 8, 2.0, 0.5).unwrap();
        let g = Grid::new([rng.f64() * 100.0, rng.f64() * 100.0], [0.125, -0.125], [35, 33]).unwrap();
        let mut out = vec![0.0; g.len()];
        f.ifbm2_grid(&g, &mut out).unwrap();
        check("ifbm2_grid", &g, &out, |lo, hi| f.ifbm2(lo, hi));
        // In f32 at 2^24 + 4, where f32 steps by 2, a step of 1 leaves texels of 0 or 2 cells:
        // the tiles with one narrower than half a cell take the row sums instead.
        let g = Grid::new([16_777_220.0f32, 0.5], [1.0, 1.0], [35, 34]).unwrap();
        assert!(g.cells().any(|(lo, hi)| hi[0] == lo[0]), "texels of zero width");
        let mut out = vec![0.0f32; g.len()];
        n.inoise2_grid(&g, &mut out).unwrap();
        check("inoise2_grid f32", &g, &out, |lo, hi| n.inoise2(lo, hi));
    }
}

#[test]
fn texel_grids_at_the_edge_coordinates() {
    // Huge, NaN, ±∞ and tiny origins: NaN exactly where the pointwise mean is NaN.
    let n = Perlin::improved();
    let f = Fbm::new(n, 3, 2.0, 0.5).unwrap();
    let edges: Vec<f64> = inoise_core::testing::edge_coordinates().collect();
    for (k, &x) in edges.iter().enumerate() {
        let y = edges[(k + 7) % edges.len()];
        let g = Grid::new([x, y], [0.25, -0.5], [3, 2]).unwrap();
        let mut out = vec![0.0; g.len()];
        n.inoise2_grid(&g, &mut out).unwrap();
        check("inoise2_grid", &g, &out, |lo, hi| n.inoise2(lo, hi));
        f.ifbm2_grid(&g, &mut out).unwrap();
        check("ifbm2_grid", &g, &out, |lo, hi| f.ifbm2(lo, hi));
        let g = Grid::new([y, 0.5, x], [3.0, 0.125, 0.25], [2, 2, 2]).unwrap();
        let mut out = vec![0.0; g.len()];
        n.inoise3_grid(&g, &mut out).unwrap();
        check("inoise3_grid", &g, &out, |lo, hi| n.inoise3(lo, hi));
    }
}

#[test]
fn a_texel_grid_needs_one_output_per_texel() {
    let n = Perlin::improved();
    let g = Grid::new([0.0f32; 2], [0.5; 2], [4, 3]).unwrap();
    let mut short = vec![0.0f32; 11];
    assert_eq!(n.inoise2_grid(&g, &mut short), Err(GridError::OutputLength { expected: 12, found: 11 }));
    // Nothing is written on an error.
    assert!(short.iter().all(|&v| v == 0.0));
    let f = Fbm::new(n, 2, 2.0, 0.5).unwrap();
    let g3 = Grid::new([0.0f64; 3], [0.5; 3], [2, 2, 2]).unwrap();
    let mut long = vec![0.0; 9];
    let err = f.ifbm3_grid(&g3, &mut long).unwrap_err();
    assert_eq!(err, GridError::OutputLength { expected: 8, found: 9 });
    assert_eq!(err.to_string(), "the grid has 8 elements but the output has 9");
}
