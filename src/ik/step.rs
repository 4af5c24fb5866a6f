//! One box-constrained step of the IK iteration, in range-normalised variables.
//!
//! The step solves `min ‖J Δ + r‖² + μ‖Δ‖²` (Levenberg-Marquardt, dual form
//! `Δ = Jᵀ (J Jᵀ + μ I)⁻¹ (−r)`), plus, when a pull is given, its projection onto the null
//! space of J, which moves toward the preferred configuration without disturbing the task
//! to first order. Joints whose step would leave their bounds are pinned at the bound and the
//! step is re-solved over the others: the limits are part of the step, not a clamp after it.

use nalgebra::{SMatrix, SVector};

use super::task::ROWS;
use crate::rig::{JOINTS, JointVector};

/// Jacobian type: task rows × joints.
pub type Jacobian = SMatrix<f64, ROWS, JOINTS>;

/// Where the step may go: the current point and its bounds, all in internal units, and the
/// scaling (span) that normalises them.
pub struct Box<'a> {
    /// The current joint vector.
    pub q: &'a JointVector,
    /// Lower bounds.
    pub lo: &'a JointVector,
    /// Upper bounds.
    pub hi: &'a JointVector,
    /// Scale of each joint (its bound span).
    pub span: &'a JointVector,
}

/// The step Δ in internal units (already multiplied by the spans).
pub fn constrained_step(
    jac_scaled: &Jacobian,
    r: &SVector<f64, ROWS>,
    mu: f64,
    pull: Option<&JointVector>,
    b: &Box,
) -> JointVector {
    let mut free = [true; JOINTS];
    let mut pinned = [0.0; JOINTS];
    let mut step = [0.0; JOINTS];
    for _ in 0..=JOINTS {
        step = masked_step(jac_scaled, r, mu, pull, &free, &pinned);
        let mut pinned_any = false;
        for i in 0..JOINTS {
            if !free[i] {
                continue;
            }
            let new = b.q[i] + step[i] * b.span[i];
            if new < b.lo[i] || new > b.hi[i] {
                free[i] = false;
                let bound = if new < b.lo[i] { b.lo[i] } else { b.hi[i] };
                pinned[i] = (bound - b.q[i]) / b.span[i];
                pinned_any = true;
            }
        }
        if !pinned_any {
            break;
        }
    }
    std::array::from_fn(|i| {
        let v = b.q[i] + step[i] * b.span[i];
        v.clamp(b.lo[i], b.hi[i]) - b.q[i]
    })
}

fn masked_step(
    jac: &Jacobian,
    r: &SVector<f64, ROWS>,
    mu: f64,
    pull: Option<&JointVector>,
    free: &[bool; JOINTS],
    pinned: &[f64; JOINTS],
) -> [f64; JOINTS] {
    let mut jf = *jac;
    let mut fixed = SVector::<f64, JOINTS>::zeros();
    for i in 0..JOINTS {
        if !free[i] {
            jf.column_mut(i).fill(0.0);
            fixed[i] = pinned[i];
        }
    }
    // The pinned joints' moves change the residual that the free joints must cancel.
    let rhs = -(r + jac * fixed);
    let jjt = jf * jf.transpose();
    let scale = 1.0 + jjt.trace();
    let mut chol = None;
    // μ is the caller's damping; if the system is singular even so, damp harder until it
    // factors.
    for extra in [0.0, 1e-12, 1e-8, 1e-4] {
        let mut a = jjt;
        let damping = mu + (1e-15 + extra) * scale;
        for k in 0..ROWS {
            a[(k, k)] += damping;
        }
        chol = a.cholesky();
        if chol.is_some() {
            break;
        }
    }
    let Some(chol) = chol else {
        return [0.0; JOINTS];
    };
    let mut out = jf.transpose() * chol.solve(&rhs);
    if let Some(pull) = pull {
        let mut t = SVector::<f64, JOINTS>::zeros();
        for i in 0..JOINTS {
            if free[i] {
                t[i] = pull[i];
            }
        }
        out += t - jf.transpose() * chol.solve(&(jf * t));
    }
    std::array::from_fn(|i| if free[i] { out[i] } else { fixed[i] })
}
