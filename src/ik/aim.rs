//! Aiming: the joints that align a boom with its laser, for a known carriage pose.
//!
//! Given T_C^G (the carriage in the face frame) and the face position at the laser, find a
//! joint vector that puts the drill axis parallel to the laser (Z_G), the laser through the
//! feed's target, and the bit on the face, inside the ranges. These are five conditions; the
//! sixth freedom (the feed's rotation about the laser, θ of eq. 9) is fixed by the solver's
//! criterion: the configuration closest to the rig's reference position (Fig. 10) in the
//! range-normalised metric (see [`super::solver`]).
//!
//! Aiming is how tests and the what-if make ideal sensor readings from a known pose.

use nalgebra::{Point3, Translation3, Vector2, Vector3};

use super::solver::{IkOptions, solve};
use super::task::{BitRegion, Row, Task, TaskError};
use crate::kinematics::Pose;
use crate::rig::{Boom, JointVector, Side};

/// No joint vector inside the ranges aligns the boom with its laser.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{side} boom cannot align with its laser from this carriage pose: best attempt misses by {position_mm:.3} mm and {angle_deg:.4} deg (joints at a limit: {limited})"
)]
pub struct AimError {
    /// The boom.
    pub side: Side,
    /// Remaining position error, mm.
    pub position_mm: f64,
    /// Remaining axis error, degrees.
    pub angle_deg: f64,
    /// Names of the joints pinned at a limit in the best attempt, or "none".
    pub limited: String,
    /// The best joint vector found.
    pub best: JointVector,
}

/// The alignment task of `boom` in its base frame: laser at `laser` (X_G, Y_G in mm) and the
/// face at Z_G = `face_z` there, for the carriage at `carriage_in_face`.
pub fn alignment_task(
    boom: &Boom,
    carriage_in_face: &Pose,
    laser: Vector2<f64>,
    face_z: f64,
) -> Task {
    let base_in_face = carriage_in_face * Translation3::from(boom.base_in_carriage);
    let face_in_base = base_in_face.inverse();
    let axis = |e: Vector3<f64>| face_in_base.rotation * e;
    let (xg, yg, zg) = (axis(Vector3::x()), axis(Vector3::y()), axis(Vector3::z()));
    let laser_in_base = (face_in_base * Point3::new(laser.x, laser.y, face_z)).coords;
    let target = boom.target_on_feed();
    let bit = Vector3::zeros();
    Task {
        rows: [
            Row::Axis {
                dir: xg,
                target: 0.0,
            },
            Row::Axis {
                dir: yg,
                target: 0.0,
            },
            Row::Point {
                on_feed: target,
                dir: xg,
                target: xg.dot(&laser_in_base),
            },
            Row::Point {
                on_feed: target,
                dir: yg,
                target: yg.dot(&laser_in_base),
            },
            Row::Point {
                on_feed: bit,
                dir: zg,
                target: zg.dot(&laser_in_base),
            },
        ],
        forward: zg,
        // The target is on the laser and the feed along it, so the bit is within the
        // target's offset of where the laser meets the face.
        bit: BitRegion {
            centre: laser_in_base,
            radius_mm: target.norm(),
        },
    }
}

/// Joints that align `boom` with its laser (see the module docs for the rule that fixes the
/// free rotation).
pub fn aim(
    boom: &Boom,
    carriage_in_face: &Pose,
    laser: Vector2<f64>,
    face_z: f64,
    opts: &IkOptions,
) -> Result<JointVector, AimError> {
    let task = alignment_task(boom, carriage_in_face, laser, face_z);
    let out = solve(boom, &task, None, opts);
    if out.solved {
        return Ok(out.joints);
    }
    Err(aim_error(boom, &out.joints, &out.error, opts))
}

/// The error of an aim of `boom` that failed with best attempt `q` missing by `error`: the
/// joints pinned at a limit of `opts`' ranges are named.
pub fn aim_error(boom: &Boom, q: &JointVector, error: &TaskError, opts: &IkOptions) -> AimError {
    let bounds = super::bounds::Bounds::new(boom, opts.margin_rad, opts.margin_mm);
    let limited: Vec<&str> = (0..q.len())
        .filter(|&i| bounds.at_bound(q, i))
        .map(|i| boom.joints[i].name.as_str())
        .collect();
    AimError {
        side: boom.side,
        position_mm: error.position_mm,
        angle_deg: error.angle_rad.to_degrees(),
        limited: if limited.is_empty() {
            "none".into()
        } else {
            limited.join(", ")
        },
        best: *q,
    }
}
