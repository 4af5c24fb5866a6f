//! `check`, the timeline: each boom's whole round replayed from the plan file — standing at
//! park, moving to a hole, drilling and waiting there, moving on, back to park — and the two
//! booms compared at every moment where either of them changes.
//!
//! Each boom's round is a list of segments [t0, t1], still or moving along the straight
//! joint-space line between two configurations. Every move must last at least what the rig's
//! slowest joint needs. Between consecutive breakpoints of either boom, both booms are still
//! or move linearly, so the interval is sampled so that no point of a moving boom travels
//! more than `step_mm` between samples (the [`MotionBound`]), and the booms' clearance is
//! checked at every sample. Times where either boom stands at park are skipped unless the
//! plan says its parks are enforced: otherwise the planner reports those overlaps as
//! warnings.

use super::check::CheckTolerances;
use super::clearance::{ClearanceModel, MotionBound};
use super::file::{PlanFile, PlannedHole};
use super::settings::PlanningSettings;
use crate::rig::{JointVector, Rig, Side};

/// One piece of a boom's round.
#[derive(Debug, Clone)]
struct Segment {
    t0: f64,
    t1: f64,
    from: JointVector,
    to: JointVector,
    what: String,
}

impl Segment {
    fn at(&self, t: f64) -> JointVector {
        let span = self.t1 - self.t0;
        let u = if span.is_finite() && span > 0.0 {
            ((t - self.t0) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        std::array::from_fn(|i| self.from[i] + u * (self.to[i] - self.from[i]))
    }
}

fn internal(rig: &Rig, side: Side, user: &[f64; 6]) -> JointVector {
    let boom = rig.boom(side);
    std::array::from_fn(|i| boom.joints[i].from_user(user[i]))
}

/// The round of boom `k` as segments, with failures for moves that are too fast.
fn segments(
    plan: &PlanFile,
    rig: &Rig,
    s: &PlanningSettings,
    k: usize,
    tol: &CheckTolerances,
    fail: &mut dyn FnMut(Option<&str>, String),
) -> Vec<Segment> {
    let side = Side::BOTH[k];
    let boom = rig.boom(side);
    let park = internal(rig, side, &plan.park_joints[k]);
    let mut mine: Vec<&PlannedHole> = plan.holes.iter().filter(|h| h.boom == side).collect();
    mine.sort_by_key(|h| h.order);
    let still = |t0: f64, t1: f64, q: JointVector, what: String| Segment {
        t0,
        t1,
        from: q,
        to: q,
        what,
    };
    if mine.is_empty() {
        return vec![still(0.0, f64::INFINITY, park, "at park".into())];
    }
    let [leave, back] = plan.park_times_s[k];
    let mut out = vec![still(0.0, leave, park, "at park".into())];
    let mut prev = (park, leave, "park".to_string());
    let moving = |from: JointVector,
                  t0: f64,
                  to: JointVector,
                  t1: f64,
                  what: String,
                  fail: &mut dyn FnMut(Option<&str>, String)| {
        if let Ok(need) = s.timing.move_s(boom, &from, &to)
            && t1 - t0 < need - tol.time_s
        {
            fail(
                None,
                format!(
                    "{side} boom {what} in {:.3} s, but its slowest joint needs {need:.3} s",
                    t1 - t0
                ),
            );
        }
        Segment {
            t0,
            t1,
            from,
            to,
            what,
        }
    };
    for h in &mine {
        let q = internal(rig, side, &h.joints);
        let what = format!("moving {} -> {}", prev.2, h.id);
        out.push(moving(prev.0, prev.1, q, h.start_s, what, fail));
        if h.depart_s < h.end_s - tol.time_s {
            fail(
                Some(&h.id),
                format!(
                    "departs at {:.3} s, before drilling ends at {:.3} s",
                    h.depart_s, h.end_s
                ),
            );
        }
        out.push(still(h.start_s, h.depart_s, q, format!("at {}", h.id)));
        prev = (q, h.depart_s, h.id.clone());
    }
    let what = format!("moving {} -> park", prev.2);
    out.push(moving(prev.0, prev.1, park, back, what, fail));
    out.push(still(back, f64::INFINITY, park, "at park".into()));
    for w in out.windows(2) {
        if w[1].t0 < w[0].t0 - tol.time_s {
            fail(
                None,
                format!(
                    "{side} boom: '{}' starts at {:.3} s, before '{}' at {:.3} s",
                    w[1].what, w[1].t0, w[0].what, w[0].t0
                ),
            );
        }
    }
    out
}

/// Replays both booms' rounds and reports every moment they come closer than the margin.
pub(crate) fn check_timeline(
    plan: &PlanFile,
    rig: &Rig,
    model: &ClearanceModel,
    tol: &CheckTolerances,
    fail: &mut dyn FnMut(Option<&str>, String),
) {
    let s = &rig.planning;
    let segs = [
        segments(plan, rig, s, 0, tol, fail),
        segments(plan, rig, s, 1, tol, fail),
    ];
    let bounds: [&MotionBound; 2] = [&model.bound_left, &model.bound_right];
    let mut breaks: Vec<f64> = segs.iter().flatten().map(|g| g.t0).collect();
    breaks.sort_by(f64::total_cmp);
    breaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-9);
    let find = |k: usize, t: f64| -> Option<&Segment> {
        segs[k]
            .iter()
            .rev()
            .find(|g| g.t0 <= t + 1e-9 && t <= g.t1 + 1e-9)
    };
    let step = s.motion_step_mm.max(1e-3);
    let mut reported = 0;
    for (i, &a) in breaks.iter().enumerate() {
        let b = breaks.get(i + 1).copied().unwrap_or(a);
        let mid = 0.5 * (a + b);
        let (Some(gl), Some(gr)) = (find(0, mid), find(1, mid)) else {
            continue;
        };
        let travel = [gl, gr]
            .iter()
            .enumerate()
            .map(|(k, g)| bounds[k].travel_mm(&g.at(a), &g.at(b)))
            .fold(0.0, f64::max);
        let n = (travel / step).ceil().max(1.0) as usize;
        for j in 0..=n {
            let t = a + (b - a) * j as f64 / n as f64;
            let (Ok(pl), Ok(pr)) = (
                model.pose(Side::Left, &gl.at(t)),
                model.pose(Side::Right, &gr.at(t)),
            ) else {
                continue;
            };
            let c = model.boom_to_boom(&pl, &pr);
            if c.distance_mm < c.margin_mm - 1e-6 {
                fail(
                    None,
                    format!(
                        "at {t:.2} s the left boom ({}) and the right boom ({}) are too close: {c}",
                        gl.what, gr.what
                    ),
                );
                reported += 1;
                break;
            }
        }
        if reported >= 10 {
            return;
        }
    }
}
