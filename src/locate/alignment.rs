//! One aligned boom: its readings turned into T_C^L at θ = 0 (eq. 4-6) and L (eq. 7).

use nalgebra::Vector2;

use super::{Inputs, LocateError};
use crate::kinematics::Pose;
use crate::rig::{JointVector, Side};

/// What one aligned boom tells about the carriage.
#[derive(Debug, Clone, PartialEq)]
pub struct Alignment {
    /// The boom.
    pub side: Side,
    /// Its joint vector.
    pub joints: JointVector,
    /// T_6^C: the feed in the carriage frame (eq. 4).
    pub feed_in_carriage: Pose,
    /// T_C^L at θ = 0 (eq. 6).
    pub carriage_in_laser: Pose,
    /// The laser point O_L or O_R on the face, (X_G, Y_G).
    pub laser: Vector2<f64>,
}

impl Alignment {
    /// (`T_C^L[0,3]`, `T_C^L[1,3]`): O_C seen from the laser in the laser frame at θ = 0.
    pub fn offset(&self) -> Vector2<f64> {
        self.carriage_in_laser.translation.vector.xy()
    }

    /// L of eq. (7): the distance from O_C to the laser, invariant under θ.
    pub fn distance(&self) -> f64 {
        self.offset().norm()
    }

    /// T_C^G on this side for a rotation θ about the laser (eq. 10-11):
    /// Trans(U_s, V_s, 0) · RotZ(θ) · T_C^s. Its Z_G = 0 is the face at this laser.
    pub fn carriage_in_face(&self, theta: f64) -> Pose {
        let turn = Pose::rotation(nalgebra::Vector3::z() * theta);
        let shift = Pose::translation(self.laser.x, self.laser.y, 0.0);
        shift * turn * self.carriage_in_laser
    }
}

/// The alignment of `side`, or an error if its readings are missing or out of range.
pub fn of_side(
    inputs: &Inputs,
    side: Side,
    method: &'static str,
) -> Result<Alignment, LocateError> {
    let readings = match side {
        Side::Left => inputs.left,
        Side::Right => inputs.right,
    }
    .ok_or(LocateError::MissingReadings { method, side })?;
    let boom = inputs.rig.boom(side);
    let joints = boom.joints_from_readings(&readings)?;
    Ok(Alignment {
        side,
        joints,
        feed_in_carriage: boom.feed_in_carriage(&joints),
        carriage_in_laser: boom.carriage_in_laser(&joints),
        laser: inputs.site.laser(side),
    })
}
