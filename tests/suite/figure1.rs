//! The Figure 1 renderer (`examples/figure1`) at a tiny size: every method gives finite values
//! within the fBm bound, and box filtering is closer to the supersampled truth than point
//! sampling, by the margin the full-size figure shows.

#[path = "../../examples/figure1/render.rs"]
#[allow(dead_code)] // the display mapping is only used by the example
mod render;

use render::{Scene, rmse};

#[test]
fn tiny_render_ranks_the_methods() {
    let scene = Scene::new(48, 30);
    let (point, inoise, ss4) = (scene.point(), scene.inoise(), scene.supersampled(4, 4, 4));
    let truth = scene.supersampled_parallel(24, 24, 32, 2, &|_| {});
    for img in [&point, &inoise, &ss4, &truth] {
        assert_eq!(img.values.len(), 48 * 30);
        assert!(img.values.iter().all(|v| v.is_finite() && v.abs() <= 2.0 * inoise::BOUND_2D));
        assert!(img.ground.iter().filter(|g| **g).count() > 48 * 20, "the ground fills most of the frame");
    }
    let (p, i) = (rmse(&point, &truth), rmse(&inoise, &truth));
    eprintln!("tiny render: point RMSE {p:.4}, inoise RMSE {i:.4}, 4×4 RMSE {:.4}", rmse(&ss4, &truth));
    assert!(i < p / 3.0, "inoise RMSE {i} not well below point sampling's {p}");
}
