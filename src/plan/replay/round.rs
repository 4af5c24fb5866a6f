//! Each boom's round as segments — at park, moving, standing at a hole, …, back at park —
//! under the motion law ([`MotionLaw::JointLinear`]), after the values it is made of are
//! found finite and in range; with failures for moves faster than the slowest joint
//! allows, departures before drilling ends and segments out of order.

use super::super::motion_law::MotionLaw;
use super::failure::{Failed, ReplayFailure};
use super::input::BoomRound;
use super::report::Place;
use crate::rig::{JointVector, Rig, Side};

/// What a boom does during a segment.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Activity {
    /// Standing at its park configuration.
    Park,
    /// Standing at `stays[stay]` of its round, drilling then waiting.
    Stay { stay: usize },
    /// Moving from one place to the next (hole ids or "park").
    Move { from: String, to: String },
}

/// One piece of a boom's round, [t0, t1], from `from` to `to` (equal when still).
#[derive(Debug, Clone)]
pub(super) struct Segment {
    pub t0: f64,
    pub t1: f64,
    pub from: JointVector,
    pub to: JointVector,
    pub activity: Activity,
}

impl Segment {
    /// The configuration at `t`, by the motion law.
    pub fn at(&self, t: f64) -> JointVector {
        MotionLaw::JointLinear.at(&self.from, &self.to, self.t0, self.t1, t)
    }

    /// Whether the boom stands still (at park or at a hole).
    pub fn is_still(&self) -> bool {
        !matches!(self.activity, Activity::Move { .. })
    }

    /// The stay's index in its round, if the boom stands at a hole.
    pub fn stay(&self) -> Option<usize> {
        match self.activity {
            Activity::Stay { stay } => Some(stay),
            _ => None,
        }
    }

    /// Where the boom of `round` is at `t` on this segment.
    pub fn place(&self, round: &BoomRound, t: f64) -> Place {
        match &self.activity {
            Activity::Park => Place::Park,
            Activity::Stay { stay } => {
                let s = &round.stays[*stay];
                Place::Hole {
                    id: s.hole.clone(),
                    drilling: t <= s.end_s + 1e-9,
                }
            }
            Activity::Move { from, to } => Place::Move {
                from: from.clone(),
                to: to.clone(),
            },
        }
    }
}

/// A failure for every non-finite time or joint of `rounds` and every joint outside its
/// range; empty when the rounds can be replayed.
pub(super) fn validate(rig: &Rig, rounds: &[BoomRound; 2]) -> Vec<ReplayFailure> {
    let mut out = Vec::new();
    for (k, round) in rounds.iter().enumerate() {
        let side = Side::BOTH[k];
        let joints = &rig.boom(side).joints;
        let mut fail = |place: Place, what: Failed| {
            out.push(ReplayFailure {
                boom: Some(side),
                place: Some(place),
                other: None,
                at_s: None,
                what,
            })
        };
        let mut config = |place: &Place, q: &JointVector| {
            for (j, joint) in joints.iter().enumerate() {
                let what = if !q[j].is_finite() {
                    Failed::NotFinite {
                        what: format!("joint {}", joint.name),
                        value: q[j],
                    }
                } else if !(q[j] >= joint.min - 1e-9 && q[j] <= joint.max + 1e-9) {
                    Failed::OutOfRange {
                        joint: joint.name.clone(),
                        value: q[j],
                        range: (joint.min, joint.max),
                    }
                } else {
                    continue;
                };
                fail(place.clone(), what);
            }
        };
        config(&Place::Park, &round.park);
        for s in &round.stays {
            let place = Place::Hole {
                id: s.hole.clone(),
                drilling: true,
            };
            config(&place, &s.joints);
        }
        let mut times = Vec::new();
        if !round.stays.is_empty() {
            times.push((Place::Park, "leave_park_s", round.leave_park_s));
            times.push((Place::Park, "back_at_park_s", round.back_at_park_s));
        }
        for s in &round.stays {
            let place = Place::Hole {
                id: s.hole.clone(),
                drilling: true,
            };
            for (name, v) in [
                ("start_s", s.start_s),
                ("end_s", s.end_s),
                ("depart_s", s.depart_s),
            ] {
                times.push((place.clone(), name, v));
            }
        }
        for (place, name, value) in times {
            if !value.is_finite() {
                let what = name.to_string();
                fail(place, Failed::NotFinite { what, value });
            }
        }
    }
    out
}

/// The round of the `side` boom as segments (its values validated), with failures for moves
/// that are too fast, departures before drilling ends and segments out of order.
pub(super) fn segments(
    rig: &Rig,
    side: Side,
    round: &BoomRound,
    time_tol_s: f64,
    failures: &mut Vec<ReplayFailure>,
) -> Vec<Segment> {
    let boom = rig.boom(side);
    let timing = &rig.planning.timing;
    let park = round.park;
    let still = |t0: f64, t1: f64, q: JointVector, activity: Activity| Segment {
        t0,
        t1,
        from: q,
        to: q,
        activity,
    };
    if round.stays.is_empty() {
        return vec![still(0.0, f64::INFINITY, park, Activity::Park)];
    }
    let mut out = vec![still(0.0, round.leave_park_s, park, Activity::Park)];
    let mut prev = (park, round.leave_park_s, "park".to_string());
    let mut moving = |from: JointVector, t0: f64, to: JointVector, t1: f64, names: [String; 2]| {
        let [a, b] = names;
        let place = Place::Move {
            from: a.clone(),
            to: b.clone(),
        };
        if let Ok(needs_s) = timing.move_s(boom, &from, &to)
            && t1 - t0 < needs_s - time_tol_s
        {
            failures.push(ReplayFailure {
                boom: Some(side),
                place: Some(place),
                other: None,
                at_s: Some(t0),
                what: Failed::TooFast {
                    took_s: t1 - t0,
                    needs_s,
                },
            });
        }
        Segment {
            t0,
            t1,
            from,
            to,
            activity: Activity::Move { from: a, to: b },
        }
    };
    for (i, s) in round.stays.iter().enumerate() {
        out.push(moving(
            prev.0,
            prev.1,
            s.joints,
            s.start_s,
            [prev.2, s.hole.clone()],
        ));
        out.push(still(
            s.start_s,
            s.depart_s,
            s.joints,
            Activity::Stay { stay: i },
        ));
        prev = (s.joints, s.depart_s, s.hole.clone());
    }
    out.push(moving(
        prev.0,
        prev.1,
        park,
        round.back_at_park_s,
        [prev.2, "park".into()],
    ));
    out.push(still(
        round.back_at_park_s,
        f64::INFINITY,
        park,
        Activity::Park,
    ));
    for s in &round.stays {
        if s.depart_s < s.end_s - time_tol_s {
            failures.push(ReplayFailure {
                boom: Some(side),
                place: Some(Place::Hole {
                    id: s.hole.clone(),
                    drilling: false,
                }),
                other: None,
                at_s: Some(s.depart_s),
                what: Failed::DepartsEarly { end_s: s.end_s },
            });
        }
    }
    for w in out.windows(2) {
        if w[1].t0 < w[0].t0 - time_tol_s {
            failures.push(ReplayFailure {
                boom: Some(side),
                place: Some(w[1].place(round, w[1].t0)),
                other: None,
                at_s: Some(w[1].t0),
                what: Failed::OutOfOrder {
                    after: w[0].place(round, w[0].t0),
                    after_s: w[0].t0,
                },
            });
        }
    }
    out
}
