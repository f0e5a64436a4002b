//! Replays every committed fuzz input — the seed corpus `fuzz/corpus/<target>/` and the
//! crash and regression inputs `fuzz/regressions/<target>/` — through the same properties
//! the fuzz targets check, on stable Rust. Inputs too short to decode are skipped, as
//! libFuzzer's `fuzz_target!` does.

use arbitrary::{Arbitrary, Unstructured};
use std::path::Path;

fn replay<T: for<'a> Arbitrary<'a>>(target: &str, property: fn(&T) -> Result<(), String>) -> usize {
    let mut ran = 0;
    for dir in ["corpus", "regressions"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz").join(dir).join(target);
        let Ok(entries) = std::fs::read_dir(&path) else { continue };
        let mut files: Vec<_> = entries.filter_map(Result::ok).map(|e| e.path()).collect();
        files.sort();
        for file in files {
            let bytes = std::fs::read(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            let Ok(input) = T::arbitrary_take_rest(Unstructured::new(&bytes)) else { continue };
            if let Err(failure) = property(&input) {
                panic!("{target}: {} fails:\n{failure}", file.display());
            }
            ran += 1;
        }
    }
    ran
}

#[test]
fn simd_vs_scalar_corpus() {
    assert!(replay("simd_vs_scalar", inoise_props::simd_vs_scalar) > 0, "no inputs replayed");
}

#[test]
fn huge_coords_corpus() {
    assert!(replay("huge_coords", inoise_props::huge_coords) > 0, "no inputs replayed");
}

#[test]
fn tiny_boxes_corpus() {
    assert!(replay("tiny_boxes", inoise_props::tiny_boxes) > 0, "no inputs replayed");
}

#[test]
fn quadrature_corpus() {
    assert!(replay("quadrature", inoise_props::quadrature) > 0, "no inputs replayed");
}
