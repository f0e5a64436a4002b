//! The Figure 1 renderer (`examples/figure1`) at a tiny size: every method gives finite values
//! within the fBm bound, and the footprint means are closer to the supersampled truth than
//! point sampling and than 4×4 supersampling, by the margins the full-size figure shows, with
//! the default camera and turned by 30°.

#[path = "../../examples/figure1/render.rs"]
#[allow(dead_code)] // the display mapping is only used by the example
mod render;

use render::{Scene, rmse};

#[test]
fn tiny_render_ranks_the_methods() {
    for yaw in [0.0, 30.0] {
        let scene = Scene::with_yaw(48, 30, yaw);
        let (point, inoise, ss4) = (scene.point(), scene.inoise(), scene.supersampled(4, 4, 4));
        let truth = scene.supersampled_parallel(24, 24, 32, 2, &|_| {});
        for img in [&point, &inoise, &ss4, &truth] {
            assert_eq!(img.values.len(), 48 * 30);
            assert!(img.values.iter().all(|v| v.is_finite() && v.abs() <= 2.0 * inoise::BOUND_2D));
            assert!(
                img.ground.iter().filter(|g| **g).count() > 48 * 20,
                "the ground fills most of the frame"
            );
        }
        let (p, i, s4) = (rmse(&point, &truth), rmse(&inoise, &truth), rmse(&ss4, &truth));
        eprintln!("tiny render, yaw {yaw}: point RMSE {p:.4}, inoise RMSE {i:.4}, 4×4 RMSE {s4:.4}");
        assert!(i < p / 3.0, "yaw {yaw}: inoise RMSE {i} not well below point sampling's {p}");
        assert!(i <= 0.5 * s4, "yaw {yaw}: inoise RMSE {i} above half of 4×4 supersampling's {s4}");
    }
}
