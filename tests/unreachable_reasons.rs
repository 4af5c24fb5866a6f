//! Unreachable reasons through the real binary: a target that only the planning margin
//! blocks is blamed on the margin (never on relaxed limits or the workspace), and a target
//! past a joint limit names the joint and how far past it would go.

use assert_cmd::Command;
use serde_json::Value;

fn run(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("jumbo")
        .unwrap()
        .args(args)
        .output()
        .unwrap()
}

fn json(out: &std::process::Output) -> Value {
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{e}: {}\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

/// Words that claim a widened-limit solve failed or was needed.
fn blames_limits(reason: &str) -> bool {
    ["relaxed", "widened", "workspace", "would need"]
        .iter()
        .any(|w| reason.contains(w))
}

/// Whether `reason` names a joint and how far past its limit it would go, in its unit.
fn names_joint_and_excess(reason: &str) -> bool {
    reason.split("joint ").skip(1).any(|s| {
        let words: Vec<&str> = s.split_whitespace().collect();
        words.len() >= 9
            && words[1..3] == ["would", "need"]
            && words[3].parse::<f64>().is_ok()
            && words[5].parse::<f64>().is_ok_and(|v| v > 0.0)
            && ["mm", "deg"].contains(&words[6])
            && words[7..9] == ["past", "its"]
    })
}

/// Straight ahead of the right boom: the reference position (reached), 3037 mm of feed (in
/// the 5 mm margin), 3045.7 mm (6.7 mm past the 3039 mm maximum), a line 5 m above the base.
const TARGETS: &str = "x,y,z,ux,uy,uz\n\
    4653,0,476,1,0,0\n\
    5951,0,476,1,0,0\n\
    5959.7,0,476,1,0,0\n\
    8000,0,5000,1,0,0\n";

#[test]
fn ik_blames_the_margin_only_where_a_margin_free_solve_reaches() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("targets.csv");
    std::fs::write(&file, TARGETS).unwrap();
    let file = file.display().to_string();
    let base = ["ik", "--boom", "right", "--targets", &file, "--json"];
    let free = json(&run(&base));
    let mut margined = base.to_vec();
    margined.extend(["--margin-deg", "0.5", "--margin-mm", "5"]);
    let held = json(&run(&margined));
    let (free, held) = (
        free["results"].as_array().unwrap(),
        held["results"].as_array().unwrap(),
    );
    let reasons: Vec<&str> = held.iter().filter_map(|r| r["reason"].as_str()).collect();
    assert_eq!(reasons.len(), 3, "{held:?}");
    let mut margin_only = 0;
    for (f, h) in free.iter().zip(held) {
        let Some(reason) = h["reason"].as_str() else {
            continue;
        };
        if f["reason"].is_null() {
            margin_only += 1;
            assert!(reason.contains("planning margin"), "{reason}");
            assert!(!blames_limits(reason), "{reason}");
        }
    }
    assert_eq!(margin_only, 1);
    assert!(
        reasons.iter().any(|r| names_joint_and_excess(r)),
        "{reasons:?}"
    );
    assert!(
        reasons[1].starts_with("joint d6 would need 3045.7 mm, 6.7 mm past its max 3039.0 mm"),
        "{}",
        reasons[1]
    );
    assert!(
        reasons[2].starts_with("outside the boom's workspace: proven out of reach even with"),
        "{}",
        reasons[2]
    );
}

/// The paper's rig with both IK margins set to zero.
fn rig_without_margins(dir: &tempfile::TempDir) -> String {
    let text = std::fs::read_to_string("examples/paper/rig.ron").unwrap();
    let end = text.rfind(')').unwrap();
    let text = format!(
        "{}    planning: Some((ik_margin_deg: 0.0, ik_margin_mm: 0.0)),\n)\n",
        &text[..end]
    );
    let p = dir.path().join("rig.ron");
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// `jumbo plan --json` of the V-cut round, its exit code 0 or 3 (a round that cannot be
/// blasted as planned): the unreachable holes' (id, reason).
fn unreachable(extra: &[&str]) -> Vec<(String, String)> {
    let mut args = vec![
        "plan",
        "--pattern",
        "patterns/paper-roadway-v.ron",
        "--json",
    ];
    args.extend(extra);
    let out = run(&args);
    assert!(
        matches!(out.status.code(), Some(0 | 3)),
        "{:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    json(&out)["unreachable"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| {
            (
                u["id"].as_str().unwrap().to_string(),
                u["reason"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn plan_never_blames_relaxed_limits_for_a_hole_a_margin_free_plan_reaches() {
    let dir = tempfile::tempdir().unwrap();
    let rig = rig_without_margins(&dir);
    let held = unreachable(&[]);
    let free: Vec<String> = unreachable(&["--rig", &rig])
        .into_iter()
        .map(|(id, _)| id)
        .collect();
    let mut margin_only = 0;
    for (id, reason) in &held {
        assert!(
            !reason.contains("even with its joint limits relaxed"),
            "{id}: {reason}"
        );
        if !free.contains(id) {
            margin_only += 1;
            assert!(
                reason.contains("only the 0.5 deg planning margin"),
                "{id}: {reason}"
            );
            assert!(!reason.contains("workspace"), "{id}: {reason}");
        }
    }
    assert!(margin_only >= 1, "{held:?} vs {free:?}");
    assert!(
        held.iter().any(|(_, r)| names_joint_and_excess(r)),
        "{held:?}"
    );
}
