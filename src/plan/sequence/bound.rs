//! Lower bounds on the makespan over every assignment, order and orientation, so that a
//! schedule can report how far from optimal it can at most be.
//!
//! Each hole h placed on boom k costs that boom at least w_k(h) = d_k(h) + the cheapest way
//! to arrive there (min over the park move and the moves from every other hole k reaches).
//! A boom's finish is at least the sum of its holes' w. Hence the makespan is at least
//! - the largest single w over holes, min over booms (`single_hole_s`);
//! - each boom's work on the holes only it can reach (`exclusive_s`);
//! - half the total of min_k w_k(h) (`half_work_s`): two booms share it at best.
//!
//! These hold for every sequence; the cost of conflicts is reported separately by comparing
//! the schedule with the same orders with conflicts dropped.

use serde::{Deserialize, Serialize};

use super::model::{BOOMS, Problem};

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
}

/// w_k(h) for every boom and hole (infinite where k cannot reach h).
pub fn min_work_s(p: &Problem) -> [Vec<f64>; BOOMS] {
    std::array::from_fn(|k| {
        (0..p.n)
            .map(|h| {
                if !p.reaches(k, h) {
                    return f64::INFINITY;
                }
                let arrive = (0..p.n)
                    .filter(|&i| i != h && p.reaches(k, i))
                    .map(|i| p.move_s[k][i * p.n + h])
                    .fold(p.park_s[k][h], f64::min);
                p.drill_s[k][h] + arrive
            })
            .collect()
    })
}

/// The bounds for `p`, over the holes some boom can reach.
pub fn lower_bound(p: &Problem) -> LowerBound {
    let w = min_work_s(p);
    let (mut single, mut exclusive, mut total) = (0.0f64, [0.0f64; BOOMS], 0.0);
    for h in 0..p.n {
        let best = w[0][h].min(w[1][h]);
        if !best.is_finite() {
            continue;
        }
        single = single.max(best);
        total += best;
        for k in 0..BOOMS {
            if !w[1 - k][h].is_finite() {
                exclusive[k] += w[k][h];
            }
        }
    }
    let exclusive_s = exclusive[0].max(exclusive[1]);
    let half_work_s = total / 2.0;
    LowerBound {
        best_s: single.max(exclusive_s).max(half_work_s),
        single_hole_s: single,
        exclusive_s,
        half_work_s,
    }
}
