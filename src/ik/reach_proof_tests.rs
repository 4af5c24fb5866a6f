use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector3;
use proptest::prelude::*;

use super::*;
use crate::ik::solver::{IkOptions, solve};
use crate::rig::{JOINTS, JointVector, Side, paper_rig};

fn hole_at(boom: &Boom, q: &JointVector) -> Task {
    let feed = boom.feed_in_base(q);
    let axis = feed.rotation.matrix().column(2).into_owned();
    Task::hole(feed.translation.vector, axis)
}

fn in_bounds(b: &Bounds, unit: &[f64; JOINTS]) -> JointVector {
    std::array::from_fn(|i| b.lo[i] + unit[i] * (b.hi[i] - b.lo[i]))
}

#[test]
fn sine_range_finds_the_extremes_inside() {
    let close =
        |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12;
    assert!(close(sine_range(0.0, 0.5), [0.0, 0.5_f64.sin()]));
    assert!(close(sine_range(1.0, 2.0), [1.0_f64.sin(), 1.0]));
    assert!(close(sine_range(-2.0, -1.0), [-1.0, (-1.0_f64).sin()]));
    assert!(close(
        sine_range(FRAC_PI_2 + 2.0 * PI - 0.1, FRAC_PI_2 + 2.0 * PI + 0.1),
        [(FRAC_PI_2 + 0.1).sin(), 1.0]
    ));
    assert!(close(sine_range(0.0, 2.0 * PI), [-1.0, 1.0]));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Soundness: a task that some joint vector inside the bounds meets (the bit and axis of
    /// that vector, or a ball holding its bit) is never proved out of reach.
    #[test]
    fn never_proves_a_reachable_task_out_of_reach(
        unit in prop::array::uniform6(0.0..=1.0f64),
        right in any::<bool>(),
        margin_deg in prop_oneof![Just(0.0), Just(0.5), 0.0..3.0f64],
        offset in prop::array::uniform3(-1.0..=1.0f64),
        radius_mm in prop_oneof![Just(0.0), 0.0..300.0f64],
    ) {
        let rig = paper_rig();
        let boom = rig.boom(if right { Side::Right } else { Side::Left });
        let bounds = Bounds::new(boom, margin_deg.to_radians(), 5.0 * margin_deg);
        let q = in_bounds(&bounds, &unit);
        let mut task = hole_at(boom, &q);
        prop_assert!(!out_of_reach(boom, &bounds, &task, 0.0, 0.0));
        // The bit anywhere in a ball of the radius around the centre.
        let shift = Vector3::from(offset);
        let shift = if shift.norm() > 1.0 { shift / shift.norm() } else { shift };
        task.bit.centre += shift * radius_mm;
        task.bit.radius_mm = radius_mm;
        prop_assert!(!out_of_reach(boom, &bounds, &task, 0.0, 0.0));
    }
}

/// The windows' edges: every joint at its bounds or the middle, and the feed swing also
/// where sin θ₅ peaks (f's largest value), with the feed at either end.
#[test]
fn the_edges_of_the_bounds_stay_reachable() {
    let rig = paper_rig();
    for boom in [&rig.left, &rig.right] {
        let bounds = Bounds::new(boom, 0.0, 0.0);
        let peak = ((FRAC_PI_2 - bounds.lo[4]) / (bounds.hi[4] - bounds.lo[4])).clamp(0.0, 1.0);
        let mut looked = 0;
        for k in 0..3usize.pow(4) * 4 * 2 {
            let level = |i: usize| [0.0, 0.5, 1.0][(k / 3usize.pow(i as u32)) % 3];
            let swing = [0.0, 0.5, 1.0, peak][(k / 81) % 4];
            let feed = [0.0, 1.0][k / 324];
            let unit = [level(0), level(1), level(2), level(3), swing, feed];
            let task = hole_at(boom, &in_bounds(&bounds, &unit));
            assert!(!out_of_reach(boom, &bounds, &task, 0.0, 0.0), "{unit:?}");
            looked += 1;
        }
        assert_eq!(looked, 648);
    }
}

#[test]
fn a_collar_beyond_the_feed_is_proved_out_of_reach_and_the_solver_agrees() {
    let rig = paper_rig();
    for boom in [&rig.left, &rig.right] {
        let bounds = Bounds::new(boom, 0.0, 0.0);
        // The reference bit is at (4653, 0, 476) with the feed at its shortest, 1739 mm, and
        // the feed runs 1300 mm further: straight ahead at 6100 mm is out of reach, as are a
        // collar at the base and one far to the side.
        for collar in [
            Vector3::new(6100.0, 0.0, 476.0),
            Vector3::new(200.0, 0.0, 0.0),
            Vector3::new(1000.0, 6000.0, 0.0),
        ] {
            let task = Task::hole(collar, Vector3::x());
            assert!(out_of_reach(boom, &bounds, &task, 1e-4, 1e-8), "{collar}");
            let all = solve(boom, &task, None, &IkOptions::default());
            assert!(!all.solved && !all.proven_out_of_reach);
            let quick = solve(
                boom,
                &task,
                None,
                &IkOptions {
                    prove_out_of_reach: true,
                    ..IkOptions::default()
                },
            );
            assert!(!quick.solved && quick.proven_out_of_reach && quick.seeds_tried == 1);
        }
        // A reachable one is solved the same with the proof allowed.
        let task = hole_at(boom, &boom.mid_range());
        let with = IkOptions {
            prove_out_of_reach: true,
            ..IkOptions::default()
        };
        let (a, b) = (
            solve(boom, &task, None, &IkOptions::default()),
            solve(boom, &task, None, &with),
        );
        assert!(a.solved && a == b);
    }
}

#[test]
fn another_structure_proves_nothing() {
    let rig = paper_rig();
    let task = Task::hole(Vector3::new(9000.0, 0.0, 476.0), Vector3::x());
    let mut boom = rig.right.clone();
    let bounds = Bounds::new(&boom, 0.0, 0.0);
    assert!(out_of_reach(&boom, &bounds, &task, 0.0, 0.0));
    // An offset between the boom tip and the wrist joint.
    boom.joints[3].a_prev = 10.0;
    assert!(!out_of_reach(&boom, &bounds, &task, 0.0, 0.0));
    // A prismatic boom extension.
    let mut boom = rig.right.clone();
    boom.joints[2].kind = JointKind::Prismatic { theta: 0.0 };
    assert!(!out_of_reach(&boom, &bounds, &task, 0.0, 0.0));
}
