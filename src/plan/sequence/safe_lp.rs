//! The safe timeline's timing LP, solved by Clarabel: the event times of both chains for a
//! fixed orientation of every activity conflict, as an independent check of the event
//! graph's longest paths ([`super::events`]).
//!
//! Variables x = (t_e for every event of both chains, T). Constraints, all as A x ≤ b in the
//! non-negative cone: t_0 ≥ 0 for each chain; t_{j+1} ≥ t_j at a park, t_{j+1} ≥ t_j + d_i
//! at a stay, t_{j+1} − t_j = m_i exactly for a transit (two rows); for each conflict
//! "X before Y", start(Y) ≥ end(X) (only the latest X per Y: the others are implied, since
//! event times never decrease along a chain); T ≥ 0 and T ≥ the end of each boom's last drilling. Objective
//! T + Σ t_e ÷ E. The feasible set is closed under taking the least element (all constraints
//! are difference constraints), and every variable has a positive weight, so the optimum is
//! that least element, which is what the label-correcting longest path computes.

use clarabel::solver::SolverStatus;

use super::events::{Activity, ActivityConflict, BoomChain};
use super::lp::{LpError, LpRows, solve_rows};
use super::model::BOOMS;

/// What Clarabel found, against the times it checks.
#[derive(Debug, Clone, PartialEq)]
pub struct SafeLpCheck {
    /// Clarabel's status, e.g. "Solved".
    pub status: String,
    /// Whether the status is `Solved`.
    pub solved: bool,
    /// The makespan variable T, s.
    pub makespan_s: f64,
    /// Largest |LP − given| over all event times, s.
    pub max_time_diff_s: f64,
    /// Interior-point iterations.
    pub iterations: u32,
}

/// Solves the LP for `chains` with `conflicts` oriented by `left_first` and compares its
/// event times with `times`.
pub fn check_safe_timing(
    chains: &[BoomChain; BOOMS],
    conflicts: &[ActivityConflict],
    left_first: &[bool],
    times: &[Vec<f64>; BOOMS],
) -> Result<SafeLpCheck, LpError> {
    let offset = [0, chains[0].activities()];
    let events = offset[1] + chains[1].activities();
    let t_col = events;
    let mut lp = LpRows::default();
    let mut row = |entries: &[(usize, f64)], rhs: f64| lp.push(entries, rhs);
    row(&[(t_col, -1.0)], 0.0);
    for k in 0..BOOMS {
        let c = &chains[k];
        let e = |j: usize| offset[k] + j;
        row(&[(e(0), -1.0)], 0.0);
        for j in 0..c.activities() - 1 {
            // t_{j+1} ≥ t_j + w  ⇔  t_j − t_{j+1} ≤ −w.
            let edge = [(e(j), 1.0), (e(j + 1), -1.0)];
            match c.activity(j) {
                Activity::Park => row(&edge, 0.0),
                Activity::Stay(i) => row(&edge, -c.drill_s[i]),
                Activity::Transit(i) => {
                    row(&edge, -c.transit_s[i]);
                    row(&[(e(j), -1.0), (e(j + 1), 1.0)], c.transit_s[i]);
                }
            }
        }
        let m = c.holes();
        if m > 0 {
            row(&[(e(2 * m), 1.0), (t_col, -1.0)], -c.drill_s[m - 1]);
        }
    }
    // Per (boom, activity) that must wait, the latest activity of the other boom it waits
    // for: the earlier ones end no later (event times never decrease along a chain), so
    // their rows are implied and left out. Same feasible set, far fewer rows.
    let mut latest: [Vec<Option<usize>>; BOOMS] =
        std::array::from_fn(|k| vec![None; chains[k].activities()]);
    for (x, &lf) in conflicts.iter().zip(left_first) {
        let (first, k1, second, k2) = if lf {
            (x.left, 0, x.right, 1)
        } else {
            (x.right, 1, x.left, 0)
        };
        if first + 1 >= chains[k1].activities() || second == 0 {
            return Err(LpError(format!(
                "conflict {x:?} cannot be oriented {}",
                if lf { "left first" } else { "right first" }
            )));
        }
        let slot = &mut latest[k2][second];
        *slot = Some(slot.map_or(first, |f| f.max(first)));
    }
    for k2 in 0..BOOMS {
        let k1 = 1 - k2;
        for (second, first) in latest[k2].iter().enumerate() {
            if let Some(first) = first {
                row(
                    &[(offset[k1] + first + 1, 1.0), (offset[k2] + second, -1.0)],
                    0.0,
                );
            }
        }
    }
    let mut q = vec![1.0 / events as f64; events + 1];
    q[t_col] = 1.0;
    let sol = solve_rows(lp, events + 1, &q)?;
    let max_time_diff_s = (0..BOOMS)
        .flat_map(|k| (0..chains[k].activities()).map(move |j| (k, j)))
        .map(|(k, j)| (sol.x[offset[k] + j] - times[k][j]).abs())
        .fold(0.0, f64::max);
    Ok(SafeLpCheck {
        status: format!("{:?}", sol.status),
        solved: sol.status == SolverStatus::Solved,
        makespan_s: sol.x[t_col],
        max_time_diff_s,
        iterations: sol.iterations,
    })
}
