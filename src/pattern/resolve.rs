//! From the file schema to the resolved pattern: every direction becomes, once, a unit
//! vector in the face frame {G}, and every number is checked to be usable. What cannot be
//! resolved is reported as findings against the hole and field, never guessed.

use nalgebra::{Unit, Vector2, Vector3};

use super::finding::Finding;
use super::geometry::nearest_boundary;
use super::model::{DirectionFile, HoleFile, HoleKind, PatternFile};
use crate::site::Profile;
use crate::units::rad;

/// A resolved pattern: profile, round and holes with unit directions. mm, radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern {
    /// A name for drawings and reports.
    pub name: String,
    /// The design note.
    pub note: String,
    /// The tunnel cross-section, face frame {G}.
    pub profile: Profile,
    /// Design advance, mm.
    pub round_mm: f64,
    /// The holes, in file order.
    pub holes: Vec<Hole>,
}

/// A resolved hole.
#[derive(Debug, Clone, PartialEq)]
pub struct Hole {
    /// Unique id.
    pub id: String,
    /// What it is for.
    pub kind: HoleKind,
    /// Collar (X_G, Y_G) on the design face (Z_G = 0), mm.
    pub collar_in_face_mm: Vector2<f64>,
    /// Drilling direction in {G}, pointing into the rock (z > 0).
    pub direction_in_face: Unit<Vector3<f64>>,
    /// Nominal drilled length, mm.
    pub length_mm: f64,
    /// Bit diameter, mm.
    pub bit_mm: f64,
    /// Charged with explosive.
    pub charged: bool,
}

impl Hole {
    /// The collar as a point of {G} (on the face plane Z_G = 0), mm.
    pub fn collar_3d_mm(&self) -> Vector3<f64> {
        Vector3::new(self.collar_in_face_mm.x, self.collar_in_face_mm.y, 0.0)
    }

    /// The hole bottom in {G}, mm.
    pub fn bottom_in_face_mm(&self) -> Vector3<f64> {
        self.collar_3d_mm() + self.direction_in_face.into_inner() * self.length_mm
    }

    /// The hole bottom projected on the face plane, (X_G, Y_G) mm.
    pub fn bottom_xy_mm(&self) -> Vector2<f64> {
        self.bottom_in_face_mm().xy()
    }

    /// Depth of the bottom along Z_G, mm.
    pub fn depth_mm(&self) -> f64 {
        self.direction_in_face.z * self.length_mm
    }
}

/// Resolves a pattern file, or returns every reason it cannot be.
pub fn resolve(file: &PatternFile) -> Result<Pattern, Vec<Finding>> {
    let mut findings = Vec::new();
    if let Err(m) = file.profile.validate() {
        findings.push(Finding::pattern_error("profile", m));
    }
    if !(file.round_mm.is_finite() && file.round_mm > 0.0) {
        findings.push(Finding::pattern_error(
            "round_mm",
            format!(
                "round_mm must be a positive number of mm, got {}",
                file.round_mm
            ),
        ));
    }
    let mut holes = Vec::with_capacity(file.holes.len());
    for (i, h) in file.holes.iter().enumerate() {
        match resolve_hole(i, h, &file.profile) {
            Ok(hole) => holes.push(hole),
            Err(mut f) => findings.append(&mut f),
        }
    }
    if findings.is_empty() {
        Ok(Pattern {
            name: file.name.clone(),
            note: file.note.clone(),
            profile: file.profile,
            round_mm: file.round_mm,
            holes,
        })
    } else {
        Err(findings)
    }
}

fn resolve_hole(i: usize, h: &HoleFile, profile: &Profile) -> Result<Hole, Vec<Finding>> {
    let mut findings = Vec::new();
    let id = &h.id;
    let mut number = |field: &'static str, what: &str, v: f64, positive: bool| {
        if v.is_nan() {
            findings.push(Finding::hole_error(
                i,
                field,
                format!("hole \"{id}\": {what} is NaN"),
            ));
        } else if !v.is_finite() {
            findings.push(Finding::hole_error(
                i,
                field,
                format!("hole \"{id}\": {what} is not finite ({v})"),
            ));
        } else if positive && v <= 0.0 {
            findings.push(Finding::hole_error(
                i,
                field,
                format!("hole \"{id}\": {what} must be positive, got {v} mm"),
            ));
        }
    };
    number("collar_mm", "collar x", h.collar_mm.0, false);
    number("collar_mm", "collar y", h.collar_mm.1, false);
    number("length_mm", "length_mm", h.length_mm, true);
    number("bit_mm", "bit_mm", h.bit_mm, true);
    if !findings.is_empty() {
        return Err(findings);
    }
    let collar = Vector2::new(h.collar_mm.0, h.collar_mm.1);
    let direction = match &h.direction {
        None => Ok(Vector3::z_axis()),
        Some(d) => direction(d, collar, h.length_mm, profile),
    };
    match direction {
        Ok(direction_in_face) => Ok(Hole {
            id: h.id.clone(),
            kind: h.kind,
            collar_in_face_mm: collar,
            direction_in_face,
            length_mm: h.length_mm,
            bit_mm: h.bit_mm,
            charged: h.charged,
        }),
        Err(m) => Err(vec![Finding::hole_error(
            i,
            "direction",
            format!("hole \"{id}\": {m}"),
        )]),
    }
}

/// How far a written unit vector may be from length 1 (rounding in a hand-written file).
const UNIT_TOLERANCE: f64 = 1e-3;

/// Turns a written direction into a unit vector in {G}. `length_mm` is positive and finite.
pub(super) fn direction(
    d: &DirectionFile,
    collar: Vector2<f64>,
    length_mm: f64,
    profile: &Profile,
) -> Result<Unit<Vector3<f64>>, String> {
    match *d {
        DirectionFile::Unit { x, y, z } => {
            let v = Vector3::new(x, y, z);
            if !v.iter().all(|c| c.is_finite()) {
                return Err(format!(
                    "direction ({x}, {y}, {z}) has a NaN or infinite component"
                ));
            }
            if (v.norm() - 1.0).abs() > UNIT_TOLERANCE {
                return Err(format!(
                    "direction ({x}, {y}, {z}) is not a unit vector (length {:.4})",
                    v.norm()
                ));
            }
            if z <= 0.0 {
                return Err(format!(
                    "direction ({x}, {y}, {z}) does not point into the rock (z must be > 0)"
                ));
            }
            Ok(Unit::new_normalize(v))
        }
        DirectionFile::Look {
            out_mm,
            out_deg,
            down_mm,
            down_deg,
        } => {
            let outward = nearest_boundary(profile, collar).outward;
            let down = Vector2::new(0.0, -1.0);
            let out = look_component("out", out_mm, out_deg, length_mm)?;
            let dn = look_component("down", down_mm, down_deg, length_mm)?;
            // Lateral part of the unit direction: bottom offset / length.
            let lateral = outward * out + down * dn;
            if lateral.norm() >= 1.0 {
                return Err("look-out and look-down together tilt the hole 90° or more from the tunnel axis".into());
            }
            let z = (1.0 - lateral.norm_squared()).sqrt();
            Ok(Unit::new_normalize(Vector3::new(lateral.x, lateral.y, z)))
        }
    }
}

/// One look component as the lateral part of the unit direction (bottom offset per mm of
/// length): from mm, offset / length; from degrees, sin of the tilt in that plane.
fn look_component(
    name: &str,
    in_mm: Option<f64>,
    in_deg: Option<f64>,
    length_mm: f64,
) -> Result<f64, String> {
    match (in_mm, in_deg) {
        (Some(_), Some(_)) => Err(format!("give {name}_mm or {name}_deg, not both")),
        (Some(v), None) => {
            if !v.is_finite() {
                return Err(format!("{name}_mm is {v}"));
            }
            if v.abs() >= length_mm {
                return Err(format!(
                    "{name}_mm {v} is not shorter than the hole ({length_mm} mm)"
                ));
            }
            Ok(v / length_mm)
        }
        (None, Some(v)) => {
            if !(v.is_finite() && v.abs() < 90.0) {
                return Err(format!("{name}_deg must be between -90 and 90, got {v}"));
            }
            Ok(rad(v).sin())
        }
        (None, None) => Ok(0.0),
    }
}
