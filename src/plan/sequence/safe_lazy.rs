//! [`super::safe`]'s safe timing of fixed orders on a grid asked cell by cell ([`Cells`]):
//! the same times, asking only the pairs that can change them.
//!
//! **Why it gives the same times.** The eager timing orients every conflict C as the walk's
//! times W order it (the *W-orientation*: the left activity first when it ends by the time
//! the right one starts in W) and takes the earliest times T* of the event graph. Earliest
//! times only grow with edges, so the times T of the graph with the conflicts found so far
//! are ≤ T*. If T keeps the W-orientation of every pair not yet asked, it satisfies every
//! edge of the full graph, so T ≥ T* as well: T = T*. Hence the timing asks only the pairs
//! whose W-orientation T breaks, adds those that clash and solves again, until none is
//! broken (`settle`). A pair known clear never matters; one never asked is W-oriented
//! (flips only touch known conflicts).
//!
//! **Flips** go as in [`super::safe`]: conflicts in (left, right) order, each flipped and
//! timed when it binds (its second activity starts when the first ends), kept if the finish
//! is earlier, up to the same limit. A pair not yet asked is asked when it binds, since only
//! then can the eager timing flip it; each trial settles as above. So the trials are the
//! eager timing's, in the same order, with the same times.
//!
//! The walk asks its own cells ([`walk_cells`]); those found to clash start the graph.
//! Statistics count the conflicts found, not every conflict of the grid.

use super::decode::Decoded;
use super::events::{ActivityConflict, BoomChain, EventGraph, EventTiming, drill_end_s, span};
use super::grid::Cells;
use super::model::BOOMS;
use super::safe::{SafeOutcome, SafeStats, SafeTimes};
use super::walk::walk_cells;

const EPS_S: f64 = 1e-9;
const UNASKED: u8 = 0;
const CLEAR: u8 = 1;
const CLASH: u8 = 2;

/// What [`safe_timing_cells`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct LazySafe {
    /// The safe timing; its `left_first` follows [`Self::conflicts`].
    pub outcome: SafeOutcome,
    /// The conflicts found, in (left, right) order.
    pub conflicts: Vec<ActivityConflict>,
    /// Cells asked of the grid, the walk's included.
    pub asked: usize,
}

/// The grid's answers as asked, and the conflicts found so far (numbered as found).
struct Known<'c, C> {
    cells: &'c mut C,
    enforce_parks: bool,
    cols: usize,
    state: Vec<u8>,
    id: Vec<u32>,
    found: Vec<ActivityConflict>,
    asked: usize,
}

impl<C: Cells> Cells for Known<'_, C> {
    fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool {
        if enforce_parks != self.enforce_parks {
            return self.cells.clash(a, b, enforce_parks);
        }
        let cell = a * self.cols + b;
        if self.state[cell] == UNASKED {
            self.asked += 1;
            self.state[cell] = if self.cells.clash(a, b, enforce_parks) {
                CLASH
            } else {
                CLEAR
            };
        }
        self.state[cell] == CLASH
    }

    fn known_finishable(&mut self, ia: usize, ib: usize, enforce_parks: bool) -> Option<bool> {
        self.cells.known_finishable(ia, ib, enforce_parks)
    }
}

/// Why a settle stopped short of times.
enum Unsettled {
    /// The orientation has a positive cycle.
    Cycle,
    /// A conflict's W-orientation cannot be taken (conflict index into `found`).
    Unorientable(usize),
}

/// The timing state: the walk's times, the orientation of each found conflict.
struct Timing<'w> {
    walked: &'w [Vec<f64>; BOOMS],
    left_first: Vec<bool>,
}

impl Timing<'_> {
    /// The W-orientation of cell (a, b): the left activity first.
    fn w_left_first(&self, a: usize, b: usize) -> bool {
        span(&self.walked[0], a).1 <= span(&self.walked[1], b).0 + EPS_S
    }

    /// Numbers the clashing cell (a, b) as a found conflict, W-oriented.
    fn found<C: Cells>(&mut self, k: &mut Known<C>, a: usize, b: usize) -> usize {
        let id = k.found.len();
        k.found.push(ActivityConflict { left: a, right: b });
        k.id[a * k.cols + b] = id as u32;
        self.left_first.push(self.w_left_first(a, b));
        id
    }
}

/// Adds conflict `id` to `g` in orientation `o`, if it can be taken.
fn orient(g: &mut EventGraph, c: &ActivityConflict, id: usize, o: bool) -> Result<(), Unsettled> {
    if !g.orientable(c, o) {
        return Err(Unsettled::Unorientable(id));
    }
    g.orient(id, c, o);
    Ok(())
}

/// Whether (a, b) oriented `left_first` binds under `times`: the second starts when the
/// first ends.
fn binding(times: &[Vec<f64>; BOOMS], a: usize, b: usize, left_first: bool) -> bool {
    let (l, r) = (span(&times[0], a), span(&times[1], b));
    let (first_end, second_start) = if left_first { (l.1, r.0) } else { (r.1, l.0) };
    (second_start - first_end).abs() <= EPS_S
}

/// The earliest times of `g` with every pair that could break them asked (module docs);
/// conflicts found on the way are added to `g` W-oriented and listed in `new`.
fn settle<C: Cells>(
    g: &mut EventGraph,
    k: &mut Known<C>,
    tm: &mut Timing,
    new: &mut Vec<usize>,
) -> Result<[Vec<f64>; BOOMS], Unsettled> {
    let rows = k.state.len() / k.cols.max(1);
    loop {
        let t = match g.solve() {
            EventTiming::Feasible(t) => t,
            EventTiming::Cycle(_) => return Err(Unsettled::Cycle),
        };
        let mut added = false;
        for a in 0..rows {
            let l = span(&t[0], a);
            for b in 0..k.cols {
                if k.state[a * k.cols + b] != UNASKED {
                    continue;
                }
                let r = span(&t[1], b);
                let o = tm.w_left_first(a, b);
                let broken = if o { r.0 < l.1 } else { l.0 < r.1 };
                if broken && k.clash(a, b, k.enforce_parks) {
                    let id = tm.found(k, a, b);
                    orient(g, &k.found[id], id, tm.left_first[id])?;
                    new.push(id);
                    added = true;
                }
            }
        }
        if !added {
            return Ok(t);
        }
    }
}

fn cost(chains: &[BoomChain; BOOMS], times: &[Vec<f64>; BOOMS]) -> Decoded {
    let finish_s: [f64; BOOMS] = std::array::from_fn(|k| drill_end_s(&chains[k], &times[k]));
    Decoded {
        makespan_s: finish_s[0].max(finish_s[1]),
        finish_s,
    }
}

fn unresolved(conflict: usize, reason: &str) -> SafeOutcome {
    SafeOutcome::Unresolved {
        conflict,
        reason: reason.into(),
    }
}

/// [`super::safe::safe_timing`] of `chains` with the conflicts of `cells` (parks counting
/// when `enforce_parks`), asking only the cells it needs (module docs).
pub fn safe_timing_cells<C: Cells>(
    chains: &[BoomChain; BOOMS],
    cells: &mut C,
    enforce_parks: bool,
    max_flips: usize,
) -> LazySafe {
    let acts = [chains[0].activities(), chains[1].activities()];
    let mut k = Known {
        cells,
        enforce_parks,
        cols: acts[1],
        state: vec![UNASKED; acts[0] * acts[1]],
        id: vec![u32::MAX; acts[0] * acts[1]],
        found: Vec::new(),
        asked: 0,
    };
    let outcome = time(chains, &mut k, max_flips);
    let mut order: Vec<usize> = (0..k.found.len()).collect();
    order.sort_unstable_by_key(|&i| (k.found[i].left, k.found[i].right));
    let conflicts: Vec<ActivityConflict> = order.iter().map(|&i| k.found[i]).collect();
    let outcome = match outcome {
        Ok((times, left_first, stats)) => {
            let d = cost(chains, &times);
            SafeOutcome::Timed(Box::new(SafeTimes {
                times,
                left_first: order.iter().map(|&i| left_first[i]).collect(),
                finish_s: d.finish_s,
                makespan_s: d.makespan_s,
                stats,
            }))
        }
        // The conflict named by its place in (left, right) order.
        Err(SafeOutcome::Unresolved { conflict, reason }) => SafeOutcome::Unresolved {
            conflict: order
                .iter()
                .position(|&i| i == conflict)
                .unwrap_or(usize::MAX),
            reason,
        },
        Err(timed) => timed,
    };
    LazySafe {
        outcome,
        conflicts,
        asked: k.asked,
    }
}

type Timed = ([Vec<f64>; BOOMS], Vec<bool>, SafeStats);

fn time<C: Cells>(
    chains: &[BoomChain; BOOMS],
    k: &mut Known<C>,
    max_flips: usize,
) -> Result<Timed, SafeOutcome> {
    let enforce = k.enforce_parks;
    let Some(walked) = walk_cells(chains, k, enforce) else {
        return Err(unresolved(
            usize::MAX,
            "no interleaving of the two rounds, one move at a time, keeps every \
             conflicting pair apart from the start at park to the end at park",
        ));
    };
    let bug = |u: Unsettled| match u {
        Unsettled::Cycle => unresolved(usize::MAX, "the walk's orientation has a cycle (a bug)"),
        Unsettled::Unorientable(id) => unresolved(
            id,
            "the walk left a pair that no order can keep apart (a bug)",
        ),
    };
    let mut tm = Timing {
        walked: &walked,
        left_first: Vec::new(),
    };
    let mut g = EventGraph::new(chains.clone());
    // The walk's conflicts start the graph.
    for cell in 0..k.state.len() {
        if k.state[cell] == CLASH {
            let id = tm.found(k, cell / k.cols, cell % k.cols);
            orient(&mut g, &k.found[id], id, tm.left_first[id]).map_err(bug)?;
        }
    }
    let mut new = Vec::new();
    let mut times = settle(&mut g, k, &mut tm, &mut new).map_err(bug)?;
    let mut stats = SafeStats::default();
    let mut current = cost(chains, &times);
    'passes: loop {
        let mut improved = false;
        for cell in 0..k.state.len() {
            if k.state[cell] == CLEAR {
                continue;
            }
            if stats.flips.0 >= max_flips {
                break 'passes;
            }
            let (a, b) = (cell / k.cols, cell % k.cols);
            let o_now = match k.state[cell] {
                CLASH => tm.left_first[k.id[cell] as usize],
                _ => tm.w_left_first(a, b),
            };
            if !binding(&times, a, b, o_now) {
                continue;
            }
            if k.state[cell] == UNASKED {
                if !k.clash(a, b, enforce) {
                    continue;
                }
                let id = tm.found(k, a, b);
                orient(&mut g, &k.found[id], id, o_now).map_err(bug)?;
            }
            let id = k.id[cell] as usize;
            let c = k.found[id];
            let o = !tm.left_first[id];
            if !g.orientable(&c, o) {
                continue;
            }
            let mut g2 = g.clone();
            g2.unorient(id);
            g2.orient(id, &c, o);
            stats.flips.0 += 1;
            new.clear();
            match settle(&mut g2, k, &mut tm, &mut new) {
                Ok(t) if cost(chains, &t).better_than(&current) => {
                    g = g2;
                    tm.left_first[id] = o;
                    current = cost(chains, &t);
                    times = t;
                    stats.flips.1 += 1;
                    improved = true;
                    continue;
                }
                Ok(_) | Err(Unsettled::Cycle) => {}
                Err(u) => return Err(bug(u)),
            }
            // Not kept: the conflicts the trial found go into the kept graph, W-oriented.
            for &n in &new {
                orient(&mut g, &k.found[n], n, tm.left_first[n]).map_err(bug)?;
            }
        }
        if !improved {
            break;
        }
    }
    stats.conflicts = k.found.len();
    stats.binding = k
        .found
        .iter()
        .zip(&tm.left_first)
        .filter(|(c, o)| binding(&times, c.left, c.right, **o))
        .count();
    Ok((times, tm.left_first, stats))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::sequence::grid::ConflictTable;
    use crate::plan::sequence::grid::tests::unit;
    use crate::plan::sequence::safe::{SafeInput, safe_timing};

    fn chain(seed: u64, boom: usize, holes: usize) -> BoomChain {
        // Few distinct durations, so that ties (and binding conflicts) are common.
        BoomChain {
            drill_s: (0..holes)
                .map(|i| [5.0, 10.0, 20.0][(unit(seed, 100 + boom, i) * 3.0) as usize])
                .collect(),
            transit_s: (0..=holes)
                .map(|i| [1.0, 2.0, 3.0][(unit(seed, 200 + boom, i) * 3.0) as usize])
                .collect(),
        }
    }

    /// Counts what it is asked.
    struct Counted<'t>(&'t ConflictTable, usize);

    impl Cells for Counted<'_> {
        fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool {
            self.1 += 1;
            Cells::clash(&mut self.0, a, b, enforce_parks)
        }
    }

    proptest::proptest! {
        #[test]
        fn the_lazy_timing_is_the_eager_one_and_asks_each_cell_once(
            holes in (0usize..7, 0usize..7),
            density in 0.0f64..0.5,
            seed in 0u64..u64::MAX,
            enforce in proptest::bool::ANY,
            max_flips in 0usize..40,
        ) {
            let chains = [chain(seed, 0, holes.0), chain(seed, 1, holes.1)];
            let table = ConflictTable::from_fn(&chains, |a, b| unit(seed, a, b) < density);
            let (hard, park) = table.conflicts();
            let mut all = hard;
            if enforce {
                all.extend(park);
            }
            all.sort_unstable_by_key(|c| (c.left, c.right));
            let eager = safe_timing(&SafeInput {
                chains: chains.clone(),
                conflicts: &all,
                max_flips,
            });
            let mut cells = Counted(&table, 0);
            let lazy = safe_timing_cells(&chains, &mut cells, enforce, max_flips);
            proptest::prop_assert_eq!(cells.1, lazy.asked);
            proptest::prop_assert!(lazy.asked <= chains[0].activities() * chains[1].activities());
            match (&eager, &lazy.outcome) {
                (SafeOutcome::Timed(e), SafeOutcome::Timed(l)) => {
                    for k in 0..BOOMS {
                        for (x, y) in e.times[k].iter().zip(&l.times[k]) {
                            proptest::prop_assert!((x - y).abs() <= 1e-9, "{:?} {:?}", e.times, l.times);
                        }
                    }
                    proptest::prop_assert_eq!(e.stats.flips, l.stats.flips);
                    // Every conflict found is one of the eager timing's, oriented alike.
                    for (c, o) in lazy.conflicts.iter().zip(&l.left_first) {
                        let i = all.iter().position(|x| x == c);
                        proptest::prop_assert!(i.is_some(), "{:?} is no conflict", c);
                        proptest::prop_assert_eq!(e.left_first[i.unwrap_or(0)], *o);
                    }
                }
                (SafeOutcome::Unresolved { reason: r1, .. }, SafeOutcome::Unresolved { reason: r2, .. }) => {
                    proptest::prop_assert_eq!(r1, r2);
                }
                (e, l) => proptest::prop_assert!(false, "eager {:?}, lazy {:?}", e, l),
            }
        }
    }
}
