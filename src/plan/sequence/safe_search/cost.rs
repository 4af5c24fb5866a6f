//! The safe-timeline search's objective ([`SafeCost`]): fewest bad moves, then parks
//! enforced, then (when they are not) the fewest crossings of a park conflict that finishing
//! the round needs, then the makespan, then the sum of the booms' finishes; and the bounds
//! that let a candidate be rejected before or during its walk.
//!
//! A round whose parks cannot be enforced is refused, so among such orders the makespan
//! means little; what the search needs from them is a way towards orders that enforce the
//! parks. The count of crossings is that way
//! ([`crate::plan::sequence::crossings::least_park_crossings`], 0 exactly when the progress
//! grid can be finished with the parks kept apart): a hole that only a parked partner allows, moved to where the partner is out
//! at work (or to the other boom), counts one fewer.

use super::super::decode::earlier;
use super::super::model::BOOMS;

/// Allowance for the rounding of the waitless floors (the durations summed in another order
/// than the walk sums them), s.
const EPS_S: f64 = 1e-9;
/// Allowance for the rounding of a screening walk's lower bounds (sums in another order than
/// the walk's), s.
const BOUND_SLACK_S: f64 = 1e-6;

/// A candidate's safe cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafeCost {
    /// Moves that come too close to rock or carriage.
    pub bad_moves: usize,
    /// Whether the round can be finished with conflicts against the parks kept apart.
    pub parks_enforced: bool,
    /// When the parks are not enforced, the fewest crossings of a conflict with a boom
    /// standing at park on any way to finish the round
    /// ([`crate::plan::sequence::crossings::least_park_crossings`]); 0 when they are.
    pub park_crossings: u32,
    /// End of the last hole, s (infinite when no safe timing exists).
    pub makespan_s: f64,
    /// When each boom ends its last hole, s.
    pub finish_s: [f64; BOOMS],
}

impl SafeCost {
    /// No safe timing at all: worse than any other cost.
    pub const NONE: SafeCost = SafeCost {
        bad_moves: usize::MAX,
        parks_enforced: false,
        park_crossings: u32::MAX,
        makespan_s: f64::INFINITY,
        finish_s: [f64::INFINITY; BOOMS],
    };

    /// Whether no cost with `bad_moves` and finishes at least `floor_s` (each boom's chain
    /// without waits, [`super::chain_floor_s`]) can be [`Self::better_than`] `self`: the walk
    /// only adds waits, so its finishes are at least the floors. Such a candidate need not
    /// be walked; the verdict is the walk's, so the search takes the same path (until a
    /// limit stops it: a candidate dropped here costs no grid cells, so a search stopped by
    /// `max_cells` now gets further).
    pub fn beats_any(&self, bad_moves: usize, floor_s: [f64; BOOMS]) -> bool {
        // A candidate that enforces the parks is the hardest to rule out. Less EPS_S: the
        // floors add the durations in another order than the walk, so they may exceed its
        // finishes by rounding.
        self.unbeatable(bad_moves, true, 0, floor_s, EPS_S)
    }

    /// Whether no cost with `bad_moves`, `parks_enforced`, at least `least_crossings` park
    /// crossings and finishes at least `least_s` can be [`Self::better_than`] `self`
    /// (allowing `BOUND_SLACK_S` for the rounding of the bounds): what lets a screening walk
    /// stop early.
    pub fn unbeatable_by(
        &self,
        bad_moves: usize,
        parks_enforced: bool,
        least_crossings: u32,
        least_s: [f64; BOOMS],
    ) -> bool {
        self.unbeatable(
            bad_moves,
            parks_enforced,
            least_crossings,
            least_s,
            BOUND_SLACK_S,
        )
    }

    /// [`Self::unbeatable_by`] with the bounds lowered by `slack_s`.
    fn unbeatable(
        &self,
        bad_moves: usize,
        parks_enforced: bool,
        least_crossings: u32,
        least_s: [f64; BOOMS],
        slack_s: f64,
    ) -> bool {
        if bad_moves != self.bad_moves {
            return bad_moves > self.bad_moves;
        }
        if parks_enforced != self.parks_enforced {
            // Enforcing the parks beats not enforcing them, whatever the makespan.
            return !parks_enforced;
        }
        if !parks_enforced && least_crossings != self.park_crossings {
            return least_crossings > self.park_crossings;
        }
        if !self.makespan_s.is_finite() {
            return false;
        }
        let self_sum = self.finish_s[0] + self.finish_s[1];
        !earlier(
            least_s[0].max(least_s[1]) - slack_s,
            least_s[0] + least_s[1] - slack_s,
            self.makespan_s,
            self_sum,
        )
    }

    /// The search's objective: fewest bad moves first, then parks enforced, then the
    /// fewest park crossings, then the makespan, then the sum of finishes.
    pub fn better_than(&self, other: &SafeCost) -> bool {
        if !self.makespan_s.is_finite() {
            return false;
        }
        if self.bad_moves != other.bad_moves {
            return self.bad_moves < other.bad_moves;
        }
        if self.parks_enforced != other.parks_enforced {
            return self.parks_enforced && self.makespan_s.is_finite();
        }
        if self.park_crossings != other.park_crossings {
            return self.park_crossings < other.park_crossings;
        }
        let sum = |c: &SafeCost| c.finish_s[0] + c.finish_s[1];
        earlier(self.makespan_s, sum(self), other.makespan_s, sum(other))
    }
}
