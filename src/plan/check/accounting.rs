//! Accounting: the planned and the lost holes together are exactly the pattern's holes as
//! the plan records them, each id once, kinds and directions unchanged, each collar where
//! the design line meets the recorded face; and the verdict (`blastable`) is the one those
//! holes give.

use std::collections::{HashMap, HashSet};

use nalgebra::Vector3;

use super::report::{CheckTolerances, Failures};
use crate::face::Face;
use crate::plan::file::{DesignHole, PlanFile};

/// Reports every hole that is missing, doubled, renamed or altered, and a false verdict;
/// records the verdict itself when the round is not blastable.
pub(crate) fn check_accounting(plan: &PlanFile, tol: &CheckTolerances, out: &mut Failures) {
    let mut design: HashMap<&str, &DesignHole> = HashMap::new();
    for d in &plan.design {
        if design.insert(d.id.as_str(), d).is_some() {
            out.hole(&d.id, "appears twice in the design".into());
        }
    }
    let face = Face::from(&plan.face);
    let mut planned = HashSet::new();
    if let Some(w) = plan.holes.windows(2).find(|w| w[1].start_s < w[0].start_s) {
        out.hole(
            &w[1].id,
            format!(
                "is listed after {} but starts before it ({} s < {} s): holes are listed in the order they start",
                w[0].id, w[1].start_s, w[0].start_s
            ),
        );
    }
    for h in &plan.holes {
        if !planned.insert(h.id.as_str()) {
            out.hole(&h.id, "is planned twice".into());
        }
        let Some(d) = design.get(h.id.as_str()) else {
            out.hole(&h.id, "is planned but is not a hole of the design".into());
            continue;
        };
        if h.kind != d.kind {
            out.hole(
                &h.id,
                format!(
                    "is planned as {} but designed as {}",
                    h.kind.name(),
                    d.kind.name()
                ),
            );
        }
        let (dir, want) = (Vector3::from(h.direction), Vector3::from(d.direction));
        let angle = dir.angle(&want).to_degrees();
        if !(angle <= tol.angle_deg) {
            out.hole(
                &h.id,
                format!(
                    "direction is {angle:.4} deg off the design's (tolerance {} deg)",
                    tol.angle_deg
                ),
            );
        }
        let start = Vector3::new(d.collar_mm[0], d.collar_mm[1], 0.0);
        match face.intersect(start, want) {
            Some(collar) => {
                let miss = (collar - Vector3::from(h.collar_mm)).norm();
                if !(miss <= tol.position_mm) {
                    out.hole(
                        &h.id,
                        format!(
                            "collar is {miss:.2} mm from where the design line meets the face (tolerance {} mm)",
                            tol.position_mm
                        ),
                    );
                }
            }
            None => out.hole(&h.id, "the design line never meets the face".into()),
        }
    }
    let mut lost = HashSet::new();
    for u in &plan.summary.unreachable {
        if !lost.insert(u.id.as_str()) {
            out.hole(&u.id, "is listed as unreachable twice".into());
        }
        if planned.contains(u.id.as_str()) {
            out.hole(&u.id, "is both planned and listed as unreachable".into());
        }
        if u.reason.trim().is_empty() {
            out.hole(&u.id, "is listed as unreachable without a reason".into());
        }
        match design.get(u.id.as_str()) {
            None => out.hole(
                &u.id,
                "is listed as unreachable but is not a hole of the design".into(),
            ),
            Some(d) if d.kind != u.kind => out.hole(
                &u.id,
                format!(
                    "is listed as an unreachable {} but designed as {}",
                    u.kind.name(),
                    d.kind.name()
                ),
            ),
            Some(_) => {}
        }
    }
    let missing: Vec<&str> = plan
        .design
        .iter()
        .map(|d| d.id.as_str())
        .filter(|id| !planned.contains(id) && !lost.contains(id))
        .collect();
    if !missing.is_empty() {
        out.plan(format!(
            "{} holes of the design are neither planned nor listed as unreachable: {}",
            missing.len(),
            missing.join(", ")
        ));
    }
    // Every lost hole outside the cut is named by the plan's `holes-unreachable` warning.
    let others: Vec<&str> = plan
        .summary
        .unreachable
        .iter()
        .filter(|u| !u.kind.is_cut_family())
        .map(|u| u.id.as_str())
        .collect();
    if !others.is_empty() {
        let named = |id: &str| {
            plan.warnings.iter().any(|w| {
                w.code == "holes-unreachable"
                    && w.message
                        .split(|c: char| c == ',' || c == ':' || c.is_whitespace())
                        .any(|word| word == id)
            })
        };
        let unnamed: Vec<&str> = others.iter().copied().filter(|id| !named(id)).collect();
        if !unnamed.is_empty() {
            out.plan(format!(
                "warnings: no holes-unreachable warning names {}",
                unnamed.join(", ")
            ));
        }
    }
    let cut_lost: Vec<&str> = plan
        .design
        .iter()
        .filter(|d| d.kind.is_cut_family() && !planned.contains(d.id.as_str()))
        .map(|d| d.id.as_str())
        .collect();
    let has_cut = plan.design.iter().any(|d| d.kind.is_cut_family());
    let blastable = cut_lost.is_empty() && has_cut;
    if plan.blastable != blastable {
        out.plan(format!(
            "blastable is {} but the holes say {blastable} (cut/relief holes not planned: {})",
            plan.blastable,
            if cut_lost.is_empty() {
                "none".to_string()
            } else {
                cut_lost.join(", ")
            }
        ));
    }
    if !has_cut {
        out.verdict("the round is not blastable: its design has no cut or relief hole".into());
    } else if !blastable {
        out.verdict(format!(
            "the round is not blastable: {} cut/relief holes are not planned ({})",
            cut_lost.len(),
            cut_lost.join(", ")
        ));
    }
    distinct_design(plan, out);
}

/// Reports two design holes on the same line: a collar within 1 mm and a direction within
/// 0.01° of another's (a hole drilled twice under two ids).
fn distinct_design(plan: &PlanFile, out: &mut Failures) {
    for (i, a) in plan.design.iter().enumerate() {
        for b in &plan.design[i + 1..] {
            let collar = (a.collar_mm[0] - b.collar_mm[0]).hypot(a.collar_mm[1] - b.collar_mm[1]);
            let angle = Vector3::from(a.direction)
                .angle(&Vector3::from(b.direction))
                .to_degrees();
            if collar < 1.0 && angle < 0.01 {
                out.hole(
                    &b.id,
                    format!(
                        "is the same hole as {} (collars {collar:.2} mm apart, same direction)",
                        a.id
                    ),
                );
            }
        }
    }
}
