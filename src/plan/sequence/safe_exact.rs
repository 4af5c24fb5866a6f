//! The safe optimum of a small round: every assignment and order, each timed by the best
//! orientation of its activity conflicts.
//!
//! **Orientation** ([`exact_orientation`]), branch-and-bound on the event graph of
//! [`super::events`]: time the graph with the conflicts oriented so far; if some other
//! conflicting pair overlaps in those times, branch on its two orientations, else the times
//! are a safe schedule. Orienting a conflict adds a constraint, so the earliest times (and
//! the makespan, the last end of drilling) only grow down the tree, and a node that is not
//! below the incumbent is cut. Every safe schedule of the orders satisfies one leaf's
//! orientation (orient each pair as the schedule has it), so the best leaf is the optimum;
//! the walk and flips of [`super::safe`] are not exact, this is.
//!
//! **Orders** ([`exact_safe`]): every assignment of the reachable holes to booms that reach
//! them and every order of each boom's holes, up to [`SAFE_EXACT_MAX_HOLES`] holes, within
//! [`MAX_ENUMERATION_NODES`] orientation nodes in all. The
//! objective is [`SafeCost::better_than`]'s: fewest bad moves, then parks enforced (a timing
//! that keeps every park conflict apart exists), then, when none does, the fewest park
//! crossings on the progress grid ([`super::crossings`]), then the makespan. Orders whose waitless
//! chains cannot beat the incumbent are skipped before their conflicts are asked for.

use super::crossings::least_park_crossings;
use super::events::{ActivityConflict, BoomChain, EventGraph, EventTiming, drill_end_s, span};
use super::model::{BOOMS, Problem};
use super::safe_search::{ChainConflicts, SafeCost, chain_floor_s, chains_of};

/// Reachable holes up to which the timeline enumerates every order (720 pairs of orders at
/// 5 holes).
pub const SAFE_EXACT_MAX_HOLES: usize = 5;

/// Branch-and-bound nodes per orientation search at most.
pub const MAX_ORIENTATION_NODES: usize = 20_000;

/// Branch-and-bound nodes of [`exact_safe`] at most, over all its orders: a bound on its
/// time (each node is one timing of an event graph of at most 16 events). A search
/// stopped by it returns the best it found.
pub const MAX_ENUMERATION_NODES: usize = 200_000;

const EPS_S: f64 = 1e-9;

/// A safe timing of fixed chains.
#[derive(Debug, Clone, PartialEq)]
pub struct Oriented {
    /// Event times per boom, s.
    pub times: [Vec<f64>; BOOMS],
    /// Per conflict: whether the left activity goes first.
    pub left_first: Vec<bool>,
    /// When each boom ends its last hole, s.
    pub finish_s: [f64; BOOMS],
    /// max of `finish_s`.
    pub makespan_s: f64,
}

struct Bnb<'a> {
    chains: &'a [BoomChain; BOOMS],
    conflicts: &'a [ActivityConflict],
    g: EventGraph,
    oriented: Vec<Option<bool>>,
    best: Option<Oriented>,
    best_s: f64,
    nodes: usize,
    max_nodes: usize,
}

/// The safe timing of `chains` with the least makespan below `bound_s` that keeps every
/// pair of `conflicts` apart, or `None` if there is none (or none was found within
/// [`MAX_ORIENTATION_NODES`] nodes).
pub fn exact_orientation(
    chains: &[BoomChain; BOOMS],
    conflicts: &[ActivityConflict],
    bound_s: f64,
) -> Option<Oriented> {
    orient_within(chains, conflicts, bound_s, &mut { MAX_ORIENTATION_NODES })
}

/// [`exact_orientation`] within `budget` nodes (and at most [`MAX_ORIENTATION_NODES`]),
/// less the nodes it used.
fn orient_within(
    chains: &[BoomChain; BOOMS],
    conflicts: &[ActivityConflict],
    bound_s: f64,
    budget: &mut usize,
) -> Option<Oriented> {
    let mut b = Bnb {
        chains,
        conflicts,
        g: EventGraph::new(chains.clone()),
        oriented: vec![None; conflicts.len()],
        best: None,
        best_s: bound_s - EPS_S,
        nodes: 0,
        max_nodes: (*budget).min(MAX_ORIENTATION_NODES),
    };
    b.dfs();
    *budget = budget.saturating_sub(b.nodes);
    b.best
}

impl Bnb<'_> {
    fn dfs(&mut self) {
        self.nodes += 1;
        if self.nodes > self.max_nodes {
            return;
        }
        let EventTiming::Feasible(times) = self.g.solve() else {
            return;
        };
        let finish_s: [f64; BOOMS] =
            std::array::from_fn(|k| drill_end_s(&self.chains[k], &times[k]));
        let makespan_s = finish_s[0].max(finish_s[1]);
        if makespan_s >= self.best_s {
            return;
        }
        let overlapping = (0..self.conflicts.len()).find(|&i| {
            let c = &self.conflicts[i];
            let (l, r) = (span(&times[0], c.left), span(&times[1], c.right));
            self.oriented[i].is_none() && l.0 < r.1 - EPS_S && r.0 < l.1 - EPS_S
        });
        let Some(i) = overlapping else {
            let left_first = self
                .conflicts
                .iter()
                .zip(&self.oriented)
                .map(|(c, o)| {
                    o.unwrap_or_else(|| span(&times[0], c.left).1 <= times[1][c.right] + EPS_S)
                })
                .collect();
            self.best_s = makespan_s;
            self.best = Some(Oriented {
                times,
                left_first,
                finish_s,
                makespan_s,
            });
            return;
        };
        let c = self.conflicts[i];
        // The orientation the times already lean to first.
        let (l, r) = (span(&times[0], c.left), span(&times[1], c.right));
        let lean = l.0 <= r.0;
        for o in [lean, !lean] {
            if !self.g.orientable(&c, o) {
                continue;
            }
            self.g.orient(i, &c, o);
            self.oriented[i] = Some(o);
            self.dfs();
            self.oriented[i] = None;
            self.g.unorient(i);
        }
    }
}

/// The best orders of a small round.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactSafe {
    /// Hole indices per boom, in order.
    pub orders: [Vec<usize>; BOOMS],
    /// Their cost.
    pub cost: SafeCost,
}

/// Every order of `p`'s reachable holes (at most [`SAFE_EXACT_MAX_HOLES`], else `None`),
/// with its conflicts from `conflicts`: the best if it is [`SafeCost::better_than`]
/// `incumbent`.
pub fn exact_safe<C: ChainConflicts>(
    p: &Problem,
    conflicts: &mut C,
    incumbent: &SafeCost,
) -> Result<Option<ExactSafe>, C::Error> {
    let holes: Vec<usize> = (0..p.n)
        .filter(|&h| (0..BOOMS).any(|k| p.reaches(k, h)))
        .collect();
    if holes.len() > SAFE_EXACT_MAX_HOLES {
        return Ok(None);
    }
    let mut best = *incumbent;
    let mut found = None;
    let mut budget = MAX_ENUMERATION_NODES;
    for mask in 0u32..(1 << holes.len()) {
        let boom = |i: usize| ((mask >> i) & 1) as usize;
        if (0..holes.len()).any(|i| !p.reaches(boom(i), holes[i])) {
            continue;
        }
        let mine: [Vec<usize>; BOOMS] = std::array::from_fn(|k| {
            (0..holes.len())
                .filter(|&i| boom(i) == k)
                .map(|i| holes[i])
                .collect()
        });
        let (lefts, rights) = (permutations(&mine[0]), permutations(&mine[1]));
        for lo in &lefts {
            for ro in &rights {
                let orders = [lo.clone(), ro.clone()];
                let chains = chains_of(p, &orders);
                let bad = conflicts.bad_moves(&orders);
                if best.beats_any(bad, chain_floor_s(&chains)) {
                    continue;
                }
                let table = conflicts.table(&orders, &chains, true)?;
                let last = [chains[0].activities() - 1, chains[1].activities() - 1];
                let (hard, park) = table.conflicts();
                // The exact table may have found more bad moves.
                let bad = conflicts.bad_moves(&orders);
                let mut all = hard.clone();
                all.extend(park.iter().copied());
                // Should the parks not be kept apart, the fewest crossings of them on the
                // progress grid (at least 1: 0 is a grid that keeps them apart, and only a
                // spent budget leaves such orders untimed with them).
                let crossings =
                    least_park_crossings(&mut &table, last).map_or(u32::MAX, |c| c.max(1));
                let bound = |enforce: bool| {
                    let wins_outright = bad < best.bad_moves
                        || (bad == best.bad_moves
                            && !best.parks_enforced
                            && (enforce || crossings < best.park_crossings));
                    if wins_outright {
                        f64::INFINITY
                    } else {
                        best.makespan_s + EPS_S
                    }
                };
                // Without the parks only helps if it can beat the incumbent at all.
                let unenforced = bad < best.bad_moves
                    || (bad == best.bad_moves
                        && !best.parks_enforced
                        && crossings <= best.park_crossings);
                if budget == 0 {
                    return Ok(found);
                }
                let timed = orient_within(&chains, &all, bound(true), &mut budget)
                    .map(|o| (o, true))
                    .or_else(|| {
                        unenforced
                            .then(|| orient_within(&chains, &hard, bound(false), &mut budget))
                            .flatten()
                            .map(|o| (o, false))
                    });
                if let Some((o, enforced)) = timed {
                    let cost = SafeCost {
                        bad_moves: bad,
                        parks_enforced: enforced,
                        park_crossings: if enforced { 0 } else { crossings },
                        makespan_s: o.makespan_s,
                        finish_s: o.finish_s,
                    };
                    if cost.better_than(&best) {
                        best = cost;
                        found = Some(ExactSafe { orders, cost });
                    }
                }
            }
        }
    }
    Ok(found)
}

/// Whether a small round's orders can be timed with the parks enforced: `Some(true)` if a
/// safe timing keeps `hard` and `park` apart, `Some(false)` if only `hard`, `None` if no
/// orientation search finished with a timing.
pub fn parks_enforceable(
    chains: &[BoomChain; BOOMS],
    hard: &[ActivityConflict],
    park: &[ActivityConflict],
) -> Option<bool> {
    let mut all = hard.to_vec();
    all.extend_from_slice(park);
    if exact_orientation(chains, &all, f64::INFINITY).is_some() {
        Some(true)
    } else {
        exact_orientation(chains, hard, f64::INFINITY).map(|_| false)
    }
}

/// Every order of `items`.
fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
    if items.is_empty() {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for (i, &first) in items.iter().enumerate() {
        let mut rest = items.to_vec();
        rest.remove(i);
        for mut tail in permutations(&rest) {
            tail.insert(0, first);
            out.push(tail);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chain(drill: &[f64], transit: &[f64]) -> BoomChain {
        BoomChain {
            drill_s: drill.to_vec(),
            transit_s: transit.to_vec(),
        }
    }

    #[test]
    fn a_stay_conflict_costs_the_shorter_wait() {
        // One hole each, 10 s drilling, 1 s moves: apart both end at 11 s. If the stays
        // conflict, one boom waits for the other to leave: the other arrives at 1, leaves at
        // 11; the first arrives at 11 (having left park at 10) and ends at 21.
        let chains = [chain(&[10.0], &[1.0, 1.0]), chain(&[10.0], &[1.0, 1.0])];
        let free = exact_orientation(&chains, &[], f64::INFINITY).unwrap();
        assert!((free.makespan_s - 11.0).abs() < 1e-9);
        let stays = [ActivityConflict { left: 2, right: 2 }];
        let o = exact_orientation(&chains, &stays, f64::INFINITY).unwrap();
        assert!((o.makespan_s - 21.0).abs() < 1e-9, "{o:?}");
        // The bound is strict: nothing at 21 s is below 21 s.
        assert_eq!(exact_orientation(&chains, &stays, 21.0), None);
        assert!(exact_orientation(&chains, &stays, 21.0 + 1e-6).is_some());
    }

    #[test]
    fn a_final_park_cannot_go_first() {
        // The right boom's final park (activity 4) against the left's stay (2): the left
        // must drill before the right is back, which it can.
        let chains = [chain(&[10.0], &[1.0, 1.0]), chain(&[10.0], &[1.0, 1.0])];
        let o = exact_orientation(&chains, &[ActivityConflict { left: 2, right: 4 }], 1e9);
        let o = o.unwrap();
        assert!(o.left_first[0]);
        assert!((o.makespan_s - 11.0).abs() < 1e-9);
    }
}
