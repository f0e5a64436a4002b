//! Fuzz target `tiny_boxes`: see `inoise_props::tiny_boxes` for the property.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|input: inoise_props::Point| {
    if let Err(failure) = inoise_props::tiny_boxes(&input) {
        panic!("{failure}");
    }
});
