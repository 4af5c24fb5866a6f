//! The planning pipeline: located pose and pattern in, plan out.
//!
//! collars on the located face → joint targets for every (hole, boom) → static clearance
//! (rock, carriage) and boom-to-boom conflicts (parry3d) → depth compensation over the
//! holes some boom can drill (Clarabel QP) → assignment and sequencing (search around a
//! Clarabel timing LP) → the safe timeline of the chosen orders → motion checks against rock
//! and carriage → the plan file (`record.rs`) → the replay of its whole round, whose
//! clearance report by kind goes into the file. Every stage's input problem is kept so that
//! the binary can dump it for replay.
//!
//! What is guaranteed: every drilling configuration clears rock and carriage; and at no
//! moment — drilling, waiting at a hole, standing at park or moving between them — does one
//! boom come closer to the other than the boom-to-boom margin (moves by certified sampling,
//! see [`super::timeline`]), parks included; no move or park comes within the rock or
//! carriage margin. When any of that fails, or the replay finds any clash, there is no plan
//! ([`PlanError::Unsafe`]): the round cannot be drilled as planned.

mod instance;
mod record;

pub use super::error::PlanError;
pub use super::request::PlanRequest;

use std::time::Instant;

use nalgebra::{Point3, Vector3};

use super::clearance::{ClearanceModel, FacePlane};
use super::collars::{PlacedHole, place};
use super::depth::{
    DepthInput, DepthOutcome, DepthPlan, DepthProblem, HoleInput, assemble, compensate,
};
use super::file::{PlanFile, Unplanned, Warning};
use super::moves::motion_clashes;
use super::pairs::clearance_stage;
use super::replay::{ReplayLimits, Sampling, replay};
use super::rounds::rounds_from_plan;
use super::sequence::safe::TimelineProblem;
use super::sequence::{Instance, Schedule, solve};
use super::settings::PlanningSettings;
use super::targets::{Target, joint_targets};
use super::timeline::{Timeline, safe_timeline};
use crate::face::Face;
use crate::ik::IkOptions;
use crate::rig::{JointVector, Rig, Side};
use crate::site::Site;
pub(crate) use instance::instance;
use record::{FileParts, plan_file};

/// Seconds spent in each stage.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimes {
    /// Depth compensation.
    pub depth_s: f64,
    /// Joint targets (IK).
    pub ik_s: f64,
    /// Static clearance and conflict pairs.
    pub clearance_s: f64,
    /// Assignment and sequencing.
    pub sequence_s: f64,
    /// Safe timeline: activity conflicts and their orientation.
    pub timeline_s: f64,
    /// Motion checks against rock and carriage.
    pub motion_s: f64,
}

/// A plan and the problems it was solved from.
#[derive(Debug, Clone)]
pub struct Planned {
    /// The plan file.
    pub file: PlanFile,
    /// The assembled depth QP (for `--dump-problem`).
    pub depth_problem: DepthProblem,
    /// The schedule instance (for `--dump-problem`).
    pub schedule_instance: Instance,
    /// The timeline problem of the chosen orders (for `--dump-problem`).
    pub timeline_problem: TimelineProblem,
    /// The depth stage's result, over the drilled holes (see `lengths_mm` for the pattern's).
    pub depth: DepthPlan,
    /// Per pattern hole, its compensated length, mm; the design length for a hole no boom
    /// can drill (it was left out of the compensation).
    pub lengths_mm: Vec<f64>,
    /// The search's schedule, which keeps only drilling intervals apart.
    pub schedule: Schedule,
    /// The safe timeline of its orders: what the plan file holds.
    pub timeline: Timeline,
    /// Time per stage.
    pub times: StageTimes,
}

/// The face plane for the clearance model: Z_G − dz_dx·X_G = z0, normal into the rock.
pub fn face_plane(face: &Face) -> FacePlane {
    FacePlane {
        point_in_face: Vector3::new(0.0, 0.0, face.z_at_origin),
        normal_into_rock: Vector3::new(-face.dz_dx, 0.0, 1.0),
    }
}

/// The next face: square to the tunnel, one design advance ahead of the most advanced point
/// of the current face across the profile's width.
pub fn target_z(face: &Face, site: &Site, round_mm: f64) -> f64 {
    let half = site.profile.width() / 2.0;
    face.z_at(half).max(face.z_at(-half)) + round_mm
}

/// Where the booms stand before their first hole and after their last (internal units):
/// the rig file's `planning.stow_deg`, or by default each boom's laser-alignment joints
/// (`alignment`).
pub fn stow_joints(
    rig: &Rig,
    s: &PlanningSettings,
    alignment: &[JointVector; 2],
) -> [JointVector; 2] {
    Side::BOTH.map(|side| {
        let boom = rig.boom(side);
        let k = usize::from(side == Side::Right);
        match &s.stow_deg {
            Some(user) => boom.joints_from_user(&user[k]),
            None => alignment[k],
        }
    })
}

pub(crate) fn depth_input(holes: &[PlacedHole], z_target: f64, s: &PlanningSettings) -> DepthInput {
    DepthInput::with_settings(depth_holes(holes, s), z_target, &s.depth)
}

/// The depth programme's holes for `holes` (what [`depth_input`] adds to them is the
/// neighbour pairs and the weights).
pub(crate) fn depth_holes(holes: &[PlacedHole], s: &PlanningSettings) -> Vec<HoleInput> {
    holes
        .iter()
        .map(|h| HoleInput {
            id: h.id.clone(),
            collar_in_face_mm: Point3::from(h.collar_in_face_mm),
            direction_in_face: h.direction_in_face,
            design_length_mm: h.design_length_mm,
            overdrill_mm: s.depth.overdrill_mm(h.kind.is_cut_family()),
            length_bounds_mm: s.depth.length_bounds_mm(),
        })
        .collect()
}

/// The IK options every hole target is solved with: the default solver inside the joint
/// ranges less the planning margins.
pub(crate) fn ik_options(s: &PlanningSettings) -> IkOptions {
    IkOptions {
        margin_rad: s.ik_margin_deg.to_radians(),
        margin_mm: s.ik_margin_mm,
        ..IkOptions::default()
    }
}

/// The depth stage's result: the QP, its plan, the target plane and, per pattern hole, its
/// compensated length (None for a hole no boom can drill).
pub(crate) struct Depth {
    /// The assembled QP.
    pub problem: DepthProblem,
    /// Its solution over the drilled holes.
    pub plan: DepthPlan,
    /// Z_G of the next face, mm.
    pub z_target_mm: f64,
    /// Per pattern hole, the compensated length, mm.
    pub length_mm: Vec<Option<f64>>,
}

/// Depth compensation over the holes some boom can drill (`targets`): a hole that will never
/// be drilled must not pull its neighbours' bottoms. No drillable hole is
/// [`PlanError::NoneReachable`].
pub(crate) fn depth_stage(
    req: &PlanRequest,
    holes: &[PlacedHole],
    targets: &[[Target; 2]],
) -> Result<Depth, PlanError> {
    let s = req.settings;
    let face = req.face;
    let drilled: Vec<usize> = (0..holes.len())
        .filter(|&i| targets[i].iter().any(Result::is_ok))
        .collect();
    if drilled.is_empty() {
        return Err(PlanError::NoneReachable(
            holes
                .iter()
                .zip(targets)
                .map(|(h, t)| unplanned(h, t.iter().filter_map(|t| t.as_ref().err())))
                .collect(),
        ));
    }
    let z_target = target_z(&face, req.site, req.pattern.round_mm);
    let drilled_holes: Vec<PlacedHole> = drilled.iter().map(|&i| holes[i].clone()).collect();
    let input = depth_input(&drilled_holes, z_target, s);
    let depth_problem = assemble(&input)?;
    let depth = match compensate(&input)? {
        DepthOutcome::Planned(p) => p,
        DepthOutcome::Failed(f) => {
            return Err(PlanError::DepthFailed(format!(
                "{:?}: {}",
                f.status, f.reason
            )));
        }
    };
    let mut length_mm = vec![None; holes.len()];
    for (d, &i) in depth.holes.iter().zip(&drilled) {
        length_mm[i] = Some(d.length_mm);
    }
    Ok(Depth {
        problem: depth_problem,
        plan: depth,
        z_target_mm: z_target,
        length_mm,
    })
}

/// Plans `req`.
pub fn plan(req: &PlanRequest) -> Result<Planned, PlanError> {
    plan_with(req, Sampling::Figures)
}

/// Plans `req`, replaying the round with `sampling`: [`Sampling::Figures`] is [`plan`];
/// [`Sampling::Verdict`] makes the same plan, refused in the same cases, in less time, but
/// the file's clearance report has no figures (for callers that only read the verdict,
/// holes and times, as the what-if does).
pub fn plan_with(req: &PlanRequest, sampling: Sampling) -> Result<Planned, PlanError> {
    // The round starts and ends with both booms at their park joints: the rig file's stow
    // joints if it gives them, else the laser alignment.
    let req = &PlanRequest {
        park: stow_joints(req.rig, req.settings, &req.park),
        warnings: req.warnings.clone(),
        ..*req
    };
    let s = req.settings;
    let mut times = StageTimes::default();
    let face = req.face;
    let holes = place(req.pattern, &face);

    let t = Instant::now();
    let ik = ik_options(s);
    let mut targets = joint_targets(req.rig, &req.carriage_in_face, &holes, &ik);
    times.ik_s = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let model = ClearanceModel::new(
        req.rig,
        &s.clearance,
        &req.site.profile,
        &face_plane(&face),
        &req.carriage_in_face,
    )?;
    let (posed, conflicts, pairs) =
        clearance_stage(&model, req, &holes, &ik, &req.park, &mut targets)?;
    times.clearance_s = t.elapsed().as_secs_f64();
    // A round that cannot be timed safely says so; if it could not be blasted anyway, it
    // says that too, since that is what the user must change first.
    let lost = lost_cut_note(&holes, &targets);
    let unsafe_round = |why: String| PlanError::Unsafe(format!("{why}{lost}"));

    let t = Instant::now();
    let Depth {
        problem: depth_problem,
        plan: depth,
        z_target_mm: z_target,
        length_mm,
    } = depth_stage(req, &holes, &targets)?;
    times.depth_s = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let instance = instance(req, &holes, &length_mm, &targets, conflicts)?;
    let schedule = solve(&instance, &s.search)?;
    times.sequence_s = t.elapsed().as_secs_f64();

    // The chosen orders are timed so that no stay or move of one boom comes closer to the
    // other boom than the margin; moves are then checked against rock and carriage.
    let t = Instant::now();
    let timeline = match safe_timeline(
        &model,
        req,
        &instance,
        &schedule,
        &targets,
        &posed,
        &pairs.slack_mm,
    )? {
        Ok(tl) => tl,
        Err(reason) => return Err(unsafe_round(reason)),
    };
    if !timeline.parks_enforced {
        let w = &timeline.park_warnings;
        let more = match w.len() {
            0..=2 => String::new(),
            n => format!("; and {} more", n - 2),
        };
        return Err(unsafe_round(format!(
            "no timing of the chosen orders keeps a boom standing at park clear of the other boom ({} overlaps): {}{more}",
            w.len(),
            w.iter().take(2).cloned().collect::<Vec<_>>().join("; ")
        )));
    }
    times.timeline_s = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let clashes = motion_clashes(
        &model,
        req,
        &instance,
        &timeline,
        &targets,
        s.motion_step_mm,
    )?;
    times.motion_s = t.elapsed().as_secs_f64();
    // Timing cannot move a boom away from rock or carriage: such a move, or such a park, is
    // a round that cannot be drilled as planned (the replay below would refuse it too).
    if let Some(first) = clashes.first() {
        return Err(unsafe_round(format!(
            "{} moves come within the rock or carriage margin; first: {}",
            clashes.len(),
            first.text
        )));
    }
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let c = model.worst(&model.pose(side, &req.park[k])?, None);
        if !c.is_clear() {
            return Err(unsafe_round(format!(
                "the {side} boom's park is not clear of rock or carriage: {c}"
            )));
        }
    }
    let mut warnings = req.warnings.clone();
    if timeline.counts.park > 0 {
        warnings.push(Warning::new(
            "parks-not-apart",
            format!(
                "{} activities of one boom come within the margin of the other boom standing at park; they are timed while that boom is out at work",
                timeline.counts.park
            ),
        ));
    }

    let mut file = plan_file(
        &FileParts {
            req,
            face: &face,
            z_target_mm: z_target,
            flatness_mm: depth.flatness.max_abs_miss_mm,
            holes: &holes,
            length_mm: &length_mm,
            targets: &targets,
            schedule: &schedule,
            timeline: &timeline,
        },
        warnings,
    );
    // Every moment of the written round replayed, as `check` will: its clearance report by
    // kind goes into the plan, and a clash is a round that cannot be drilled as planned.
    let t = Instant::now();
    let replayed = replay(
        req.rig,
        &model,
        &rounds_from_plan(&file, req.rig),
        &ReplayLimits {
            sampling,
            ..ReplayLimits::default()
        },
    );
    if let Some(first) = replayed.failures.first() {
        return Err(unsafe_round(format!(
            "the replay of the planned round finds {} clashes; first: {first}",
            replayed.failures.len()
        )));
    }
    file.clearance = record::round_report(replayed.report);
    times.motion_s += t.elapsed().as_secs_f64();
    Ok(Planned {
        file,
        depth_problem,
        schedule_instance: instance,
        timeline_problem: timeline.problem(),
        depth,
        lengths_mm: holes
            .iter()
            .zip(&length_mm)
            .map(|(h, l)| l.unwrap_or(h.design_length_mm))
            .collect(),
        schedule,
        timeline,
        times,
    })
}

/// What a refusal adds when cut or relief holes cannot be drilled by either boom: their ids
/// and, for the first few, why; empty when every one can be.
fn lost_cut_note(holes: &[PlacedHole], targets: &[[Target; 2]]) -> String {
    let lost = cut_holes_lost(holes, targets);
    if lost.is_empty() {
        return String::new();
    }
    const SHOWN: usize = 2;
    let ids: Vec<&str> = lost.iter().map(|u| u.id.as_str()).collect();
    let why: Vec<String> = lost
        .iter()
        .take(SHOWN)
        .map(|u| format!("{}: {}", u.id, u.reason))
        .collect();
    format!(
        "; and the round could not be blasted anyway: no boom can drill cut or relief hole {} ({}{})",
        ids.join(", "),
        why.join("; "),
        if lost.len() > SHOWN { "; ..." } else { "" }
    )
}

/// The cut and relief holes that neither boom can drill under `targets`, with their reasons:
/// what makes a round not blastable.
pub(crate) fn cut_holes_lost(holes: &[PlacedHole], targets: &[[Target; 2]]) -> Vec<Unplanned> {
    holes
        .iter()
        .zip(targets)
        .filter(|(h, t)| h.kind.is_cut_family() && t.iter().all(Result::is_err))
        .map(|(h, t)| unplanned(h, t.iter().filter_map(|t| t.as_ref().err())))
        .collect()
}

/// `hole` as unplanned, with the reasons of its failed targets.
fn unplanned<'a>(hole: &PlacedHole, reasons: impl Iterator<Item = &'a String>) -> Unplanned {
    Unplanned {
        id: hole.id.clone(),
        kind: hole.kind,
        reason: reasons.cloned().collect::<Vec<_>>().join("; "),
    }
}
