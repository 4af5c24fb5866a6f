//! `jumbo render`: the face drawing is well-formed SVG with exactly one mark per hole,
//! relief holes at their true diameter, a legend and a scale bar, and escaped text.

use std::collections::BTreeSet;
use std::path::Path;

use assert_cmd::Command;
use jumbo::pattern::{Limits, check, parse};
use jumbo::render::{SvgOptions, face_scene, to_svg};

fn render(pattern: &Path, dir: &Path) -> String {
    let out_path = dir.join("face.svg");
    let out = Command::cargo_bin("jumbo")
        .expect("binary")
        .args(["render"])
        .arg(pattern)
        .arg("-o")
        .arg(&out_path)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read_to_string(out_path).expect("svg written")
}

fn marks<'a>(doc: &'a roxmltree::Document<'a>, class: &str) -> Vec<roxmltree::Node<'a, 'a>> {
    doc.descendants()
        .filter(|n| {
            n.has_tag_name("g")
                && n.attribute("class")
                    .is_some_and(|c| c.split(' ').any(|w| w == class))
        })
        .collect()
}

#[test]
fn every_shipped_pattern_renders_one_mark_per_hole() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for name in [
        "paper-roadway-burn.ron",
        "paper-roadway-v.ron",
        "large-arch-burn.ron",
    ] {
        let path = root.join("patterns").join(name);
        let text = std::fs::read_to_string(&path).expect("read");
        let pattern = check(
            &parse(&text, name).expect("parses").file,
            &Limits::default(),
        )
        .pattern
        .expect("valid");
        let dir = tempfile::tempdir().expect("temp dir");
        let svg = render(&path, dir.path());
        let doc = roxmltree::Document::parse(&svg)
            .unwrap_or_else(|e| panic!("{name}: not well-formed: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg");
        let holes = marks(&doc, "hole");
        assert_eq!(holes.len(), pattern.holes.len(), "{name}");
        let keys: BTreeSet<&str> = holes
            .iter()
            .filter_map(|n| n.attribute("data-key"))
            .collect();
        let ids: BTreeSet<&str> = pattern.holes.iter().map(|h| h.id.as_str()).collect();
        assert_eq!(keys, ids, "{name}");
        for kind in ["legend", "scale-bar", "profile"] {
            assert!(
                doc.descendants().any(|n| n.attribute("id") == Some(kind)),
                "{name}: no {kind}"
            );
        }
        // Contour holes carry a look-out line.
        for n in marks(&doc, "contour") {
            assert!(
                n.children().any(|c| c.has_tag_name("line")),
                "{name}: contour mark without look-out line"
            );
        }
    }
}

#[test]
fn relief_holes_are_drawn_at_their_true_diameter() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("patterns/paper-roadway-burn.ron"),
    )
    .expect("read");
    let pattern = check(&parse(&text, "p").expect("parses").file, &Limits::default())
        .pattern
        .expect("valid");
    let svg = to_svg(&face_scene(&pattern), &SvgOptions::default());
    let doc = roxmltree::Document::parse(&svg).expect("well-formed");
    // The profile polygon spans the full 4800 mm width plus what the look-out lines add;
    // measure the scale from it.
    let polygon = doc
        .descendants()
        .find(|n| n.has_tag_name("polygon"))
        .expect("profile polygon");
    let xs: Vec<f64> = polygon
        .attribute("points")
        .expect("points")
        .split(' ')
        .filter_map(|p| p.split(',').next()?.parse().ok())
        .collect();
    let width_px = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - xs.iter().copied().fold(f64::INFINITY, f64::min);
    let px_per_mm = width_px / 4800.0;
    for n in marks(&doc, "relief") {
        let r: f64 = n
            .children()
            .find(|c| c.has_tag_name("circle"))
            .and_then(|c| c.attribute("r"))
            .expect("circle")
            .parse()
            .expect("r");
        assert!(
            (r - 51.0 * px_per_mm).abs() < 0.02,
            "r {r} px vs {} px",
            51.0 * px_per_mm
        );
    }
}

#[test]
fn names_and_ids_with_markup_are_escaped() {
    let text = r#"Pattern(name: "A <b> & \"c\"", profile: Rect(width_mm: 3000.0, height_mm: 3000.0), round_mm: 2000.0,
        holes: [ Hole(id: "C<1>&", kind: Cut, collar_mm: (0.0, 1200.0), length_mm: 2100.0, bit_mm: 45.0, charged: true) ])"#;
    let pattern = check(&parse(text, "t").expect("parses").file, &Limits::default())
        .pattern
        .expect("valid");
    let svg = to_svg(&face_scene(&pattern), &SvgOptions::default());
    let doc = roxmltree::Document::parse(&svg).expect("well-formed");
    assert!(doc.descendants().any(|n| n.text() == Some("A <b> & \"c\"")));
    assert_eq!(marks(&doc, "hole")[0].attribute("data-key"), Some("C<1>&"));
}
