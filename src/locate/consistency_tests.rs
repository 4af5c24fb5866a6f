use nalgebra::{Matrix3, Rotation3, Translation3, Vector2, Vector3};
use proptest::prelude::*;

use super::*;
use crate::kinematics::Pose;
use crate::locate::{Method, locate};
use crate::obs::paper_observation;
use crate::rig::paper_rig;
use crate::site::paper_site;
use crate::whatif::sensors::{AlignmentHabit, ideal_readings};

fn paper_inputs<'a>(rig: &'a crate::rig::Rig, site: &'a crate::site::Site) -> Inputs<'a> {
    let obs = paper_observation();
    Inputs {
        rig,
        site,
        left: obs.left_readings(),
        right: obs.right_readings(),
        survey: None,
    }
}

fn codes(c: &[ReadingConcern]) -> Vec<&'static str> {
    c.iter().map(ReadingConcern::code).collect()
}

#[test]
fn the_papers_readings_disagree_by_8_deg_and_misfit_the_fused_fit() {
    let (rig, site) = (paper_rig(), paper_site());
    let inputs = paper_inputs(&rig, &site);
    for method in [
        Method::Dual(RootRule::Agreement),
        Method::Fused(FusedOptions::default()),
    ] {
        let loc = locate(&inputs, &method).expect("the paper's readings locate");
        let concerns = assess(&inputs, &loc);
        assert_eq!(
            codes(&concerns),
            [INCONSISTENT_READINGS, INCONSISTENT_READINGS],
            "{}: {concerns:?}",
            loc.method
        );
        let ReadingConcern::SidesDisagree {
            disagreement_deg, ..
        } = concerns[0]
        else {
            panic!("{concerns:?}");
        };
        assert!((disagreement_deg - 8.4).abs() < 0.05, "{disagreement_deg}");
        let ReadingConcern::FitInconsistent { max_normalized, .. } = concerns[1] else {
            panic!("{concerns:?}");
        };
        assert!(max_normalized > 50.0, "{max_normalized}");
    }
}

#[test]
fn the_messages_carry_the_numbers_and_the_thresholds() {
    let (rig, site) = (paper_rig(), paper_site());
    let inputs = paper_inputs(&rig, &site);
    let loc = locate(&inputs, &Method::Dual(RootRule::Agreement)).expect("locates");
    let f = findings(&inputs, &loc);
    assert!(
        f[0].message
            .contains("8.4 deg apart (more than 4.2 deg, the most sensor noise gives at the triangle's amplification of 8.4x)"),
        "{}",
        f[0].message
    );
    assert!(
        f[1].message.contains("tolerance 3.0 sigma"),
        "{}",
        f[1].message
    );
    assert!(f.iter().all(|f| f.code == INCONSISTENT_READINGS));
}

#[test]
fn one_boom_alone_cannot_be_cross_checked() {
    let (rig, site) = (paper_rig(), paper_site());
    let mut inputs = paper_inputs(&rig, &site);
    inputs.right = None;
    let loc = locate(
        &inputs,
        &Method::Single(
            crate::rig::Side::Left,
            crate::locate::ThetaSource::Assumed(0.0),
        ),
    )
    .expect("locates");
    assert_eq!(assess(&inputs, &loc), []);
}

fn details(disagreement_deg: f64, amplification: f64) -> DualDetails {
    DualDetails {
        rule: RootRule::Agreement,
        took_lower: true,
        disagreement: disagreement_deg.to_radians(),
        other_disagreement: 20_f64.to_radians(),
        other_root: Vector2::zeros(),
        line_distance: 1700.0 / amplification,
        amplification,
    }
}

#[test]
fn each_dual_threshold_is_strict_and_nan_is_a_concern() {
    assert_eq!(sides_concern(&details(2.5, 1.0)), None);
    assert!(sides_concern(&details(2.51, 1.0)).is_some());
    assert!(sides_concern(&details(f64::NAN, 1.0)).is_some());
    // Twice the reference amplification allows twice the disagreement.
    assert_eq!(sides_concern(&details(5.0, 10.0)), None);
    assert!(sides_concern(&details(5.01, 10.0)).is_some());
    assert_eq!(conditioning_concern(&details(0.0, MAX_AMPLIFICATION)), None);
    let c = conditioning_concern(&details(0.0, 2.0 * MAX_AMPLIFICATION)).expect("raised");
    assert_eq!(c.code(), ILL_CONDITIONED_TRIANGLE);
    assert!(
        c.to_string()
            .contains("amplifies reading errors 40x (more than 20x)"),
        "{c}"
    );
}

#[test]
fn the_wrong_root_of_the_papers_rule_is_not_blamed_on_the_readings() {
    let mut d = details(22.7, 1.0);
    d.other_disagreement = 0.1_f64.to_radians();
    assert_eq!(sides_concern(&d), None);
}

/// T_C^G: X_C forward (Z_G), Y_C left (X_G), Z_C up (Y_G), then yaw, pitch, roll in {G}.
fn carriage_in_face(muck_mm: f64, offset_mm: f64, distance_mm: f64, rpy_deg: [f64; 3]) -> Pose {
    let level =
        Rotation3::from_matrix_unchecked(Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0));
    let [roll, pitch, yaw] = rpy_deg.map(f64::to_radians);
    let rot = Rotation3::from_axis_angle(&Vector3::y_axis(), yaw)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), pitch)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), roll)
        * level;
    let h = paper_rig().carriage_height;
    Pose::from_parts(Translation3::new(offset_mm, h + muck_mm, -distance_mm), rot)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]

    /// Readings made by aiming both booms from a true pose agree exactly, whatever the pose,
    /// the method or the triangle's shape (muck up to 800 mm crosses the laser line).
    #[test]
    fn exact_readings_are_never_inconsistent(
        muck_mm in 0.0..800.0f64,
        offset_mm in -300.0..300.0f64,
        distance_mm in 4800.0..5500.0f64,
        roll in -5.0..5.0f64,
        pitch in -5.0..5.0f64,
        yaw in -5.0..5.0f64,
        left_ahead_mm in -200.0..200.0f64,
    ) {
        let (rig, site) = (paper_rig(), paper_site());
        let truth = carriage_in_face(muck_mm, offset_mm, distance_mm, [roll, pitch, yaw]);
        let habit = AlignmentHabit::paper(&rig);
        let readings = ideal_readings(&rig, &site, &truth, left_ahead_mm, &habit);
        prop_assume!(readings.is_ok(), "unalignable scene");
        let [left, right] = readings.map_err(|e| TestCaseError::fail(e.to_string()))?;
        let inputs = Inputs { rig: &rig, site: &site, left: Some(left), right: Some(right), survey: None };
        for method in [Method::Dual(RootRule::Agreement), Method::Fused(FusedOptions::default())] {
            let loc = locate(&inputs, &method).map_err(|e| TestCaseError::fail(e.to_string()))?;
            for c in assess(&inputs, &loc) {
                prop_assert_ne!(c.code(), INCONSISTENT_READINGS, "{}: {}", loc.method, c);
            }
        }
    }
}
