//! Entry points for the stack check (`check.sh`): each calls one family of inoise-core's
//! public functions on fields without the compile-time tables, so every box-size strategy is
//! linked in, in `f32` and `f64`.
#![no_std]

use inoise_core::{Fbm, Perlin};

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

fn field(seed: u64, period: u16) -> Perlin {
    let n = Perlin::seeded(seed);
    if period == 0 {
        n
    } else {
        n.with_period([period; 4]).unwrap_or(n)
    }
}

#[no_mangle]
pub extern "C" fn stack_points(seed: u64, p: &[f32; 4], out: &mut [f32; 4]) {
    let n = field(seed, 0);
    out[0] = n.noise1(p[0]);
    out[1] = n.noise2([p[0], p[1]]);
    out[2] = n.noise3([p[0], p[1], p[2]]);
    out[3] = n.noise4(*p) + n.noise3_deriv([p[0], p[1], p[2]]).1[0];
}

/// The `f32` evaluation's points, on a plain and a periodic field.
#[no_mangle]
pub extern "C" fn stack_single(seed: u64, period: u16, p: &[f32; 4], out: &mut [f32; 4]) {
    let n = field(seed, period).single();
    out[0] = n.noise2([p[0], p[1]]);
    out[1] = n.noise3([p[0], p[1], p[2]]);
    out[2] = n.noise4(*p);
    out[3] = n.noise3_deriv([p[0], p[1], p[2]]).1[0] + n.noise2_deriv([p[0], p[1]]).1[1];
}

/// The `f32` evaluation's box means, every size (the small-box kernel and the general sums),
/// on a plain and a periodic field.
#[no_mangle]
pub extern "C" fn stack_single_boxes(seed: u64, period: u16, lo: &[f32; 3], hi: &[f32; 3], out: &mut [f32; 4]) {
    let n = field(seed, period).single();
    let (l2, h2) = ([lo[0], lo[1]], [hi[0], hi[1]]);
    out[0] = n.inoise1(lo[0], hi[0]) + n.inoise3(*lo, *hi);
    out[1] = n.inoise2(l2, h2);
    let (v, g) = n.inoise2_deriv(l2, h2);
    let (w, e) = n.inoise3_deriv(*lo, *hi);
    out[2] = v + g[0] + w + e[0];
    out[3] = g[1] + e[1] + e[2];
}

#[no_mangle]
pub extern "C" fn stack_boxes(seed: u64, period: u16, lo: &[f64; 4], hi: &[f64; 4], out: &mut [f64; 4]) {
    let n = field(seed, period);
    out[0] = n.inoise1(lo[0], hi[0]);
    out[1] = n.inoise2([lo[0], lo[1]], [hi[0], hi[1]]);
    out[2] = n.inoise3([lo[0], lo[1], lo[2]], [hi[0], hi[1], hi[2]]);
    out[3] = n.inoise4(*lo, *hi);
}

#[no_mangle]
pub extern "C" fn stack_boxes_f32(seed: u64, lo: &[f32; 3], hi: &[f32; 3], out: &mut [f32; 2]) {
    let n = field(seed, 0);
    out[0] = n.inoise2([lo[0], lo[1]], [hi[0], hi[1]]);
    out[1] = n.inoise3(*lo, *hi);
}

#[no_mangle]
pub extern "C" fn stack_derivatives(seed: u64, lo: &[f64; 3], hi: &[f64; 3], out: &mut [f64; 2]) {
    let n = field(seed, 0);
    out[0] = n.inoise2_deriv([lo[0], lo[1]], [hi[0], hi[1]]).1[1];
    out[1] = n.inoise3_deriv(*lo, *hi).1[2]
        + n.inoise4_deriv([lo[0], lo[1], lo[2], 0.5], [hi[0], hi[1], hi[2], 9.5]).1[3];
}

#[no_mangle]
pub extern "C" fn stack_fbm(seed: u64, lo: &[f64; 3], hi: &[f64; 3], out: &mut [f64; 3]) {
    let Ok(f) = Fbm::new(field(seed, 0), 8, 2.0, 0.5) else {
        return;
    };
    out[0] = f.fbm2([lo[0], lo[1]]);
    out[1] = f.ifbm2([lo[0], lo[1]], [hi[0], hi[1]]);
    out[2] =
        f.ifbm3(*lo, *hi) + f.ifbm2_deriv([lo[0], lo[1]], [hi[0], hi[1]]).1[0] + f.ifbm3_deriv(*lo, *hi).1[1];
}
