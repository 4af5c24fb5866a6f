//! Clearance stage of the plan: every reachable (hole, boom) configuration posed and checked
//! against rock and carriage (re-solved with the feed turned when too close), and every
//! (left hole, right hole) pair measured boom to boom; pairs closer than the margin become
//! the sequencer's conflicts. `clearance_stage` is the whole stage, with the pairs that
//! the other boom's park rules out (`plan::park_blocked`, `plan::parked_only`).

use super::clearance::{ClearanceModel, PosedBoom};
use super::collars::PlacedHole;
use super::error::PlanError;
use super::park_blocked::{Parks, rule_out_park_blocked};
use super::parked_only::rule_out_parked_only;
use super::request::PlanRequest;
use super::sequence::Conflict;
use super::targets::{Target, alternative_preferences, hole_task, needs_diagnosis, solve_target};
use crate::ik::IkOptions;
use crate::rig::{JointVector, Side};

/// A posed configuration and its clearance to rock and carriage, per (hole, boom).
pub(crate) type Posed = Vec<[Option<(PosedBoom, f64)>; 2]>;

/// The clearance stage: [`static_clearance`], then [`conflicts`], then the pairs that no
/// timing can drill because of where the other boom can stand, with the booms parked at
/// `park` ([`rule_out_park_blocked`], [`rule_out_parked_only`]). Every caller that must
/// agree with the plan about which holes a boom can drill runs this.
pub(crate) fn clearance_stage(
    model: &ClearanceModel,
    req: &PlanRequest,
    holes: &[PlacedHole],
    ik: &IkOptions,
    park: &[JointVector; 2],
    targets: &mut [[Target; 2]],
) -> Result<(Posed, Vec<Conflict>, PairTable), PlanError> {
    let mut posed = static_clearance(model, req, holes, ik, targets)?;
    let (mut found, pairs) = conflicts(model, &posed);
    let parks = Parks::new(model, park, &posed)?;
    rule_out_park_blocked(&parks, &mut posed, targets, &pairs.slack_mm, &mut found);
    rule_out_parked_only(
        model,
        &parks,
        req.settings.motion_step_mm,
        &mut posed,
        targets,
        &pairs.slack_mm,
        &mut found,
    )?;
    Ok((posed, found, pairs))
}

/// Poses every reachable (hole, boom) pair. A configuration too close to rock or carriage
/// is re-solved with the feed turned to other sides of the hole
/// ([`alternative_preferences`]); if none clears, the pair becomes unreachable with the
/// clearance as its reason.
pub(crate) fn static_clearance(
    model: &ClearanceModel,
    req: &PlanRequest,
    holes: &[PlacedHole],
    ik: &IkOptions,
    targets: &mut [[Target; 2]],
) -> Result<Posed, PlanError> {
    use rayon::prelude::*;
    let alternatives = Side::BOTH.map(|side| alternative_preferences(req.rig, side));
    // Holes in parallel, each touching only its own pair of targets; collected in order.
    targets
        .par_iter_mut()
        .enumerate()
        .map(|(h, pair)| hole_clearance(model, req, &holes[h], ik, &alternatives, pair))
        .collect()
}

/// [`static_clearance`] for one hole.
fn hole_clearance(
    model: &ClearanceModel,
    req: &PlanRequest,
    hole: &PlacedHole,
    ik: &IkOptions,
    alternatives: &[Vec<JointVector>; 2],
    pair: &mut [Target; 2],
) -> Result<[Option<(PosedBoom, f64)>; 2], PlanError> {
    let mut row: [Option<(PosedBoom, f64)>; 2] = [None, None];
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let Ok(q) = pair[k] else { continue };
        let p = model.pose(side, &q)?;
        let c = model.worst(&p, None);
        if c.is_clear() {
            row[k] = Some((p, c.distance_mm));
            continue;
        }
        let task = hole_task(req.rig, &req.carriage_in_face, hole, side);
        let mut found = None;
        for pref in &alternatives[k] {
            if let Ok(q2) = solve_target(req.rig, side, &task, Some(pref), ik) {
                let p2 = model.pose(side, &q2)?;
                let c2 = model.worst(&p2, None);
                if c2.is_clear() {
                    found = Some((q2, p2, c2.distance_mm));
                    break;
                }
            }
        }
        match found {
            Some((q2, p2, d)) => {
                pair[k] = Ok(q2);
                row[k] = Some((p2, d));
            }
            None => pair[k] = Err(format!("{side} boom: too close, {c}")),
        }
    }
    // If neither boom can drill the hole now, explain the one that was not diagnosed.
    if pair.iter().all(|t| t.is_err()) {
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            if needs_diagnosis(&pair[k]) {
                pair[k] = solve_target(
                    req.rig,
                    side,
                    &hole_task(req.rig, &req.carriage_in_face, hole, side),
                    None,
                    ik,
                );
            }
        }
    }
    Ok(row)
}

/// Every (left hole, right hole) pair measured: `slack_mm[l][r]` the least boom-to-boom
/// distance less its margin (infinite where a boom has no configuration).
pub(crate) struct PairTable {
    pub slack_mm: Vec<Vec<f64>>,
}

/// Boom-to-boom distances of every (left hole, right hole) pair, and the pairs closer than
/// the margin.
pub(crate) fn conflicts(model: &ClearanceModel, posed: &Posed) -> (Vec<Conflict>, PairTable) {
    use rayon::prelude::*;
    let n = posed.len();
    // One row per left hole, in parallel; rows come back in order, so the result does not
    // depend on the thread count.
    let rows: Vec<Vec<f64>> = (0..n)
        .into_par_iter()
        .map(|a| {
            let mut row = vec![f64::INFINITY; n];
            let Some((pl, _)) = &posed[a][0] else {
                return row;
            };
            for (b, cell) in row.iter_mut().enumerate() {
                if a == b {
                    continue;
                }
                if let Some((pr, _)) = &posed[b][1] {
                    let c = model.boom_to_boom(pl, pr);
                    *cell = c.slack_mm();
                }
            }
            row
        })
        .collect();
    let mut out = Vec::new();
    for (a, row) in rows.iter().enumerate() {
        for (b, &slack) in row.iter().enumerate() {
            if slack < 0.0 {
                out.push(Conflict { left: a, right: b });
            }
        }
    }
    (out, PairTable { slack_mm: rows })
}
