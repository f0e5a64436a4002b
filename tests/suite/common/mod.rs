//! Shared helpers of the integration tests; the quadrature reference lives in `inoise-props`
//! so the fuzzers use the same one.
#![allow(dead_code)]

pub use inoise_props::reference::*;

/// Asserts `|got − want| ≤ tol`, printing the box in decimal and bits otherwise; returns the error.
pub fn check_box<const D: usize>(
    what: &str,
    lo: [f64; D],
    hi: [f64; D],
    got: f64,
    want: f64,
    tol: f64,
) -> f64 {
    let err = (got - want).abs();
    assert!(
        err <= tol,
        "{what}: |{got:e} - {want:e}| = {err:e} > {tol:e}\n  lo = [{}]\n  hi = [{}]",
        show(lo),
        show(hi)
    );
    err
}

/// Uniform in `[a, b)` from a seeded generator, so inputs are the same every run.
pub fn uniform(rng: &mut fastrand::Rng, a: f64, b: f64) -> f64 {
    a + (b - a) * rng.f64()
}
