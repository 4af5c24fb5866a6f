//! `jumbo reach`: which face points each boom can drill from the located carriage pose,
//! with a direction policy, as a summary and optionally an SVG map.

use std::path::PathBuf;

use clap::Args;
use jumbo::face::Face;
use jumbo::reach::map::{MAX_REACH_CELLS, grid_cells_bound};
use jumbo::reach::{DirectionPolicy, ReachOptions, reach_map};
use jumbo::render::{SvgOptions, reach_scene, to_svg};
use jumbo::rig::Side;

use super::args;
use super::error::CliError;
use super::inputs::{SourceArgs, load};
use super::out::outln;
use super::pose::{PoseMethod, locate_pose};
use super::write::write_atomic;

/// Arguments of `jumbo reach`.
#[derive(Debug, Clone, Args)]
pub struct ReachArgs {
    #[command(flatten)]
    pub sources: SourceArgs,
    /// How to locate the carriage.
    #[arg(long, value_enum, default_value_t = PoseMethod::Dual)]
    pub method: PoseMethod,
    /// Drill direction: parallel, lookout:DEG or lookdown:DEG.
    #[arg(long, default_value = "parallel", value_parser = parse_policy)]
    pub direction: DirectionPolicy,
    /// Grid spacing on the face, mm.
    #[arg(long, value_name = "MM", default_value_t = 100.0, value_parser = args::positive)]
    pub step: f64,
    /// Write the map as SVG here.
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
}

fn parse_policy(text: &str) -> Result<DirectionPolicy, String> {
    let (kind, deg) = match text.split_once(':') {
        Some((k, d)) => (k, Some(args::finite(d)?)),
        None => (text, None),
    };
    match (kind, deg) {
        ("parallel", None) => Ok(DirectionPolicy::Parallel),
        ("lookout", Some(d)) if (0.0..90.0).contains(&d) => {
            Ok(DirectionPolicy::LookOut(d.to_radians()))
        }
        ("lookdown", Some(d)) if (0.0..90.0).contains(&d) => {
            Ok(DirectionPolicy::LookDown(d.to_radians()))
        }
        ("lookout" | "lookdown", Some(d)) => Err(format!("angle {d} must be in [0, 90) degrees")),
        _ => Err(format!(
            "'{text}' is not parallel, lookout:DEG or lookdown:DEG"
        )),
    }
}

/// Runs `jumbo reach`.
pub fn run(a: &ReachArgs) -> Result<(), CliError> {
    let loaded = load(&a.sources)?;
    let located = locate_pose(&loaded, a.method)?;
    let (loc, pose, left_ahead) = (
        &located.location,
        located.carriage_in_face,
        located.left_ahead_mm,
    );
    let site = &loaded.site;
    let cells = grid_cells_bound(&site.profile, a.step);
    if cells > MAX_REACH_CELLS as f64 {
        return Err(CliError::input(format!(
            "--step {} mm: the grid over the {:.0} x {:.0} mm profile would have {cells:.0} cells; \
             at most {MAX_REACH_CELLS} (MAX_REACH_CELLS) are allowed",
            a.step,
            site.profile.width(),
            site.profile.height()
        )));
    }
    let face = Face::through_lasers(site.laser_left, site.laser_right, left_ahead);
    let opts = ReachOptions {
        step_mm: a.step,
        ..ReachOptions::default()
    };
    let map = reach_map(&loaded.rig, &site.profile, &pose, &face, a.direction, &opts);
    let h = loc.h.unwrap_or(f64::NAN);
    // Files first: a reader that stops early (`| head`) ends the process at the next print.
    if let Some(path) = &a.svg {
        let title = format!(
            "Reach of rig {}, holes {}",
            loaded.rig.id,
            a.direction.label()
        );
        let subtitle = format!(
            "carriage by {}: E = {:.0} mm, H = {:.0} mm; grid {} mm",
            loc.method,
            loc.e.unwrap_or(f64::NAN),
            h,
            a.step
        );
        let scene = reach_scene(&map, &site.profile, &title, &subtitle);
        write_atomic(path, &to_svg(&scene, &SvgOptions::default()))?;
    }
    outln!(
        "jumbo reach: rig {}, carriage by {} (E = {:.1} mm, H = {:.1} mm, {:.0} mm from the face), holes {}",
        loaded.rig.id,
        loc.method,
        loc.e.unwrap_or(f64::NAN),
        h,
        -pose.translation.vector.z,
        a.direction.label()
    );
    outln!(
        "  grid {} mm, {} points inside the profile",
        a.step,
        map.cells.len()
    );
    for side in Side::BOTH {
        outln!(
            "  {side:5} boom reaches {:5.1} % of the face",
            100.0 * map.fraction(side)
        );
    }
    outln!(
        "  neither reaches  {:5.1} %",
        100.0 * map.unreached_fraction()
    );
    match map.lowest_reached(site.profile.width() / 4.0) {
        Some(y) => outln!(
            "  lowest point reached in the middle half of the face: {:.0} mm above the floor",
            y - map.step_mm / 2.0
        ),
        None => outln!("  nothing reached in the middle half of the face"),
    }
    let floor_band: Vec<_> = map.cells.iter().filter(|c| c.at_mm.y < 400.0).collect();
    let floor_reached = floor_band.iter().filter(|c| c.left || c.right).count();
    outln!(
        "  floor band (below 400 mm): {floor_reached} of {} points reached",
        floor_band.len()
    );
    if let Some(path) = &a.svg {
        outln!("  map written to {}", path.display());
    }
    Ok(())
}
