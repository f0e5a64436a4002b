//! Point noise: the classic lerp form over the 2^D corners of the cell holding the point,
//! `Σ_x w_x Σ_y w_y … g(L)·(p − L)`, one unrolled loop per axis.

use crate::fade::Fade;
use crate::lattice::split;
use crate::sum::Grad;

/// One axis of the cell: the low corner's residue, the two corner weights and offsets.
#[derive(Clone, Copy)]
struct Axis {
    residue: u8,
    w: [f64; 2],
    d: [f64; 2],
}

/// One loop per axis; `$h` is the hash prefix, `[$($d),*]` the offsets chosen outside.
macro_rules! lerp {
    ($perm:ident, $grad:ident, $h:expr, [$($d:ident),*], ) => {{
        // Started from the first product, not 0.0: `0.0 + x` is not an identity for -0.0,
        // so the compiler would keep the addition.
        let g = $grad($h);
        let d = [$($d),*];
        let mut dot = g[0] * d[0];
        for k in 1..d.len() {
            dot += g[k] * d[k];
        }
        dot
    }};
    ($perm:ident, $grad:ident, $h:expr, [$($d:ident),*], $ax:ident $(, $rest:ident)*) => {{
        let mut lattice = u8::wrapping_add($h, $ax.residue);
        let mut acc = 0.0;
        for i in 0..2 {
            let h = $perm[usize::from(lattice)];
            lattice = lattice.wrapping_add(1);
            let di = $ax.d[i];
            acc += $ax.w[i] * lerp!($perm, $grad, h, [$($d,)* di], $($rest),*);
        }
        acc
    }};
}

/// `n(p) = Σ_corners g(L)·(p − L) · Π_e w(p_e − L_e)`. Non-finite coordinates give a NaN
/// fraction, hence a NaN result.
#[inline(always)]
pub(crate) fn noise<const D: usize>(perm: &[u8; 256], fade: Fade, p: [f64; D], grad: impl Grad<D>) -> f64 {
    // One kernel per fade, chosen once: a fade match per axis costs a branch each and
    // keeps the three axes from being scheduled together.
    match fade {
        Fade::Quintic => noise_with(perm, |t| Fade::Quintic.eval(t), p, grad),
        Fade::Cubic => noise_with(perm, |t| Fade::Cubic.eval(t), p, grad),
    }
}

#[inline(always)]
fn noise_with<const D: usize>(
    perm: &[u8; 256],
    fade: impl Fn(f64) -> f64,
    p: [f64; D],
    grad: impl Grad<D>,
) -> f64 {
    // A loop, not `<[f64; D]>::map`, which is not always inlined.
    let mut axes = [Axis { residue: 0, w: [0.0; 2], d: [0.0; 2] }; D];
    for (axis, &x) in axes.iter_mut().zip(&p) {
        let s = split(x);
        let f = fade(s.t);
        *axis = Axis { residue: s.residue, w: [1.0 - f, f], d: [s.t, s.t - 1.0] };
    }
    match axes.as_slice() {
        [x] => lerp!(perm, grad, 0, [], x),
        [x, y] => lerp!(perm, grad, 0, [], x, y),
        [x, y, z] => lerp!(perm, grad, 0, [], x, y, z),
        [x, y, z, w] => lerp!(perm, grad, 0, [], x, y, z, w),
        _ => f64::NAN,
    }
}
