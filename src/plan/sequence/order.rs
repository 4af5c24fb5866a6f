//! A sequence: which boom drills which holes in which order, and which hole of each active
//! conflict goes first. This is what the search chooses and what a plan replays.
//!
//! A conflict (a on left, b on right) is *active* when the sequence puts a on the left boom
//! and b on the right; only then does its orientation matter.

use serde::{Deserialize, Serialize};

use super::model::{BOOMS, Problem};

/// Orders per boom and conflict orientations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sequence {
    /// Hole indices in drilling order: left boom, right boom.
    pub orders: [Vec<usize>; BOOMS],
    /// One entry per instance conflict: `true` if the left hole is drilled first. Ignored for
    /// inactive conflicts.
    pub left_first: Vec<bool>,
}

/// Why a sequence does not fit its instance.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SequenceError {
    /// A hole index does not exist.
    #[error("boom {boom}: hole index {hole} out of range (there are {holes} holes)")]
    HoleIndex {
        /// Boom index.
        boom: usize,
        /// The bad index.
        hole: usize,
        /// Number of holes.
        holes: usize,
    },
    /// A hole appears more than once.
    #[error("hole {hole} is scheduled more than once")]
    Repeated {
        /// Hole index.
        hole: usize,
    },
    /// A hole is on a boom that cannot reach it.
    #[error("hole {hole} is on boom {boom}, which cannot reach it")]
    Unreachable {
        /// Hole index.
        hole: usize,
        /// Boom index.
        boom: usize,
    },
    /// The orientation list does not match the conflicts.
    #[error("{found} conflict orientations for {expected} conflicts")]
    Orientations {
        /// Entries given.
        found: usize,
        /// Conflicts in the instance.
        expected: usize,
    },
}

/// Where each hole sits: `(boom, position)` or `None` if unscheduled.
pub type Placement = Vec<Option<(usize, usize)>>;

/// The placement of `orders`, checked against `problem`.
pub fn placement(
    problem: &Problem,
    orders: &[Vec<usize>; BOOMS],
) -> Result<Placement, SequenceError> {
    let mut at = vec![None; problem.n];
    for (k, order) in orders.iter().enumerate() {
        for (pos, &h) in order.iter().enumerate() {
            if h >= problem.n {
                return Err(SequenceError::HoleIndex {
                    boom: k,
                    hole: h,
                    holes: problem.n,
                });
            }
            if at[h].is_some() {
                return Err(SequenceError::Repeated { hole: h });
            }
            if !problem.reaches(k, h) {
                return Err(SequenceError::Unreachable { hole: h, boom: k });
            }
            at[h] = Some((k, pos));
        }
    }
    Ok(at)
}

/// Checks `sequence` against `problem` and returns its placement.
pub fn check(problem: &Problem, sequence: &Sequence) -> Result<Placement, SequenceError> {
    if sequence.left_first.len() != problem.conflicts.len() {
        return Err(SequenceError::Orientations {
            found: sequence.left_first.len(),
            expected: problem.conflicts.len(),
        });
    }
    placement(problem, &sequence.orders)
}

/// Indices of the conflicts that `at` makes active.
pub fn active_conflicts(problem: &Problem, at: &Placement) -> Vec<usize> {
    problem
        .conflicts
        .iter()
        .enumerate()
        .filter(|(_, c)| {
            c.left != c.right
                && matches!(at[c.left], Some((0, _)))
                && matches!(at[c.right], Some((1, _)))
        })
        .map(|(i, _)| i)
        .collect()
}
