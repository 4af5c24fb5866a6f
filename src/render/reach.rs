//! The reach drawing: the face grid coloured by which boom can drill each point, over the
//! tunnel profile, so a planner sees at a glance what is out of reach.

use nalgebra::Vector2;

use super::scene::{Colour, Layer, LegendEntry, Mark, Scene, Style, Symbol};
use crate::reach::ReachMap;
use crate::site::Profile;

const BOTH: Colour = Colour::rgb(0x66, 0xbb, 0x6a);
const LEFT: Colour = Colour::rgb(0x42, 0x85, 0xf4);
const RIGHT: Colour = Colour::rgb(0xff, 0x98, 0x00);
const NEITHER: Colour = Colour::rgb(0xe5, 0x39, 0x35);

fn fill(colour: Colour) -> Style {
    Style {
        stroke: colour,
        fill: Some(colour),
        stroke_px: 0.5,
    }
}

/// The reach drawing of `map` over `profile`; `title` names the rig, pose and policy.
pub fn reach_scene(map: &ReachMap, profile: &Profile, title: &str, subtitle: &str) -> Scene {
    let h = map.step_mm / 2.0;
    let cells = map
        .cells
        .iter()
        .map(|c| {
            let colour = match (c.left, c.right) {
                (true, true) => BOTH,
                (true, false) => LEFT,
                (false, true) => RIGHT,
                (false, false) => NEITHER,
            };
            let p = c.at_mm;
            Mark::Line {
                points_mm: vec![
                    p + Vector2::new(-h, -h),
                    p + Vector2::new(h, -h),
                    p + Vector2::new(h, h),
                    p + Vector2::new(-h, h),
                ],
                closed: true,
                style: fill(colour),
            }
        })
        .collect();
    let outline = Mark::Line {
        points_mm: profile.outline(96),
        closed: true,
        style: Style {
            stroke: Colour::rgb(0x22, 0x22, 0x22),
            fill: None,
            stroke_px: 2.0,
        },
    };
    let legend = [
        ("both booms", BOTH),
        ("left boom only", LEFT),
        ("right boom only", RIGHT),
        ("out of reach", NEITHER),
    ]
    .into_iter()
    .map(|(label, c)| LegendEntry {
        label: label.into(),
        symbol: Symbol::Square,
        style: fill(c),
    })
    .collect();
    Scene {
        title: title.into(),
        subtitle: subtitle.into(),
        layers: vec![
            Layer {
                name: "reach".into(),
                marks: cells,
            },
            Layer {
                name: "profile".into(),
                marks: vec![outline],
            },
        ],
        legend,
    }
}
