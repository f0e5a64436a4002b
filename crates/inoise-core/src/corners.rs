//! Boxes of a few cells per axis (at most 8 lattice points mod 256 each): the per-axis weights
//! laid out by residue for the small-box kernel's contraction (`kernel/contract.rs`),
//! whose nested loops over up to `8^D` points beat the general sums here.

use crate::axis::AxisWeights;
use crate::fade::Fade;
use crate::kernel::contract::contract;
use crate::kernel::small_axis::AxisBlock;
use crate::kernel::{Scalar, Tables};

/// Lattice points per axis this path takes.
const N: usize = 8;

/// The axis as consecutive residues from its first lattice point, if they fit in [`N`].
/// Entries are placed by residue, so points a whole period apart (whose gradients are the
/// same) share a slot.
fn from_axis(axis: &AxisWeights) -> Option<AxisBlock<Scalar, N>> {
    if axis.len() > 4 + N {
        return None; // more residues than slots, even if some coincide mod 256
    }
    let first = axis.edges().first().map_or(0, |e| e.residue);
    let mut out = AxisBlock { residue: first, points: 0, w: [[0.0]; N], psi: [[0.0]; N] };
    let mut fits = true;
    axis.for_each(|e| {
        let slot = usize::from(e.residue.wrapping_sub(first));
        let slots: (Option<&mut [f64; 1]>, Option<&mut [f64; 1]>) =
            (out.w.get_mut(slot), out.psi.get_mut(slot));
        if let (Some([w]), Some([psi])) = slots {
            *w += e.w;
            *psi += e.psi;
            out.points = out.points.max(slot + 1);
        } else {
            fits = false;
        }
    });
    fits.then_some(out)
}

/// The box mean from its axes (`D` = 2 to 4) if every axis fits in [`N`] points. Out of
/// line on targets without an operating system, so that its blocks are not in the frame of
/// the general sums its caller falls back to (docs/EMBEDDED.md); elsewhere the compiler
/// decides, and inlines it where that is faster.
#[cfg_attr(target_os = "none", inline(never))]
pub(crate) fn contract_few<const D: usize>(
    perm: &[u8; 256],
    fade: Fade,
    axes: &[AxisWeights; D],
) -> Option<f64> {
    let mut blocks: [AxisBlock<Scalar, N>; D] =
        core::array::from_fn(|_| AxisBlock { residue: 0, points: 0, w: [[0.0]; N], psi: [[0.0]; N] });
    for (block, axis) in blocks.iter_mut().zip(axes) {
        *block = from_axis(axis)?;
    }
    Some(contract_blocks(perm, fade, &blocks))
}

/// [`contract_few`]'s contraction, out of line where there is no OS (as `contract_few`), so
/// that its frame is not on the stack while the axes are laid out, nor for boxes that do not
/// fit.
#[cfg_attr(target_os = "none", inline(never))]
fn contract_blocks<const D: usize>(perm: &[u8; 256], fade: Fade, blocks: &[AxisBlock<Scalar, N>; D]) -> f64 {
    let tables = Tables::new(Scalar, perm, fade);
    let [value] = match D {
        2 => contract::<Scalar, D, N, 64, 0>(Scalar, &tables, blocks, blocks, 1).0,
        3 => contract::<Scalar, D, N, 512, 0>(Scalar, &tables, blocks, blocks, 1).0,
        _ => contract::<Scalar, D, N, 4096, 0>(Scalar, &tables, blocks, blocks, 1).0,
    };
    value
}
