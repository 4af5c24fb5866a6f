//! A certificate that no joint vector inside the bounds meets a task: what lets a solve
//! stop after its first seed instead of trying every other one on a target out of reach.
//!
//! **The reduction.** On a boom whose joints are five revolute ones then the prismatic
//! feed, with the wrist joint 4 on the boom tip (a₃ = d₄ = 0, so frame {4}'s origin is
//! {3}'s) and no offset on the feed (a₅ = 0), the bit at feed extension d₆ is
//! `o₆ = o₃ + R₃ (w + d₆ u)`, where o₃ (the boom tip) depends on θ₁ and θ₂ alone, and
//! w, u (the feed-swing joint's origin and the feed axis, in frame {3}) on θ₄ and θ₅ alone.
//! Two quantities of w, u do not change under the rotations R₃ and RotZ(θ₄), which turn
//! both together about axes through the tip: `f = w · u = a₄ sin α₅ sin θ₅ + d₅ cos α₅`
//! and `|w|² = a₄² + d₅²`. So when the task puts the bit within ε of a point c with the
//! drill axis U (`Task::bit`), the tip must satisfy, up to ε:
//! - t = (c − o₃) · U = f + d₆, inside [f_min + d₆,min, f_max + d₆,max];
//! - r = |(c − o₃) − t U| = √(|w|² − f²), inside the interval that f's range gives.
//!
//! That is a thin shell about the hole's line that the tip must reach. θ₃ and θ₄ are left
//! free (a relaxation: what it rules out is out of reach; what it cannot rule out may be
//! out of reach as well).
//!
//! **The search.** A branch and bound over the (θ₁, θ₂) box: over a sub-box of half-widths
//! h₁, h₂ the tip stays within L₁ h₁ + L₂ h₂ of where it is at the centre, L₂ = |o₃ − o₂|
//! (the tip's distance from axis 2) and L₁ = |o₂ − o₁| + L₂ (a bound on its distance from
//! axis 1); t and r are 1-Lipschitz in the tip, so a sub-box whose centre misses either
//! window by more than that holds no solution. The task is out of reach when every sub-box
//! is ruled out; the search gives up (proves nothing) when a sub-box smaller than
//! `FINEST_MM` survives or after `MOST_BOXES` boxes.

use nalgebra::Vector3;

use super::bounds::Bounds;
use super::task::Task;
use crate::kinematics::dh::link_transform;
use crate::rig::{Boom, JointKind};

/// A surviving sub-box whose tip moves less than this over it ends the search, mm.
const FINEST_MM: f64 = 1.0;
/// Most sub-boxes looked at before the search gives up.
const MOST_BOXES: usize = 1500;

/// What the certificate needs of a boom of the supported structure (module docs).
struct Wrist {
    /// The tip o₃ in frame {2} (independent of θ₃), mm.
    tip_in_2: Vector3<f64>,
    /// L₁ and L₂ (module docs), mm.
    lipschitz_mm: [f64; 2],
    /// f's range over θ₅'s bounds, mm.
    f_mm: [f64; 2],
    /// |w|², mm².
    w2_mm2: f64,
}

impl Wrist {
    /// The wrist of `boom` inside `bounds`, or `None` if the boom is not of the structure
    /// the certificate reasons about.
    fn of(boom: &Boom, bounds: &Bounds) -> Option<Wrist> {
        let j = &boom.joints;
        let d = |i: usize| match j[i].kind {
            JointKind::Revolute { d } => Some(d),
            JointKind::Prismatic { .. } => None,
        };
        let (d2, d3, d4, d5) = (d(1)?, d(2)?, d(3)?, d(4)?);
        let five_then_feed = j[0].kind.is_revolute() && !j[5].kind.is_revolute();
        if !five_then_feed || j[3].a_prev != 0.0 || d4 != 0.0 || j[5].a_prev != 0.0 {
            return None;
        }
        let (sa2, ca2) = j[2].alpha_sin_cos();
        let tip_in_2 = Vector3::new(j[2].a_prev, -d3 * sa2, d3 * ca2);
        let l2 = tip_in_2.norm();
        let l1 = j[1].a_prev.hypot(d2) + l2;
        let (sa5, ca5) = j[5].alpha_sin_cos();
        let a4 = j[4].a_prev;
        let [s_lo, s_hi] = sine_range(bounds.lo[4], bounds.hi[4]);
        let f_at = |s: f64| a4 * sa5 * s + d5 * ca5;
        let (fa, fb) = (f_at(s_lo), f_at(s_hi));
        Some(Wrist {
            tip_in_2,
            lipschitz_mm: [l1, l2],
            f_mm: [fa.min(fb), fa.max(fb)],
            w2_mm2: a4 * a4 + d5 * d5,
        })
    }

    /// The tip o₃ in the base frame {0} at (θ₁, θ₂).
    fn tip(&self, boom: &Boom, q1: f64, q2: f64) -> Vector3<f64> {
        let frame2 = link_transform(&boom.joints[0], q1) * link_transform(&boom.joints[1], q2);
        (frame2 * nalgebra::Point3::from(self.tip_in_2)).coords
    }
}

/// The range of sin over [lo, hi] (radians).
fn sine_range(lo: f64, hi: f64) -> [f64; 2] {
    use std::f64::consts::{FRAC_PI_2, TAU};
    let (a, b) = (lo.sin(), hi.sin());
    let (mut min, mut max) = (a.min(b), a.max(b));
    // An extreme inside: sin θ = ±1 at θ = ±π/2 + 2kπ.
    let holds = |at: f64| ((lo - at) / TAU).ceil() <= ((hi - at) / TAU).floor();
    if holds(FRAC_PI_2) {
        max = 1.0;
    }
    if holds(-FRAC_PI_2) {
        min = -1.0;
    }
    [min, max]
}

/// Whether no joint vector inside `bounds` meets `task` to within `tol_mm` of position and
/// `tol_rad` of axis (module docs): `true` is a proof, `false` proves nothing.
pub fn out_of_reach(boom: &Boom, bounds: &Bounds, task: &Task, tol_mm: f64, tol_rad: f64) -> bool {
    let Some(wrist) = Wrist::of(boom, bounds) else {
        return false;
    };
    let u = task.forward.normalize();
    let c = task.bit.centre;
    let [l1, l2] = wrist.lipschitz_mm;
    // A met task puts the bit within ε + 2 tol of c and the axis within tol_rad of U, so t
    // and r are off by at most that plus twice |o₆ − o₃| times the angle; and 1e-3 mm for
    // rounding.
    let feed_mm = wrist.w2_mm2.sqrt() + bounds.hi[5].abs();
    let slack_mm = task.bit.radius_mm + 2.0 * (tol_mm + feed_mm * tol_rad) + 1e-3;
    let [f_lo, f_hi] = wrist.f_mm;
    let t_window = [f_lo + bounds.lo[5], f_hi + bounds.hi[5]];
    let f2_least = if f_lo <= 0.0 && f_hi >= 0.0 {
        0.0
    } else {
        (f_lo * f_lo).min(f_hi * f_hi)
    };
    let f2_most = (f_lo * f_lo).max(f_hi * f_hi);
    let r_window = [
        (wrist.w2_mm2 - f2_most).max(0.0).sqrt(),
        (wrist.w2_mm2 - f2_least).max(0.0).sqrt(),
    ];
    let misses = |v: f64, [lo, hi]: [f64; 2], by: f64| v + by < lo || v - by > hi;
    let mut stack = vec![[bounds.lo[0], bounds.hi[0], bounds.lo[1], bounds.hi[1]]];
    let mut looked = 0;
    while let Some([a1, b1, a2, b2]) = stack.pop() {
        looked += 1;
        if looked > MOST_BOXES {
            return false;
        }
        let (h1, h2) = ((b1 - a1) / 2.0, (b2 - a2) / 2.0);
        let (m1, m2) = (a1 + h1, a2 + h2);
        let moves = [l1 * h1, l2 * h2];
        let by = moves[0] + moves[1] + slack_mm;
        let d = c - wrist.tip(boom, m1, m2);
        let t = d.dot(&u);
        let r = (d - t * u).norm();
        if misses(t, t_window, by) || misses(r, r_window, by) {
            continue;
        }
        if moves[0] + moves[1] < FINEST_MM {
            return false;
        }
        if moves[0] >= moves[1] {
            stack.push([a1, m1, a2, b2]);
            stack.push([m1, b1, a2, b2]);
        } else {
            stack.push([a1, b1, a2, m2]);
            stack.push([a1, b1, m2, b2]);
        }
    }
    true
}

#[cfg(test)]
#[path = "reach_proof_tests.rs"]
mod tests;
