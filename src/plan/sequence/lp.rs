//! The timing LP, solved by Clarabel: start times for fixed orders and conflict orientations.
//!
//! Variables x = (s_h for each scheduled hole, T). Constraints, all as A x ≤ b in the
//! non-negative cone: s_h ≥ r_h (the park move for a boom's first hole, else 0);
//! s_v ≥ s_u + d_u + move(u, v) for consecutive holes on a boom; s_second ≥ s_first + d_first
//! for each active conflict in its chosen orientation; T ≥ s_h + d_h. Objective
//! T + Σ s_h ÷ m (an LP is a QP with P = 0). With positive weights on every variable the
//! optimum is unique and equals the longest-path earliest starts (see
//! [`super::longest_path`]), which is what the tests cross-check.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};

use super::model::{BOOMS, Problem};
use super::order::Placement;

/// What Clarabel returned.
#[derive(Debug, Clone, PartialEq)]
pub struct LpTiming {
    /// Clarabel's status, e.g. "Solved".
    pub status: String,
    /// Whether the status is `Solved`.
    pub solved: bool,
    /// Start of each hole, s (`NAN` for unscheduled holes).
    pub start_s: Vec<f64>,
    /// The makespan variable T, s.
    pub makespan_s: f64,
    /// Interior-point iterations.
    pub iterations: u32,
}

/// Clarabel rejected the assembled problem (a bug, not bad user input).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("schedule LP setup failed: {0}")]
pub struct LpError(pub String);

/// Solves the timing LP for `orders` placed by `at` with the given conflict orientation.
pub fn solve_timing_lp(
    p: &Problem,
    orders: &[Vec<usize>; BOOMS],
    at: &Placement,
    left_first: &[bool],
) -> Result<LpTiming, LpError> {
    // Column of each scheduled hole; T is the last column.
    let mut col = vec![usize::MAX; p.n];
    let mut holes = Vec::new();
    for order in orders {
        for &h in order {
            col[h] = holes.len();
            holes.push(h);
        }
    }
    let m = holes.len();
    if m == 0 {
        return Ok(LpTiming {
            status: "Solved".to_string(),
            solved: true,
            start_s: vec![f64::NAN; p.n],
            makespan_s: 0.0,
            iterations: 0,
        });
    }
    let t_col = m;
    let mut lp = LpRows::default();
    let mut row = |entries: &[(usize, f64)], rhs: f64| lp.push(entries, rhs);
    for (k, order) in orders.iter().enumerate() {
        for (pos, &h) in order.iter().enumerate() {
            let release = if pos == 0 { p.park_s[k][h] } else { 0.0 };
            row(&[(col[h], -1.0)], -release);
            row(&[(col[h], 1.0), (t_col, -1.0)], -p.drill_s[k][h]);
            if let Some(&v) = order.get(pos + 1) {
                let w = p.drill_s[k][h] + p.move_s[k][h * p.n + v];
                row(&[(col[h], 1.0), (col[v], -1.0)], -w);
            }
        }
    }
    // Per hole that must wait, only the latest hole of the other boom it waits for: the
    // earlier ones end no later (ends never decrease along a boom's order), so their rows are
    // implied. Same feasible set, far fewer rows.
    let mut latest: Vec<Option<(usize, usize)>> = vec![None; p.n];
    for (c, conflict) in p.conflicts.iter().enumerate() {
        let (Some((0, _)), Some((1, _))) = (at[conflict.left], at[conflict.right]) else {
            continue;
        };
        if conflict.left == conflict.right {
            continue;
        }
        let (first, second) = if left_first.get(c).copied().unwrap_or(true) {
            (conflict.left, conflict.right)
        } else {
            (conflict.right, conflict.left)
        };
        let pos = at[first].map_or(0, |(_, i)| i);
        if latest[second].is_none_or(|(_, q)| pos > q) {
            latest[second] = Some((first, pos));
        }
    }
    for (second, first) in latest.iter().enumerate() {
        if let (Some((first, _)), Some((k_second, _))) = (first, at[second]) {
            let d = p.drill_s[1 - k_second][*first];
            row(&[(col[*first], 1.0), (col[second], -1.0)], -d);
        }
    }
    let mut q = vec![1.0 / m.max(1) as f64; m + 1];
    q[t_col] = 1.0;
    let sol = solve_rows(lp, m + 1, &q)?;
    let mut start_s = vec![f64::NAN; p.n];
    for (i, &h) in holes.iter().enumerate() {
        start_s[h] = sol.x[i];
    }
    Ok(LpTiming {
        status: format!("{:?}", sol.status),
        solved: sol.status == SolverStatus::Solved,
        start_s,
        makespan_s: sol.x[t_col],
        iterations: sol.iterations,
    })
}

/// Rows of A x ≤ b as triplets, for the timing LPs (all in the non-negative cone).
#[derive(Debug, Default)]
pub(crate) struct LpRows {
    rows: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
    b: Vec<f64>,
}

impl LpRows {
    /// Adds the row Σ v·x_c ≤ rhs.
    pub(crate) fn push(&mut self, entries: &[(usize, f64)], rhs: f64) {
        let r = self.b.len();
        for &(c, v) in entries {
            self.rows.push(r);
            self.cols.push(c);
            self.vals.push(v);
        }
        self.b.push(rhs);
    }
}

/// What Clarabel returned for an LP.
pub(crate) struct LpSolution {
    pub(crate) status: SolverStatus,
    pub(crate) x: Vec<f64>,
    pub(crate) iterations: u32,
}

/// Minimises q·x subject to `rows` over `n_cols` variables, with tight tolerances (the
/// answers are compared with exact longest paths).
pub(crate) fn solve_rows(rows: LpRows, n_cols: usize, q: &[f64]) -> Result<LpSolution, LpError> {
    let n_rows = rows.b.len();
    let a = CscMatrix::new_from_triplets(n_rows, n_cols, rows.rows, rows.cols, rows.vals);
    let pm = CscMatrix::<f64>::zeros((n_cols, n_cols));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(1e-12)
        .tol_gap_rel(1e-13)
        .tol_feas(1e-13)
        .tol_ktratio(1e-9)
        .build()
        .map_err(|e| LpError(e.to_string()))?;
    let cones = [NonnegativeConeT(n_rows)];
    let mut solver = DefaultSolver::new(&pm, q, &a, &rows.b, &cones, settings)
        .map_err(|e| LpError(e.to_string()))?;
    solver.solve();
    let sol = &solver.solution;
    Ok(LpSolution {
        status: sol.status,
        x: sol.x.clone(),
        iterations: sol.iterations,
    })
}
