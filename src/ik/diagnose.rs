//! Why a hole cannot be reached: the joint that blocks it, the value it would need, and its
//! range.
//!
//! The solver always returns its closest configuration. For an unreachable target the
//! diagnosis re-solves with one joint's limits relaxed at a time: the joint whose relaxation
//! alone makes the target reachable, with the smallest excursion past its range, is the
//! blocker. If no single joint suffices, all limits are relaxed together and the joint
//! farthest outside its range is named. If even that fails, the target lies outside the
//! boom's workspace whatever the limits (for example behind the base).

use super::bounds::Bounds;
use super::solver::{IkOptions, IkOutcome, solve_within};
use super::task::{Task, TaskError};
use crate::rig::{Boom, JOINTS, JointVector};

/// How far past its range a revolute limit may be relaxed, radians.
const RELAX_RAD: f64 = std::f64::consts::PI;
/// How far past its range a prismatic limit may be relaxed, mm.
const RELAX_MM: f64 = 100_000.0;

/// The joint that keeps a target out of reach.
#[derive(Debug, Clone, PartialEq)]
pub struct Blocking {
    /// Index of the joint (0-based).
    pub joint: usize,
    /// Its name.
    pub name: String,
    /// The value it would need (user unit: degrees or mm).
    pub needed: f64,
    /// Its range (user unit).
    pub min: f64,
    /// Its range (user unit).
    pub max: f64,
    /// "deg" or "mm".
    pub unit: &'static str,
}

/// Why a target is unreachable.
#[derive(Debug, Clone, PartialEq)]
pub struct Unreachable {
    /// The closest configuration found inside the ranges.
    pub closest: JointVector,
    /// Its remaining error.
    pub error: TaskError,
    /// The blocking joint, if relaxing limits makes the target reachable.
    pub blocking: Option<Blocking>,
}

impl std::fmt::Display for Unreachable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.blocking {
            Some(b) => write!(
                f,
                "joint {} would need {:.1} {}, outside its range ({}, {}) {}",
                b.name, b.needed, b.unit, b.min, b.max, b.unit
            )?,
            None => write!(
                f,
                "outside the boom's workspace even with its joint limits relaxed"
            )?,
        }
        write!(
            f,
            "; closest configuration misses by {:.1} mm and {:.2} deg",
            self.error.position_mm,
            self.error.angle_rad.to_degrees()
        )
    }
}

fn excursion(boom: &Boom, q: &JointVector, i: usize) -> f64 {
    let j = &boom.joints[i];
    let past = (j.min - q[i]).max(q[i] - j.max).max(0.0);
    past / j.span()
}

fn blocking_of(boom: &Boom, q: &JointVector, i: usize) -> Blocking {
    let j = &boom.joints[i];
    Blocking {
        joint: i,
        name: j.name.clone(),
        needed: j.to_user(q[i]),
        min: round3(j.to_user(j.min)),
        max: round3(j.to_user(j.max)),
        unit: j.user_unit(),
    }
}

fn round3(v: f64) -> f64 {
    (v * 1e3).round() / 1e3
}

/// Explains an unsolved `outcome` of `task`.
pub fn diagnose(boom: &Boom, task: &Task, outcome: &IkOutcome, opts: &IkOptions) -> Unreachable {
    // Fewer seeds than a normal solve: the relaxed problems start from the closest point.
    let opts = &IkOptions {
        extra_seeds: opts.extra_seeds.min(8),
        ..opts.clone()
    };
    let base = Bounds::new(boom, opts.margin_rad, opts.margin_mm);
    let relax = |b: &mut Bounds, i: usize| {
        let d = if boom.joints[i].kind.is_revolute() {
            RELAX_RAD
        } else {
            RELAX_MM
        };
        b.lo[i] -= d;
        b.hi[i] += d;
    };
    let mut best: Option<(f64, Blocking)> = None;
    for i in 0..JOINTS {
        let mut b = base.clone();
        relax(&mut b, i);
        let out = solve_within(boom, task, Some(&outcome.joints), opts, &b);
        if out.solved {
            let e = excursion(boom, &out.joints, i);
            if e > 0.0 && best.as_ref().is_none_or(|(be, _)| e < *be) {
                best = Some((e, blocking_of(boom, &out.joints, i)));
            }
        }
    }
    let blocking = best.map(|(_, b)| b).or_else(|| {
        let mut b = base.clone();
        (0..JOINTS).for_each(|i| relax(&mut b, i));
        let out = solve_within(boom, task, Some(&outcome.joints), opts, &b);
        if !out.solved {
            return None;
        }
        let worst = (0..JOINTS).max_by(|&a, &c| {
            excursion(boom, &out.joints, a).total_cmp(&excursion(boom, &out.joints, c))
        })?;
        (excursion(boom, &out.joints, worst) > 0.0).then(|| blocking_of(boom, &out.joints, worst))
    });
    Unreachable {
        closest: outcome.joints,
        error: outcome.error,
        blocking,
    }
}
