//! Fuzz target `huge_coords`: see `inoise_props::huge_coords` for the property.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|input: inoise_props::Boxes| {
    if let Err(failure) = inoise_props::huge_coords(&input) {
        panic!("{failure}");
    }
});
