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
//!
//! A search walks many rounds that differ from one another in a few holes. A walk keeps its
//! buffers from one round to the next ([`WalkScratch`]), and a round whose chains agree
//! with an earlier walk's up to some activity replays that walk's first steps instead of
//! walking them ([`WalkPath`] shows why they are the same steps).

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
/// walk starts from a reset. It also records the walk's path, for [`WalkPath`].
#[derive(Debug, Clone)]
pub struct WalkScratch {
    /// Per boom: its moves and drilling from transit i to the end of its last hole.
    rest: [Vec<f64>; BOOMS],
    /// Per boom and activity: when it started (valid up to the activity the boom stands at).
    start: [Vec<f64>; BOOMS],
    finishable: LazyFinishable,
    /// The state before each step, and after the last.
    states: Vec<[u32; BOOMS]>,
    /// The first step at which a step was passed over because its state cannot be finished
    /// (`usize::MAX` if none).
    first_pass_over: usize,
}

impl Default for WalkScratch {
    fn default() -> Self {
        WalkScratch {
            rest: [Vec::new(), Vec::new()],
            start: [Vec::new(), Vec::new()],
            finishable: LazyFinishable::new([0, 0], true),
            states: Vec::new(),
            first_pass_over: usize::MAX,
        }
    }
}

impl WalkScratch {
    /// The last finished walk's start times, per boom and activity.
    pub fn times(&self) -> &[Vec<f64>; BOOMS] {
        &self.start
    }

    /// The last walk's path, if it [`Walked::Finished`] with `enforce_parks` as given.
    pub fn path(&self, enforce_parks: bool) -> WalkPath {
        WalkPath {
            enforce_parks,
            states: self.states.clone(),
            first_pass_over: self.first_pass_over,
            start: self.start.clone(),
        }
    }
}

/// The path of a finished walk: the states it stood in, step by step, and its times. A walk
/// of other chains whose activities are the same up to some point can replay its first
/// steps instead of walking them ([`Resume`]).
///
/// **Why a replay is the same walk.** A step taken from state (a, b) is decided by the
/// cells of rows up to a + 2 and columns up to b + 2 (the steps' transits and stays
/// against where the other boom stands and has stood), by those activities' durations, and
/// by whether the state each step leads to can be finished. Where both chains' activities
/// are the path's, the cells and durations are too. Finishability is not (it looks ahead,
/// into activities that differ), but the replay only covers steps where the earliest step
/// was taken, none passed over as unfinishable, and the walk that resumes first makes sure
/// that the state it resumes in can be finished: then so can every state the replayed
/// steps led to, since each leads to the next by a step that is not blocked. So the replayed
/// steps are the ones the walk would take, with the same times.
#[derive(Debug, Clone, Default)]
pub struct WalkPath {
    /// Whether parks counted.
    pub enforce_parks: bool,
    states: Vec<[u32; BOOMS]>,
    first_pass_over: usize,
    start: [Vec<f64>; BOOMS],
}

impl WalkPath {
    /// How many of its steps a walk can replay whose chains' activities are the path's
    /// below `differ` (per boom, the first activity that differs; `usize::MAX` if none).
    pub fn shared_steps(&self, differ: [usize; BOOMS]) -> usize {
        let steps = self
            .states
            .len()
            .saturating_sub(1)
            .min(self.first_pass_over);
        // The step from (a, b) reads rows up to a + 2 and columns up to b + 2; states only
        // grow along the path.
        self.states[..steps].partition_point(|s| {
            (s[0] as usize).saturating_add(2) < differ[0]
                && (s[1] as usize).saturating_add(2) < differ[1]
        })
    }
}

/// Per boom, the first activity of the chain of `orders` that is not the same as in the
/// chain of `own` (`usize::MAX` if the orders are the same): the transit into the first
/// position i where they differ, activity 2i + 1 (a chain is park, then transit and stay
/// per hole, then the transit home and the final park).
pub fn first_differing(orders: &[Vec<usize>; BOOMS], own: &[Vec<usize>; BOOMS]) -> [usize; BOOMS] {
    std::array::from_fn(|k| {
        let (a, b) = (&orders[k], &own[k]);
        if a == b {
            usize::MAX
        } else {
            2 * a.iter().zip(b).take_while(|(x, y)| x == y).count() + 1
        }
    })
}

/// Where a walk may start instead of the start: after the first `steps` steps of `path`
/// ([`WalkPath::shared_steps`] of the walk's chains). A walk with parks counted otherwise
/// than the path's, or whose resume state cannot be finished, walks from the start.
#[derive(Debug, Clone, Copy)]
pub struct Resume<'p> {
    /// The path.
    pub path: &'p WalkPath,
    /// Steps to replay.
    pub steps: usize,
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
    match walk_cells_until_in(chains, cells, enforce_parks, stop, None, &mut scratch) {
        Walked::Finished => WalkEnd::Times(scratch.start),
        Walked::Unfinishable => WalkEnd::Unfinishable,
        Walked::Stopped => WalkEnd::Stopped,
    }
}

/// [`walk_cells_until`] in `scratch`, which holds the times when it has
/// [`Walked::Finished`]: the same walk, with buffers reused, and the steps of `resume`
/// replayed rather than walked when they can be (see [`WalkPath`]).
pub fn walk_cells_until_in<C: Cells>(
    chains: &[BoomChain; BOOMS],
    cells: &mut C,
    enforce_parks: bool,
    mut stop: impl FnMut([f64; BOOMS]) -> bool,
    resume: Option<Resume<'_>>,
    scratch: &mut WalkScratch,
) -> Walked {
    let acts = [chains[0].activities(), chains[1].activities()];
    let WalkScratch {
        rest,
        start,
        finishable,
        states,
        first_pass_over,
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
    states.clear();
    *first_pass_over = usize::MAX;
    let replay = resume.filter(|r| r.steps > 0 && r.path.enforce_parks == enforce_parks);
    let resumed = replay.is_some_and(|r| {
        let s = r.path.states[r.steps];
        let at = [s[0] as usize, s[1] as usize];
        if !finishable.at(cells, at) {
            return false;
        }
        for k in 0..BOOMS {
            start[k][..=at[k]].copy_from_slice(&r.path.start[k][..=at[k]]);
        }
        states.extend_from_slice(&r.path.states[..=r.steps]);
        cur = at;
        true
    });
    if !resumed {
        if !finishable.at_start(cells) {
            return Walked::Unfinishable;
        }
        states.push([0, 0]);
    }
    while cur[0] < last[0] || cur[1] < last[1] {
        let step = states.len() - 1;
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
                *first_pass_over = (*first_pass_over).min(step);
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
            let ok = finishable.at(cells, next);
            if !ok {
                *first_pass_over = (*first_pass_over).min(step);
            }
            ok
        });
        // A finishable state always has a step into one; this only guards the invariant.
        let Some((t, k)) = best else {
            return Walked::Unfinishable;
        };
        let j = cur[k];
        start[k][j + 1] = t;
        start[k][j + 2] = t + chains[k].transit_s[j / 2];
        cur[k] = j + 2;
        states.push([cur[0] as u32, cur[1] as u32]);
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
