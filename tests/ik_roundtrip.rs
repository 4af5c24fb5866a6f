//! IK for a hole: FK∘IK round trips on random joint vectors (every case must succeed),
//! unreachable targets reported with the blocking joint, and warm starts.

use jumbo::ik::{IkOptions, Task, diagnose, solve};
use jumbo::rig::{Boom, JointVector, paper_rig};
use nalgebra::Vector3;
use proptest::prelude::*;

fn fk_target(boom: &Boom, q: &JointVector) -> Task {
    let f = boom.feed_in_base(q);
    Task::hole(
        f.translation.vector,
        f.rotation.matrix().column(2).into_owned(),
    )
}

fn check_reaches(boom: &Boom, task: &Task, q: &JointVector) -> Result<(), TestCaseError> {
    let chain = boom.chain(q);
    let err = task.error(&chain);
    prop_assert!(
        err.position_mm <= 0.01,
        "position error {} mm",
        err.position_mm
    );
    prop_assert!(err.angle_rad <= 1e-6, "axis error {} rad", err.angle_rad);
    prop_assert!(boom.within_ranges(q, 0.0, 0.0), "outside the ranges: {q:?}");
    Ok(())
}

fn joint_vector(boom: &Boom) -> impl Strategy<Value = JointVector> {
    let j = &boom.joints;
    (
        j[0].min..j[0].max,
        j[1].min..j[1].max,
        j[2].min..j[2].max,
        j[3].min..j[3].max,
        j[4].min..j[4].max,
        j[5].min..j[5].max,
    )
        .prop_map(|(a, b, c, d, e, f)| [a, b, c, d, e, f])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, .. ProptestConfig::default() })]

    #[test]
    fn fk_then_ik_reaches_every_target_left(q in joint_vector(&paper_rig().left)) {
        let rig = paper_rig();
        let task = fk_target(&rig.left, &q);
        let out = solve(&rig.left, &task, None, &IkOptions::default());
        prop_assert!(out.solved, "left boom failed on {q:?}: {:?}", out.error);
        check_reaches(&rig.left, &task, &out.joints)?;
    }

    #[test]
    fn fk_then_ik_reaches_every_target_right(q in joint_vector(&paper_rig().right)) {
        let rig = paper_rig();
        let task = fk_target(&rig.right, &q);
        let out = solve(&rig.right, &task, None, &IkOptions::default());
        prop_assert!(out.solved, "right boom failed on {q:?}: {:?}", out.error);
        check_reaches(&rig.right, &task, &out.joints)?;
    }
}

/// Solves the FK target of `q` on `boom` from a cold start and checks it as the round trip does.
fn assert_round_trip(boom: &Boom, q: &JointVector) {
    let task = fk_target(boom, q);
    let out = solve(boom, &task, None, &IkOptions::default());
    assert!(out.solved, "failed on {q:?}: {:?}", out.error);
    if let Err(e) = check_reaches(boom, &task, &out.joints) {
        panic!("{q:?}: {e}");
    }
}

#[test]
fn target_with_theta2_on_its_limit_and_theta4_near_its_limit_is_reached() {
    // The case proptest found (tests/ik_roundtrip.proptest-regressions): θ2 exactly on its
    // 35° lower limit, θ4 at 170.6° (limit 180°). The seeds' descents pinned joints on
    // limits they should have left and ended 2.2 mm / 0.0067 rad away.
    let rig = paper_rig();
    let q = [
        -0.5518054344139163,
        0.6108652381980153,
        1.291258264797842,
        2.9773867335013895,
        1.1372550203864056,
        2623.5589444670572,
    ];
    assert_round_trip(&rig.right, &q);
}

#[test]
fn stress_run_targets_near_the_limits_are_reached() {
    // Every cold-start failure of 200,000 random joint vectors per boom (two seeds) before the
    // active-set step and the escape, and those of the active-set step alone.
    let rig = paper_rig();
    let cases: [(&Boom, JointVector); 8] = [
        (
            &rig.left,
            [
                -0.16033737467624506,
                0.69744510971503,
                1.4578940300524545,
                2.6801032510649114,
                0.9259871241037426,
                2036.292542544336,
            ],
        ),
        (
            &rig.right,
            [
                0.061987151075461266,
                1.7599051670840975,
                4.505435663992182,
                3.1411644031755253,
                2.2200542307781808,
                2552.5737070654723,
            ],
        ),
        (
            &rig.left,
            [
                -0.19811970055623157,
                0.6729853177673352,
                1.5659306349009268,
                2.6289977702458955,
                0.893277062674894,
                1966.3203184127974,
            ],
        ),
        (
            &rig.right,
            [
                0.23621191335254732,
                0.9785567782767733,
                4.753042587892374,
                3.1185811134153054,
                1.3019568426932615,
                1748.1229318096848,
            ],
        ),
        (
            &rig.right,
            [
                -0.8066801288723652,
                0.6126260740723227,
                5.557111140382672,
                1.3101684467263481,
                2.219673700522729,
                2244.4921605963573,
            ],
        ),
        (
            &rig.left,
            [
                -0.23493176620831116,
                0.6575283778713832,
                1.4686705946209144,
                3.0690441752798514,
                1.1923535194047483,
                1804.2468556845135,
            ],
        ),
        (
            &rig.left,
            [
                0.6387417660347845,
                0.6117329384314276,
                5.371394176964172,
                3.13504151729241,
                0.8653954779552152,
                2704.7831339771324,
            ],
        ),
        (
            &rig.right,
            [
                -0.4327362500669813,
                0.6132816127720562,
                1.6534429186355373,
                2.9703220589522843,
                1.296160930722579,
                1740.7954234018187,
            ],
        ),
    ];
    for (boom, q) in &cases {
        assert_round_trip(boom, q);
    }
}

#[test]
fn hand_solvable_reference_position_returns_the_reference() {
    // At the reference position the bit is at (4653, 0, 476) with the feed along X_0 (worked
    // by hand in kinematics::fk). With no warm start the preferred configuration is the
    // reference itself, so the nearest solution is exactly it.
    let rig = paper_rig();
    for boom in [&rig.left, &rig.right] {
        let task = Task::hole(Vector3::new(4653.0, 0.0, 476.0), Vector3::x());
        let out = solve(boom, &task, None, &IkOptions::default());
        assert!(out.solved);
        let reference = boom.reference();
        for i in 0..6 {
            assert!(
                (out.joints[i] - reference[i]).abs() < 1e-6,
                "joint {i}: {:?} vs {reference:?}",
                out.joints
            );
        }
    }
}

#[test]
fn margins_are_respected() {
    let rig = paper_rig();
    let boom = &rig.right;
    let opts = IkOptions {
        margin_rad: 2f64.to_radians(),
        margin_mm: 20.0,
        ..IkOptions::default()
    };
    let q = [-0.3, 1.2, 2.5, 2.0, 1.6, 2200.0];
    let out = solve(boom, &fk_target(boom, &q), None, &opts);
    assert!(out.solved);
    assert!(boom.within_ranges(&out.joints, -2f64.to_radians() + 1e-12, -20.0 + 1e-9));
}

#[test]
fn target_twenty_metres_away_is_blocked_by_the_feed() {
    let rig = paper_rig();
    let boom = &rig.right;
    let task = Task::hole(Vector3::new(20_000.0, 0.0, 476.0), Vector3::x());
    let out = solve(boom, &task, None, &IkOptions::default());
    assert!(!out.solved);
    assert!(
        boom.within_ranges(&out.joints, 0.0, 0.0),
        "closest configuration stays inside the ranges"
    );
    let why = diagnose(boom, &task, &out, &IkOptions::default());
    let b = why.blocking().expect("a blocking joint");
    assert_eq!(b.name, "d6");
    // Straight ahead the feed must make up 20000 − 4653 mm beyond its reference extension.
    assert!(
        (b.needed - (1739.0 + 20_000.0 - 4653.0)).abs() < 1.0,
        "needed {}",
        b.needed
    );
    let msg = why.to_string();
    assert!(
        msg.contains("joint d6 would need") && msg.contains("past its max 3039.0 mm"),
        "{msg}"
    );
    assert!(why.error.position_mm > 10_000.0);
}

#[test]
fn target_behind_the_boom_is_rejected_with_a_reason() {
    let rig = paper_rig();
    let boom = &rig.left;
    let task = Task::hole(Vector3::new(-3000.0, 0.0, 0.0), Vector3::x());
    let out = solve(boom, &task, None, &IkOptions::default());
    assert!(!out.solved);
    let why = diagnose(boom, &task, &out, &IkOptions::default());
    let msg = why.to_string();
    if let Some(b) = why.blocking() {
        assert!(
            b.needed < boom.joints[b.joint].to_user(boom.joints[b.joint].min)
                || b.needed > boom.joints[b.joint].to_user(boom.joints[b.joint].max)
        );
        assert!(
            msg.contains(&format!("joint {} would need", b.name)),
            "{msg}"
        );
    } else {
        assert!(msg.contains("outside the boom's workspace"), "{msg}");
    }
}

#[test]
fn warm_start_from_a_nearby_solution_converges_faster() {
    let rig = paper_rig();
    let boom = &rig.left;
    let opts = IkOptions::default();
    let (mut cold, mut warm) = (0, 0);
    let mut state = 99u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..200 {
        let q: JointVector = std::array::from_fn(|i| {
            let j = &boom.joints[i];
            j.min + 0.1 * j.span() + 0.8 * j.span() * next()
        });
        // A neighbouring hole: every joint moved by about 1 % of its range.
        let near: JointVector =
            std::array::from_fn(|i| q[i] + 0.01 * boom.joints[i].span() * (next() - 0.5));
        let task = fk_target(boom, &near);
        let c = solve(boom, &task, None, &opts);
        let w = solve(boom, &task, Some(&q), &opts);
        assert!(c.solved && w.solved);
        cold += c.iterations;
        warm += w.iterations;
    }
    println!("iterations over 200 neighbouring holes: cold {cold}, warm {warm}");
    assert!(warm * 2 < cold, "warm {warm} vs cold {cold}");
}
