//! A `#![no_std]`, `#![no_main]` host program calling `noise3` and `inoise3`: if this links,
//! the core needs nothing from `std`. Exits 0 when the values are right.

#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;
use inoise_core::Perlin;

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

// The C runtime's start files call `main`; libc provides them and nothing else is used.
#[link(name = "c")]
extern "C" {}

#[no_mangle]
pub extern "C" fn main(_argc: i32, _argv: *const *const u8) -> i32 {
    let n = Perlin::improved();
    let v: f64 = n.noise3(black_box([0.5, 0.5, 0.5]));
    let point: f64 = n.inoise3(black_box([0.5; 3]), black_box([0.5; 3]));
    let mean: f64 = n.inoise3(black_box([0.1, 0.2, 0.3]), black_box([40.0, 0.9, 0.4]));
    let ok = v == -0.25 && point == v && mean.is_finite() && mean.abs() <= inoise_core::BOUND_3D;
    i32::from(!ok)
}
