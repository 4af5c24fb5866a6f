//! What a candidate's round can at best be, before its plan: the first stages of
//! [`crate::plan::pipeline::plan`] run exactly as the plan runs them (joint targets, static
//! clearance, boom-to-boom conflicts, depth compensation, the schedule instance), then the
//! sequencer's own lower bound on the makespan ([`crate::plan::sequence::bound`]).
//!
//! Every (hole, boom) pair the plan could drill is one these stages keep (the plan drops
//! holes later, never adds them), so the holes kept are an upper bound on the holes planned
//! and the round can be blastable only if every cut and relief hole is kept. The bound holds
//! for every assignment, order and timing of those holes at those lengths, so no plan's
//! makespan is below it; it is the plan file's `lower_bound_s` for the same spot.
//!
//! One stage is cheaper than the plan's: the joint targets skip the diagnosis of a hole
//! neither boom reaches (which re-solves it from every seed to explain it). Whether a pair
//! is solved does not depend on that: the plan's first pass is this one
//! ([`crate::plan::targets::joint_targets`]), and the proof it stops at is sound.

use crate::ik::{IkOptions, solve};
use crate::kinematics::Pose;
use crate::locate::Location;
use crate::pattern::Pattern;
use crate::plan::clearance::ClearanceModel;
use crate::plan::collars::PlacedHole;
use crate::plan::collars::place;
use crate::plan::from_readings::{Start, request};
use crate::plan::pairs::clearance_stage;
use crate::plan::pipeline::{
    PlanError, cut_holes_lost, depth_stage, face_plane, ik_options, instance, stow_joints,
};
use crate::plan::sequence::bound::lower_bound;
use crate::plan::sequence::model::Problem;
use crate::plan::targets::{Target, hole_task};
use crate::rig::{Rig, Side};
use crate::site::Site;

/// Why a pair is out of reach in the bound (not diagnosed, unlike the plan's reasons).
pub const OUT_OF_REACH: &str = "out of reach";

/// The plan's joint targets without the diagnosis of holes no boom reaches: the same
/// solves, the same joints where solved.
fn reach(
    rig: &Rig,
    carriage_in_face: &Pose,
    holes: &[PlacedHole],
    opts: &IkOptions,
) -> Vec<[Target; 2]> {
    use rayon::prelude::*;
    let quick = IkOptions {
        prove_out_of_reach: true,
        ..opts.clone()
    };
    let outs: Vec<Target> = (0..2 * holes.len())
        .into_par_iter()
        .map(|j| {
            let side = Side::BOTH[j % 2];
            let task = hole_task(rig, carriage_in_face, &holes[j / 2], side);
            let out = solve(rig.boom(side), &task, None, &quick);
            if out.solved {
                Ok(out.joints)
            } else {
                Err(format!("{side} boom: {OUT_OF_REACH}"))
            }
        })
        .collect();
    outs.chunks_exact(2)
        .map(|pair| [pair[0].clone(), pair[1].clone()])
        .collect()
}

/// The best a candidate's round can be.
#[derive(Debug, Clone, PartialEq)]
pub struct Bound {
    /// Holes some boom can drill: at most this many are planned.
    pub planned_at_most: usize,
    /// Whether every cut and relief hole is among them (and the pattern has a cut): the
    /// round can be blastable only then.
    pub blastable_possible: bool,
    /// The cut and relief holes no boom can drill, with the planner's reasons.
    pub cut_lost: Vec<(String, String)>,
    /// No plan's makespan here is shorter, s.
    pub makespan_at_least_s: f64,
}

/// The bound of `pattern` at `start` (located from `location`), or why the plan would fail
/// already in these stages.
pub fn bound(
    rig: &Rig,
    site: &Site,
    pattern: &Pattern,
    start: &Start,
    location: &Location,
) -> Result<Bound, PlanError> {
    let mut req = request(rig, site, pattern, start, location);
    // As `plan` does: the round starts and ends at the stow joints.
    req.park = stow_joints(rig, req.settings, &req.park);
    let s = req.settings;
    let holes = place(pattern, &req.face);
    let ik = ik_options(s);
    let mut targets = reach(rig, &req.carriage_in_face, &holes, &ik);
    let model = ClearanceModel::new(
        rig,
        &s.clearance,
        &site.profile,
        &face_plane(&req.face),
        &req.carriage_in_face,
    )?;
    let (_, conflicts, _) = clearance_stage(&model, &req, &holes, &ik, &req.park, &mut targets)?;
    let depth = depth_stage(&req, &holes, &targets)?;
    let inst = instance(&req, &holes, &depth.length_mm, &targets, conflicts)?;
    let problem = Problem::new(&inst).map_err(|e| PlanError::Schedule(e.into()))?;
    let reached = |i: usize| targets[i].iter().any(Result::is_ok);
    let cut_lost: Vec<(String, String)> = cut_holes_lost(&holes, &targets)
        .into_iter()
        .map(|u| (u.id, u.reason))
        .collect();
    Ok(Bound {
        planned_at_most: (0..holes.len()).filter(|&i| reached(i)).count(),
        blastable_possible: holes.iter().any(|h| h.kind.is_cut_family()) && cut_lost.is_empty(),
        cut_lost,
        makespan_at_least_s: lower_bound(&problem).best_s,
    })
}
