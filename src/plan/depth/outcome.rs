//! What the depth stage reports: per hole, its compensated length, bottom, deviation and
//! compensation; for the face, how flat it will come out.
//!
//! Signs and words, used throughout:
//! - *deviation* = bottom Z_G − z_target: positive past the target plane;
//! - *miss* = deviation − overdrill: how far the bottom is from where it should be
//!   (zero when no limit binds; negative when a max length holds it short);
//! - *compensation* = compensated length − design length: positive when the hole is drilled
//!   deeper than the pattern says, e.g. where the current face lags behind.

use nalgebra::Point3;
use serde::Serialize;

use super::solve::{QpFailure, SolveStatus};

/// Which length bound a hole's length sits on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum LengthLimit {
    /// The shortest drillable length.
    Min,
    /// The longest drillable length (rod and feed).
    Max,
}

/// One hole's compensated depth.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HoleDepth {
    /// The hole's id.
    pub id: String,
    /// The compensated length L, mm.
    pub length_mm: f64,
    /// The bottom c + L·u, {G}, mm.
    pub bottom_in_face_mm: Point3<f64>,
    /// Bottom Z_G − z_target, mm, signed (positive past the target plane).
    pub deviation_mm: f64,
    /// Deviation − overdrill, mm, signed (zero when the bottom is on its goal).
    pub miss_mm: f64,
    /// L − design length, mm, signed (positive: drilled deeper than designed).
    pub compensation_mm: f64,
    /// The bound the length sits on (within [`super::ACTIVE_TOLERANCE_MM`]), if any.
    pub limit: Option<LengthLimit>,
}

/// How flat the next face comes out. Misses exclude the intended overdrill; the bottom Z
/// range includes it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Flatness {
    /// max |miss|, mm.
    pub max_abs_miss_mm: f64,
    /// Root-mean-square miss, mm.
    pub rms_miss_mm: f64,
    /// max miss − min miss, mm: the height of the steps left in the new face.
    pub miss_range_mm: f64,
    /// Largest |miss_i − miss_j| over neighbour pairs, mm (0 without pairs).
    pub max_neighbour_step_mm: f64,
    /// Lowest and highest bottom Z_G, mm (overdrill included).
    pub bottom_z_range_mm: [f64; 2],
    /// How many holes sit on a length bound.
    pub limited_holes: usize,
}

/// A solved depth programme.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DepthPlan {
    /// Per hole, in input order.
    pub holes: Vec<HoleDepth>,
    /// The face summary.
    pub flatness: Flatness,
    /// `Solved` or `AlmostSolved`.
    pub status: SolveStatus,
    /// The QP objective at the optimum, mm².
    pub objective_mm2: f64,
    /// Interior-point iterations.
    pub iterations: u32,
}

/// How depth compensation ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum DepthOutcome {
    /// Every hole has a length.
    Planned(DepthPlan),
    /// The solver found no lengths; the status and reason say why.
    Failed(QpFailure),
}
