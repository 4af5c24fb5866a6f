//! Exact timing of a fixed sequence by a longest-path pass over its precedence DAG.
//!
//! Nodes are the scheduled holes. Edges: each boom's consecutive holes u → v with weight
//! d(u) + move(u, v); each active conflict, oriented first → second, with weight d(first).
//! Every node is released at its park move if it is first on its boom, else at 0. The
//! earliest start of a hole is the longest path to it; the makespan is max(start + drill).
//!
//! **Why this is the timing LP's optimum.** The LP's constraints are difference constraints
//! s_v ≥ s_u + w_uv and s_h ≥ r_h (plus T ≥ s_h + d_h). The feasible start vectors are closed
//! under componentwise minimum, and the earliest-start vector s* (the longest paths) is the
//! least one: every feasible s has s ≥ s* by induction along a topological order. Hence
//! T ≥ max(s_h + d_h) ≥ max(s*_h + d_h) = T*, so (s*, T*) minimises any objective with
//! non-negative weights on T and s, and is the unique optimum when all weights are positive.
//! If the oriented graph has a cycle of positive weight (every cycle here has one, since it
//! contains a drill time or a move plus settling — and a zero-weight cycle still orders two
//! holes before each other), the orientation is infeasible.

use super::model::{BOOMS, Problem};
use super::order::Placement;

/// Start times of a feasible sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct Times {
    /// Earliest start of each hole, s; `NAN` for unscheduled holes.
    pub start_s: Vec<f64>,
    /// When each boom finishes its last hole, s (0 for an idle boom).
    pub finish_s: [f64; BOOMS],
    /// max over booms of `finish_s`.
    pub makespan_s: f64,
}

/// Either the times, or a cycle of holes that the orientation orders before each other.
#[derive(Debug, Clone, PartialEq)]
pub enum Timing {
    /// The orientation is acyclic.
    Feasible(Times),
    /// Hole indices along a cycle, each one required to start after the previous one ends.
    Cycle(Vec<usize>),
}

/// The drill time of hole `h` where `at` puts it.
fn drill_at(p: &Problem, at: &Placement, h: usize) -> f64 {
    at[h].map_or(0.0, |(k, _)| p.drill_s[k][h])
}

/// Longest paths for `orders` (placed by `at`) with the given orientation of every conflict.
pub fn longest_path(
    p: &Problem,
    orders: &[Vec<usize>; BOOMS],
    at: &Placement,
    left_first: &[bool],
) -> Timing {
    longest_path_partial(p, orders, at, &|c| left_first.get(c).copied())
}

/// As [`longest_path`], looking only at the conflicts `active` (increasing): those with the
/// left hole on the left boom and the right hole on the right one
/// ([`super::order::active_conflicts`]), the only ones that take part. The same times,
/// without a pass over every conflict of the problem.
pub fn longest_path_active(
    p: &Problem,
    orders: &[Vec<usize>; BOOMS],
    at: &Placement,
    active: &[usize],
    left_first: &[bool],
) -> Timing {
    longest_path_among(p, orders, at, active.iter().copied(), &|c| {
        left_first.get(c).copied()
    })
}

/// As [`longest_path`], with `orient(c)` giving conflict c's orientation (`Some(true)`: left
/// first) or `None` to drop it: a relaxation, so its makespan bounds every completion.
pub fn longest_path_partial(
    p: &Problem,
    orders: &[Vec<usize>; BOOMS],
    at: &Placement,
    orient: &dyn Fn(usize) -> Option<bool>,
) -> Timing {
    longest_path_among(p, orders, at, 0..p.conflicts.len(), orient)
}

/// [`longest_path_partial`] over the conflicts `among` (increasing indices; those not
/// active are skipped as there).
fn longest_path_among(
    p: &Problem,
    orders: &[Vec<usize>; BOOMS],
    at: &Placement,
    among: impl Iterator<Item = usize>,
    orient: &dyn Fn(usize) -> Option<bool>,
) -> Timing {
    let n = p.n;
    // Conflict edges first → second, in conflict order; their reverse only to report a cycle.
    let mut edges: Vec<(usize, usize)> = Vec::new();
    let mut indeg = vec![0usize; n];
    for c in among {
        let Some(conflict) = p.conflicts.get(c) else {
            continue;
        };
        let active = conflict.left != conflict.right
            && matches!(at[conflict.left], Some((0, _)))
            && matches!(at[conflict.right], Some((1, _)));
        let Some(left_first) = orient(c).filter(|_| active) else {
            continue;
        };
        let (a, b) = if left_first {
            (conflict.left, conflict.right)
        } else {
            (conflict.right, conflict.left)
        };
        edges.push((a, b));
        indeg[b] += 1;
    }
    // Each hole's successors, contiguous and in conflict order.
    let mut first = vec![0usize; n + 1];
    for &(a, _) in &edges {
        first[a + 1] += 1;
    }
    for h in 0..n {
        first[h + 1] += first[h];
    }
    let mut succ = vec![0usize; edges.len()];
    let mut fill = first.clone();
    for &(a, b) in &edges {
        succ[fill[a]] = b;
        fill[a] += 1;
    }
    let mut start = vec![f64::NAN; n];
    let mut earliest = vec![0.0f64; n];
    for (k, order) in orders.iter().enumerate() {
        for (pos, &h) in order.iter().enumerate() {
            if pos == 0 {
                earliest[h] = p.park_s[k][h];
            } else {
                indeg[h] += 1;
            }
        }
    }
    let mut ready: Vec<usize> = (0..n)
        .filter(|&h| at[h].is_some() && indeg[h] == 0)
        .collect();
    let mut done = 0;
    while let Some(u) = ready.pop() {
        done += 1;
        start[u] = earliest[u];
        let end = earliest[u] + drill_at(p, at, u);
        let mut relax = |v: usize, t: f64, ready: &mut Vec<usize>| {
            earliest[v] = earliest[v].max(t);
            indeg[v] -= 1;
            if indeg[v] == 0 {
                ready.push(v);
            }
        };
        if let Some((k, pos)) = at[u] {
            if let Some(&v) = orders[k].get(pos + 1) {
                relax(v, end + p.move_s[k][u * n + v], &mut ready);
            }
        }
        for &v in &succ[first[u]..first[u + 1]] {
            relax(v, end, &mut ready);
        }
    }
    let scheduled = at.iter().filter(|a| a.is_some()).count();
    if done < scheduled {
        let mut pred: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(a, b) in &edges {
            pred[b].push(a);
        }
        return Timing::Cycle(find_cycle(orders, at, &pred, &start));
    }
    let mut finish_s = [0.0; BOOMS];
    for (k, order) in orders.iter().enumerate() {
        if let Some(&last) = order.last() {
            finish_s[k] = start[last] + p.drill_s[k][last];
        }
    }
    Timing::Feasible(Times {
        start_s: start,
        finish_s,
        makespan_s: finish_s[0].max(finish_s[1]),
    })
}

/// Walks predecessors among the unprocessed holes (NaN start) until one repeats.
fn find_cycle(
    orders: &[Vec<usize>; BOOMS],
    at: &Placement,
    pred: &[Vec<usize>],
    start: &[f64],
) -> Vec<usize> {
    let stuck = |h: usize| at[h].is_some() && start[h].is_nan();
    let Some(mut h) = (0..start.len()).find(|&h| stuck(h)) else {
        return Vec::new();
    };
    let mut visited = vec![usize::MAX; start.len()];
    let mut path = Vec::new();
    while visited[h] == usize::MAX {
        visited[h] = path.len();
        path.push(h);
        let chain_pred = at[h].and_then(|(k, pos)| pos.checked_sub(1).map(|q| orders[k][q]));
        let next = chain_pred
            .into_iter()
            .chain(pred[h].iter().copied())
            .find(|&u| stuck(u));
        match next {
            Some(u) => h = u,
            None => return path,
        }
    }
    let mut cycle = path[visited[h]..].to_vec();
    cycle.reverse();
    cycle
}
