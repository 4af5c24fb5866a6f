//! The depth programme as a QP in hole lengths.
//!
//! Hole i, with collar c_i and unit direction u_i, drilled to length L_i, has its bottom at
//! Z_G = c_i.z + L_i u_i.z. Its deviation from the target plane is
//! dev_i = c_i.z + L_i u_i.z − z_target, and its miss is e_i = dev_i − o_i (o_i: overdrill).
//! The programme is
//!
//! ```text
//! minimise   w_dev Σ_i e_i² + w_smooth Σ_(i,j) (e_i − e_j)²
//! subject to L_min,i ≤ L_i ≤ L_max,i
//! ```
//!
//! Writing e = D(L − g), with D = diag(u_i.z) and g_i the goal length
//! (z_target + o_i − c_i.z)/u_i.z, and M = w_dev I + w_smooth Λ (Λ the neighbour graph's
//! Laplacian), the objective is (L − g)ᵀ DMD (L − g) = ½ LᵀPL + qᵀL + const with
//! P = 2DMD, q = −Pg, const = ½ gᵀPg. P is positive definite for w_dev > 0, so the optimum is
//! unique, and it is L = g whenever g lies inside the bounds.

use super::error::DepthError;
use super::model::DepthInput;
use super::problem::{Cone, Csc, DepthProblem, PROBLEM_SCHEMA};
use super::validate::validate;

/// Validates the input and assembles its QP. Constraint rows: `L_i ≤ L_max,i` for every
/// hole, then `−L_i ≤ −L_min,i`, all in one nonnegative cone.
pub fn assemble(input: &DepthInput) -> Result<DepthProblem, DepthError> {
    validate(input)?;
    let n = input.holes.len();
    let (w_dev, w_smooth) = (input.deviation_weight, input.smoothness_weight);
    let mut pairs: Vec<(usize, usize)> = input
        .neighbours
        .iter()
        .map(|&(i, j)| (i.min(j), i.max(j)))
        .collect();
    pairs.sort_unstable();
    pairs.dedup();

    let a: Vec<f64> = input.holes.iter().map(|h| h.direction_in_face.z).collect();
    // h_i = u_i.z · g_i: how far along Z_G the goal lies beyond the collar.
    let goal_depth: Vec<f64> = input
        .holes
        .iter()
        .map(|h| input.z_target_mm + h.overdrill_mm - h.collar_in_face_mm.z)
        .collect();

    let mut degree = vec![0usize; n];
    // (M h)_i = w_dev h_i + w_smooth Σ_{j∼i} (h_i − h_j)
    let mut m_goal: Vec<f64> = goal_depth.iter().map(|h| w_dev * h).collect();
    let mut p_entries = Vec::with_capacity(n + pairs.len());
    let mut constant = w_dev * goal_depth.iter().map(|h| h * h).sum::<f64>();
    for &(i, j) in &pairs {
        degree[i] += 1;
        degree[j] += 1;
        let step = goal_depth[i] - goal_depth[j];
        m_goal[i] += w_smooth * step;
        m_goal[j] -= w_smooth * step;
        constant += w_smooth * step * step;
        p_entries.push((i, j, -2.0 * w_smooth * a[i] * a[j]));
    }
    for i in 0..n {
        p_entries.push((
            i,
            i,
            2.0 * a[i] * a[i] * (w_dev + w_smooth * degree[i] as f64),
        ));
    }
    let q = (0..n).map(|i| -2.0 * a[i] * m_goal[i]).collect();

    let mut a_entries = Vec::with_capacity(2 * n);
    let mut b = vec![0.0; 2 * n];
    for (i, hole) in input.holes.iter().enumerate() {
        let [min_mm, max_mm] = hole.length_bounds_mm;
        a_entries.push((i, i, 1.0));
        b[i] = max_mm;
        a_entries.push((n + i, i, -1.0));
        b[n + i] = -min_mm;
    }

    Ok(DepthProblem {
        schema: PROBLEM_SCHEMA,
        variables: input.holes.iter().map(|h| h.id.clone()).collect(),
        p_upper: Csc::from_triplets(n, n, p_entries),
        q,
        objective_constant: constant,
        a: Csc::from_triplets(2 * n, n, a_entries),
        b,
        cones: vec![Cone::Nonnegative(2 * n)],
    })
}

#[cfg(test)]
mod tests {
    use nalgebra::{Point3, Vector3};

    use super::*;
    use crate::plan::depth::HoleInput;

    fn two_holes() -> DepthInput {
        let hole = |id: &str, z: f64, u: Vector3<f64>| HoleInput {
            id: id.into(),
            collar_in_face_mm: Point3::new(0.0, 0.0, z),
            direction_in_face: u,
            design_length_mm: 1000.0,
            overdrill_mm: 0.0,
            length_bounds_mm: [100.0, 3000.0],
        };
        DepthInput {
            holes: vec![
                hole("a", 0.0, Vector3::z()),
                hole("b", -100.0, Vector3::new(0.6, 0.0, 0.8)),
            ],
            z_target_mm: 1000.0,
            neighbours: vec![(1, 0)],
            deviation_weight: 1.0,
            smoothness_weight: 3.0,
        }
    }

    #[test]
    fn p_is_the_upper_triangle_of_2dmd() {
        let p = assemble(&two_holes()).unwrap().p_upper;
        // P = 2·diag(1, 0.8)·[[1+3, −3], [−3, 1+3]]·diag(1, 0.8)
        assert_eq!(p.colptr, vec![0, 1, 3]);
        assert_eq!(p.rowval, vec![0, 0, 1]);
        let want = [8.0, -2.0 * 3.0 * 0.8, 2.0 * 0.64 * 4.0];
        for (got, want) in p.nzval.iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{:?}", p.nzval);
        }
    }

    #[test]
    fn the_objective_is_zero_at_the_goal_lengths() {
        let input = two_holes();
        let problem = assemble(&input).unwrap();
        let g: Vec<f64> = input
            .holes
            .iter()
            .map(|h| h.goal_length_mm(1000.0))
            .collect();
        let p = &problem.p_upper;
        let mut half_gpg = 0.0;
        for c in 0..p.cols {
            for k in p.colptr[c]..p.colptr[c + 1] {
                let r = p.rowval[k];
                let twice = if r == c { 0.5 } else { 1.0 };
                half_gpg += twice * p.nzval[k] * g[r] * g[c];
            }
        }
        let q_g: f64 = problem.q.iter().zip(&g).map(|(q, g)| q * g).sum();
        let f = half_gpg + q_g + problem.objective_constant;
        assert!(f.abs() < 1e-6 * problem.objective_constant, "{f}");
    }

    #[test]
    fn bounds_become_two_rows_per_hole() {
        let problem = assemble(&two_holes()).unwrap();
        assert_eq!(problem.b, vec![3000.0, 3000.0, -100.0, -100.0]);
        assert_eq!(problem.cones, vec![Cone::Nonnegative(4)]);
        assert_eq!(problem.variables, vec!["a", "b"]);
        assert!(problem.check().is_ok());
    }
}
