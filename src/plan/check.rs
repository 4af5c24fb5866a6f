//! `check`: re-verify a plan file against the rig, independently of the planner.
//!
//! It recomputes everything from the file and the rig alone: forward kinematics of every
//! target against its collar and direction, the ranges, the readings, the drill and move
//! times, the order of each boom's holes, and the clearance of every configuration to rock
//! and carriage and of every pair drilled at the same time; then it replays both booms'
//! whole rounds, moves and waits included ([`super::replay`]). It never trusts a
//! number the planner wrote when it can recompute it.

use nalgebra::{Point3, Translation3, Vector3};

use super::clearance::ClearanceModel;
use super::file::{PLAN_SCHEMA, PlanFile, PlannedHole, pose_from_rows};
use super::pipeline::face_plane;
use super::replay::check_timeline;
use super::settings::PlanningSettings;
use crate::face::Face;
use crate::rig::{JointVector, Rig, Side};

/// Tolerances of the check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckTolerances {
    /// Bit to collar, mm.
    pub position_mm: f64,
    /// Drill axis to direction, degrees.
    pub angle_deg: f64,
    /// Timing slack, s.
    pub time_s: f64,
}

impl Default for CheckTolerances {
    fn default() -> Self {
        CheckTolerances {
            position_mm: 0.5,
            angle_deg: 0.01,
            time_s: 1e-3,
        }
    }
}

/// One failed check.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckFailure {
    /// The hole concerned, if one.
    pub hole: Option<String>,
    /// What is wrong, with the numbers.
    pub reason: String,
}

impl std::fmt::Display for CheckFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.hole {
            Some(h) => write!(f, "hole {h}: {}", self.reason),
            None => f.write_str(&self.reason),
        }
    }
}

fn internal(rig: &Rig, side: Side, user: &[f64; 6]) -> JointVector {
    let boom = rig.boom(side);
    std::array::from_fn(|i| boom.joints[i].from_user(user[i]))
}

/// Every failure of `plan` for `rig` (with the rig's planning constants); empty means the
/// plan passes.
pub fn check(plan: &PlanFile, rig: &Rig, tol: &CheckTolerances) -> Vec<CheckFailure> {
    let settings = &rig.planning;
    let profile = &plan.profile;
    let mut out = Vec::new();
    let mut fail = |hole: Option<&str>, reason: String| {
        out.push(CheckFailure {
            hole: hole.map(str::to_string),
            reason,
        })
    };
    if plan.schema != PLAN_SCHEMA {
        fail(
            None,
            format!(
                "plan schema {} is not the supported {PLAN_SCHEMA}",
                plan.schema
            ),
        );
        return out;
    }
    if plan.rig_id != rig.id {
        fail(
            None,
            format!("plan is for rig '{}', not '{}'", plan.rig_id, rig.id),
        );
        return out;
    }
    let Some(pose) = pose_from_rows(&plan.carriage_in_face) else {
        fail(None, "carriage_in_face is not a rigid transform".into());
        return out;
    };
    let face = Face::from(&plan.face);
    let model =
        match ClearanceModel::new(rig, &settings.clearance, profile, &face_plane(&face), &pose) {
            Ok(m) => m,
            Err(e) => {
                fail(None, format!("clearance model: {e}"));
                return out;
            }
        };
    let mut posed = Vec::with_capacity(plan.holes.len());
    for h in &plan.holes {
        let id = Some(h.id.as_str());
        let boom = rig.boom(h.boom);
        let q = internal(rig, h.boom, &h.joints);
        for (i, j) in boom.joints.iter().enumerate() {
            let (lo, hi) = (j.to_user(j.min), j.to_user(j.max));
            if !(h.joints[i] >= lo - 1e-9 && h.joints[i] <= hi + 1e-9) {
                fail(
                    id,
                    format!(
                        "joint {} = {:.3} {} is outside its range ({lo:.3}, {hi:.3})",
                        j.name,
                        h.joints[i],
                        j.user_unit()
                    ),
                );
            }
        }
        let readings = boom.readings_from_joints(&q);
        if let Some(i) = (0..6).find(|&i| (readings[i] - h.readings[i]).abs() > 1e-6) {
            fail(
                id,
                format!(
                    "reading r{} = {} does not match joint {} (expects {:.6})",
                    i + 1,
                    h.readings[i],
                    boom.joints[i].name,
                    readings[i]
                ),
            );
        }
        let feed = pose * Translation3::from(boom.base_in_carriage) * boom.feed_in_base(&q);
        let bit = (feed * Point3::origin()).coords;
        let collar = Vector3::from(h.collar_mm);
        let miss = (bit - collar).norm();
        if miss > tol.position_mm {
            fail(
                id,
                format!(
                    "forward kinematics puts the bit {miss:.2} mm from the collar (tolerance {} mm)",
                    tol.position_mm
                ),
            );
        }
        let axis = feed.rotation * Vector3::z();
        let dir = Vector3::from(h.direction);
        let angle = if dir.norm() > 0.0 {
            axis.angle(&dir).to_degrees()
        } else {
            180.0
        };
        if angle > tol.angle_deg {
            fail(
                id,
                format!(
                    "drill axis is {angle:.4} deg off the hole direction (tolerance {} deg)",
                    tol.angle_deg
                ),
            );
        }
        if (face.z_at(collar.x) - collar.z).abs() > tol.position_mm {
            fail(
                id,
                format!(
                    "collar is {:.2} mm off the face",
                    face.z_at(collar.x) - collar.z
                ),
            );
        }
        check_times(h, settings, tol, &mut fail);
        match model.pose(h.boom, &q) {
            Ok(p) => {
                let c = model.worst(&p, None);
                if !c.is_clear() {
                    fail(id, format!("clearance {c}"));
                }
                posed.push(Some(p));
            }
            Err(e) => {
                fail(id, format!("cannot pose: {e}"));
                posed.push(None);
            }
        }
    }
    check_sequences(plan, rig, settings, tol, &mut fail);
    check_timeline(plan, rig, &model, tol.time_s, &mut fail);
    // Every pair of holes on different booms drilled at the same time must be clear.
    for (a, ha) in plan.holes.iter().enumerate() {
        for (b, hb) in plan.holes.iter().enumerate().skip(a + 1) {
            let overlap = ha.start_s < hb.end_s - tol.time_s && hb.start_s < ha.end_s - tol.time_s;
            if ha.boom == hb.boom || !overlap {
                continue;
            }
            if let (Some(pa), Some(pb)) = (&posed[a], &posed[b]) {
                let c = model.boom_to_boom(pa, pb);
                if !c.is_clear() {
                    fail(
                        Some(&ha.id),
                        format!("drilled at the same time as {} but {c}", hb.id),
                    );
                }
            }
        }
    }
    let last = plan.holes.iter().map(|h| h.end_s).fold(0.0, f64::max);
    if (plan.summary.makespan_s - last).abs() > tol.time_s {
        fail(
            None,
            format!(
                "makespan {} s differs from the last hole's end {last} s",
                plan.summary.makespan_s
            ),
        );
    }
    out
}

fn check_times(
    h: &PlannedHole,
    s: &PlanningSettings,
    tol: &CheckTolerances,
    fail: &mut impl FnMut(Option<&str>, String),
) {
    match s.timing.drill_s(h.length_mm) {
        Ok(d) if (h.end_s - h.start_s - d).abs() > tol.time_s => fail(
            Some(&h.id),
            format!(
                "drilling takes {:.3} s in the plan but {d:.3} s for {:.1} mm",
                h.end_s - h.start_s,
                h.length_mm
            ),
        ),
        Ok(_) => {}
        Err(e) => fail(Some(&h.id), e.to_string()),
    }
    if h.start_s < -tol.time_s {
        fail(
            Some(&h.id),
            format!("starts before the round, at {} s", h.start_s),
        );
    }
}

fn check_sequences(
    plan: &PlanFile,
    rig: &Rig,
    s: &PlanningSettings,
    tol: &CheckTolerances,
    fail: &mut impl FnMut(Option<&str>, String),
) {
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let boom = rig.boom(side);
        let mut mine: Vec<&PlannedHole> = plan.holes.iter().filter(|h| h.boom == side).collect();
        mine.sort_by_key(|h| h.order);
        let mut prev_q = internal(rig, side, &plan.park_joints[k]);
        let mut prev_end = 0.0;
        for (n, h) in mine.iter().enumerate() {
            if h.order != n {
                fail(
                    Some(&h.id),
                    format!("{side} boom order {} where {n} was expected", h.order),
                );
            }
            let q = internal(rig, side, &h.joints);
            if let Ok(m) = s.timing.move_s(boom, &prev_q, &q)
                && h.start_s < prev_end + m - tol.time_s
            {
                fail(
                    Some(&h.id),
                    format!(
                        "starts at {:.3} s, before the {side} boom can arrive ({:.3} s)",
                        h.start_s,
                        prev_end + m
                    ),
                );
            }
            prev_q = q;
            prev_end = h.end_s;
        }
    }
}
