//! The IK solver: reach the task from deterministic seeds by box-constrained
//! Levenberg-Marquardt, then resolve the redundant freedom by a null-space descent toward
//! the preferred configuration.
//!
//! **Criterion for the redundant freedom.** Among the joint vectors that meet the task inside
//! the (margin-shrunk) ranges, jumbo returns the one nearest the preferred configuration
//! `q_pref` in the range-normalised metric `Σ ((q_i − q_pref,i) / span_i)²`, locally: the
//! refinement iterates the linearised problem `min ‖S⁻¹(q + Δ − q_pref)‖² s.t. J Δ = −r`
//! (minimum-norm task step plus null-space projection of the pull), whose fixed points are
//! that criterion's first-order optima. `q_pref` is the warm start when one is given (stay
//! close to the previous configuration) and the rig's reference position (Fig. 10) otherwise.
//!
//! **Limits are hard.** Every step is box-constrained (see [`super::step`]).
//!
//! **Seeds.** The warm start (if any), the preferred configuration, the middle of the ranges,
//! then a fixed Halton set over the joint box. The first seed that reaches the task wins, so
//! the answer is deterministic.

use nalgebra::SVector;

use super::bounds::Bounds;
use super::step::{Box, Jacobian, constrained_step};
use super::task::{AXIS_WEIGHT_MM, ROWS, Task, TaskError};
use crate::kinematics::fk::Chain;
use crate::rig::{Boom, JOINTS, JointVector};

/// Settings for a solve.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Margin kept from every revolute limit, radians.
    pub margin_rad: f64,
    /// Margin kept from every prismatic limit, mm.
    pub margin_mm: f64,
    /// Accept when the position error is at most this, mm.
    pub tol_position_mm: f64,
    /// Accept when the axis error is at most this, radians.
    pub tol_angle_rad: f64,
    /// Levenberg-Marquardt iterations per seed.
    pub max_iterations: usize,
    /// Null-space refinement iterations after the task is reached (0: return the first
    /// configuration that meets the task).
    pub refine_iterations: usize,
    /// Halton seeds tried after the warm start, preference and mid-range.
    pub extra_seeds: usize,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            margin_rad: 0.0,
            margin_mm: 0.0,
            tol_position_mm: 1e-4,
            tol_angle_rad: 1e-8,
            max_iterations: 40,
            refine_iterations: 12,
            extra_seeds: 32,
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
    /// Iterations over all seeds and the refinement.
    pub iterations: usize,
    /// Seeds tried.
    pub seeds_tried: usize,
}

/// Solves `task` for `boom`. `warm` is a previous or nearby solution: it is tried first and
/// becomes the preferred configuration.
pub fn solve(boom: &Boom, task: &Task, warm: Option<&JointVector>, opts: &IkOptions) -> IkOutcome {
    let bounds = Bounds::new(boom, opts.margin_rad, opts.margin_mm);
    solve_within(boom, task, warm, opts, &bounds)
}

/// [`solve`] inside explicit `bounds` (the diagnosis relaxes them to find the blocking joint).
pub fn solve_within(
    boom: &Boom,
    task: &Task,
    warm: Option<&JointVector>,
    opts: &IkOptions,
    bounds: &Bounds,
) -> IkOutcome {
    let bounds = bounds.clone();
    let pref = bounds.clamp(&warm.copied().unwrap_or_else(|| boom.reference()));
    let seeds = [
        warm.map(|w| bounds.clamp(w)),
        Some(pref),
        Some(bounds.clamp(&boom.mid_range())),
    ];
    let halton = (1..=opts.extra_seeds).map(|k| Some(bounds.halton(k)));
    let mut solver = Solver {
        boom,
        task,
        bounds: &bounds,
        opts,
        iterations: 0,
    };
    let mut best: Option<(JointVector, TaskError)> = None;
    let mut tried = 0;
    for seed in seeds.into_iter().chain(halton).flatten() {
        tried += 1;
        let (q, err) = solver.reach(&seed);
        if meets(&err, opts) {
            let (q, err) = solver.refine(q, err, &pref);
            return IkOutcome {
                joints: q,
                error: err,
                solved: true,
                iterations: solver.iterations,
                seeds_tried: tried,
            };
        }
        if best.as_ref().is_none_or(|(_, b)| score(&err) < score(b)) {
            best = Some((q, err));
        }
    }
    let (q, err) = best.unwrap_or_else(|| (pref, task.error(&boom.chain(&pref))));
    IkOutcome {
        joints: q,
        error: err,
        solved: false,
        iterations: solver.iterations,
        seeds_tried: tried,
    }
}

/// Whether `e` is within the tolerances.
pub fn meets(e: &TaskError, opts: &IkOptions) -> bool {
    e.position_mm <= opts.tol_position_mm && e.angle_rad <= opts.tol_angle_rad
}

fn score(e: &TaskError) -> f64 {
    e.position_mm + AXIS_WEIGHT_MM * e.angle_rad
}

struct Solver<'a> {
    boom: &'a Boom,
    task: &'a Task,
    bounds: &'a Bounds,
    opts: &'a IkOptions,
    iterations: usize,
}

/// One linearisation: residual, scaled Jacobian and the unweighted error.
struct Lin {
    r: SVector<f64, ROWS>,
    jac: Jacobian,
    err: TaskError,
}

impl Solver<'_> {
    fn linearise(&self, chain: &Chain, span: &JointVector) -> Lin {
        let (r, mut jac) = self.task.linearise(chain);
        for (i, s) in span.iter().enumerate() {
            jac.column_mut(i).scale_mut(*s);
        }
        Lin {
            r,
            jac,
            err: self.task.error(chain),
        }
    }

    /// Box-constrained Levenberg-Marquardt from `seed` until the task is met or progress
    /// stops.
    fn reach(&mut self, seed: &JointVector) -> (JointVector, TaskError) {
        let span = self.bounds.spans();
        let mut q = *seed;
        let mut lin = self.linearise(&self.boom.chain(&q), &span);
        let mut cost = lin.r.norm_squared();
        let mut mu = 1e-6 * (1.0 + (lin.jac * lin.jac.transpose()).trace()) / ROWS as f64;
        let mut stalled = 0;
        for _ in 0..self.opts.max_iterations {
            if meets(&lin.err, self.opts) {
                break;
            }
            self.iterations += 1;
            let mut accepted = false;
            for _ in 0..10 {
                let b = Box {
                    q: &q,
                    lo: &self.bounds.lo,
                    hi: &self.bounds.hi,
                    span: &span,
                };
                let step = constrained_step(&lin.jac, &lin.r, mu, None, &b);
                let trial: JointVector = std::array::from_fn(|i| q[i] + step[i]);
                let trial_lin = self.linearise(&self.boom.chain(&trial), &span);
                let trial_cost = trial_lin.r.norm_squared();
                if trial_cost < cost {
                    // A target out of reach ends in a slow crawl: stop after three
                    // iterations that each gain less than 0.1 %.
                    stalled = if trial_cost > 0.999 * cost {
                        stalled + 1
                    } else {
                        0
                    };
                    q = trial;
                    lin = trial_lin;
                    cost = trial_cost;
                    mu = (mu * 0.2).max(1e-18);
                    accepted = true;
                    break;
                }
                mu *= 10.0;
            }
            if !accepted || stalled >= 3 {
                break;
            }
        }
        (q, lin.err)
    }

    /// Null-space descent toward `pref` while holding the task; returns the input if the
    /// refinement cannot keep the task within tolerance.
    fn refine(
        &mut self,
        q0: JointVector,
        err0: TaskError,
        pref: &JointVector,
    ) -> (JointVector, TaskError) {
        let span = self.bounds.spans();
        let mut q = q0;
        let mut lin = self.linearise(&self.boom.chain(&q), &span);
        for _ in 0..self.opts.refine_iterations {
            self.iterations += 1;
            let pull: JointVector = std::array::from_fn(|i| (pref[i] - q[i]) / span[i]);
            let b = Box {
                q: &q,
                lo: &self.bounds.lo,
                hi: &self.bounds.hi,
                span: &span,
            };
            let step = constrained_step(&lin.jac, &lin.r, 0.0, Some(&pull), &b);
            let largest = (0..JOINTS)
                .map(|i| (step[i] / span[i]).abs())
                .fold(0.0, f64::max);
            let shrink = if largest > MAX_REFINE_STEP {
                MAX_REFINE_STEP / largest
            } else {
                1.0
            };
            let trial: JointVector = std::array::from_fn(|i| q[i] + shrink * step[i]);
            let trial_lin = self.linearise(&self.boom.chain(&trial), &span);
            q = trial;
            lin = trial_lin;
            if largest < 1e-7 && meets(&lin.err, self.opts) {
                break;
            }
        }
        // Re-converge the task exactly at the refined point.
        let (q, err) = self.reach(&q);
        if meets(&err, self.opts) {
            (q, err)
        } else {
            (q0, err0)
        }
    }
}

/// Largest refinement step, as a fraction of each joint's range.
const MAX_REFINE_STEP: f64 = 0.2;
