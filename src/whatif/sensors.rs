//! What the sensors read in a scenario: ideal readings by aiming on the true pose, then
//! seeded noise per encoder, on the feed and on a tilt sensor.
//!
//! The ideal readings are those of both booms aligned with their lasers from the TRUE
//! carriage pose (the foundation issue's aiming, with the face at each laser where the
//! scenario puts it). Noise is then added in the user's units, as a real sensor errs:
//! degrees on r1..r5, millimetres on r6, degrees on the roll a tilt sensor reports.

use super::rng::Stream;
use super::scenario::Scenario;
use crate::ik::{AimError, IkOptions, aim};
use crate::kinematics::Pose;
use crate::locate::attitude::roll;
use crate::rig::reading::Readings;
use crate::rig::{Rig, Side};
use crate::site::Site;

/// Standard deviations of the sensor noise, in the user's units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NoiseModel {
    /// Each boom angle encoder (r1..r5), degrees.
    pub encoder_deg: f64,
    /// The feed extension (r6), mm.
    pub feed_mm: f64,
    /// The carriage tilt sensor's roll, degrees.
    pub tilt_deg: f64,
}

/// One scenario's sensor data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensed {
    /// Left boom readings, noisy.
    pub left: Readings,
    /// Right boom readings, noisy.
    pub right: Readings,
    /// The tilt sensor's carriage roll (METHOD.md convention), radians, noisy.
    pub tilt_roll_rad: f64,
    /// The true roll, radians.
    pub true_roll_rad: f64,
}

/// Aiming tolerances tight enough that a noise-free what-if is exact to well below 1e-6 mm.
pub fn aim_options() -> IkOptions {
    IkOptions {
        tol_position_mm: 1e-9,
        tol_angle_rad: 1e-12,
        ..IkOptions::default()
    }
}

/// Readings of both booms aligned with their lasers from `carriage_in_face` (the truth), with
/// the face at Z_G = 0 at the left laser and −`left_ahead_mm` at the right.
pub fn ideal_readings(
    rig: &Rig,
    site: &Site,
    carriage_in_face: &Pose,
    left_ahead_mm: f64,
) -> Result<[Readings; 2], AimError> {
    let opts = aim_options();
    let mut out = [[0.0; 6]; 2];
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let face_z = if side == Side::Left {
            0.0
        } else {
            -left_ahead_mm
        };
        let boom = rig.boom(side);
        let q = aim(boom, carriage_in_face, site.laser(side), face_z, &opts)?;
        out[k] = boom.readings_from_joints(&q);
    }
    Ok(out)
}

/// Adds noise to `ideal` from `s`. Always draws 13 values (6 per boom, then the tilt), so
/// the stream layout is the same whatever the noise levels or the methods chosen.
pub fn sense(
    ideal: &[Readings; 2],
    carriage_in_face: &Pose,
    noise: &NoiseModel,
    s: &mut Stream,
) -> Sensed {
    let mut noisy = *ideal;
    for boom in &mut noisy {
        for (i, r) in boom.iter_mut().enumerate() {
            let sigma = if i < 5 {
                noise.encoder_deg
            } else {
                noise.feed_mm
            };
            *r += s.gauss(sigma);
        }
    }
    let true_roll_rad = roll(&carriage_in_face.rotation);
    let tilt_roll_rad = true_roll_rad + s.gauss(noise.tilt_deg).to_radians();
    Sensed {
        left: noisy[0],
        right: noisy[1],
        tilt_roll_rad,
        true_roll_rad,
    }
}

/// The scenario's truth and its readings, or why the booms cannot align from it.
pub fn sense_scenario(
    rig: &Rig,
    site: &Site,
    pose: &Pose,
    scenario: &Scenario,
    noise: &NoiseModel,
    s: &mut Stream,
) -> Result<Sensed, AimError> {
    let ideal = ideal_readings(rig, site, pose, scenario.left_ahead_mm)?;
    Ok(sense(&ideal, pose, noise, s))
}
