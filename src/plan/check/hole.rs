//! Each planned hole on its own: forward kinematics of its joints against its collar and
//! direction, its readings against its joints, its drilling time against its length, and
//! the clearance of its configuration to rock and carriage.

use nalgebra::{Point3, Translation3, Vector3};

use super::report::{CheckTolerances, Failures};
use crate::kinematics::Pose;
use crate::pattern::HoleKind;
use crate::plan::clearance::{ClearanceModel, PosedBoom};
use crate::plan::file::{PlanFile, PlannedHole};
use crate::plan::precision::{LENGTH_STEP_MM, joint_step};
use crate::plan::settings::PlanningSettings;
use crate::rig::Rig;
use crate::rig::planning::timing::HoleDrill;

/// Checks `h`, and returns its posed configuration with its rock/carriage distance, mm.
pub(crate) fn check_hole(
    h: &PlannedHole,
    plan: &PlanFile,
    rig: &Rig,
    pose: &Pose,
    model: &ClearanceModel,
    tol: &CheckTolerances,
    out: &mut Failures,
) -> Option<(PosedBoom, f64)> {
    let id = h.id.as_str();
    let boom = rig.boom(h.boom);
    let q = boom.joints_from_user(&h.joints);
    let readings = boom.readings_from_joints(&q);
    // A reading is printed at its joint's step, from the printed joint.
    let off = |i: usize| (readings[i] - h.readings[i]).abs();
    if let Some(i) = (0..6).find(|&i| !(off(i) <= joint_step(boom, i))) {
        out.hole(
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
    let miss = (bit - Vector3::from(h.collar_mm)).norm();
    if !(miss <= tol.position_mm) {
        out.hole(
            id,
            format!(
                "forward kinematics puts the bit {miss:.2} mm from the collar (tolerance {} mm)",
                tol.position_mm
            ),
        );
    }
    let axis = feed.rotation * Vector3::z();
    let angle = axis.angle(&Vector3::from(h.direction)).to_degrees();
    if !(angle <= tol.angle_deg) {
        out.hole(
            id,
            format!(
                "drill axis is {angle:.4} deg off the hole direction (tolerance {} deg)",
                tol.angle_deg
            ),
        );
    }
    if let Some(drill) = hole_drill(plan, &h.id) {
        check_drill_time(h, &drill, &rig.planning, tol, out);
    }
    match model.pose(h.boom, &q) {
        Ok(p) => {
            let c = model.worst(&p, None);
            if !c.is_clear() {
                out.hole(id, format!("clearance {c}"));
            }
            let d = c.distance_mm;
            Some((p, d))
        }
        Err(e) => {
            out.hole(id, format!("cannot pose: {e}"));
            None
        }
    }
}

/// What the timing model needs of hole `id` besides its length, from the recorded design
/// (`None` for a hole not in the design, which the accounting pass reports).
pub(crate) fn hole_drill(plan: &PlanFile, id: &str) -> Option<HoleDrill> {
    plan.design.iter().find(|d| d.id == id).map(|d| HoleDrill {
        bit_mm: d.bit_mm,
        relief: d.kind == HoleKind::Relief,
    })
}

fn check_drill_time(
    h: &PlannedHole,
    drill: &HoleDrill,
    s: &PlanningSettings,
    tol: &CheckTolerances,
    out: &mut Failures,
) {
    // The length is printed to LENGTH_STEP_MM: half a step of it is drilling time too
    // (0.005 s at 1 mm/s), besides the times' own rounding.
    let half_step_s = |d: f64| {
        s.timing
            .drill_s(h.length_mm + LENGTH_STEP_MM / 2.0, drill)
            .map_or(0.0, |x| (x - d).abs())
    };
    match s.timing.drill_s(h.length_mm, drill) {
        Ok(d) if !((h.end_s - h.start_s - d).abs() <= tol.time_at(d) + half_step_s(d)) => out.hole(
            &h.id,
            format!(
                "drilling takes {:.3} s in the plan but {d:.3} s for {:.1} mm",
                h.end_s - h.start_s,
                h.length_mm
            ),
        ),
        Ok(_) => {}
        Err(e) => out.hole(&h.id, e.to_string()),
    }
}
