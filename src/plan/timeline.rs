//! Timeline stage of the plan: for the orders the search chose, find which activities of
//! the two booms may not overlap — standing at a hole or at park, and moving between them —
//! and time the round so that they never do ([`crate::plan::sequence::safe`]).
//!
//! Which pairs conflict:
//! - stay against stay: the boom-to-boom conflicts of the clearance stage (exact);
//! - a park against a stay: the distance between the two configurations (exact);
//! - a transit against a stay or a park: pruned when the transit's swept boxes are a margin
//!   away from the other configuration's boxes (a proof of clearance), else checked by the
//!   certified conservative sampling of [`ClearanceModel::motion_vs_boom`];
//! - a transit against a transit: pruned the same way, else a conflict. This is
//!   conservative (the two moves might not come close at the times they would overlap),
//!   and cheap: a move lasts seconds, so keeping two moves apart in time costs little.
//!
//! **Parks are not enforced.** A boom stands at park (its stow joints, or the laser
//! alignment by default) before its first move and after its last; the final park never
//! ends, so a conflict with it could only be met by serialising the round, and with the
//! default park (the alignment, bit on the face) such conflicts are common. They are
//! counted and, where the times overlap them, reported as warnings; moves to and from park
//! are enforced like every other move. A transit's clearance to rock and carriage cannot be
//! fixed by timing either; the motion stage checks and reports it.

use std::borrow::Cow;
use std::collections::HashSet;

use rayon::prelude::*;

use super::clearance::{BoomBoxes, ClearanceModel, PosedBoom};
use super::pairs::Posed;
use super::pipeline::{PlanError, PlanRequest};
use super::sequence::events::{Activity, ActivityConflict, BoomChain};
use super::sequence::safe::{SafeInput, SafeOutcome, SafeTimes, TimelineProblem, safe_timing};
use super::sequence::{Conflict, Instance, Schedule};
use super::targets::Target;
use crate::rig::{JointVector, Side};

/// Flip evaluations of the timeline's improvement at most.
const MAX_FLIPS: usize = 2000;

/// How many conflicts of each kind the orders have.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ConflictCounts {
    /// Stay against stay.
    pub stay_stay: usize,
    /// A park against a stay or a transit.
    pub park: usize,
    /// A transit against a stay.
    pub transit_stay: usize,
    /// A transit against a transit.
    pub transit_transit: usize,
}

impl ConflictCounts {
    /// All of them.
    pub fn total(&self) -> usize {
        self.stay_stay + self.park + self.transit_stay + self.transit_transit
    }
}

/// The safe timeline of the chosen orders.
#[derive(Debug, Clone)]
pub struct Timeline {
    /// Hole indices in order, per boom.
    pub orders: [Vec<usize>; 2],
    /// The chains that were timed.
    pub chains: [BoomChain; 2],
    /// The conflicts between activities.
    pub conflicts: Vec<ActivityConflict>,
    /// Counts by kind.
    pub counts: ConflictCounts,
    /// Park conflicts that the times do not keep apart (not enforced), as sentences.
    pub park_warnings: Vec<String>,
    /// Times and orientation.
    pub safe: SafeTimes,
    /// The flip limit used.
    pub max_flips: usize,
}

impl Timeline {
    /// The timed problem as data, for `--dump-problem`.
    pub fn problem(&self) -> TimelineProblem {
        TimelineProblem {
            chains: self.chains.clone(),
            conflicts: self.conflicts.clone(),
            max_flips: self.max_flips,
        }
    }
}

/// One activity's configuration: standing, or moving from → to; with its boxes.
enum Where<'a> {
    Still(Box<Cow<'a, PosedBoom>>),
    Moving(JointVector, JointVector),
}

struct Place<'a> {
    at: Where<'a>,
    boxes: BoomBoxes,
}

impl<'a> Place<'a> {
    fn still(p: std::borrow::Cow<'a, PosedBoom>) -> Place<'a> {
        let boxes = BoomBoxes::of(&p);
        Place {
            at: Where::Still(Box::new(p)),
            boxes,
        }
    }
}

/// Builds the chains, finds the conflicts and times them.
pub(crate) fn safe_timeline(
    model: &ClearanceModel,
    req: &PlanRequest,
    instance: &Instance,
    schedule: &Schedule,
    targets: &[[Target; 2]],
    posed: &Posed,
) -> Result<Result<Timeline, String>, PlanError> {
    let orders = schedule.sequence.orders.clone();
    let step = req.settings.motion_step_mm;
    let mut chains = Vec::with_capacity(2);
    let mut places: Vec<Vec<Place>> = Vec::with_capacity(2);
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let order = &orders[k];
        let moves = &instance.moves[k];
        let q = |i: usize| -> Result<JointVector, PlanError> {
            targets[order[i]][k]
                .as_ref()
                .map(|q| *q)
                .map_err(|e| PlanError::Internal(format!("scheduled hole without a target: {e}")))
        };
        let m = order.len();
        let chain = BoomChain {
            drill_s: order
                .iter()
                .map(|&h| instance.holes[h].drill_s[k].unwrap_or(0.0))
                .collect(),
            transit_s: if m == 0 {
                Vec::new()
            } else {
                (0..=m)
                    .map(|i| match i {
                        0 => moves.park_s[order[0]],
                        i if i == m => moves.park_s[order[m - 1]],
                        i => moves.between_s[order[i - 1]][order[i]],
                    })
                    .collect()
            },
        };
        let park = model.pose(side, &req.park[k])?;
        let mut row = Vec::with_capacity(chain.activities());
        for j in 0..chain.activities() {
            row.push(match chain.activity(j) {
                Activity::Park => Place::still(Cow::Owned(park.clone())),
                Activity::Stay(i) => match &posed[order[i]][k] {
                    Some((p, _)) => Place::still(Cow::Borrowed(p)),
                    None => Place::still(Cow::Owned(model.pose(side, &q(i)?)?)),
                },
                Activity::Transit(i) => {
                    let from = if i == 0 { req.park[k] } else { q(i - 1)? };
                    let to = if i == m { req.park[k] } else { q(i)? };
                    let boxes = model.swept_boxes(side, &from, &to, step)?;
                    Place {
                        at: Where::Moving(from, to),
                        boxes,
                    }
                }
            });
        }
        chains.push(chain);
        places.push(row);
    }
    let stay_conflicts: HashSet<Conflict> = instance.conflicts.iter().copied().collect();
    let (conflicts, park_conflicts, counts) =
        find_conflicts(model, &places, &chains, &orders, &stay_conflicts, step)?;
    let [left, right]: [BoomChain; 2] = chains
        .try_into()
        .map_err(|_| PlanError::Internal("two chains".into()))?;
    let chains = [left, right];
    let max_flips = req.settings.search.max_nodes.min(MAX_FLIPS);
    let inp = SafeInput {
        chains: chains.clone(),
        conflicts: &conflicts,
        max_flips,
    };
    Ok(match safe_timing(&inp) {
        SafeOutcome::Timed(safe) => Ok(Timeline {
            park_warnings: park_warnings(&chains, &orders, instance, &park_conflicts, &safe),
            orders,
            chains,
            conflicts,
            counts,
            safe: *safe,
            max_flips,
        }),
        SafeOutcome::Unresolved { conflict, reason } => {
            let name = |k: usize, j: usize| activity_name(&chains[k], &orders[k], instance, j);
            let what = conflicts.get(conflict).map_or_else(String::new, |c| {
                format!(
                    "left boom {} against right boom {}: ",
                    name(0, c.left),
                    name(1, c.right)
                )
            });
            Err(format!("no safe timing: {what}{reason}"))
        }
    })
}

/// The park conflicts that `safe`'s times let overlap.
fn park_warnings(
    chains: &[BoomChain; 2],
    orders: &[Vec<usize>; 2],
    instance: &Instance,
    parks: &[ActivityConflict],
    safe: &SafeTimes,
) -> Vec<String> {
    use super::sequence::events::span;
    parks
        .iter()
        .filter(|c| {
            let (l, r) = (span(&safe.times[0], c.left), span(&safe.times[1], c.right));
            l.0 < r.1 && r.0 < l.1
        })
        .map(|c| {
            let (l, r) = (span(&safe.times[0], c.left), span(&safe.times[1], c.right));
            format!(
                "from {:.1} s to {:.1} s the left boom {} comes within the margin of the right \
                 boom {}: give the rig file stow joints clear of the other boom's work",
                l.0.max(r.0),
                l.1.min(r.1),
                activity_name(&chains[0], &orders[0], instance, c.left),
                activity_name(&chains[1], &orders[1], instance, c.right)
            )
        })
        .collect()
}

/// A readable name for activity `j` of a chain.
pub(crate) fn activity_name(
    chain: &BoomChain,
    order: &[usize],
    instance: &Instance,
    j: usize,
) -> String {
    let id = |i: usize| instance.holes[order[i]].id.clone();
    match chain.activity(j) {
        Activity::Park => "at park".to_string(),
        Activity::Stay(i) => format!("at {}", id(i)),
        Activity::Transit(0) => format!("moving park -> {}", id(0)),
        Activity::Transit(i) if i == order.len() => format!("moving {} -> park", id(i - 1)),
        Activity::Transit(i) => format!("moving {} -> {}", id(i - 1), id(i)),
    }
}

fn find_conflicts(
    model: &ClearanceModel,
    places: &[Vec<Place>],
    chains: &[BoomChain],
    orders: &[Vec<usize>; 2],
    stay_conflicts: &HashSet<Conflict>,
    step: f64,
) -> Result<(Vec<ActivityConflict>, Vec<ActivityConflict>, ConflictCounts), PlanError> {
    let pairs: Vec<(usize, usize)> = (0..places[0].len())
        .flat_map(|a| (0..places[1].len()).map(move |b| (a, b)))
        .collect();
    let found: Vec<Option<(ActivityConflict, u8)>> = pairs
        .par_iter()
        .map(
            |&(a, b)| -> Result<Option<(ActivityConflict, u8)>, PlanError> {
                let c = ActivityConflict { left: a, right: b };
                let kind = match (chains[0].activity(a), chains[1].activity(b)) {
                    (Activity::Stay(i), Activity::Stay(j)) => {
                        let pair = Conflict {
                            left: orders[0][i],
                            right: orders[1][j],
                        };
                        return Ok(stay_conflicts.contains(&pair).then_some((c, 0)));
                    }
                    (Activity::Transit(_), Activity::Transit(_)) => 3,
                    (Activity::Transit(_), _) | (_, Activity::Transit(_)) => 2,
                    _ => 1,
                };
                let (pa, pb) = (&places[0][a], &places[1][b]);
                if model.boxes_apart(&pa.boxes, &pb.boxes) {
                    return Ok(None);
                }
                let clash = match (&pa.at, &pb.at) {
                    (Where::Moving(..), Where::Moving(..)) => true,
                    (Where::Moving(f, t), Where::Still(o)) => {
                        !model.motion_vs_boom(Side::Left, f, t, o, step)?.is_clear()
                    }
                    (Where::Still(o), Where::Moving(f, t)) => {
                        !model.motion_vs_boom(Side::Right, f, t, o, step)?.is_clear()
                    }
                    (Where::Still(x), Where::Still(y)) => !model.boom_to_boom(x, y).is_clear(),
                };
                // A park's kind wins over a transit's for the counts.
                let parks = matches!(chains[0].activity(a), Activity::Park)
                    || matches!(chains[1].activity(b), Activity::Park);
                Ok(clash.then_some((c, if parks { 1 } else { kind })))
            },
        )
        .collect::<Result<_, _>>()?;
    let mut counts = ConflictCounts::default();
    let mut out = Vec::new();
    let mut parks = Vec::new();
    for (c, kind) in found.into_iter().flatten() {
        match kind {
            0 => counts.stay_stay += 1,
            1 => {
                // Not enforced (see the module docs): reported instead.
                counts.park += 1;
                parks.push(c);
                continue;
            }
            2 => counts.transit_stay += 1,
            _ => counts.transit_transit += 1,
        }
        out.push(c);
    }
    Ok((out, parks, counts))
}
