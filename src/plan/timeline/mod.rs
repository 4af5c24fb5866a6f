//! Timeline stage of the plan: choose the orders and time the round so that no activity of
//! one boom — standing at a hole or at park, or moving between them — overlaps in time an
//! activity of the other that comes within the boom-to-boom margin
//! ([`crate::plan::sequence::safe`]).
//!
//! Which pairs conflict is `oracle`'s: stays against stays exactly (the clearance stage),
//! parks against stays and parks exactly; a move against a stay or a park by
//! [`crate::plan::clearance::certify`] (an end that already clashes, the ends' slacks against
//! the move's travel bound, the swept boxes, the bisection's certificates and those at its
//! tight end, and certified sampling only where they cannot decide); moves against moves
//! conservatively by swept boxes.
//!
//! **Orders.** The sequencing stage's orders keep only drilling apart. The safe-timeline
//! search ([`crate::plan::sequence::safe_search`]) improves them with the safe makespan as
//! the objective (moves clear of rock first, then parks enforced), within the limits of the
//! rig file's `planning.search`. It runs twice, from those orders and from list scheduling
//! that keeps each boom's next hole clear of where the other stands
//! ([`crate::plan::sequence::construct::greedy_apart`]), both at once, each with its own
//! cache of conflicts (so neither depends on the other or on the thread count), and the
//! better result is kept.
//!
//! A round of at most [`SAFE_EXACT_MAX_HOLES`] holes is then solved exactly
//! ([`crate::plan::sequence::safe_exact`]): every order, each timed by the best orientation
//! of its conflicts, replaces the search's if it is better, and the final timing is exact.
//!
//! **Parks.** A boom stands at park (its stow joints, or the laser alignment by default)
//! before its first move and after its last. Conflicts with a park are enforced whenever the
//! final orders can be finished that way: a boom at park then never has the other boom
//! within the margin. Otherwise (a park that blocks some hole of the other boom for good)
//! they are not enforced, counted, and reported as warnings where the times overlap them.
//! A transit's clearance to rock and carriage cannot be fixed by timing; the motion stage
//! checks and reports it.

mod oracle;
mod report;

use super::clearance::ClearanceModel;
use super::error::PlanError;
use super::pairs::Posed;
use super::request::PlanRequest;
use super::sequence::construct::greedy_apart;
use super::sequence::decode::Decoder;
use super::sequence::events::{ActivityConflict, BoomChain};
use super::sequence::grid::{ConflictTable, Finishable};
use super::sequence::model::Problem;
use super::sequence::safe::{SafeInput, SafeOutcome, SafeTimes, TimelineProblem, safe_timing_best};
use super::sequence::safe_exact::{SAFE_EXACT_MAX_HOLES, exact_safe, parks_enforceable};
use super::sequence::safe_lp::{SafeLpCheck, check_safe_timing};
use super::sequence::safe_search::{
    ChainConflicts, SafeCost, SafeSearchLimits, SafeSearchStats, chains_of, improve_safe, walk_cost,
};
use super::sequence::{Instance, Schedule};
use super::targets::Target;
use oracle::{ActivityClearance, SharedGeometry};
pub(crate) use report::activity_name;
use report::{count, park_warnings};

/// Flip evaluations of the timeline's improvement at most.
const MAX_FLIPS: usize = 2000;

/// How many conflicts of each kind the orders have.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ConflictCounts {
    /// Stay against stay.
    pub stay_stay: usize,
    /// A park against a stay, a transit or the other park.
    pub park: usize,
    /// A transit against a stay.
    pub transit_stay: usize,
    /// A transit against a transit.
    pub transit_transit: usize,
}

impl ConflictCounts {
    /// All of them.
    pub fn total(&self) -> usize {
        self.stay_stay + self.park + self.transit_stay + self.transit_transit
    }
}

/// The safe timeline of the chosen orders.
#[derive(Debug, Clone)]
pub struct Timeline {
    /// Hole indices in order, per boom.
    pub orders: [Vec<usize>; 2],
    /// The chains that were timed.
    pub chains: [BoomChain; 2],
    /// The conflicts between activities.
    pub conflicts: Vec<ActivityConflict>,
    /// Counts by kind.
    pub counts: ConflictCounts,
    /// Whether the conflicts with a park are enforced.
    pub parks_enforced: bool,
    /// Park conflicts that the times do not keep apart (not enforced), as sentences.
    pub park_warnings: Vec<String>,
    /// The same orders with no conflicts at all, s.
    pub without_conflicts_s: f64,
    /// The same orders keeping only drilling apart (decoded as by the drilling-only
    /// search), s.
    pub drilling_apart_s: f64,
    /// What the safe-timeline search did.
    pub search: SafeSearchStats,
    /// The search's walk makespan (before the final timing's flips), s; `None` if off.
    pub searched_s: Option<f64>,
    /// Whether the kept result started from the clear-of-the-other-boom list schedule
    /// rather than the drilling-only search's orders (both are searched).
    pub started_apart: bool,
    /// What the search from the other start did.
    pub other_search: SafeSearchStats,
    /// Move-against-standing pairs settled, by any rule, each once for both search starts
    /// (they share the geometry, `oracle/shared.rs`).
    pub pairs_checked: usize,
    /// Clarabel's timing LP on the final orientation (`None` when `search.lp_check` is off).
    pub lp: Option<SafeLpCheck>,
    /// Times and orientation.
    pub safe: SafeTimes,
    /// The flip limit used.
    pub max_flips: usize,
}

impl Timeline {
    /// The timed problem as data, for `--dump-problem`.
    pub fn problem(&self) -> TimelineProblem {
        TimelineProblem {
            chains: self.chains.clone(),
            conflicts: self.conflicts.clone(),
            max_flips: self.max_flips,
        }
    }
}

/// Searches the orders, finds their conflicts and times them.
pub(crate) fn safe_timeline(
    model: &ClearanceModel,
    req: &PlanRequest,
    instance: &Instance,
    schedule: &Schedule,
    targets: &[[Target; 2]],
    posed: &Posed,
    slack_mm: &[Vec<f64>],
) -> Result<Result<Timeline, String>, PlanError> {
    let p = Problem::new(instance).map_err(|e| PlanError::Internal(e.to_string()))?;
    let shared = SharedGeometry::default();
    let oracle = || {
        ActivityClearance::new(
            model,
            &shared,
            req.settings.motion_step_mm,
            targets,
            posed,
            &req.park,
            slack_mm,
        )
    };
    let (mut oracle, mut other_oracle) = (oracle()?, oracle()?);
    oracle.reuse_incumbent = req.settings.search.timeline_reuse;
    other_oracle.reuse_incumbent = req.settings.search.timeline_reuse;
    // Two starts: the drilling-only search's orders, and list scheduling that keeps each
    // boom's next hole clear of where the other stands. Each is searched with the full
    // limits and its own cache, both at once (each search is deterministic, so the result
    // does not depend on the thread count), and the better result is kept.
    let mut orders = schedule.sequence.orders.clone();
    let limits = SafeSearchLimits {
        neighbours: req.settings.search.neighbours,
        segment_max: req.settings.search.segment_max,
        max_evaluations: req.settings.search.timeline_evaluations,
        max_cells: req.settings.search.timeline_cells,
        restarts: req.settings.search.timeline_restarts,
    };
    let (mut searched, mut search, mut from_apart) = (None, SafeSearchStats::default(), false);
    let mut other_search = SafeSearchStats::default();
    if limits.max_evaluations > 0 {
        let mut apart = greedy_apart(&p);
        let (first, second) = rayon::join(
            || improve_safe(&p, &mut oracle, &mut orders, limits),
            || improve_safe(&p, &mut other_oracle, &mut apart, limits),
        );
        let ((c, s), (ca, sa)) = (first?, second?);
        from_apart = ca.better_than(&c);
        let (kept, other) = if from_apart {
            orders = apart;
            std::mem::swap(&mut oracle, &mut other_oracle);
            ((ca, sa), s)
        } else {
            ((c, s), sa)
        };
        searched = Some(kept.0);
        search = kept.1;
        other_search = other;
    }
    // A small round: every order, each timed exactly, if one beats the search's.
    let small = (0..p.n)
        .filter(|&h| p.reaches(0, h) || p.reaches(1, h))
        .count()
        <= SAFE_EXACT_MAX_HOLES;
    if small && let Some(best) = exact_safe(&p, &mut oracle, &searched.unwrap_or(SafeCost::NONE))? {
        orders = best.orders;
        searched = Some(best.cost);
    }
    let chains = chains_of(&p, &orders);
    let mut table = oracle.table(&orders, &chains, true)?;
    let acts = [chains[0].activities(), chains[1].activities()];
    table.enforce_parks = true;
    let (hard, park_conflicts) = table.conflicts();
    // The walk may not find that the parks can be enforced; the exact timing of a small
    // round does, unless it ran out of nodes.
    let walked = Finishable::new(&table, [acts[0] - 1, acts[1] - 1]).at([0, 0]);
    let parks_enforced =
        walked || (small && parks_enforceable(&chains, &hard, &park_conflicts) == Some(true));
    let counts = count(&chains, &hard, &park_conflicts);
    let mut conflicts = hard;
    if parks_enforced {
        conflicts.extend(park_conflicts.iter().copied());
        conflicts.sort_unstable_by_key(|c| (c.left, c.right));
    }
    let max_flips = req.settings.search.max_nodes.min(MAX_FLIPS);
    let inp = SafeInput {
        chains: chains.clone(),
        conflicts: &conflicts,
        max_flips,
    };
    let free = walk_cost(&chains, &mut ConflictTable::new(acts, &[]));
    let drilling_apart_s = Decoder::new(&p).run(&p, &orders).makespan_s;
    Ok(match safe_timing_best(&inp) {
        SafeOutcome::Timed(safe) => Ok(Timeline {
            lp: if req.settings.search.lp_check {
                let lp = check_safe_timing(&chains, &conflicts, &safe.left_first, &safe.times)
                    .map_err(|e| PlanError::Internal(e.to_string()))?;
                Some(lp)
            } else {
                None
            },
            park_warnings: if parks_enforced {
                Vec::new()
            } else {
                park_warnings(&chains, &orders, instance, &park_conflicts, &safe)
            },
            orders,
            chains,
            conflicts,
            counts,
            parks_enforced,
            without_conflicts_s: free.makespan_s,
            drilling_apart_s,
            search,
            searched_s: searched.map(|c| c.makespan_s),
            started_apart: from_apart,
            other_search,
            pairs_checked: shared.computed(),
            safe: *safe,
            max_flips,
        }),
        SafeOutcome::Unresolved { conflict, reason } => {
            let name = |k: usize, j: usize| activity_name(&chains[k], &orders[k], instance, j);
            let what = conflicts.get(conflict).map_or_else(String::new, |c| {
                format!(
                    "left boom {} against right boom {}: ",
                    name(0, c.left),
                    name(1, c.right)
                )
            });
            Err(format!("no safe timing: {what}{reason}"))
        }
    })
}
