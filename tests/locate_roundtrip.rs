//! Pose → aim → locate round trips: ideal readings made by aiming from a known carriage
//! pose must give that pose back, exactly, by the dual and fused methods, at any muck height
//! (including scenes where the paper's lower-root rule fails).

mod common;

use common::{Scene, carriage_in_face, ideal_readings};
use jumbo::face::Face;
use jumbo::locate::contact::bit_contacts_in_face;
use jumbo::locate::{FusedOptions, Inputs, Location, Method, RootRule, locate};
use jumbo::rig::{Side, paper_rig};
use jumbo::site::paper_site;
use nalgebra::{Point3, Translation3};
use proptest::prelude::*;

fn check(
    loc: &Location,
    truth: &jumbo::kinematics::Pose,
    s: &Scene,
    h: f64,
) -> Result<(), TestCaseError> {
    let pose = loc.carriage_in_face.expect("pose");
    let dt = (pose.translation.vector - truth.translation.vector).norm();
    let dr = jumbo::locate::attitude::angle_between(&pose.rotation, &truth.rotation).to_degrees();
    prop_assert!(dt < 1e-6, "{}: translation off by {dt} mm", loc.method);
    prop_assert!(dr < 1e-6, "{}: rotation off by {dr} deg", loc.method);
    prop_assert!((loc.e.unwrap() - s.offset_mm).abs() < 1e-6);
    prop_assert!((loc.h.unwrap() - (truth.translation.vector.y - h)).abs() < 1e-6);
    prop_assert!(
        (loc.left_ahead.unwrap() - s.left_ahead_mm).abs() < 1e-6,
        "{}: left_ahead {} vs {}",
        loc.method,
        loc.left_ahead.unwrap(),
        s.left_ahead_mm
    );
    Ok(())
}

fn scene() -> impl Strategy<Value = Scene> {
    (
        0.0..800.0f64,
        -300.0..300.0f64,
        4800.0..5500.0f64,
        -5.0..5.0f64,
        -5.0..5.0f64,
        -5.0..5.0f64,
        -200.0..200.0f64,
    )
        .prop_map(
            |(muck_mm, offset_mm, distance_mm, roll_deg, pitch_deg, yaw_deg, left_ahead_mm)| {
                Scene {
                    muck_mm,
                    offset_mm,
                    distance_mm,
                    roll_deg,
                    pitch_deg,
                    yaw_deg,
                    left_ahead_mm,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]

    #[test]
    fn dual_and_fused_recover_the_true_pose(s in scene()) {
        let rig = paper_rig();
        let site = paper_site();
        let readings = ideal_readings(&rig, &site, &s);
        // A scene the booms cannot align in (too far from the face, say) is no test of locate.
        prop_assume!(readings.is_ok(), "unalignable scene: {:?}", readings.err());
        let (left, right) = readings.map_err(TestCaseError::fail)?;
        let inputs = Inputs { rig: &rig, site: &site, left: Some(left), right: Some(right), survey: None };
        let truth = carriage_in_face(&rig, &s);
        for m in [Method::Dual(RootRule::Agreement), Method::Fused(FusedOptions::default())] {
            let loc = locate(&inputs, &m).map_err(|e| TestCaseError::fail(e.to_string()))?;
            // On the line through the lasers the two roots meet and the triangle amplifies
            // the readings' last-digit errors by L / h; there the dual method cannot be
            // exact in floating point, and its report says so. Fused has no such line.
            if let Some(d) = &loc.dual && d.amplification > 200.0 {
                continue;
            }
            check(&loc, &truth, &s, rig.carriage_height)?;
            // The plan's face is the plane through the two bit contacts as located. Carried
            // into the true face frame by truth · located⁻¹ (what the rig does with a plan),
            // every point of it lies on the true face: the plane through the bits where they
            // truly touch it (the scene aims each bit at its side's face depth).
            let alignment = [
                rig.left.joints_from_readings(&left).map_err(|e| TestCaseError::fail(e.to_string()))?,
                rig.right.joints_from_readings(&right).map_err(|e| TestCaseError::fail(e.to_string()))?,
            ];
            let [a, b] = bit_contacts_in_face(&rig, &loc, &alignment)
                .ok_or_else(|| TestCaseError::fail("no bit contacts"))?;
            let planned = Face::through_points(a, b);
            let true_bits = Side::BOTH.map(|side| {
                let k = usize::from(side == Side::Right);
                let boom = rig.boom(side);
                (truth * Translation3::from(boom.base_in_carriage) * boom.feed_in_base(&alignment[k]) * Point3::origin()).coords
            });
            let face = Face::through_points(true_bits[0], true_bits[1]);
            let located = loc.carriage_in_face.ok_or_else(|| TestCaseError::fail("no pose"))?;
            let to_true = truth * located.inverse();
            for x in [-2000.0, 0.0, 2000.0] {
                for y in [500.0, 1800.0, 3000.0] {
                    let p = to_true * Point3::new(x, y, planned.z_at(x));
                    let off = p.z - face.z_at(p.x);
                    prop_assert!(off.abs() < 0.05, "{}: ({x}, {y}) of the plan's face is {off} mm off the true face", loc.method);
                }
            }
        }
    }
}

/// Regression (proptest found it): O_C 0.3 mm from the line through the lasers. The dual
/// method warns about the degenerate triangle; fused still recovers the pose exactly.
#[test]
fn near_the_laser_line_fused_is_exact_and_dual_warns() {
    let rig = paper_rig();
    let site = paper_site();
    let s = Scene {
        muck_mm: 602.5736071495814,
        offset_mm: 162.15240683457512,
        distance_mm: 5255.070479746455,
        roll_deg: 0.0,
        pitch_deg: 0.0,
        yaw_deg: 0.0,
        left_ahead_mm: 0.0,
    };
    let (left, right) = ideal_readings(&rig, &site, &s).unwrap();
    let inputs = Inputs {
        rig: &rig,
        site: &site,
        left: Some(left),
        right: Some(right),
        survey: None,
    };
    let truth = carriage_in_face(&rig, &s);
    let dual = locate(&inputs, &Method::Dual(RootRule::Agreement)).unwrap();
    let d = dual.dual.unwrap();
    assert!(d.line_distance < 1.0 && d.amplification > 1000.0, "{d:?}");
    let fused = locate(&inputs, &Method::Fused(FusedOptions::default())).unwrap();
    check(&fused, &truth, &s, rig.carriage_height).unwrap();
}
