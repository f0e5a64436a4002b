//! What a kernel reads from a field: the permutation and the gradient components prepared for
//! a backend, and the fade.

use super::lanes::Simd;
use crate::fade::Fade;

/// A field's permutation and dimension-`D` gradients prepared for backend `S`, and its fade.
///
/// The kernels evaluate the plain field, which repeats every 256 cells: they step through
/// lattice residues mod 256. A field with a shorter period on one of the `D` axes it is
/// evaluated in ([`Perlin::with_period`](crate::Perlin::with_period)) is not for them; its
/// callers use the scalar core, which handles periods.
///
/// ```
/// # extern crate inoise_core as inoise;
/// use inoise::kernel::{Scalar, Tables};
/// let n = inoise::Perlin::improved();
/// let tables = Tables::<Scalar, 3>::new(Scalar, n.permutation(), n.fade());
/// assert_eq!(tables.fade(), n.fade());
/// ```
pub struct Tables<'a, S: Simd + 'a, const D: usize> {
    pub(crate) perm: S::Perm<'a>,
    /// The permutation itself, for hashes the scalar core computes for a whole block.
    pub(crate) raw: &'a [u8; 256],
    pub(crate) grad: [S::Grad<'static>; D],
    pub(crate) fade: Fade,
}

impl<'a, S: Simd + 'a, const D: usize> Tables<'a, S, D> {
    /// The tables of the permutation `perm` with fade `fade`, for dimension `D` (1 to 4).
    #[inline(always)]
    pub fn new(s: S, perm: &'a [u8; 256], fade: Fade) -> Self {
        const { assert!(D >= 1 && D <= 4, "dimensions are 1 to 4") };
        let mut grad = [s.grad_at(D, 0); D];
        // An index loop: `zip(..).skip(1)` is not always inlined. `e < D ≤ 4`.
        #[allow(clippy::needless_range_loop)]
        for e in 1..D {
            grad[e] = s.grad_at(D, e);
        }
        Self { perm: s.perm(perm), raw: perm, grad, fade }
    }

    /// The fade the kernels evaluate.
    #[must_use]
    pub fn fade(&self) -> Fade {
        self.fade
    }
}
