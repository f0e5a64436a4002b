//! glam vectors go straight in through `Into<[T; N]>`.

use glam::{DVec2, DVec3, DVec4, Vec2, Vec3};
use inoise::Perlin;

#[test]
fn glam_vectors_are_accepted_and_agree_with_arrays() {
    let n = Perlin::improved();
    assert_eq!(n.noise3(Vec3::new(0.5, 0.5, 0.5)), -0.25f32);
    assert_eq!(n.noise3(DVec3::new(3.25, 1.5, -7.75)), n.noise3([3.25, 1.5, -7.75]));
    assert_eq!(n.noise4(DVec4::splat(0.3)), n.noise4([0.3f64; 4]));
    assert_eq!(n.inoise2(Vec2::new(0.1, 0.2), Vec2::new(0.6, 0.9)), n.inoise2([0.1f32, 0.2], [0.6, 0.9]));
    assert_eq!(n.inoise2(DVec2::ZERO, DVec2::ONE), n.inoise2([0.0f64, 0.0], [1.0, 1.0]));
}
