//! The replay's rounds from a plan file (schema 2): user units converted to internal ones
//! once, each boom's holes in its order; and the hook `check` calls.

use super::super::check::CheckTolerances;
use super::super::clearance::{ClearanceError, ClearanceModel};
use super::super::file::{PlanFile, PlannedHole, pose_from_rows};
use super::super::pipeline::face_plane;
use super::input::{BoomRound, Stay};
use super::run::{ReplayLimits, replay};
use crate::face::Face;
use crate::rig::{JointVector, Rig, Side};

/// Why the clearance model of a plan file cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanModelError {
    /// The carriage pose is not a rigid transform.
    #[error("carriage_in_face is not a rigid transform")]
    Pose,
    /// The model rejects the rig's clearance section, the profile or the face.
    #[error("clearance model: {0}")]
    Clearance(#[from] ClearanceError),
}

/// The clearance model of `plan`'s carriage pose, profile and face, with `rig`'s solids and
/// margins.
pub fn model_from_plan(plan: &PlanFile, rig: &Rig) -> Result<ClearanceModel, PlanModelError> {
    let pose = pose_from_rows(&plan.carriage_in_face).ok_or(PlanModelError::Pose)?;
    let face = face_plane(&Face::from(&plan.face));
    let geometry = &rig.planning.clearance;
    Ok(ClearanceModel::new(
        rig,
        geometry,
        &plan.profile,
        &face,
        &pose,
    )?)
}

fn internal(rig: &Rig, side: Side, user: &[f64; 6]) -> JointVector {
    let boom = rig.boom(side);
    std::array::from_fn(|i| boom.joints[i].from_user(user[i]))
}

/// Both booms' rounds (left, right) as `plan` states them.
pub fn rounds_from_plan(plan: &PlanFile, rig: &Rig) -> [BoomRound; 2] {
    [0, 1].map(|k| {
        let side = Side::BOTH[k];
        let mut mine: Vec<&PlannedHole> = plan.holes.iter().filter(|h| h.boom == side).collect();
        mine.sort_by_key(|h| h.order);
        let [leave_park_s, back_at_park_s] = plan.park_times_s[k];
        BoomRound {
            park: internal(rig, side, &plan.park_joints[k]),
            leave_park_s,
            back_at_park_s,
            stays: mine
                .into_iter()
                .map(|h| Stay {
                    hole: h.id.clone(),
                    joints: internal(rig, side, &h.joints),
                    start_s: h.start_s,
                    end_s: h.end_s,
                    depart_s: h.depart_s,
                })
                .collect(),
        }
    })
}

/// The replay's failures one by one, for `check`.
pub(crate) fn check_timeline(
    plan: &PlanFile,
    rig: &Rig,
    model: &ClearanceModel,
    tol: &CheckTolerances,
    fail: &mut dyn FnMut(Option<&str>, String),
) {
    let limits = ReplayLimits {
        time_tolerance_s: tol.time_s,
        ..ReplayLimits::default()
    };
    let r = replay(rig, model, &rounds_from_plan(plan, rig), &limits);
    for f in r.failures {
        fail(f.hole(), f.to_string());
    }
}
