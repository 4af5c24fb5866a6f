//! One box-constrained step of the IK iteration, in range-normalised variables.
//!
//! The step solves `min ‖J Δ + r‖² + μ‖Δ‖²` (Levenberg-Marquardt, dual form
//! `Δ = Jᵀ (J Jᵀ + μ I)⁻¹ (−r)`), plus, when a pull is given, its projection onto the null
//! space of J, which moves toward the preferred configuration without disturbing the task
//! to first order. The limits are part of the step, not a clamp after it: a joint whose move
//! would leave its bounds is pinned at the bound and the step is re-solved over the others,
//! and a pinned joint whose multiplier says the model improves inward is released again
//! (an active-set method, see [`constrained_step`]).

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
///
/// A primal active-set method on the box (Nocedal & Wright, Algorithm 16.3): from Δ = 0,
/// which is feasible, solve over the free joints with the pinned ones held; if that move
/// leaves the box, go as far as the first bound it meets and pin that joint there; once a
/// move stays inside, release the pinned joint whose multiplier has the wrong sign (the
/// model decreases if it moves inward) and go on, else stop. Without the release, a joint
/// pinned because the unconstrained step pointed outward stays pinned even when the
/// reduced problem wants it inward, and the iteration can stop short of a reachable task
/// with that joint on its limit.
pub fn constrained_step(
    jac_scaled: &Jacobian,
    r: &SVector<f64, ROWS>,
    mu: f64,
    pull: Option<&JointVector>,
    b: &Box,
) -> JointVector {
    // The box in scaled variables around the current point: lo ≤ 0 ≤ hi.
    let lo: JointVector = std::array::from_fn(|i| ((b.lo[i] - b.q[i]) / b.span[i]).min(0.0));
    let hi: JointVector = std::array::from_fn(|i| ((b.hi[i] - b.q[i]) / b.span[i]).max(0.0));
    let mut free = [true; JOINTS];
    let mut delta = [0.0; JOINTS];
    for _ in 0..ACTIVE_SET_ITERATIONS {
        let target = masked_step(jac_scaled, r, mu, pull, &free, &delta);
        let mut alpha = 1.0;
        let mut blocking = None;
        for i in (0..JOINTS).filter(|&i| free[i]) {
            let p = target[i] - delta[i];
            let room = if p < 0.0 {
                lo[i] - delta[i]
            } else {
                hi[i] - delta[i]
            };
            if p != 0.0 && room / p < alpha {
                alpha = (room / p).max(0.0);
                blocking = Some(i);
            }
        }
        for i in (0..JOINTS).filter(|&i| free[i]) {
            delta[i] += alpha * (target[i] - delta[i]);
        }
        if let Some(i) = blocking {
            free[i] = false;
            delta[i] = if target[i] < delta[i] { lo[i] } else { hi[i] };
            continue;
        }
        if free.iter().all(|&f| f) {
            break;
        }
        // Multipliers of the pinned joints: the model's gradient at Δ.
        let d = SVector::<f64, JOINTS>::from_column_slice(&delta);
        let g = jac_scaled.transpose() * (jac_scaled * d + r) + mu * d;
        let tol = RELEASE_TOLERANCE * (1.0 + g.amax());
        let wrong = (0..JOINTS)
            .filter(|&i| !free[i])
            .map(|i| {
                let inward = if delta[i] <= lo[i] { -g[i] } else { g[i] };
                (i, inward)
            })
            .filter(|&(_, v)| v > tol)
            .max_by(|a, c| a.1.total_cmp(&c.1));
        match wrong {
            Some((i, _)) => free[i] = true,
            None => break,
        }
    }
    std::array::from_fn(|i| {
        let v = b.q[i] + delta[i] * b.span[i];
        v.clamp(b.lo[i], b.hi[i]) - b.q[i]
    })
}

/// Most solves in one step (each pins or releases one joint; a few cycles are enough).
const ACTIVE_SET_ITERATIONS: usize = 4 * JOINTS;
/// A multiplier counts as wrong-signed past this fraction of the largest gradient entry.
const RELEASE_TOLERANCE: f64 = 1e-9;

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
