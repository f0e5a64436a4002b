//! Point noise over a block: the classic lerp form over the `2^D` corners of each element's
//! cell, `Σ_x w_x Σ_y w_y … g(L)·(p − L)`.

use super::{Simd, Split, Tables};
use crate::fade::{curve, slope, Fade};

/// Corners of a 4D cell, the most any dimension has.
const CORNERS: usize = 16;

/// `Σ_corners Π_e w_e · dots[corner]`, one axis per level, the first axis outermost (corner
/// index bits from the first axis down), as nested lerps on constant indices, so the corner
/// values stay in registers.
macro_rules! lerp {
    ($dots:ident, $c:expr, $w:ident) => {
        $w.0 * $dots[2 * $c] + $w.1 * $dots[2 * $c + 1]
    };
    ($dots:ident, $c:expr, $w:ident $(, $rest:ident)+) => {
        $w.0 * lerp!($dots, 2 * $c $(, $rest)+) + $w.1 * lerp!($dots, 2 * $c + 1 $(, $rest)+)
    };
}

/// The noise of dimension `D` at every element of a block (`x[e]` holds coordinate `e`), and
/// the bit mask of the elements computed here (the others are for the scalar core). Only the
/// first `chunks` chunks are computed (at least 1, at most [`Simd::CHUNKS`]); the others are
/// left at zero.
///
/// ```
/// use inoise_core::kernel::{self, Scalar, Tables};
/// let n = inoise_core::Perlin::improved();
/// let (v, _) = kernel::noise(Scalar, &Tables::<Scalar, 2>::new(Scalar, &n), &[[1.25], [3.5]], 1);
/// assert_eq!(v[0], n.noise2([1.25, 3.5]));
/// ```
#[inline(always)]
pub fn noise<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> (S::Block, u64) {
    let chunks = chunks.clamp(1, S::CHUNKS);
    // One kernel per fade, chosen once: a fade match per axis would cost a branch each.
    let (v, ok) = match tables.fade {
        Fade::Quintic => noise_with::<S, D, true>(s, tables, x, chunks),
        Fade::Cubic => noise_with::<S, D, false>(s, tables, x, chunks),
    };
    (v, ok & tables.exact)
}

#[inline(always)]
fn noise_with<S: Simd, const D: usize, const Q: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> (S::Block, u64) {
    let mut axes = [s.split(&x[0], chunks); D];
    for e in 1..D {
        axes[e] = s.split(&x[e], chunks);
    }
    let grads = corner_gradients(s, tables, &axes);
    let one = s.splat(1.0);
    let mut out = s.block(s.splat(0.0));
    for (k, o) in out.as_mut().iter_mut().take(chunks).enumerate() {
        let mut t = [one; D];
        let mut w = [(one, one); D];
        for ((te, we), axis) in t.iter_mut().zip(&mut w).zip(&axes) {
            *te = axis.t.as_ref()[k];
            let w1 = curve::<S, Q>(s, *te);
            *we = (one - w1, w1);
        }
        // `g·(p − L)` at corner `c`, whose bit `D − 1 − e` says whether axis `e` is at the
        // cell's high side.
        let mut dots = [one; CORNERS];
        for (c, (dot, gc)) in dots.iter_mut().zip(&grads).enumerate().take(1 << D) {
            for (e, (g, te)) in gc.iter().zip(t).enumerate() {
                let g = s.grad_chunk(&tables.grad[e], g, k);
                let d = if (c >> (D - 1 - e)) & 1 == 1 { te - one } else { te };
                // The first product on its own: `0 + x` is not `x` for `x = −0`.
                *dot = if e == 0 { g * d } else { *dot + g * d };
            }
        }
        *o = match w.as_slice() {
            [x] => lerp!(dots, 0, x),
            [x, y] => lerp!(dots, 0, x, y),
            [x, y, z] => lerp!(dots, 0, x, y, z),
            [x, y, z, v] => lerp!(dots, 0, x, y, z, v),
            _ => unreachable!("`Tables::new` admits dimensions 1 to 4"),
        };
    }
    let ok = axes.iter().fold(u64::MAX, |m, a| m & a.ok);
    (out, ok)
}

/// [`lerp!`] with the gradient, level by level from the last axis up (the same operations on
/// the same operands, so the value is [`lerp!`]'s bit for bit): corners `2j` and `2j + 1`
/// become corner `j` by the lerp along axis `e` with `w = (w₀, w₁, f′)`, and that lerp adds
/// `f′(t_e)·(b − a)` to the derivative along `e`. Returns `(value, [∂value/∂t_j; D])`.
#[inline(always)]
fn lerp_slope<S: Simd, const D: usize>(
    mut dots: [S::F; CORNERS],
    mut g: [[S::F; D]; CORNERS],
    w: &[(S::F, S::F, S::F); D],
) -> (S::F, [S::F; D]) {
    for (e, we) in w.iter().enumerate().rev() {
        // `j < 2^e ≤ 8`, so `2j + 1 < CORNERS`: the indices are in bounds.
        for j in 0..(1 << e) {
            let (a, b) = (dots[2 * j], dots[2 * j + 1]);
            let gb = g[2 * j + 1];
            let mut grad = g[2 * j];
            for (i, (gi, gbi)) in grad.iter_mut().zip(gb).enumerate() {
                *gi = we.0 * *gi + we.1 * gbi;
                if i == e {
                    *gi = *gi + we.2 * (b - a);
                }
            }
            dots[j] = we.0 * a + we.1 * b;
            g[j] = grad;
        }
    }
    (dots[0], g[0])
}

/// [`noise`] and its gradient: the value (bit for bit [`noise`]'s), `∂n/∂x_e` for each axis
/// `e`, and the mask of elements computed here.
///
/// ```
/// use inoise_core::kernel::{self, Scalar, Tables};
/// let n = inoise_core::Perlin::improved();
/// let t = Tables::<Scalar, 2>::new(Scalar, &n);
/// let (v, [dx, dy], ok) = kernel::noise_deriv(Scalar, &t, &[[1.25], [3.5]], 1);
/// assert_eq!((v[0], ok), (n.noise2([1.25, 3.5]), 1));
/// assert_eq!((dx[0], dy[0]), { let (_, g) = n.noise2_deriv([1.25, 3.5]); (g[0], g[1]) });
/// ```
#[inline(always)]
pub fn noise_deriv<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    let chunks = chunks.clamp(1, S::CHUNKS);
    let (v, g, ok) = match tables.fade {
        Fade::Quintic => noise_deriv_with::<S, D, true>(s, tables, x, chunks),
        Fade::Cubic => noise_deriv_with::<S, D, false>(s, tables, x, chunks),
    };
    (v, g, ok & tables.exact)
}

#[inline(always)]
fn noise_deriv_with<S: Simd, const D: usize, const Q: bool>(
    s: S,
    tables: &Tables<'_, S, D>,
    x: &[S::Block; D],
    chunks: usize,
) -> (S::Block, [S::Block; D], u64) {
    let mut axes = [s.split(&x[0], chunks); D];
    for e in 1..D {
        axes[e] = s.split(&x[e], chunks);
    }
    let grads = corner_gradients(s, tables, &axes);
    let one = s.splat(1.0);
    let mut out = s.block(s.splat(0.0));
    let mut out_grad = [out; D];
    for k in 0..chunks {
        let mut t = [one; D];
        let mut w = [(one, one, one); D];
        for ((te, we), axis) in t.iter_mut().zip(&mut w).zip(&axes) {
            *te = axis.t.as_ref()[k];
            let w1 = curve::<S, Q>(s, *te);
            *we = (one - w1, w1, slope::<S, Q>(s, *te));
        }
        // As in `noise_with`, keeping each corner's gradient for the derivatives.
        let mut dots = [one; CORNERS];
        let mut g = [[one; D]; CORNERS];
        for (c, ((dot, gc), bytes)) in dots.iter_mut().zip(&mut g).zip(&grads).enumerate().take(1 << D) {
            for (e, ((ge, b), te)) in gc.iter_mut().zip(bytes).zip(t).enumerate() {
                *ge = s.grad_chunk(&tables.grad[e], b, k);
                let d = if (c >> (D - 1 - e)) & 1 == 1 { te - one } else { te };
                *dot = if e == 0 { *ge * d } else { *dot + *ge * d };
            }
        }
        let (v, grad) = lerp_slope::<S, D>(dots, g, &w);
        out.as_mut()[k] = v;
        for (o, ge) in out_grad.iter_mut().zip(grad) {
            o.as_mut()[k] = ge;
        }
    }
    let ok = axes.iter().fold(u64::MAX, |m, a| m & a.ok);
    (out, out_grad, ok)
}

/// The gradient components of every corner of every element's cell: the hash chains
/// `P[… P[P[X] + Y] …]` on whole blocks of bytes, corners in the order of [`noise_with`].
#[inline(always)]
fn corner_gradients<S: Simd, const D: usize>(
    s: S,
    tables: &Tables<'_, S, D>,
    axes: &[Split<S>; D],
) -> [[S::GradBytes; D]; CORNERS] {
    let mut hash = [s.u8_splat(0); CORNERS];
    let mut count = 1;
    let one = s.u8_splat(1);
    for axis in axes {
        for j in (0..count).rev() {
            let base = s.u8_add(hash[j], axis.residue);
            hash[2 * j] = s.lookup(&tables.perm, base);
            hash[2 * j + 1] = s.lookup(&tables.perm, s.u8_add(base, one));
        }
        count *= 2;
    }
    let mut grads = [[S::GradBytes::default(); D]; CORNERS];
    for (g, &h) in grads.iter_mut().zip(&hash).take(1 << D) {
        for (ge, table) in g.iter_mut().zip(&tables.grad) {
            *ge = s.grad_lookup(table, h);
        }
    }
    grads
}
