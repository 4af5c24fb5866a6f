//! Holes a boom can never drill because of where the other boom can stand (its park and
//! every hole it reaches), through the real binary: such a hole is ruled out before the
//! sequencer, with the reason, and a round the sequencer used to refuse for the parks now
//! plans.

mod common;

use common::cli::{jumbo, plan_ok};

/// `jumbo park --json` at one spot: its left and right readings, comma-separated.
fn readings_at(distance: &str, offset: &str) -> (String, String) {
    let out = jumbo(&[
        "park",
        "--json",
        "--distance",
        distance,
        &format!("--offset={offset}"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let spot = v["candidates"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| !c["given"].as_bool().unwrap_or(false))
        .unwrap()
        .clone();
    let side = |k: &str| {
        spot[k]
            .as_array()
            .unwrap_or_else(|| panic!("{k} cannot align: {spot}"))
            .iter()
            .map(|x| format!("{:.9}", x.as_f64().unwrap()))
            .collect::<Vec<_>>()
            .join(",")
    };
    (side("left"), side("right"))
}

#[test]
fn a_cut_hole_blocked_by_the_parks_on_both_booms_is_named_with_its_reason() {
    // 5 m back and 200 mm right of the centreline, the right boom's park blocks R2, C2 and
    // C3 on the left boom, and the left boom's park blocks them on the right boom, each
    // also within the margin of every hole the other boom can drill.
    let (left, right) = readings_at("5000", "-200");
    let dir = tempfile::tempdir().unwrap();
    let out_path = dir.path().join("plan.ron");
    let out = jumbo(&[
        "plan",
        &format!("--left={left}"),
        &format!("--right={right}"),
        "-o",
        out_path.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(!out_path.exists());
    for want in [
        "no boom can drill cut or relief hole R2, C2, C3",
        "left boom: standing there it comes within the boom-to-boom margin of the right boom at park",
        "right boom: standing there it comes within the boom-to-boom margin of the left boom at park",
        "so no timing can drill it",
    ] {
        assert!(err.contains(want), "wanted '{want}' in:\n{err}");
    }
    // `jumbo park` proves the same of that spot before planning it.
    let out = jumbo(&["park", "--json", "--distance", "5000", "--offset=-200"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let text = v["candidates"].to_string();
    assert!(
        text.contains("no boom can drill cut or relief hole R2, C2, C3"),
        "{text}"
    );
}

#[test]
fn a_generated_round_the_parks_used_to_stall_plans_and_checks() {
    // 49 holes with 38 mm bits on a 4.8 × 3.6 m arch: C2 and R2 on the left boom are within
    // the margin of the right boom at park and at every right hole, and so are C1 and R1 on
    // the right boom; kept as options, the search ended with orders no timing could finish.
    // Ruled out, each goes to the other boom.
    let dir = tempfile::tempdir().unwrap();
    let pattern = dir.path().join("p.ron");
    let plan = dir.path().join("plan.ron");
    let out = jumbo(&[
        "pattern",
        "generate",
        "--profile",
        "arch:4800x3600:1200",
        "--bit-dia",
        "38",
        "--round",
        "2800",
        "-o",
        pattern.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    plan_ok(&plan, &["--pattern", pattern.to_str().unwrap()]);
    let out = jumbo(&["check", plan.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&plan).unwrap();
    let parsed: jumbo::plan::file::PlanFile = jumbo::ron_text::parse(&text, "plan.ron").unwrap();
    let boom_of = |id: &str| {
        parsed
            .holes
            .iter()
            .find(|h| h.id == id)
            .map(|h| h.boom)
            .unwrap_or_else(|| panic!("{id} not planned"))
    };
    use jumbo::rig::Side::{Left, Right};
    for (id, side) in [("C2", Right), ("R2", Right), ("C1", Left), ("R1", Left)] {
        assert_eq!(boom_of(id), side, "{id}");
    }
}
