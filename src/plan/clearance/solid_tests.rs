//! Hand-placed solids with distances known in closed form.

use nalgebra::{Translation3, UnitQuaternion, Vector3};
use parry3d_f64::math::Vector;
use parry3d_f64::query;
use parry3d_f64::shape::{Cuboid, HalfSpace, SupportMap};

use super::*;
use crate::plan::clearance::name::SolidName;

const N: SolidName = SolidName::Carriage;

fn boxed(centre: Vector3<f64>, half: Vector3<f64>) -> Solid {
    Solid::cuboid(N, &Pose::translation(centre.x, centre.y, centre.z), half)
}

#[test]
fn parallel_capsules_at_known_offset() {
    // Two capsules along X, 1000 mm apart in Y, radii 150 and 100: gap 750.
    let a = Solid::capsule(N, Vector3::zeros(), Vector3::new(2000.0, 0.0, 0.0), 150.0);
    let b = Solid::capsule(
        N,
        Vector3::new(500.0, 1000.0, 0.0),
        Vector3::new(3000.0, 1000.0, 0.0),
        100.0,
    );
    assert!((a.signed_distance(&b) - 750.0).abs() < 1e-9);
    assert!((b.signed_distance(&a) - 750.0).abs() < 1e-9);
}

#[test]
fn skew_capsules_end_to_end_and_overlapping() {
    // End caps facing each other along X: centres 3000 apart, radii 150 + 150.
    let a = Solid::capsule(N, Vector3::zeros(), Vector3::new(1000.0, 0.0, 0.0), 150.0);
    let b = Solid::capsule(
        N,
        Vector3::new(4000.0, 0.0, 0.0),
        Vector3::new(4000.0, 0.0, 1000.0),
        150.0,
    );
    assert!((a.signed_distance(&b) - 2700.0).abs() < 1e-9);
    // Crossing axes: the capsules overlap by both radii.
    let c = Solid::capsule(
        N,
        Vector3::new(500.0, -500.0, 0.0),
        Vector3::new(500.0, 500.0, 0.0),
        100.0,
    );
    assert!((a.signed_distance(&c) + 250.0).abs() < 1e-9);
}

#[test]
fn box_and_capsule_at_known_offset() {
    // A 1000-mm cube centred at the origin and a capsule along Z at x = 800: gap 300 − 100.
    let cube = boxed(Vector3::zeros(), Vector3::repeat(500.0));
    let cap = Solid::capsule(
        N,
        Vector3::new(800.0, 0.0, -2000.0),
        Vector3::new(800.0, 0.0, 2000.0),
        100.0,
    );
    assert!((cube.signed_distance(&cap) - 200.0).abs() < 1e-9);
    assert!((cap.signed_distance(&cube) - 200.0).abs() < 1e-9);
}

#[test]
fn distance_upto_skips_the_depth_only_below_the_breach() {
    // Boxes overlapping by 100 mm: the exact signed distance is −100; asked only whether
    // they are closer than 10 mm, the query may answer 0 (cores touching), which is below
    // 10 and no lower than −100; asked about −200 mm, it must measure the depth.
    let a = boxed(Vector3::zeros(), Vector3::repeat(500.0));
    let d = boxed(Vector3::new(900.0, 0.0, 0.0), Vector3::repeat(500.0));
    assert_eq!(a.signed_distance_upto(&d, 10.0), 0.0);
    assert!((a.signed_distance_upto(&d, -200.0) + 100.0).abs() < 1e-9);
    // A capsule whose axis enters the box: −(its radius) in place of minus the depth.
    let cap = Solid::capsule(
        N,
        Vector3::new(400.0, 0.0, -2000.0),
        Vector3::new(400.0, 0.0, 2000.0),
        100.0,
    );
    assert_eq!(a.signed_distance_upto(&cap, 0.0), -100.0);
    assert!((a.signed_distance(&cap) + 200.0).abs() < 1e-9);
    assert!((a.signed_distance_upto(&cap, -300.0) + 200.0).abs() < 1e-9);
    // Apart: exact whatever the breach.
    let far = boxed(Vector3::new(2000.0, 0.0, 0.0), Vector3::repeat(500.0));
    assert!((a.signed_distance_upto(&far, 1e6) - 1000.0).abs() < 1e-9);
}

#[test]
fn boxes_apart_rotated_and_overlapping() {
    let a = boxed(Vector3::zeros(), Vector3::repeat(500.0));
    let b = boxed(
        Vector3::new(2000.0, 0.0, 0.0),
        Vector3::new(500.0, 200.0, 200.0),
    );
    assert!((a.signed_distance(&b) - 1000.0).abs() < 1e-9);
    // Turned 45° about Z: its nearest edge is half the diagonal, 500·√2, from its centre.
    let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_4);
    let pose = Pose::from_parts(
        Translation3::new(2000.0, 0.0, 0.0),
        turn.to_rotation_matrix(),
    );
    let c = Solid::cuboid(N, &pose, Vector3::repeat(500.0));
    let expected = 2000.0 - 500.0 - 500.0 * std::f64::consts::SQRT_2;
    assert!((a.signed_distance(&c) - expected).abs() < 1e-9);
    // Overlapping by 100 mm along X: the signed distance is minus the depth.
    let d = boxed(Vector3::new(900.0, 0.0, 0.0), Vector3::repeat(500.0));
    assert!(
        (a.signed_distance(&d) + 100.0).abs() < 1e-9,
        "{}",
        a.signed_distance(&d)
    );
}

#[test]
fn box_support_against_a_half_space_matches_parry() {
    // Half-space y ≤ 0 (parry: outward normal +Y); a cube resting 300 mm above it, turned.
    let turn = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.3);
    let pose = Pose::from_parts(
        Translation3::new(0.0, 1000.0, 0.0),
        turn.to_rotation_matrix(),
    );
    let cube = Solid::cuboid(N, &pose, Vector3::repeat(500.0));
    // Lowest point of the turned cube: 1000 − 500 (cos 0.3 + sin 0.3).
    let expected = 1000.0 - 500.0 * (0.3f64.cos() + 0.3f64.sin());
    let down = Vector::new(0.0, -1.0, 0.0);
    let ours = -cube.support(down);
    assert!((ours - expected).abs() < 1e-9);
    let theirs = Cuboid::new(Vector::splat(500.0)).support_point(&parry_pose(&pose), down);
    assert!((ours + down.dot(theirs)).abs() < 1e-9);
    let parry = query::distance(
        &ParryPose::IDENTITY,
        &HalfSpace::new(Vector::Y),
        &parry_pose(&pose),
        &Cuboid::new(Vector::splat(500.0)),
    )
    .map(|d| d.distance);
    assert!(
        matches!(parry, Ok(d) if (d - expected).abs() < 1e-9),
        "{parry:?}"
    );
}

#[test]
fn bounding_capsules_never_exceed_the_distance() {
    let a = boxed(Vector3::zeros(), Vector3::repeat(500.0));
    let b = Solid::capsule(
        N,
        Vector3::new(700.0, 700.0, 0.0),
        Vector3::new(1500.0, 2000.0, 300.0),
        120.0,
    );
    assert!(a.distance_lower_bound(&b) <= a.signed_distance(&b));
    // A long box against another: the bound is the gap less the cross-section half-diagonals
    // (and the allowance for rounding).
    let long = boxed(Vector3::zeros(), Vector3::new(2000.0, 150.0, 125.0));
    let other = boxed(
        Vector3::new(0.0, 1000.0, 0.0),
        Vector3::new(2000.0, 150.0, 125.0),
    );
    let lower = long.distance_lower_bound(&other);
    let expected =
        1000.0 - 2.0 * 150f64.hypot(125.0) - crate::plan::clearance::segment::ROUNDING_MM;
    assert!((lower - expected).abs() < 1e-9);
    assert!(lower <= long.signed_distance(&other));
}

#[test]
fn pose_conversion_keeps_the_rotation() {
    let turn = UnitQuaternion::from_euler_angles(0.4, -1.1, 2.5);
    let pose = Pose::from_parts(Translation3::new(1.0, 2.0, 3.0), turn.to_rotation_matrix());
    let p = parry_pose(&pose);
    let x = Vector3::new(0.3, -0.7, 1.9);
    let ours = pose * nalgebra::Point3::from(x);
    let theirs = p.transform_point(vector(&x));
    assert!((ours.coords - Vector3::new(theirs.x, theirs.y, theirs.z)).norm() < 1e-12);
}

/// A capsule walked past a turned box in small steps, each GJK started from the last one's
/// separating direction: the same distances as a cold start to well inside the
/// certificates' 1e-3 mm, and with no start given exactly the cold query.
#[test]
fn warm_started_distances_match_the_cold_ones() {
    let turn = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.7);
    let pose = Pose::from_parts(Translation3::new(100.0, -50.0, 20.0), turn.into());
    let feed = Solid::cuboid(N, &pose, Vector3::new(2000.0, 150.0, 125.0));
    let mut toward = None;
    let mut warm_runs = 0;
    for k in 0..400 {
        let s = f64::from(k) / 400.0;
        let a = Vector3::new(-2500.0 + 5000.0 * s, 600.0 - 900.0 * s, 300.0);
        let arm = Solid::capsule(N, a, a + Vector3::new(300.0, 2000.0, -400.0), 80.0);
        let cold = arm.signed_distance_upto(&feed, 0.0);
        assert_eq!(cold, arm.signed_distance_upto_from(&feed, 0.0, None).0);
        let (warm, dir) = arm.signed_distance_upto_from(&feed, 0.0, toward);
        assert!(
            (warm - cold).abs() < 1e-6,
            "step {k}: {warm} against {cold}"
        );
        warm_runs += usize::from(toward.is_some());
        toward = dir.or(toward);
    }
    assert!(warm_runs > 300, "{warm_runs}");
}
