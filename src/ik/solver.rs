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
//! then a fixed Halton set over the joint box, each tried once (the preference is the warm
//! start when one is given). The first seed that reaches the task wins, so the answer is
//! deterministic. If none does, a bounded escape (`IkOptions::max_restarts`) restarts from
//! the best few end points (joints on a limit moved inward; a crawl resumed), see
//! `Solver::escape`. With `IkOptions::prove_out_of_reach`, a first seed that fails is
//! followed by [`super::reach_proof`]'s certificate, and a task it proves out of reach
//! costs no further seed.

use nalgebra::SVector;

use super::bounds::Bounds;
use super::reach_proof::out_of_reach;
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
    /// Most restarts of the escape when no seed reaches the task (`Solver::escape`; 0: no
    /// escape).
    pub max_restarts: usize,
    /// After a first seed that fails, try to prove the task out of reach
    /// ([`super::reach_proof`]) and stop there if it is: an unsolved outcome is then the
    /// first seed's end, not the best of every seed's.
    pub prove_out_of_reach: bool,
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
            max_restarts: MAX_RESTARTS,
            prove_out_of_reach: false,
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
    /// Whether the search stopped on a proof that the task is out of reach
    /// (`IkOptions::prove_out_of_reach`).
    pub proven_out_of_reach: bool,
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
    let mut ends: Vec<(JointVector, TaskError)> = Vec::new();
    let mut tried = 0;
    let mut reached = None;
    let mut proven = false;
    // A fixed seed equal to an earlier one (the preference is the warm start when one is
    // given) would retrace the same descent to the same end. (The Halton points are
    // distinct and inside the box.)
    let fixed = seeds;
    for (i, seed) in seeds.into_iter().chain(halton).enumerate() {
        let Some(seed) = seed else { continue };
        if fixed[..i.min(fixed.len())].contains(&Some(seed)) {
            continue;
        }
        tried += 1;
        let (q, err) = solver.reach(&seed);
        if meets(&err, opts) {
            reached = Some((q, err));
            break;
        }
        ends.push((q, err));
        if opts.prove_out_of_reach
            && ends.len() == 1
            && out_of_reach(
                boom,
                &bounds,
                task,
                opts.tol_position_mm,
                opts.tol_angle_rad,
            )
        {
            proven = true;
            break;
        }
    }
    if reached.is_none() && !proven {
        // Best end first: the escape starts from the best, and an unsolved outcome is it.
        ends.sort_by(|a, b| score(&a.1).total_cmp(&score(&b.1)));
        if opts.max_restarts > 0 {
            reached = solver.escape(&ends);
        }
    }
    if let Some((q, err)) = reached {
        let (q, err) = solver.refine(q, err, &pref);
        return IkOutcome {
            joints: q,
            error: err,
            solved: true,
            iterations: solver.iterations,
            seeds_tried: tried,
            proven_out_of_reach: false,
        };
    }
    let (q, err) = ends
        .first()
        .copied()
        .unwrap_or_else(|| (pref, task.error(&boom.chain(&pref))));
    IkOutcome {
        joints: q,
        error: err,
        solved: false,
        iterations: solver.iterations,
        seeds_tried: tried,
        proven_out_of_reach: proven,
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
        self.complete(chain, self.task.residual(chain), span)
    }

    /// The linearisation at `chain` whose residual `r` is known.
    fn complete(&self, chain: &Chain, r: SVector<f64, ROWS>, span: &JointVector) -> Lin {
        let mut jac = self.task.jacobian(chain);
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
                // Most rejected trials are a failing descent's: judge by the residual
                // alone, and linearise only what is kept.
                let trial_chain = self.boom.chain(&trial);
                let trial_r = self.task.residual(&trial_chain);
                let trial_cost = trial_r.norm_squared();
                if trial_cost < cost {
                    let trial_lin = self.complete(&trial_chain, trial_r, &span);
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

    /// The second chance for a target no seed reached. `ends` are where the seeds' descents
    /// stopped short of the task, best first. A descent stops
    /// short in two ways, and from each of the best [`MAX_ESCAPES`] distinct end points the
    /// escape answers the way that one stopped:
    ///
    /// - **On a limit.** Joints rest on their limits and the residual's gradient pushes them
    ///   outward: a constrained local minimum (a KKT point of the box-constrained least
    ///   squares with a nonzero residual), while the task is reachable on another branch of
    ///   the self-motion that no seed's basin leads to. Restart with the joints on a limit
    ///   moved inward by each of [`BOUNCE`] of their range: one joint at a time, then all of
    ///   them together.
    /// - **Inside the ranges.** Levenberg-Marquardt crawled along a near-singular valley and
    ///   the stall rule or the iteration budget ended it. Resume from the end point with the
    ///   damping reset.
    ///
    /// At most [`IkOptions::max_restarts`] restarts in all, so that an unreachable target stays
    /// cheap.
    /// The first restart that reaches the task wins.
    fn escape(&mut self, ends: &[(JointVector, TaskError)]) -> Option<(JointVector, TaskError)> {
        let span = self.bounds.spans();
        let mut from: Vec<JointVector> = Vec::new();
        for (q, _) in ends.iter() {
            let seen = from
                .iter()
                .any(|p| (0..JOINTS).all(|i| ((p[i] - q[i]) / span[i]).abs() < SAME_END));
            if !seen {
                from.push(*q);
                if from.len() == MAX_ESCAPES {
                    break;
                }
            }
        }
        let mut restarts = Vec::new();
        for end in &from {
            // +1 for a joint on its lower limit, −1 on its upper, 0 inside.
            let inward: JointVector = std::array::from_fn(|i| {
                if !self.bounds.at_bound(end, i) {
                    0.0
                } else if end[i] - self.bounds.lo[i] < self.bounds.hi[i] - end[i] {
                    1.0
                } else {
                    -1.0
                }
            });
            let active: Vec<usize> = (0..JOINTS).filter(|&i| inward[i] != 0.0).collect();
            if active.is_empty() {
                restarts.push(*end);
                continue;
            }
            let mut moves: Vec<Vec<usize>> = active.iter().map(|&i| vec![i]).collect();
            if active.len() > 1 {
                moves.push(active);
            }
            for fraction in BOUNCE {
                for joints in &moves {
                    let mut seed = *end;
                    for &i in joints {
                        seed[i] += inward[i] * fraction * span[i];
                    }
                    restarts.push(self.bounds.clamp(&seed));
                }
            }
        }
        for seed in restarts.iter().take(self.opts.max_restarts) {
            let (q, err) = self.reach(seed);
            if meets(&err, self.opts) {
                return Some((q, err));
            }
        }
        None
    }
}

/// Largest refinement step, as a fraction of each joint's range.
const MAX_REFINE_STEP: f64 = 0.2;
/// How many distinct failed end points the escape restarts from.
const MAX_ESCAPES: usize = 3;
/// Most restarts the escape makes in all, by default.
pub const MAX_RESTARTS: usize = 12;
/// End points closer than this in every joint (fraction of its range) count as one.
const SAME_END: f64 = 1e-3;
/// How far the escape moves a joint off its limit, as fractions of its range, in the order
/// tried.
const BOUNCE: [f64; 2] = [0.1, 0.3];
