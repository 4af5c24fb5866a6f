//! Output of `jumbo whatif`: the CSV (one row per scenario × method), the summary table and
//! JSON per method, the muck plot, and the paper's Figs. 11-12 as SVG + CSV. Degrees and mm.

use std::fmt::Write;

use jumbo::render::plot::{LinePlot, PALETTE, Series, plot_svg};
use jumbo::whatif::{MethodSummary, ScenarioOutcome, Spread, ThetaPoint, WhatifMethod};
use serde_json::json;

use super::out::outln;
use super::whatif_args::WhatifArgs;

const HEADER: &str = "scenario,method,muck_mm,muck_left_minus_right_mm,muck_front_minus_back_mm,park_distance_mm,yaw_deg,e_true_mm,left_ahead_mm,roll_deg,pitch_deg,status,h_true_mm,e_est_mm,h_est_mm,e_error_mm,h_error_mm,pose_error_mm,pose_error_deg,collar_pos_mean_mm,collar_pos_p95_mm,collar_pos_max_mm,collar_other_mean_mm,collar_other_p95_mm,collar_other_max_mm,bottom_pos_mean_mm,bottom_pos_p95_mm,bottom_pos_max_mm,bottom_other_mean_mm,bottom_other_p95_mm,bottom_other_max_mm,drilled,unreachable,clearance_violations,makespan_s,makespan_change_s,makespan_change_pct,conflicts,transit_conflicts,boom_violations,park_conflicts,parks_enforced,timing";

/// Empty cells after the status and H of a row without an estimate.
const EMPTY_CELLS: usize = 30;

/// A number with `d` decimals, empty when it is not finite.
fn num(v: f64, d: usize) -> String {
    if v.is_finite() {
        format!("{v:.d$}")
    } else {
        String::new()
    }
}

fn spread_cells(s: &Spread) -> String {
    format!("{},{},{}", num(s.mean, 4), num(s.p95, 4), num(s.max, 4))
}

/// One row per scenario × method. A scenario the booms cannot align from gets one row per
/// method with status `aim-failed` (`locate-failed`, `plan-failed` likewise); the "pos"
/// columns are the method's positioning side (the left half of the face for dual and
/// fused). The makespan is the scenario plan's safe makespan, its change against the nominal
/// plan's (`nominal_s`); `timing` is `safe`, or the quoted reason the orders could not be
/// timed safely (the makespan cells are then empty).
pub fn csv(outcomes: &[ScenarioOutcome], methods: &[WhatifMethod], nominal_s: f64) -> String {
    let mut out = String::from(HEADER);
    out.push('\n');
    for o in outcomes {
        let s = &o.scenario;
        let inputs = format!(
            "{},{},{},{},{},{}",
            num(s.muck_left_minus_right_mm, 3),
            num(s.muck_front_minus_back_mm, 3),
            num(s.park_distance_mm, 3),
            num(s.yaw_rad.to_degrees(), 4),
            num(s.offset_mm, 3),
            num(s.left_ahead_mm, 3),
        );
        let lead = |m: WhatifMethod| {
            format!(
                "{},{},{},{inputs},{},{}",
                s.index,
                m.name(),
                num(s.muck_mm, 3),
                num(o.roll_rad.to_degrees(), 4),
                num(o.pitch_rad.to_degrees(), 4)
            )
        };
        let h_true = num(s.muck_mm, 3);
        let Ok(ms) = &o.methods else {
            for &m in methods {
                let _ = writeln!(
                    out,
                    "{},aim-failed,{h_true}{}",
                    lead(m),
                    ",".repeat(EMPTY_CELLS)
                );
            }
            continue;
        };
        for m in ms {
            let status = match (&m.located, &m.plan_error) {
                (Err(_), _) => "locate-failed",
                (Ok(_), Some(_)) => "plan-failed",
                (Ok(_), None) => "ok",
            };
            let (Ok(est), "ok") = (&m.located, status) else {
                let _ = writeln!(
                    out,
                    "{},{status},{h_true}{}",
                    lead(m.method),
                    ",".repeat(EMPTY_CELLS)
                );
                continue;
            };
            let e = &m.errors;
            let drilled = m.holes.len() - m.unreachable;
            let _ = writeln!(
                out,
                "{},ok,{h_true},{},{},{},{},{},{},{},{},{},{},{drilled},{},{},{},{},{},{},{},{},{},{},{}",
                lead(m.method),
                num(est.e_mm, 3),
                num(est.h_mm, 3),
                num(est.e_mm - s.offset_mm, 4),
                num(est.h_mm - s.muck_mm, 4),
                num(est.position_error_mm, 4),
                num(est.rotation_error_rad.to_degrees(), 5),
                spread_cells(&e.collar_positioning),
                spread_cells(&e.collar_other),
                spread_cells(&e.bottom_positioning),
                spread_cells(&e.bottom_other),
                m.unreachable,
                m.clearance_violations,
                num(m.makespan_s, 3),
                num(m.makespan_change_s, 3),
                num(100.0 * m.makespan_change_s / nominal_s, 3),
                m.conflicts,
                m.transit_conflicts,
                m.boom_violations,
                m.park_conflicts,
                u8::from(m.parks_enforced),
                timing_cell(m.timing_error.as_deref())
            );
        }
    }
    out
}

/// `safe`, or the reason quoted as a CSV field.
fn timing_cell(error: Option<&str>) -> String {
    match error {
        None => "safe".into(),
        Some(e) => format!("\"{}\"", e.replace('"', "\"\"")),
    }
}

/// The summary as a table on stdout.
pub fn print_table(
    summary: &[MethodSummary],
    scenarios: usize,
    aimable: usize,
    holes: usize,
    nominal_s: f64,
    a: &WhatifArgs,
) {
    outln!(
        "jumbo whatif: {scenarios} scenarios ({aimable} in reach of both lasers), {holes} holes, seed {}; noise: encoders {} deg, feed {} mm, tilt {} deg",
        a.seed,
        a.noise_encoder_deg,
        a.noise_feed_mm,
        a.noise_tilt_deg
    );
    outln!(
        "  {:<18} {:>6} {:>14} {:>14} {:>16} {:>16} {:>14} {:>8} {:>7} {:>7} {:>9} {:>7} {:>6} {:>6} {:>5} {:>6}",
        "method",
        "ok",
        "|dE| mean/p95",
        "|dH| mean/p95",
        "collar pos m/p95",
        "collar oth m/p95",
        "bottom pos/oth",
        "excess",
        "unreach",
        "too near",
        "makespan",
        "dT",
        "confl",
        "trans",
        "b2b",
        "unsafe"
    );
    let pair = |a: f64, b: f64| format!("{:.1}/{:.1}", a, b);
    for s in summary {
        outln!(
            "  {:<18} {:>6} {:>14} {:>14} {:>16} {:>16} {:>14} {:>8} {:>7.1} {:>7.1} {:>9.1} {:>7} {:>6.1} {:>6.1} {:>5.2} {:>6}",
            s.method.name(),
            s.located,
            pair(s.e_error_mm.mean, s.e_error_mm.p95),
            pair(s.h_error_mm.mean, s.h_error_mm.p95),
            pair(s.collar_positioning_mm.mean, s.collar_positioning_mm.p95),
            pair(s.collar_other_mm.mean, s.collar_other_mm.p95),
            pair(s.bottom_positioning_mm.mean, s.bottom_other_mm.mean),
            excess(s),
            s.unreachable_mean,
            s.clearance_violations_mean,
            s.makespan_s.mean,
            format!("{:+.1}%", 100.0 * s.makespan_change_s.mean / nominal_s),
            s.conflicts_mean,
            s.transit_conflicts_mean,
            s.boom_violations_mean,
            s.timing_unresolved
        );
    }
    outln!(
        "  errors in mm; \"pos\" is the positioning boom's half of the face (left half for dual/fused); excess = other-side mean collar error over the positioning side's (the paper: 94 %); unreach = holes per scenario the plan from the estimate gives no boom (out of reach, or too close to rock or carriage there); too near = drilled holes per scenario whose configuration, where the rig really stands, is closer to rock or carriage than the margins; makespan = mean safe makespan of the scenario plans (the nominal plan's timeline orders timed so that no activity of one boom, moves included, overlaps a conflicting one of the other), s; dT = its mean change from the nominal plan's safe {nominal_s:.1} s; confl = boom-to-boom conflicts between holes per scenario plan; trans = conflicts of a move with a stay or a move among the pairs the timing asked about (the ones that could change its times); b2b = stays of the two booms at the same time closer than the boom-to-boom margin; unsafe = scenarios whose orders could not be timed safely (left out of makespan and dT)"
    );
}

/// The other-side excess as `NN%`, or `-` when both sides are exact (a ratio of rounding).
fn excess(s: &MethodSummary) -> String {
    if s.collar_positioning_mm.mean > 1e-3 && s.other_side_excess_pct.is_finite() {
        // `+ 0.0` turns a rounded −0 into 0.
        format!("{:.0}%", s.other_side_excess_pct.round() + 0.0)
    } else {
        "-".into()
    }
}

fn spread_json(s: &Spread) -> serde_json::Value {
    let f = |v: f64| if v.is_finite() { json!(v) } else { json!(null) };
    json!({"n": s.n, "mean": f(s.mean), "p95": f(s.p95), "max": f(s.max)})
}

/// The summary as one JSON object.
pub fn summary_json(
    summary: &[MethodSummary],
    scenarios: usize,
    aimable: usize,
    nominal_s: f64,
    a: &WhatifArgs,
) -> serde_json::Value {
    let methods: Vec<_> = summary
        .iter()
        .map(|s| {
            json!({
                "method": s.method.name(),
                "located": s.located,
                "failed": s.failed,
                "e_error_mm": spread_json(&s.e_error_mm),
                "h_error_mm": spread_json(&s.h_error_mm),
                "collar_positioning_mm": spread_json(&s.collar_positioning_mm),
                "collar_other_mm": spread_json(&s.collar_other_mm),
                "bottom_positioning_mm": spread_json(&s.bottom_positioning_mm),
                "bottom_other_mm": spread_json(&s.bottom_other_mm),
                "other_side_excess_pct": if s.other_side_excess_pct.is_finite() { json!(s.other_side_excess_pct) } else { json!(null) },
                "unreachable_mean": s.unreachable_mean,
                "clearance_violations_mean": s.clearance_violations_mean,
                "plan_failed": s.plan_failed,
                "makespan_s": spread_json(&s.makespan_s),
                "makespan_change_s": spread_json(&s.makespan_change_s),
                "conflicts_mean": s.conflicts_mean,
                "transit_conflicts_mean": s.transit_conflicts_mean,
                "timing_unresolved": s.timing_unresolved,
                "boom_violations_mean": s.boom_violations_mean,
            })
        })
        .collect();
    json!({"scenarios": scenarios, "aimable": aimable, "seed": a.seed, "nominal_makespan_s": nominal_s, "methods": methods})
}

/// Mean other-side collar error per muck height, one line per method.
pub fn muck_plot(outcomes: &[ScenarioOutcome], methods: &[WhatifMethod]) -> String {
    let series = methods
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let mut by_muck: std::collections::BTreeMap<i64, (f64, usize)> = Default::default();
            for o in outcomes {
                let Ok(ms) = &o.methods else { continue };
                let c = ms[k].errors.collar_other;
                if c.n > 0 {
                    let e = by_muck
                        .entry(o.scenario.muck_mm.round() as i64)
                        .or_default();
                    e.0 += c.mean * c.n as f64;
                    e.1 += c.n;
                }
            }
            Series {
                label: m.name().to_string(),
                points: by_muck
                    .into_iter()
                    .map(|(h, (sum, n))| (h as f64, sum / n as f64))
                    .collect(),
                colour: PALETTE[k % PALETTE.len()],
            }
        })
        .collect();
    plot_svg(&LinePlot {
        title: "Collar error on the other side against muck height".into(),
        x_label: "muck height H, mm".into(),
        y_label: "mean collar error, mm".into(),
        series,
    })
}

/// Figs. 11-12 as `(file name, contents)`: SVG and CSV each.
pub fn figures(points: &[ThetaPoint], theta_true: f64) -> Vec<(&'static str, String)> {
    let deg = |r: f64| r.to_degrees();
    let mut c11 = String::from("theta_left_deg,e_mm,h_mm\n");
    let mut c12 = String::from("theta_left_deg,theta_error_deg,far_side_error_mm\n");
    for p in points {
        let _ = writeln!(c11, "{:.2},{:.3},{:.3}", deg(p.theta_rad), p.e_mm, p.h_mm);
        let _ = writeln!(
            c12,
            "{:.2},{:.4},{:.3}",
            deg(p.theta_rad),
            deg(p.theta_error_rad),
            p.far_error_mm
        );
    }
    let line = |label: &str, k: usize, f: &dyn Fn(&ThetaPoint) -> (f64, f64)| Series {
        label: label.into(),
        points: points.iter().map(f).collect(),
        colour: PALETTE[k],
    };
    let fig11 = plot_svg(&LinePlot {
        title: format!(
            "Fig. 11: single-boom H and E against the assumed theta_L (true {:.2} deg)",
            deg(theta_true)
        ),
        x_label: "assumed theta_L, deg".into(),
        y_label: "mm".into(),
        series: vec![
            line("H", 0, &|p| (deg(p.theta_rad), p.h_mm)),
            line("E", 1, &|p| (deg(p.theta_rad), p.e_mm)),
        ],
    });
    let fig12 = plot_svg(&LinePlot {
        title: "Fig. 12: hole error at the far (right) laser point against the theta error".into(),
        x_label: "theta_L error (assumed - true), deg".into(),
        y_label: "hole error, mm".into(),
        series: vec![line("far side", 1, &|p| {
            (deg(p.theta_error_rad), p.far_error_mm)
        })],
    });
    vec![
        ("fig11.svg", fig11),
        ("fig11.csv", c11),
        ("fig12.svg", fig12),
        ("fig12.csv", c12),
    ]
}

/// Fig. 13 as CSV: one row per method and hole.
pub fn fig13_csv(errors: &[jumbo::whatif::HoleError], pattern: &jumbo::pattern::Pattern) -> String {
    let mut out = String::from("method,hole,id,half,mean_collar_error_mm,trials_drilled\n");
    for e in errors {
        let id = pattern.holes.get(e.hole).map_or("", |h| h.id.as_str());
        let _ = writeln!(
            out,
            "{},{},{},{},{:.3},{}",
            e.method.name(),
            e.hole,
            id,
            e.half,
            e.mean_collar_error_mm,
            e.drilled
        );
    }
    out
}

/// Fig. 13 as SVG: as in the paper, the original method (single-left) against the dual
/// method, plus fused: the collar error of every hole by hole number, one line per half of
/// the face. The CSV has every method.
pub fn fig13_svg(errors: &[jumbo::whatif::HoleError]) -> String {
    let mut methods: Vec<_> = errors.iter().map(|e| e.method).collect();
    methods.dedup();
    let shown = ["single-left", "dual", "fused"];
    methods.retain(|m| shown.contains(&m.name()));
    let mut series = Vec::new();
    for (k, m) in methods.iter().enumerate() {
        for (j, half) in [jumbo::rig::Side::Left, jumbo::rig::Side::Right]
            .into_iter()
            .enumerate()
        {
            let points = errors
                .iter()
                .filter(|e| e.method == *m && e.half == half)
                .map(|e| (e.hole as f64, e.mean_collar_error_mm))
                .collect();
            series.push(Series {
                label: format!("{} ({} half)", m.name(), half),
                points,
                colour: PALETTE[(2 * k + j) % PALETTE.len()],
            });
        }
    }
    plot_svg(&LinePlot {
        title: "Fig. 13: hole (collar) error per hole by side and method, at the paper's parking"
            .into(),
        x_label: "hole number in the pattern".into(),
        y_label: "mean collar error, mm".into(),
        series,
    })
}
