//! The schedule as reported: per-hole times, per-boom use, bound and gap, conflicts, holes no
//! boom reaches, and the Clarabel cross-check. Serialisable for `--json` and the plan file.

use serde::{Deserialize, Serialize};

use super::bound::LowerBound;
use super::longest_path::Times;
use super::lp::LpTiming;
use super::model::{BOOMS, Instance, Problem};
use super::order::{Placement, Sequence, active_conflicts};
use super::orient::OrientMethod;
use super::search::SearchStats;
use crate::rig::Side;

/// One scheduled hole.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduledHole {
    /// Index in the instance.
    pub hole: usize,
    /// Id in the pattern.
    pub id: String,
    /// The boom that drills it.
    pub boom: Side,
    /// Position in that boom's order, from 0.
    pub order: usize,
    /// Start of drilling (after the move and settling), s.
    pub start_s: f64,
    /// End of drilling, s.
    pub end_s: f64,
}

/// How one boom spends the round, s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoomUse {
    /// Holes drilled.
    pub holes: usize,
    /// Time drilling.
    pub drill_s: f64,
    /// Time moving (including settling), park move included.
    pub move_s: f64,
    /// Time waiting for the other boom.
    pub wait_s: f64,
    /// End of its last hole.
    pub finish_s: f64,
    /// drill_s ÷ makespan (0 for an empty round).
    pub utilisation: f64,
}

/// A hole no boom can reach, with the reasons the instance gave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnreachableHole {
    /// Index in the instance.
    pub hole: usize,
    /// Id in the pattern.
    pub id: String,
    /// Why (from IK and clearance).
    pub reasons: Vec<String>,
}

/// Clarabel's timing LP against the longest-path times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LpCheck {
    /// Clarabel's status.
    pub status: String,
    /// The LP's makespan, s.
    pub makespan_s: f64,
    /// max over holes of |LP start − longest-path start|, s.
    pub max_start_diff_s: f64,
    /// Interior-point iterations.
    pub iterations: u32,
}

/// How the search went.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchReport {
    /// Makespan of the constructive solution, s.
    pub constructive_s: f64,
    /// After the local search over orders, s.
    pub local_search_s: f64,
    /// Passes, candidates decoded and moves kept by the local search.
    pub passes: usize,
    /// Candidates decoded.
    pub evaluations: usize,
    /// Moves kept.
    pub accepted: usize,
    /// How conflict orientations were chosen (`None` if nothing was active).
    pub orientation: Option<OrientMethod>,
}

/// A timed, feasible schedule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// End of the last hole, s.
    pub makespan_s: f64,
    /// Bounds over every sequence.
    pub lower_bound: LowerBound,
    /// (makespan − bound) ÷ bound (0 when both are 0).
    pub gap: f64,
    /// The makespan of the same orders with conflicts ignored, s: the difference is the
    /// price of keeping the booms apart.
    pub without_conflicts_s: f64,
    /// Scheduled holes, left boom first, each in order.
    pub holes: Vec<ScheduledHole>,
    /// Left and right boom.
    pub booms: [BoomUse; BOOMS],
    /// Conflicts active in this assignment, each resolved by an orientation.
    pub conflicts_resolved: usize,
    /// Of those, how many bind (the second hole waits exactly for the first).
    pub conflicts_binding: usize,
    /// Holes no boom can reach.
    pub unreachable: Vec<UnreachableHole>,
    /// The Clarabel cross-check (`None` when the solve skipped it).
    pub lp: Option<LpCheck>,
    /// Search statistics (`None` for a replayed sequence).
    pub search: Option<SearchReport>,
    /// The sequence, for replay.
    pub sequence: Sequence,
}

/// Everything [`build`] needs.
pub struct Parts<'a> {
    /// The instance.
    pub instance: &'a Instance,
    /// Its validated form.
    pub problem: &'a Problem,
    /// The sequence.
    pub sequence: Sequence,
    /// Its placement.
    pub at: &'a Placement,
    /// Its exact times.
    pub times: &'a Times,
    /// Bound.
    pub lower_bound: LowerBound,
    /// The LP, if solved.
    pub lp: Option<&'a LpTiming>,
    /// Search statistics, if searched.
    pub search: Option<(f64, f64, SearchStats, Option<OrientMethod>)>,
}

/// Assembles the report.
pub fn build(parts: Parts) -> Schedule {
    let Parts {
        instance,
        problem: p,
        sequence,
        at,
        times,
        lower_bound,
        lp,
        search,
    } = parts;
    let ms = times.makespan_s;
    let mut holes = Vec::new();
    let mut booms = [BoomUse {
        holes: 0,
        drill_s: 0.0,
        move_s: 0.0,
        wait_s: 0.0,
        finish_s: 0.0,
        utilisation: 0.0,
    }; BOOMS];
    for (k, order) in sequence.orders.iter().enumerate() {
        let mut free_s = 0.0;
        for (i, &h) in order.iter().enumerate() {
            let prev = i.checked_sub(1).map(|j| order[j]);
            let move_s = p.move_s(k, prev, h);
            let (start_s, end_s) = (times.start_s[h], times.start_s[h] + p.drill_s[k][h]);
            let u = &mut booms[k];
            u.holes += 1;
            u.drill_s += p.drill_s[k][h];
            u.move_s += move_s;
            u.wait_s += start_s - free_s - move_s;
            free_s = end_s;
            let boom = if k == 0 { Side::Left } else { Side::Right };
            holes.push(ScheduledHole {
                hole: h,
                id: instance.holes[h].id.clone(),
                boom,
                order: i,
                start_s,
                end_s,
            });
        }
        booms[k].finish_s = times.finish_s[k];
        booms[k].utilisation = if ms > 0.0 { booms[k].drill_s / ms } else { 0.0 };
    }
    let active = active_conflicts(p, at);
    let binding = active
        .iter()
        .filter(|&&c| {
            let conflict = p.conflicts[c];
            let (first, k, second) = if sequence.left_first[c] {
                (conflict.left, 0, conflict.right)
            } else {
                (conflict.right, 1, conflict.left)
            };
            (times.start_s[second] - times.start_s[first] - p.drill_s[k][first]).abs() <= 1e-9
        })
        .count();
    let unreachable = (0..p.n)
        .filter(|&h| !p.reaches(0, h) && !p.reaches(1, h))
        .map(|h| UnreachableHole {
            hole: h,
            id: instance.holes[h].id.clone(),
            reasons: instance.holes[h].reasons.clone(),
        })
        .collect();
    let without_conflicts_s = (0..BOOMS)
        .map(|k| booms[k].drill_s + booms[k].move_s)
        .fold(0.0, f64::max);
    let lb = lower_bound.best_s;
    let gap = if lb > 0.0 { (ms - lb) / lb } else { 0.0 };
    let lp = lp.map(|lp| LpCheck {
        status: lp.status.clone(),
        makespan_s: lp.makespan_s,
        max_start_diff_s: (0..p.n)
            .filter(|&h| at[h].is_some())
            .map(|h| (lp.start_s[h] - times.start_s[h]).abs())
            .fold(0.0, f64::max),
        iterations: lp.iterations,
    });
    let search = search.map(
        |(constructive_s, local_search_s, stats, orientation)| SearchReport {
            constructive_s,
            local_search_s,
            passes: stats.passes,
            evaluations: stats.evaluations,
            accepted: stats.accepted,
            orientation,
        },
    );
    Schedule {
        makespan_s: ms,
        lower_bound,
        gap,
        without_conflicts_s,
        holes,
        booms,
        conflicts_resolved: active.len(),
        conflicts_binding: binding,
        unreachable,
        lp,
        search,
        sequence,
    }
}
