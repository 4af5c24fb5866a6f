//! Boom-to-boom conflicts of a scenario plan, with most pairs cleared by a bound from the
//! nominal plan instead of a distance query.
//!
//! A conflict is a hole `a` on the left boom and a hole `b` on the right whose configurations
//! come closer than the boom-to-boom margin. Only the pairs the scenario's assignment makes
//! possible are examined (left-assigned × right-assigned), which are the only ones the
//! re-timed sequence can make active.
//!
//! **Why the pruning is conservative.** Both booms' solids live in the carriage frame {C},
//! so a pair's slack σ(q_L, q_R) = min over solid pairs (distance − margin) depends on the
//! joints alone, not on the carriage pose. For convex solids the signed distance (gap, or
//! minus the penetration depth) is max over unit u of (−h_A(u) − h_B(−u)), h the support
//! function; if every point of A moves by at most δ_A, h_A changes by at most δ_A, so the
//! signed distance (and with it σ) changes by at most δ_A + δ_B. Along the straight joint
//! path from the nominal q⁰ to the scenario's q no point of a boom's solids moves further
//! than M = Σ_i R_i |q_i − q⁰_i| ([`MotionBound::travel_mm`], the bound the motion check
//! rests on). Hence σ(q_L, q_R) ≥ σ(q⁰_L, q⁰_R) − M_L − M_R, and a pair with
//! σ⁰ − M_L − M_R ≥ 0 keeps its margin. Every other pair, and every pair whose hole has no
//! nominal configuration on that boom, goes to a second test: the bounding capsules of the
//! 4 × 4 solid pairs (`Solid::distance_lower_bound`, each a lower bound on that pair's
//! signed distance); if every one is at least the larger of the two boom-to-boom margins,
//! the pair is clear. Only what survives both is measured exactly
//! (`ClearanceModel::boom_to_boom`). No conflict can be missed (and
//! `tests/whatif_plan.rs` compares with a brute force); the what-if also re-measures every
//! pair the schedule drills at the same time, without either bound
//! ([`overlapping_violations`]), as a check.
//!
//! The first bound is free but weak away from the nominal (M is some 7 m per radian of the
//! first joint), so it clears pairs mostly near the nominal scenario; the second is 16
//! segment distances and clears the well-separated pairs elsewhere.

use super::nominal::NominalPlan;
use super::replan::Assigned;
use crate::plan::clearance::{ClearanceModel, PosedBoom};
use crate::plan::sequence::{Conflict, Schedule};
use crate::rig::Side;

/// The conflicts among `assigned`, and how many pairs needed a distance query.
pub fn scenario_conflicts(
    model: &ClearanceModel,
    nominal: &NominalPlan,
    assigned: &[Option<Assigned>],
) -> (Vec<Conflict>, usize) {
    // M per assigned hole: how far its boom's solids may have moved from the nominal.
    let travel = |h: usize, a: &Assigned| -> f64 {
        let k = usize::from(a.side == Side::Right);
        match nominal.joints[h][k] {
            Some(q0) => nominal.bounds[k].travel_mm(&q0, &a.joints),
            None => f64::INFINITY,
        }
    };
    let on = |side: Side| -> Vec<(usize, &Assigned, f64)> {
        assigned
            .iter()
            .enumerate()
            .filter_map(|(h, a)| a.as_ref().filter(|a| a.side == side).map(|a| (h, a)))
            .map(|(h, a)| (h, a, travel(h, a)))
            .collect()
    };
    let (left, right) = (on(Side::Left), on(Side::Right));
    let mut conflicts = Vec::new();
    let mut queries = 0;
    for &(a, la, ml) in &left {
        for &(b, rb, mr) in &right {
            let s0 = nominal.slack_mm[a][b];
            let bound = if s0.is_finite() && ml.is_finite() && mr.is_finite() {
                s0 - ml - mr
            } else {
                f64::NEG_INFINITY
            };
            if bound >= 0.0 || capsules_clear(model, &la.posed, &rb.posed) {
                continue;
            }
            queries += 1;
            if !model.boom_to_boom(&la.posed, &rb.posed).is_clear() {
                conflicts.push(Conflict { left: a, right: b });
            }
        }
    }
    (conflicts, queries)
}

/// Whether the bounding capsules of every solid pair keep the larger boom-to-boom margin.
fn capsules_clear(model: &ClearanceModel, a: &PosedBoom, b: &PosedBoom) -> bool {
    let m = model.margins();
    let margin = m.boom_to_boom_mm.max(m.arm_to_arm_mm);
    a.solids().iter().all(|sa| {
        b.solids()
            .iter()
            .all(|sb| sa.distance_lower_bound(sb) >= margin)
    })
}

/// Pairs the schedule drills at the same time (their drilling intervals overlap) that break
/// the boom-to-boom margin, each measured exactly. The solids are in {C}, so this holds at
/// the true pose as at the estimate; a correct plan has none.
pub fn overlapping_violations(
    model: &ClearanceModel,
    schedule: &Schedule,
    assigned: &[Option<Assigned>],
) -> usize {
    let on = |side: Side| {
        schedule
            .holes
            .iter()
            .filter(move |s| s.boom == side)
            .filter_map(|s| Some((s, assigned[s.hole].as_ref()?)))
    };
    let mut count = 0;
    for (sl, al) in on(Side::Left) {
        for (sr, ar) in on(Side::Right) {
            let overlap = sl.start_s < sr.end_s && sr.start_s < sl.end_s;
            if overlap && !model.boom_to_boom(&al.posed, &ar.posed).is_clear() {
                count += 1;
            }
        }
    }
    count
}
