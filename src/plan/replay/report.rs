//! The clearance report: for each kind of clearance, the round's least slack (distance less
//! that kind's margin) with where and when, and each stay's least slack per kind. The
//! planner writes it into the plan; `check` recomputes it and compares
//! ([`super::compare_reports`]). Each kind is held to its own margin, so no figure mixes
//! distances held to different margins.

use serde::{Deserialize, Serialize};

use super::super::clearance::SolidName;
use super::super::motion_law::MotionLaw;
use crate::rig::Side;

/// What a clearance is measured between, each kind against its own margin from the rig
/// file's `clearance.margins`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlackKind {
    /// Any solid of one boom against any of the other, except arm against arm
    /// (`boom_to_boom_mm`).
    BoomToBoom,
    /// The two booms' arms (`arm_to_arm_mm`).
    ArmToArm,
    /// A boom against the walls, roof or arch, floor and face (`boom_to_rock_mm`).
    Rock,
    /// A boom against the carriage body (`boom_to_carriage_mm`).
    Carriage,
}

impl SlackKind {
    /// Every kind, in the order the report lists them.
    pub const ALL: [SlackKind; 4] = [
        SlackKind::BoomToBoom,
        SlackKind::ArmToArm,
        SlackKind::Rock,
        SlackKind::Carriage,
    ];

    /// The kind's name, as serialised.
    pub fn name(self) -> &'static str {
        match self {
            SlackKind::BoomToBoom => "boom_to_boom",
            SlackKind::ArmToArm => "arm_to_arm",
            SlackKind::Rock => "rock",
            SlackKind::Carriage => "carriage",
        }
    }

    /// Whether the kind is between the two booms (else one boom against its surroundings).
    pub fn is_between_booms(self) -> bool {
        matches!(self, SlackKind::BoomToBoom | SlackKind::ArmToArm)
    }

    pub(super) fn index(self) -> usize {
        self as usize
    }
}

impl std::fmt::Display for SlackKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Where a boom is during its round.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Place {
    /// Standing at its park (stow) configuration.
    Park,
    /// Standing at a hole, drilling (`drilling`) or waiting to leave.
    Hole {
        /// The hole's id.
        id: String,
        /// Whether it is still drilling (else waiting).
        drilling: bool,
    },
    /// Moving from one place to the next: hole ids, or "park".
    Move {
        /// Where the move starts.
        from: String,
        /// Where it ends.
        to: String,
    },
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Place::Park => f.write_str("at park"),
            Place::Hole { id, drilling: true } => write!(f, "at {id} (drilling)"),
            Place::Hole { id, .. } => write!(f, "at {id} (waiting)"),
            Place::Move { from, to } => write!(f, "moving {from} -> {to}"),
        }
    }
}

/// The least slack of one kind over some stretch of the round, where and when.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlackAt {
    /// Which kind.
    pub kind: SlackKind,
    /// Distance less the margin, mm (negative: the margin is broken).
    pub slack_mm: f64,
    /// The kind's margin, mm.
    pub margin_mm: f64,
    /// When, s from the start of the round.
    pub at_s: f64,
    /// The boom concerned (between booms: the left one, whose solid is `solids[0]`).
    pub boom: Side,
    /// Where that boom is.
    pub place: Place,
    /// Between booms: where the other (right) boom is.
    pub other: Option<Place>,
    /// The two solids, a boom part of `boom` first.
    pub solids: [SolidName; 2],
}

impl SlackAt {
    /// The distance, mm.
    pub fn distance_mm(&self) -> f64 {
        self.slack_mm + self.margin_mm
    }
}

impl std::fmt::Display for SlackAt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} slack {:.1} mm (margin {:.0} mm) at {:.2} s, {} vs {}: {} boom {}",
            self.kind,
            self.slack_mm,
            self.margin_mm,
            self.at_s,
            self.solids[0],
            self.solids[1],
            self.boom,
            self.place
        )?;
        if let Some(o) = &self.other {
            write!(f, ", {} boom {o}", self.boom.other())?;
        }
        Ok(())
    }
}

/// The least slack of each kind while a boom stands at one hole (arrival to departure):
/// rock and carriage of its configuration there, the other boom at every sampled moment of
/// the stay.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HoleSlack {
    /// The hole's id.
    pub id: String,
    /// The boom that drills it.
    pub boom: Side,
    /// One per kind measured, in [`SlackKind::ALL`]'s order.
    pub least: Vec<SlackAt>,
}

impl HoleSlack {
    /// The figure of `kind`, if measured.
    pub fn get(&self, kind: SlackKind) -> Option<&SlackAt> {
        self.least.iter().find(|s| s.kind == kind)
    }

    /// The least slack over every kind, with its kind.
    pub fn tightest(&self) -> Option<&SlackAt> {
        self.least
            .iter()
            .min_by(|a, b| a.slack_mm.total_cmp(&b.slack_mm))
    }
}

/// The replayed round's clearance figures, by kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClearanceReport {
    /// The motion law the moves were replayed under.
    pub motion_law: MotionLaw,
    /// The most any point of a moving boom travels between two samples, mm: between
    /// samples the true slack can be lower than the figures by at most this (half of it
    /// when only one boom moves).
    pub step_mm: f64,
    /// The round's least slack per kind, over stays, parks and moves alike, in
    /// [`SlackKind::ALL`]'s order.
    pub least: Vec<SlackAt>,
    /// One per stay: the left boom's in its order, then the right boom's.
    pub holes: Vec<HoleSlack>,
}

impl ClearanceReport {
    /// The round's least slack of `kind`, if measured.
    pub fn least(&self, kind: SlackKind) -> Option<&SlackAt> {
        self.least.iter().find(|s| s.kind == kind)
    }

    /// The figures of hole `id`, if it was replayed.
    pub fn hole(&self, id: &str) -> Option<&HoleSlack> {
        self.holes.iter().find(|h| h.id == id)
    }
}
