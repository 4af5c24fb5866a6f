//! Choosing which hole of each active conflict goes first, for fixed orders.
//!
//! With few active conflicts (≤ `max_exhaustive`) this is an exact branch-and-bound: fix
//! orientations one conflict at a time; the longest path with the undecided conflicts dropped
//! is a relaxation, so its (makespan, Σ finish) bounds every completion and prunes; a cycle
//! prunes too; and a relaxation whose times already keep every undecided pair apart is the
//! best completion of its subtree. The decoder's orientation is the first incumbent.
//!
//! With more, a local search flips one *binding* conflict at a time (one whose second hole
//! starts exactly when the first ends): flipping a slack conflict cannot shorten anything,
//! since dropping it changes no time and its reverse only adds a constraint.

use serde::{Deserialize, Serialize};

use super::decode::Decoded;
use super::longest_path::{Times, Timing, longest_path_active, longest_path_partial};
use super::model::{BOOMS, Problem};
use super::order::Placement;

const EPS_S: f64 = 1e-9;

/// How the orientation was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OrientMethod {
    /// Branch-and-bound; `proven` is false if it hit the node limit.
    Exhaustive {
        /// Nodes explored.
        nodes: usize,
        /// Whether the search finished (the orientation is optimal for these orders).
        proven: bool,
    },
    /// Flips of binding conflicts.
    Flips {
        /// Orientations timed.
        evaluations: usize,
        /// Flips kept.
        accepted: usize,
    },
}

/// Fixed orders, the orientation being improved, and the limits.
pub struct OrientInput<'a> {
    /// The problem.
    pub problem: &'a Problem,
    /// The orders.
    pub orders: &'a [Vec<usize>; BOOMS],
    /// Their placement.
    pub at: &'a Placement,
    /// Indices of the active conflicts.
    pub active: &'a [usize],
    /// Largest active set solved exactly.
    pub max_exhaustive: usize,
    /// Node limit of the exact search.
    pub max_nodes: usize,
    /// Passes of the flip search.
    pub flip_passes: usize,
}

fn cost(t: &Times) -> Decoded {
    Decoded {
        makespan_s: t.makespan_s,
        finish_s: t.finish_s,
    }
}

/// Whether the conflict c's pair is kept apart by `start_s`, and which goes first.
fn apart(inp: &OrientInput, start_s: &[f64], c: usize) -> Option<bool> {
    let p = inp.problem;
    let conflict = p.conflicts[c];
    let (a, b) = (conflict.left, conflict.right);
    let (sa, sb) = (start_s[a], start_s[b]);
    if sb >= sa + p.drill_s[0][a] - EPS_S {
        Some(true)
    } else if sa >= sb + p.drill_s[1][b] - EPS_S {
        Some(false)
    } else {
        None
    }
}

/// Improves `left_first` (feasible, timed by `times`) in place; returns the new times.
pub fn optimise(inp: &OrientInput, left_first: &mut [bool], times: Times) -> (Times, OrientMethod) {
    if inp.active.len() <= inp.max_exhaustive {
        exhaustive(inp, left_first, times)
    } else {
        flips(inp, left_first, times)
    }
}

struct Bnb<'a, 'b> {
    inp: &'a OrientInput<'b>,
    partial: Vec<Option<bool>>,
    best: (Decoded, Vec<bool>, Times),
    nodes: usize,
    aborted: bool,
}

impl Bnb<'_, '_> {
    fn dfs(&mut self) {
        self.nodes += 1;
        if self.nodes > self.inp.max_nodes {
            self.aborted = true;
            return;
        }
        let partial = &self.partial;
        let timing = longest_path_partial(self.inp.problem, self.inp.orders, self.inp.at, &|c| {
            partial.get(c).copied().flatten()
        });
        let Timing::Feasible(t) = timing else { return };
        if !cost(&t).better_than(&self.best.0) {
            return;
        }
        // The first undecided pair that the relaxation overlaps; none means a leaf.
        let mut lf = self.best.1.clone();
        let mut branch = None;
        for &c in self.inp.active {
            match (self.partial[c], apart(self.inp, &t.start_s, c)) {
                (Some(o), _) | (None, Some(o)) => lf[c] = o,
                (None, None) => {
                    branch = Some(c);
                    break;
                }
            }
        }
        let Some(c) = branch else {
            self.best = (cost(&t), lf, t);
            return;
        };
        let conflict = self.inp.problem.conflicts[c];
        let lean = t.start_s[conflict.left] <= t.start_s[conflict.right];
        for o in [lean, !lean] {
            self.partial[c] = Some(o);
            self.dfs();
            if self.aborted {
                break;
            }
        }
        self.partial[c] = None;
    }
}

fn exhaustive(inp: &OrientInput, left_first: &mut [bool], times: Times) -> (Times, OrientMethod) {
    let mut bnb = Bnb {
        inp,
        partial: vec![None; inp.problem.conflicts.len()],
        best: (cost(&times), left_first.to_vec(), times),
        nodes: 0,
        aborted: false,
    };
    bnb.dfs();
    left_first.copy_from_slice(&bnb.best.1);
    let method = OrientMethod::Exhaustive {
        nodes: bnb.nodes,
        proven: !bnb.aborted,
    };
    (bnb.best.2, method)
}

fn flips(inp: &OrientInput, left_first: &mut [bool], mut times: Times) -> (Times, OrientMethod) {
    let p = inp.problem;
    let (mut evaluations, mut accepted) = (0, 0);
    for _ in 0..inp.flip_passes {
        let before = accepted;
        for &c in inp.active {
            let conflict = p.conflicts[c];
            let (first, k, second) = if left_first[c] {
                (conflict.left, 0, conflict.right)
            } else {
                (conflict.right, 1, conflict.left)
            };
            let slack = times.start_s[second] - times.start_s[first] - p.drill_s[k][first];
            if slack > EPS_S {
                continue;
            }
            left_first[c] = !left_first[c];
            evaluations += 1;
            match longest_path_active(p, inp.orders, inp.at, inp.active, left_first) {
                Timing::Feasible(t) if cost(&t).better_than(&cost(&times)) => {
                    times = t;
                    accepted += 1;
                }
                _ => left_first[c] = !left_first[c],
            }
        }
        if accepted == before {
            break;
        }
    }
    (
        times,
        OrientMethod::Flips {
            evaluations,
            accepted,
        },
    )
}
