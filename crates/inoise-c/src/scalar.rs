//! One point or one box per call: the noise, its box means, fBm and filtered fBm, with and
//! without gradients, in `double` and `float`.

use crate::ffi::{Handle, exports, put_slope, status};
use crate::fields::{inoise_fbm, inoise_perlin};
use crate::result::inoise_result;

/// What the `float` version of each function says.
macro_rules! f32_note {
    () => {
        " The `float` version (suffix `f`) widens its inputs exactly, computes in double and rounds once: the bits of the Rust function on `f32`."
    };
}

/// Functions returning one value: `$name64` on `double`, `$name32` on `float`, both computing
/// `$call` with the field bound to `$f`; NaN for a NULL or misaligned handle.
macro_rules! values {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, ($($a:ident),+), $f:ident => $call:expr, $doc:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = concat!($doc, " NaN if `field` is NULL or misaligned, or an input is NaN or ±∞.")]
            fn $name64(field: *const $h, $($a: f64),+) -> f64 {
                // SAFETY: the caller passes NULL or a live handle.
                match unsafe { <$h as Handle>::get(field) } {
                    Ok($f) => $call,
                    Err(_) => f64::NAN,
                }
            }

            #[doc = concat!("`", stringify!($name64), "` in `float`.", f32_note!())]
            fn $name32(field: *const $h, $($a: f32),+) -> f32 {
                // SAFETY: the caller passes NULL or a live handle.
                match unsafe { <$h as Handle>::get(field) } {
                    Ok($f) => $call,
                    Err(_) => f32::NAN,
                }
            }
        )* }
    };
}

/// Functions writing a value and its gradient (`$call` gives both, the gradient as an array).
macro_rules! slopes {
    ($table:ident; $(($name64:ident, $name32:ident, $h:ident, $d:literal, ($($a:ident),+), $f:ident => $call:expr, $doc:literal)),* $(,)?) => {
        exports! { $table; $(
            #[doc = concat!($doc, " Writes the value to `*value` and the gradient to `grad[0..", stringify!($d), "]` (x component first). Each component is NaN where an input is NaN or ±∞.\n\nErrors: `INOISE_NULL_ARGUMENT` or `INOISE_MISALIGNED_ARGUMENT` for `field`, `value` or `grad`, `INOISE_OVERLAPPING_BUFFERS` if `value` and `grad` overlap; nothing is written.")]
            fn $name64(field: *const $h, $($a: f64,)+ value: *mut f64, grad: *mut f64) -> inoise_result {
                status(|| {
                    // SAFETY: the caller passes NULL or a live handle.
                    let $f = unsafe { <$h as Handle>::get(field) }?;
                    // SAFETY: the caller passes NULL or writable `value` and `grad`.
                    unsafe { put_slope::<f64, $d>(value, grad, &[], || $call) }
                })
            }

            #[doc = concat!("`", stringify!($name64), "` in `float`.", f32_note!())]
            fn $name32(field: *const $h, $($a: f32,)+ value: *mut f32, grad: *mut f32) -> inoise_result {
                status(|| {
                    // SAFETY: the caller passes NULL or a live handle.
                    let $f = unsafe { <$h as Handle>::get(field) }?;
                    // SAFETY: the caller passes NULL or writable `value` and `grad`.
                    unsafe { put_slope::<f32, $d>(value, grad, &[], || $call) }
                })
            }
        )* }
    };
}

values! { NOISE;
    (inoise_noise1, inoise_noise1f, inoise_perlin, (x), n => n.noise1(x),
     "The noise of `field` at `x` (Rust: `Perlin::noise1`). Coordinates are in lattice cells; the field has period 256 on every axis (or its own, `inoise_perlin_with_period`); |value| <= 1."),
    (inoise_noise2, inoise_noise2f, inoise_perlin, (x, y), n => n.noise2([x, y]),
     "The noise of `field` at `(x, y)` (Rust: `Perlin::noise2`), in lattice cells; |value| <= 1.5."),
    (inoise_noise3, inoise_noise3f, inoise_perlin, (x, y, z), n => n.noise3([x, y, z]),
     "The noise of `field` at `(x, y, z)` (Rust: `Perlin::noise3`), in lattice cells; |value| <= 2. On `inoise_perlin_improved()` this is Ken Perlin's `ImprovedNoise`: `inoise_noise3(p, 3.14, 42, 7)` is 0.13691995878400012."),
    (inoise_noise4, inoise_noise4f, inoise_perlin, (x, y, z, w), n => n.noise4([x, y, z, w]),
     "The noise of `field` at `(x, y, z, w)` (Rust: `Perlin::noise4`), in lattice cells; |value| <= 3."),
    (inoise_inoise1, inoise_inoise1f, inoise_perlin, (x0, x1), n => n.inoise1(x0, x1),
     "The exact mean of `inoise_noise1` over `[x0, x1]` (Rust: `Perlin::inoise1`): `x0 > x1` gives the mean over `[x1, x0]`, `x0 == x1` the point value. Exact and bounded in cost for any finite interval, up to `[-DBL_MAX, DBL_MAX]`."),
    (inoise_inoise2, inoise_inoise2f, inoise_perlin, (x0, y0, x1, y1), n => n.inoise2([x0, y0], [x1, y1]),
     "The exact mean of `inoise_noise2` over the box `[x0, x1] × [y0, y1]` (Rust: `Perlin::inoise2`): a pixel's footprint in texture space, in lattice cells. A reversed axis gives the swapped box's mean, a zero-width axis the point value along it; exact for any finite box."),
    (inoise_inoise3, inoise_inoise3f, inoise_perlin, (x0, y0, z0, x1, y1, z1), n => n.inoise3([x0, y0, z0], [x1, y1, z1]),
     "The exact mean of `inoise_noise3` over the box `[x0, x1] × [y0, y1] × [z0, z1]` (Rust: `Perlin::inoise3`), axes as in `inoise_inoise2`."),
    (inoise_inoise4, inoise_inoise4f, inoise_perlin, (x0, y0, z0, w0, x1, y1, z1, w1), n => n.inoise4([x0, y0, z0, w0], [x1, y1, z1, w1]),
     "The exact mean of `inoise_noise4` over the box from `(x0, y0, z0, w0)` to `(x1, y1, z1, w1)` (Rust: `Perlin::inoise4`), axes as in `inoise_inoise2`."),
}

values! { FBM;
    (inoise_fbm1, inoise_fbm1f, inoise_fbm, (x), f => f.fbm1(x),
     "The fBm `fbm` at `x` (Rust: `Fbm::fbm1`): the sum of its octaves of the noise."),
    (inoise_fbm2, inoise_fbm2f, inoise_fbm, (x, y), f => f.fbm2([x, y]),
     "The fBm `fbm` at `(x, y)` (Rust: `Fbm::fbm2`)."),
    (inoise_fbm3, inoise_fbm3f, inoise_fbm, (x, y, z), f => f.fbm3([x, y, z]),
     "The fBm `fbm` at `(x, y, z)` (Rust: `Fbm::fbm3`)."),
    (inoise_fbm4, inoise_fbm4f, inoise_fbm, (x, y, z, w), f => f.fbm4([x, y, z, w]),
     "The fBm `fbm` at `(x, y, z, w)` (Rust: `Fbm::fbm4`)."),
    (inoise_ifbm1, inoise_ifbm1f, inoise_fbm, (x0, x1), f => f.ifbm1(x0, x1),
     "The exact mean of `inoise_fbm1` over `[x0, x1]` (Rust: `Fbm::ifbm1`): each octave's exact mean over the interval scaled by its frequency, so octaves finer than the interval average out by themselves."),
    (inoise_ifbm2, inoise_ifbm2f, inoise_fbm, (x0, y0, x1, y1), f => f.ifbm2([x0, y0], [x1, y1]),
     "The exact mean of `inoise_fbm2` over the box `[x0, x1] × [y0, y1]` (Rust: `Fbm::ifbm2`): filtered fBm, axes as in `inoise_inoise2`."),
    (inoise_ifbm3, inoise_ifbm3f, inoise_fbm, (x0, y0, z0, x1, y1, z1), f => f.ifbm3([x0, y0, z0], [x1, y1, z1]),
     "The exact mean of `inoise_fbm3` over a box (Rust: `Fbm::ifbm3`), axes as in `inoise_inoise2`."),
    (inoise_ifbm4, inoise_ifbm4f, inoise_fbm, (x0, y0, z0, w0, x1, y1, z1, w1), f => f.ifbm4([x0, y0, z0, w0], [x1, y1, z1, w1]),
     "The exact mean of `inoise_fbm4` over a box (Rust: `Fbm::ifbm4`), axes as in `inoise_inoise2`."),
}

slopes! { NOISE_DERIV;
    (inoise_noise1_deriv, inoise_noise1_derivf, inoise_perlin, 1, (x), n => { let (v, d) = n.noise1_deriv(x); (v, [d]) },
     "`inoise_noise1` and its exact derivative (Rust: `Perlin::noise1_deriv`); the value is `inoise_noise1`'s bits."),
    (inoise_noise2_deriv, inoise_noise2_derivf, inoise_perlin, 2, (x, y), n => n.noise2_deriv([x, y]),
     "`inoise_noise2` and its exact gradient (Rust: `Perlin::noise2_deriv`); the value is `inoise_noise2`'s bits."),
    (inoise_noise3_deriv, inoise_noise3_derivf, inoise_perlin, 3, (x, y, z), n => n.noise3_deriv([x, y, z]),
     "`inoise_noise3` and its exact gradient (Rust: `Perlin::noise3_deriv`); the value is `inoise_noise3`'s bits."),
    (inoise_noise4_deriv, inoise_noise4_derivf, inoise_perlin, 4, (x, y, z, w), n => n.noise4_deriv([x, y, z, w]),
     "`inoise_noise4` and its exact gradient (Rust: `Perlin::noise4_deriv`); the value is `inoise_noise4`'s bits."),
    (inoise_inoise1_deriv, inoise_inoise1_derivf, inoise_perlin, 1, (x0, x1), n => { let (v, d) = n.inoise1_deriv(x0, x1); (v, [d]) },
     "`inoise_inoise1` and its derivative for a shift of the interval, (noise(x1) − noise(x0)) / (x1 − x0) computed without that cancellation (Rust: `Perlin::inoise1_deriv`)."),
    (inoise_inoise2_deriv, inoise_inoise2_derivf, inoise_perlin, 2, (x0, y0, x1, y1), n => n.inoise2_deriv([x0, y0], [x1, y1]),
     "`inoise_inoise2` and its gradient for a shift of the box: per axis (mean over the upper face − mean over the lower face) / width, without that cancellation; along a zero-width axis the derivative of the lower-dimensional mean (Rust: `Perlin::inoise2_deriv`)."),
    (inoise_inoise3_deriv, inoise_inoise3_derivf, inoise_perlin, 3, (x0, y0, z0, x1, y1, z1), n => n.inoise3_deriv([x0, y0, z0], [x1, y1, z1]),
     "`inoise_inoise3` and its gradient for a shift of the box, as `inoise_inoise2_deriv` (Rust: `Perlin::inoise3_deriv`)."),
    (inoise_inoise4_deriv, inoise_inoise4_derivf, inoise_perlin, 4, (x0, y0, z0, w0, x1, y1, z1, w1), n => n.inoise4_deriv([x0, y0, z0, w0], [x1, y1, z1, w1]),
     "`inoise_inoise4` and its gradient for a shift of the box, as `inoise_inoise2_deriv` (Rust: `Perlin::inoise4_deriv`)."),
}

slopes! { FBM_DERIV;
    (inoise_fbm1_deriv, inoise_fbm1_derivf, inoise_fbm, 1, (x), f => { let (v, d) = f.fbm1_deriv(x); (v, [d]) },
     "`inoise_fbm1` and its derivative: each octave's scaled by its amplitude and frequency (Rust: `Fbm::fbm1_deriv`)."),
    (inoise_fbm2_deriv, inoise_fbm2_derivf, inoise_fbm, 2, (x, y), f => f.fbm2_deriv([x, y]),
     "`inoise_fbm2` and its gradient (Rust: `Fbm::fbm2_deriv`)."),
    (inoise_fbm3_deriv, inoise_fbm3_derivf, inoise_fbm, 3, (x, y, z), f => f.fbm3_deriv([x, y, z]),
     "`inoise_fbm3` and its gradient (Rust: `Fbm::fbm3_deriv`)."),
    (inoise_fbm4_deriv, inoise_fbm4_derivf, inoise_fbm, 4, (x, y, z, w), f => f.fbm4_deriv([x, y, z, w]),
     "`inoise_fbm4` and its gradient (Rust: `Fbm::fbm4_deriv`)."),
    (inoise_ifbm1_deriv, inoise_ifbm1_derivf, inoise_fbm, 1, (x0, x1), f => { let (v, d) = f.ifbm1_deriv(x0, x1); (v, [d]) },
     "`inoise_ifbm1` and its derivative for a shift of the interval (Rust: `Fbm::ifbm1_deriv`)."),
    (inoise_ifbm2_deriv, inoise_ifbm2_derivf, inoise_fbm, 2, (x0, y0, x1, y1), f => f.ifbm2_deriv([x0, y0], [x1, y1]),
     "`inoise_ifbm2` and its gradient for a shift of the box (Rust: `Fbm::ifbm2_deriv`): the normal of a filtered height field."),
    (inoise_ifbm3_deriv, inoise_ifbm3_derivf, inoise_fbm, 3, (x0, y0, z0, x1, y1, z1), f => f.ifbm3_deriv([x0, y0, z0], [x1, y1, z1]),
     "`inoise_ifbm3` and its gradient for a shift of the box (Rust: `Fbm::ifbm3_deriv`)."),
    (inoise_ifbm4_deriv, inoise_ifbm4_derivf, inoise_fbm, 4, (x0, y0, z0, w0, x1, y1, z1, w1), f => f.ifbm4_deriv([x0, y0, z0, w0], [x1, y1, z1, w1]),
     "`inoise_ifbm4` and its gradient for a shift of the box (Rust: `Fbm::ifbm4_deriv`)."),
}
