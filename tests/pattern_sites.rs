//! Pattern and site agree: every pattern in `patterns/` has a site of its own profile (the
//! default one or one under `examples/`), that pair plans through the real binary, and a
//! command given a pattern of another profile than its site's refuses it as bad input.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use jumbo::pattern::{Limits, Pattern, check, check_site_profile, parse};
use jumbo::site::{Site, from_ron, paper_site};
use serde_json::Value;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn pattern(path: &Path) -> Pattern {
    let text = std::fs::read_to_string(path).unwrap();
    let parsed = parse(&text, &path.display().to_string()).unwrap();
    let checked = check(&parsed.file, &Limits::default());
    checked
        .valid()
        .cloned()
        .unwrap_or_else(|| panic!("{path:?} is invalid"))
}

fn ron_files(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    out.sort();
    out
}

/// Every `examples/*/site.ron`, with its path relative to the crate.
fn example_sites() -> Vec<(String, Site)> {
    let mut out = Vec::new();
    for dir in std::fs::read_dir(root().join("examples")).unwrap() {
        let path = dir.unwrap().path().join("site.ron");
        if let Ok(text) = std::fs::read_to_string(&path) {
            let rel = path.strip_prefix(root()).unwrap().display().to_string();
            out.push((rel.clone(), from_ron(&text, &rel).unwrap()));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// For each pattern whose profile is not the default site's: (pattern path, site path).
fn pairs_off_the_default_site() -> Vec<(String, String)> {
    let sites = example_sites();
    let mut out = Vec::new();
    for path in ron_files(&root().join("patterns")) {
        let p = pattern(&path);
        if check_site_profile(&p, &paper_site()).is_ok() {
            continue;
        }
        let rel = path.strip_prefix(root()).unwrap().display().to_string();
        let site = sites
            .iter()
            .find(|(_, s)| check_site_profile(&p, s).is_ok())
            .unwrap_or_else(|| panic!("no examples/*/site.ron has the profile of {rel}"));
        out.push((rel, site.0.clone()));
    }
    out
}

fn jumbo(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("jumbo")
        .unwrap()
        .current_dir(root())
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn every_example_site_has_its_lasers_inside_its_profile_above_the_floor() {
    for (path, site) in example_sites() {
        for laser in [site.laser_left, site.laser_right] {
            assert!(
                laser.y > 0.0,
                "{path}: laser {laser:?} on or below the floor"
            );
            assert!(
                site.profile.contains(laser),
                "{path}: laser {laser:?} outside {}",
                site.profile
            );
        }
    }
}

#[test]
fn the_large_arch_pattern_is_off_the_default_site_and_has_its_own() {
    assert_eq!(
        pairs_off_the_default_site(),
        [(
            "patterns/large-arch-burn.ron".to_string(),
            "examples/large-arch/site.ron".to_string()
        )]
    );
}

#[test]
fn every_pattern_plans_with_the_site_of_its_profile() {
    for (pattern, site) in pairs_off_the_default_site() {
        let out = jumbo(&["plan", "--pattern", &pattern, "--site", &site, "--json"]);
        assert!(
            out.status.success(),
            "plan --pattern {pattern} --site {site}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        let planned = v["holes"].as_array().map_or(0, Vec::len);
        assert!(planned > 0, "{pattern}: no hole planned");
    }
}

#[test]
fn the_papers_readings_locate_the_same_carriage_in_the_large_arch() {
    let at = |args: &[&str]| -> Value {
        let out = jumbo(args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let paper = at(&["locate", "--json"]);
    let large = at(&["locate", "--json", "--site", "examples/large-arch/site.ron"]);
    for key in ["U_mm", "V_mm", "H_mm", "left_ahead_mm"] {
        assert_eq!(paper[key], large[key], "{key}");
    }
}

#[test]
fn whatif_refuses_a_pattern_drawn_for_another_profile_than_the_site() {
    let out = jumbo(&[
        "whatif",
        "--pattern",
        "patterns/large-arch-burn.ron",
        "--trials",
        "1",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(
            "is drawn for an arch 6000 × 5000 mm with 2000 mm walls, but site 'Wu & Gong 2019 \
             test roadway' is an arch 4800 × 3600 mm with 1200 mm walls"
        ),
        "{stderr}"
    );
}
