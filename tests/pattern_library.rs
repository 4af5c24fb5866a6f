//! Every pattern shipped in `patterns/` loads, resolves and validates without findings, and
//! the three issue-4 patterns have the shape the issue asks for.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use jumbo::pattern::{HoleKind, Limits, Pattern, check, parse};
use jumbo::site::Profile;

fn pattern_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("patterns");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("patterns/ exists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    files.sort();
    files
}

fn load(path: &Path) -> Pattern {
    let text = std::fs::read_to_string(path).expect("readable");
    let parsed = parse(&text, &path.display().to_string()).unwrap_or_else(|e| panic!("{e}"));
    let checked = check(&parsed.file, &Limits::default());
    let findings: Vec<String> = checked.findings.iter().map(|f| f.message.clone()).collect();
    assert!(findings.is_empty(), "{}: {findings:#?}", path.display());
    assert_eq!(
        parsed.source.holes.len(),
        parsed.file.holes.len(),
        "every hole located"
    );
    assert!(
        text.starts_with("// "),
        "{}: needs a header comment with its design basis",
        path.display()
    );
    checked.pattern.expect("resolved")
}

fn count(p: &Pattern, kind: HoleKind) -> usize {
    p.holes.iter().filter(|h| h.kind == kind).count()
}

#[test]
fn every_shipped_pattern_validates_cleanly() {
    let files = pattern_files();
    assert!(files.len() >= 3, "{files:?}");
    for f in &files {
        load(f);
    }
}

const PAPER_ROADWAY: Profile = Profile::Arch {
    width_mm: 4800.0,
    height_mm: 3600.0,
    wall_mm: 1200.0,
};

#[test]
fn paper_roadway_burn_cut_has_40_to_55_holes_of_42_to_45_mm_and_a_2_5_to_3_m_round() {
    let p = load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("patterns/paper-roadway-burn.ron"));
    assert_eq!(p.profile, PAPER_ROADWAY);
    assert!((40..=55).contains(&p.holes.len()), "{}", p.holes.len());
    assert!((2500.0..=3000.0).contains(&p.round_mm));
    assert!(count(&p, HoleKind::Relief) >= 1 && count(&p, HoleKind::Cut) >= 8);
    for h in p.holes.iter().filter(|h| h.kind != HoleKind::Relief) {
        assert!((42.0..=45.0).contains(&h.bit_mm), "{}", h.id);
    }
    for h in p.holes.iter().filter(|h| h.kind == HoleKind::Relief) {
        assert!(
            h.bit_mm >= 89.0 && !h.charged,
            "{}: a large empty hole",
            h.id
        );
    }
}

#[test]
fn paper_roadway_v_cut_has_angled_pairs_and_no_relief_holes() {
    let p = load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("patterns/paper-roadway-v.ron"));
    assert_eq!(p.profile, PAPER_ROADWAY);
    assert_eq!(count(&p, HoleKind::Relief), 0);
    let cut: Vec<_> = p.holes.iter().filter(|h| h.kind == HoleKind::Cut).collect();
    assert!(cut.len() >= 4 && cut.len() % 2 == 0);
    for h in cut {
        // Each leans towards the centreline: its bottom is nearer X = 0 than its collar.
        assert!(
            h.bottom_xy_mm().x.abs() < h.collar_in_face_mm.x.abs() - 500.0,
            "{}",
            h.id
        );
    }
}

#[test]
fn large_face_is_25_to_30_square_metres() {
    let p = load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("patterns/large-arch-burn.ron"));
    let area_m2 = p.profile.area() / 1e6;
    assert!((25.0..=30.0).contains(&area_m2), "{area_m2}");
}

#[test]
fn check_command_accepts_every_shipped_pattern() {
    for f in pattern_files() {
        let out = Command::cargo_bin("jumbo")
            .expect("binary")
            .args(["pattern", "check"])
            .arg(&f)
            .output()
            .expect("runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{}: {stdout}", f.display());
        assert!(
            stdout.trim_end().ends_with("0 error(s), 0 warning(s)"),
            "{stdout}"
        );
    }
}
