//! `Perlin::inoise1` of two builds of inoise-core in one process (`scripts/ab_inoise1.sh`):
//! `old` (another revision) and `new` (this tree), the calls alternating, the order reversed
//! every other round, over the same 4096 random intervals (lower ends in ±100, widths up to
//! the first argument in cells, 0.6 by default); the ratio of the two times taken per round,
//! so each ratio saw one clock state, and its median and quartiles printed.

use std::hint::black_box;
use std::time::Instant;

const ROUNDS: usize = 61;

fn main() {
    let arg = std::env::args().nth(1);
    if matches!(arg.as_deref(), Some("-h" | "--help")) {
        println!("ab_inoise1 [max width in cells, default 0.6]: new/old time of inoise1, alternating");
        return;
    }
    let width: f64 = match arg.map(|a| a.parse::<f64>()) {
        None => 0.6,
        Some(Ok(w)) if w.is_finite() && w >= 0.0 => w,
        Some(_) => {
            eprintln!("the width must be a finite number ≥ 0");
            std::process::exit(2);
        }
    };
    let mut rng = fastrand::Rng::with_seed(3);
    let lo: Vec<f64> = (0..4096).map(|_| (rng.f64() - 0.5) * 200.0).collect();
    let hi: Vec<f64> = lo.iter().map(|l| l + rng.f64() * width).collect();
    let (old, new) = (old::Perlin::improved(), new::Perlin::improved());
    let mut ratios = Vec::with_capacity(ROUNDS);
    let mut sum = 0.0;
    for round in 0..ROUNDS {
        let mut time = [0.0f64; 2];
        for k in 0..2 {
            let which = (k + round) % 2;
            let start = Instant::now();
            for _ in 0..20 {
                for (&l, &h) in lo.iter().zip(&hi) {
                    sum += if which == 0 {
                        old.inoise1::<f64>(black_box(l), h)
                    } else {
                        new.inoise1::<f64>(black_box(l), h)
                    };
                }
            }
            time[which] = start.elapsed().as_secs_f64();
        }
        ratios.push(time[1] / time[0]);
    }
    ratios.sort_by(f64::total_cmp);
    let q = |f: f64| ratios[((ratios.len() - 1) as f64 * f) as usize];
    println!(
        "widths up to {width} cells: new / old time, median {:.3} (quartiles {:.3}, {:.3}), {ROUNDS} rounds [{sum:e}]",
        q(0.5),
        q(0.25),
        q(0.75)
    );
}
