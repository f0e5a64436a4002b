//! The smallest program that uses inoise-core: one `noise3` and one `inoise2` in `f32`, for
//! the flash figures `run.sh` reports (`.text` + `.rodata`, with and without `tables`).
#![cfg_attr(target_os = "none", no_std, no_main)]

use core::hint::black_box;
use inoise_core::Perlin;

fn compute() -> f32 {
    let n = Perlin::improved();
    let p = black_box([0.3f32, 1.7, -2.2]);
    n.noise3(p) + n.inoise2([p[0], p[1]], [p[0] + 40.0, p[1] + 0.5])
}

#[cfg(not(target_os = "none"))]
fn main() {
    println!("{:08x}", compute().to_bits());
}

#[cfg(target_os = "none")]
mod target {
    use cortex_m_semihosting::debug;

    #[cortex_m_rt::entry]
    fn main() -> ! {
        let ok = super::compute().is_finite();
        debug::exit(if ok { debug::EXIT_SUCCESS } else { debug::EXIT_FAILURE });
        // Not reached: QEMU ends at the exit call.
        loop {
            cortex_m::asm::wfi();
        }
    }

    #[panic_handler]
    fn panic(_: &core::panic::PanicInfo) -> ! {
        debug::exit(debug::EXIT_FAILURE);
        loop {
            cortex_m::asm::wfi();
        }
    }
}
