//! SIMD batches and lanes against the scalar core, **bit for bit**, on every backend this CPU
//! supports (each through `Batch::with_backend`) and, for the free functions and the lanes,
//! on the process's active backend, which CI sets to each backend in turn with `INOISE_SIMD`.
//! The checks are `inoise_props::{lanes_agree, batches_agree, fbm_batches_agree}`, shared
//! with the `simd_vs_scalar` fuzz target: all eight functions, `f64` and `f32`, hand-picked
//! hard inputs first (lattice points, ±0, tiny negatives whose fraction rounds to 1, both
//! sides of 2^51 and 2^52, far, whole-range, degenerate, reversed, subnormal widths, boxes
//! crossing one and two lattice lines, NaN and ±∞ among finite elements), random ones after,
//! slices of every length around the block sizes (16, 32, 64).

use inoise::simd::wide::{f32x4, f32x8, f64x4, f64x8};
use inoise::simd::{Backend, Batch, batch};
use inoise::{Fbm, LengthError, Perlin};
use inoise_props::{batches_agree, fbm_batches_agree, lanes_agree, slope_batches_agree, supported_backends};
use proptest::prelude::*;

/// The shared hard boxes (`inoise_core::testing::hard_boxes`), as corner lists.
fn hard() -> (Vec<[f64; 4]>, Vec<[f64; 4]>) {
    inoise_core::testing::hard_boxes().into_iter().unzip()
}

/// `cases` repeated, each round shifted by one element, to `len` elements: every hard case
/// lands in every lane and chunk position of a block.
fn spread(cases: &[[f64; 4]], len: usize) -> Vec<[f64; 4]> {
    (0..len).map(|i| cases[(i + i / cases.len()) % cases.len()]).collect()
}

fn fields() -> [Perlin; 3] {
    [Perlin::improved(), Perlin::classic(), Perlin::seeded(3)]
}

fn ok(result: Result<(), String>) {
    if let Err(failure) = result {
        panic!("{failure}");
    }
}

/// Boxes from the shared edge cases (`inoise_core::testing::edge_coordinates`): each corner
/// an edge value on every axis, as points, as boxes between two edge values, and as quarter
/// cells from one.
fn edge_boxes() -> (Vec<[f64; 4]>, Vec<[f64; 4]>) {
    let edges: Vec<f64> = inoise_core::testing::edge_coordinates().collect();
    let at = |i: usize| -> [f64; 4] { core::array::from_fn(|e| edges[(i + 17 * e) % edges.len()]) };
    let mut lo = Vec::new();
    let mut hi = Vec::new();
    for i in 0..edges.len() {
        let p = at(i);
        lo.extend([p, p, p]);
        hi.extend([p, at(i + 1), p.map(|x| x + 0.25)]);
    }
    (lo, hi)
}

#[test]
fn edge_cases_give_the_scalar_bits_on_every_backend() {
    let (lo, hi) = edge_boxes();
    for n in fields() {
        for b in supported_backends() {
            ok(batches_agree(&n, b, &lo, &hi));
            ok(slope_batches_agree(&n, &Fbm::new(n, 3, 2.0, 0.5).unwrap(), b, &lo, &hi));
        }
    }
}

#[test]
fn hard_inputs_give_the_scalar_bits_on_every_backend() {
    let (lo, hi) = hard();
    let (lo, hi) = (spread(&lo, 200), spread(&hi, 200));
    for n in fields() {
        for b in supported_backends() {
            ok(batches_agree(&n, b, &lo, &hi));
        }
    }
}

#[test]
fn random_slices_of_every_length_give_the_scalar_bits_on_every_backend() {
    let mut rng = fastrand::Rng::with_seed(8);
    for len in [0usize, 1, 2, 3, 7, 8, 9, 15, 16, 17, 31, 32, 33, 63, 64, 65, 127, 129, 1001] {
        let lo: Vec<[f64; 4]> = (0..len).map(|_| core::array::from_fn(|_| rng.f64() * 60.0 - 30.0)).collect();
        // Mostly pixel footprints within one or across one line, some across two.
        let hi: Vec<[f64; 4]> =
            lo.iter().map(|p| p.map(|x| x + rng.f64() * [0.6, 1.2, 2.5][rng.usize(..3)])).collect();
        for n in fields() {
            for b in supported_backends() {
                ok(batches_agree(&n, b, &lo, &hi));
            }
        }
    }
}

#[test]
fn fbm_batches_give_the_scalar_fbm_bits_on_every_backend() {
    let mut rng = fastrand::Rng::with_seed(21);
    let (hard_lo, hard_hi) = hard();
    for len in [0usize, 1, 63, 64, 65, 301] {
        let mut lo: Vec<[f64; 4]> =
            (0..len).map(|_| core::array::from_fn(|_| rng.f64() * 40.0 - 20.0)).collect();
        let mut hi: Vec<[f64; 4]> = lo.iter().map(|p| p.map(|x| x + rng.f64() * 0.3)).collect();
        for (k, (a, b)) in hard_lo.iter().zip(&hard_hi).enumerate().take(len) {
            // Spread the hard cases over the slice, so they land in different blocks.
            let at = (k * 211) % len;
            (lo[at], hi[at]) = (*a, *b);
        }
        for (octaves, lacunarity, gain, field) in
            [(8, 2.0, 0.5, Perlin::improved()), (5, 2.7, -0.6, Perlin::seeded(9))]
        {
            let f = Fbm::new(field, octaves, lacunarity, gain).expect("valid fBm");
            for b in supported_backends() {
                ok(fbm_batches_agree(&f, b, &lo, &hi));
            }
        }
    }
}

#[test]
fn derivative_batches_give_the_scalar_bits_on_every_backend() {
    let (hard_lo, hard_hi) = hard();
    let mut rng = fastrand::Rng::with_seed(44);
    // Three octaves check the octave mapping and summation order; more only widen the boxes
    // into the scalar core's large-box path, which every backend shares.
    let f = Fbm::new(Perlin::seeded(12), 3, 2.0, 0.5).expect("valid fBm");
    for len in [1usize, 17, 33, 65, 200] {
        let mut lo: Vec<[f64; 4]> =
            (0..len).map(|_| core::array::from_fn(|_| rng.f64() * 60.0 - 30.0)).collect();
        let mut hi: Vec<[f64; 4]> =
            lo.iter().map(|p| p.map(|x| x + rng.f64() * [0.6, 1.2, 2.5][rng.usize(..3)])).collect();
        for (k, (a, b)) in hard_lo.iter().zip(&hard_hi).enumerate().take(len) {
            let at = (k * 37) % len;
            (lo[at], hi[at]) = (*a, *b);
        }
        for n in fields() {
            for b in supported_backends() {
                ok(slope_batches_agree(&n, &f, b, &lo, &hi));
            }
        }
    }
}

#[test]
fn lanes_of_every_width_give_the_scalar_bits() {
    let (lo, hi) = hard();
    // A field periodic on some axes but not others: its points must not take the kernels,
    // which know only the plain field, on the axes where it is periodic.
    let periodic = [[256, 7, 256, 12], [7, 256, 256, 256]]
        .map(|p| Perlin::seeded(9).with_period(p).expect("valid periods"));
    for n in fields().into_iter().chain(periodic) {
        for start in 0..lo.len() {
            ok(lanes_agree::<f32x4>(&n, &lo, &hi, start));
            ok(lanes_agree::<f32x8>(&n, &lo, &hi, start));
            ok(lanes_agree::<f64x4>(&n, &lo, &hi, start));
            ok(lanes_agree::<f64x8>(&n, &lo, &hi, start));
        }
    }
}

#[test]
fn single_lanes_give_the_single_bits() {
    let (lo, hi) = hard();
    // Coordinates where f32 has just two values per cell (2^22..2^23) or one, and the tiny
    // negatives whose fraction rounds to 1 in f32; as points and as boxes.
    let extra =
        [[4_194_304.5, -6e6, 8_388_609.0, 0.0], [-1e-30, -2.9802322e-8, 1e-38, 0.0], [1e30, -1e38, 0.5, 0.0]];
    let extra_hi =
        [[4_194_305.0, -6e6 + 0.5, 8_388_610.0, 0.0], [-1e-30, 0.75, 0.5, 0.0], [1e30, -1e38, 1.5, 0.0]];
    let lo: Vec<[f64; 4]> = lo.into_iter().chain(extra).chain(extra).collect();
    let hi: Vec<[f64; 4]> = hi.into_iter().chain(extra).chain(extra_hi).collect();
    let periodic = Perlin::seeded(9).with_period([256, 7, 12, 256]).expect("valid periods");
    let mut rng = fastrand::Rng::with_seed(5);
    // Boxes within a cell, across one line, across two, and of zero width on some axes.
    let random: Vec<[f64; 4]> =
        (0..4000).map(|i| core::array::from_fn(|_| (rng.f64() - 0.5) * [2.0, 600.0, 1e6][i % 3])).collect();
    let random_hi: Vec<[f64; 4]> =
        random.iter().map(|p| p.map(|x| x + [0.0, 1e-5, 0.3, 0.9, 1.4, 2.2][rng.usize(0..6)])).collect();
    for n in fields().into_iter().chain([periodic, Perlin::improved().with_fade(inoise::Fade::Cubic)]) {
        for start in 0..lo.len() {
            ok(inoise_props::single_lanes_agree(&n, &lo, &hi, start));
        }
        for start in (0..random.len()).step_by(8) {
            ok(inoise_props::single_lanes_agree(&n, &random, &random_hi, start));
        }
    }
}

#[test]
fn single_batches_give_the_single_bits_on_every_backend() {
    let (lo, hi) = hard();
    let mut rng = fastrand::Rng::with_seed(6);
    let random: Vec<[f64; 4]> =
        (0..3000).map(|i| core::array::from_fn(|_| (rng.f64() - 0.5) * [2.0, 600.0, 1e6][i % 3])).collect();
    let random_hi: Vec<[f64; 4]> =
        random.iter().map(|p| p.map(|x| x + [0.0, 1e-5, 0.3, 0.9, 1.4, 2.2][rng.usize(0..6)])).collect();
    let periodic = Perlin::seeded(9).with_period([256, 7, 12, 256]).expect("valid periods");
    for n in fields().into_iter().chain([periodic, Perlin::improved().with_fade(inoise::Fade::Cubic)]) {
        for b in supported_backends() {
            ok(inoise_props::single_batches_agree(&n, b, &spread(&lo, 200), &spread(&hi, 200)));
            ok(inoise_props::single_batches_agree(&n, b, &random, &random_hi));
            // Every length up to two vectors and a half: the last vector's padding.
            for len in 0..21 {
                ok(inoise_props::single_batches_agree(&n, b, &random[..len], &random_hi[..len]));
            }
        }
    }
}

#[test]
fn single_fbm_batches_give_the_single_bits_on_every_backend() {
    let (lo, _) = hard();
    let mut rng = fastrand::Rng::with_seed(8);
    let random: Vec<[f64; 4]> = (0..2000)
        .map(|i| core::array::from_fn(|_| (rng.f64() - 0.5) * [2.0, 300.0, 1e4, 1e7][i % 4]))
        .collect();
    let tile = Perlin::improved().with_period([8, 8, 256, 256]).expect("valid periods");
    let fbms = [
        inoise::Fbm::new(Perlin::improved(), 8, 2.0, 0.5),
        inoise::Fbm::new(Perlin::seeded(4).with_fade(inoise::Fade::Cubic), 6, 1.9, 0.6),
        inoise::Fbm::new(tile, 5, 2.0, 0.5),
    ];
    for f in fbms {
        let f = f.expect("valid fBm");
        for b in supported_backends() {
            ok(inoise_props::single_fbm_batches_agree(&f, b, &spread(&lo, 130)));
            ok(inoise_props::single_fbm_batches_agree(&f, b, &random));
            for len in 0..21 {
                ok(inoise_props::single_fbm_batches_agree(&f, b, &random[..len]));
            }
        }
    }
}

#[test]
fn single_batches_check_lengths_before_writing() {
    let single = Perlin::improved().single();
    let batch = inoise::simd::Batch::new(&single);
    let mut out = [7.0f32; 3];
    assert!(batch.noise3(&[[0.5; 3]; 2], &mut out).is_err());
    assert!(batch.inoise2(&[[0.5; 2]; 3], &[[0.7; 2]; 2], &mut out).is_err());
    assert!(batch.inoise3(&[[0.5; 3]; 2], &[[0.7; 3]; 2], &mut out).is_err());
    assert_eq!(out, [7.0; 3], "nothing is written on a length error");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_boxes_give_the_scalar_bits(
        lo in proptest::collection::vec(proptest::array::uniform4(-1e4f64..1e4), 1..40),
        w in proptest::collection::vec(proptest::array::uniform4(-1.5f64..1.5), 40),
        seed in any::<u64>(),
    ) {
        let hi: Vec<[f64; 4]> = lo.iter().zip(&w).map(|(l, w)| core::array::from_fn(|e| l[e] + w[e])).collect();
        let n = Perlin::seeded(seed);
        for b in supported_backends() {
            prop_assert!(batches_agree(&n, b, &lo, &hi).is_ok(), "{:?}", batches_agree(&n, b, &lo, &hi));
        }
        prop_assert!(lanes_agree::<f64x4>(&n, &lo, &hi, 0).is_ok());
        prop_assert!(lanes_agree::<f32x8>(&n, &lo, &hi, 0).is_ok());
    }

    #[test]
    fn arbitrary_bits_give_the_scalar_bits(
        lo in proptest::collection::vec(proptest::array::uniform4(any::<u64>().prop_map(f64::from_bits)), 1..20),
        hi in proptest::collection::vec(proptest::array::uniform4(any::<u64>().prop_map(f64::from_bits)), 20),
    ) {
        let n = Perlin::improved();
        for b in supported_backends() {
            prop_assert!(batches_agree(&n, b, &lo, &hi).is_ok(), "{:?}", batches_agree(&n, b, &lo, &hi));
        }
        prop_assert!(lanes_agree::<f64x8>(&n, &lo, &hi, 0).is_ok());
    }
}

/// `INOISE_SIMD` names the active backend, and must name one this CPU supports: CI picks it
/// from `/proc/cpuinfo`, and a backend wrongly judged unsupported would leave every test of
/// this file comparing the scalar core with itself. Unset, the detected one runs.
#[test]
fn inoise_simd_chooses_the_active_backend() {
    let active = Backend::active();
    match std::env::var("INOISE_SIMD") {
        Ok(name) => {
            let b: Backend = name.parse().unwrap_or_else(|e| panic!("INOISE_SIMD={name}: {e}"));
            assert!(b.is_supported(), "INOISE_SIMD={name}, but this build judges it unsupported");
            assert_eq!(active, b, "INOISE_SIMD={name}");
        }
        Err(_) => assert_eq!(active, Backend::detected()),
    }
    eprintln!("active backend: {active} (detected {})", Backend::detected());
    // The free functions run on it: the same bits as a handle made for it.
    let n = Perlin::improved();
    let pts = [[0.3f64, 0.7, 1.9], [f64::NAN, 0.0, 0.0], [1e300, 2.0, 3.0]];
    let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
    batch::noise3(&n, &pts, &mut a).unwrap();
    Batch::with_backend(&n, active).expect("active is supported").noise3(&pts, &mut b).unwrap();
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
}

/// The CPU's feature flags as the kernel reports them (`/proc/cpuinfo`), where there is one.
#[cfg(target_arch = "x86_64")]
fn cpu_flags() -> Option<Vec<String>> {
    let info = std::fs::read_to_string("/proc/cpuinfo").ok()?;
    let line = info.lines().find(|l| l.starts_with("flags"))?;
    Some(line.split_whitespace().map(str::to_owned).collect())
}

/// Which backends this run covers, decided independently of `Backend::is_supported`: on
/// x86-64 from the flags `/proc/cpuinfo` lists (what CI chooses `INOISE_SIMD` from) or else
/// `is_x86_feature_detected!`, elsewhere from the compile-time target features. Prints what
/// runs and what is skipped (`.ci/run` shows it with `--nocapture`).
#[test]
fn the_supported_backends_are_the_ones_the_cpu_has() {
    let has = |flag: &str| -> bool {
        #[cfg(target_arch = "x86_64")]
        if let Some(flags) = cpu_flags() {
            return flags.iter().any(|f| f == flag);
        }
        #[cfg(target_arch = "x86_64")]
        {
            match flag {
                "avx2" => std::is_x86_feature_detected!("avx2"),
                "avx512f" => std::is_x86_feature_detected!("avx512f"),
                "avx512bw" => std::is_x86_feature_detected!("avx512bw"),
                "avx512vbmi" => std::is_x86_feature_detected!("avx512vbmi"),
                _ => false,
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = flag;
            false
        }
    };
    let (mut ran, mut skipped) = (Vec::new(), Vec::new());
    for b in Backend::ALL {
        let expected = match b {
            Backend::Scalar => true,
            Backend::Avx2 => cfg!(target_arch = "x86_64") && has("avx2"),
            Backend::Avx512Vbmi => {
                cfg!(target_arch = "x86_64") && has("avx512f") && has("avx512bw") && has("avx512vbmi")
            }
            Backend::Neon => cfg!(all(target_arch = "aarch64", target_feature = "neon")),
            Backend::Simd128 => cfg!(all(target_arch = "wasm32", target_feature = "simd128")),
        };
        assert_eq!(b.is_supported(), expected, "{b}: is_supported() disagrees with the CPU's flags");
        if expected { ran.push(b.name()) } else { skipped.push(b.name()) }
    }
    eprintln!(
        "backends tested: {}; skipped (not on this CPU or target): {}",
        ran.join(", "),
        skipped.join(", ")
    );
}

#[test]
fn backends_have_their_names_and_refuse_when_unsupported() {
    let names: Vec<String> = Backend::ALL.iter().map(ToString::to_string).collect();
    assert_eq!(names, ["scalar", "avx2", "avx512vbmi", "neon", "simd128"]);
    for b in Backend::ALL {
        assert_eq!(b.name().parse::<Backend>(), Ok(b));
        assert_eq!(b.name().to_uppercase().parse::<Backend>(), Ok(b));
        let n = Perlin::improved();
        match Batch::with_backend(&n, b) {
            Ok(batch) => assert!(b.is_supported() && batch.backend() == b),
            Err(e) => assert!(!b.is_supported() && e.0 == b && e.to_string().contains(b.name())),
        }
    }
    assert!("sse9".parse::<Backend>().is_err());
    assert!(Backend::Scalar.is_supported() && Backend::detected().is_supported());
    #[cfg(target_arch = "x86_64")]
    assert!(!Backend::Neon.is_supported() && !Backend::Simd128.is_supported());
    #[cfg(target_arch = "aarch64")]
    assert_eq!(Backend::detected(), Backend::Neon);
}

/// A sentinel no noise function returns: an output still holding it was not written.
const UNWRITTEN: f64 = 1234.5;

#[test]
fn mismatched_lengths_are_an_error_and_write_nothing() {
    let n = Perlin::improved();
    let mut out = [UNWRITTEN; 2];
    let err = batch::noise2(&n, &[[0.25, 0.5]; 3], &mut out).unwrap_err();
    assert_eq!(err, LengthError { argument: "out", expected: 3, found: 2 });
    assert_eq!(err.to_string(), "`out` has 2 elements, expected 3 (one per input element)");
    assert_eq!(out, [UNWRITTEN; 2]);
    // Boxes: `hi` is checked against `lo` before `out`.
    let err = batch::inoise3(&n, &[[0.25; 3]; 2], &[[0.5; 3]; 1], &mut out).unwrap_err();
    assert_eq!(err, LengthError { argument: "hi", expected: 2, found: 1 });
    let err = batch::inoise3(&n, &[[0.25; 3]; 3], &[[0.5; 3]; 3], &mut out).unwrap_err();
    assert_eq!(err, LengthError { argument: "out", expected: 3, found: 2 });
    // With gradients, each output slice on its own.
    let (mut v, mut g) = ([UNWRITTEN; 2], [[UNWRITTEN; 2]; 1]);
    let err = batch::noise2_deriv(&n, &[[0.25, 0.5]; 2], &mut v, &mut g).unwrap_err();
    assert_eq!(err, LengthError { argument: "grads", expected: 2, found: 1 });
    assert_eq!((v, g), ([UNWRITTEN; 2], [[UNWRITTEN; 2]; 1]));
    let f = inoise::Fbm::new(n, 4, 2.0, 0.5).unwrap();
    let err = batch::ifbm2_deriv(&f, &[[0.25; 2]; 1], &[[0.5; 2]; 1], &mut v, &mut g).unwrap_err();
    assert_eq!(err, LengthError { argument: "values", expected: 1, found: 2 });
    assert_eq!(v, [UNWRITTEN; 2]);
    // On a fixed backend too.
    let err = Batch::with_backend(&n, Backend::Scalar).unwrap().noise1(&[0.5f64; 4], &mut out).unwrap_err();
    assert_eq!(err, LengthError { argument: "out", expected: 4, found: 2 });
    assert_eq!(out, [UNWRITTEN; 2]);
}

#[test]
fn empty_grids_long_on_one_axis_return_at_once() {
    // No rows but half of usize of columns: nothing to evaluate, and nothing prepared for them.
    let n = Perlin::improved();
    let f = Fbm::new(n, 8, 2.0, 0.5).unwrap();
    let g2 = inoise::Grid::new([0.0f64; 2], [0.5; 2], [usize::MAX / 2, 0]).unwrap();
    let g3 = inoise::Grid::new([0.0f32; 3], [0.5; 3], [usize::MAX / 2, 3, 0]).unwrap();
    for b in supported_backends() {
        let (batch, fbatch) = (Batch::with_backend(&n, b).unwrap(), Batch::with_backend(&f, b).unwrap());
        assert_eq!(batch.noise2_grid(&g2, &mut []), Ok(()));
        assert_eq!(batch.noise2_deriv_grid(&g2, &mut [], &mut []), Ok(()));
        assert_eq!(batch.inoise2_grid(&g2, &mut []), Ok(()));
        assert_eq!(fbatch.fbm2_grid(&g2, &mut []), Ok(()));
        assert_eq!(fbatch.ifbm2_deriv_grid(&g2, &mut [], &mut []), Ok(()));
        assert_eq!(batch.noise3_grid(&g3, &mut []), Ok(()));
        assert_eq!(fbatch.fbm3_deriv_grid(&g3, &mut [], &mut []), Ok(()));
    }
    // The f32 evaluation's grids too, with a row axis of usize::MAX columns.
    let (single, single_fbm) = (n.single(), f.single());
    let s2 = inoise::Grid::new([0.0f32; 2], [0.5; 2], [usize::MAX, 0]).unwrap();
    let s3 = inoise::Grid::new([0.0f32; 3], [0.5; 3], [usize::MAX, 2, 0]).unwrap();
    for b in supported_backends() {
        let (batch, fbatch) =
            (Batch::with_backend(&single, b).unwrap(), Batch::with_backend(&single_fbm, b).unwrap());
        assert_eq!(batch.noise2_grid(&s2, &mut []), Ok(()));
        assert_eq!(batch.noise3_grid(&s3, &mut []), Ok(()));
        assert_eq!(fbatch.fbm2_grid(&s2, &mut []), Ok(()));
        assert_eq!(fbatch.fbm3_grid(&s3, &mut []), Ok(()));
    }
}

#[test]
fn grids_refuse_an_output_of_another_length_and_write_nothing() {
    let n = Perlin::improved();
    let grid = inoise::Grid::new([0.0f32; 3], [0.5; 3], [2, 2, 2]).unwrap();
    let mut out = [UNWRITTEN as f32; 7];
    let err = inoise::simd::grid::inoise3(&n, &grid, &mut out).unwrap_err();
    assert_eq!(err, inoise::GridError::OutputLength { expected: 8, found: 7 });
    assert_eq!(out, [UNWRITTEN as f32; 7]);
    // The core's grid method reports the same error.
    assert_eq!(n.inoise3_grid(&grid, &mut out), Err(err));
    let (mut v, mut g) = ([UNWRITTEN as f32; 8], [[UNWRITTEN as f32; 3]; 9]);
    let err = inoise::simd::grid::noise3_deriv(&n, &grid, &mut v, &mut g).unwrap_err();
    assert_eq!(err, inoise::GridError::OutputLength { expected: 8, found: 9 });
    assert_eq!(v, [UNWRITTEN as f32; 8]);
    // The f32 evaluation's grids, on every backend.
    let (single, f) = (n.single(), Fbm::new(n, 5, 2.0, 0.5).unwrap().single());
    let plane = inoise::Grid::new([0.0f32; 2], [0.5; 2], [3, 3]).unwrap();
    for b in supported_backends() {
        let (batch, fbatch) = (Batch::with_backend(&single, b).unwrap(), Batch::with_backend(&f, b).unwrap());
        let mut out = [UNWRITTEN as f32; 7];
        assert_eq!(
            batch.noise3_grid(&grid, &mut out),
            Err(inoise::GridError::OutputLength { expected: 8, found: 7 })
        );
        assert_eq!(
            fbatch.fbm3_grid(&grid, &mut out),
            Err(inoise::GridError::OutputLength { expected: 8, found: 7 })
        );
        assert_eq!(
            batch.noise2_grid(&plane, &mut out),
            Err(inoise::GridError::OutputLength { expected: 9, found: 7 })
        );
        assert_eq!(
            fbatch.fbm2_grid(&plane, &mut out),
            Err(inoise::GridError::OutputLength { expected: 9, found: 7 })
        );
        assert_eq!(out, [UNWRITTEN as f32; 7]);
    }
}

/// Every grid function against the pointwise functions on every backend, bit for bit (the
/// texel means: the scalar backend's bits, and the pointwise means to rounding)
/// (`inoise_props::grids_agree`, also run by the `simd_vs_scalar` fuzz target): steps of a
/// fraction of a cell, several cells and several periods, negative ones, rows shorter and
/// longer than a block (and than the 64-element stage), origins at the shared edge cases
/// (huge, NaN, ±∞, tiny negatives), plain and periodic fields.
#[test]
fn grids_give_the_pointwise_values_on_every_backend() {
    use inoise_props::{GridCase, grids_agree};
    let mut rng = fastrand::Rng::with_seed(31);
    // Long rows (past a block and the 64-element stage) with steps within a few cells; short
    // ones with steps of several cells and of whole periods (texels that large take the
    // large-box strategies, and cost accordingly).
    let fine = [0.125, -0.3, 0.625, -1e-3];
    let coarse = [1.7, -3.0, 256.25];
    let mut shapes: Vec<([f64; 3], [usize; 3])> = Vec::new();
    for (k, size) in [[67, 3, 2], [130, 1, 1], [16, 4, 3], [1, 1, 1]].into_iter().enumerate() {
        shapes.push((core::array::from_fn(|a| fine[(k + a) % fine.len()]), size));
    }
    for (k, size) in [[5, 3, 2], [9, 2, 1]].into_iter().enumerate() {
        shapes.push((core::array::from_fn(|a| coarse[(k + a) % coarse.len()]), size));
    }
    let edges: Vec<f64> = inoise_core::testing::edge_coordinates().collect();
    let mut cases = Vec::new();
    for (step, size) in shapes {
        let origin = core::array::from_fn(|_| rng.f64() * 60.0 - 30.0);
        cases.push(GridCase { origin, step, size });
    }
    for (k, &x) in edges.iter().enumerate() {
        let origin = [x, edges[(k + 5) % edges.len()], rng.f64() * 8.0];
        cases.push(GridCase { origin, step: [0.25, -0.125, 0.5], size: [3, 2, 2] });
    }
    // Steps `Grid::new` refuses, on the second axis: both grids must be refused.
    cases.push(GridCase { origin: [0.5; 3], step: [0.5, 0.0, 1.0], size: [4, 4, 4] });
    cases.push(GridCase { origin: [0.5; 3], step: [0.5, f64::NAN, 1.0], size: [4, 4, 4] });
    // Every case on the reference field; the other fade and a periodic field (whose grids go
    // to the pointwise functions on every backend) on the first shapes only.
    let periodic = Perlin::seeded(5).with_period([3, 8, 5, 256]).unwrap();
    for (n, count) in [(Perlin::improved(), cases.len()), (Perlin::classic(), 6), (periodic, 2)] {
        let f = Fbm::new(n, 3, 2.0, 0.5).unwrap();
        for case in cases.iter().take(count) {
            for b in supported_backends() {
                ok(grids_agree(&n, &f, b, case));
            }
        }
    }
    // The most octaves the grid job takes for an fBm point grid, and one more (the batch
    // driver's), on the first shape; and a field periodic only on an axis the grids do not
    // use, which the grid job takes too.
    let fourth = Perlin::improved().with_period([256, 256, 256, 8]).unwrap();
    for (n, octaves) in [(Perlin::improved(), 16), (Perlin::improved(), 17), (fourth, 4)] {
        let f = Fbm::new(n, octaves, 1.7, 0.6).unwrap();
        for case in cases.iter().take(1) {
            for b in supported_backends() {
                ok(grids_agree(&n, &f, b, case));
            }
        }
    }
}

/// Footprint batches against the scalar footprint means, bit for bit, on every backend: random
/// footprints of every size and shape (rectangles, parallelograms, warped quads, degenerate
/// and non-finite ones), in slices long enough that footprints straddle the batches' gathers.
#[test]
fn footprint_batches_give_the_scalar_bits_on_every_backend() {
    use inoise::Footprint;
    let mut rng = fastrand::Rng::with_seed(31);
    let mut quads: Vec<[[f64; 3]; 4]> = Vec::new();
    for k in 0..300 {
        let c: [f64; 3] = core::array::from_fn(|_| rng.f64() * 80.0 - 40.0);
        let size = [0.01, 0.3, 2.0, 30.0][k % 4];
        let d = |rng: &mut fastrand::Rng| -> [f64; 3] { core::array::from_fn(|_| (rng.f64() - 0.5) * size) };
        let (dx, dy) = (d(&mut rng), d(&mut rng));
        let mut q = [[0.0; 3]; 4];
        for (i, (sx, sy)) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].into_iter().enumerate() {
            q[i] = core::array::from_fn(|e| {
                c[e] + 0.5 * (sx * dx[e] + sy * dy[e]) + (rng.f64() - 0.5) * 0.1 * size * (k % 3) as f64
            });
        }
        match k % 50 {
            7 => q[2][1] = f64::NAN,
            11 => q = [c; 4],
            13 => {
                q = [
                    c,
                    [c[0] + size, c[1], c[2]],
                    [c[0] + size, c[1] + size, c[2]],
                    [c[0], c[1] + size, c[2]],
                ]
            }
            _ => {}
        }
        quads.push(q);
    }
    let plane = |q: &[[f64; 3]; 4]| q.map(|p| [p[0], p[1]]);
    let n = Perlin::seeded(12);
    let f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5).unwrap();
    let fp2: Vec<Footprint<f64, 2>> = quads.iter().map(|q| Footprint::from_corners(plane(q))).collect();
    let fp3: Vec<Footprint<f64, 3>> = quads.iter().map(|q| Footprint::from_corners(*q)).collect();
    let fp2f: Vec<Footprint<f32, 2>> =
        quads.iter().map(|q| Footprint::from_corners(plane(q).map(|p| p.map(|v| v as f32)))).collect();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for b in supported_backends() {
        let (mut a, mut a3, mut af, mut fa, mut fa3) = (
            vec![0.0; quads.len()],
            vec![0.0; quads.len()],
            vec![0.0f32; quads.len()],
            vec![0.0; quads.len()],
            vec![0.0; quads.len()],
        );
        Batch::with_backend(&n, b).unwrap().inoise2_footprint(&fp2, &mut a).unwrap();
        Batch::with_backend(&n, b).unwrap().inoise3_footprint(&fp3, &mut a3).unwrap();
        Batch::with_backend(&n, b).unwrap().inoise2_footprint(&fp2f, &mut af).unwrap();
        Batch::with_backend(&f, b).unwrap().ifbm2_footprint(&fp2, &mut fa).unwrap();
        Batch::with_backend(&f, b).unwrap().ifbm3_footprint(&fp3, &mut fa3).unwrap();
        let want: Vec<f64> = fp2.iter().map(|fp| n.inoise2_footprint(fp)).collect();
        assert_eq!(bits(&a), bits(&want), "{b}: inoise2_footprint");
        let want: Vec<f64> = fp3.iter().map(|fp| n.inoise3_footprint(fp)).collect();
        assert_eq!(bits(&a3), bits(&want), "{b}: inoise3_footprint");
        let want: Vec<f32> = fp2f.iter().map(|fp| n.inoise2_footprint(fp)).collect();
        assert!(af.iter().zip(&want).all(|(x, y)| x.to_bits() == y.to_bits()), "{b}: inoise2_footprint f32");
        let want: Vec<f64> = fp2.iter().map(|fp| f.ifbm2_footprint(fp)).collect();
        assert_eq!(bits(&fa), bits(&want), "{b}: ifbm2_footprint");
        let want: Vec<f64> = fp3.iter().map(|fp| f.ifbm3_footprint(fp)).collect();
        assert_eq!(bits(&fa3), bits(&want), "{b}: ifbm3_footprint");
        // Gradients: values and every component, f64 and f32.
        let (mut v, mut g) = (vec![0.0; quads.len()], vec![[0.0; 2]; quads.len()]);
        Batch::with_backend(&n, b).unwrap().inoise2_footprint_deriv(&fp2, &mut v, &mut g).unwrap();
        for (k, fp) in fp2.iter().enumerate() {
            let (wv, wg) = n.inoise2_footprint_deriv(fp);
            assert_eq!(
                (v[k].to_bits(), g[k].map(f64::to_bits)),
                (wv.to_bits(), wg.map(f64::to_bits)),
                "{b}: inoise2_footprint_deriv {k}"
            );
        }
        Batch::with_backend(&f, b).unwrap().ifbm2_footprint_deriv(&fp2, &mut v, &mut g).unwrap();
        for (k, fp) in fp2.iter().enumerate() {
            let (wv, wg) = f.ifbm2_footprint_deriv(fp);
            assert_eq!(
                (v[k].to_bits(), g[k].map(f64::to_bits)),
                (wv.to_bits(), wg.map(f64::to_bits)),
                "{b}: ifbm2_footprint_deriv {k}"
            );
        }
        let (mut v32, mut g32) = (vec![0.0f32; quads.len()], vec![[0.0f32; 2]; quads.len()]);
        Batch::with_backend(&f, b).unwrap().ifbm2_footprint_deriv(&fp2f, &mut v32, &mut g32).unwrap();
        for (k, fp) in fp2f.iter().enumerate() {
            let (wv, wg) = f.ifbm2_footprint_deriv(fp);
            assert_eq!(
                (v32[k].to_bits(), g32[k].map(f32::to_bits)),
                (wv.to_bits(), wg.map(f32::to_bits)),
                "{b}: ifbm2_footprint_deriv f32 {k}"
            );
        }
    }
    // The free functions take the active backend.
    let mut free = vec![0.0; quads.len()];
    batch::inoise2_footprint(&n, &fp2, &mut free).unwrap();
    let want: Vec<f64> = fp2.iter().map(|fp| n.inoise2_footprint(fp)).collect();
    assert_eq!(bits(&free), bits(&want));
}

#[test]
fn footprint_batches_refuse_an_output_of_another_length_and_write_nothing() {
    let fp = inoise::Footprint::from_corners([[0.0f64, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    let mut out = [UNWRITTEN; 1];
    let err = batch::inoise2_footprint(&Perlin::improved(), &[fp; 2], &mut out).unwrap_err();
    assert_eq!(err, LengthError { argument: "out", expected: 2, found: 1 });
    assert_eq!(out, [UNWRITTEN; 1]);
}

/// Grids of a grid's windows (tiles, chunks, a thread's share) are the whole grid's values
/// bit for bit, whatever the step and however the windows cut the core's tiles.
#[test]
fn windows_of_a_grid_are_its_values() {
    fn check<T: inoise::simd::batch::BatchFloat + std::fmt::Debug>(step: [T; 2], origin: [T; 2]) {
        let n = Perlin::improved();
        let f = Fbm::new(n, 8, 2.0, 0.5).unwrap();
        let whole = inoise::Grid::new(origin, step, [70, 45]).unwrap();
        for b in supported_backends() {
            let (batch, fbatch) = (Batch::with_backend(&n, b).unwrap(), Batch::with_backend(&f, b).unwrap());
            let run = |g: &inoise::Grid<T, 2>| {
                let mut out = [
                    vec![T::default(); g.len()],
                    vec![T::default(); g.len()],
                    vec![T::default(); g.len()],
                    vec![T::default(); g.len()],
                ];
                batch.noise2_grid(g, &mut out[0]).unwrap();
                batch.inoise2_grid(g, &mut out[1]).unwrap();
                fbatch.fbm2_grid(g, &mut out[2]).unwrap();
                fbatch.ifbm2_grid(g, &mut out[3]).unwrap();
                out
            };
            let all = run(&whole);
            for (start, size) in [
                ([13, 7], [31, 20]),
                ([0, 0], [70, 45]),
                ([64, 0], [6, 45]),
                ([33, 44], [37, 1]),
                ([5, 0], [40, 19]),
            ] {
                let w = whole.window(start, size).unwrap();
                let part = run(&w);
                for (k, (p, a)) in part.iter().zip(&all).enumerate() {
                    for y in 0..size[1] {
                        for x in 0..size[0] {
                            let (got, want) = (p[x + size[0] * y], a[start[0] + x + 70 * (start[1] + y)]);
                            assert!(
                                got.to_f64().to_bits() == want.to_f64().to_bits(),
                                "{b}: function {k}, window {start:?} {size:?}, texel ({x}, {y}): {got:?} vs {want:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    check([0.1f64, 0.037], [-3.3, 17.9]);
    check([0.1f32, 0.037], [-3.3, 17.9]);
    check([1.7f64, 0.93], [0.45, -2.2]);
    // Rows crossing 2^53 (2^24 in f32), where rounded coordinates leave texels of 0 or 2 cells
    // among texels of one: the windows' tiles hold other mixes of them than the whole grid's.
    check([1.0f64, 1.0], [0.25, 2f64.powi(53) - 20.0]);
    check([1.0f32, 1.0], [0.25, 2f32.powi(24) - 20.0]);
}
