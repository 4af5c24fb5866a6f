//! The nominal plan: the full plan ([`crate::plan::pipeline::plan()`]) made once per sweep at the
//! nominal scenario ([`super::context::nominal_scenario`]: level, on the centreline, 400 mm
//! of muck, 5400 mm from a flat face), with the planner knowing the truth. Every scenario
//! plan ([`mod@super::replan`]) starts from it: its joints warm-start the IK, its boom-to-boom
//! slack table lets most pairs be cleared without a distance query, and its safe timeline's
//! orders are what a scenario re-times (`Planned.timeline.orders`, which the plan file holds;
//! they need not be the drilling-interval search's).
//!
//! The full plan does not return the joints of every (hole, boom), only of the holes it
//! schedules, so they are solved again here by the same functions on the same inputs
//! (`plan::targets::joint_targets` then `plan::pairs::clearance_stage`), which is
//! deterministic: the result is checked against the plan's schedule instance (a boom reaches
//! a hole in one exactly when it does in the other).

use super::scenario::{Scenario, TrackGeometry};
use super::sensors::{AlignmentHabit, ideal_readings};
use crate::ik::solve;
use crate::ik::{AimError, IkOptions};
use crate::kinematics::Pose;
use crate::pattern::Pattern;
use crate::plan::clearance::{ClearanceError, ClearanceModel, MotionBound};
use crate::plan::collars::place;
use crate::plan::pairs::clearance_stage;
use crate::plan::pipeline::{PlanError, PlanRequest, face_plane, plan, stow_joints};
use crate::plan::sequence::events::round_end_s;
use crate::plan::targets::{alternative_preferences, hole_task, joint_targets};
use crate::rig::{JointVector, Rig, Side};
use crate::site::Site;

/// Why the nominal plan could not be made (the what-if needs it).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NominalError {
    /// The booms cannot align with their lasers from the nominal pose.
    #[error("nominal scenario: {0}")]
    Aim(#[from] AimError),
    /// The full plan failed at the nominal pose.
    #[error("nominal plan: {0}")]
    Plan(#[from] PlanError),
    /// The clearance model of the nominal pose could not be built.
    #[error("nominal clearance: {0}")]
    Clearance(#[from] ClearanceError),
    /// The nominal scenario's readings give no full plan (the re-planned baseline).
    #[error("nominal scenario re-planned from its readings: {0}")]
    Replanned(String),
    /// The re-solved targets disagree with the plan's schedule instance (a bug).
    #[error("nominal plan: hole {hole} on the {side} boom is {ours} here but {theirs} in the plan")]
    Inconsistent {
        /// Hole index.
        hole: usize,
        /// The boom.
        side: Side,
        /// Reachable in the re-solve?
        ours: &'static str,
        /// Reachable in the plan's instance?
        theirs: &'static str,
    },
}

/// The full plan at the nominal scenario, as the scenario plans use it.
#[derive(Debug, Clone)]
pub struct NominalPlan {
    /// The nominal scenario.
    pub scenario: Scenario,
    /// Its T_C^G.
    pub carriage_in_face: Pose,
    /// Each boom's laser-alignment joints there (the plan's park).
    pub park: [JointVector; 2],
    /// The compensated hole lengths, mm.
    pub lengths_mm: Vec<f64>,
    /// `[left, right]` joints per hole after the static clearance, `None` where unusable.
    pub joints: Vec<[Option<JointVector>; 2]>,
    /// Per (hole, boom) without a usable configuration: the nominal IK's closest attempt.
    pub closest: Vec<[Option<JointVector>; 2]>,
    /// Per (hole, boom), per `plan::targets::alternative_preferences`: the nominal IK's
    /// solution with that preference, `None` where it failed.
    pub alternatives: Vec<[Vec<Option<JointVector>>; 2]>,
    /// `slack_mm[a][b]`: boom-to-boom slack (distance less margin) of hole a on the left and
    /// hole b on the right, mm; +∞ where either configuration is missing.
    pub slack_mm: Vec<Vec<f64>>,
    /// The safe timeline's hole orders per boom (left, right).
    pub orders: [Vec<usize>; 2],
    /// The boom each hole is scheduled on, `None` if the plan leaves it out.
    pub boom: Vec<Option<Side>>,
    /// The plan's safe makespan (`Planned.timeline.safe.makespan_s`): when the last hole is
    /// drilled, s.
    pub makespan_s: f64,
    /// When both booms are back at park in the plan's safe timeline, s.
    pub round_s: f64,
    /// The flip limit the plan's safe timing used (scenario plans use the same).
    pub max_flips: usize,
    /// Each boom's motion bound (left, right), for the conflict pruning.
    pub bounds: [MotionBound; 2],
    /// The clearance model at the nominal pose (its boom-to-boom queries hold at any pose).
    pub model: ClearanceModel,
}

impl NominalPlan {
    /// Plans `pattern` at `scenario` (a flat face when its `left_ahead_mm` is 0), the booms
    /// parked in the alignment `habit` gives.
    pub fn new(
        rig: &Rig,
        site: &Site,
        pattern: &Pattern,
        scenario: &Scenario,
        tracks: &TrackGeometry,
        habit: &AlignmentHabit,
    ) -> Result<NominalPlan, NominalError> {
        let pose = scenario.carriage_in_face(rig, tracks);
        let readings = ideal_readings(rig, site, &pose, scenario.left_ahead_mm, habit)?;
        let park: [JointVector; 2] = std::array::from_fn(|k| {
            let boom = rig.boom(Side::BOTH[k]);
            boom.joints_from_readings(&readings[k])
                .unwrap_or_else(|_| boom.reference())
        });
        let s = &rig.planning;
        let req = PlanRequest {
            rig,
            site,
            pattern,
            carriage_in_face: pose,
            face: scenario.face(site),
            method: "nominal",
            park,
            settings: s,
            warnings: Vec::new(),
        };
        let planned = plan(&req)?;
        // The pipeline's own targets, re-solved (see the module docs).
        let face = scenario.face(site);
        let holes = place(pattern, &face);
        let ik = IkOptions {
            margin_rad: s.ik_margin_deg.to_radians(),
            margin_mm: s.ik_margin_mm,
            ..IkOptions::default()
        };
        let mut targets = joint_targets(rig, &pose, &holes, &ik);
        let model =
            ClearanceModel::new(rig, &s.clearance, &site.profile, &face_plane(&face), &pose)?;
        let stowed = stow_joints(rig, s, &req.park);
        let (posed, _, _) = clearance_stage(&model, &req, &holes, &ik, &stowed, &mut targets)?;
        let word = |b: bool| if b { "reachable" } else { "unreachable" };
        for (h, pair) in targets.iter().enumerate() {
            for (k, side) in Side::BOTH.into_iter().enumerate() {
                let ours = pair[k].is_ok();
                let theirs = planned.schedule_instance.holes[h].drill_s[k].is_some();
                if ours != theirs {
                    return Err(NominalError::Inconsistent {
                        hole: h,
                        side,
                        ours: word(ours),
                        theirs: word(theirs),
                    });
                }
            }
        }
        let n = holes.len();
        let prefs = Side::BOTH.map(|side| alternative_preferences(rig, side));
        let mut closest = vec![[None, None]; n];
        let mut alternatives = vec![[Vec::new(), Vec::new()]; n];
        for (h, hole) in holes.iter().enumerate() {
            for (k, side) in Side::BOTH.into_iter().enumerate() {
                let boom = rig.boom(side);
                let task = hole_task(rig, &pose, hole, side);
                if targets[h][k].is_err() {
                    closest[h][k] = Some(solve(boom, &task, None, &ik).joints);
                }
                alternatives[h][k] = prefs[k]
                    .iter()
                    .map(|p| {
                        let out = solve(boom, &task, Some(p), &ik);
                        out.solved.then_some(out.joints)
                    })
                    .collect();
            }
        }
        let slack_mm = (0..n)
            .map(|a| {
                (0..n)
                    .map(|b| match (&posed[a][0], &posed[b][1]) {
                        (Some((l, _)), Some((r, _))) if a != b => {
                            model.boom_to_boom(l, r).slack_mm()
                        }
                        _ => f64::INFINITY,
                    })
                    .collect()
            })
            .collect();
        let timeline = &planned.timeline;
        let mut boom = vec![None; n];
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            for &h in &timeline.orders[k] {
                if let Some(b) = boom.get_mut(h) {
                    *b = Some(side);
                }
            }
        }
        Ok(NominalPlan {
            scenario: *scenario,
            carriage_in_face: pose,
            park,
            lengths_mm: planned.lengths_mm.clone(),
            joints: targets
                .iter()
                .map(|p| [p[0].as_ref().ok().copied(), p[1].as_ref().ok().copied()])
                .collect(),
            closest,
            alternatives,
            slack_mm,
            orders: timeline.orders.clone(),
            boom,
            makespan_s: timeline.safe.makespan_s,
            round_s: round_end_s(&timeline.chains, &timeline.safe.times),
            max_flips: timeline.max_flips,
            bounds: [
                MotionBound::new(&rig.left, &s.clearance.left),
                MotionBound::new(&rig.right, &s.clearance.right),
            ],
            model,
        })
    }
}
