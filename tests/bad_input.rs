//! Bad input: each case exits with code 2 and a one-line cause, and never panics.

use assert_cmd::Command;

const PAPER_LEFT: &str = "-25.840,-9.624,0.309,9.185,28.330,1183.680";
const PAPER_RIGHT: &str = "25.356,-10.063,0.369,9.053,-28.969,1097.002";

/// Runs jumbo, expects exit code 2, and returns the first stderr line.
fn fails_with_2(args: &[&str]) -> String {
    let out = Command::cargo_bin("jumbo")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(
        out.status.code(),
        Some(2),
        "jumbo {args:?}: stderr {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr.lines().next().unwrap_or_default().to_string()
}

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let p = dir.path().join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn readings_of_the_wrong_count() {
    let line = fails_with_2(&["locate", "--left", "1,2,3", "--right", PAPER_RIGHT]);
    assert!(
        line.contains("expected 6") && line.contains("got 3"),
        "{line}"
    );
}

#[test]
fn non_numeric_reading() {
    let line = fails_with_2(&[
        "locate",
        "--left",
        "-25.8,x,0.3,9.1,28.3,1183",
        "--right",
        PAPER_RIGHT,
    ]);
    assert!(
        line.contains("r2") && line.contains("'x' is not a number"),
        "{line}"
    );
}

#[test]
fn nan_reading() {
    let line = fails_with_2(&[
        "locate",
        "--left",
        "NaN,-9.624,0.309,9.185,28.330,1183.680",
        "--right",
        PAPER_RIGHT,
    ]);
    assert!(
        line.contains("r1") && line.contains("not a finite number"),
        "{line}"
    );
}

#[test]
fn nan_reading_in_an_observation_file() {
    let dir = tempfile::tempdir().unwrap();
    let obs = write(
        &dir,
        "obs.ron",
        "Observation(left: Some((NaN, 0, 0, 0, 0, 100)), right: Some((0, 0, 0, 0, 0, 100)))",
    );
    let line = fails_with_2(&["locate", "--obs", &obs]);
    assert!(
        line.contains("left boom reading r1") && line.contains("not a finite number"),
        "{line}"
    );
}

#[test]
fn reading_outside_its_joint_range_names_joint_value_and_range() {
    // r1 = 30 puts the left swing at θ1 = −30°, outside (−14, 47).
    let line = fails_with_2(&[
        "locate",
        "--left",
        "30,-9.624,0.309,9.185,28.330,1183.680",
        "--right",
        PAPER_RIGHT,
    ]);
    assert!(line.contains("left boom reading r1"), "{line}");
    assert!(
        line.contains("theta1") && line.contains("-30.000 deg") && line.contains("(-14, 47)"),
        "{line}"
    );
    // The feed: r6 = 2000 puts d6 at 3739 mm, outside (1739, 3039).
    let line = fails_with_2(&[
        "locate",
        "--left",
        PAPER_LEFT,
        "--right",
        "25.356,-10.063,0.369,9.053,-28.969,2000",
    ]);
    assert!(
        line.contains("right boom reading r6")
            && line.contains("d6")
            && line.contains("3739.000 mm"),
        "{line}"
    );
}

#[test]
fn lasers_no_carriage_position_can_satisfy() {
    let dir = tempfile::tempdir().unwrap();
    let site = write(
        &dir,
        "site.ron",
        r#"Site(name: "far", laser_left_mm: (1645.0, 1875.0), laser_right_mm: (-9000.0, 1840.0),
               profile: Rect(width_mm: 20000.0, height_mm: 5000.0))"#,
    );
    let line = fails_with_2(&["locate", "--site", &site]);
    assert!(
        line.contains("no carriage position satisfies both lasers"),
        "{line}"
    );
    assert!(
        line.contains("L_L = 1609.7 mm")
            && line.contains("L_R = 1639.0 mm")
            && line.contains("|O_L O_R| = 10645.1 mm"),
        "{line}"
    );
}

#[test]
fn missing_file() {
    let line = fails_with_2(&["locate", "--rig", "/nonexistent/rig.ron"]);
    assert!(line.contains("cannot read /nonexistent/rig.ron"), "{line}");
}

#[test]
fn malformed_ron_points_at_file_line_column() {
    let dir = tempfile::tempdir().unwrap();
    let text = jumbo::rig::PAPER_RIG_RON
        .replace("carriage_height_mm: 1256.0,", "carriage_hieght_mm: 1256.0,");
    let line_no = text
        .lines()
        .position(|l| l.contains("carriage_hieght_mm"))
        .unwrap()
        + 1;
    let rig = write(&dir, "rig.ron", &text);
    let line = fails_with_2(&["locate", "--rig", &rig]);
    assert!(line.contains(&format!("rig.ron:{line_no}:5:")), "{line}");
    assert!(line.contains("carriage_hieght_mm"), "{line}");
}

#[test]
fn ron_syntax_error_points_at_file_line_column() {
    let dir = tempfile::tempdir().unwrap();
    let site = write(
        &dir,
        "site.ron",
        "Site(\n  name: \"x\",\n  laser_left_mm: (1645.0 1875.0),\n)",
    );
    let line = fails_with_2(&["locate", "--site", &site]);
    assert!(line.contains("site.ron:3:"), "{line}");
}

#[test]
fn impossible_rig_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let text =
        jumbo::rig::PAPER_RIG_RON.replacen("range: (-14.0, 47.0)", "range: (47.0, -14.0)", 1);
    let rig = write(&dir, "rig.ron", &text);
    let line = fails_with_2(&["locate", "--rig", &rig]);
    assert!(
        line.contains("left boom, joint theta1: range (47, -14) is empty"),
        "{line}"
    );
}

#[test]
fn unknown_method() {
    let line = fails_with_2(&["locate", "--method", "triple"]);
    assert!(
        line.contains("invalid value 'triple'") && line.contains("--method"),
        "{line}"
    );
}

#[test]
fn single_boom_without_its_readings() {
    let line = fails_with_2(&["locate", "--method", "single-right", "--left", PAPER_LEFT]);
    assert!(line.contains("needs the right boom's readings"), "{line}");
}

#[test]
fn a_reader_that_stops_early_is_not_a_crash() {
    // `jumbo plan | head -1`: the report outlives its reader. The read end is closed
    // before jumbo has planned, so its first line already meets a broken pipe. The plan
    // file is written before the report, so it is complete, and jumbo ends quietly.
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("plan.ron");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("jumbo"))
        .args(["plan", "-o", plan.to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{:?}: {stderr}", out.status);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(std::fs::read_to_string(&plan).unwrap().contains("schema"));
}
