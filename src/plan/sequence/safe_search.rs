//! Local search over assignments and orders with the safe timeline as its objective.
//!
//! The drilling-only search ([`super::search`]) keeps only the drilling of conflicting holes
//! apart; a boom that waits at a hole, or moves, still occupies space, and the safe timeline
//! ([`super::safe`]) must keep those apart too. Orders that are good for drilling alone can be
//! almost serial once stays and moves count (a cut hole whose boom blocks every hole of the
//! other boom, drilled in the middle of its round). This search starts from the
//! drilling-only orders and times every candidate with the deadlock-free walk of
//! [`super::walk`] on the conflict table of its own chains, which the caller's
//! [`ChainConflicts`] supplies (the plan's clearance model, cached by what each activity is).
//!
//! **Objective** ([`SafeCost::better_than`]), lexicographic: fewest moves that come too
//! close to rock or carriage (timing cannot fix those); then orders whose round can be
//! finished with the parks enforced (no stay or move of one boom near the other boom's park
//! while it stands there) come first; among orders that cannot, the fewest park crossings
//! that finishing them needs ([`super::crossings`]), which is what leads the search to
//! orders that can; then the makespan; then the sum of the booms' finishes.
//! The walk's times are the earliest of the orientation it meets (each step starts as soon
//! as its own boom and the conflicting activities already ended allow), so its makespan is
//! that of a real safe schedule; the caller's final timing can only shorten it.
//!
//! **Moves**, tried hole by hole with first improvement until a budget (candidates, or
//! progress-grid cells, which grow with the square of the round) is spent or no move of
//! any level improves:
//! - **relocate**: the run of 1 to `segment_max` holes starting at the hole moves, as it is
//!   or reversed, to the start or the end of either boom's order, or next to (before or
//!   after) one of the first hole's nearest holes on either boom;
//! - **swap**: the hole and one of its nearest holes on the other boom trade places;
//! - **2-opt**: the run between the hole and one of its nearest holes on the same boom is
//!   reversed;
//! - **gather** (`safe_search/gather.rs`), once per pass: the holes that conflict with
//!   every hole of the other boom, which only a parked partner allows, go together to an
//!   end of the round.
//!
//! **Levels** (variable neighbourhood descent). A pass tries one level of moves: level 1 is
//! the single-hole relocations, the swaps, the 2-opt moves and the gather move; level L > 1
//! the relocations of runs of L holes. The search starts at level 1, goes up one level
//! after a pass that finds nothing, and back to level 1 after a pass that improves; it ends
//! when a pass of the top level finds nothing, in a local optimum of every move above. The
//! cheap moves do most of the descent, so the longer runs are tried only where they are
//! needed (the README compares it with trying every move of every hole in each pass).
//!
//! **Restarts** (iterated local search, `limits.restarts`). A search that ends in such a
//! local optimum with budget left keeps the best one found, moves a run of one to three of
//! its holes to the other boom (`safe_search/kick.rs`, from a fixed seed) and descends
//! again, until the budget is spent; it returns the best local optimum. On small rounds,
//! whose descent ends early, this spends the rest of the budget on other basins.
//!
//! **Screening.** A candidate is first timed on an optimistic table, where the move pairs
//! whose clearance is not known yet count as clear; only if that beats the incumbent are its
//! unknown pairs settled (the expensive geometry) and the candidate timed exactly. The walk
//! is not monotone in the conflicts, so screening may drop a candidate that would have
//! helped; it never accepts one on optimistic times.
//!
//! Nearest is by round-trip move time ([`super::search::near_lists`]). Every candidate keeps
//! each hole on a boom that reaches it.

use super::crossings::least_park_crossings;
use super::events::BoomChain;
use super::grid::{Cells, ConflictTable};
use super::model::{BOOMS, Problem};
use super::search::near_lists;
use super::walk::{Resume, WalkScratch, Walked, walk_cells_until_in};

mod candidates;
mod cost;
mod gather;
mod kick;
use candidates::{Candidates, Level};
pub use cost::SafeCost;
use kick::Kicks;

/// The conflict table of the chains of given orders.
pub trait ChainConflicts {
    /// What can go wrong while finding conflicts.
    type Error;
    /// The table of `chains`, the chains of `orders` (hole indices per boom), with park
    /// cells marked as such ([`ConflictTable::from_fn`]). When not `exact`, pairs whose
    /// answer is not known yet may be taken as clear (an optimistic table, for screening).
    fn table(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        exact: bool,
    ) -> Result<ConflictTable, Self::Error>;

    /// How many moves of `orders` come too close to something timing cannot keep apart
    /// (rock or carriage). Only moves already seen by an exact [`Self::table`] or
    /// [`Self::cost`] are counted.
    fn bad_moves(&self, orders: &[Vec<usize>; BOOMS]) -> usize;

    /// The search's incumbent is now `orders` (with `chains`), timed exactly: an
    /// implementation may keep what it knows of its grid for the candidates to come, which
    /// share most of it. By default nothing is kept.
    fn incumbent(
        &mut self,
        _orders: &[Vec<usize>; BOOMS],
        _chains: &[BoomChain; BOOMS],
    ) -> Result<(), Self::Error> {
        Ok(())
    }

    /// The walk's cost of `chains` (the chains of `orders`), bad moves included, with
    /// [`Self::table`]'s meaning of `exact`. By default from the whole table; an
    /// implementation may answer the cells the walk asks for on demand instead, with the
    /// same result.
    fn cost(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        exact: bool,
    ) -> Result<SafeCost, Self::Error> {
        let mut table = self.table(orders, chains, exact)?;
        let mut cost = walk_cost(chains, &mut table);
        cost.bad_moves = self.bad_moves(orders);
        Ok(cost)
    }

    /// Whether the optimistic cost (`exact` false) of `chains` is
    /// [`SafeCost::better_than`] `incumbent`: the screening. By default from
    /// [`Self::cost`]; an implementation may stop its walk as soon as it cannot be
    /// ([`walk_beats`]), with the same verdict.
    fn screen(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        incumbent: &SafeCost,
    ) -> Result<bool, Self::Error> {
        Ok(self.cost(orders, chains, false)?.better_than(incumbent))
    }
}

/// The chains of `orders`: drill times, and moves from park, between holes and back to park.
pub fn chains_of(p: &Problem, orders: &[Vec<usize>; BOOMS]) -> [BoomChain; BOOMS] {
    let mut chains = std::array::from_fn(|_| BoomChain {
        drill_s: Vec::new(),
        transit_s: Vec::new(),
    });
    chains_into(p, orders, &mut chains);
    chains
}

/// [`chains_of`] written into `chains`, whose buffers are reused.
pub fn chains_into(p: &Problem, orders: &[Vec<usize>; BOOMS], chains: &mut [BoomChain; BOOMS]) {
    for (k, (order, chain)) in orders.iter().zip(chains.iter_mut()).enumerate() {
        chain.drill_s.clear();
        chain.transit_s.clear();
        let (Some(&first), Some(&last)) = (order.first(), order.last()) else {
            continue;
        };
        chain.drill_s.extend(order.iter().map(|&h| p.drill_s[k][h]));
        chain.transit_s.push(p.park_s[k][first]);
        chain
            .transit_s
            .extend(order.windows(2).map(|w| p.move_s[k][w[0] * p.n + w[1]]));
        chain.transit_s.push(p.park_s[k][last]);
    }
}

/// Each boom's finish without any wait: its moves up to the last hole and its drilling, s.
/// A lower bound on the walk's finishes.
pub fn chain_floor_s(chains: &[BoomChain; BOOMS]) -> [f64; BOOMS] {
    std::array::from_fn(|k| {
        let c = &chains[k];
        let m = c.holes();
        if m == 0 {
            0.0
        } else {
            c.drill_s.iter().sum::<f64>() + c.transit_s[..m].iter().sum::<f64>()
        }
    })
}

/// The walk's cost of `chains` under `table`: with the parks enforced if the round can be
/// finished that way, else without (and `table.enforce_parks` set to whether they were).
pub fn walk_cost(chains: &[BoomChain; BOOMS], table: &mut ConflictTable) -> SafeCost {
    let cost = walk_cost_cells(chains, &mut &*table, None, &mut WalkScratch::default());
    table.enforce_parks = cost.parks_enforced;
    cost
}

/// [`walk_cost`] with the cells asked of `cells` as the walk needs them, walked in
/// `scratch`, replaying the steps of `resume` where they are the walk's.
pub fn walk_cost_cells(
    chains: &[BoomChain; BOOMS],
    cells: &mut impl Cells,
    resume: Option<Resume<'_>>,
    scratch: &mut WalkScratch,
) -> SafeCost {
    walk_cost_until(chains, cells, |_, _, _| false, false, resume, scratch)
        .unwrap_or(SafeCost::NONE)
}

/// Whether the walk's cost of `chains` (with `bad_moves`) is [`SafeCost::better_than`]
/// `incumbent`, each walk stopped as soon as it cannot be ([`SafeCost::unbeatable_by`]):
/// the same verdict as comparing [`walk_cost_cells`]'s cost, for less walking. Walked in
/// `scratch`, replaying the steps of `resume` where they are the walk's.
pub fn walk_beats(
    chains: &[BoomChain; BOOMS],
    cells: &mut impl Cells,
    bad_moves: usize,
    incumbent: &SafeCost,
    resume: Option<Resume<'_>>,
    scratch: &mut WalkScratch,
) -> bool {
    let stop = |enforce: bool, least: [f64; BOOMS], crossings: u32| {
        incumbent.unbeatable_by(bad_moves, enforce, crossings, least)
    };
    let crossings_first = !incumbent.parks_enforced;
    walk_cost_until(chains, cells, stop, crossings_first, resume, scratch).is_some_and(|mut c| {
        c.bad_moves = bad_moves;
        c.better_than(incumbent)
    })
}

/// The walk's cost, the parks enforced if the round can be finished that way; `None` if
/// `stop(enforce, least finishes, park crossings)` stopped the walk that would have given
/// it. Without the parks, the cost carries the fewest crossings of them
/// ([`least_park_crossings`]). With `crossings_first` (the caller expects orders that
/// cannot keep the parks apart, as when its incumbent cannot) they are counted first and
/// choose the walk, so such orders are walked once; else the walk with the parks goes first
/// and they are counted only if it cannot finish (one path of cells, not the whole grid).
fn walk_cost_until(
    chains: &[BoomChain; BOOMS],
    cells: &mut impl Cells,
    mut stop: impl FnMut(bool, [f64; BOOMS], u32) -> bool,
    crossings_first: bool,
    resume: Option<Resume<'_>>,
    scratch: &mut WalkScratch,
) -> Option<SafeCost> {
    let last = [chains[0].activities() - 1, chains[1].activities() - 1];
    // A cost that does not keep the parks apart can win only if stop says so.
    let unenforced_may_win = |stop: &mut dyn FnMut(bool, [f64; BOOMS], u32) -> bool| {
        !stop(false, chain_floor_s(chains), 0)
    };
    let mut crossings = None;
    if crossings_first && unenforced_may_win(&mut stop) {
        match least_park_crossings(cells, last) {
            Some(c) => crossings = Some(c),
            None => return Some(SafeCost::NONE),
        }
    }
    let mut enforce = crossings.is_none_or(|c| c == 0);
    let walked = {
        let c = crossings.unwrap_or(0);
        let stop_walk = |least| stop(enforce, least, c);
        walk_cells_until_in(chains, cells, enforce, stop_walk, resume, scratch)
    };
    let walked = match walked {
        // The parks first, and they cannot be kept apart: count the crossings now.
        Walked::Unfinishable if crossings.is_none() => {
            if !unenforced_may_win(&mut stop) {
                return None;
            }
            let Some(c) = least_park_crossings(cells, last) else {
                return Some(SafeCost::NONE);
            };
            crossings = Some(c.max(1));
            enforce = false;
            let stop_walk = |least| stop(false, least, c.max(1));
            walk_cells_until_in(chains, cells, false, stop_walk, resume, scratch)
        }
        w => w,
    };
    let crossings = if enforce { 0 } else { crossings.unwrap_or(0) };
    match walked {
        Walked::Finished => {}
        Walked::Stopped => return None,
        // Counted, the crossings said this walk can finish: only a guard.
        Walked::Unfinishable => return Some(SafeCost::NONE),
    }
    let times = scratch.times();
    let finish_s: [f64; BOOMS] = std::array::from_fn(|k| {
        let m = chains[k].holes();
        if m == 0 {
            0.0
        } else {
            times[k][2 * m] + chains[k].drill_s[m - 1]
        }
    });
    Some(SafeCost {
        bad_moves: 0,
        parks_enforced: enforce,
        park_crossings: crossings,
        makespan_s: finish_s[0].max(finish_s[1]),
        finish_s,
    })
}

/// The exact safe cost of `orders`.
pub fn safe_cost<C: ChainConflicts>(
    p: &Problem,
    conflicts: &mut C,
    orders: &[Vec<usize>; BOOMS],
) -> Result<SafeCost, C::Error> {
    conflicts.cost(orders, &chains_of(p, orders), true)
}

/// What the search did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SafeSearchStats {
    /// Passes over the holes.
    pub passes: usize,
    /// Candidates timed.
    pub evaluations: usize,
    /// Of those, the ones rejected without a walk: even without waits they could not beat
    /// the incumbent ([`SafeCost::beats_any`]).
    pub floored: usize,
    /// Of those, the ones that passed the screening and were timed exactly.
    pub exact: usize,
    /// Moves accepted.
    pub accepted: usize,
    /// Of those, gather moves (`safe_search/gather.rs`).
    pub gathered: usize,
    /// Descents restarted from the best local optimum with a kick
    /// (`safe_search/kick.rs`).
    pub restarts: usize,
    /// Progress-grid cells timed.
    pub cells: u64,
    /// Whether a limit stopped the search (with restarts, one that reached a local optimum
    /// too goes on until a limit stops it).
    pub stopped_by_limit: bool,
}

/// How long the search may run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafeSearchLimits {
    /// Nearest holes tried per hole and boom.
    pub neighbours: usize,
    /// Longest run of holes relocated at once.
    pub segment_max: usize,
    /// Candidates timed at most (the start included).
    pub max_evaluations: usize,
    /// Progress-grid cells timed at most, summed over the candidates (a candidate of chains
    /// with a and b activities costs a × b): what bounds the search on large rounds.
    pub max_cells: u64,
    /// Whether a search that ends in a local optimum with budget left restarts from the
    /// best one with a kick (`safe_search/kick.rs`) until the budget is spent.
    pub restarts: bool,
}

impl SafeSearchLimits {
    /// Whether the search that did `stats` has spent its candidates or its grid cells.
    fn spent(&self, stats: &SafeSearchStats) -> bool {
        stats.evaluations >= self.max_evaluations || stats.cells >= self.max_cells
    }
}

/// Improves `orders` in place; returns their cost and what the search did.
pub fn improve_safe<C: ChainConflicts>(
    p: &Problem,
    conflicts: &mut C,
    orders: &mut [Vec<usize>; BOOMS],
    limits: SafeSearchLimits,
) -> Result<(SafeCost, SafeSearchStats), C::Error> {
    let mut stats = SafeSearchStats::default();
    let cells = |o: &[Vec<usize>; BOOMS]| -> u64 {
        o.iter()
            .map(|x| {
                if x.is_empty() {
                    1
                } else {
                    2 * x.len() as u64 + 3
                }
            })
            .product()
    };
    let eval = |conflicts: &mut C,
                o: &[Vec<usize>; BOOMS],
                chains: &[BoomChain; BOOMS],
                exact: bool| { conflicts.cost(o, chains, exact) };
    stats.evaluations += 1;
    stats.cells += cells(orders);
    let start = chains_of(p, orders);
    let mut best = eval(conflicts, orders, &start, true)?;
    conflicts.incumbent(orders, &start)?;
    let near = near_lists(p, limits.neighbours);
    let mut chains = start;
    // The level of the moves tried: 1 is single holes, swaps, 2-opt and the gather move;
    // L > 1 is runs of L holes.
    let top = limits.segment_max.max(1);
    let mut depth = 1;
    // The best local optimum so far, once the levels have ended in one, and the kicks that
    // restart the descent from it.
    let mut kept: Option<(SafeCost, [Vec<usize>; BOOMS])> = None;
    let mut kicks = Kicks::default();
    loop {
        stats.passes += 1;
        let level = Level::at(depth);
        let mut improved = false;
        // The pass's items: each hole, then (on the first level) the gather move.
        for item in 0..=p.n {
            let gathered = if item == p.n && depth == 1 {
                gather::gathered(p, orders)
            } else {
                Vec::new()
            };
            let hole = (item < p.n).then_some(item);
            let moves = hole.map(|h| Candidates::new(p, orders, &near, h, level));
            for cand in gathered.into_iter().chain(moves.into_iter().flatten()) {
                if limits.spent(&stats) {
                    stats.stopped_by_limit = true;
                    return Ok(better_kept(best, orders, kept, stats));
                }
                stats.evaluations += 1;
                // Chains without waits that cannot beat the incumbent need no walk.
                chains_into(p, &cand, &mut chains);
                if best.beats_any(conflicts.bad_moves(&cand), chain_floor_s(&chains)) {
                    stats.floored += 1;
                    continue;
                }
                stats.cells += cells(&cand);
                // Screen with what is known (unknown pairs clear), then decide exactly.
                if !conflicts.screen(&cand, &chains, &best)? {
                    continue;
                }
                stats.exact += 1;
                stats.cells += cells(&cand);
                let c = eval(conflicts, &cand, &chains, true)?;
                if c.better_than(&best) {
                    conflicts.incumbent(&cand, &chains)?;
                    best = c;
                    *orders = cand;
                    stats.accepted += 1;
                    stats.gathered += usize::from(hole.is_none());
                    improved = true;
                    // The pass goes on at its level with the next item; the next pass starts
                    // again from the first level.
                    depth = 1;
                    break;
                }
            }
        }
        if !improved {
            if depth < top {
                depth += 1;
                continue;
            }
            // A local optimum of every level: keep it if it is the best, then restart from
            // the best with a kick while the budget lasts.
            if kept.as_ref().is_none_or(|(k, _)| best.better_than(k)) {
                kept = Some((best, orders.clone()));
            }
            let kicked = match &kept {
                Some((_, from)) if limits.restarts && !limits.spent(&stats) => kicks.kick(p, from),
                _ => None,
            };
            let Some(kicked) = kicked else {
                return Ok(better_kept(best, orders, kept, stats));
            };
            *orders = kicked;
            chains_into(p, orders, &mut chains);
            stats.evaluations += 1;
            stats.cells += cells(orders);
            stats.restarts += 1;
            best = eval(conflicts, orders, &chains, true)?;
            conflicts.incumbent(orders, &chains)?;
            depth = 1;
        }
    }
}

/// The better of the search's incumbent (`cost`, `orders`) and the best local optimum kept,
/// written into `orders`, with `stats`.
fn better_kept(
    cost: SafeCost,
    orders: &mut [Vec<usize>; BOOMS],
    kept: Option<(SafeCost, [Vec<usize>; BOOMS])>,
    stats: SafeSearchStats,
) -> (SafeCost, SafeSearchStats) {
    match kept {
        Some((k, from)) if k.better_than(&cost) => {
            *orders = from;
            (k, stats)
        }
        _ => (cost, stats),
    }
}

#[cfg(test)]
#[path = "safe_search_tests.rs"]
mod tests;
