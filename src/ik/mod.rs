//! Inverse kinematics: joint vectors that satisfy five task conditions on a feed, inside
//! the joint ranges, with the one redundant freedom resolved by a stated criterion.
//!
//! [`task`] states the conditions (a hole: bit on the collar, axis along the direction; a
//! laser alignment: axis ∥ laser, laser through the target, bit on the face). [`solver`]
//! finds the joints, one box-constrained [`step`] at a time inside [`bounds`];
//! [`reach_proof`] can prove a task out of reach; [`mod@diagnose`] says why one is
//! ([`mod@unreachable`]). [`mod@aim`] builds the alignment task of the
//! foundation issue.

pub mod aim;
pub mod bounds;
pub mod diagnose;
pub mod reach_proof;
pub mod solver;
pub mod step;
pub mod task;
pub mod unreachable;

pub use aim::{AimError, aim};
pub use diagnose::diagnose;
pub use solver::{IkOptions, IkOutcome, solve};
pub use task::{BitRegion, Row, Task};
pub use unreachable::{Cause, JointNeed, Relaxed, Unreachable};
