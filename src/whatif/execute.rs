//! The plan-free hole error: joint targets from the ESTIMATED pose for the design lengths,
//! drilled on the TRUE pose. (`jumbo whatif` drills the scenario plan instead, with
//! [`super::drill`]; this is the same measurement without planning, kept for callers that
//! want positioning error alone.)
//!
//! For each hole the planner places the collar on the face it believes in (the located face,
//! or a flat face through the aligned laser for a single-boom method), expresses collar and
//! direction in the boom's base frame through the estimated T_C^G, and solves the IK. The
//! rig then executes those joints from where it really stands: forward kinematics through
//! the true T_C^G gives the drill line actually drilled. Its collar is where that line meets
//! the true face and its bottom lies one hole length further along it; the design hole is
//! the pattern's line placed on the true face the same way. Each hole goes to the boom on
//! its half of the face (+X_G: left), or to the other boom if that one cannot reach it.

use nalgebra::{Point3, Translation3, Vector3};

use crate::face::Face;
use crate::ik::{IkOptions, Task, solve};
use crate::kinematics::Pose;
use crate::pattern::Pattern;
use crate::rig::{JointVector, Rig, Side};

/// Warm starts for the IK: the joints of every (hole, boom) at a nominal pose.
#[derive(Debug, Clone, PartialEq)]
pub struct WarmStarts {
    /// `[left, right]` per hole, `None` where the nominal pose could not reach.
    pub joints: Vec<[Option<JointVector>; 2]>,
}

impl WarmStarts {
    /// Solves every (hole, boom) from `carriage_in_face` on a flat face at Z_G = 0.
    pub fn at(rig: &Rig, pattern: &Pattern, carriage_in_face: &Pose, opts: &IkOptions) -> Self {
        let flat = Face::flat(0.0);
        let joints = (0..pattern.holes.len())
            .map(|i| {
                Side::BOTH.map(|side| {
                    let task = hole_task(rig, pattern, i, side, carriage_in_face, &flat);
                    let out = solve(rig.boom(side), &task, None, opts);
                    out.solved.then_some(out.joints)
                })
            })
            .collect();
        WarmStarts { joints }
    }

    /// No warm starts (every solve is cold), for a pattern of `holes` holes.
    pub fn none(holes: usize) -> Self {
        WarmStarts {
            joints: vec![[None, None]; holes],
        }
    }
}

/// Where one hole really went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoleOutcome {
    /// Index in the pattern.
    pub index: usize,
    /// The half of the face the hole is on (+X_G: left).
    pub half: Side,
    /// The boom that drilled it, or `None` if neither can reach it from the estimated pose.
    pub boom: Option<Side>,
    /// Distance between the drilled and the design collar on the true face, mm.
    pub collar_error_mm: f64,
    /// Distance between the drilled and the design hole bottom, mm.
    pub bottom_error_mm: f64,
    /// The joints the boom drilled it with.
    pub joints: Option<JointVector>,
}

/// The pose and face the planner believes, and the truth.
#[derive(Debug, Clone, Copy)]
pub struct Belief {
    /// Estimated T_C^G.
    pub estimated_pose: Pose,
    /// The face the planner places collars on.
    pub estimated_face: Face,
    /// True T_C^G.
    pub true_pose: Pose,
    /// The true face.
    pub true_face: Face,
}

fn design_line(pattern: &Pattern, i: usize) -> (Vector3<f64>, Vector3<f64>) {
    let h = &pattern.holes[i];
    let p = Vector3::new(h.collar_in_face_mm.x, h.collar_in_face_mm.y, 0.0);
    (p, h.direction_in_face.into_inner())
}

/// The IK task of hole `i` for `side`, placed on `face`, seen from `carriage_in_face`.
fn hole_task(
    rig: &Rig,
    pattern: &Pattern,
    i: usize,
    side: Side,
    carriage_in_face: &Pose,
    face: &Face,
) -> Task {
    let (p, u) = design_line(pattern, i);
    let collar = face.intersect(p, u).unwrap_or(p);
    let base_in_face = carriage_in_face * Translation3::from(rig.boom(side).base_in_carriage);
    let face_in_base = base_in_face.inverse();
    let collar_in_base = face_in_base * Point3::from(collar);
    Task::hole(collar_in_base.coords, face_in_base.rotation * u)
}

/// Plans every hole of `pattern` from the belief's estimate and drills it on its truth.
pub fn execute(
    rig: &Rig,
    pattern: &Pattern,
    belief: &Belief,
    warm: &WarmStarts,
    opts: &IkOptions,
) -> Vec<HoleOutcome> {
    (0..pattern.holes.len())
        .map(|i| execute_hole(rig, pattern, i, belief, warm, opts))
        .collect()
}

fn execute_hole(
    rig: &Rig,
    pattern: &Pattern,
    i: usize,
    b: &Belief,
    warm: &WarmStarts,
    opts: &IkOptions,
) -> HoleOutcome {
    let (p, u) = design_line(pattern, i);
    let half = if p.x >= 0.0 { Side::Left } else { Side::Right };
    let mut outcome = HoleOutcome {
        index: i,
        half,
        boom: None,
        collar_error_mm: f64::NAN,
        bottom_error_mm: f64::NAN,
        joints: None,
    };
    for side in [half, half.other()] {
        let task = hole_task(rig, pattern, i, side, &b.estimated_pose, &b.estimated_face);
        let k = usize::from(side == Side::Right);
        let start = warm.joints.get(i).and_then(|w| w[k]);
        let out = solve(rig.boom(side), &task, start.as_ref(), opts);
        if !out.solved {
            continue;
        }
        let boom = rig.boom(side);
        let feed_in_face = b.true_pose
            * Translation3::from(boom.base_in_carriage)
            * boom.feed_in_base(&out.joints);
        let bit = feed_in_face.translation.vector;
        let axis = feed_in_face.rotation.matrix().column(2).into_owned();
        let length = pattern.holes[i].length_mm;
        let drilled = b.true_face.intersect(bit, axis).unwrap_or(bit);
        let design = b.true_face.intersect(p, u).unwrap_or(p);
        outcome.boom = Some(side);
        outcome.joints = Some(out.joints);
        outcome.collar_error_mm = (drilled - design).norm();
        outcome.bottom_error_mm = ((drilled + axis * length) - (design + u * length)).norm();
        break;
    }
    outcome
}
