//! Active-set polish: the interior-point answer made exact.
//!
//! Clarabel stops within about 1e-5 mm of the optimum at its default tolerances, and
//! tighter tolerances stall on larger faces. The optimum of a box-constrained QP is,
//! though, fixed by its active set: the bounds a hole sits on. Following OSQP's polish, we
//! take that set from the interior-point solution (a bound is active when its multiplier
//! exceeds its slack), fix those lengths on their bounds, and solve P_FF L_F = −q_F − P_FA L_A
//! for the free ones by conjugate gradients on the sparse P. P = 2DMD is positive definite
//! and well conditioned (M is diagonally dominant), so this converges in a few dozen
//! iterations. The result is kept only if it satisfies the KKT conditions: free lengths
//! inside their bounds, and every fixed length pushing against its bound. Otherwise the
//! interior-point lengths stand.
//!
//! Polish needs the constraints [`mod@super::assemble`] writes: rows L_i ≤ max_i, then
//! −L_i ≤ −min_i, in one nonnegative cone. A hand-edited problem of another shape is
//! simply not polished.

use super::problem::{Cone, DepthProblem};

/// Relative residual at which conjugate gradients stop.
const CG_TOLERANCE: f64 = 1e-14;
/// Slack allowed in the KKT checks, relative to the problem's scale.
const KKT_TOLERANCE: f64 = 1e-9;

/// The box [min_i, max_i] of every variable, when the constraints have assemble's shape.
fn box_bounds(problem: &DepthProblem) -> Option<(Vec<f64>, Vec<f64>)> {
    let n = problem.len();
    let a = &problem.a;
    let shaped = problem.cones == [Cone::Nonnegative(2 * n)]
        && a.rows == 2 * n
        && (0..n).all(|c| {
            a.colptr[c + 1] == a.colptr[c] + 2
                && a.rowval[a.colptr[c]..a.colptr[c + 1]] == [c, n + c]
                && a.nzval[a.colptr[c]..a.colptr[c + 1]] == [1.0, -1.0]
        });
    let upper = problem.b.get(..n)?.to_vec();
    let lower = problem.b.get(n..)?.iter().map(|b| -b).collect();
    shaped.then_some((lower, upper))
}

/// y = P x, from P's upper triangle.
fn p_times(problem: &DepthProblem, x: &[f64]) -> Vec<f64> {
    let p = &problem.p_upper;
    let mut y = vec![0.0; x.len()];
    for c in 0..p.cols {
        for k in p.colptr[c]..p.colptr[c + 1] {
            let (r, v) = (p.rowval[k], p.nzval[k]);
            y[r] += v * x[c];
            if r != c {
                y[c] += v * x[r];
            }
        }
    }
    y
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// ½ xᵀPx + qᵀx + constant, mm².
pub(super) fn objective(problem: &DepthProblem, x: &[f64]) -> f64 {
    0.5 * dot(x, &p_times(problem, x)) + dot(&problem.q, x) + problem.objective_constant
}

/// The exact optimum of the active set read off (x, z, s), if it passes the KKT checks.
pub(super) fn polish(problem: &DepthProblem, x: &[f64], z: &[f64], s: &[f64]) -> Option<Vec<f64>> {
    let n = problem.len();
    let (lower, upper) = box_bounds(problem)?;
    if x.len() != n || z.len() != 2 * n || s.len() != 2 * n {
        return None;
    }
    let mut lengths = x.to_vec();
    let mut free = vec![true; n];
    for i in 0..n {
        if z[i] > s[i] {
            lengths[i] = upper[i];
            free[i] = false;
        } else if z[n + i] > s[n + i] {
            lengths[i] = lower[i];
            free[i] = false;
        }
    }
    let mask = |v: &mut Vec<f64>| {
        v.iter_mut()
            .zip(&free)
            .for_each(|(x, &f)| *x *= f64::from(u8::from(f)))
    };
    // Residual of the free equations: r_F = −q_F − (P L)_F.
    let mut r: Vec<f64> = p_times(problem, &lengths)
        .iter()
        .zip(&problem.q)
        .map(|(pl, q)| -q - pl)
        .collect();
    mask(&mut r);
    let scale = problem.q.iter().fold(1.0_f64, |m, q| m.max(q.abs()));
    let mut d = r.clone();
    let mut rr = dot(&r, &r);
    for _ in 0..(n + 50) {
        if rr.sqrt() <= CG_TOLERANCE * scale {
            break;
        }
        let mut pd = p_times(problem, &d);
        mask(&mut pd);
        let curvature = dot(&d, &pd);
        if curvature <= 0.0 {
            return None;
        }
        let alpha = rr / curvature;
        lengths
            .iter_mut()
            .zip(&d)
            .for_each(|(l, d)| *l += alpha * d);
        r.iter_mut().zip(&pd).for_each(|(r, pd)| *r -= alpha * pd);
        let rr_next = dot(&r, &r);
        let beta = rr_next / rr;
        d.iter_mut().zip(&r).for_each(|(d, r)| *d = r + beta * *d);
        rr = rr_next;
    }
    kkt_holds(problem, &lengths, &free, &lower, &upper, scale).then_some(lengths)
}

fn kkt_holds(
    problem: &DepthProblem,
    lengths: &[f64],
    free: &[bool],
    lower: &[f64],
    upper: &[f64],
    scale: f64,
) -> bool {
    let gradient: Vec<f64> = p_times(problem, lengths)
        .iter()
        .zip(&problem.q)
        .map(|(pl, q)| pl + q)
        .collect();
    let tol = KKT_TOLERANCE * scale;
    (0..lengths.len()).all(|i| {
        let (l, g) = (lengths[i], gradient[i]);
        let bound_tol = KKT_TOLERANCE * upper[i].abs().max(lower[i].abs()).max(1.0);
        if free[i] {
            // Inside the box with zero gradient.
            l >= lower[i] - bound_tol && l <= upper[i] + bound_tol && g.abs() <= tol
        } else if l == upper[i] {
            // On the max: lengthening would lower the objective, g ≤ 0.
            g <= tol
        } else {
            // On the min: shortening would lower the objective, g ≥ 0.
            g >= -tol
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::depth::{Csc, PROBLEM_SCHEMA};

    /// min (x0 − 3)² + (x1 − 3)², 0 ≤ x ≤ (2, 10): the optimum is (2, 3), x0 on its max.
    fn boxed() -> DepthProblem {
        DepthProblem {
            schema: PROBLEM_SCHEMA,
            variables: vec!["a".into(), "b".into()],
            p_upper: Csc::from_triplets(2, 2, vec![(0, 0, 2.0), (1, 1, 2.0)]),
            q: vec![-6.0, -6.0],
            objective_constant: 18.0,
            a: Csc::from_triplets(
                4,
                2,
                vec![(0, 0, 1.0), (2, 0, -1.0), (1, 1, 1.0), (3, 1, -1.0)],
            ),
            b: vec![2.0, 10.0, 0.0, 0.0],
            cones: vec![Cone::Nonnegative(4)],
        }
    }

    #[test]
    fn a_near_solution_is_made_exact() {
        // An interior point near the optimum: x0's max bound has a large multiplier.
        let x = [1.99999, 3.00001];
        let z = [2.0, 1e-9, 1e-9, 1e-9];
        let s = [1e-5, 7.0, 2.0, 3.0];
        let polished = polish(&boxed(), &x, &z, &s).unwrap();
        assert_eq!(polished, vec![2.0, 3.0]);
        assert_eq!(objective(&boxed(), &polished), 1.0);
    }

    #[test]
    fn a_wrong_active_set_is_not_accepted() {
        // Claiming x1's max is active fails the KKT check: x1 = 10 wants to be shorter.
        let z = [2.0, 2.0, 1e-9, 1e-9];
        let s = [1e-5, 1e-5, 2.0, 3.0];
        assert_eq!(polish(&boxed(), &[2.0, 3.0], &z, &s), None);
    }

    #[test]
    fn other_constraint_shapes_are_left_alone() {
        let mut p = boxed();
        p.cones = vec![Cone::Zero(1), Cone::Nonnegative(3)];
        assert_eq!(polish(&p, &[2.0, 3.0], &[0.0; 4], &[1.0; 4]), None);
    }
}
