//! Joint targets for every (hole, boom) pair: the collar and direction expressed in the
//! boom's base frame, solved by the IK inside the ranges less the margins. An unreachable
//! pair is a reason, not an error.

use nalgebra::{Point3, Translation3};

use super::collars::PlacedHole;
use crate::ik::{IkOptions, Task, diagnose, solve};
use crate::kinematics::Pose;
use crate::rig::{JointVector, Rig, Side};

/// The joints of one (hole, boom) pair, or why there are none.
pub type Target = Result<JointVector, String>;

/// Targets for `holes` on both booms (`[left, right]` per hole).
pub fn joint_targets(
    rig: &Rig,
    carriage_in_face: &Pose,
    holes: &[PlacedHole],
    opts: &IkOptions,
) -> Vec<[Target; 2]> {
    let frames = Side::BOTH.map(|side| {
        let boom = rig.boom(side);
        (carriage_in_face * Translation3::from(boom.base_in_carriage)).inverse()
    });
    holes
        .iter()
        .map(|h| {
            Side::BOTH.map(|side| {
                let boom = rig.boom(side);
                let face_in_base = &frames[usize::from(side == Side::Right)];
                let collar = face_in_base * Point3::from(h.collar_in_face_mm);
                let dir = face_in_base.rotation * h.direction_in_face;
                let task = Task::hole(collar.coords, dir);
                let out = solve(boom, &task, None, opts);
                if out.solved {
                    Ok(out.joints)
                } else {
                    Err(format!(
                        "{side} boom: {}",
                        diagnose(boom, &task, &out, opts)
                    ))
                }
            })
        })
        .collect()
}
