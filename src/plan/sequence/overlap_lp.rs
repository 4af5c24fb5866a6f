//! The conflict-aware LP bound, solved by Clarabel: how much of the two booms' drilling can
//! overlap in time at best, given which pairs may not.
//!
//! **The relaxation.** Take any schedule of makespan C. At each instant of [0, C] the left
//! boom drills one hole or none, and so does the right. Let t_ab be the measure of the
//! instants where the left drills a and the right drills b (a or b = ∅ for "not
//! drilling"). Then
//! 1. C = Σ t_ab over all cells;
//! 2. t_ij = 0 if (i, j) is a conflict (their intervals overlap at most in a point) or
//!    i = j (a hole is drilled by one boom);
//! 3. with y_kh = 1 if boom k drills h, else 0, and y_0h + y_1h = 1 for every hole a boom
//!    reaches (y_kh = 0 where k cannot): Σ_b t_ib = d_0(i) y_0i and Σ_a t_aj = d_1(j) y_1j;
//! 4. boom k's not-drilling time is at least its moves, which (see [`super::bound`]) are at
//!    least Σ_h a_k(h) y_kh − s_k, where a_k(h) = w_k(h) − d_k(h) is the cheapest arrival
//!    and s_k = max_h (w_k(h) − v_k(h)) the most a first move from park can save: for the
//!    left, Σ_b t_∅b ≥ Σ_h a_0(h) y_0h − s_0, and likewise for the right;
//! 5. t_∅∅ ≥ min over (boom, hole) of p_k(h): before the first hole starts nobody drills,
//!    and each boom's first hole starts after its park move.
//!
//! Relaxing y to [0, 1] gives an LP whose minimum of Σ t is at most C for every assignment,
//! order and orientation. It uses only "conflicting pairs never drill at the same time", the
//! move before each hole and the park release, so it stays valid if waiting at a hole or
//! transits are also made to conflict. It implies each boom's "drill + moves ≤ C" (rows 1,
//! 3, 4); a clique of [`super::clique`] has all its cross-boom cells forbidden, but row 5
//! uses the park move of any hole, so [`super::bound`] takes the larger of the two.
//!
//! **Size.** A hole with no conflict in a role (left holes with no right partner the right
//! boom reaches, and vice versa) is compatible with everything, so all such holes of a side
//! share one aggregated row; summing rows 3 over them is still implied by any schedule, so
//! the aggregate is still a relaxation. Cells are then (conflicted left holes + 2) ×
//! (conflicted right holes + 2) at most; above `max_cells` the LP is skipped.
//!
//! The value returned is min(primal, dual objective) minus a 1e-7 relative margin (ten times
//! Clarabel's default relative gap tolerance), so that the solver's tolerances cannot lift it
//! above the LP's true minimum.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};

use super::model::{BOOMS, Problem};

/// How the LP ended.
#[derive(Debug, Clone, PartialEq)]
pub enum OverlapLp {
    /// Solved; the bound, s, and the number of cells.
    Solved {
        /// The LP's minimum, rounded down, s.
        value_s: f64,
        /// t-variables used.
        cells: usize,
    },
    /// More cells than allowed; not built.
    TooLarge {
        /// t-variables it would need.
        cells: usize,
    },
    /// Clarabel did not report `Solved` (or rejected the setup): no bound from it.
    Failed {
        /// Clarabel's status or error.
        status: String,
    },
}

/// The LP's groups per side: one per hole with a conflict in that role, then one for all
/// the side's free holes (if any).
struct Groups {
    /// For each side, the holes of each group.
    holes: [Vec<Vec<usize>>; BOOMS],
}

/// Splits each boom's reachable holes into conflicted singletons and one free aggregate.
fn groups(p: &Problem) -> Groups {
    let mut holes: [Vec<Vec<usize>>; BOOMS] = [Vec::new(), Vec::new()];
    for (k, side) in holes.iter_mut().enumerate() {
        let mut free = Vec::new();
        for h in (0..p.n).filter(|&h| p.reaches(k, h)) {
            let partners = if k == 0 {
                &p.as_left[h]
            } else {
                &p.as_right[h]
            };
            if partners.iter().any(|&(j, _)| p.reaches(1 - k, j)) {
                side.push(vec![h]);
            } else {
                free.push(h);
            }
        }
        if !free.is_empty() {
            side.push(free);
        }
    }
    Groups { holes }
}

/// Constraint rows as triplets, with their right-hand sides.
#[derive(Default)]
struct Rows {
    ri: Vec<usize>,
    ci: Vec<usize>,
    vals: Vec<f64>,
    b: Vec<f64>,
}

impl Rows {
    fn push(&mut self, entries: impl Iterator<Item = (usize, f64)>, rhs: f64) {
        let r = self.b.len();
        for (c, v) in entries {
            self.ri.push(r);
            self.ci.push(c);
            self.vals.push(v);
        }
        self.b.push(rhs);
    }
}

/// The LP bound of the module doc for `p`, with w and v from [`super::bound::min_work_s`].
pub fn overlap_lp(p: &Problem, wv: &[Vec<(f64, f64)>; BOOMS], max_cells: usize) -> OverlapLp {
    let n = p.n;
    let g = groups(p);
    let [gl, gr] = &g.holes;
    let mut conflict = vec![false; n * n];
    for c in &p.conflicts {
        conflict[c.left * n + c.right] = c.left != c.right;
    }
    // Group index = side group, or len() for "not drilling".
    let cell_ok = |a: usize, b: usize| match (gl.get(a), gr.get(b)) {
        (Some(l), Some(r)) if l.len() == 1 && r.len() == 1 => {
            l[0] != r[0] && !conflict[l[0] * n + r[0]]
        }
        _ => true,
    };
    let all = || {
        (0..=gl.len())
            .flat_map(|a| (0..=gr.len()).map(move |b| (a, b)))
            .filter(|&(a, b)| cell_ok(a, b))
    };
    let count = all().count();
    if count > max_cells {
        return OverlapLp::TooLarge { cells: count };
    }
    let cells: Vec<(usize, usize)> = all().collect();
    // Columns: cells, then y_kh for every reachable (boom, hole).
    let mut y_col = [vec![usize::MAX; n], vec![usize::MAX; n]];
    let mut cols = cells.len();
    for k in 0..BOOMS {
        for h in (0..n).filter(|&h| p.reaches(k, h)) {
            y_col[k][h] = cols;
            cols += 1;
        }
    }
    if cols == cells.len() {
        return OverlapLp::Solved {
            value_s: 0.0,
            cells: 0,
        };
    }
    let mut m = Rows::default();
    // Equalities: coverage per group (rows 3), assignment per hole.
    for (k, side) in g.holes.iter().enumerate() {
        for (grp, members) in side.iter().enumerate() {
            let t = (0..cells.len()).filter(|&c| [cells[c].0, cells[c].1][k] == grp);
            let y = members.iter().map(|&h| (y_col[k][h], -p.drill_s[k][h]));
            m.push(t.map(|c| (c, 1.0)).chain(y), 0.0);
        }
    }
    for h in 0..n {
        let ys = (0..BOOMS)
            .filter(|&k| p.reaches(k, h))
            .map(|k| (y_col[k][h], 1.0));
        if (0..BOOMS).any(|k| p.reaches(k, h)) {
            m.push(ys, 1.0);
        }
    }
    let n_eq = m.b.len();
    // Inequalities A x ≤ b: moves (rows 4), the start (row 5), x ≥ 0.
    let idle = [gl.len(), gr.len()];
    for k in 0..BOOMS {
        let saving = (0..n)
            .filter(|&h| p.reaches(k, h))
            .map(|h| wv[k][h].0 - wv[k][h].1)
            .fold(0.0, f64::max);
        let t = (0..cells.len()).filter(|&c| [cells[c].0, cells[c].1][k] == idle[k]);
        let y = (0..n)
            .filter(|&h| p.reaches(k, h))
            .map(|h| (y_col[k][h], wv[k][h].0 - p.drill_s[k][h]));
        m.push(t.map(|c| (c, -1.0)).chain(y), saving);
    }
    let first = (0..BOOMS)
        .flat_map(|k| {
            (0..n)
                .filter(move |&h| p.reaches(k, h))
                .map(move |h| (k, h))
        })
        .map(|(k, h)| p.park_s[k][h])
        .fold(f64::INFINITY, f64::min);
    if let Some(c) = cells.iter().position(|&c| c == (idle[0], idle[1])) {
        m.push(std::iter::once((c, -1.0)), -first);
    }
    for c in 0..cols {
        m.push(std::iter::once((c, -1.0)), 0.0);
    }
    let Rows { ri, ci, vals, b } = m;
    let n_rows = b.len();
    let a = CscMatrix::new_from_triplets(n_rows, cols, ri, ci, vals);
    let pm = CscMatrix::<f64>::zeros((cols, cols));
    let mut q = vec![0.0; cols];
    q[..cells.len()].iter_mut().for_each(|x| *x = 1.0);
    let cones = [ZeroConeT(n_eq), NonnegativeConeT(n_rows - n_eq)];
    let solved = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .map_err(|e| e.to_string())
        .and_then(|settings| {
            DefaultSolver::new(&pm, &q, &a, &b, &cones, settings).map_err(|e| e.to_string())
        });
    let mut solver = match solved {
        Ok(s) => s,
        Err(status) => return OverlapLp::Failed { status },
    };
    solver.solve();
    let sol = &solver.solution;
    if sol.status != SolverStatus::Solved {
        return OverlapLp::Failed {
            status: format!("{:?}", sol.status),
        };
    }
    let value = sol.obj_val.min(sol.obj_val_dual);
    OverlapLp::Solved {
        value_s: (value - 1e-7 * value.abs().max(1.0)).max(0.0),
        cells: cells.len(),
    }
}
