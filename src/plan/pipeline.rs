//! The planning pipeline: located pose and pattern in, plan out.
//!
//! collars on the located face → depth compensation (Clarabel QP) → joint targets for every
//! (hole, boom) → static clearance (rock, carriage) and boom-to-boom conflicts (parry3d) →
//! assignment and sequencing (search around a Clarabel timing LP) → the safe timeline of the
//! chosen orders → motion checks against rock and carriage → the plan file. Every stage's
//! input problem is kept so that the binary can dump it for replay.
//!
//! What is guaranteed: every drilling configuration clears rock and carriage; and at no
//! moment — drilling, waiting at a hole, standing at park or moving between them — does one
//! boom come closer to the other than the boom-to-boom margin (moves by certified sampling,
//! see [`super::timeline`]). A move that comes too close to rock or carriage cannot be fixed
//! by timing; it is reported in the plan's `motion_warnings`.

use std::time::Instant;

use nalgebra::{Point3, Vector3};

use super::clearance::{ClearanceError, ClearanceModel, FacePlane};
use super::collars::{PlacedHole, place};
use super::depth::{
    DepthError, DepthInput, DepthOutcome, DepthPlan, DepthProblem, HoleInput, assemble, compensate,
};
use super::file::{
    ConflictSummary, DepthRecord, DesignHole, FaceRecord, PLAN_SCHEMA, PlanFile, PlanSummary,
    PlannedHole, Unplanned, Warning, pose_rows,
};
use super::motion_law::MotionLaw;
use super::moves::motion_clashes;
use super::pairs::{conflicts, static_clearance};
use super::replay::{ClearanceReport, ReplayLimits, replay, rounds_from_plan};
use super::sequence::safe::TimelineProblem;
use super::sequence::{
    BoomMoves, Conflict, HoleTimes, Instance, Schedule, ScheduleError, TimingError, solve,
};
use super::settings::PlanningSettings;
use super::targets::{Target, joint_targets};
use super::timeline::{Timeline, safe_timeline};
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
    /// The located face (the plane through the two bit-contact points,
    /// [`crate::locate::contact`]).
    pub face: Face,
    /// The positioning method's name, recorded in the plan.
    pub method: &'a str,
    /// Each boom's joints at the start (the laser-alignment configuration).
    pub park: [JointVector; 2],
    /// Planning constants.
    pub settings: &'a PlanningSettings,
    /// Warnings from before planning (locating), carried into the plan.
    pub warnings: Vec<Warning>,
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
    /// The chosen orders cannot be timed so that the booms keep apart.
    #[error("{0}")]
    Unsafe(String),
    /// No hole of the pattern can be drilled from this pose.
    #[error("no hole of the pattern can be drilled from this pose ({} holes, all unreachable)", .0.len())]
    NoneReachable(Vec<Unplanned>),
    /// An invariant of the planner failed: a bug, reported rather than panicking.
    #[error("planner: {0}")]
    Internal(String),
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
            Some(user) => std::array::from_fn(|i| boom.joints[i].from_user(user[k][i])),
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

/// Plans `req`.
pub fn plan(req: &PlanRequest) -> Result<Planned, PlanError> {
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
    let (conflicts, pairs) = conflicts(&model, &posed);
    times.clearance_s = t.elapsed().as_secs_f64();

    // Depth compensation over the holes some boom can drill: a hole that will never be
    // drilled must not pull its neighbours' bottoms.
    let t = Instant::now();
    let drilled: Vec<usize> = (0..holes.len())
        .filter(|&i| targets[i].iter().any(Result::is_ok))
        .collect();
    if drilled.is_empty() {
        return Err(PlanError::NoneReachable(
            holes
                .iter()
                .zip(&targets)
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
        Err(reason) => return Err(PlanError::Unsafe(reason)),
    };
    if !timeline.parks_enforced {
        let w = &timeline.park_warnings;
        let more = match w.len() {
            0..=2 => String::new(),
            n => format!("; and {} more", n - 2),
        };
        return Err(PlanError::Unsafe(format!(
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
    let mut warnings = req.warnings.clone();
    warnings.extend(
        clashes
            .into_iter()
            .map(|c| Warning::new("move-near-rock", c.text)),
    );
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let c = model.worst(&model.pose(side, &req.park[k])?, None);
        if !c.is_clear() {
            warnings.push(Warning::new(
                "park-near-rock",
                format!("{side} boom at park: {c}"),
            ));
        }
    }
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
        &ReplayLimits::default(),
    );
    if let Some(first) = replayed.failures.first() {
        return Err(PlanError::Unsafe(format!(
            "the replay of the planned round finds {} clashes; first: {first}",
            replayed.failures.len()
        )));
    }
    file.clearance = replayed.report;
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

/// `hole` as unplanned, with the reasons of its failed targets.
fn unplanned<'a>(hole: &PlacedHole, reasons: impl Iterator<Item = &'a String>) -> Unplanned {
    Unplanned {
        id: hole.id.clone(),
        kind: hole.kind,
        reason: reasons.cloned().collect::<Vec<_>>().join("; "),
    }
}

fn instance(
    req: &PlanRequest,
    holes: &[PlacedHole],
    length_mm: &[Option<f64>],
    targets: &[[Target; 2]],
    conflicts: Vec<Conflict>,
) -> Result<Instance, PlanError> {
    let timing = &req.settings.timing;
    let n = holes.len();
    let mut hole_times = Vec::with_capacity(n);
    for (i, h) in holes.iter().enumerate() {
        let drill = length_mm[i].map(|l| timing.drill_s(l)).transpose()?;
        let drill_s = [
            drill.filter(|_| targets[i][0].is_ok()),
            drill.filter(|_| targets[i][1].is_ok()),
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

/// What the plan file is assembled from.
struct FileParts<'a> {
    req: &'a PlanRequest<'a>,
    face: &'a Face,
    z_target_mm: f64,
    flatness_mm: f64,
    holes: &'a [PlacedHole],
    length_mm: &'a [Option<f64>],
    targets: &'a [[Target; 2]],
    schedule: &'a Schedule,
    timeline: &'a Timeline,
}

fn plan_file(parts: &FileParts, mut warnings: Vec<Warning>) -> PlanFile {
    let FileParts {
        req,
        face,
        z_target_mm,
        flatness_mm,
        holes,
        length_mm,
        targets,
        schedule,
        timeline,
    } = *parts;
    let user = |side: Side, q: &JointVector| -> [f64; 6] {
        let boom = req.rig.boom(side);
        std::array::from_fn(|i| boom.joints[i].to_user(q[i]))
    };
    let tl = &timeline.safe;
    // (boom, hole, arrive, end of drilling, depart) of every scheduled hole.
    let mut stays = Vec::new();
    for (k, order) in timeline.orders.iter().enumerate() {
        for (i, &h) in order.iter().enumerate() {
            let arrive = tl.times[k][2 * i + 2];
            let end = arrive + timeline.chains[k].drill_s[i];
            stays.push((k, i, h, arrive, end, tl.times[k][2 * i + 3]));
        }
    }
    let mut planned = Vec::with_capacity(stays.len());
    let mut drilled = [0.0f64; 2];
    let mut drilled_mm = [0.0f64; 2];
    for &(k, i, h, arrive, end, depart) in &stays {
        let side = Side::BOTH[k];
        let (Ok(q), Some(length)) = (&targets[h][k], length_mm[h]) else {
            continue;
        };
        drilled[k] += end - arrive;
        drilled_mm[k] += length;
        let hole = &holes[h];
        planned.push(PlannedHole {
            id: hole.id.clone(),
            kind: hole.kind,
            boom: side,
            order: i,
            joints: user(side, q),
            readings: req.rig.boom(side).readings_from_joints(q),
            collar_mm: hole.collar_in_face_mm.into(),
            direction: hole.direction_in_face.into(),
            length_mm: length,
            start_s: arrive,
            end_s: end,
            depart_s: depart,
        });
    }
    planned.sort_by(|a, b| a.start_s.total_cmp(&b.start_s).then(a.boom.cmp(&b.boom)));
    let unreachable: Vec<Unplanned> = schedule
        .unreachable
        .iter()
        .map(|u| Unplanned {
            id: u.id.clone(),
            kind: holes
                .iter()
                .find(|h| h.id == u.id)
                .map_or(crate::pattern::HoleKind::Stoping, |h| h.kind),
            reason: u.reasons.join("; "),
        })
        .collect();
    // A round is blastable when it has a cut and every cut and relief hole is planned.
    let blastable = holes.iter().any(|h| h.kind.is_cut_family())
        && !unreachable.iter().any(|u| u.kind.is_cut_family());
    let others: Vec<&str> = unreachable
        .iter()
        .filter(|u| !u.kind.is_cut_family())
        .map(|u| u.id.as_str())
        .collect();
    if !others.is_empty() {
        warnings.push(Warning::new(
            "holes-unreachable",
            format!(
                "{} of the pattern's {} holes cannot be drilled from this pose: {}",
                others.len(),
                holes.len(),
                others.join(", ")
            ),
        ));
    }
    let ms = tl.makespan_s;
    let lb = schedule.lower_bound.best_s;
    let park_s = |k: usize| {
        let t = &tl.times[k];
        if timeline.chains[k].holes() == 0 {
            [0.0, 0.0]
        } else {
            [t[1], t[t.len() - 1]]
        }
    };
    let c = &timeline.counts;
    let depth_settings = &req.settings.depth;
    let back_at_park_s = park_s(0)[1].max(park_s(1)[1]);
    PlanFile {
        schema: PLAN_SCHEMA,
        rig_id: req.rig.id.clone(),
        pattern: req.pattern.name.clone(),
        method: req.method.to_string(),
        blastable,
        carriage_in_face: pose_rows(&req.carriage_in_face),
        face: FaceRecord::from(face),
        profile: req.site.profile,
        depth: DepthRecord {
            round_mm: req.pattern.round_mm,
            z_target_mm,
            cut_overdrill_mm: depth_settings.cut_overdrill_mm,
            length_bounds_mm: depth_settings.length_bounds_mm(),
        },
        design: req
            .pattern
            .holes
            .iter()
            .map(|h| DesignHole {
                id: h.id.clone(),
                kind: h.kind,
                collar_mm: h.collar_in_face_mm.into(),
                direction: h.direction_in_face.into_inner().into(),
                length_mm: h.length_mm,
                bit_mm: h.bit_mm,
            })
            .collect(),
        park_joints: [
            user(Side::Left, &req.park[0]),
            user(Side::Right, &req.park[1]),
        ],
        park_times_s: [park_s(0), park_s(1)],
        holes: planned,
        motion_law: MotionLaw::JointLinear,
        clearance: ClearanceReport {
            motion_law: MotionLaw::JointLinear,
            step_mm: req.settings.motion_step_mm,
            least: Vec::new(),
            holes: Vec::new(),
        },
        warnings,
        summary: PlanSummary {
            makespan_s: ms,
            round_s: back_at_park_s,
            drilled_m: drilled_mm.map(|mm| mm / 1e3),
            lower_bound_s: lb,
            gap: if lb > 0.0 { (ms - lb) / lb } else { 0.0 },
            drilling_apart_s: timeline.drilling_apart_s,
            utilisation: drilled.map(|d| if ms > 0.0 { d / ms } else { 0.0 }),
            conflicts_resolved: c.total(),
            conflicts: ConflictSummary {
                stay_stay: c.stay_stay,
                park: c.park,
                transit_stay: c.transit_stay,
                transit_transit: c.transit_transit,
                binding: tl.stats.binding,
            },
            flatness_mm,
            unreachable,
        },
    }
}
