//! The schedule of a scenario plan: the nominal plan's sequence re-timed on the scenario's
//! drill and move times and conflicts, with `plan::sequence::evaluate`, instead of a search.
//!
//! Orders: each boom keeps the nominal order of the holes it still drills; a hole whose
//! nominal boom lost it, or that the nominal plan left out, goes to the end of the order of
//! the boom the scenario plan gave it (in hole order). Holes no boom can drill are dropped.
//! Orientation: a conflict the nominal plan also had keeps its nominal orientation; a new one
//! is oriented the way the decoder's time merge meets it (`sequence::decode`). If that mix
//! makes holes wait for each other in a circle, every conflict takes the decoder's
//! orientation, which is always acyclic.
//!
//! The instance carries only the moves the sequence makes (park to each boom's first hole,
//! each hole to the next); the others are 0, so its lower bound and gap mean nothing and are
//! not reported.

use super::nominal::NominalPlan;
use super::replan::{Assigned, ReplanError};
use crate::plan::collars::PlacedHole;
use crate::plan::sequence::decode::Decoder;
use crate::plan::sequence::model::Problem;
use crate::plan::sequence::{
    BoomMoves, Conflict, HoleTimes, Instance, Outcome, Schedule, ScheduleError, Sequence,
    TimingSettings, evaluate,
};
use crate::rig::{JointVector, Rig, Side};

/// A re-timed schedule.
#[derive(Debug, Clone)]
pub struct Retimed {
    /// The schedule (start and end of every drilled hole, makespan).
    pub schedule: Schedule,
    /// The conflicts between the holes the booms were given (all active).
    pub conflicts: Vec<Conflict>,
    /// Whether the nominal orientation made a cycle and the decoder's was used.
    pub reoriented: bool,
}

/// Re-times the nominal sequence for `assigned`.
#[allow(clippy::too_many_arguments)]
pub fn retime(
    rig: &Rig,
    timing: &TimingSettings,
    nominal: &NominalPlan,
    holes: &[PlacedHole],
    lengths_mm: &[f64],
    assigned: &[Option<Assigned>],
    park: &[JointVector; 2],
    conflicts: Vec<Conflict>,
) -> Result<Retimed, ReplanError> {
    let n = holes.len();
    let side_of = |h: usize| assigned[h].as_ref().map(|a| a.side);
    let mut orders: [Vec<usize>; 2] = std::array::from_fn(|k| {
        nominal.sequence.orders[k]
            .iter()
            .copied()
            .filter(|&h| side_of(h) == Some(Side::BOTH[k]))
            .collect()
    });
    for (h, a) in assigned.iter().enumerate() {
        if let Some(a) = a {
            let k = usize::from(a.side == Side::Right);
            if !orders[k].contains(&h) {
                orders[k].push(h);
            }
        }
    }
    let mut hole_times = Vec::with_capacity(n);
    for (h, hole) in holes.iter().enumerate() {
        let drill = timing.drill_s(lengths_mm[h])?;
        let reasons = match side_of(h) {
            Some(_) => Vec::new(),
            None => vec!["no boom can drill it from the estimated pose".to_string()],
        };
        hole_times.push(HoleTimes {
            id: hole.id.clone(),
            drill_s: std::array::from_fn(|k| (side_of(h) == Some(Side::BOTH[k])).then_some(drill)),
            reasons,
        });
    }
    let mut moves = Vec::with_capacity(2);
    for (k, order) in orders.iter().enumerate() {
        let boom = rig.boom(Side::BOTH[k]);
        let q = |h: usize| assigned[h].as_ref().map(|a| a.joints);
        let mut park_s = vec![0.0; n];
        let mut between_s = vec![vec![0.0; n]; n];
        let mut prev: Option<(usize, JointVector)> = None;
        for &h in order {
            let Some(qh) = q(h) else { continue };
            match prev {
                None => park_s[h] = timing.move_s(boom, &park[k], &qh)?,
                Some((p, qp)) => between_s[p][h] = timing.move_s(boom, &qp, &qh)?,
            }
            prev = Some((h, qh));
        }
        moves.push(BoomMoves { park_s, between_s });
    }
    let [left, right]: [BoomMoves; 2] = moves
        .try_into()
        .map_err(|_| ScheduleError::Internal("two booms".into()))?;
    let instance = Instance {
        holes: hole_times,
        moves: [left, right],
        conflicts,
    };
    let problem = Problem::new(&instance).map_err(ScheduleError::from)?;
    let mut decoder = Decoder::new(n);
    decoder.run(&problem, &orders);
    let decoded = decoder.left_first(&problem);
    let mixed = instance
        .conflicts
        .iter()
        .zip(&decoded)
        .map(|(c, &d)| {
            nominal
                .left_first
                .get(&(c.left, c.right))
                .copied()
                .unwrap_or(d)
        })
        .collect();
    let mut sequence = Sequence {
        orders,
        left_first: mixed,
    };
    let mut reoriented = false;
    let schedule = match evaluate(&instance, &sequence, false)? {
        Outcome::Scheduled(s) => *s,
        Outcome::Infeasible { .. } => {
            reoriented = true;
            sequence.left_first = decoded;
            match evaluate(&instance, &sequence, false)? {
                Outcome::Scheduled(s) => *s,
                Outcome::Infeasible { reason, .. } => {
                    return Err(ScheduleError::Internal(format!(
                        "the decoder's orientation has a cycle (a bug): {reason}"
                    ))
                    .into());
                }
            }
        }
    };
    Ok(Retimed {
        schedule,
        conflicts: instance.conflicts,
        reoriented,
    })
}
