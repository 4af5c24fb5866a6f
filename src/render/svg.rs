//! Writes any [`Scene`] as a standalone SVG document, by hand: the format is small, and
//! every piece of user text goes through [`escape`].
//!
//! The page shows the face as seen looking at it: X_G (to the left) is drawn to the left
//! and Y_G up, at one scale in both directions. Each point mark is a `<g class="mark …">`
//! carrying its key, so tools and tests can find every hole in the drawing.

use std::fmt::Write;

use nalgebra::Vector2;

use super::scene::{Colour, Mark, MarkSize, Scene, Style, Symbol};

/// Page layout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SvgOptions {
    /// Width of the drawing area, px.
    pub drawing_px: f64,
    /// Margin around everything, px.
    pub margin_px: f64,
    /// Width of the legend column, px.
    pub legend_px: f64,
    /// Longest look line drawn, px (longer ones are shortened, keeping their direction).
    pub max_toward_px: f64,
}

impl Default for SvgOptions {
    fn default() -> Self {
        Self {
            drawing_px: 900.0,
            margin_px: 24.0,
            legend_px: 170.0,
            max_toward_px: 36.0,
        }
    }
}

const TITLE_PX: f64 = 52.0;
const FOOTER_PX: f64 = 56.0;
const LABEL_FONT_PX: f64 = 10.0;
const INK: Colour = Colour::rgb(0x22, 0x22, 0x22);

/// Escapes text for XML content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r') => {}
            c => out.push(c),
        }
    }
    out
}

/// Face frame mm → page px.
struct View {
    scale: f64,
    x_max: f64,
    y_max: f64,
    left: f64,
    top: f64,
}

impl View {
    fn px(&self, p: Vector2<f64>) -> (f64, f64) {
        (
            self.left + (self.x_max - p.x) * self.scale,
            self.top + (self.y_max - p.y) * self.scale,
        )
    }
}

/// The scene as an SVG document.
pub fn to_svg(scene: &Scene, opts: &SvgOptions) -> String {
    let pts = scene.extent_points();
    let lo = pts
        .iter()
        .fold(Vector2::repeat(f64::INFINITY), |m, p| m.inf(p));
    let hi = pts
        .iter()
        .fold(Vector2::repeat(f64::NEG_INFINITY), |m, p| m.sup(p));
    let (lo, hi) = if pts.is_empty() {
        (Vector2::zeros(), Vector2::repeat(1000.0))
    } else {
        (lo, hi)
    };
    let span = (hi - lo).map(|v| v.max(1.0));
    let scale = opts.drawing_px / span.x;
    let drawing_h = span.y * scale;
    let view = View {
        scale,
        x_max: hi.x,
        y_max: hi.y,
        left: opts.margin_px,
        top: opts.margin_px + TITLE_PX,
    };
    let width = opts.margin_px * 3.0 + opts.drawing_px + opts.legend_px;
    let height = view.top + drawing_h + FOOTER_PX + opts.margin_px;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="DejaVu Sans, Arial, sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-size="18" font-weight="bold" fill="{}">{}</text>"#,
        opts.margin_px,
        opts.margin_px + 18.0,
        INK.hex(),
        escape(&scene.title)
    );
    let _ = writeln!(
        s,
        r##"<text x="{:.1}" y="{:.1}" font-size="12" fill="#555555">{}</text>"##,
        opts.margin_px,
        opts.margin_px + 38.0,
        escape(&scene.subtitle)
    );
    for layer in &scene.layers {
        let _ = writeln!(s, r#"<g id="{}">"#, escape(&layer.name));
        for mark in &layer.marks {
            write_mark(&mut s, mark, &view, opts);
        }
        s.push_str("</g>\n");
    }
    write_scale_bar(&mut s, &view, span.x, view.top + drawing_h + 30.0);
    write_legend(
        &mut s,
        scene,
        opts.margin_px * 2.0 + opts.drawing_px,
        view.top,
    );
    s.push_str("</svg>\n");
    s
}

fn style_attrs(style: &Style) -> String {
    let fill = style.fill.map_or("none".to_string(), Colour::hex);
    format!(
        r#"stroke="{}" stroke-width="{:.2}" fill="{fill}""#,
        style.stroke.hex(),
        style.stroke_px
    )
}

fn write_symbol(s: &mut String, symbol: Symbol, (x, y): (f64, f64), d: f64, style: &Style) {
    let r = d / 2.0;
    let a = style_attrs(style);
    let _ = match symbol {
        Symbol::Circle => writeln!(s, r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r:.2}" {a}/>"#),
        Symbol::Square => writeln!(
            s,
            r#"<rect x="{:.2}" y="{:.2}" width="{d:.2}" height="{d:.2}" {a}/>"#,
            x - r,
            y - r
        ),
        Symbol::Triangle => writeln!(
            s,
            r#"<polygon points="{x:.2},{:.2} {:.2},{:.2} {:.2},{:.2}" {a}/>"#,
            y - r * 1.15,
            x + r,
            y + r * 0.85,
            x - r,
            y + r * 0.85
        ),
        Symbol::Diamond => writeln!(
            s,
            r#"<polygon points="{x:.2},{:.2} {:.2},{y:.2} {x:.2},{:.2} {:.2},{y:.2}" {a}/>"#,
            y - r * 1.2,
            x + r * 1.2,
            y + r * 1.2,
            x - r * 1.2
        ),
        Symbol::Dash => writeln!(
            s,
            r#"<line x1="{:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="{}" stroke-width="{:.2}"/>"#,
            x - r,
            x + r,
            style.stroke.hex(),
            style.stroke_px
        ),
    };
}

fn write_mark(s: &mut String, mark: &Mark, view: &View, opts: &SvgOptions) {
    match mark {
        Mark::Line {
            points_mm,
            closed,
            style,
        } => {
            let pts: Vec<String> = points_mm
                .iter()
                .map(|&p| view.px(p))
                .map(|(x, y)| format!("{x:.2},{y:.2}"))
                .collect();
            let tag = if *closed { "polygon" } else { "polyline" };
            let _ = writeln!(
                s,
                r#"<{tag} points="{}" {} stroke-linejoin="round"/>"#,
                pts.join(" "),
                style_attrs(style)
            );
        }
        Mark::Point {
            key,
            class,
            at_mm,
            symbol,
            size,
            style,
            label,
            toward_mm,
        } => {
            let (x, y) = view.px(*at_mm);
            let d = match size {
                MarkSize::TrueMm(mm) => mm * view.scale,
                MarkSize::Px(px) => *px,
            };
            let _ = writeln!(
                s,
                r#"<g class="mark {}" data-key="{}">"#,
                escape(class),
                escape(key)
            );
            if let Some(to) = toward_mm {
                let (tx, ty) = view.px(*to);
                let (dx, dy) = (tx - x, ty - y);
                let len = dx.hypot(dy);
                let k = if len > opts.max_toward_px {
                    opts.max_toward_px / len
                } else {
                    1.0
                };
                if len > 0.5 {
                    let _ = writeln!(
                        s,
                        r#"<line x1="{x:.2}" y1="{y:.2}" x2="{:.2}" y2="{:.2}" stroke="{}" stroke-width="1.2"/>"#,
                        x + dx * k,
                        y + dy * k,
                        style.stroke.hex()
                    );
                }
            }
            write_symbol(s, *symbol, (x, y), d, style);
            if let Some(text) = label {
                let _ = writeln!(
                    s,
                    r#"<text x="{:.2}" y="{:.2}" font-size="{LABEL_FONT_PX}" fill="{}">{}</text>"#,
                    x + d / 2.0 + 2.0,
                    y - d / 2.0 - 1.0,
                    INK.hex(),
                    escape(text)
                );
            }
            s.push_str("</g>\n");
        }
        Mark::Text { at_mm, text } => {
            let (x, y) = view.px(*at_mm);
            let _ = writeln!(
                s,
                r#"<text x="{x:.2}" y="{y:.2}" font-size="11" fill="{}">{}</text>"#,
                INK.hex(),
                escape(text)
            );
        }
    }
}

/// A scale bar of a round length near a fifth of the drawing, in four black and white cells.
fn write_scale_bar(s: &mut String, view: &View, span_mm: f64, y: f64) {
    let target = span_mm / 5.0;
    let nice = [
        100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0, 2500.0, 5000.0, 10000.0,
    ];
    let length_mm = nice
        .iter()
        .copied()
        .rev()
        .find(|&n| n <= target)
        .unwrap_or(100.0);
    let cell = length_mm / 4.0 * view.scale;
    let x0 = view.left;
    let _ = writeln!(s, r#"<g id="scale-bar">"#);
    for k in 0..4 {
        let fill = if k % 2 == 0 {
            INK.hex()
        } else {
            "#ffffff".to_string()
        };
        let _ = writeln!(
            s,
            r#"<rect x="{:.2}" y="{y:.2}" width="{cell:.2}" height="6" fill="{fill}" stroke="{}" stroke-width="1"/>"#,
            x0 + cell * k as f64,
            INK.hex()
        );
    }
    let label = if length_mm >= 1000.0 {
        format!("{} m", length_mm / 1000.0)
    } else {
        format!("{length_mm} mm")
    };
    let _ = writeln!(
        s,
        r#"<text x="{x0:.2}" y="{:.2}" font-size="11" fill="{}">0</text>"#,
        y + 20.0,
        INK.hex()
    );
    let _ = writeln!(
        s,
        r#"<text x="{:.2}" y="{:.2}" font-size="11" text-anchor="middle" fill="{}">{}</text>"#,
        x0 + cell * 4.0,
        y + 20.0,
        INK.hex(),
        escape(&label)
    );
    s.push_str("</g>\n");
}

fn write_legend(s: &mut String, scene: &Scene, x: f64, top: f64) {
    let _ = writeln!(s, r#"<g id="legend">"#);
    let _ = writeln!(
        s,
        r#"<text x="{x:.2}" y="{:.2}" font-size="12" font-weight="bold" fill="{}">Legend</text>"#,
        top + 12.0,
        INK.hex()
    );
    for (i, e) in scene.legend.iter().enumerate() {
        let y = top + 34.0 + 22.0 * i as f64;
        write_symbol(s, e.symbol, (x + 8.0, y - 4.0), 11.0, &e.style);
        let _ = writeln!(
            s,
            r#"<text x="{:.2}" y="{y:.2}" font-size="12" fill="{}">{}</text>"#,
            x + 22.0,
            INK.hex(),
            escape(&e.label)
        );
    }
    s.push_str("</g>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_covers_markup_and_quotes_and_drops_control_characters() {
        assert_eq!(
            escape("a<b & \"c\" 'd'>\u{1}"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;"
        );
    }
}
