//! Footprint means over slices: each footprint's probes (the scalar core's,
//! `footprint_probes`) gathered with their neighbours' into one batch of boxes, evaluated by
//! the box kernels, and combined per footprint in the scalar core's order, so the results are
//! `inoise2_footprint` and the others bit for bit.

use inoise_core::{Fbm, Footprint, LengthError, Perlin, Probes};

use super::{Batch, BatchFloat};

/// Boxes gathered before a batch call: at least one footprint's worth
/// ([`Footprint::MAX_PROBES`]), enough that the per-call set-up is spread thin.
const GATHER: usize = 256;
const _: () = assert!(GATHER >= Footprint::<f64, 2>::MAX_PROBES, "a footprint's probes fit in one gathering");

/// `out[i]` = the mean of footprint `i` and, where `grads` is not empty, `grads[i]` its
/// gradient: non-finite footprints NaN, the rest the weighted means of `probes(footprint)`'s
/// boxes as `boxes(lo, hi, means, box_grads)` gives them (`box_grads` empty without
/// gradients), combined as `Probes::combine` and `Probes::combine_deriv` do.
fn footprint_means<T: BatchFloat, const D: usize>(
    footprints: &[Footprint<T, D>],
    out: &mut [T],
    grads: &mut [[T; D]],
    probes: impl Fn(&Footprint<T, D>) -> Probes<D>,
    mut boxes: impl FnMut(&[[f64; D]], &[[f64; D]], &mut [f64], &mut [[f64; D]]),
) {
    let with_grads = !grads.is_empty();
    let mut lo = [[0.0; D]; GATHER];
    let mut hi = [[0.0; D]; GATHER];
    let mut weight = [0.0; GATHER];
    let mut means = [0.0; GATHER];
    let mut box_grads = [[0.0; D]; GATHER];
    // The footprints gathered: (output index, first box, number of boxes).
    let mut pending = [(0usize, 0usize, 0usize); GATHER];
    let (mut boxes_used, mut footprints_used) = (0usize, 0usize);
    let mut flush = |lo: &[[f64; D]; GATHER],
                     hi: &[[f64; D]; GATHER],
                     weight: &[f64; GATHER],
                     pending: &[(usize, usize, usize)],
                     used: usize,
                     out: &mut [T],
                     grads: &mut [[T; D]]| {
        let g_used = if with_grads { used } else { 0 };
        let (Some(l), Some(h), Some(m), Some(bg)) =
            (lo.get(..used), hi.get(..used), means.get_mut(..used), box_grads.get_mut(..g_used))
        else {
            return;
        };
        boxes(l, h, m, bg);
        for &(index, first, count) in pending {
            let span = first..first + count;
            let (Some(w), Some(v), Some(o)) =
                (weight.get(span.clone()), means.get(span.clone()), out.get_mut(index))
            else {
                continue;
            };
            // `Probes::combine`'s sums (and `combine_deriv`'s), in their order, from −0.
            let (mut sum, mut total, mut grad) = (-0.0, 0.0, [-0.0; D]);
            let box_g = if with_grads { box_grads.get(span).unwrap_or(&[]) } else { &[] };
            for (k, (w, v)) in w.iter().zip(v).enumerate() {
                sum += w * v;
                if let Some(g) = box_g.get(k) {
                    for (s, ge) in grad.iter_mut().zip(g) {
                        *s += w * ge;
                    }
                }
                total += w;
            }
            if total == 1.0 {
                *o = T::from_f64(sum);
            } else {
                *o = T::from_f64(sum / total);
                grad = grad.map(|g| g / total);
            }
            if let Some(g) = grads.get_mut(index) {
                *g = grad.map(T::from_f64);
            }
        }
    };
    for (index, fp) in footprints.iter().enumerate() {
        if !fp.is_finite() {
            if let Some(o) = out.get_mut(index) {
                *o = T::from_f64(f64::NAN);
            }
            if let Some(g) = grads.get_mut(index) {
                *g = [T::from_f64(f64::NAN); D];
            }
            continue;
        }
        let p = probes(fp);
        if boxes_used + p.len() > GATHER {
            flush(&lo, &hi, &weight, pending.get(..footprints_used).unwrap_or(&[]), boxes_used, out, grads);
            (boxes_used, footprints_used) = (0, 0);
        }
        for (k, probe) in p.as_slice().iter().enumerate() {
            if let (Some(l), Some(h), Some(w)) =
                (lo.get_mut(boxes_used + k), hi.get_mut(boxes_used + k), weight.get_mut(boxes_used + k))
            {
                (*l, *h, *w) = (probe.lo, probe.hi, probe.weight);
            }
        }
        if let Some(slot) = pending.get_mut(footprints_used) {
            *slot = (index, boxes_used, p.len());
            footprints_used += 1;
        }
        boxes_used += p.len();
    }
    flush(&lo, &hi, &weight, pending.get(..footprints_used).unwrap_or(&[]), boxes_used, out, grads);
}

/// The footprint batches of `Batch<$field>` and the free functions that call them.
macro_rules! footprint_batches {
    ($field:ident, $probes:ident; $(($name:ident, $d:literal, $boxes:ident, $example:literal)),* $(,)?) => {
        impl Batch<'_, $field> {
            $(
                #[doc = concat!("[`", stringify!($field), "::", stringify!($name), "`] of every footprint into `out[i]`, the scalar core's bits: each footprint's probes gathered with its neighbours' into batches of box means.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `out.len() != footprints.len()` (nothing is written).")]
                pub fn $name<T: BatchFloat>(&self, footprints: &[Footprint<T, $d>], out: &mut [T]) -> Result<(), LengthError> {
                    LengthError::check("out", footprints.len(), out.len())?;
                    let field = self.field;
                    footprint_means(footprints, out, &mut [], |fp| field.$probes(fp), |lo, hi, m, _| {
                        <f64 as super::entry::Entry>::$boxes(self.backend, field, lo, hi, m);
                    });
                    Ok(())
                }
            )*
        }

        $(
            #[doc = concat!("[`", stringify!($field), "::", stringify!($name), "`] of every footprint into `out[i]`, on [`Backend::active`](crate::Backend::active).\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `out.len() != footprints.len()` (nothing is written).")]
            pub fn $name<T: BatchFloat>(field: &$field, footprints: &[Footprint<T, $d>], out: &mut [T]) -> Result<(), LengthError> {
                Batch::new(field).$name(footprints, out)
            }
        )*
    };
}

footprint_batches!(Perlin, footprint_probes;
    (inoise2_footprint, 2, inoise2,
     "use inoise::{Footprint, Perlin};\nlet n = Perlin::improved();\nlet fps = [Footprint::from_derivatives([0.5f32, 0.5], [1.0, 0.5], [-0.5, 1.0]); 3];\nlet mut out = [0.0f32; 3];\ninoise_simd::batch::inoise2_footprint(&n, &fps, &mut out)?;\nassert_eq!(out[2], n.inoise2_footprint(&fps[2]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (inoise3_footprint, 3, inoise3,
     "use inoise::{Footprint, Perlin};\nlet n = Perlin::improved();\nlet fps = [Footprint::from_derivatives([0.5f64; 3], [1.0, 0.5, 0.0], [0.0, 0.5, 1.0])];\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::inoise3_footprint(&n, &fps, &mut out)?;\nassert_eq!(out[0], n.inoise3_footprint(&fps[0]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

footprint_batches!(Fbm, footprint_probes;
    (ifbm2_footprint, 2, ifbm2,
     "use inoise::{Fbm, Footprint, Perlin};\nlet f = Fbm::new(Perlin::improved(), 8, 2.0, 0.5)?;\nlet fps = [Footprint::from_corners([[0.0f64, 0.0], [0.3, 0.1], [0.35, 0.4], [0.05, 0.3]])];\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::ifbm2_footprint(&f, &fps, &mut out)?;\nassert_eq!(out[0], f.ifbm2_footprint(&fps[0]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
    (ifbm3_footprint, 3, ifbm3,
     "use inoise::{Fbm, Footprint, Perlin};\nlet f = Fbm::new(Perlin::improved(), 5, 2.0, 0.5)?;\nlet fps = [Footprint::from_derivatives([0.5f64; 3], [0.3, 0.1, 0.0], [0.0, 0.1, 0.3])];\nlet mut out = [0.0f64; 1];\ninoise_simd::batch::ifbm3_footprint(&f, &fps, &mut out)?;\nassert_eq!(out[0], f.ifbm3_footprint(&fps[0]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

/// The footprint gradient batches of `Batch<$field>` and the free functions that call them.
macro_rules! footprint_slope_batches {
    ($field:ident; $(($name:ident, $boxes:ident, $example:literal)),* $(,)?) => {
        impl Batch<'_, $field> {
            $(
                #[doc = concat!("[`", stringify!($field), "::", stringify!($name), "`] of every footprint into `values[i]` and `grads[i]`, the scalar core's bits.\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `values` or `grads` is not as long as `footprints` (nothing is written).")]
                pub fn $name<T: BatchFloat>(&self, footprints: &[Footprint<T, 2>], values: &mut [T], grads: &mut [[T; 2]]) -> Result<(), LengthError> {
                    LengthError::check("values", footprints.len(), values.len())?;
                    LengthError::check("grads", footprints.len(), grads.len())?;
                    let field = self.field;
                    footprint_means(footprints, values, grads, |fp| field.footprint_probes(fp), |lo, hi, m, g| {
                        <f64 as super::entry::Entry>::$boxes(self.backend, field, lo, hi, m, g);
                    });
                    Ok(())
                }
            )*
        }

        $(
            #[doc = concat!("[`", stringify!($field), "::", stringify!($name), "`] of every footprint, on [`Backend::active`](crate::Backend::active).\n\n```\n# mod inoise { pub use inoise_core::*; pub use inoise_simd as simd; }\n", $example, "\n```\n\n# Errors\n[`LengthError`] if `values` or `grads` is not as long as `footprints` (nothing is written).")]
            pub fn $name<T: BatchFloat>(field: &$field, footprints: &[Footprint<T, 2>], values: &mut [T], grads: &mut [[T; 2]]) -> Result<(), LengthError> {
                Batch::new(field).$name(footprints, values, grads)
            }
        )*
    };
}

footprint_slope_batches!(Perlin;
    (inoise2_footprint_deriv, inoise2_deriv,
     "use inoise::{Footprint, Perlin};\nlet n = Perlin::improved();\nlet fps = [Footprint::from_derivatives([0.5f64, 0.5], [1.0, 0.5], [-0.5, 1.0])];\nlet (mut v, mut g) = ([0.0; 1], [[0.0; 2]; 1]);\ninoise_simd::batch::inoise2_footprint_deriv(&n, &fps, &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), n.inoise2_footprint_deriv(&fps[0]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);

footprint_slope_batches!(Fbm;
    (ifbm2_footprint_deriv, ifbm2_deriv,
     "use inoise::{Fbm, Footprint, Perlin};\nlet f = Fbm::new(Perlin::improved(), 6, 2.0, 0.5)?;\nlet fps = [Footprint::from_corners([[0.0f32, 0.0], [0.3, 0.1], [0.35, 0.4], [0.05, 0.3]])];\nlet (mut v, mut g) = ([0.0f32; 1], [[0.0f32; 2]; 1]);\ninoise_simd::batch::ifbm2_footprint_deriv(&f, &fps, &mut v, &mut g)?;\nassert_eq!((v[0], g[0]), f.ifbm2_footprint_deriv(&fps[0]));\n# Ok::<(), Box<dyn std::error::Error>>(())"),
);
