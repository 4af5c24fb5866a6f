//! From solved lengths back to holes: bottoms, deviations, compensations, which bounds are
//! active, and the flatness of the face they make.

use super::error::DepthError;
use super::model::DepthInput;
use super::outcome::{DepthPlan, Flatness, HoleDepth, LengthLimit};
use super::solve::QpSolution;

/// A length within this many mm of a bound counts as sitting on it. Interior-point
/// solutions approach an active bound to about 1e-6 mm; a micron is far below anything a
/// drill can hold.
pub const ACTIVE_TOLERANCE_MM: f64 = 1e-3;

/// Describes the holes of `input` drilled to the lengths of `solution`.
pub fn evaluate(input: &DepthInput, solution: &QpSolution) -> Result<DepthPlan, DepthError> {
    if solution.lengths_mm.len() != input.holes.len() {
        return Err(DepthError::MalformedProblem {
            reason: format!(
                "{} lengths for {} holes",
                solution.lengths_mm.len(),
                input.holes.len()
            ),
        });
    }
    let holes: Vec<HoleDepth> = input
        .holes
        .iter()
        .zip(&solution.lengths_mm)
        .map(|(hole, &length_mm)| {
            let bottom = hole.bottom_in_face_mm(length_mm);
            let deviation_mm = bottom.z - input.z_target_mm;
            let [min_mm, max_mm] = hole.length_bounds_mm;
            let limit = if (length_mm - max_mm).abs() <= ACTIVE_TOLERANCE_MM {
                Some(LengthLimit::Max)
            } else if (length_mm - min_mm).abs() <= ACTIVE_TOLERANCE_MM {
                Some(LengthLimit::Min)
            } else {
                None
            };
            HoleDepth {
                id: hole.id.clone(),
                length_mm,
                bottom_in_face_mm: bottom,
                deviation_mm,
                miss_mm: deviation_mm - hole.overdrill_mm,
                compensation_mm: length_mm - hole.design_length_mm,
                limit,
            }
        })
        .collect();
    let flatness = flatness(&holes, &input.neighbours);
    Ok(DepthPlan {
        holes,
        flatness,
        status: solution.status,
        objective_mm2: solution.objective_mm2,
        iterations: solution.iterations,
    })
}

fn flatness(holes: &[HoleDepth], neighbours: &[(usize, usize)]) -> Flatness {
    let n = holes.len().max(1) as f64;
    let misses = holes.iter().map(|h| h.miss_mm);
    let bottoms = holes.iter().map(|h| h.bottom_in_face_mm.z);
    let (lo, hi) = min_max(misses.clone());
    let step = |&(i, j): &(usize, usize)| match (holes.get(i), holes.get(j)) {
        (Some(a), Some(b)) => (a.miss_mm - b.miss_mm).abs(),
        _ => 0.0,
    };
    let (z_lo, z_hi) = min_max(bottoms);
    Flatness {
        max_abs_miss_mm: misses.clone().fold(0.0, |m, e| m.max(e.abs())),
        rms_miss_mm: (misses.map(|e| e * e).sum::<f64>() / n).sqrt(),
        miss_range_mm: hi - lo,
        max_neighbour_step_mm: neighbours.iter().map(step).fold(0.0, f64::max),
        bottom_z_range_mm: [z_lo, z_hi],
        limited_holes: holes.iter().filter(|h| h.limit.is_some()).count(),
    }
}

fn min_max(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if lo.is_finite() { (lo, hi) } else { (0.0, 0.0) }
}
