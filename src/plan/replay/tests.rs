//! The replay on small hand-made rounds in the paper's scene: clashes at park and along a
//! move, the per-kind figures against the exact queries, broken numbers, the sample cap and
//! the comparison of reports.

use super::*;
use crate::face::Face;
use crate::locate::{Inputs, Method, RootRule, locate};
use crate::obs::paper_observation;
use crate::plan::clearance::{ClearanceModel, SolidName};
use crate::plan::pipeline::face_plane;
use crate::rig::{JointVector, Rig, Side, paper_rig};
use crate::site::paper_site;

/// Joints (internal units) of two holes of the default plan: the left boom's R1 and the
/// right boom's C8, both near the centre of the face.
fn centre_holes(rig: &Rig) -> [JointVector; 2] {
    let r1 = [5.02, 100.551, 238.454, 80.958, 95.981, 2527.948];
    let c8 = [-5.524, 99.771, 71.903, 87.019, 79.534, 2531.774];
    [(Side::Left, r1), (Side::Right, c8)].map(|(side, user)| rig.boom(side).joints_from_user(&user))
}

/// The paper's scene: the rig, the model of the dual-located pose and the face through
/// the lasers, and both booms parked at their laser-alignment joints with no stays yet.
struct Scene {
    rig: Rig,
    model: ClearanceModel,
    rounds: [BoomRound; 2],
}

impl Scene {
    fn paper() -> Scene {
        let (rig, site, obs) = (paper_rig(), paper_site(), paper_observation());
        let inputs = Inputs {
            rig: &rig,
            site: &site,
            left: obs.left_readings(),
            right: obs.right_readings(),
            survey: None,
        };
        let loc = locate(&inputs, &Method::Dual(RootRule::Agreement)).unwrap();
        let pose = loc.carriage_in_face.unwrap();
        let face = Face::through_lasers(site.laser_left, site.laser_right, loc.left_ahead.unwrap());
        let park = [
            rig.left
                .joints_from_readings(&obs.left_readings().unwrap())
                .unwrap(),
            rig.right
                .joints_from_readings(&obs.right_readings().unwrap())
                .unwrap(),
        ];
        let model = ClearanceModel::new(
            &rig,
            &rig.planning.clearance,
            &site.profile,
            &face_plane(&face),
            &pose,
        )
        .unwrap();
        Scene {
            rig,
            model,
            rounds: park.map(BoomRound::parked),
        }
    }

    fn move_s(&self, side: Side, from: &JointVector, to: &JointVector) -> f64 {
        self.rig
            .planning
            .timing
            .move_s(self.rig.boom(side), from, to)
            .unwrap()
    }

    fn round(&mut self, side: Side) -> &mut BoomRound {
        &mut self.rounds[usize::from(side == Side::Right)]
    }

    /// The `side` boom leaves park at `leave_s`, drills one hole `id` at `q` for 100 s,
    /// waits `wait_s` and goes back to park, each move in exactly its time.
    fn one_hole(&mut self, side: Side, id: &str, q: JointVector, leave_s: f64, wait_s: f64) {
        let park = self.round(side).park;
        let start_s = leave_s + self.move_s(side, &park, &q);
        let end_s = start_s + 100.0;
        let depart_s = end_s + wait_s;
        let back_at_park_s = depart_s + self.move_s(side, &q, &park);
        *self.round(side) = BoomRound {
            park,
            leave_park_s: leave_s,
            back_at_park_s,
            stays: vec![Stay {
                hole: id.into(),
                joints: q,
                start_s,
                end_s,
                depart_s,
            }],
        };
    }

    fn replay(&self) -> Replay {
        replay(
            &self.rig,
            &self.model,
            &self.rounds,
            &ReplayLimits::default(),
        )
    }
}

fn reasons(r: &Replay) -> String {
    r.failures
        .iter()
        .map(|f| f.to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_boom_waiting_at_park_inside_the_others_margin_fails_naming_the_moment_and_both_places() {
    let mut s = Scene::paper();
    let [r1, c8] = centre_holes(&s.rig);
    // The right boom parks at C8's configuration and never leaves; the left boom drills R1,
    // whose configuration comes within the boom-to-boom margin of it.
    s.round(Side::Right).park = c8;
    let (pl, pr) = (
        s.model.pose(Side::Left, &r1).unwrap(),
        s.model.pose(Side::Right, &c8).unwrap(),
    );
    let [bb, _] = s.model.boom_to_boom_by_kind(&pl, &pr);
    assert!(bb.slack_mm() < 0.0, "the scene needs a clash: {bb}");
    s.one_hole(Side::Left, "R1", r1, 0.0, 20.0);
    let r = s.replay();
    let all = reasons(&r);
    let drilling = Place::Hole {
        id: "R1".into(),
        drilling: true,
    };
    let clash = r
        .failures
        .iter()
        .find(|f| f.place.as_ref() == Some(&drilling) && f.other == Some(Place::Park))
        .unwrap_or_else(|| panic!("no failure names the stay and the park:\n{all}"));
    let Failed::Clearance {
        kind, margin_mm, ..
    } = clash.what
    else {
        panic!("not a clearance failure: {clash}");
    };
    assert_eq!(kind, SlackKind::BoomToBoom, "{clash}");
    assert_eq!(margin_mm, s.model.margins().boom_to_boom_mm, "{clash}");
    assert!(clash.breach_mm().unwrap() > 0.0, "{clash}");
    assert_eq!(clash.boom, Some(Side::Left));
    assert_eq!(clash.hole(), Some("R1"));
    // It names the moment: some time within the stay.
    let stay = &s.rounds[0].stays[0];
    let at = clash.at_s.unwrap();
    assert!(
        at >= stay.start_s - 0.01 && at <= stay.depart_s + 0.01,
        "{clash}"
    );
    assert!(clash.to_string().contains("right boom at park"), "{clash}");
    // The moves to and from the stay come as close: clashes too.
    assert!(all.contains("left boom moving park -> R1"), "{all}");
    assert!(all.contains("left boom moving R1 -> park"), "{all}");
    let least = r.least(SlackKind::BoomToBoom).unwrap();
    assert!(least.slack_mm <= bb.slack_mm() + 1e-9, "{least}");
    assert!(replay_round(&s.rig, &s.model, &s.rounds).is_err());
}

#[test]
fn a_move_that_cuts_into_rock_fails_though_both_ends_are_clear() {
    let mut s = Scene::paper();
    let boom = s.rig.left.clone();
    // A fixed pseudo-random search over the left boom's ranges for two configurations clear
    // of rock whose straight joint-space line goes into it halfway.
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut unit = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut anywhere = || -> JointVector {
        std::array::from_fn(|i| {
            let j = &boom.joints[i];
            j.min + unit() * (j.max - j.min)
        })
    };
    let rock = |q: &JointVector| {
        s.model
            .boom_to_rock(&s.model.pose(Side::Left, q).unwrap())
            .slack_mm()
    };
    let (a, b) = (0..20_000)
        .map(|_| (anywhere(), anywhere()))
        .find(|(a, b)| {
            let mid: JointVector = std::array::from_fn(|i| 0.5 * (a[i] + b[i]));
            rock(a) > 50.0 && rock(b) > 50.0 && rock(&mid) < -50.0
        })
        .expect("a move through rock with clear ends");
    s.round(Side::Left).park = a;
    s.one_hole(Side::Left, "H1", b, 0.0, 0.0);
    let r = s.replay();
    let all = reasons(&r);
    let to_h1 = Place::Move {
        from: "park".into(),
        to: "H1".into(),
    };
    let cut = r
        .failures
        .iter()
        .find(|f| {
            f.place.as_ref() == Some(&to_h1)
                && matches!(
                    f.what,
                    Failed::Clearance {
                        kind: SlackKind::Rock,
                        ..
                    }
                )
        })
        .unwrap_or_else(|| panic!("no rock failure on the move:\n{all}"));
    let least = r.least(SlackKind::Rock).unwrap();
    assert!(least.slack_mm < -50.0, "{least}");
    assert!(matches!(least.solids[1], SolidName::Rock(_)), "{least}");
    assert!(matches!(least.place, Place::Move { .. }), "{least}");
    assert!(cut.breach_mm().unwrap() > 50.0, "{cut}");
    // Neither end breaks the rock margin: the stay reports its rock slack clear.
    let h1 = r.report.hole("H1").unwrap();
    assert!(h1.get(SlackKind::Rock).unwrap().slack_mm > 50.0);
}

#[test]
fn the_figures_per_kind_are_the_exact_queries_at_the_stay_configurations() {
    let mut s = Scene::paper();
    let [r1, c8] = centre_holes(&s.rig);
    // The left boom drills R1 while the right boom stands at park: every figure of R1 is a
    // query between two still configurations.
    s.one_hole(Side::Left, "R1", r1, 0.0, 0.0);
    let r = s.replay();
    assert!(r.failures.is_empty(), "{}", reasons(&r));
    let (pl, pr) = (
        s.model.pose(Side::Left, &r1).unwrap(),
        s.model.pose(Side::Right, &s.rounds[1].park).unwrap(),
    );
    let [bb, aa] = s.model.boom_to_boom_by_kind(&pl, &pr);
    let want = [
        (SlackKind::BoomToBoom, bb),
        (SlackKind::ArmToArm, aa),
        (SlackKind::Rock, s.model.boom_to_rock(&pl)),
        (SlackKind::Carriage, s.model.boom_to_carriage(&pl)),
    ];
    let hole = r.report.hole("R1").unwrap();
    assert_eq!(hole.boom, Side::Left);
    assert_eq!(hole.least.len(), 4);
    for (kind, c) in want {
        let got = hole.get(kind).unwrap();
        assert_eq!(got.slack_mm, c.slack_mm(), "{kind}: {got} vs {c}");
        assert_eq!(got.margin_mm, c.margin_mm, "{kind}");
        assert_eq!(got.solids, [c.a, c.b], "{kind}");
        let round = r.least(kind).unwrap();
        assert!(round.slack_mm <= got.slack_mm, "{kind}: {round} vs {got}");
    }
    let m = s.model.margins();
    let margin = |k| hole.get(k).unwrap().margin_mm;
    assert_eq!(margin(SlackKind::BoomToBoom), m.boom_to_boom_mm);
    assert_eq!(margin(SlackKind::ArmToArm), m.arm_to_arm_mm);
    assert_eq!(margin(SlackKind::Rock), m.boom_to_rock_mm);
    assert_eq!(margin(SlackKind::Carriage), m.boom_to_carriage_mm);
    // The exact by-kind query agrees with the single least-slack query.
    let one = s.model.boom_to_boom(&pl, &pr);
    assert_eq!(one.slack_mm(), bb.slack_mm().min(aa.slack_mm()));
    assert_eq!(
        hole.tightest().unwrap().slack_mm,
        want.iter()
            .map(|w| w.1.slack_mm())
            .fold(f64::INFINITY, f64::min)
    );
    // The other hole, on the right while the left boom is at park, likewise.
    let mut s = Scene::paper();
    s.one_hole(Side::Right, "C8", c8, 0.0, 0.0);
    let r = replay_round(&s.rig, &s.model, &s.rounds).unwrap();
    let pc = s.model.pose(Side::Right, &c8).unwrap();
    let rock = r.hole("C8").unwrap().get(SlackKind::Rock).unwrap();
    assert_eq!(rock.slack_mm, s.model.boom_to_rock(&pc).slack_mm());
}

#[test]
fn broken_numbers_are_failures_not_hangs_or_panics() {
    let [r1, _] = centre_holes(&paper_rig());
    type Corrupt = fn(&mut [BoomRound; 2]);
    let cases: [(&str, Corrupt); 6] = [
        ("start NaN", |r| r[0].stays[0].start_s = f64::NAN),
        ("depart inf", |r| r[0].stays[0].depart_s = f64::INFINITY),
        ("back at park NaN", |r| r[0].back_at_park_s = f64::NAN),
        ("joint NaN", |r| r[0].stays[0].joints[1] = f64::NAN),
        ("joint 1e7 deg", |r| {
            r[0].stays[0].joints[0] = 1e7_f64.to_radians()
        }),
        ("park joint -inf", |r| r[1].park[2] = f64::NEG_INFINITY),
    ];
    for (name, corrupt) in cases {
        let mut s = Scene::paper();
        s.one_hole(Side::Left, "R1", r1, 0.0, 0.0);
        corrupt(&mut s.rounds);
        let started = std::time::Instant::now();
        let r = s.replay();
        let took = started.elapsed();
        assert!(!r.failures.is_empty(), "{name}: no failure");
        assert_eq!(r.samples, 0, "{name}: sampled {}", r.samples);
        assert!(r.report.least.is_empty(), "{name}");
        assert_eq!(r.report.holes.len(), 1, "{name}");
        // Nothing is posed: well under a second even in a debug build (not a benchmark,
        // a guard against sampling a 1e7° move).
        assert!(took.as_secs_f64() < 5.0, "{name}: {took:?}");
        let want = if name.starts_with("joint 1e7") {
            "outside its range"
        } else {
            "not a finite number"
        };
        assert!(reasons(&r).contains(want), "{name}: {}", reasons(&r));
        assert!(replay_round(&s.rig, &s.model, &s.rounds).is_err(), "{name}");
    }
}

#[test]
fn a_round_beyond_the_sample_cap_is_a_failure_and_is_not_sampled() {
    let mut s = Scene::paper();
    let [r1, c8] = centre_holes(&s.rig);
    s.one_hole(Side::Left, "R1", r1, 0.0, 0.0);
    s.one_hole(Side::Right, "C8", c8, 500.0, 0.0);
    let full = s.replay();
    assert!(full.failures.is_empty(), "{}", reasons(&full));
    assert!(full.samples > 20, "{}", full.samples);
    // The same round with a cap below what it needs: a failure, no sample taken.
    let limits = ReplayLimits {
        max_samples: full.samples / 2,
        ..ReplayLimits::default()
    };
    let r = replay(&s.rig, &s.model, &s.rounds, &limits);
    assert_eq!(r.samples, 0);
    assert!(r.report.least.is_empty());
    let capped = r
        .failures
        .iter()
        .find(|f| matches!(f.what, Failed::TooManySamples { cap, .. } if cap == limits.max_samples))
        .unwrap_or_else(|| panic!("no cap failure:\n{}", reasons(&r)));
    assert!(capped.to_string().contains("cap"), "{capped}");
    // A cap below one move's need names that move.
    let limits = ReplayLimits {
        max_samples: 3,
        ..ReplayLimits::default()
    };
    let r = replay(&s.rig, &s.model, &s.rounds, &limits);
    assert!(
        r.failures
            .iter()
            .any(|f| matches!(f.place, Some(Place::Move { .. }))
                && matches!(f.what, Failed::TooManySamples { .. })),
        "{}",
        reasons(&r)
    );
}

#[test]
fn a_move_faster_than_the_slowest_joint_is_a_failure() {
    let mut s = Scene::paper();
    let [r1, _] = centre_holes(&s.rig);
    s.one_hole(Side::Left, "R1", r1, 0.0, 0.0);
    let stay = &mut s.rounds[0].stays[0];
    stay.start_s -= 1.0;
    stay.end_s -= 1.0;
    stay.depart_s -= 1.0;
    let r = s.replay();
    assert!(
        r.failures
            .iter()
            .any(|f| matches!(f.what, Failed::TooFast { .. })),
        "{}",
        reasons(&r)
    );
}

#[test]
fn reports_agree_within_the_tolerance_and_not_beyond_it() {
    let mut s = Scene::paper();
    let [r1, c8] = centre_holes(&s.rig);
    s.one_hole(Side::Left, "R1", r1, 0.0, 0.0);
    s.one_hole(Side::Right, "C8", c8, 500.0, 0.0);
    let report = replay_round(&s.rig, &s.model, &s.rounds).unwrap();
    assert!(compare_reports(&report, &report, SLACK_TOLERANCE_MM).is_empty());
    // Through RON, as the plan file carries it.
    let text = ron::to_string(&report).unwrap();
    let back: ClearanceReport = ron::from_str(&text).unwrap();
    assert!(compare_reports(&back, &report, SLACK_TOLERANCE_MM).is_empty());
    let mut file = report.clone();
    file.least[0].slack_mm += 0.4;
    assert!(compare_reports(&file, &report, SLACK_TOLERANCE_MM).is_empty());
    file.least[0].slack_mm += 0.2;
    let off = compare_reports(&file, &report, SLACK_TOLERANCE_MM);
    assert_eq!(off.len(), 1, "{off:?}");
    assert!(off[0].what.contains("boom_to_boom"), "{}", off[0]);
    let mut file = report.clone();
    file.holes[0].least[2].slack_mm = f64::NAN;
    let off = compare_reports(&file, &report, SLACK_TOLERANCE_MM);
    assert_eq!(off.len(), 1, "{off:?}");
    assert!(off[0].what.contains("hole R1 rock"), "{}", off[0]);
    let mut file = report.clone();
    file.holes.pop();
    assert_eq!(compare_reports(&file, &report, SLACK_TOLERANCE_MM).len(), 1);
}
