//! Lower bounds on the makespan over every assignment, order and orientation, so that a
//! schedule can report how far from optimal it can at most be.
//!
//! Put hole h on boom k. It costs that boom d_k(h) plus its arrival move: from its
//! predecessor, at least a_k(h) = min over the other holes k reaches, or from park,
//! p_k(h) for the one hole a boom drills first. Write w_k(h) = d_k(h) + a_k(h) and
//! v_k(h) = d_k(h) + min(a_k(h), p_k(h)). A boom's finish is at least the sum of its holes'
//! w with one of them replaced by v. Hence the makespan is at least
//! - the largest min_k v_k(h) over holes (`single_hole_s`);
//! - for each boom, that sum over the holes only it can reach (`exclusive_s`);
//! - half of Σ_h min_k w_k(h), with the two largest savings min_k v_k − min_k w_k taken
//!   (two booms, one first hole each), shared equally at best (`half_work_s`).
//!
//! These ignore conflicts. `conflict_s` does not: it is the larger of the clique bound
//! ([`super::clique`]: holes that can never drill at the same time are drilled one after
//! another) and, when the instance is small enough, the overlap LP ([`super::overlap_lp`]:
//! how much of the two booms' drilling can overlap at best). Both use only "conflicting
//! pairs never drill at the same time", so they hold under stricter conflict semantics too.
//!
//! These hold for every sequence; the cost of conflicts is also reported by comparing the
//! schedule with the same orders with conflicts dropped.

use serde::{Deserialize, Serialize};

use super::clique::clique_bound;
use super::model::{BOOMS, Problem};
use super::overlap_lp::{OverlapLp, overlap_lp};

/// Largest overlap LP (t-variables) that [`lower_bound`] solves; above it only the clique
/// bound is used. The default pattern needs 112 (about 0.6 ms); Clarabel takes 5-10 ms at
/// 500-900, more than the rest of a 50-hole search, and on the synthetic patterns of that
/// size the LP adds less than 0.01 % to half the work.
pub const MAX_LP_CELLS: usize = 500;

/// Which conflict-aware bound gave `conflict_s`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConflictBound {
    /// No hole is reachable (or the bound predates this field).
    #[default]
    None,
    /// The greedy clique (the LP was too large, failed, or was no better).
    Clique,
    /// The overlap LP.
    Lp,
}

/// The makespan bounds, s; `best_s` is their maximum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LowerBound {
    /// The best (largest) of the bounds below.
    pub best_s: f64,
    /// max over holes of min over booms of w_k(h).
    pub single_hole_s: f64,
    /// max over booms of the work on holes only that boom reaches.
    pub exclusive_s: f64,
    /// Σ_h min_k w_k(h) ÷ 2.
    pub half_work_s: f64,
    /// The conflict-aware bound: max of the clique bound and the overlap LP.
    #[serde(default)]
    pub conflict_s: f64,
    /// Which of the two gave `conflict_s`.
    #[serde(default)]
    pub conflict_method: ConflictBound,
    /// Holes in the clique.
    #[serde(default)]
    pub clique_holes: usize,
    /// t-variables of the overlap LP (built or not; 0 without reachable holes).
    #[serde(default)]
    pub lp_cells: usize,
}

/// (w_k(h), v_k(h)) for every boom and hole (infinite where k cannot reach h).
pub fn min_work_s(p: &Problem) -> [Vec<(f64, f64)>; BOOMS] {
    std::array::from_fn(|k| {
        (0..p.n)
            .map(|h| {
                if !p.reaches(k, h) {
                    return (f64::INFINITY, f64::INFINITY);
                }
                let arrive = (0..p.n)
                    .filter(|&i| i != h && p.reaches(k, i))
                    .map(|i| p.move_s[k][i * p.n + h])
                    .fold(f64::INFINITY, f64::min);
                let d = p.drill_s[k][h];
                let first = d + arrive.min(p.park_s[k][h]);
                // A boom's only hole arrives from park.
                (
                    if arrive.is_finite() {
                        d + arrive
                    } else {
                        first
                    },
                    first,
                )
            })
            .collect()
    })
}

/// The bounds for `p`, over the holes some boom can reach.
pub fn lower_bound(p: &Problem) -> LowerBound {
    let wv = min_work_s(p);
    let mut single = 0.0f64;
    let mut total = 0.0;
    let mut savings = Vec::new();
    let mut exclusive = [0.0f64; BOOMS];
    let mut exclusive_saving = [0.0f64; BOOMS];
    for (l, r) in wv[0].iter().zip(&wv[1]) {
        let per_boom = [*l, *r];
        let w = l.0.min(r.0);
        let v = l.1.min(r.1);
        if !w.is_finite() {
            continue;
        }
        single = single.max(v);
        total += w;
        savings.push(v - w);
        for k in 0..BOOMS {
            let (own, other) = (per_boom[k], per_boom[1 - k]);
            if !other.0.is_finite() {
                exclusive[k] += own.0;
                exclusive_saving[k] = exclusive_saving[k].min(own.1 - own.0);
            }
        }
    }
    savings.sort_by(f64::total_cmp);
    let saved: f64 = savings.iter().take(BOOMS).sum();
    let exclusive_s = (0..BOOMS)
        .map(|k| exclusive[k] + exclusive_saving[k])
        .fold(0.0, f64::max);
    let half_work_s = (total + saved) / 2.0;
    let clique = clique_bound(p);
    let (mut conflict_s, mut conflict_method) = if clique.holes.is_empty() {
        (0.0, ConflictBound::None)
    } else {
        (clique.value_s, ConflictBound::Clique)
    };
    let lp_cells = match overlap_lp(p, &wv, MAX_LP_CELLS) {
        OverlapLp::Solved { value_s, cells } => {
            if value_s > conflict_s {
                (conflict_s, conflict_method) = (value_s, ConflictBound::Lp);
            }
            cells
        }
        OverlapLp::TooLarge { cells } => cells,
        OverlapLp::Failed { .. } => 0,
    };
    LowerBound {
        best_s: single.max(exclusive_s).max(half_work_s).max(conflict_s),
        single_hole_s: single,
        exclusive_s,
        half_work_s,
        conflict_s,
        conflict_method,
        clique_holes: clique.holes.len(),
        lp_cells,
    }
}
