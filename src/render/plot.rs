//! Line plots as SVG text, for the what-if figures (the paper's Figs. 11-12, hole error
//! against muck): axes with round-number ticks, one polyline with point marks per series,
//! a legend. Unlike [`super::scene`] the coordinates are plot units, not face millimetres.

use std::fmt::Write;

use super::scene::Colour;
use super::svg::escape;

/// One line of a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points (x, y) in plot units; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Line colour.
    pub colour: Colour,
}

/// A whole plot.
#[derive(Debug, Clone, PartialEq)]
pub struct LinePlot {
    /// Title line.
    pub title: String,
    /// X axis label (with its unit).
    pub x_label: String,
    /// Y axis label (with its unit).
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
}

/// Distinct colours for series, in order.
pub const PALETTE: [Colour; 6] = [
    Colour::rgb(0x1f, 0x77, 0xb4),
    Colour::rgb(0xd6, 0x27, 0x28),
    Colour::rgb(0x2c, 0xa0, 0x2c),
    Colour::rgb(0xff, 0x7f, 0x0e),
    Colour::rgb(0x94, 0x67, 0xbd),
    Colour::rgb(0x8c, 0x56, 0x4b),
];

const W: f64 = 720.0;
const H: f64 = 440.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 180.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 50.0;

/// A "nice" tick step for a span (1, 2 or 5 × 10^k, about five ticks).
fn tick_step(span: f64) -> f64 {
    let raw = (span / 5.0).max(1e-12);
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    mag * if f < 1.5 {
        1.0
    } else if f < 3.5 {
        2.0
    } else if f < 7.5 {
        5.0
    } else {
        10.0
    }
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        return (lo - 1.0, hi + 1.0);
    }
    let step = tick_step(hi - lo);
    ((lo / step).floor() * step, (hi / step).ceil() * step)
}

/// The plot as a standalone SVG document.
pub fn plot_svg(p: &LinePlot) -> String {
    let pts = || p.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = range(pts().map(|q| q.0));
    let (y0, y1) = range(pts().map(|q| q.1));
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let px = |x: f64| LEFT + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| TOP + ph - (y - y0) / (y1 - y0) * ph;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{LEFT}" y="22" font-size="14">{}</text>"#,
        escape(&p.title)
    );
    let _ = writeln!(
        s,
        r##"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="#222"/>"##
    );
    let _ = writeln!(s, r##"<g class="ticks" stroke="#ccc">"##);
    let (sx, sy) = (tick_step(x1 - x0), tick_step(y1 - y0));
    let mut labels = String::new();
    let mut k = (x0 / sx).ceil() as i64;
    while (k as f64) * sx <= x1 + 1e-9 * sx {
        let x = k as f64 * sx;
        let _ = writeln!(
            s,
            r#"<line x1="{0:.1}" y1="{TOP}" x2="{0:.1}" y2="{1:.1}"/>"#,
            px(x),
            TOP + ph
        );
        let _ = writeln!(
            labels,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            px(x),
            TOP + ph + 15.0,
            fmt_tick(x)
        );
        k += 1;
    }
    let mut k = (y0 / sy).ceil() as i64;
    while (k as f64) * sy <= y1 + 1e-9 * sy {
        let y = k as f64 * sy;
        let _ = writeln!(
            s,
            r#"<line x1="{LEFT}" y1="{0:.1}" x2="{1:.1}" y2="{0:.1}"/>"#,
            py(y),
            LEFT + pw
        );
        let _ = writeln!(
            labels,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
            LEFT - 6.0,
            py(y) + 4.0,
            fmt_tick(y)
        );
        k += 1;
    }
    let _ = writeln!(s, "</g>\n{labels}");
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
        LEFT + pw / 2.0,
        H - 12.0,
        escape(&p.x_label)
    );
    let _ = writeln!(
        s,
        r#"<text transform="translate(18 {:.1}) rotate(-90)" text-anchor="middle">{}</text>"#,
        TOP + ph / 2.0,
        escape(&p.y_label)
    );
    for (i, series) in p.series.iter().enumerate() {
        let c = series.colour.hex();
        let path: Vec<String> = series
            .points
            .iter()
            .filter(|q| q.0.is_finite() && q.1.is_finite())
            .map(|q| format!("{:.1},{:.1}", px(q.0), py(q.1)))
            .collect();
        let _ = writeln!(
            s,
            r#"<g class="series" data-label="{}"><polyline fill="none" stroke="{c}" stroke-width="2" points="{}"/>"#,
            escape(&series.label),
            path.join(" ")
        );
        for q in &path {
            let (x, y) = q.split_once(',').unwrap_or(("0", "0"));
            let _ = writeln!(s, r#"<circle cx="{x}" cy="{y}" r="2.5" fill="{c}"/>"#);
        }
        let ly = TOP + 14.0 + 18.0 * i as f64;
        let lx = LEFT + pw + 14.0;
        let _ = writeln!(
            s,
            r#"<line x1="{lx}" y1="{ly}" x2="{:.1}" y2="{ly}" stroke="{c}" stroke-width="2"/><text x="{:.1}" y="{:.1}">{}</text></g>"#,
            lx + 20.0,
            lx + 26.0,
            ly + 4.0,
            escape(&series.label)
        );
    }
    s.push_str("</svg>\n");
    s
}

fn fmt_tick(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    if r == r.trunc() {
        format!("{r:.0}")
    } else {
        format!("{r}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_every_series_is_drawn() {
        assert_eq!(tick_step(20.0), 5.0);
        assert_eq!(tick_step(700.0), 100.0);
        let p = LinePlot {
            title: "H & E".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series {
                label: "a<b".into(),
                points: vec![(-10.0, 782.0), (0.0, 501.0), (10.0, 224.0), (f64::NAN, 1.0)],
                colour: PALETTE[0],
            }],
        };
        let svg = plot_svg(&p);
        assert!(svg.contains("H &amp; E") && svg.contains("a&lt;b"));
        assert_eq!(svg.matches("<circle").count(), 3);
    }
}
