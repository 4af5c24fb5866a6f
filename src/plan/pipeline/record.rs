//! The plan file assembled from the stages' results: each scheduled hole with its joints,
//! readings, collar, length and times; the design, the depth record, the lost holes and
//! their warning, and the summary. The clearance report is filled in by [`super::plan`]
//! from the replay of the file's own round.

use super::PlanRequest;
use crate::face::Face;
use crate::plan::collars::PlacedHole;
use crate::plan::file::{
    ConflictSummary, DepthRecord, DesignHole, FaceRecord, PLAN_SCHEMA, PlanFile, PlanSummary,
    PlannedHole, Unplanned, Warning, pose_rows,
};
use crate::plan::motion_law::MotionLaw;
use crate::plan::replay::ClearanceReport;
use crate::plan::sequence::Schedule;
use crate::plan::targets::Target;
use crate::plan::timeline::Timeline;
use crate::rig::{JointVector, Side};

/// What the plan file is assembled from.
pub(super) struct FileParts<'a> {
    pub(super) req: &'a PlanRequest<'a>,
    pub(super) face: &'a Face,
    pub(super) z_target_mm: f64,
    pub(super) flatness_mm: f64,
    pub(super) holes: &'a [PlacedHole],
    pub(super) length_mm: &'a [Option<f64>],
    pub(super) targets: &'a [[Target; 2]],
    pub(super) schedule: &'a Schedule,
    pub(super) timeline: &'a Timeline,
}

pub(super) fn plan_file(parts: &FileParts, mut warnings: Vec<Warning>) -> PlanFile {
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
    let user = |side: Side, q: &JointVector| req.rig.boom(side).joints_to_user(q);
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
