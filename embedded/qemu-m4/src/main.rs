//! inoise-core on a Cortex-M4F: `run.sh` runs this under QEMU (`mps2-an386`) and on the host
//! and compares the bits of every call in `cases.rs`. On the target each call also reports
//! the stack it used (the words below the caller's frame are painted before the call and
//! scanned after it) and the instructions it ran (QEMU's `-icount` makes the board's 25 MHz
//! timer count virtual time at a fixed number of nanoseconds per instruction).
#![cfg_attr(target_os = "none", no_std, no_main)]

mod cases;

#[cfg(not(target_os = "none"))]
fn main() {
    struct Host;
    impl cases::Probe for Host {
        fn case(&mut self, name: &str, call: &mut dyn FnMut() -> cases::Bits) {
            let bits = call();
            let words: String = bits
                .words()
                .iter()
                .map(|w| if bits.wide() { format!(" {w:016x}") } else { format!(" {w:08x}") })
                .collect();
            println!("bits {name}{words}");
        }
    }
    cases::run(&mut Host);
}

#[cfg(target_os = "none")]
mod target {
    use crate::cases::{self, Bits};
    use core::ptr::{read_volatile, write_volatile};
    use cortex_m_rt::entry;
    use cortex_m_semihosting::{debug, hprint, hprintln};

    /// How far below the caller's frame the stack is painted: past the largest frame any
    /// call here could take, so a high-water mark is never cut short.
    const PAINT: usize = 96 * 1024;
    const PATTERN: u32 = 0xC5C5_C5C5;
    /// The MPS2 board's first CMSDK APB timer: a 32-bit down-counter at 25 MHz.
    const TIMER: usize = 0x4000_0000;
    /// `-icount shift=6` (`.cargo/config.toml`): each instruction is 64 ns of virtual time,
    /// 1.6 of the timer's 40 ns ticks.
    const NS_PER_INSTRUCTION: u64 = 64;
    const NS_PER_TICK: u64 = 40;

    fn timer() -> u32 {
        // SAFETY: the timer's VALUE register, a read-only word of the board's peripheral space.
        unsafe { read_volatile((TIMER + 4) as *const u32) }
    }

    fn instructions(start: u32, end: u32) -> u64 {
        u64::from(start.wrapping_sub(end)) * NS_PER_TICK / NS_PER_INSTRUCTION
    }

    struct Target;

    impl cases::Probe for Target {
        #[inline(never)]
        fn case(&mut self, name: &str, call: &mut dyn FnMut() -> Bits) {
            let sp = cortex_m::register::msp::read() as usize;
            let bottom = sp - PAINT;
            for a in (bottom..sp).step_by(4) {
                // SAFETY: the words below this frame's stack pointer belong to no object (no
                // interrupt is enabled and nothing else runs) and lie in RAM: the stack starts
                // at the top of 4 MiB of it and is far from PAINT deep here.
                unsafe { write_volatile(a as *mut u32, PATTERN) };
            }
            let start = timer();
            let bits = core::hint::black_box(&mut *call)();
            let end = timer();
            let mut low = sp;
            for a in (bottom..sp).step_by(4) {
                // SAFETY: as above; the call has returned, so these words are free again.
                if unsafe { read_volatile(a as *const u32) } != PATTERN {
                    low = a;
                    break;
                }
            }
            hprint!("bits {}", name);
            for w in bits.words() {
                if bits.wide() {
                    hprint!(" {:016x}", w);
                } else {
                    hprint!(" {:08x}", w);
                }
            }
            hprintln!("");
            hprintln!("stack {} {}", name, sp - low);
            hprintln!("instructions {} {}", name, instructions(start, end));
        }
    }

    #[entry]
    fn main() -> ! {
        // SAFETY: the timer's RELOAD, VALUE and CTRL registers; nothing else uses the timer.
        unsafe {
            write_volatile((TIMER + 8) as *mut u32, u32::MAX);
            write_volatile((TIMER + 4) as *mut u32, u32::MAX);
            write_volatile(TIMER as *mut u32, 1);
        }
        // The count's scale, checked on 1000 `nop`s.
        let start = timer();
        // SAFETY: no operands, no memory, no stack: a thousand no-ops.
        unsafe { core::arch::asm!(".rept 1000", "nop", ".endr", options(nomem, nostack, preserves_flags)) };
        let end = timer();
        hprintln!("calibration 1000-nops {}", instructions(start, end));
        cases::run(&mut Target);
        hprintln!("done");
        debug::exit(debug::EXIT_SUCCESS);
        // Not reached: QEMU ends at the exit call.
        loop {
            cortex_m::asm::wfi();
        }
    }

    #[panic_handler]
    fn panic(info: &core::panic::PanicInfo) -> ! {
        hprintln!("panic: {}", info);
        debug::exit(debug::EXIT_FAILURE);
        loop {
            cortex_m::asm::wfi();
        }
    }
}
