//! Assignment and sequencing: which boom drills each hole, in what order, and when, so that
//! the round ends as early as possible and no two conflicting configurations are used at the
//! same time.
//!
//! The stage works on an abstract [`Instance`] (drill times, move times, conflict pairs) that
//! the planner fills from IK and clearance and that `--dump-problem` writes as JSON.
//! [`solve()`] searches ([`construct`], [`search`], [`orient`]) with candidates timed exactly
//! and fast ([`decode`], [`longest_path`]); Clarabel solves the final timing LP ([`lp`]) as a
//! cross-check; [`bound`] says how far from optimal the result can be, with conflicts
//! counted by [`clique`] and [`overlap_lp`]. The rig file's timing constants
//! ([`crate::rig::planning::timing`]) turn into drill and move times.

pub mod bound;
pub mod clique;
pub mod construct;
pub mod crossings;
pub mod decode;
pub mod delta;
pub mod events;
pub mod exact;
pub mod grid;
pub mod longest_path;
pub mod lp;
pub mod model;
pub mod order;
pub mod orient;
pub mod overlap_lp;
pub mod report;
pub mod safe;
pub mod safe_exact;
pub mod safe_lazy;
pub mod safe_lp;
pub mod safe_search;
pub mod search;
pub mod solve;
pub mod synthetic;
pub mod walk;

pub use crate::rig::planning::timing::{TimingError, TimingSettings};
pub use bound::{ConflictBound, LowerBound};
pub use model::{BoomMoves, Conflict, HoleTimes, Instance, InstanceError};
pub use order::{Sequence, SequenceError};
pub use report::{BoomUse, LpCheck, Schedule, ScheduledHole, SearchReport, UnreachableHole};
pub use solve::{Outcome, ScheduleError, SearchSettings, evaluate, solve};
pub use synthetic::{SyntheticSpec, synthetic};
