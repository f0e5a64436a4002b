//! The criterion benches of `inoise`, a package of their own so that the test suite does not
//! build criterion: `cargo bench -p inoise-bench --bench core` (the scalar core), `scaling`
//! (cost against box size), `simd` (every backend against the scalar core), `grid` (grids against pointwise calls) and `lookup` (the
//! permutation lookup's cost per backend). The library itself is empty.
