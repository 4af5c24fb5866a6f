//! The k crate's copy of each boom (benches/support/k_chain.rs) has the same kinematics as
//! jumbo's FK. The IK benchmark compares jumbo with k on that copy, so a wrong copy would
//! make the comparison worthless; these tests guard it.

#[allow(dead_code)] // The bench uses helpers that these tests do not.
#[path = "../benches/support/mod.rs"]
mod support;

use jumbo::kinematics::Pose;
use jumbo::rig::{Side, paper_rig};
use nalgebra::{Translation3, UnitQuaternion, Vector3};
use support::k_chain::{FreeRoll, KBoom, k_solver};
use support::targets::{SplitMix64, check, make_targets, random_joints};

/// Largest entry-wise difference of two poses: rotation entries (≈ rad) and translation (mm).
fn pose_gap(a: &Pose, b: &Pose) -> (f64, f64) {
    let rot = (a.rotation.matrix() - b.rotation.matrix()).abs().max();
    let pos = (a.translation.vector - b.translation.vector).abs().max();
    (rot, pos)
}

#[test]
fn k_fk_equals_jumbo_fk_on_random_joint_vectors() {
    let rig = paper_rig();
    let mut rng = SplitMix64::new(0x6b5f_6368_6169_6e31);
    for (side, roll) in Side::BOTH
        .into_iter()
        .flat_map(|s| [(s, FreeRoll::Constraint), (s, FreeRoll::VirtualJoint)])
    {
        let boom = rig.boom(side);
        let kboom = KBoom::new(boom, roll);
        let mut worst = (0.0f64, 0.0f64);
        for _ in 0..2000 {
            let q = random_joints(boom, &mut rng);
            let (rot, pos) = pose_gap(&kboom.feed_in_task(&q), &boom.feed_in_base(&q));
            assert!(
                rot <= 1e-9 && pos <= 1e-9,
                "{side} boom ({roll:?}) at {q:?}: rotation {rot:e}, position {pos:e} mm"
            );
            worst = (worst.0.max(rot), worst.1.max(pos));
        }
        eprintln!(
            "{side} boom ({roll:?}): worst rotation entry {:e}, worst position {:e} mm",
            worst.0, worst.1
        );
    }
}

#[test]
fn k_fk_equals_jumbo_fk_at_the_reference_and_the_range_corners() {
    let rig = paper_rig();
    for side in Side::BOTH {
        let boom = rig.boom(side);
        let kboom = KBoom::new(boom, FreeRoll::Constraint);
        let mut cases = vec![boom.reference(), boom.mid_range()];
        for corner in 0..64u32 {
            cases.push(std::array::from_fn(|i| {
                let j = &boom.joints[i];
                if corner & (1 << i) == 0 { j.min } else { j.max }
            }));
        }
        for q in cases {
            let (rot, pos) = pose_gap(&kboom.feed_in_task(&q), &boom.feed_in_base(&q));
            assert!(
                rot <= 1e-9 && pos <= 1e-9,
                "{side} boom at {q:?}: rotation {rot:e}, position {pos:e} mm"
            );
        }
    }
}

#[test]
fn task_frame_turns_the_whole_chain() {
    // solve_hole turns the root node; FK in the task frame must then be base_in_task · T_6^0.
    let rig = paper_rig();
    let boom = &rig.right;
    let kboom = KBoom::new(boom, FreeRoll::Constraint);
    let base_in_task = Pose::from_parts(
        Translation3::new(10.0, -20.0, 30.0),
        UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.1, 0.7)).to_rotation_matrix(),
    );
    kboom.set_base_in_task(&base_in_task);
    let q = [-0.2, 1.2, 3.5, 2.0, 1.6, 2500.0];
    let (rot, pos) = pose_gap(
        &kboom.feed_in_task(&q),
        &(base_in_task * boom.feed_in_base(&q)),
    );
    assert!(
        rot <= 1e-9 && pos <= 1e-9,
        "rotation {rot:e}, position {pos:e} mm"
    );
}

#[test]
fn k_solves_holes_from_a_nearby_seed() {
    // Wiring check of both 5-DOF setups: from a seed about 1° away, k must reach the hole and
    // pass the benchmark's own check. A miswired chain or task frame solves (almost) none:
    // with the chain's nodes dropped (a bug this caught) k solved 0 of these 20, with the
    // task frame's roll left arbitrary 7. As built, k solves 18 with either setup; 15 leaves
    // room for k's own misses while still catching a miswiring.
    let rig = paper_rig();
    let solver = k_solver(200);
    let targets = make_targets(&rig, 20, 7);
    for roll in [FreeRoll::Constraint, FreeRoll::VirtualJoint] {
        let mut passed = 0;
        for t in &targets {
            let boom = rig.boom(t.side);
            let kboom = KBoom::new(boom, roll);
            if let Ok(q) = kboom.solve_hole(&solver, &t.collar, &t.axis, &t.warm) {
                let c = check(boom, t, &q);
                if c.passes() {
                    passed += 1;
                } else {
                    eprintln!("{roll:?}, target {}: k said solved but {c:?}", t.index);
                }
            }
        }
        eprintln!("{roll:?}: k solved {passed} of 20");
        assert!(
            passed >= 15,
            "{roll:?}: k solved only {passed} of 20 holes from a 1° seed"
        );
    }
}
