//! A deadlock-free chronological construction of the timeline (see [`super::events`]): the
//! two booms step forward in time, one move at a time, never overlapping a conflicting pair
//! and never entering a state from which the round cannot be finished.
//!
//! A state is where each boom stands now (an open activity: a park or a stay, whose end is
//! not decided yet): a cell (a, b) of the *progress grid* of the two chains. A step of boom
//! k is its next transit and the stay (or final park) it leads to, taken while the other
//! boom stands still. It is *blocked* when either activity conflicts with where the other
//! boom stands; otherwise it starts when k has drilled its current hole and after every
//! conflicting activity of the other boom that has ended.
//!
//! A state is *finishable* when some sequence of unblocked steps leads from it to both booms
//! back at their final parks: a monotone path through the grid that avoids the blocked
//! steps. It is reachability in a DAG, decided exactly (a backward pass over the whole grid,
//! or on demand for the cells the walk asks, [`LazyFinishable`]), so the rule is necessary
//! as well as sufficient within the one-step-at-a-time model, unlike a witness that lets one
//! boom finish while the other stands still. Only steps into finishable states are taken,
//! so from a finishable start there is always a step. Among the allowed steps, the earliest
//! goes (left on a tie).
//!
//! Every conflicting pair is kept apart in the walk's times, so its orientation is feasible;
//! [`super::safe`] then takes the earliest times of that orientation and improves it.

use super::events::{ActivityConflict, BoomChain};
use super::grid::{Cells, ConflictTable, LazyFinishable};
use super::model::BOOMS;

/// Walks the chains; `None` if the round cannot be finished from the start (both booms at
/// park).
pub fn walk(
    chains: &[BoomChain; BOOMS],
    conflicts: &[ActivityConflict],
) -> Option<[Vec<f64>; BOOMS]> {
    let acts = [chains[0].activities(), chains[1].activities()];
    walk_table(chains, &ConflictTable::new(acts, conflicts))
}

/// Walks the chains with the conflicts of `table` (parks as its `enforce_parks` says).
pub fn walk_table(chains: &[BoomChain; BOOMS], table: &ConflictTable) -> Option<[Vec<f64>; BOOMS]> {
    walk_cells(chains, &mut &*table, table.enforce_parks)
}

/// Walks the chains asking `cells` for the conflicts it meets, with conflicts against a park
/// counting when `enforce_parks`. Finishability is decided on demand
/// ([`LazyFinishable`]), so a walk asks for a small part of the grid, not all of it.
pub fn walk_cells<C: Cells>(
    chains: &[BoomChain; BOOMS],
    cells: &mut C,
    enforce_parks: bool,
) -> Option<[Vec<f64>; BOOMS]> {
    match walk_cells_until(chains, cells, enforce_parks, |_| false) {
        WalkEnd::Times(times) => Some(times),
        WalkEnd::Unfinishable | WalkEnd::Stopped => None,
    }
}

/// How [`walk_cells_until`] ended.
#[derive(Debug, Clone, PartialEq)]
pub enum WalkEnd {
    /// The walk's start times, per boom and activity.
    Times([Vec<f64>; BOOMS]),
    /// The round cannot be finished from the start.
    Unfinishable,
    /// `stop` said so.
    Stopped,
}

/// How [`walk_cells_until_in`] ended; when [`Walked::Finished`], the times are
/// [`WalkScratch::times`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Walked {
    /// Both booms are back at their final parks.
    Finished,
    /// The round cannot be finished from the start.
    Unfinishable,
    /// `stop` said so.
    Stopped,
}

/// What a walk works in, kept from one walk to the next so that a search that walks many
/// candidates does not allocate and zero its buffers each time. Nothing carries over: every
/// walk starts from a reset.
#[derive(Debug, Clone)]
pub struct WalkScratch {
    /// Per boom: its moves and drilling from transit i to the end of its last hole.
    rest: [Vec<f64>; BOOMS],
    /// Per boom and activity: when it started (valid up to the activity the boom stands at).
    start: [Vec<f64>; BOOMS],
    finishable: LazyFinishable,
}

impl Default for WalkScratch {
    fn default() -> Self {
        WalkScratch {
            rest: [Vec::new(), Vec::new()],
            start: [Vec::new(), Vec::new()],
            finishable: LazyFinishable::new([0, 0], true),
        }
    }
}

impl WalkScratch {
    /// The last finished walk's start times, per boom and activity.
    pub fn times(&self) -> &[Vec<f64>; BOOMS] {
        &self.start
    }
}

/// [`walk_cells`], asking `stop` before the first step and after every step with a lower
/// bound on when each boom will end its last hole (its current activity's start, plus the
/// drilling and moves still ahead of it without waits: the walk only adds waits), and
/// stopping when it says so.
pub fn walk_cells_until<C: Cells>(
    chains: &[BoomChain; BOOMS],
    cells: &mut C,
    enforce_parks: bool,
    stop: impl FnMut([f64; BOOMS]) -> bool,
) -> WalkEnd {
    let mut scratch = WalkScratch::default();
    match walk_cells_until_in(chains, cells, enforce_parks, stop, &mut scratch) {
        Walked::Finished => WalkEnd::Times(scratch.start),
        Walked::Unfinishable => WalkEnd::Unfinishable,
        Walked::Stopped => WalkEnd::Stopped,
    }
}

/// [`walk_cells_until`] in `scratch`, which holds the times when it has
/// [`Walked::Finished`]: the same walk, with buffers reused.
pub fn walk_cells_until_in<C: Cells>(
    chains: &[BoomChain; BOOMS],
    cells: &mut C,
    enforce_parks: bool,
    mut stop: impl FnMut([f64; BOOMS]) -> bool,
    scratch: &mut WalkScratch,
) -> Walked {
    let acts = [chains[0].activities(), chains[1].activities()];
    let WalkScratch {
        rest,
        start,
        finishable,
    } = scratch;
    for (k, r) in rest.iter_mut().enumerate() {
        let c = &chains[k];
        r.clear();
        r.resize(c.holes() + 1, 0.0);
        for i in (0..c.holes()).rev() {
            r[i] = r[i + 1] + c.transit_s[i] + c.drill_s[i];
        }
    }
    for (k, s) in start.iter_mut().enumerate() {
        s.clear();
        s.resize(acts[k], 0.0);
    }
    let last = [acts[0] - 1, acts[1] - 1];
    let mut cur = [0usize; BOOMS];
    finishable.reset(last, enforce_parks);
    // Activity x of boom k against activity y of the other boom.
    let clash = |cells: &mut C, k: usize, x: usize, y: usize| {
        if k == 0 {
            cells.clash(x, y, enforce_parks)
        } else {
            cells.clash(y, x, enforce_parks)
        }
    };
    // A walk that cannot win even without waits need not look for a way to finish.
    if stop(std::array::from_fn(|k| rest[k][0])) {
        return Walked::Stopped;
    }
    if !finishable.at_start(cells) {
        return Walked::Unfinishable;
    }
    while cur[0] < last[0] || cur[1] < last[1] {
        // Each boom's unblocked step and when it could start.
        let mut steps: [Option<(f64, usize)>; BOOMS] = [None; BOOMS];
        for k in 0..BOOMS {
            let j = cur[k];
            if j == last[k] {
                continue;
            }
            let o = 1 - k;
            let (tr, st) = (j + 1, j + 2);
            if clash(cells, k, tr, cur[o]) || clash(cells, k, st, cur[o]) {
                continue;
            }
            // A state already known to be a dead end need not be timed.
            let mut next = cur;
            next[k] = st;
            if finishable.known(next) == Some(false) {
                continue;
            }
            let chain = &chains[k];
            let drill = if j == 0 {
                0.0
            } else {
                chain.drill_s[j / 2 - 1]
            };
            let m = chain.transit_s[(tr - 1) / 2];
            let mut t = start[k][j] + drill;
            // The other boom's activities end in order, so scanning back from the latest,
            // none before one that ends by t can delay the step.
            for b in (0..cur[o]).rev() {
                let end = start[o][b + 1];
                if end <= t {
                    break;
                }
                if clash(cells, k, tr, b) {
                    t = t.max(end);
                }
                if clash(cells, k, st, b) {
                    t = t.max(end - m);
                }
            }
            steps[k] = Some((t, k));
        }
        // The earliest step into a finishable state goes, the left on a tie: the later one's
        // state is looked at only if the earlier one's cannot be finished.
        if let [Some((t0, _)), Some((t1, _))] = steps
            && t1 < t0
        {
            steps.swap(0, 1);
        }
        let best = steps.into_iter().flatten().find(|&(_, k)| {
            let mut next = cur;
            next[k] += 2;
            finishable.at(cells, next)
        });
        // A finishable state always has a step into one; this only guards the invariant.
        let Some((t, k)) = best else {
            return Walked::Unfinishable;
        };
        let j = cur[k];
        start[k][j + 1] = t;
        start[k][j + 2] = t + chains[k].transit_s[j / 2];
        cur[k] = j + 2;
        if stop(std::array::from_fn(|k| {
            least_end(&chains[k], &rest[k], cur[k], &start[k])
        })) {
            return Walked::Stopped;
        }
    }
    Walked::Finished
}

/// The least end of `chain`'s last hole with the boom standing at activity `j` (started at
/// `start[j]`), `rest` its moves and drilling from each transit on.
fn least_end(chain: &BoomChain, rest: &[f64], j: usize, start: &[f64]) -> f64 {
    let m = chain.holes();
    if m == 0 {
        0.0
    } else if j == 0 {
        rest[0]
    } else {
        // Stay i is activity 2i + 2; past the last one, the final park counts from it.
        let i = (j / 2 - 1).min(m - 1);
        start[2 * i + 2] + chain.drill_s[i] + rest[i + 1]
    }
}
