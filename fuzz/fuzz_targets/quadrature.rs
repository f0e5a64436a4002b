//! Fuzz target `quadrature`: see `inoise_props::quadrature` for the property.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|input: inoise_props::SmallBox| {
    if let Err(failure) = inoise_props::quadrature(&input) {
        panic!("{failure}");
    }
});
