//! Names for the solids of the clearance model, so that a report can say which two solids
//! come too close ("left feed vs right boom arm").

use serde::{Deserialize, Serialize};

use crate::rig::Side;

/// A solid carried by a boom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoomPart {
    /// The boom arm, from the lift joint ({2}) to the boom tip ({3}).
    Arm,
    /// The boom head, from {4} to {5}: the tilt and rotation unit carrying the cradle.
    Head,
    /// The feed beam with its rod and cradle.
    Feed,
    /// The rock drill on the feed.
    Drill,
}

impl BoomPart {
    /// All parts, base to tip.
    pub const ALL: [BoomPart; 4] = [
        BoomPart::Arm,
        BoomPart::Head,
        BoomPart::Feed,
        BoomPart::Drill,
    ];

    /// Name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            BoomPart::Arm => "boom arm",
            BoomPart::Head => "boom head",
            BoomPart::Feed => "feed",
            BoomPart::Drill => "rock drill",
        }
    }
}

/// A surface of the tunnel, seen from inside.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RockSurface {
    /// The floor, Y_G = 0.
    Floor,
    /// The wall on +X_G (left, looking at the face).
    LeftWall,
    /// The wall on −X_G.
    RightWall,
    /// The flat roof of a rectangular profile.
    Roof,
    /// A chord of the arch of an arched profile.
    Arch,
    /// The face, the plane the holes start from.
    Face,
}

impl RockSurface {
    /// Name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            RockSurface::Floor => "floor",
            RockSurface::LeftWall => "left wall",
            RockSurface::RightWall => "right wall",
            RockSurface::Roof => "roof",
            RockSurface::Arch => "arch",
            RockSurface::Face => "face",
        }
    }
}

/// Which solid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolidName {
    /// A part of a boom.
    Boom {
        /// Which boom.
        side: Side,
        /// Which part.
        part: BoomPart,
    },
    /// The carriage body.
    Carriage,
    /// The rock around the tunnel or ahead of the face.
    Rock(RockSurface),
}

impl std::fmt::Display for SolidName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolidName::Boom { side, part } => write!(f, "{side} {}", part.name()),
            SolidName::Carriage => f.write_str("carriage body"),
            SolidName::Rock(s) => f.write_str(s.name()),
        }
    }
}
