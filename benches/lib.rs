//! The criterion benches of `inoise`, a package of their own so that the test suite does not
//! build criterion: `cargo bench -p inoise-bench --bench core` (the scalar core), `scaling`
//! (cost against box size), `simd` (every backend against the scalar core), `grid` (grids against pointwise calls) and `lookup` (the
//! permutation lookup's cost per backend). The library holds what several benches share.

use inoise::simd::wide::f32x8;

/// `f` summed over every box of `lo`/`hi`, element by element (the scalar core).
pub fn per_element<const D: usize>(
    lo: &[[f32x8; D]],
    hi: &[[f32x8; D]],
    f: impl Fn([f32; D], [f32; D]) -> f32,
) -> f32 {
    let mut acc = 0.0f32;
    for (l, h) in lo.iter().zip(hi) {
        for i in 0..8 {
            let corner = |v: &[f32x8; D]| core::array::from_fn::<f32, D, _>(|e| v[e].to_array()[i]);
            acc += f(corner(l), corner(h));
        }
    }
    acc
}

/// `f` summed over every lane of every vector of boxes of `lo`/`hi`.
pub fn per_vector<const D: usize>(
    lo: &[[f32x8; D]],
    hi: &[[f32x8; D]],
    f: impl Fn([f32x8; D], [f32x8; D]) -> f32x8,
) -> f32 {
    lo.iter().zip(hi).map(|(l, h)| f(*l, *h).to_array().iter().sum::<f32>()).sum()
}
