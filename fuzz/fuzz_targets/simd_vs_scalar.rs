//! Fuzz target `simd_vs_scalar`: see `inoise_props::simd_vs_scalar` for the property.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|input: inoise_props::Boxes| {
    if let Err(failure) = inoise_props::simd_vs_scalar(&input) {
        panic!("{failure}");
    }
});
