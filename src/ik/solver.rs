//! The IK solver: a box-constrained, redundancy-resolving Gauss-Newton (SQP) iteration,
//! run from several deterministic seeds.
//!
//! **Criterion for the redundant freedom.** Among the joint vectors that meet the task,
//! the solver converges to the one closest to a preferred configuration `q_pref` in the
//! range-normalised metric `Σ ((q_i − q_pref,i) / span_i)²`, subject to the ranges (shrunk by
//! the margin). `q_pref` is the warm start when one is given (stay close to the previous
//! configuration), otherwise the rig's reference position. Each step solves the linearised
//! problem `min ‖S⁻¹(q + Δ − q_pref)‖² s.t. J Δ = −r` exactly (damped minimum-norm step plus
//! null-space projection), so its fixed points are the first-order optima of that criterion.
//!
//! **Hard limits are inside the step.** A joint whose step would leave its (margin-shrunk)
//! range is pinned at the bound and the step is re-solved over the remaining joints (an
//! active-set step), rather than clamped afterwards.
//!
//! **Seeds.** The warm start (if any), the preferred configuration, the middle of the ranges,
//! then a fixed low-discrepancy (Halton) set over the joint box. The first seed that
//! converges wins, so the answer is deterministic.

use nalgebra::{SMatrix, SVector};

use super::task::{ROWS, Task, TaskError};
use crate::rig::{Boom, JOINTS, JointVector};

/// Settings for a solve.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Margin kept from every revolute limit, radians.
    pub margin_rad: f64,
    /// Margin kept from every prismatic limit, mm.
    pub margin_mm: f64,
    /// Accept when the position error is below this, mm.
    pub tol_position_mm: f64,
    /// Accept when the axis error is below this, radians.
    pub tol_angle_rad: f64,
    /// Iterations per seed.
    pub max_iterations: usize,
    /// Halton seeds tried after the warm start, preference and mid-range.
    pub extra_seeds: usize,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            margin_rad: 0.0,
            margin_mm: 0.0,
            tol_position_mm: 1e-6,
            tol_angle_rad: 1e-9,
            max_iterations: 60,
            extra_seeds: 24,
        }
    }
}

/// The outcome of a solve: always the best configuration found, and whether it meets the
/// task inside the ranges.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOutcome {
    /// The best joint vector found (inside the margin-shrunk ranges by construction).
    pub joints: JointVector,
    /// Its remaining task error.
    pub error: TaskError,
    /// Whether the error is within tolerance.
    pub solved: bool,
    /// Total Gauss-Newton iterations over all seeds tried.
    pub iterations: usize,
    /// Seeds tried.
    pub seeds_tried: usize,
}

/// Solves `task` for `boom`. `warm` is a previous or nearby solution: it is tried first and
/// becomes the preferred configuration.
pub fn solve(boom: &Boom, task: &Task, warm: Option<&JointVector>, opts: &IkOptions) -> IkOutcome {
    let bounds = Bounds::new(boom, opts);
    let pref = bounds.clamp(&warm.copied().unwrap_or_else(|| boom.reference()));
    let mut best: Option<IkOutcome> = None;
    let mut iterations = 0;
    let mut tried = 0;
    let fixed_seeds = [warm.copied(), Some(pref), Some(boom.mid_range())];
    let halton = (0..opts.extra_seeds).map(|k| Some(bounds.halton(k + 1)));
    for seed in fixed_seeds.into_iter().chain(halton).flatten() {
        tried += 1;
        let attempt = run(boom, task, &bounds.clamp(&seed), &pref, &bounds, opts);
        iterations += attempt.iterations;
        let better = best
            .as_ref()
            .is_none_or(|b| score(&attempt.error) < score(&b.error));
        if attempt.solved || better {
            best = Some(attempt);
        }
        if best.as_ref().is_some_and(|b| b.solved) {
            break;
        }
    }
    // At least the preference seed always runs, so `best` is set.
    let mut out = best.unwrap_or_else(|| run(boom, task, &pref, &pref, &bounds, opts));
    out.iterations = iterations;
    out.seeds_tried = tried;
    out
}

fn meets(e: &TaskError, opts: &IkOptions) -> bool {
    e.position_mm <= opts.tol_position_mm && e.angle_rad <= opts.tol_angle_rad
}

fn score(e: &TaskError) -> f64 {
    e.position_mm + super::task::AXIS_WEIGHT_MM * e.angle_rad
}

/// The ranges shrunk by the margins.
#[derive(Debug, Clone)]
pub(crate) struct Bounds {
    pub lo: JointVector,
    pub hi: JointVector,
}

impl Bounds {
    pub(crate) fn new(boom: &Boom, opts: &IkOptions) -> Bounds {
        let mut lo = [0.0; JOINTS];
        let mut hi = [0.0; JOINTS];
        for (i, j) in boom.joints.iter().enumerate() {
            let m = if j.kind.is_revolute() {
                opts.margin_rad
            } else {
                opts.margin_mm
            };
            let m = m.clamp(0.0, 0.49 * j.span());
            lo[i] = j.min + m;
            hi[i] = j.max - m;
        }
        Bounds { lo, hi }
    }

    pub(crate) fn clamp(&self, q: &JointVector) -> JointVector {
        std::array::from_fn(|i| q[i].clamp(self.lo[i], self.hi[i]))
    }

    fn span(&self, i: usize) -> f64 {
        self.hi[i] - self.lo[i]
    }

    /// The k-th point of the Halton sequence (bases 2, 3, 5, 7, 11, 13) mapped into the box.
    fn halton(&self, k: usize) -> JointVector {
        const BASES: [usize; JOINTS] = [2, 3, 5, 7, 11, 13];
        std::array::from_fn(|i| self.lo[i] + self.span(i) * radical_inverse(k, BASES[i]))
    }
}

fn radical_inverse(mut k: usize, base: usize) -> f64 {
    let mut inv = 1.0 / base as f64;
    let mut x = 0.0;
    while k > 0 {
        x += (k % base) as f64 * inv;
        k /= base;
        inv /= base as f64;
    }
    x
}

/// Largest step per iteration, as a fraction of each joint's range.
const MAX_STEP: f64 = 0.25;

fn run(
    boom: &Boom,
    task: &Task,
    seed: &JointVector,
    pref: &JointVector,
    bounds: &Bounds,
    opts: &IkOptions,
) -> IkOutcome {
    let span: [f64; JOINTS] = std::array::from_fn(|i| bounds.span(i).max(1e-12));
    let mut q = *seed;
    let mut iterations = 0;
    let mut chain = boom.chain(&q);
    let mut error = task.error(&chain);
    for _ in 0..opts.max_iterations {
        iterations += 1;
        let (r, jac) = task.linearise(&chain);
        let scaled = scale_columns(&jac, &span);
        let target_step: [f64; JOINTS] = std::array::from_fn(|i| (pref[i] - q[i]) / span[i]);
        let step = constrained_step(&scaled, &r, &target_step, &q, bounds, &span);
        let mut largest: f64 = 0.0;
        for i in 0..JOINTS {
            largest = largest.max(step[i].abs());
        }
        let shrink = if largest > MAX_STEP {
            MAX_STEP / largest
        } else {
            1.0
        };
        for i in 0..JOINTS {
            q[i] = (q[i] + shrink * step[i] * span[i]).clamp(bounds.lo[i], bounds.hi[i]);
        }
        chain = boom.chain(&q);
        error = task.error(&chain);
        let converged = meets(&error, opts);
        if (converged && largest < 1e-7) || largest < 1e-13 {
            break;
        }
    }
    let solved = meets(&error, opts);
    IkOutcome {
        joints: q,
        error,
        solved,
        iterations,
        seeds_tried: 1,
    }
}

fn scale_columns(
    jac: &SMatrix<f64, ROWS, JOINTS>,
    span: &[f64; JOINTS],
) -> SMatrix<f64, ROWS, JOINTS> {
    let mut s = *jac;
    for i in 0..JOINTS {
        let mut c = s.column_mut(i);
        c *= span[i];
    }
    s
}

/// One active-set SQP step in range-normalised variables: returns Δ (normalised) such that
/// the linearised task is met (least squares, damped) and, in the null space, the step moves
/// as close to `target_step` as possible, with every joint kept inside `bounds`.
fn constrained_step(
    jac: &SMatrix<f64, ROWS, JOINTS>,
    r: &SVector<f64, ROWS>,
    target_step: &[f64; JOINTS],
    q: &JointVector,
    bounds: &Bounds,
    span: &[f64; JOINTS],
) -> [f64; JOINTS] {
    let mut free = [true; JOINTS];
    let mut fixed_step = [0.0; JOINTS];
    for _ in 0..=JOINTS {
        let step = masked_step(jac, r, target_step, &free, &fixed_step);
        // Pin every free joint whose step leaves its range, then re-solve the rest.
        let mut pinned_any = false;
        for i in 0..JOINTS {
            if !free[i] {
                continue;
            }
            let new = q[i] + step[i] * span[i];
            if new < bounds.lo[i] - 1e-12 || new > bounds.hi[i] + 1e-12 {
                free[i] = false;
                let bound = if new < bounds.lo[i] {
                    bounds.lo[i]
                } else {
                    bounds.hi[i]
                };
                fixed_step[i] = (bound - q[i]) / span[i];
                pinned_any = true;
            }
        }
        if !pinned_any {
            return step;
        }
    }
    masked_step(jac, r, target_step, &free, &fixed_step)
}

fn masked_step(
    jac: &SMatrix<f64, ROWS, JOINTS>,
    r: &SVector<f64, ROWS>,
    target_step: &[f64; JOINTS],
    free: &[bool; JOINTS],
    fixed_step: &[f64; JOINTS],
) -> [f64; JOINTS] {
    let mut jf = *jac;
    let mut fixed = SVector::<f64, JOINTS>::zeros();
    for i in 0..JOINTS {
        if !free[i] {
            jf.column_mut(i).fill(0.0);
            fixed[i] = fixed_step[i];
        }
    }
    // The pinned joints' moves change the residual the free joints must cancel.
    let rhs = -(r + jac * fixed);
    let jjt = jf * jf.transpose();
    // Damping only for numerical safety: any more biases the fixed point, because the
    // null-space projection below would leak a fraction damping/σ² of the pull into the
    // task. Near a singularity (Cholesky fails) the damping grows until it factors.
    let mut chol = None;
    for relative in [1e-15, 1e-10, 1e-6, 1e-3] {
        let mut a = jjt;
        let damping = relative * (1.0 + jjt.trace());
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
    let task = jf.transpose() * chol.solve(&rhs);
    let mut t = SVector::<f64, JOINTS>::zeros();
    for i in 0..JOINTS {
        if free[i] {
            t[i] = target_step[i];
        }
    }
    // Null-space part: t − J⁺ J t, restricted to the free joints.
    let null = t - jf.transpose() * chol.solve(&(jf * t));
    let mut out = [0.0; JOINTS];
    for i in 0..JOINTS {
        out[i] = if free[i] { task[i] + null[i] } else { fixed[i] };
    }
    out
}
