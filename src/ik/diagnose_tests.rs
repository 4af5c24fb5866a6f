use nalgebra::Vector3;

use super::*;
use crate::ik::solver::solve;
use crate::rig::paper_rig;

/// Straight ahead of the right boom's reference position the bit sits at x = 4653 mm with
/// the feed at its minimum, 1739 mm; every further millimetre along x is one of d6.
const AHEAD_AT_MIN_FEED_MM: f64 = 4653.0;
const FEED_MIN_MM: f64 = 1739.0;
const FEED_MAX_MM: f64 = 3039.0;

/// The planning margins (0.5 deg, 5 mm).
fn planning() -> IkOptions {
    IkOptions {
        margin_rad: 0.5f64.to_radians(),
        margin_mm: 5.0,
        ..IkOptions::default()
    }
}

/// The hole straight ahead that needs the feed at `d6_mm`.
fn ahead(d6_mm: f64) -> Task {
    let x = AHEAD_AT_MIN_FEED_MM + d6_mm - FEED_MIN_MM;
    Task::hole(Vector3::new(x, 0.0, 476.0), Vector3::x())
}

fn why(task: &Task, opts: &IkOptions) -> Unreachable {
    let rig = paper_rig();
    let out = solve(&rig.right, task, None, opts);
    assert!(!out.solved, "the target should be out of reach");
    diagnose(&rig.right, task, &out, opts)
}

#[test]
fn feed_just_past_its_limit_is_named_with_the_excess() {
    let d6 = FEED_MAX_MM + 6.7;
    let why = why(&ahead(d6), &planning());
    let Cause::Limits { joints, relaxed } = &why.cause else {
        panic!("expected a blocking limit: {why}");
    };
    assert_eq!(joints.len(), 1, "{why}");
    let b = &joints[0];
    assert_eq!(b.name, "d6");
    assert!((b.needed - d6).abs() < 0.1, "needed {}", b.needed);
    assert!(
        (b.past_limit() - 6.7).abs() < 0.1,
        "past {}",
        b.past_limit()
    );
    // The smallest widening of d6 that covers 6.7 mm: 1 % of its 1300 mm range.
    assert_eq!(
        *relaxed,
        Relaxed::One {
            joint: 5,
            name: "d6".into(),
            amount: 13.0,
            unit: "mm"
        }
    );
    let msg = why.to_string();
    assert!(
        msg.starts_with(
            "joint d6 would need 3045.7 mm, 6.7 mm past its max 3039.0 mm \
             (reached with d6's limits widened by 13.0 mm)"
        ),
        "{msg}"
    );
    assert_eq!(why.blocking(), Some(b));
}

#[test]
fn feed_inside_its_margin_blames_the_margin_not_the_limit() {
    // 3037 mm is inside the range and 3 mm into the 5 mm margin.
    let why = why(&ahead(FEED_MAX_MM - 2.0), &planning());
    let Cause::Margin(joints) = &why.cause else {
        panic!("expected the margin: {why}");
    };
    assert_eq!(joints.len(), 1, "{why}");
    let n = &joints[0];
    assert_eq!(n.name, "d6");
    assert_eq!(n.margin, 5.0);
    assert!((n.into_margin() - 3.0).abs() < 0.05, "{why}");
    assert_eq!(n.past_limit(), 0.0);
    assert!(why.blocking().is_none());
    let msg = why.to_string();
    assert!(
        msg.starts_with(
            "reachable inside the joint ranges; only the 5 mm planning margin blocks it: \
             d6 would sit 3.00 mm inside it (at 3037.00 mm, max 3039.0 mm)"
        ),
        "{msg}"
    );
    assert!(
        !msg.contains("widened") && !msg.contains("workspace"),
        "{msg}"
    );
}

#[test]
fn without_a_margin_the_same_target_is_reached() {
    let rig = paper_rig();
    let out = solve(
        &rig.right,
        &ahead(FEED_MAX_MM - 2.0),
        None,
        &IkOptions::default(),
    );
    assert!(out.solved);
}

#[test]
fn revolute_joint_inside_its_margin_is_named_in_degrees() {
    // The reference position with θ2 at 35.2 deg (0.3 deg into the 0.5 deg margin above its
    // 35 deg minimum) and the feed at 2500 mm: the hole the feed then points along.
    let rig = paper_rig();
    let boom = &rig.right;
    let mut q = boom.reference();
    q[1] = 35.2f64.to_radians();
    q[5] = 2500.0;
    let feed = boom.feed_in_base(&q);
    let task = Task::hole(
        feed.translation.vector,
        feed.rotation.matrix().column(2).into_owned(),
    );
    let why = why(&task, &planning());
    let Cause::Margin(joints) = &why.cause else {
        panic!("expected the margin: {why}");
    };
    assert_eq!(joints.len(), 1, "{why}");
    assert_eq!((joints[0].name.as_str(), joints[0].unit), ("theta2", "deg"));
    assert!((joints[0].into_margin() - 0.3).abs() < 0.01, "{why}");
    let msg = why.to_string();
    assert!(
        msg.starts_with(
            "reachable inside the joint ranges; only the 0.5 deg planning margin blocks it: \
             theta2 would sit 0.30 deg inside it (at 35.20 deg, min 35.0 deg)"
        ),
        "{msg}"
    );
}

#[test]
fn far_feed_is_reached_by_widening_by_steps() {
    // 20 m ahead: d6 needs 17086 mm, about 11 of its ranges past its maximum.
    let why = why(&ahead(17_086.0), &planning());
    let b = why.blocking().expect("a blocking joint");
    assert_eq!(b.name, "d6");
    assert!((b.needed - 17_086.0).abs() < 1.0, "{why}");
    assert!(
        why.to_string()
            .contains("reached with d6's limits widened by 20800.0 mm"),
        "{why}"
    );
}

#[test]
fn line_far_from_the_boom_is_outside_the_workspace() {
    // The hole's line runs 5 m above the base: farther than the boom and wrist reach with
    // any joint values.
    let task = Task::hole(Vector3::new(8000.0, 0.0, 5000.0), Vector3::x());
    let why = why(&task, &planning());
    assert_eq!(
        why.cause,
        Cause::Workspace {
            relaxed: Relaxed::Every { fraction: 16.0 },
            proven: true
        }
    );
    let msg = why.to_string();
    assert!(
        msg.starts_with(
            "outside the boom's workspace: proven out of reach even with every joint's limits \
             widened by 16 times its range"
        ),
        "{msg}"
    );
}
