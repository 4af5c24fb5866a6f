//! `jumbo park` end to end on small grids: the best spot is at least as good as the given
//! one and no candidate beats it by the stated order, with and without screening; its
//! readings give exactly the advertised plan through `jumbo plan`; every candidate's readings
//! locate back to its pose; the V cut, blastable from no spot, and why; the JSON's fields;
//! bad grids exit 2; `jumbo plan`'s refusal names `jumbo park`.

use assert_cmd::Command;
use serde_json::Value;

fn jumbo() -> Command {
    Command::cargo_bin("jumbo").unwrap()
}

/// `jumbo park --json` with `args`, parsed.
fn park(args: &[&str]) -> Value {
    let out = jumbo()
        .arg("park")
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The stated order's key: smaller is better (marked, not blastable, fewer holes, longer).
fn key(c: &Value) -> (bool, bool, i64, f64) {
    (
        c["marked"].as_bool().unwrap(),
        !c["blastable"].as_bool().unwrap(),
        -c["planned"].as_i64().unwrap(),
        c["makespan_s"].as_f64().unwrap_or(f64::INFINITY),
    )
}

fn no_worse(a: &Value, b: &Value) -> bool {
    let (ka, kb) = (key(a), key(b));
    (ka.0, ka.1, ka.2) < (kb.0, kb.1, kb.2)
        || ((ka.0, ka.1, ka.2) == (kb.0, kb.1, kb.2) && ka.3 <= kb.3)
}

/// A grid around the paper's parking (5439 mm, 49 mm left).
const AROUND_PAPER: &[&str] = &["--distance", "5200:5600:200", "--offset", "-50:150:100"];

#[test]
fn the_best_spot_is_no_worse_than_the_given_one_and_none_beats_it() {
    let mut args = AROUND_PAPER.to_vec();
    args.push("--no-screen");
    let d = park(&args);
    assert_eq!(d["screen"], false);
    let best = &d["best"];
    let candidates = d["candidates"].as_array().unwrap();
    // The given spot first, then the grid's 3 × 3.
    assert_eq!(candidates.len(), 10);
    let given = &candidates[0];
    assert_eq!(given["given"], true);
    assert!(no_worse(best, given), "{best} vs {given}");
    for c in candidates {
        assert!(no_worse(best, c), "{c} beats the best {best}");
    }
    assert_eq!(best["rank"], 1);
    // Screened: the same best, and every spot it planned comes out as without screening.
    let s = park(AROUND_PAPER);
    assert_eq!(s["screen"], true);
    for f in [
        "distance_mm",
        "offset_mm",
        "yaw_deg",
        "planned",
        "makespan_s",
    ] {
        assert_eq!(s["best"][f], best[f], "{f}");
    }
    let mut screened = 0;
    for (a, b) in s["candidates"].as_array().unwrap().iter().zip(candidates) {
        assert!(b["screened"].is_null());
        if let Some(why) = a["screened"].as_str() {
            assert!(why.len() > 10 && a["rank"].is_null() && a["planned"].is_null());
            screened += 1;
        } else {
            assert_eq!(
                (&a["planned"], &a["makespan_s"]),
                (&b["planned"], &b["makespan_s"])
            );
        }
    }
    assert!(screened >= 1, "nothing screened on {AROUND_PAPER:?}");
}

fn readings_arg(v: &Value) -> String {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| format!("{:?}", x.as_f64().unwrap()))
        .collect::<Vec<_>>()
        .join(",")
}

#[test]
fn planning_with_the_best_spots_readings_gives_the_advertised_plan() {
    let d = park(AROUND_PAPER);
    let best = &d["best"];
    let out = jumbo()
        .args(["plan", "--json", "--allow-incomplete"])
        .arg(format!("--left={}", readings_arg(&best["left"])))
        .arg(format!("--right={}", readings_arg(&best["right"])))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let plan: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(plan["blastable"], best["blastable"]);
    assert_eq!(plan["summary"]["holes_planned"], best["planned"]);
    let minutes = plan["summary"]["makespan_min"].as_f64().unwrap();
    let advertised = best["makespan_s"].as_f64().unwrap() / 60.0;
    assert!(
        (minutes - advertised).abs() < 1e-3,
        "{minutes} vs {advertised}"
    );
}

#[test]
fn a_spot_the_booms_cannot_align_from_says_how_far_off_and_which_joints_held() {
    // 3.5 m back, the feeds cannot reach back to the lasers' targets.
    let d = park(&["--distance", "3500", "--offset", "0"]);
    let c = &d["candidates"][1];
    assert!(c["left"].is_null() || c["right"].is_null(), "{c}");
    let why = c["no_plan"].as_str().unwrap_or_default();
    assert!(
        why.contains("align with its laser (")
            && why.contains("best attempt misses by")
            && why.contains("joints at a limit: ")
            && why.contains("d6"),
        "{why}"
    );
}

#[test]
fn every_candidates_readings_locate_back_to_its_pose() {
    let d = park(&[
        "--distance",
        "4900:5500:600",
        "--offset",
        "-100:100:200",
        "--yaw",
        "-1:1:2",
    ]);
    let mut aligned = 0;
    for c in d["candidates"].as_array().unwrap() {
        if c["left"].is_null() || c["right"].is_null() {
            assert_eq!(c["planned"], 0);
            continue;
        }
        aligned += 1;
        let out = jumbo()
            .args(["locate", "--json"])
            .arg(format!("--left={}", readings_arg(&c["left"])))
            .arg(format!("--right={}", readings_arg(&c["right"])))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let loc: Value = serde_json::from_slice(&out.stdout).unwrap();
        for i in 0..3 {
            for j in 0..4 {
                let (a, b) = (
                    loc["pose"][i][j].as_f64().unwrap(),
                    c["pose"][i][j].as_f64().unwrap(),
                );
                assert!((a - b).abs() < 1e-6, "pose[{i}][{j}] {a} vs {b} at {c}");
            }
        }
    }
    assert!(aligned >= 4, "only {aligned} spots aligned");
}

#[test]
fn from_a_spot_too_close_for_the_burn_cut_park_finds_a_blastable_one_that_plan_agrees_with() {
    // The readings an operator would see 4.5 m back on the centreline.
    let close = park(&["--distance", "4500", "--offset", "0"]);
    let c = &close["candidates"][1];
    let left = format!("--left={}", readings_arg(&c["left"]));
    let right = format!("--right={}", readings_arg(&c["right"]));
    let dir = tempfile::tempdir().unwrap();
    let plan = |l: &str, r: &str| {
        jumbo()
            .current_dir(dir.path())
            .args(["plan", "--json", "--output", "plan.ron"])
            .arg(l)
            .arg(r)
            .output()
            .unwrap()
    };
    let refused = plan(&left, &right);
    assert_eq!(refused.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("jumbo park"));
    // From there, park finds a blastable spot further back.
    let d = park(&[
        &left,
        &right,
        "--distance",
        "5000:5500:500",
        "--offset",
        "0",
    ]);
    let given = &d["candidates"][0];
    assert!(
        (given["distance_mm"].as_f64().unwrap() - 4500.0).abs() < 1.0,
        "{given}"
    );
    assert_eq!(given["blastable"], false);
    let best = &d["best"];
    assert_eq!(best["blastable"], true, "{best}");
    // And `jumbo plan` from the best spot's readings plans exactly that round.
    let out = plan(
        &format!("--left={}", readings_arg(&best["left"])),
        &format!("--right={}", readings_arg(&best["right"])),
    );
    assert_plans_as_advertised(&out, best, true);
}

/// `jumbo plan --json`'s `out` is the plan `jumbo park` advertised as `best`: its verdict,
/// the same holes planned and the same makespan.
fn assert_plans_as_advertised(out: &std::process::Output, best: &Value, blastable: bool) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let p: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(p["blastable"], blastable);
    assert_eq!(p["summary"]["holes_planned"], best["planned"]);
    let minutes = p["summary"]["makespan_min"].as_f64().unwrap();
    let advertised = best["makespan_s"].as_f64().unwrap() / 60.0;
    assert!(
        (minutes - advertised).abs() < 1e-3,
        "{minutes} vs {advertised}"
    );
}

const V_CUT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/patterns/paper-roadway-v.ron");

#[test]
fn the_v_cut_is_blastable_from_no_spot_and_the_best_spots_plan_is_the_advertised_one() {
    let d = park(&[
        "--pattern",
        V_CUT,
        "--distance",
        "4400:5600:400",
        "--offset",
        "-100:100:200",
    ]);
    let given = &d["candidates"][0];
    assert_eq!(given["blastable"], false);
    assert!(given["unreachable"].as_u64().unwrap() >= 6);
    for c in d["candidates"].as_array().unwrap() {
        assert_ne!(c["blastable"], true, "{c}");
    }
    // Why: at collaring the feed of every cut hole, on either boom, stands a metre in the
    // rock whatever the spot.
    let lost = d["undrillable"].as_array().unwrap();
    for hole in ["C1", "C2", "C3", "C4", "C5", "C6"] {
        for boom in ["left", "right"] {
            let e = lost
                .iter()
                .find(|e| e["hole"] == hole && e["boom"] == boom)
                .unwrap_or_else(|| panic!("{hole} {boom} not in {lost:?}"));
            assert!(e["depth_mm"].as_f64().unwrap() > 1000.0, "{e}");
        }
    }
    assert_eq!(lost.len(), 12, "{lost:?}");
    // The best is the spot with the most holes; `jumbo plan` from its readings refuses the
    // round (exit 3, naming `jumbo park`) and, allowed, plans exactly what park advertised.
    let best = &d["best"];
    assert!(best["planned"].as_u64().unwrap() >= given["planned"].as_u64().unwrap());
    let plan = |extra: &[&str]| {
        jumbo()
            .args(["plan", "--json", "--pattern", V_CUT])
            .args(extra)
            .arg(format!("--left={}", readings_arg(&best["left"])))
            .arg(format!("--right={}", readings_arg(&best["right"])))
            .output()
            .unwrap()
    };
    let refused = plan(&[]);
    assert_eq!(refused.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("jumbo park"));
    let out = plan(&["--allow-incomplete"]);
    assert_plans_as_advertised(&out, best, false);
}

#[test]
fn the_text_says_which_holes_no_spot_can_drill_and_why_spots_were_screened() {
    let out = jumbo()
        .args([
            "park",
            "--pattern",
            V_CUT,
            "--distance",
            "4500:5500:500",
            "--offset",
            "0",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("no spot can drill C1, C2, C3, C4, C5, C6"),
        "{text}"
    );
    assert!(text.contains("NOT blastable"), "{text}");
    // A wider grid cannot help, so the report does not suggest one.
    assert!(!text.contains("widen the grid"), "{text}");
    // The burn cut fits: no such line.
    let out = jumbo()
        .args(["park", "--distance", "5500", "--offset", "0"])
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&out.stdout).contains("no spot can drill"));
}

#[test]
fn plan_names_park_when_it_refuses_a_round_and_not_when_it_plans_one() {
    let refused = jumbo().args(["plan", "--pattern", V_CUT]).output().unwrap();
    assert_eq!(refused.status.code(), Some(3));
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        err.contains("jumbo park") && err.contains("--pattern"),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    let planned = jumbo()
        .current_dir(dir.path())
        .args(["plan", "--json"])
        .output()
        .unwrap();
    assert!(planned.status.success());
    assert!(!String::from_utf8_lossy(&planned.stderr).contains("jumbo park"));
}

/// Every finite number in `v`, or a panic naming a non-number where one is due.
fn all_numbers_finite(v: &Value) {
    match v {
        Value::Number(n) => assert!(n.as_f64().unwrap().is_finite()),
        Value::Array(a) => a.iter().for_each(all_numbers_finite),
        Value::Object(o) => o.values().for_each(all_numbers_finite),
        _ => {}
    }
}

#[test]
fn the_json_has_every_listed_field_and_only_finite_numbers() {
    let d = park(&["--distance", "4000:5400:1400", "--offset", "0"]);
    for top in ["best", "candidates", "seconds"] {
        assert!(d.get(top).is_some(), "no {top}");
    }
    let fields = [
        "distance_mm",
        "offset_mm",
        "yaw_deg",
        "muck_mm",
        "pose",
        "left",
        "right",
        "blastable",
        "planned",
        "unreachable",
        "makespan_s",
        "amplification",
        "hole_error_mm",
    ];
    for c in d["candidates"].as_array().unwrap() {
        for f in fields {
            assert!(c.get(f).is_some(), "no {f} in {c}");
        }
        assert_eq!(c["pose"].as_array().unwrap().len(), 4);
        assert_eq!(c["pose"][3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    }
    all_numbers_finite(&d);
}

#[test]
fn bad_grid_specs_exit_2() {
    for (flag, spec) in [
        ("--distance", "5000:4000:100"),
        ("--distance", "4000:5000:0"),
        ("--distance", "4000:5000"),
        ("--distance", "abc"),
        ("--distance", "-100:500:100"),
        ("--yaw", "-60:0:10"),
        ("--offset", "-5000:5000:1"),
        ("--distance", "1:2:3:4"),
    ] {
        let out = jumbo().args(["park", flag, spec]).output().unwrap();
        assert_eq!(
            out.status.code(),
            Some(2),
            "{flag} {spec}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn the_csv_is_the_same_at_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let mut texts = Vec::new();
    for (threads, screen) in [("1", ""), ("2", ""), ("2", "--no-screen")] {
        let path = dir.path().join(format!("park-{threads}{screen}.csv"));
        let out = jumbo()
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "park",
                "--distance",
                "4800:5600:400",
                "--offset",
                "0:100:100",
            ])
            .args((!screen.is_empty()).then_some(screen))
            .arg("--csv")
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        texts.push(std::fs::read_to_string(&path).unwrap());
    }
    assert_eq!(texts[0], texts[1]);
    let header: Vec<&str> = texts[0].lines().next().unwrap().split(',').collect();
    assert_eq!(header.last(), Some(&"screened"));
    // The header, the given spot and the grid's 3 × 2.
    assert_eq!(texts[0].lines().count(), 1 + 1 + 6);
    assert!(texts[0].lines().nth(1).unwrap().split(',').nth(1) == Some("true"));
    // A screened-out row ends with its reason, quoted; without screening none does, and every
    // row is ranked.
    let quoted = |t: &str| t.lines().filter(|l| l.ends_with('"')).count();
    assert!(quoted(&texts[0]) >= 1, "{}", texts[0]);
    assert_eq!(quoted(&texts[2]), 0, "{}", texts[2]);
    assert!(texts[2].lines().skip(1).all(|l| !l.starts_with(',')));
}

#[test]
fn the_svg_heat_map_has_a_panel_per_yaw_and_marks_the_best_spot() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("park.svg");
    let out = jumbo()
        .args([
            "park",
            "--distance",
            "5500",
            "--offset",
            "0",
            "--yaw",
            "-1:1:1",
            "--svg",
        ])
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(
        svg.starts_with("<svg") || svg.starts_with("<?xml"),
        "{}",
        &svg[..80]
    );
    assert!(svg.contains("yaw -1°") && svg.contains("yaw 0°") && svg.contains("yaw 1°"));
    // 5.5 m, square, on the centreline beats the paper's spot (yaw -0.5°, 49 mm left).
    assert!(svg.contains("best"));
}
