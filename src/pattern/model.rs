//! The pattern file schema: what a mine planner writes, in the planner's words.
//!
//! A pattern names its profile and round and lists holes by kind (cut, relief, stoping,
//! contour, lifter). Directions are written the way the planner thinks of them, either a
//! unit vector in the face frame {G} or a look-out / look-down at the hole bottom, in mm or
//! degrees; [`mod@super::resolve`] turns them, once, into unit vectors. Every struct denies
//! unknown fields so a typo is an error, never a silent default.

use serde::{Deserialize, Serialize};

use crate::site::Profile;

/// A pattern file, as written in RON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "Pattern")]
pub struct PatternFile {
    /// A name for drawings and reports.
    pub name: String,
    /// The design note: basis, rock, explosive, anything the driller should know.
    #[serde(default)]
    pub note: String,
    /// The tunnel cross-section the pattern is drawn on, face frame {G}, mm.
    pub profile: Profile,
    /// The design advance (round length), mm.
    pub round_mm: f64,
    /// The holes, in the order the planner lists them.
    pub holes: Vec<HoleFile>,
}

/// What a hole is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum HoleKind {
    /// A charged hole of the cut: it opens the first free face.
    Cut,
    /// An uncharged, usually large-diameter, empty hole of a parallel cut.
    Relief,
    /// A stoping hole (easer, helper): breaks rock towards the opening.
    Stoping,
    /// A contour hole of the roof or a wall, smooth-blasted.
    Contour,
    /// A floor hole.
    Lifter,
}

impl HoleKind {
    /// Every kind, in drawing and legend order.
    pub const ALL: [HoleKind; 5] = [
        HoleKind::Relief,
        HoleKind::Cut,
        HoleKind::Stoping,
        HoleKind::Contour,
        HoleKind::Lifter,
    ];

    /// The lowercase name used in messages and drawings.
    pub fn name(self) -> &'static str {
        match self {
            HoleKind::Cut => "cut",
            HoleKind::Relief => "relief",
            HoleKind::Stoping => "stoping",
            HoleKind::Contour => "contour",
            HoleKind::Lifter => "lifter",
        }
    }

    /// Whether this kind belongs to the cut, where holes sit close on purpose.
    pub fn is_cut_family(self) -> bool {
        matches!(self, HoleKind::Cut | HoleKind::Relief)
    }
}

/// One hole, as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "Hole")]
pub struct HoleFile {
    /// A unique id, for example `"C3"`.
    pub id: String,
    /// What the hole is for.
    pub kind: HoleKind,
    /// The collar (X_G, Y_G) on the design face, mm.
    pub collar_mm: (f64, f64),
    /// The direction; omitted means parallel to the tunnel axis (+Z_G).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub direction: Option<DirectionFile>,
    /// Nominal drilled length along the axis, mm.
    pub length_mm: f64,
    /// Bit (hole) diameter, mm.
    pub bit_mm: f64,
    /// Whether the hole is charged with explosive.
    pub charged: bool,
}

/// A hole direction as written.
///
/// Look-out is measured in the face plane along the outward normal of the profile at the
/// boundary point nearest the collar; look-down is measured along −Y_G. In mm it is the
/// displacement of the hole bottom (at the nominal length) from the collar; in degrees it
/// is the tilt of the axis away from +Z_G. At most one of each pair may be given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum DirectionFile {
    /// A unit vector in {G}: x left, y up, z into the rock (z must be positive).
    Unit {
        /// X_G component.
        x: f64,
        /// Y_G component.
        y: f64,
        /// Z_G component.
        z: f64,
    },
    /// Look-out and/or look-down at the hole bottom.
    Look {
        /// Bottom displacement along the outward profile normal, mm.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        out_mm: Option<f64>,
        /// Axis tilt towards the outward profile normal, degrees.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        out_deg: Option<f64>,
        /// Bottom displacement downwards (−Y_G), mm.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        down_mm: Option<f64>,
        /// Axis tilt downwards, degrees.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        down_deg: Option<f64>,
    },
}
