//! Why a hole cannot be reached: the planning margin, a joint limit (which joint, and how far
//! past it), or the boom's workspace.
//!
//! The solver returns its closest configuration inside the margin-shrunk ranges. From there
//! the diagnosis re-solves under wider bounds, in this order, and the first solve that
//! reaches the target names the cause ([`Cause`]):
//!
//! 1. **The margin.** The true ranges, no margin. A configuration found there sits inside
//!    the margin of the joints it names.
//! 2. **One joint's limits.** Each joint in turn, the others kept inside their margins, its
//!    limits widened by [`RELAX_FRACTIONS`] of its range, smallest first. At the first
//!    widening that reaches the target, the joint least far past its limit (relative to its
//!    range) is the blocker.
//! 3. **Every joint's limits** together, widened by the same fractions; the joints past
//!    their limits are named.
//!
//! If none reaches it, the target is outside the boom's workspace as far as these widenings
//! show. The widest one is tried first: a proof ([`super::reach_proof`]) that it is out of
//! reach settles the diagnosis in one solve. The widenings grow by steps, not to one huge
//! box, because the solver works in range-normalised variables: a box thousands of ranges
//! wide leaves it too coarse a scale to converge. A revolute joint's range is never widened
//! past a full turn.

use std::f64::consts::TAU;

use super::bounds::Bounds;
use super::solver::{IkOptions, IkOutcome, solve_within};
use super::task::Task;
use super::unreachable::{Cause, JointNeed, Relaxed, Unreachable};
use crate::rig::{Boom, JOINTS, JointVector};

/// The widenings of a joint's limits tried, as fractions of its range at each end, in order.
pub const RELAX_FRACTIONS: [f64; 6] = [0.01, 0.05, 0.25, 1.0, 4.0, 16.0];

/// A joint counts as past a bound by more than this fraction of its range.
const PAST_TOLERANCE: f64 = 1e-7;

/// A joint less deep inside its margin than this fraction of the margin is not named (it
/// sits on the margin's edge), unless no joint is deeper.
const MARGIN_SHARE: f64 = 0.01;

/// Explains an unsolved `outcome` of `task`, solved with `opts`.
pub fn diagnose(boom: &Boom, task: &Task, outcome: &IkOutcome, opts: &IkOptions) -> Unreachable {
    let d = Diagnosis {
        boom,
        task,
        start: outcome.joints,
        // Fewer seeds than a normal solve: the wider problems start from the closest point.
        opts: IkOptions {
            extra_seeds: opts.extra_seeds.min(8),
            prove_out_of_reach: true,
            ..opts.clone()
        },
        planning: Bounds::new(boom, opts.margin_rad, opts.margin_mm),
    };
    Unreachable {
        closest: outcome.joints,
        error: outcome.error,
        cause: d.cause(),
    }
}

struct Diagnosis<'a> {
    boom: &'a Boom,
    task: &'a Task,
    start: JointVector,
    opts: IkOptions,
    /// The bounds the planning solve used: the ranges less the margins.
    planning: Bounds,
}

impl Diagnosis<'_> {
    fn cause(&self) -> Cause {
        let widest = RELAX_FRACTIONS[RELAX_FRACTIONS.len() - 1];
        let out = self.solve(&self.every_widened(widest));
        if out.proven_out_of_reach {
            return Cause::Workspace {
                relaxed: Relaxed::Every { fraction: widest },
                proven: true,
            };
        }
        self.margin_only()
            .or_else(|| self.one_limit())
            .or_else(|| self.every_limit())
            .or_else(|| {
                out.solved
                    .then(|| self.classify(&out.joints, Relaxed::Every { fraction: widest }))
            })
            .unwrap_or(Cause::Workspace {
                relaxed: Relaxed::Every { fraction: widest },
                proven: false,
            })
    }

    fn solve(&self, bounds: &Bounds) -> IkOutcome {
        solve_within(self.boom, self.task, Some(&self.start), &self.opts, bounds)
    }

    /// Step 1: the true ranges.
    fn margin_only(&self) -> Option<Cause> {
        let ranges = Bounds::new(self.boom, 0.0, 0.0);
        let same = (0..JOINTS)
            .all(|i| ranges.lo[i] == self.planning.lo[i] && ranges.hi[i] == self.planning.hi[i]);
        if same {
            return None;
        }
        let out = self.solve(&ranges);
        out.solved.then(|| {
            let margin = self.in_margin(&out.joints);
            if margin.is_empty() {
                Cause::Missed
            } else {
                Cause::Margin(margin)
            }
        })
    }

    /// Step 2: one joint's limits at a time.
    fn one_limit(&self) -> Option<Cause> {
        let mut previous = [0.0; JOINTS];
        for fraction in RELAX_FRACTIONS {
            let mut best: Option<(f64, Cause)> = None;
            for (i, before) in previous.iter_mut().enumerate() {
                let amount = self.widening(i, fraction);
                // A revolute joint at a full turn already: this widening was tried.
                if amount <= *before {
                    continue;
                }
                *before = amount;
                let mut bounds = self.planning.clone();
                let j = &self.boom.joints[i];
                bounds.lo[i] = j.min - amount;
                bounds.hi[i] = j.max + amount;
                let out = self.solve(&bounds);
                if !out.solved {
                    continue;
                }
                let relaxed = Relaxed::One {
                    joint: i,
                    name: j.name.clone(),
                    amount: j.to_user(amount),
                    unit: j.user_unit(),
                };
                let cause = self.classify(&out.joints, relaxed);
                let Cause::Limits { joints, .. } = &cause else {
                    return Some(cause);
                };
                let past = joints.first().map_or(0.0, |n| self.relative_past(n));
                if best.as_ref().is_none_or(|(b, _)| past < *b) {
                    best = Some((past, cause));
                }
            }
            if let Some((_, cause)) = best {
                return Some(cause);
            }
        }
        None
    }

    /// Step 3: every joint's limits together (the widest one was tried first, in `cause`).
    fn every_limit(&self) -> Option<Cause> {
        RELAX_FRACTIONS[..RELAX_FRACTIONS.len() - 1]
            .iter()
            .find_map(|&fraction| {
                let out = self.solve(&self.every_widened(fraction));
                out.solved
                    .then(|| self.classify(&out.joints, Relaxed::Every { fraction }))
            })
    }

    fn every_widened(&self, fraction: f64) -> Bounds {
        let mut b = Bounds::new(self.boom, 0.0, 0.0);
        for i in 0..JOINTS {
            let amount = self.widening(i, fraction);
            b.lo[i] -= amount;
            b.hi[i] += amount;
        }
        b
    }

    /// How far joint `i`'s limits are widened at each end for `fraction` (internal unit).
    fn widening(&self, i: usize, fraction: f64) -> f64 {
        let j = &self.boom.joints[i];
        let w = fraction * j.span();
        if j.kind.is_revolute() {
            w.min((0.5 * (TAU - j.span())).max(0.0))
        } else {
            w
        }
    }

    /// The cause that a configuration `q` reached with `relaxed` limits shows.
    fn classify(&self, q: &JointVector, relaxed: Relaxed) -> Cause {
        let mut past: Vec<JointNeed> = (0..JOINTS)
            .filter(|&i| {
                let j = &self.boom.joints[i];
                let tol = PAST_TOLERANCE * j.span();
                q[i] < j.min - tol || q[i] > j.max + tol
            })
            .map(|i| self.need(q, i))
            .collect();
        if past.is_empty() {
            let margin = self.in_margin(q);
            return if margin.is_empty() {
                Cause::Missed
            } else {
                Cause::Margin(margin)
            };
        }
        // The joint farthest past its limit, relative to its range, first.
        past.sort_by(|a, b| self.relative_past(b).total_cmp(&self.relative_past(a)));
        Cause::Limits {
            joints: past,
            relaxed,
        }
    }

    /// The joints of `q` (inside the ranges) that sit inside their margins: those at least
    /// [`MARGIN_SHARE`] of the margin deep, or the deepest one if none is.
    fn in_margin(&self, q: &JointVector) -> Vec<JointNeed> {
        let depth: Vec<(usize, f64)> = (0..JOINTS)
            .map(|i| {
                let (lo, hi) = (self.planning.lo[i], self.planning.hi[i]);
                (i, (lo - q[i]).max(q[i] - hi))
            })
            .filter(|&(i, d)| d > PAST_TOLERANCE * self.boom.joints[i].span())
            .collect();
        let margin = |i: usize| self.planning.lo[i] - self.boom.joints[i].min;
        let mut deep: Vec<usize> = depth
            .iter()
            .filter(|&&(i, d)| d >= MARGIN_SHARE * margin(i))
            .map(|&(i, _)| i)
            .collect();
        if deep.is_empty() {
            let deepest = depth
                .iter()
                .max_by(|a, b| (a.1 / margin(a.0)).total_cmp(&(b.1 / margin(b.0))));
            deep.extend(deepest.map(|&(i, _)| i));
        }
        deep.into_iter().map(|i| self.need(q, i)).collect()
    }

    fn need(&self, q: &JointVector, i: usize) -> JointNeed {
        let j = &self.boom.joints[i];
        JointNeed {
            joint: i,
            name: j.name.clone(),
            needed: j.to_user(q[i]),
            min: round3(j.to_user(j.min)),
            max: round3(j.to_user(j.max)),
            margin: round3(j.to_user(self.planning.lo[i] - j.min)),
            unit: j.user_unit(),
        }
    }

    fn relative_past(&self, n: &JointNeed) -> f64 {
        let j = &self.boom.joints[n.joint];
        n.past_limit() / j.to_user(j.span())
    }
}

fn round3(v: f64) -> f64 {
    (v * 1e3).round() / 1e3
}

#[cfg(test)]
#[path = "diagnose_tests.rs"]
mod tests;
