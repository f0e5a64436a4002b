//! Point noise and box-filtered noise side by side.
//!
//! Run: `cargo run --release --example quickstart`

// 3.14 is Perlin's published test input, not an approximation of π.
#![allow(clippy::approx_constant)]

use inoise::Perlin;

fn main() {
    let n = Perlin::improved();

    // Point samples: Ken Perlin's ImprovedNoise.
    let v: f64 = n.noise3([3.14, 42.0, 7.0]);
    println!("noise3(3.14, 42, 7)             = {v:.17}");

    // The exact mean over a box, e.g. a pixel's footprint in texture space.
    let m: f64 = n.inoise3([3.0, 42.0, 7.0], [3.5, 42.25, 7.125]);
    println!("inoise3([3,42,7], [3.5,42.25,7.125]) = {m:.17}");

    // As the footprint grows the mean fades toward 0 by itself: no aliasing, no clamping.
    println!("\nfootprint (cells)  point sample   box mean");
    for width in [0.0, 0.25, 1.0, 4.0, 16.0, 64.0, 256.0] {
        let x = 10.3;
        let point: f64 = n.noise1(x);
        let mean: f64 = n.inoise1(x - 0.5 * width, x + 0.5 * width);
        println!("{width:>17}  {point:>12.6}  {mean:>9.6}");
    }

    // One row of a receding texture: sampling at pixel centers aliases once a pixel covers
    // more than a cell; the box mean does not.
    let shade = |v: f64| b" .:-=+*#%@"[((v * 0.5 + 0.5).clamp(0.0, 0.999) * 10.0) as usize] as char;
    let (mut sampled, mut filtered) = (String::new(), String::new());
    for px in 0..72 {
        let (x0, x1) = (f64::from(px).powf(1.6), f64::from(px + 1).powf(1.6));
        sampled.push(shade(n.noise2([0.5 * (x0 + x1), 0.37])));
        filtered.push(shade(n.inoise2([x0, 0.37], [x1, 0.37])));
    }
    println!("\npoint-sampled: {sampled}\nbox-filtered:  {filtered}");
}
