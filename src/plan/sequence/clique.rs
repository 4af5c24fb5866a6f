//! A cheap conflict-aware bound: a set of holes whose drilling can never overlap in time
//! must be drilled one after another, so the makespan is at least the sum of their drill
//! times plus the earliest any drilling can start (the shortest park move of any hole).
//!
//! Call holes i ≠ j *exclusive* if in every schedule their drilling intervals are disjoint.
//! That holds when for each way of putting them on different booms that the reach allows
//! (i left and j right, or j left and i right) the pair is a conflict: on different booms a
//! conflict keeps the intervals apart, and on the same boom the boom does one hole at a
//! time. A set Q of pairwise exclusive holes has pairwise disjoint intervals inside
//! [r, C], where r is the first start of any of them. The first of them need not be its
//! boom's first hole, but every hole starts after its boom's park move to *some* first
//! hole, so r ≥ min over every (boom, hole) pair the reach allows of p_k(h). Hence
//! C ≥ min p_k(h) + Σ_{h∈Q} min_k d_k(h) for every assignment, order and orientation. (The
//! minimum over Q's holes only is not a bound: a boom can reach a Q hole cheaply from a
//! hole outside Q.) Only
//! "conflicting pairs never drill at the same time" is used, so the bound stays valid if the
//! conflict semantics become stricter (a boom occupying its configuration while waiting,
//! transits checked).
//!
//! Finding the heaviest such set is a maximum-weight clique problem; [`clique_bound`] grows
//! one greedily from each hole not yet in a clique, heaviest candidates first. Any clique
//! gives a valid bound; the greedy only decides how good it is.

use super::model::{BOOMS, Problem};

/// The best clique found and its bound.
#[derive(Debug, Clone, PartialEq)]
pub struct CliqueBound {
    /// min park move of any hole + Σ min drill time over the clique, s (0 without
    /// reachable holes).
    pub value_s: f64,
    /// The clique's holes, heaviest first.
    pub holes: Vec<usize>,
}

/// Whether holes i ≠ j can never drill at the same time (see the module doc).
fn exclusive(p: &Problem, conflict: &[bool], i: usize, j: usize) -> bool {
    let n = p.n;
    let apart = |l: usize, r: usize| !(p.reaches(0, l) && p.reaches(1, r)) || conflict[l * n + r];
    apart(i, j) && apart(j, i)
}

/// A greedy maximum-weight clique of pairwise exclusive holes and its bound.
pub fn clique_bound(p: &Problem) -> CliqueBound {
    let n = p.n;
    let reach = |h: usize| (0..BOOMS).any(|k| p.reaches(k, h));
    let weight = |h: usize| p.drill_s[0][h].min(p.drill_s[1][h]);
    let first = (0..n)
        .flat_map(|h| {
            (0..BOOMS)
                .filter(move |&k| p.reaches(k, h))
                .map(move |k| (k, h))
        })
        .map(|(k, h)| p.park_s[k][h])
        .fold(f64::INFINITY, f64::min);
    let mut conflict = vec![false; n * n];
    for c in &p.conflicts {
        conflict[c.left * n + c.right] = c.left != c.right;
    }
    let mut by_weight: Vec<usize> = (0..n).filter(|&h| reach(h)).collect();
    by_weight.sort_by(|&a, &b| weight(b).total_cmp(&weight(a)).then(a.cmp(&b)));
    let mut covered = vec![false; n];
    let mut best = CliqueBound {
        value_s: 0.0,
        holes: Vec::new(),
    };
    for &seed in &by_weight {
        if covered[seed] {
            continue;
        }
        let mut clique = vec![seed];
        for &h in &by_weight {
            if h != seed && clique.iter().all(|&q| exclusive(p, &conflict, h, q)) {
                clique.push(h);
            }
        }
        let value_s = first + clique.iter().map(|&h| weight(h)).sum::<f64>();
        for &h in &clique {
            covered[h] = true;
        }
        if value_s > best.value_s {
            clique.sort_by(|&a, &b| weight(b).total_cmp(&weight(a)).then(a.cmp(&b)));
            best = CliqueBound {
                value_s,
                holes: clique,
            };
        }
    }
    best
}
