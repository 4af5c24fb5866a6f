//! `jumbo locate` warns when the readings disagree: the paper's own readings, by either
//! method, in the text report and in `--json`; readings made from a true pose stay silent.

mod common;

use assert_cmd::Command;
use common::{Scene, ideal_readings};
use jumbo::rig::paper_rig;
use jumbo::site::paper_site;
use serde_json::Value;

fn locate(args: &[&str]) -> String {
    let out = Command::cargo_bin("jumbo")
        .unwrap()
        .arg("locate")
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "jumbo locate {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn warning_lines(text: &str) -> Vec<&str> {
    text.lines()
        .filter(|l| l.starts_with("warning ["))
        .collect()
}

#[test]
fn the_papers_readings_warn_by_both_methods() {
    for method in ["dual", "fused"] {
        let text = locate(&["--method", method]);
        let lines = warning_lines(&text);
        assert_eq!(lines.len(), 2, "{method}: {text}");
        assert!(
            lines[0].starts_with("warning [inconsistent-readings]: the left and right booms' readings give carriage orientations 8.4 deg apart (more than 4.2 deg"),
            "{method}: {}",
            lines[0]
        );
        assert!(
            lines[1].starts_with("warning [inconsistent-readings]: the fused fit misses "),
            "{method}: {}",
            lines[1]
        );
        assert!(lines[1].contains("tolerance 3.0 sigma"), "{}", lines[1]);
    }
}

#[test]
fn json_carries_the_warnings_as_code_and_message() {
    let v: Value = serde_json::from_str(&locate(&["--method", "fused", "--json"])).unwrap();
    let w = v["warnings"].as_array().expect("warnings array");
    assert_eq!(w.len(), 2, "{w:?}");
    for f in w {
        assert_eq!(f["code"], "inconsistent-readings");
        assert!(
            f["message"]
                .as_str()
                .is_some_and(|m| m.contains("sigma") || m.contains("deg"))
        );
    }
}

#[test]
fn readings_aimed_from_a_true_pose_give_no_warning() {
    let (rig, site) = (paper_rig(), paper_site());
    let scene = Scene {
        muck_mm: 200.0,
        offset_mm: 80.0,
        distance_mm: 5000.0,
        roll_deg: 1.5,
        pitch_deg: -1.0,
        yaw_deg: 2.0,
        left_ahead_mm: 60.0,
    };
    let (left, right) = ideal_readings(&rig, &site, &scene).unwrap();
    let csv = |r: [f64; 6]| r.map(|v| format!("{v:.9}")).join(",");
    let (left, right) = (csv(left), csv(right));
    for method in ["dual", "fused"] {
        let text = locate(&["--method", method, "--left", &left, "--right", &right]);
        assert_eq!(warning_lines(&text), Vec::<&str>::new(), "{method}: {text}");
        let json = locate(&[
            "--method", method, "--left", &left, "--right", &right, "--json",
        ]);
        let v: Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["warnings"], serde_json::json!([]), "{method}");
    }
}
