//! Checking a resolved pattern: ids, collars inside the profile, hole axes apart, contour
//! bottoms within the look-out allowance; and warnings a planner should read.
//!
//! Infeasible is not bad input here: every problem is a [`Finding`] carrying the numbers,
//! and the caller decides what to do with errors.

use std::collections::HashMap;

use super::finding::Finding;
use super::geometry::{nearest_boundary, segment_distance};
use super::holmberg;
use super::model::HoleKind;
use super::resolve::{Hole, Pattern};

/// The limits a pattern is checked against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Smallest allowed distance between two hole axes anywhere along their length, mm.
    /// Pairs of cut and relief holes are exempt (they sit close on purpose) but must still
    /// not cross.
    pub min_axis_distance_mm: f64,
    /// How far a contour-hole bottom may leave the profile, as a function of hole length:
    /// a constant part, mm.
    pub look_out_base_mm: f64,
    /// … plus this many mm per metre of hole length.
    pub look_out_per_m_mm: f64,
}

/// Default smallest axis distance outside the cut, mm: about five bit diameters of a
/// 45 mm bit, the distance under which drillers expect holes to break into each other or
/// a detonation to propagate (a planner's default; give your own with `--min-axis-distance`).
pub const DEFAULT_MIN_AXIS_DISTANCE_MM: f64 = 200.0;

impl Default for Limits {
    fn default() -> Self {
        Self {
            min_axis_distance_mm: DEFAULT_MIN_AXIS_DISTANCE_MM,
            look_out_base_mm: holmberg::LOOK_OUT_BASE_MM,
            look_out_per_m_mm: holmberg::LOOK_OUT_PER_M_MM,
        }
    }
}

impl Limits {
    /// The largest distance a contour bottom may lie outside the profile for a hole of
    /// `length_mm`.
    pub fn look_out_allowance_mm(&self, length_mm: f64) -> f64 {
        self.look_out_base_mm + self.look_out_per_m_mm * length_mm / 1000.0
    }
}

/// Slack for rounding in written coordinates, mm.
const SLACK_MM: f64 = 1e-6;

/// Checks `pattern` against `limits`; errors first is not guaranteed, order is by check.
pub fn validate(pattern: &Pattern, limits: &Limits) -> Vec<Finding> {
    let mut out = Vec::new();
    check_ids(pattern, &mut out);
    check_collars(pattern, &mut out);
    check_axes(pattern, limits, &mut out);
    check_contour_bottoms(pattern, limits, &mut out);
    check_advisories(pattern, &mut out);
    out
}

fn check_ids(pattern: &Pattern, out: &mut Vec<Finding>) {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (i, h) in pattern.holes.iter().enumerate() {
        if h.id.trim().is_empty() {
            out.push(Finding::hole_error(i, "id", "hole id is empty"));
        } else if let Some(first) = seen.insert(h.id.as_str(), i) {
            seen.insert(h.id.as_str(), first);
            out.push(Finding::hole_error(
                i,
                "id",
                format!("duplicate hole id \"{}\"", h.id),
            ));
        }
    }
}

fn check_collars(pattern: &Pattern, out: &mut Vec<Finding>) {
    for (i, h) in pattern.holes.iter().enumerate() {
        if !pattern.profile.contains(h.collar_in_face_mm) {
            let b = nearest_boundary(&pattern.profile, h.collar_in_face_mm);
            out.push(Finding::hole_error(
                i,
                "collar_mm",
                format!(
                    "hole \"{}\": collar ({:.1}, {:.1}) lies {:.1} mm outside the profile",
                    h.id, h.collar_in_face_mm.x, h.collar_in_face_mm.y, b.signed_distance_mm
                ),
            ));
        }
    }
}

fn check_axes(pattern: &Pattern, limits: &Limits, out: &mut Vec<Finding>) {
    let holes = &pattern.holes;
    for j in 0..holes.len() {
        for i in 0..j {
            let (a, b) = (&holes[i], &holes[j]);
            let (dist, s, _) = segment_distance(
                a.collar_3d_mm(),
                a.bottom_in_face_mm(),
                b.collar_3d_mm(),
                b.bottom_in_face_mm(),
            );
            let depth = a.depth_mm() * s;
            let touching = (a.bit_mm + b.bit_mm) / 2.0;
            if dist < touching - SLACK_MM {
                out.push(Finding::hole_error(
                    j,
                    "collar_mm",
                    format!(
                        "holes \"{}\" and \"{}\" cross: axes {:.0} mm apart at depth {:.0} mm, holes of {} and {} mm need {:.0} mm",
                        a.id, b.id, dist, depth, a.bit_mm, b.bit_mm, touching
                    ),
                ));
            } else if !(a.kind.is_cut_family() && b.kind.is_cut_family())
                && dist < limits.min_axis_distance_mm - SLACK_MM
            {
                out.push(Finding::hole_error(
                    j,
                    "collar_mm",
                    format!(
                        "holes \"{}\" and \"{}\" are too close: axes {:.0} mm apart at depth {:.0} mm, minimum {:.0} mm",
                        a.id, b.id, dist, depth, limits.min_axis_distance_mm
                    ),
                ));
            }
        }
    }
}

fn check_contour_bottoms(pattern: &Pattern, limits: &Limits, out: &mut Vec<Finding>) {
    for (i, h) in pattern.holes.iter().enumerate() {
        if h.kind != HoleKind::Contour {
            continue;
        }
        let outside = nearest_boundary(&pattern.profile, h.bottom_xy_mm()).signed_distance_mm;
        let allowed = limits.look_out_allowance_mm(h.length_mm);
        if outside > allowed + SLACK_MM {
            out.push(Finding::hole_error(
                i,
                "direction",
                format!(
                    "contour hole \"{}\": bottom lies {:.0} mm outside the profile, the look-out allows {:.0} mm for {:.0} mm of hole",
                    h.id, outside, allowed, h.length_mm
                ),
            ));
        }
    }
}

fn check_advisories(pattern: &Pattern, out: &mut Vec<Finding>) {
    if !pattern.holes.iter().any(|h| h.kind == HoleKind::Cut) {
        out.push(Finding::warning(
            None,
            Some("holes"),
            "the pattern has no cut holes",
        ));
    }
    for (i, h) in pattern.holes.iter().enumerate() {
        if h.kind == HoleKind::Lifter && !looks_down(h) {
            out.push(Finding::warning(
                Some(i),
                Some("direction"),
                format!(
                    "lifter \"{}\" has no look-down: its bottom is not below its collar",
                    h.id
                ),
            ));
        }
    }
}

fn looks_down(h: &Hole) -> bool {
    h.direction_in_face.y < 0.0
}
