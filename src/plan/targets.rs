//! Joint targets for every (hole, boom) pair: the collar and direction expressed in the
//! boom's base frame, solved by the IK inside the ranges less the margins. An unreachable
//! pair is a reason, not an error.

use nalgebra::{Point3, Translation3};

use super::collars::PlacedHole;
use crate::ik::{IkOptions, IkOutcome, Task, diagnose, solve};
use crate::kinematics::Pose;
use crate::rig::{JointVector, Rig, Side};

/// The joints of one (hole, boom) pair, or why there are none.
pub type Target = Result<JointVector, String>;

/// The hole task of `hole` in the base frame of `side`'s boom.
pub fn hole_task(rig: &Rig, carriage_in_face: &Pose, hole: &PlacedHole, side: Side) -> Task {
    let boom = rig.boom(side);
    let face_in_base = (carriage_in_face * Translation3::from(boom.base_in_carriage)).inverse();
    let collar = face_in_base * Point3::from(hole.collar_in_face_mm);
    Task::hole(
        collar.coords,
        face_in_base.rotation * hole.direction_in_face,
    )
}

/// Joints for `task` on `side`'s boom, preferring `preferred` (the reference position when
/// `None`).
pub fn solve_target(
    rig: &Rig,
    side: Side,
    task: &Task,
    preferred: Option<&JointVector>,
    opts: &IkOptions,
) -> Target {
    let boom = rig.boom(side);
    let out = solve(boom, task, preferred, opts);
    if out.solved {
        Ok(out.joints)
    } else {
        Err(format!("{side} boom: {}", diagnose(boom, task, &out, opts)))
    }
}

/// Why a boom's target was not diagnosed: the other boom reaches the hole, so the costly
/// blocking-joint diagnosis is skipped (see [`needs_diagnosis`]).
pub const NOT_DIAGNOSED: &str = "out of reach (not diagnosed: the other boom reaches it)";

/// Whether `t` is a failure whose reason was skipped because the other boom reached the hole.
pub fn needs_diagnosis(t: &Target) -> bool {
    matches!(t, Err(r) if r.ends_with(NOT_DIAGNOSED))
}

/// Targets for `holes` on both booms (`[left, right]` per hole). The blocking joint is
/// diagnosed only for holes neither boom reaches: for the others the reason is never shown.
pub fn joint_targets(
    rig: &Rig,
    carriage_in_face: &Pose,
    holes: &[PlacedHole],
    opts: &IkOptions,
) -> Vec<[Target; 2]> {
    use rayon::prelude::*;
    let tasks: Vec<[Task; 2]> = holes
        .iter()
        .map(|h| Side::BOTH.map(|side| hole_task(rig, carriage_in_face, h, side)))
        .collect();
    // Every (hole, boom) pair is independent: solve them on every core. An out-of-reach
    // pair would cost every seed, about 70 times a reached one, so after its first seed
    // fails the solve tries to prove it out of reach (`ik::reach_proof`, sound: such a
    // pair fails with every seed) and stops there. Its outcome is then the first seed's end,
    // so a hole neither boom reaches is solved again with every seed, for the diagnosis to
    // read the same outcome as without the proof. The results do not depend on the thread
    // count.
    let quick = IkOptions {
        prove_out_of_reach: true,
        ..opts.clone()
    };
    let solve_pair = |j: usize, opts: &IkOptions| {
        let side = Side::BOTH[j % 2];
        solve(rig.boom(side), &tasks[j / 2][j % 2], None, opts)
    };
    let mut outs: Vec<IkOutcome> = (0..2 * holes.len())
        .into_par_iter()
        .map(|j| solve_pair(j, &quick))
        .collect();
    let again: Vec<usize> = (0..holes.len())
        .filter(|&h| !outs[2 * h].solved && !outs[2 * h + 1].solved)
        .flat_map(|h| [2 * h, 2 * h + 1])
        .collect();
    let full: Vec<IkOutcome> = again.par_iter().map(|&j| solve_pair(j, opts)).collect();
    for (j, o) in again.into_iter().zip(full) {
        outs[j] = o;
    }
    outs.chunks_exact(2)
        .zip(&tasks)
        .map(|(outs, tasks)| {
            let any = outs.iter().any(|o| o.solved);
            Side::BOTH.map(|side| {
                let k = usize::from(side == Side::Right);
                let boom = rig.boom(side);
                match (&outs[k], any) {
                    (o, _) if o.solved => Ok(o.joints),
                    (_, true) => Err(format!("{side} boom: {NOT_DIAGNOSED}")),
                    (o, false) => Err(format!(
                        "{side} boom: {}",
                        diagnose(boom, &tasks[k], o, opts)
                    )),
                }
            })
        })
        .collect()
}

/// Other preferred configurations to try when the nearest-to-reference solution is too close
/// to the rock or the carriage: the reference with the boom rotation θ3 at 10, 30, 50, 70 and
/// 90 % of its range, which turns the feed to another side of the hole.
pub fn alternative_preferences(rig: &Rig, side: Side) -> Vec<JointVector> {
    let boom = rig.boom(side);
    let j = &boom.joints[2];
    [0.1, 0.3, 0.5, 0.7, 0.9]
        .iter()
        .map(|f| {
            let mut q = boom.reference();
            q[2] = j.min + f * j.span();
            q
        })
        .collect()
}
