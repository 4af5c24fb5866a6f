//! Motion stage of the plan: each boom's moves between consecutive holes (and from its start
//! configuration) checked by dense joint-space sampling against rock, carriage and the other
//! boom's configurations drilled meanwhile. Clashes are reported, not resolved.

use super::clearance::{ClearanceModel, PosedBoom};
use super::pipeline::{PlanError, PlanRequest};
use super::sequence::Schedule;
use super::targets::Target;
use crate::rig::Side;

/// A move that comes closer than a margin.
pub(crate) struct MotionClash {
    /// The message for the plan.
    pub(crate) text: String,
}

/// Moves between consecutive holes (and from the start) checked against rock, carriage and
/// the other boom's configurations drilled meanwhile.
pub(crate) fn motion_clashes(
    model: &ClearanceModel,
    req: &PlanRequest,
    schedule: &Schedule,
    targets: &[[Target; 2]],
    step_mm: f64,
) -> Result<Vec<MotionClash>, PlanError> {
    let mut clashes = Vec::new();
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let mut mine: Vec<_> = schedule.holes.iter().filter(|h| h.boom == side).collect();
        mine.sort_by_key(|h| h.order);
        let mut from = req.park[k];
        let mut from_end = 0.0;
        let mut from_hole: Option<usize> = None;
        for h in mine {
            let Ok(to) = targets[h.hole][k] else { continue };
            let name =
                |o: Option<usize>| o.map_or("start".to_string(), |i| schedule_id(schedule, i));
            // Rock and carriage first, then each of the other boom's holes drilled meanwhile.
            let mut checks: Vec<(Option<usize>, Option<PosedBoom>)> = vec![(None, None)];
            for o in schedule
                .holes
                .iter()
                .filter(|o| o.boom != side && o.start_s < h.start_s && o.end_s > from_end)
            {
                if let Ok(q) = &targets[o.hole][1 - k] {
                    checks.push((Some(o.hole), Some(model.pose(side.other(), q)?)));
                }
            }
            for (_, posed) in &checks {
                let m = model.motion(side, &from, &to, posed.as_ref(), step_mm)?;
                if !m.is_clear() {
                    let c = m.clash.map_or(m.worst.1, |c| c.1);
                    let text = format!("{side} boom moving {} -> {}: {c}", name(from_hole), h.id);
                    clashes.push(MotionClash { text });
                    break;
                }
            }
            from = to;
            from_end = h.end_s;
            from_hole = Some(h.hole);
        }
    }
    Ok(clashes)
}

fn schedule_id(schedule: &Schedule, hole: usize) -> String {
    schedule
        .holes
        .iter()
        .find(|h| h.hole == hole)
        .map_or_else(|| format!("#{hole}"), |h| h.id.clone())
}
