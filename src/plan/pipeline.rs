//! The planning pipeline: located pose and pattern in, plan out.
//!
//! collars on the located face → depth compensation (Clarabel QP) → joint targets for every
//! (hole, boom) → static clearance (rock, carriage) and boom-to-boom conflicts (parry3d) →
//! assignment and sequencing (search around a Clarabel timing LP) → motion checks → the plan
//! file. Every stage's input problem is kept so that the binary can dump it for replay.
//!
//! What is guaranteed: every drilling configuration clears rock and carriage, and no two
//! configurations drilled at the same time come closer than the boom-to-boom margin. Moves
//! between holes are checked by dense joint-space sampling, but a clashing move is reported
//! in the plan's `motion_warnings`, not yet resolved by the sequencer (whose conflicts are
//! between drilling intervals only).

use std::time::Instant;

use nalgebra::{Point3, Vector3};

use super::clearance::{ClearanceError, ClearanceModel, FacePlane};
use super::collars::{PlacedHole, place};
use super::depth::{
    DepthError, DepthInput, DepthOutcome, DepthPlan, DepthProblem, HoleInput, assemble, compensate,
};
use super::file::{
    FaceRecord, PLAN_SCHEMA, PlanFile, PlanSummary, PlannedHole, Unplanned, pose_rows,
};
use super::moves::motion_clashes;
use super::pairs::{Posed, conflicts, static_clearance};
use super::sequence::{
    BoomMoves, Conflict, HoleTimes, Instance, Schedule, ScheduleError, TimingError, solve,
};
use super::settings::PlanningSettings;
use super::targets::{Target, joint_targets};
use crate::face::Face;
use crate::ik::IkOptions;
use crate::kinematics::Pose;
use crate::pattern::Pattern;
use crate::rig::{JointVector, Rig, Side};
use crate::site::Site;

/// What a plan is made from.
pub struct PlanRequest<'a> {
    /// The rig.
    pub rig: &'a Rig,
    /// The site (profile, lasers).
    pub site: &'a Site,
    /// The pattern to drill.
    pub pattern: &'a Pattern,
    /// T_C^G from locating.
    pub carriage_in_face: Pose,
    /// How much further the face has advanced at the left laser than at the right, mm.
    pub left_ahead_mm: f64,
    /// The positioning method's name, recorded in the plan.
    pub method: &'a str,
    /// Each boom's joints at the start (the laser-alignment configuration).
    pub park: [JointVector; 2],
    /// Planning constants.
    pub settings: &'a PlanningSettings,
}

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
    /// Motion checks.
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
    /// The depth stage's result.
    pub depth: DepthPlan,
    /// The schedule.
    pub schedule: Schedule,
    /// Time per stage.
    pub times: StageTimes,
}

/// Why no plan could be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The depth programme's input is malformed.
    #[error("depth compensation: {0}")]
    Depth(#[from] DepthError),
    /// The depth programme could not be solved.
    #[error("depth compensation failed: {0}")]
    DepthFailed(String),
    /// The clearance model could not be built.
    #[error("clearance: {0}")]
    Clearance(#[from] ClearanceError),
    /// The timing constants are impossible.
    #[error(transparent)]
    Timing(#[from] TimingError),
    /// The schedule could not be built.
    #[error("sequencing: {0}")]
    Schedule(#[from] ScheduleError),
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

pub(crate) fn depth_input(holes: &[PlacedHole], z_target: f64, s: &PlanningSettings) -> DepthInput {
    let inputs = holes
        .iter()
        .map(|h| HoleInput {
            id: h.id.clone(),
            collar_in_face_mm: Point3::from(h.collar_in_face_mm),
            direction_in_face: h.direction_in_face,
            design_length_mm: h.design_length_mm,
            overdrill_mm: s.depth.overdrill_mm(h.kind.is_cut_family()),
            length_bounds_mm: s.depth.length_bounds_mm(),
        })
        .collect();
    DepthInput::with_settings(inputs, z_target, &s.depth)
}

/// Plans `req`.
pub fn plan(req: &PlanRequest) -> Result<Planned, PlanError> {
    let s = req.settings;
    let mut times = StageTimes::default();
    let face = Face::through_lasers(req.site.laser_left, req.site.laser_right, req.left_ahead_mm);
    let holes = place(req.pattern, &face);

    let t = Instant::now();
    let z_target = target_z(&face, req.site, req.pattern.round_mm);
    let input = depth_input(&holes, z_target, s);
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
    times.depth_s = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let ik = IkOptions {
        margin_rad: s.ik_margin_deg.to_radians(),
        margin_mm: s.ik_margin_mm,
        ..IkOptions::default()
    };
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
    let posed = static_clearance(&model, req, &holes, &ik, &mut targets)?;
    let (conflicts, pair_mm) = conflicts(&model, &posed);
    times.clearance_s = t.elapsed().as_secs_f64();

    let t = Instant::now();
    let instance = instance(req, &holes, &depth, &targets, conflicts)?;
    let schedule = solve(&instance, &s.search)?;
    times.sequence_s = t.elapsed().as_secs_f64();

    // Moves are checked, and clashes reported; the sequencer keeps only the drilling
    // configurations apart (see the module docs).
    let t = Instant::now();
    let clashes = motion_clashes(&model, req, &schedule, &targets, s.motion_step_mm)?;
    times.motion_s = t.elapsed().as_secs_f64();
    let warnings = clashes.into_iter().map(|c| c.text).collect();

    let file = plan_file(
        req, &face, &holes, &depth, &targets, &posed, &pair_mm, &schedule, warnings,
    );
    Ok(Planned {
        file,
        depth_problem,
        schedule_instance: instance,
        depth,
        schedule,
        times,
    })
}

fn instance(
    req: &PlanRequest,
    holes: &[PlacedHole],
    depth: &DepthPlan,
    targets: &[[Target; 2]],
    conflicts: Vec<Conflict>,
) -> Result<Instance, PlanError> {
    let timing = &req.settings.timing;
    let n = holes.len();
    let mut hole_times = Vec::with_capacity(n);
    for (i, h) in holes.iter().enumerate() {
        let drill = timing.drill_s(depth.holes[i].length_mm)?;
        let drill_s = [
            targets[i][0].is_ok().then_some(drill),
            targets[i][1].is_ok().then_some(drill),
        ];
        let reasons = targets[i]
            .iter()
            .filter_map(|t| t.as_ref().err().cloned())
            .collect();
        hole_times.push(HoleTimes {
            id: h.id.clone(),
            drill_s,
            reasons,
        });
    }
    let mut moves = Vec::with_capacity(2);
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let boom = req.rig.boom(side);
        let q = |i: usize| targets[i][k].as_ref().ok();
        let mut park_s = vec![0.0; n];
        let mut between_s = vec![vec![0.0; n]; n];
        for i in 0..n {
            let Some(qi) = q(i) else { continue };
            park_s[i] = timing.move_s(boom, &req.park[k], qi)?;
            for j in 0..n {
                if let Some(qj) = q(j) {
                    between_s[i][j] = if i == j {
                        0.0
                    } else {
                        timing.move_s(boom, qi, qj)?
                    };
                }
            }
        }
        moves.push(BoomMoves { park_s, between_s });
    }
    let [left, right]: [BoomMoves; 2] = moves
        .try_into()
        .map_err(|_| ScheduleError::Internal("two booms".into()))?;
    Ok(Instance {
        holes: hole_times,
        moves: [left, right],
        conflicts,
    })
}

#[allow(clippy::too_many_arguments)]
fn plan_file(
    req: &PlanRequest,
    face: &Face,
    holes: &[PlacedHole],
    depth: &DepthPlan,
    targets: &[[Target; 2]],
    posed: &Posed,
    pair_mm: &[Vec<f64>],
    schedule: &Schedule,
    motion_warnings: Vec<String>,
) -> PlanFile {
    let user = |side: Side, q: &JointVector| -> [f64; 6] {
        let boom = req.rig.boom(side);
        std::array::from_fn(|i| boom.joints[i].to_user(q[i]))
    };
    let mut planned = Vec::with_capacity(schedule.holes.len());
    let mut min_clearance = f64::INFINITY;
    for sh in &schedule.holes {
        let k = usize::from(sh.boom == Side::Right);
        let Ok(q) = targets[sh.hole][k] else { continue };
        let mut clearance = posed[sh.hole][k].as_ref().map_or(f64::INFINITY, |p| p.1);
        for o in schedule
            .holes
            .iter()
            .filter(|o| o.boom != sh.boom && o.start_s < sh.end_s && o.end_s > sh.start_s)
        {
            let d = if k == 0 {
                pair_mm[sh.hole][o.hole]
            } else {
                pair_mm[o.hole][sh.hole]
            };
            clearance = clearance.min(d);
        }
        min_clearance = min_clearance.min(clearance);
        let h = &holes[sh.hole];
        planned.push(PlannedHole {
            id: h.id.clone(),
            kind: h.kind,
            boom: sh.boom,
            order: sh.order,
            joints: user(sh.boom, &q),
            readings: req.rig.boom(sh.boom).readings_from_joints(&q),
            collar_mm: h.collar_in_face_mm.into(),
            direction: h.direction_in_face.into(),
            length_mm: depth.holes[sh.hole].length_mm,
            start_s: sh.start_s,
            end_s: sh.end_s,
            clearance_mm: clearance,
        });
    }
    planned.sort_by(|a, b| a.start_s.total_cmp(&b.start_s).then(a.boom.cmp(&b.boom)));
    let unreachable = schedule
        .unreachable
        .iter()
        .map(|u| Unplanned {
            id: u.id.clone(),
            reason: u.reasons.join("; "),
        })
        .collect();
    PlanFile {
        schema: PLAN_SCHEMA,
        rig_id: req.rig.id.clone(),
        pattern: req.pattern.name.clone(),
        method: req.method.to_string(),
        carriage_in_face: pose_rows(&req.carriage_in_face),
        face: FaceRecord::from(face),
        profile: req.site.profile,
        park_joints: [
            user(Side::Left, &req.park[0]),
            user(Side::Right, &req.park[1]),
        ],
        holes: planned,
        summary: PlanSummary {
            makespan_s: schedule.makespan_s,
            lower_bound_s: schedule.lower_bound.best_s,
            gap: schedule.gap,
            utilisation: [schedule.booms[0].utilisation, schedule.booms[1].utilisation],
            conflicts_resolved: schedule.conflicts_resolved,
            min_clearance_mm: if min_clearance.is_finite() {
                min_clearance
            } else {
                0.0
            },
            flatness_mm: depth.flatness.max_abs_miss_mm,
            unreachable,
            motion_warnings,
        },
    }
}
