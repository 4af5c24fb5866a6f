//! Input checks: everything that would make the QP meaningless is refused here, with the
//! numbers, before anything is assembled.

use std::collections::HashSet;

use super::error::DepthError;
use super::model::{DepthInput, HoleInput};

/// How far from 1 a direction's length may be.
const UNIT_TOLERANCE: f64 = 1e-6;

/// Checks a whole programme: at least one hole, unique ids, finite numbers, unit
/// directions into the rock, non-empty non-negative length ranges, valid neighbour pairs,
/// a positive deviation weight and a non-negative smoothness weight.
pub fn validate(input: &DepthInput) -> Result<(), DepthError> {
    if input.holes.is_empty() {
        return Err(DepthError::NoHoles);
    }
    finite("target plane", "z_target_mm", input.z_target_mm)?;
    let weights = [
        ("deviation_weight", input.deviation_weight, true),
        ("smoothness_weight", input.smoothness_weight, false),
    ];
    for (name, value, strictly_positive) in weights {
        let too_small = if strictly_positive {
            value <= 0.0
        } else {
            value < 0.0
        };
        if !value.is_finite() || too_small {
            return Err(DepthError::BadSetting { name, value });
        }
    }
    let mut ids = HashSet::with_capacity(input.holes.len());
    for hole in &input.holes {
        if !ids.insert(hole.id.as_str()) {
            return Err(DepthError::DuplicateId {
                id: hole.id.clone(),
            });
        }
        validate_hole(hole)?;
    }
    let count = input.holes.len();
    for &(i, j) in &input.neighbours {
        if i == j || i >= count || j >= count {
            return Err(DepthError::BadNeighbour { i, j, count });
        }
    }
    Ok(())
}

fn validate_hole(hole: &HoleInput) -> Result<(), DepthError> {
    let c = &hole.collar_in_face_mm;
    let u = &hole.direction_in_face;
    let [min_mm, max_mm] = hole.length_bounds_mm;
    let numbers = [
        ("collar x", c.x),
        ("collar y", c.y),
        ("collar z", c.z),
        ("direction x", u.x),
        ("direction y", u.y),
        ("direction z", u.z),
        ("design length", hole.design_length_mm),
        ("overdrill", hole.overdrill_mm),
        ("min length", min_mm),
        ("max length", max_mm),
    ];
    for (field, value) in numbers {
        finite(&hole.id, field, value)?;
    }
    let norm = u.norm();
    if (norm - 1.0).abs() > UNIT_TOLERANCE {
        return Err(DepthError::NotUnit {
            id: hole.id.clone(),
            norm,
        });
    }
    if u.z <= 0.0 {
        return Err(DepthError::NotIntoRock {
            id: hole.id.clone(),
            u_z: u.z,
        });
    }
    if min_mm > max_mm || min_mm < 0.0 {
        return Err(DepthError::BoundsInverted {
            id: hole.id.clone(),
            min_mm,
            max_mm,
        });
    }
    Ok(())
}

fn finite(id: &str, field: &'static str, value: f64) -> Result<(), DepthError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(DepthError::NonFinite {
            id: id.to_string(),
            field,
            value,
        })
    }
}
