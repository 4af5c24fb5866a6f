//! What the sensors read in a scenario: ideal readings by aiming on the true pose, then
//! seeded noise per encoder, on the feed and on a tilt sensor.
//!
//! The ideal readings are those of both booms aligned with their lasers from the TRUE
//! carriage pose (the foundation issue's aiming, with the face at each laser where the
//! scenario puts it). Noise is then added in the user's units, as a real sensor errs:
//! degrees on r1..r5, millimetres on r6, degrees on the roll a tilt sensor reports.
//!
//! **How the operator aligns.** Aiming fixes five conditions; the sixth freedom, the feed's
//! turn θ about its laser, is the operator's habit. The single-boom method's assumption
//! θ = 0 only makes sense for an operator who keeps the feed upright, as in the paper's
//! example (θ_L = 3.38°). So the what-if aims each boom to the alignment nearest a
//! preferred configuration, by default the paper's own alignment readings
//! ([`AlignmentHabit::paper`]); the IK's default (nearest the reference position) turns the
//! feed by some 50-75° about the laser, which no operator does.

use super::rng::Stream;
use super::scenario::Scenario;
use crate::ik::aim::{aim_error, alignment_task};
use crate::ik::{AimError, IkOptions, solve};
use crate::kinematics::Pose;
use crate::locate::attitude::roll;
use crate::rig::reading::Readings;
use crate::rig::{JointVector, Rig, Side};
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

impl NoiseModel {
    /// The what-if's default sensor noise: 0.05° per encoder, 1 mm on the feed, 0.2° on the
    /// tilt sensor (`jumbo whatif --help`).
    pub const DEFAULT: NoiseModel = NoiseModel {
        encoder_deg: 0.05,
        feed_mm: 1.0,
        tilt_deg: 0.2,
    };
}

/// One scenario's sensor data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensed {
    /// Left boom readings, noisy.
    pub left: Readings,
    /// Right boom readings, noisy.
    pub right: Readings,
    /// The tilt sensor's carriage roll (docs/METHOD.md convention), radians, noisy.
    pub tilt_roll_rad: f64,
    /// The true roll, radians.
    pub true_roll_rad: f64,
}

/// Aiming tolerances tight enough that a noise-free what-if is exact to well below 1e-6 mm,
/// and margins that keep every aligned joint 0.5° (the feed 5 mm) inside its range: an
/// operator does not align against a stop, and noise of a few σ then cannot push a reading
/// out of range (which `locate` rejects as bad input).
pub fn aim_options() -> IkOptions {
    IkOptions {
        margin_rad: 0.5_f64.to_radians(),
        margin_mm: 5.0,
        tol_position_mm: 1e-9,
        tol_angle_rad: 1e-12,
        ..IkOptions::default()
    }
}

/// The configuration each boom's alignment is drawn towards (left, right); `None` is the
/// IK's default, the reference position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlignmentHabit(pub [Option<JointVector>; 2]);

impl AlignmentHabit {
    /// The paper's alignment (docs/METHOD.md, Reproduction readings) on `rig`, where those readings are
    /// valid joint positions of it.
    pub fn paper(rig: &Rig) -> AlignmentHabit {
        let obs = crate::obs::paper_observation();
        let r = [obs.left_readings(), obs.right_readings()];
        AlignmentHabit(std::array::from_fn(|k| {
            r[k].and_then(|r| rig.boom(Side::BOTH[k]).joints_from_readings(&r).ok())
        }))
    }
}

/// Readings of one boom aligned with its laser from `carriage_in_face` (the truth), with the
/// face at Z_G = `face_z` at that laser, in the alignment nearest `habit`.
pub fn aim_side(
    rig: &Rig,
    site: &Site,
    carriage_in_face: &Pose,
    side: Side,
    face_z: f64,
    habit: &AlignmentHabit,
) -> Result<Readings, AimError> {
    // Only whether an aim fails matters here, not its closest attempt.
    let opts = IkOptions {
        prove_out_of_reach: true,
        ..aim_options()
    };
    let k = if side == Side::Left { 0 } else { 1 };
    let boom = rig.boom(side);
    let task = alignment_task(boom, carriage_in_face, site.laser(side), face_z);
    let sol = solve(boom, &task, habit.0[k].as_ref(), &opts);
    if !sol.solved {
        return Err(aim_error(boom, &sol.joints, &sol.error, &opts));
    }
    Ok(boom.readings_from_joints(&sol.joints))
}

/// Readings of both booms aligned with their lasers from `carriage_in_face` (the truth), with
/// the face at Z_G = 0 at the left laser and −`left_ahead_mm` at the right, each boom in the
/// alignment nearest `habit`.
pub fn ideal_readings(
    rig: &Rig,
    site: &Site,
    carriage_in_face: &Pose,
    left_ahead_mm: f64,
    habit: &AlignmentHabit,
) -> Result<[Readings; 2], AimError> {
    Ok([
        aim_side(rig, site, carriage_in_face, Side::Left, 0.0, habit)?,
        aim_side(
            rig,
            site,
            carriage_in_face,
            Side::Right,
            -left_ahead_mm,
            habit,
        )?,
    ])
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
    habit: &AlignmentHabit,
    s: &mut Stream,
) -> Result<Sensed, AimError> {
    let ideal = ideal_readings(rig, site, pose, scenario.left_ahead_mm, habit)?;
    Ok(sense(&ideal, pose, noise, s))
}
