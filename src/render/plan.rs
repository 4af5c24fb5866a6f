//! The plan drawing: the face with every planned hole coloured by boom and labelled with its
//! sequence number, unreachable holes marked, and a Gantt chart of both booms below the face
//! (time running left to right on the page): drilling as filled bars, waiting at a hole after
//! drilling (the boom still stands there) as outlined bars of the same colour.

use nalgebra::Vector2;

use super::scene::{Colour, Layer, LegendEntry, Mark, MarkSize, Scene, Style, Symbol};
use crate::plan::file::PlanFile;
use crate::plan::replay::SlackKind;
use crate::rig::Side;

const LEFT: Colour = Colour::rgb(0x1f, 0x77, 0xb4);
const RIGHT: Colour = Colour::rgb(0xff, 0x7f, 0x0e);
const MISSING: Colour = Colour::rgb(0xd6, 0x27, 0x28);
const INK: Colour = Colour::rgb(0x22, 0x22, 0x22);

fn boom_colour(side: Side) -> Colour {
    match side {
        Side::Left => LEFT,
        Side::Right => RIGHT,
    }
}

fn filled(c: Colour) -> Style {
    Style {
        stroke: INK,
        fill: Some(c),
        stroke_px: 0.8,
    }
}

/// The plan drawing. `unreachable_at` gives the design collars of the holes the plan could
/// not place, by id, so they can be marked on the face.
pub fn plan_scene(plan: &PlanFile, unreachable_at: &[(String, Vector2<f64>)]) -> Scene {
    let profile = plan.profile;
    let outline = Mark::Line {
        points_mm: profile.outline(96),
        closed: true,
        style: Style {
            stroke: INK,
            fill: Some(Colour::rgb(0xf4, 0xf1, 0xea)),
            stroke_px: 2.0,
        },
    };
    let holes = plan
        .holes
        .iter()
        .map(|h| Mark::Point {
            key: h.id.clone(),
            class: format!("hole {}", h.boom),
            at_mm: Vector2::new(h.collar_mm[0], h.collar_mm[1]),
            symbol: Symbol::Circle,
            size: MarkSize::Px(11.0),
            style: filled(boom_colour(h.boom)),
            label: Some(format!(
                "{}{}",
                if h.boom == Side::Left { "L" } else { "R" },
                h.order + 1
            )),
            toward_mm: None,
        })
        .chain(unreachable_at.iter().map(|(id, at)| Mark::Point {
            key: id.clone(),
            class: "hole unreachable".into(),
            at_mm: *at,
            symbol: Symbol::Diamond,
            size: MarkSize::Px(11.0),
            style: filled(MISSING),
            label: Some(id.clone()),
            toward_mm: None,
        }))
        .collect();
    let legend = vec![
        LegendEntry {
            label: "left boom, L1 L2 ...".into(),
            symbol: Symbol::Circle,
            style: filled(LEFT),
        },
        LegendEntry {
            label: "right boom, R1 R2 ...".into(),
            symbol: Symbol::Circle,
            style: filled(RIGHT),
        },
        LegendEntry {
            label: "unreachable".into(),
            symbol: Symbol::Diamond,
            style: filled(MISSING),
        },
    ];
    Scene {
        title: format!("Plan: {} on rig {}", plan.pattern, plan.rig_id),
        subtitle: format!(
            "makespan {:.0} s (lower bound {:.0} s), least boom-to-boom slack {:.0} mm, {} holes planned, {} unreachable",
            plan.summary.makespan_s,
            plan.summary.lower_bound_s,
            plan.clearance
                .least(SlackKind::BoomToBoom)
                .map_or(f64::NAN, |s| s.slack_mm),
            plan.holes.len(),
            plan.summary.unreachable.len()
        ),
        layers: vec![
            Layer {
                name: "profile".into(),
                marks: vec![outline],
            },
            Layer {
                name: "holes".into(),
                marks: holes,
            },
            Layer {
                name: "gantt".into(),
                marks: gantt(plan),
            },
        ],
        legend,
    }
}

/// A Gantt chart laid out in face millimetres under the floor: one row per boom, time
/// running left to right on the page (from +X_G to −X_G, since +X_G is drawn leftwards).
fn gantt(plan: &PlanFile) -> Vec<Mark> {
    let w = plan.profile.width();
    let t_max = plan.summary.makespan_s.max(1.0);
    // Page-left is +X_G, so time starts at the left wall's X.
    let x_of = |t: f64| w / 2.0 - w * t / t_max;
    let row_h = 250.0;
    let top = -400.0;
    let mut marks = Vec::new();
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let y1 = top - k as f64 * (row_h + 100.0);
        let y0 = y1 - row_h;
        marks.push(Mark::Text {
            at_mm: Vector2::new(x_of(0.0) + 350.0, y0 + 60.0),
            text: format!("{side}"),
        });
        for h in plan.holes.iter().filter(|h| h.boom == side) {
            let (a, b) = (x_of(h.start_s), x_of(h.end_s));
            marks.push(Mark::Line {
                points_mm: vec![
                    Vector2::new(a, y0),
                    Vector2::new(b, y0),
                    Vector2::new(b, y1),
                    Vector2::new(a, y1),
                ],
                closed: true,
                style: filled(boom_colour(side)),
            });
            if h.depart_s > h.end_s + 0.5 {
                let c = x_of(h.depart_s);
                marks.push(Mark::Line {
                    points_mm: vec![
                        Vector2::new(b, y0),
                        Vector2::new(c, y0),
                        Vector2::new(c, y1),
                        Vector2::new(b, y1),
                    ],
                    closed: true,
                    style: Style {
                        stroke: boom_colour(side),
                        fill: None,
                        stroke_px: 0.8,
                    },
                });
            }
        }
    }
    let y_axis = top - 2.0 * (row_h + 100.0);
    marks.push(Mark::Line {
        points_mm: vec![
            Vector2::new(x_of(0.0), y_axis),
            Vector2::new(x_of(t_max), y_axis),
        ],
        closed: false,
        style: Style {
            stroke: INK,
            fill: None,
            stroke_px: 1.0,
        },
    });
    marks.push(Mark::Text {
        at_mm: Vector2::new(x_of(0.0), y_axis - 150.0),
        text: "0 s".into(),
    });
    marks.push(Mark::Text {
        at_mm: Vector2::new(x_of(t_max), y_axis - 150.0),
        text: format!("{t_max:.0} s"),
    });
    marks
}
