//! `jumbo check` as the gate to the rig, through the real binary: every corruption of a
//! plan that a rig would act on is refused with exit 1, naming the hole and the field;
//! harmless edits pass; a consistent plan of a round that is not blastable exits 3 unless
//! `--allow-incomplete`.

mod common;

use common::cli::{default_plan, jumbo, v_plan};
use jumbo::pattern::HoleKind;
use jumbo::plan::file::{PlanFile, Unplanned};

/// `jumbo check` on `text` (extra `args` after the path): (exit code, stdout, stderr).
fn check_text(text: &str, args: &[&str]) -> (i32, String, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.ron");
    std::fs::write(&path, text).unwrap();
    let mut all = vec!["check", path.to_str().unwrap()];
    all.extend_from_slice(args);
    let out = jumbo(&all);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Asserts that `plan` is refused with exit 1 and a message holding every one of `want`.
fn refused(plan: &PlanFile, want: &[&str]) -> String {
    let (code, _, err) = check_text(&jumbo::plan::file::to_ron(plan).unwrap(), &[]);
    assert_eq!(code, 1, "check should refuse the plan:\n{err}");
    for w in want {
        assert!(err.contains(w), "wanted '{w}' in:\n{err}");
    }
    err
}

fn mutated(f: impl FnOnce(&mut PlanFile)) -> PlanFile {
    let mut p = default_plan().1.clone();
    f(&mut p);
    p
}

#[test]
fn the_default_plan_passes() {
    let (code, out, err) = check_text(&default_plan().0, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("plan OK"), "{out}");
}

#[test]
fn harmless_edits_pass() {
    let text = &default_plan().0;
    // Whitespace: every line re-indented, blank lines between.
    let spaced: String = text
        .lines()
        .map(|l| format!("\t  {}\n\n", l.trim_start()))
        .collect();
    // Comments after every opening bracket.
    let commented = text
        .replace("(\n", "( // a note\n")
        .replace("[\n", "[ /* x */\n");
    // Field order: the summary moved before the holes, the warnings to the front.
    let plan = &default_plan().1;
    let summary = ron::ser::to_string(&plan.summary).unwrap();
    let warnings = ron::ser::to_string(&plan.warnings).unwrap();
    let reordered = text.replacen(
        "schema:",
        &format!("summary: {summary},\n    warnings: {warnings},\n    schema:"),
        1,
    );
    let summary_at = reordered.rfind("\n    summary:").unwrap();
    let warnings_at = reordered.rfind("\n    warnings:").unwrap();
    let reordered = format!("{}\n)\n", &reordered[..warnings_at.min(summary_at)]);
    for (name, t) in [
        ("whitespace", spaced),
        ("comments", commented),
        ("field order", reordered),
    ] {
        assert_ne!(&t, text, "{name}: the edit did not apply");
        let (code, _, err) = check_text(&t, &[]);
        assert_eq!(code, 0, "{name}: {err}");
    }
}

#[test]
fn non_finite_numbers_are_refused_by_field_and_hole() {
    let id = default_plan().1.holes[2].id.clone();
    let hole = format!("hole {id}");
    for (field, f) in [
        (
            "holes[2].collar_mm[0]",
            Box::new(|p: &mut PlanFile| p.holes[2].collar_mm[0] = f64::NAN)
                as Box<dyn Fn(&mut PlanFile)>,
        ),
        (
            "holes[2].readings[3]",
            Box::new(|p: &mut PlanFile| p.holes[2].readings[3] = f64::NAN),
        ),
        (
            "holes[2].start_s",
            Box::new(|p: &mut PlanFile| p.holes[2].start_s = f64::NAN),
        ),
        (
            "holes[2].end_s",
            Box::new(|p: &mut PlanFile| p.holes[2].end_s = f64::INFINITY),
        ),
        (
            "holes[2].depart_s",
            Box::new(|p: &mut PlanFile| p.holes[2].depart_s = f64::NAN),
        ),
        (
            "holes[2].length_mm",
            Box::new(|p: &mut PlanFile| p.holes[2].length_mm = f64::NAN),
        ),
        (
            "holes[2].joints[4]",
            Box::new(|p: &mut PlanFile| p.holes[2].joints[4] = f64::NEG_INFINITY),
        ),
        (
            "holes[2].depart_s",
            Box::new(|p: &mut PlanFile| p.holes[2].depart_s = f64::INFINITY),
        ),
    ] {
        let err = refused(&mutated(|p| f(p)), &[field, "not a finite number"]);
        assert!(err.contains(&hole), "{field}: {err}");
    }
    for (field, f) in [
        (
            "park_joints[1][2]",
            Box::new(|p: &mut PlanFile| p.park_joints[1][2] = f64::NAN)
                as Box<dyn Fn(&mut PlanFile)>,
        ),
        (
            "summary.makespan_s",
            Box::new(|p: &mut PlanFile| p.summary.makespan_s = f64::NAN),
        ),
        (
            "clearance.least[0].slack_mm",
            Box::new(|p: &mut PlanFile| p.clearance.least[0].slack_mm = f64::NAN),
        ),
        (
            "face.dz_dx",
            Box::new(|p: &mut PlanFile| p.face.dz_dx = f64::NAN),
        ),
        (
            "carriage_in_face[1][3]",
            Box::new(|p: &mut PlanFile| p.carriage_in_face[1][3] = f64::NAN),
        ),
        (
            "park_times_s[0][1]",
            Box::new(|p: &mut PlanFile| p.park_times_s[0][1] = f64::NAN),
        ),
        (
            "depth.z_target_mm",
            Box::new(|p: &mut PlanFile| p.depth.z_target_mm = f64::NAN),
        ),
    ] {
        refused(&mutated(|p| f(p)), &[field, "not a finite number"]);
    }
}

#[test]
fn nan_written_by_hand_in_the_text_is_refused() {
    let text = &default_plan().0;
    let at = text.find("start_s: ").unwrap() + "start_s: ".len();
    let end = at + text[at..].find(',').unwrap();
    let bad = format!("{}NaN{}", &text[..at], &text[end..]);
    let (code, _, err) = check_text(&bad, &[]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("start_s is not a finite number"), "{err}");
}

#[test]
fn lengths_are_held_to_the_compensation_and_the_rod_limit() {
    let id = default_plan().1.holes[4].id.clone();
    refused(
        &mutated(|p| p.holes[4].length_mm += 300.0),
        &[&format!("hole {id}"), "but the depth compensation gives"],
    );
    // Just past the rod limit, and exactly at a length that is drillable but not planned.
    let max = jumbo::rig::paper_rig().planning.depth.max_length_mm;
    refused(
        &mutated(|p| p.holes[4].length_mm = max + 0.001),
        &[&format!("hole {id}"), "outside the rig's drillable range"],
    );
    refused(
        &mutated(|p| p.holes[4].length_mm += 0.6),
        &["but the depth compensation gives"],
    );
}

#[test]
fn a_hole_drilled_twice_deleted_renamed_or_also_lost_is_refused() {
    let plan = &default_plan().1;
    let id = plan.holes[1].id.clone();
    refused(
        &mutated(|p| {
            let mut twin = p.holes[1].clone();
            twin.order = 99;
            p.holes.push(twin);
        }),
        &[&format!("hole {id}: is planned twice")],
    );
    refused(
        &mutated(|p| {
            p.holes.remove(1);
        }),
        &["neither planned nor listed as unreachable", &id],
    );
    refused(
        &mutated(|p| p.holes[1].id = "X99".into()),
        &["hole X99: is planned but is not a hole of the design", &id],
    );
    refused(
        &mutated(|p| {
            p.summary.unreachable.push(Unplanned {
                id: p.holes[1].id.clone(),
                kind: p.holes[1].kind,
                reason: "test".into(),
            })
        }),
        &[&format!(
            "hole {id}: is both planned and listed as unreachable"
        )],
    );
    // Another kind than the hole's own, whichever that is.
    let (kind, word) = if plan.holes[1].kind == HoleKind::Lifter {
        (HoleKind::Stoping, "stoping")
    } else {
        (HoleKind::Lifter, "lifter")
    };
    refused(
        &mutated(|p| p.holes[1].kind = kind),
        &[&format!("hole {id}: is planned as {word}")],
    );
    refused(
        &mutated(|p| {
            let d = p.design[0].clone();
            p.design.push(d);
        }),
        &["appears twice in the design"],
    );
}

#[test]
fn joints_and_directions_out_of_range_are_refused_before_any_sampling() {
    let rig = jumbo::rig::paper_rig();
    let j = &rig.boom(jumbo::rig::Side::Left).joints[1];
    let hi = j.to_user(j.min).max(j.to_user(j.max));
    refused(
        &mutated(|p| p.park_joints[0][1] = hi + 0.01),
        &["park_joints[0][1]", "is outside its range"],
    );
    let id = default_plan().1.holes[0].id.clone();
    // A joint of 1e7° must be refused by the range pass, not sampled for minutes.
    let err = refused(
        &mutated(|p| p.holes[0].joints[0] = 1e7),
        &[
            &format!("hole {id}"),
            "holes[0].joints[0]",
            "is outside its range",
        ],
    );
    assert!(
        !err.contains("too close"),
        "sampled after the range failed:\n{err}"
    );
    refused(
        &mutated(|p| p.holes[0].direction[2] *= 1.001),
        &[
            &format!("hole {id}"),
            "holes[0].direction",
            "not a unit vector",
        ],
    );
    refused(
        // Ten times the printed step of a direction cosine.
        &mutated(|p| p.design[3].direction[0] += 1e-5),
        &["design[3].direction", "not a unit vector"],
    );
}

#[test]
fn false_summary_figures_are_refused() {
    let s = &default_plan().1.summary;
    for (field, f) in [
        (
            "summary.lower_bound_s",
            Box::new(|p: &mut PlanFile| p.summary.lower_bound_s = p.summary.makespan_s + 10.0)
                as Box<dyn Fn(&mut PlanFile)>,
        ),
        (
            "summary.utilisation[1]",
            Box::new(|p: &mut PlanFile| p.summary.utilisation[1] += 0.01),
        ),
        (
            "summary.conflicts_resolved",
            Box::new(|p: &mut PlanFile| p.summary.conflicts_resolved += 1),
        ),
        (
            "summary.conflicts.stay_stay",
            Box::new(|p: &mut PlanFile| {
                p.summary.conflicts.stay_stay += 1;
                p.summary.conflicts.transit_stay -= 1;
            }),
        ),
        (
            "clearance: least",
            Box::new(|p: &mut PlanFile| p.clearance.least[0].slack_mm -= 10.0),
        ),
        (
            "summary.makespan_s",
            Box::new(|p: &mut PlanFile| p.summary.makespan_s -= 1.0),
        ),
        (
            "summary.round_s",
            Box::new(|p: &mut PlanFile| p.summary.round_s -= 1.0),
        ),
        (
            "summary.gap",
            Box::new(|p: &mut PlanFile| p.summary.gap *= 0.5),
        ),
        (
            "summary.drilled_m[0]",
            Box::new(|p: &mut PlanFile| p.summary.drilled_m[0] += 0.1),
        ),
        (
            "summary.flatness_mm",
            Box::new(|p: &mut PlanFile| p.summary.flatness_mm += 5.0),
        ),
        (
            "clearance: hole",
            Box::new(|p: &mut PlanFile| p.clearance.holes[7].least[0].slack_mm += 5.0),
        ),
    ] {
        refused(&mutated(|p| f(p)), &[field]);
    }
    assert!(s.conflicts.transit_stay > 0);
}

#[test]
fn a_depth_record_that_is_not_the_rigs_is_refused() {
    refused(
        &mutated(|p| p.depth.cut_overdrill_mm += 50.0),
        &["depth.cut_overdrill_mm"],
    );
    refused(
        &mutated(|p| p.depth.z_target_mm += 1.0),
        &["depth.z_target_mm"],
    );
    refused(
        &mutated(|p| p.depth.length_bounds_mm[1] = 9000.0),
        &["depth.length_bounds_mm"],
    );
}

#[test]
fn a_plan_of_another_schema_is_bad_input() {
    // Schema 3 counted each boom's order from 0: read as schema 4, every hole would move
    // one place, so it is refused, saying why.
    let text = default_plan().0.replacen("schema: 4", "schema: 3", 1);
    let (code, _, err) = check_text(&text, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("plan schema 3 is not the supported 4")
            && err.contains("counts each boom's holes from 1"),
        "{err}"
    );
}

/// The V cut from the paper's pose loses its cut holes: `plan` exits 3 and writes nothing;
/// with `--allow-incomplete` it writes a plan marked not blastable that `check` answers
/// with 3, and accepts with the same flag.
#[test]
fn a_round_that_cannot_be_blasted_exits_3_and_is_written_only_when_allowed() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("v.ron");
    let p = path.to_str().unwrap();
    let out = jumbo(&["plan", "--pattern", "patterns/paper-roadway-v.ron", "-o", p]);
    assert_eq!(out.status.code(), Some(3));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cannot be blasted") && err.contains("C1"),
        "{err}"
    );
    assert!(!path.exists(), "a plan was written");
    let out = jumbo(&[
        "plan",
        "--pattern",
        "patterns/paper-roadway-v.ron",
        "-o",
        p,
        "--allow-incomplete",
        "--json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["blastable"], false);
    assert!(v["lost"].as_array().unwrap().iter().any(|x| x == "C1"));
    let text = std::fs::read_to_string(&path).unwrap();
    let plan: PlanFile = jumbo::ron_text::parse(&text, p).unwrap();
    assert!(!plan.blastable);
    let (code, _, err) = check_text(&text, &[]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("not blastable"), "{err}");
    let (code, out, err) = check_text(&text, &["--allow-incomplete"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("NOT BLASTABLE"), "{out}");
    // Claiming it blastable is a lie, not a verdict.
    let mut lie = plan.clone();
    lie.blastable = true;
    let (code, _, err) = check_text(
        &jumbo::plan::file::to_ron(&lie).unwrap(),
        &["--allow-incomplete"],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("blastable is true but the holes say false"),
        "{err}"
    );
}

/// A plan that hides what it lost is refused: the `holes-unreachable` warning removed, or a
/// lost hole without its reason.
#[test]
fn a_plan_that_hides_a_lost_hole_is_refused() {
    let plan = &v_plan().1;
    let lost = plan
        .summary
        .unreachable
        .iter()
        .find(|u| !u.kind.is_cut_family())
        .expect("a lost hole outside the cut")
        .id
        .clone();
    let mut hidden = plan.clone();
    hidden.warnings.retain(|w| w.code != "holes-unreachable");
    let (code, _, err) = check_text(
        &jumbo::plan::file::to_ron(&hidden).unwrap(),
        &["--allow-incomplete"],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains(&format!("no holes-unreachable warning names {lost}")),
        "{err}"
    );
    let mut silent = plan.clone();
    silent.summary.unreachable[0].reason = " ".into();
    let (code, _, err) = check_text(
        &jumbo::plan::file::to_ron(&silent).unwrap(),
        &["--allow-incomplete"],
    );
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("without a reason"), "{err}");
}

/// Given the pattern and the site, `check` holds the recorded design and profile to them: the
/// V cut's lost cut holes relabelled as stoping in both the design and the lost list are
/// caught by the file alone (a round without a cut is not blastable) and named by the
/// pattern.
#[test]
fn the_design_and_profile_are_held_to_the_pattern_and_site_when_given() {
    let v = "patterns/paper-roadway-v.ron";
    let (text, plan) = v_plan();
    let (code, _, err) = check_text(
        text,
        &[
            "--allow-incomplete",
            "--pattern",
            v,
            "--site",
            "examples/paper/site.ron",
        ],
    );
    assert_eq!(code, 0, "{err}");
    // Relabel every lost cut hole as stoping, name them in the warning, claim blastable.
    let mut fake = plan.clone();
    let lost: Vec<String> = fake
        .summary
        .unreachable
        .iter()
        .filter(|u| u.kind.is_cut_family())
        .map(|u| u.id.clone())
        .collect();
    for u in fake
        .summary
        .unreachable
        .iter_mut()
        .filter(|u| lost.contains(&u.id))
    {
        u.kind = HoleKind::Stoping;
    }
    for d in fake.design.iter_mut().filter(|d| lost.contains(&d.id)) {
        d.kind = HoleKind::Stoping;
    }
    fake.blastable = true;
    for w in fake
        .warnings
        .iter_mut()
        .filter(|w| w.code == "holes-unreachable")
    {
        w.message = format!("{}, {}", w.message, lost.join(", "));
    }
    let fake = jumbo::plan::file::to_ron(&fake).unwrap();
    let (code, _, err) = check_text(&fake, &[]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("blastable is true but the holes say false"),
        "{err}"
    );
    let (code, _, err) = check_text(&fake, &["--pattern", v]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("is not the pattern's hole C1 (cut"), "{err}");
    // A larger tunnel written into the plan is caught by the site.
    let mut wide = plan.clone();
    wide.profile = jumbo::site::Profile::Rect {
        width_mm: 9000.0,
        height_mm: 6000.0,
    };
    let (code, _, err) = check_text(
        &jumbo::plan::file::to_ron(&wide).unwrap(),
        &["--allow-incomplete", "--site", "examples/paper/site.ron"],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("profile: the plan was checked against"),
        "{err}"
    );
}

/// Found by attacking the gate: each of these passed an earlier `check`.
#[test]
fn attacks_on_the_gate_are_refused() {
    let plan = &default_plan().1;
    // No hole at all.
    refused(
        &mutated(|p| {
            p.holes.clear();
            p.design.clear();
            p.clearance.holes.clear();
        }),
        &["no planned holes"],
    );
    // Every cut and relief hole deleted from the design and the lost list.
    let (code, _, err) = check_text(
        &jumbo::plan::file::to_ron(&mutated(|p| {
            let cut: Vec<String> = p
                .design
                .iter()
                .filter(|d| d.kind.is_cut_family())
                .map(|d| d.id.clone())
                .collect();
            p.design.retain(|d| !cut.contains(&d.id));
            p.holes.retain(|h| !cut.contains(&h.id));
        }))
        .unwrap(),
        &[],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("blastable is true but the holes say false"),
        "{err}"
    );
    // The same hole twice under two ids in the design.
    let first = plan.design[0].id.clone();
    refused(
        &mutated(|p| {
            let mut twin = p.design[0].clone();
            twin.id = "TWIN".into();
            p.design.push(twin);
        }),
        &[&format!("hole TWIN: is the same hole as {first}")],
    );
    // The whole round a billion seconds later.
    refused(
        &mutated(|p| {
            for h in &mut p.holes {
                h.start_s += 1e9;
                h.end_s += 1e9;
                h.depart_s += 1e9;
            }
        }),
        &["past the longest round a plan may state"],
    );
    // Holes listed out of their start order.
    refused(
        &mutated(|p| p.holes.swap(0, 1)),
        &["holes are listed in the order they start"],
    );
    // A warning that would rewrite the terminal is printed escaped.
    let forged = mutated(|p| {
        p.warnings.push(jumbo::plan::file::Warning::new(
            "forged",
            "\n\u{1b}[1Aplan OK\u{1b}[2K",
        ))
    });
    let (code, out, err) = check_text(&jumbo::plan::file::to_ron(&forged).unwrap(), &[]);
    assert_eq!(code, 0, "{err}");
    assert!(
        !out.contains('\u{1b}') && out.contains("\\u{1b}[1A"),
        "{out}"
    );
}

/// A plan of ten thousand holes is refused at once by its size, before any pairwise pass.
#[test]
fn a_plan_past_the_hole_cap_is_refused_by_its_size() {
    let big = mutated(|p| {
        let h = p.holes[0].clone();
        let d = p.design[0].clone();
        for i in 0..jumbo::plan::check::MAX_PLAN_HOLES {
            let mut x = h.clone();
            x.id = format!("X{i}");
            p.holes.push(x);
            let mut y = d.clone();
            y.id = format!("X{i}");
            p.design.push(y);
        }
    });
    refused(&big, &["more than the 2000 check verifies"]);
}

/// Joints moved inside their ranges no longer put the bit on the collar.
#[test]
fn joints_that_miss_the_collar_are_refused_by_forward_kinematics() {
    let id = default_plan().1.holes[5].id.clone();
    refused(
        &mutated(|p| {
            p.holes[5].joints[0] += 0.3;
            let rig = jumbo::rig::paper_rig();
            let boom = rig.boom(p.holes[5].boom);
            let q = boom.joints_from_user(&p.holes[5].joints);
            p.holes[5].readings = boom.readings_from_joints(&q);
        }),
        &[&format!("hole {id}: forward kinematics puts the bit")],
    );
}

#[test]
fn a_drilling_time_just_off_its_length_is_refused_and_the_printed_rounding_is_not() {
    // At this rig's rates the length's half step is well under a millisecond of drilling;
    // where it is not (a 3 mm/s rig), `input_caps`' too-slow-rig test plans and checks.
    let plan = &default_plan().1;
    let id = plan.holes[0].id.clone();
    // 0.05 s shorter than its length drills in: more than the times' and the length's
    // printed precision allow.
    refused(
        &mutated(|p| p.holes[0].end_s -= 0.05),
        &[&format!("hole {id}: drilling takes")],
    );
    // 0.005 s shorter: within what rounding the times to 0.01 s can do.
    let near = mutated(|p| p.holes[0].end_s -= 0.005);
    let (code, _, err) = check_text(&jumbo::plan::file::to_ron(&near).unwrap(), &[]);
    assert_eq!(code, 0, "{err}");
}
