//! What a kernel returns for a block.

use super::lanes::Simd;

/// A kernel's results for one block: values, `G` gradient components (`G` is 0, or `D` for
/// the derivative kernels), and which elements were computed.
#[derive(Clone, Copy)]
pub struct Evaluated<S: Simd, const G: usize> {
    /// The value of each element (zero where not computed).
    pub value: S::Block,
    /// `∂value/∂x_e` of each element, axis by axis.
    pub grad: [S::Block; G],
    /// Bit `i` set where element `i` was computed here. The others are for the caller to
    /// evaluate with the scalar core (`Perlin`'s methods).
    pub computed: u64,
    /// Bit `i` set where element `i` is a box of zero width on every axis (box kernels only):
    /// its mean is the point value, which the caller takes from [`noise`](super::noise)
    /// (not computed here, so the box kernels do not carry the point kernel inside them).
    pub degenerate: u64,
}

impl<S: Simd, const G: usize> Evaluated<S, G> {
    /// Nothing computed.
    #[inline(always)]
    pub(crate) fn none(s: S, degenerate: u64) -> Self {
        let zero = s.block(s.splat(0.0));
        Self { value: zero, grad: [zero; G], computed: 0, degenerate }
    }
}
