//! Formatting a location: the readable report and the `--json` object. User units (mm,
//! degrees) from here on.

use std::fmt::Write;

use jumbo::kinematics::Pose;
use jumbo::locate::{Finding, Inputs, Location};
use jumbo::rig::Side;
use serde_json::{Value, json};

fn pose_rows(p: &Pose) -> Value {
    let m = p.to_homogeneous();
    Value::Array(
        (0..4)
            .map(|r| json!([m[(r, 0)], m[(r, 1)], m[(r, 2)], m[(r, 3)]]))
            .collect(),
    )
}

fn deg(v: Option<f64>) -> Option<f64> {
    v.map(f64::to_degrees)
}

/// The `--json` object: exactly the keys of the foundation issue, `null` where the method
/// cannot fill a key, then `warnings`: the findings about the readings as `{code, message}`.
pub fn location_json(loc: &Location, findings: &[Finding]) -> Value {
    let residual = loc.residual.as_ref().map(|r| {
        json!({
            "conditions": r.conditions.iter().map(|c| json!({
                "boom": c.side.name(),
                "name": c.name,
                "value": c.value,
                "unit": c.unit,
                "normalized": c.normalized,
            })).collect::<Vec<_>>(),
            "rms_normalized": r.rms_normalized,
            "max_normalized": r.max_normalized,
            "consistent": r.consistent,
            "tolerance": r.tolerance,
            "iterations": r.iterations,
        })
    });
    json!({
        "method": loc.method,
        "U_mm": loc.u,
        "V_mm": loc.v,
        "E_mm": loc.e,
        "H_mm": loc.h,
        "theta_left_deg": deg(loc.theta_left),
        "theta_right_deg": deg(loc.theta_right),
        "pitch_deg": deg(loc.pitch),
        "roll_deg": deg(loc.roll),
        "left_ahead_mm": loc.left_ahead,
        "L_left_mm": loc.l_left,
        "L_right_mm": loc.l_right,
        "pose": loc.carriage_in_face.as_ref().map(pose_rows),
        "pose_left": loc.pose_left.as_ref().map(pose_rows),
        "pose_right": loc.pose_right.as_ref().map(pose_rows),
        "residual": residual,
        "warnings": findings.iter().map(|f| json!({
            "code": f.code,
            "message": f.message,
        })).collect::<Vec<_>>(),
    })
}

fn opt(v: Option<f64>, unit: &str, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$} {unit}"),
        None => "n/a".to_string(),
    }
}

fn write_pose(out: &mut String, title: &str, p: &Pose) {
    let m = p.to_homogeneous();
    let _ = writeln!(out, "  {title}");
    for r in 0..4 {
        let _ = writeln!(
            out,
            "    [{:9.5} {:9.5} {:9.5} {:10.2}]",
            m[(r, 0)],
            m[(r, 1)],
            m[(r, 2)],
            m[(r, 3)]
        );
    }
}

/// The readable report, ending with one `warning [code]: message` line per finding.
/// `reference` is a dual-boom location to compare a single-boom one against, when both
/// booms' readings were given.
pub fn location_text(
    loc: &Location,
    inputs: &Inputs,
    reference: Option<&Location>,
    findings: &[Finding],
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "jumbo locate: method {}  (rig {}, site {})",
        loc.method, inputs.rig.id, inputs.site.name
    );
    let _ = writeln!(
        out,
        "  O_C on the face   U = {}   V = {}",
        opt(loc.u, "mm", 2),
        opt(loc.v, "mm", 2)
    );
    let _ = writeln!(out, "  offset from axis  E = {}", opt(loc.e, "mm", 2));
    let _ = writeln!(out, "  muck height       H = {}", opt(loc.h, "mm", 2));
    let _ = writeln!(
        out,
        "  theta             left = {}   right = {}",
        opt(deg(loc.theta_left), "deg", 3),
        opt(deg(loc.theta_right), "deg", 3)
    );
    let _ = writeln!(
        out,
        "  pitch, roll       {} , {}",
        opt(deg(loc.pitch), "deg", 3),
        opt(deg(loc.roll), "deg", 3)
    );
    let _ = writeln!(
        out,
        "  L_L, L_R          {} , {}",
        opt(loc.l_left, "mm", 2),
        opt(loc.l_right, "mm", 2)
    );
    let _ = writeln!(
        out,
        "  face: left ahead of right by {}",
        opt(loc.left_ahead, "mm", 2)
    );
    if let Some(d) = &loc.dual {
        let root = if d.took_lower { "lower" } else { "upper" };
        let rule = match d.rule {
            jumbo::locate::RootRule::Agreement => "orientation agreement",
            jumbo::locate::RootRule::Lower => "lower root (paper's rule)",
        };
        let _ = writeln!(
            out,
            "  root: took the {root} root by {rule}; sides disagree by {:.3} deg (other root at ({:.1}, {:.1}) mm: {:.3} deg)",
            d.disagreement.to_degrees(),
            d.other_root.x,
            d.other_root.y,
            d.other_disagreement.to_degrees()
        );
    }
    if let Some(r) = &loc.residual {
        let verdict = if r.consistent {
            "consistent"
        } else {
            "NOT consistent"
        };
        let _ = writeln!(
            out,
            "  fit: {verdict} (max |r/sigma| = {:.2}, tolerance {:.2}; rms {:.2}; {} iterations)",
            r.max_normalized, r.tolerance, r.rms_normalized, r.iterations
        );
        for c in &r.conditions {
            let _ = writeln!(
                out,
                "    {:5} {:9} {:10.4} {:3}  ({:+.2} sigma)",
                c.side.name(),
                c.name,
                c.value,
                c.unit,
                c.normalized
            );
        }
    }
    for (side, p) in ["L", "R"].iter().zip(&loc.carriage_in_laser) {
        if let Some(p) = p {
            write_pose(
                &mut out,
                &format!("T_C^{side} (carriage in the {side} laser frame at theta = 0, eq. 6)"),
                p,
            );
        }
    }
    if let Some(p) = &loc.carriage_in_face {
        write_pose(
            &mut out,
            "T_C^G (carriage in face frame, mm; z = 0 at the left laser's face point)",
            p,
        );
    }
    if let Some(p) = &loc.pose_left {
        write_pose(&mut out, "T_C^GL", p);
    }
    if let Some(p) = &loc.pose_right {
        write_pose(&mut out, "T_C^GR", p);
    }
    if let (Some(reference), Some(est)) = (reference, &loc.carriage_in_face) {
        far_side_error(&mut out, loc, reference, est, inputs);
    }
    for f in findings {
        let _ = writeln!(out, "warning [{}]: {}", f.code, f.message);
    }
    out
}

/// For a single-boom location: how far a hole at the other laser point lands if the dual
/// method's θ on the positioning side is the truth (eq. 10: a rotation about the laser).
fn far_side_error(
    out: &mut String,
    loc: &Location,
    reference: &Location,
    est: &Pose,
    inputs: &Inputs,
) {
    let (side, truth) = if loc.theta_left.is_some() {
        (Side::Left, reference.pose_left.as_ref())
    } else {
        (Side::Right, reference.pose_right.as_ref())
    };
    let (Some(truth), Some(theta), Some(theta_true)) = (
        truth,
        loc.theta_left.or(loc.theta_right),
        if side == Side::Left {
            reference.theta_left
        } else {
            reference.theta_right
        },
    ) else {
        return;
    };
    let other = inputs.site.laser(side.other());
    let point = nalgebra::Point3::new(other.x, other.y, 0.0);
    let landed = truth * (est.inverse() * point);
    let _ = writeln!(
        out,
        "  vs dual theta_{} = {:.3} deg: a hole at the {} laser point lands {:.1} mm off (theta error {:.3} deg)",
        if side == Side::Left { "L" } else { "R" },
        theta_true.to_degrees(),
        side.other(),
        (landed - point).norm(),
        (theta - theta_true).to_degrees()
    );
}
