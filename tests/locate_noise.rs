//! Locate under sensor noise, and the root rule at high muck.
//!
//! - The paper's lower-root rule fails in some random scenes; the agreement rule never does.
//! - With 0.05° per encoder and 1 mm on the feed, dual and fused both stay near the truth,
//!   and fused places face points better. The comparison is printed (`--nocapture`). The
//!   face-point error is where a hole planned at a face point (the two laser points, a
//!   floor and a roof point) really lands: |T_true · T_est⁻¹ · X − X|.

mod common;

use common::{SplitMix, carriage_in_face, ideal_readings};
use jumbo::locate::attitude::angle_between;
use jumbo::locate::{FusedOptions, Inputs, Method, RootRule, locate};
use jumbo::rig::paper_rig;
use jumbo::site::paper_site;

#[test]
fn lower_root_rule_fails_at_high_muck_and_agreement_never_does() {
    let rig = paper_rig();
    let site = paper_site();
    let mut rng = SplitMix(2019);
    let (mut scenes, mut lower_wrong) = (0, 0);
    while scenes < 60 {
        let s = rng.scene();
        let Ok((left, right)) = ideal_readings(&rig, &site, &s) else {
            continue;
        };
        scenes += 1;
        let truth = carriage_in_face(&rig, &s);
        let inputs = Inputs {
            rig: &rig,
            site: &site,
            left: Some(left),
            right: Some(right),
            survey: None,
        };
        let agree = locate(&inputs, &Method::Dual(RootRule::Agreement)).unwrap();
        let lower = locate(&inputs, &Method::Dual(RootRule::Lower)).unwrap();
        let err = |l: &jumbo::locate::Location| {
            (l.carriage_in_face.unwrap().translation.vector - truth.translation.vector).norm()
        };
        assert!(err(&agree) < 1e-6, "agreement rule wrong in {s:?}");
        if err(&lower) > 1.0 {
            lower_wrong += 1;
            // The paper's rule only goes wrong when O_C sits above the line through the lasers.
            assert!(
                truth.translation.vector.y > 1800.0,
                "lower root wrong at low muck: {s:?}"
            );
        }
    }
    println!("lower-root rule wrong in {lower_wrong} of {scenes} scenes");
    assert!(
        lower_wrong > 0,
        "the sweep should include scenes that defeat the paper's rule"
    );
}

fn noisy(readings: [f64; 6], rng: &mut SplitMix, enc_deg: f64, feed_mm: f64) -> [f64; 6] {
    std::array::from_fn(|i| readings[i] + rng.normal() * if i < 5 { enc_deg } else { feed_mm })
}

#[test]
fn noisy_readings_dual_versus_fused() {
    let rig = paper_rig();
    let site = paper_site();
    let mut rng = SplitMix(7);
    let mut stats = [[0.0f64; 4]; 2]; // per method: face-point error, rotation error (deg), |ΔH|, |Δt|
    let mut worst = [[0.0f64; 2]; 2];
    let mut n = 0;
    while n < 200 {
        let s = rng.scene();
        let Ok((left, right)) = ideal_readings(&rig, &site, &s) else {
            continue;
        };
        let truth = carriage_in_face(&rig, &s);
        let inputs = Inputs {
            rig: &rig,
            site: &site,
            left: Some(noisy(left, &mut rng, 0.05, 1.0)),
            right: Some(noisy(right, &mut rng, 0.05, 1.0)),
            survey: None,
        };
        let methods = [
            Method::Dual(RootRule::Agreement),
            Method::Fused(FusedOptions::default()),
        ];
        let mut ok = true;
        let mut row = [[0.0; 4]; 2];
        for (k, m) in methods.iter().enumerate() {
            match locate(&inputs, m) {
                Ok(loc) => {
                    let p = loc.carriage_in_face.unwrap();
                    let face = |x: f64, y: f64| {
                        let pt = nalgebra::Point3::new(x, y, 0.0);
                        (truth * (p.inverse() * pt) - pt).norm()
                    };
                    let face_err = (face(1645.0, 1875.0)
                        + face(-1580.0, 1840.0)
                        + face(0.0, 300.0)
                        + face(0.0, 3300.0))
                        / 4.0;
                    row[k] = [
                        face_err,
                        angle_between(&p.rotation, &truth.rotation).to_degrees(),
                        (loc.h.unwrap() - s.muck_mm).abs(),
                        (p.translation.vector - truth.translation.vector).norm(),
                    ];
                }
                Err(_) => ok = false,
            }
        }
        if !ok {
            continue;
        }
        n += 1;
        for k in 0..2 {
            for j in 0..4 {
                stats[k][j] += row[k][j];
            }
            worst[k][0] = worst[k][0].max(row[k][0]);
            worst[k][1] = worst[k][1].max(row[k][1]);
        }
    }
    let mean = |k: usize, j: usize| stats[k][j] / n as f64;
    for (k, name) in ["dual", "fused"].iter().enumerate() {
        println!(
            "{name:5}: face-point error mean {:.2} mm (max {:.2}); rotation error mean {:.4} deg (max {:.4}); |ΔH| mean {:.2} mm; |Δt| mean {:.2} mm; {n} scenes",
            mean(k, 0),
            worst[k][0],
            mean(k, 1),
            worst[k][1],
            mean(k, 2),
            mean(k, 3)
        );
    }
    // Both stay in the centimetre class at this noise level, and the fused fit, which uses
    // all ten conditions, places face points clearly better than the triangle.
    for k in 0..2 {
        assert!(
            mean(k, 0) < 30.0 && mean(k, 1) < 0.5,
            "method {k} error too large"
        );
    }
    assert!(
        mean(1, 0) < 0.7 * mean(0, 0),
        "fused should beat dual on face-point error"
    );
    assert!(
        mean(1, 2) < mean(0, 2),
        "fused should beat dual on muck height"
    );
}
