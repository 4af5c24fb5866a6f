//! Planning: everything between a located face and a plan the rig can load.
//!
//! One module per stage: [`collars`] places the pattern on the located face, [`depth`]
//! chooses hole lengths so that the next face comes out flat (a Clarabel QP), [`targets`]
//! solves joint targets, [`clearance`] measures how close booms, carriage and rock come
//! (parry3d), [`sequence`] assigns and orders the holes (search around a Clarabel timing
//! LP), [`timeline`] times the chosen orders so that no stay or move of one boom comes
//! too close to the other's. [`pipeline`] runs them in order, [`mod@file`] is the plan file the rig loads, and
//! [`check`] re-verifies a plan independently of the planner, [`replay`] replaying both
//! booms' whole rounds under the [`motion_law`] into a clearance report by kind ([`rounds`]
//! turns the plan file into the replay's rounds). [`agree`] says what a pattern must be for
//! the rig to plan it. What the stages share sits below them: [`request`] (what a plan is
//! made from), [`mod@error`] (why none could be made) and [`settings`] (the rig file's
//! planning section). [`precision`] is the precision the file prints, and [`summary`] the
//! plan in a planner's terms. [`from_readings`] plans from a pair of readings as `jumbo plan`
//! does, for `park` and `whatif`.

pub mod agree;
pub mod check;
pub mod clearance;
pub mod collars;
pub mod depth;
pub mod error;
pub mod file;
pub mod from_readings;
pub mod motion_law;
pub mod moves;
pub mod pairs;
pub(crate) mod park_blocked;
pub(crate) mod parked_only;
pub mod pipeline;
pub mod precision;
pub mod replay;
pub mod request;
pub mod rounds;
pub mod sequence;
pub mod settings;
pub mod summary;
pub mod targets;
pub mod timeline;
