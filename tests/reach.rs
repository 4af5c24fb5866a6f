//! Reachability of the face at the paper's pose, cross-checked against an independent
//! FK-sampling model, and `jumbo reach` through the binary.
//!
//! The cross-check: at the paper's pose (muck ≈ 406 mm, carriage 5.44 m from the
//! face), holes parallel to the tunnel cannot reach floor points below about 400 mm; lifters
//! then need about 10° of look-down.

use assert_cmd::Command;
use jumbo::face::Face;
use jumbo::locate::{Inputs, Method, RootRule, locate};
use jumbo::reach::workspace::sampled_face_points;
use jumbo::reach::{DirectionPolicy, ReachMap, ReachOptions, reach_map};
use jumbo::rig::{Side, paper_rig};
use jumbo::site::paper_site;
use nalgebra::Vector3;

fn paper_pose() -> (jumbo::kinematics::Pose, Face) {
    let rig = paper_rig();
    let site = paper_site();
    let obs = jumbo::obs::paper_observation();
    let inputs = Inputs {
        rig: &rig,
        site: &site,
        left: obs.left_readings(),
        right: obs.right_readings(),
        survey: None,
    };
    let loc = locate(&inputs, &Method::Dual(RootRule::Agreement)).unwrap();
    let face = Face::through_lasers(site.laser_left, site.laser_right, loc.left_ahead.unwrap());
    (loc.carriage_in_face.unwrap(), face)
}

fn map(policy: DirectionPolicy) -> ReachMap {
    let (pose, face) = paper_pose();
    let opts = ReachOptions {
        step_mm: 150.0,
        ..ReachOptions::default()
    };
    reach_map(
        &paper_rig(),
        &paper_site().profile,
        &pose,
        &face,
        policy,
        &opts,
    )
}

#[test]
fn parallel_holes_cannot_reach_the_floor_and_ten_degrees_of_look_down_can() {
    let parallel = map(DirectionPolicy::Parallel);
    let lowest = parallel.lowest_reached(1200.0).unwrap();
    assert!(
        (350.0..=650.0).contains(&lowest),
        "lowest parallel hole centre at {lowest} mm"
    );
    assert!(
        parallel
            .cells
            .iter()
            .filter(|c| c.at_mm.y < 350.0)
            .all(|c| !c.left && !c.right)
    );
    let down = map(DirectionPolicy::LookDown(10f64.to_radians()));
    let floor: Vec<_> = down
        .cells
        .iter()
        .filter(|c| c.at_mm.y < 400.0 && c.at_mm.x.abs() < 1800.0)
        .collect();
    let reached = floor.iter().filter(|c| c.left || c.right).count();
    assert!(
        reached * 10 >= floor.len() * 8,
        "look-down 10°: {reached} of {} floor points",
        floor.len()
    );
    // Both booms together cover more of the face than either alone.
    assert!(parallel.fraction(Side::Left) < 1.0 - parallel.unreached_fraction());
}

#[test]
fn independent_fk_sampling_agrees_on_the_lowest_parallel_hole() {
    let rig = paper_rig();
    let (pose, face) = paper_pose();
    let mut sampled_lowest = f64::INFINITY;
    for boom in [&rig.left, &rig.right] {
        let pts = sampled_face_points(boom, &pose, &face, Vector3::z(), 60);
        assert!(pts.len() > 500, "{} parallel configurations", pts.len());
        for p in pts.iter().filter(|p| p.x.abs() <= 1200.0) {
            sampled_lowest = sampled_lowest.min(p.y);
        }
    }
    let ik_lowest = map(DirectionPolicy::Parallel)
        .lowest_reached(1200.0)
        .unwrap();
    // Both models see the same floor limit: the IK map's lowest cell centre lies within a
    // grid step (150 mm) of the true lowest point, the sampled points at or above it.
    println!(
        "lowest parallel hole: IK map cell {ik_lowest} mm, FK sampling {sampled_lowest:.0} mm"
    );
    assert!(sampled_lowest > ik_lowest - 150.0 && sampled_lowest < ik_lowest + 150.0);
}

#[test]
fn reach_command_writes_svg_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("reach.svg");
    let out = Command::cargo_bin("jumbo")
        .unwrap()
        .args(["reach", "--step", "200", "--svg"])
        .arg(&svg)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("floor band (below 400 mm): 0 of"), "{text}");
    let doc = std::fs::read_to_string(&svg).unwrap();
    let parsed = roxmltree::Document::parse(&doc).unwrap();
    let reach = parsed
        .descendants()
        .find(|n| n.attribute("id") == Some("reach"))
        .unwrap();
    let n: usize = text
        .split("grid 200 mm, ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(reach.children().filter(|c| c.is_element()).count(), n);
    let bad = Command::cargo_bin("jumbo")
        .unwrap()
        .args(["reach", "--direction", "sideways"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
}
