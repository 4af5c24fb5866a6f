//! Plane and space geometry the pattern needs: the nearest point of the profile boundary
//! (for look-out and for how far a hole bottom leaves the profile), the closest approach of
//! two hole axes, and inward offsets of the roof-and-walls chain (for laying out rings).
//!
//! The boundary is the profile's own outline polygon, finely divided, so the rules here
//! hold for every profile shape the site module knows.

use nalgebra::{Vector2, Vector3};

use crate::site::Profile;

/// Chords per arch in the boundary polygon: the sagitta of one chord of a 2.4 m arch is
/// under 0.05 mm.
const BOUNDARY_ARCH_SEGMENTS: usize = 256;

/// The nearest boundary point of a profile to a face point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryPoint {
    /// The nearest point on the boundary, face frame, mm.
    pub point_mm: Vector2<f64>,
    /// The outward unit normal of the boundary there.
    pub outward: Vector2<f64>,
    /// Distance from the query point, mm; negative when the point is inside the profile.
    pub signed_distance_mm: f64,
}

/// The boundary point of `profile` nearest `p` (face frame, mm), computed on the exact
/// shape: straight floor and walls, and for an arch the circle itself.
pub fn nearest_boundary(profile: &Profile, p: Vector2<f64>) -> BoundaryPoint {
    let half = profile.width() / 2.0;
    // Candidates: (nearest point, outward normal of that piece of boundary).
    let mut candidates: Vec<(Vector2<f64>, Vector2<f64>)> = Vec::with_capacity(5);
    let on_segment = |a: Vector2<f64>, b: Vector2<f64>| {
        let d = b - a;
        let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        a + d * t
    };
    let floor = (Vector2::new(-half, 0.0), Vector2::new(half, 0.0));
    candidates.push((on_segment(floor.0, floor.1), Vector2::new(0.0, -1.0)));
    let wall_top = match *profile {
        Profile::Rect { height_mm, .. } => height_mm,
        Profile::Arch { wall_mm, .. } => wall_mm,
    };
    for side in [1.0, -1.0] {
        if wall_top > 0.0 {
            let (a, b) = (
                Vector2::new(side * half, 0.0),
                Vector2::new(side * half, wall_top),
            );
            candidates.push((on_segment(a, b), Vector2::new(side, 0.0)));
        }
    }
    match *profile {
        Profile::Rect { height_mm, .. } => {
            let (a, b) = (
                Vector2::new(-half, height_mm),
                Vector2::new(half, height_mm),
            );
            candidates.push((on_segment(a, b), Vector2::new(0.0, 1.0)));
        }
        Profile::Arch {
            width_mm,
            height_mm,
            wall_mm,
        } => {
            // The site profile's arch circle: chord = width, rise = height − wall.
            let (centre_y, r) = profile.arch_circle().unwrap_or((wall_mm, width_mm / 2.0));
            let centre = Vector2::new(0.0, centre_y);
            let v = p - centre;
            let spring_y = wall_mm;
            let q = if v.norm() > 1e-9 {
                centre + v * (r / v.norm())
            } else {
                Vector2::new(0.0, height_mm)
            };
            if q.y >= spring_y - 1e-9 {
                candidates.push((q, (q - centre) / r));
            } else {
                for side in [1.0, -1.0] {
                    let end = Vector2::new(side * half, spring_y);
                    candidates.push((end, (end - centre) / r));
                }
            }
        }
    }
    let (point_mm, edge_normal) = candidates
        .into_iter()
        .min_by(|a, b| (a.0 - p).norm().total_cmp(&(b.0 - p).norm()))
        .unwrap_or((p, Vector2::new(0.0, 1.0)));
    let dist = (p - point_mm).norm();
    let sign = if profile.contains(p) { -1.0 } else { 1.0 };
    // Off the boundary, the direction to the nearest point is the normal even at a corner;
    // on it, the normal of the piece it lies on.
    let outward = if dist > 1e-6 {
        (p - point_mm) * (sign / dist)
    } else {
        edge_normal
    };
    BoundaryPoint {
        point_mm,
        outward,
        signed_distance_mm: sign * dist,
    }
}

fn signed_area(poly: &[Vector2<f64>]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| poly[i].perp(&poly[(i + 1) % n]))
        .sum::<f64>()
        / 2.0
}

/// Closest approach of two segments `p0→p1` and `q0→q1` in space: the distance and the
/// parameters (0..1) along each segment where it happens.
pub fn segment_distance(
    p0: Vector3<f64>,
    p1: Vector3<f64>,
    q0: Vector3<f64>,
    q1: Vector3<f64>,
) -> (f64, f64, f64) {
    // Ericson, Real-Time Collision Detection (2005), §5.1.9.
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let a = d1.norm_squared();
    let e = d2.norm_squared();
    let f = d2.dot(&r);
    let (s, t) = if a <= f64::EPSILON && e <= f64::EPSILON {
        (0.0, 0.0)
    } else if a <= f64::EPSILON {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= f64::EPSILON {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    let dist = ((p0 + d1 * s) - (q0 + d2 * t)).norm();
    (dist, s, t)
}

/// The roof-and-walls chain of `profile` (everything but the floor), from the floor corner
/// at +X over the roof to the floor corner at −X, offset inwards by `inset_mm` (mitred at
/// corners) and cut off below `min_y_mm`. Empty when nothing is left.
pub fn inner_chain(profile: &Profile, inset_mm: f64, min_y_mm: f64) -> Vec<Vector2<f64>> {
    let outline = profile.outline(BOUNDARY_ARCH_SEGMENTS);
    let ccw = signed_area(&outline) > 0.0;
    // The outline starts with the floor edge; the chain is everything after it.
    let mut chain: Vec<Vector2<f64>> = outline[1..].to_vec();
    chain.push(outline[0]);
    chain.dedup_by(|a, b| (*a - *b).norm() < 1e-9);
    let normal = |a: Vector2<f64>, b: Vector2<f64>| {
        let d = (b - a).normalize();
        // Inward normal: the outward one reversed.
        if ccw {
            Vector2::new(-d.y, d.x)
        } else {
            Vector2::new(d.y, -d.x)
        }
    };
    let n = chain.len();
    let mut offset = Vec::with_capacity(n);
    for i in 0..n {
        let m = match (i.checked_sub(1), chain.get(i + 1)) {
            (None, Some(&next)) => normal(chain[i], next),
            (Some(prev), None) => normal(chain[prev], chain[i]),
            (Some(prev), Some(&next)) => {
                let (n1, n2) = (normal(chain[prev], chain[i]), normal(chain[i], next));
                (n1 + n2) / (1.0 + n1.dot(&n2)).max(1e-6)
            }
            (None, None) => Vector2::zeros(),
        };
        offset.push(chain[i] + m * inset_mm);
    }
    clip_below(&offset, min_y_mm)
}

/// The part of an open polyline at or above `min_y`, assuming it dips below only at its
/// two ends (true for a roof-and-walls chain).
fn clip_below(chain: &[Vector2<f64>], min_y: f64) -> Vec<Vector2<f64>> {
    let mut out = Vec::new();
    for w in chain.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (ina, inb) = (a.y >= min_y, b.y >= min_y);
        if ina {
            out.push(a);
        }
        if ina != inb {
            let t = (min_y - a.y) / (b.y - a.y);
            out.push(a + (b - a) * t);
        }
    }
    if let Some(&last) = chain.last()
        && last.y >= min_y
    {
        out.push(last);
    }
    out.dedup_by(|a, b| (*a - *b).norm() < 1e-9);
    // A chain that fell apart (offset past the crown) has crossed itself: keep only a
    // chain that still runs from +X to −X.
    if out.len() < 2 || out[0].x <= out[out.len() - 1].x {
        Vec::new()
    } else {
        out
    }
}

/// Distance from `p` to an open polyline, mm.
pub fn distance_to_polyline(chain: &[Vector2<f64>], p: Vector2<f64>) -> f64 {
    chain
        .windows(2)
        .map(|w| {
            let d = w[1] - w[0];
            let len2 = d.norm_squared();
            let t = if len2 > 0.0 {
                ((p - w[0]).dot(&d) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p - (w[0] + d * t)).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Points along an open polyline, both ends included, no two neighbours more than
/// `max_spacing_mm` apart along the line, evenly spaced. Corners sharper than 20° keep a
/// point of their own so that rectangle corners get a hole.
pub fn spaced_along(chain: &[Vector2<f64>], max_spacing_mm: f64) -> Vec<Vector2<f64>> {
    spaced_onto(chain, chain, max_spacing_mm)
}

/// The points [`spaced_along`] `line` would give, each placed at the same place of its
/// segment on `target`, a chain with as many vertices (an inward offset of the same line,
/// as [`inner_chain`] makes them). So holes are spaced along the contour line and
/// collared on the offset. If the chains do not correspond, spaced along `target` itself.
pub fn spaced_onto(
    line: &[Vector2<f64>],
    target: &[Vector2<f64>],
    max_spacing_mm: f64,
) -> Vec<Vector2<f64>> {
    if line.len() != target.len() {
        return spaced_onto(target, target, max_spacing_mm);
    }
    if line.len() < 2 || max_spacing_mm <= 0.0 {
        return target.to_vec();
    }
    let on_target = |(i, t): (usize, f64)| match target.get(i + 1) {
        Some(&b) => target[i] + (b - target[i]) * t,
        None => target[i],
    };
    // Split at sharp corners into sides, by the index of their first vertex.
    let mut starts = vec![0usize];
    for i in 1..line.len() - 1 {
        let (d1, d2) = (
            (line[i] - line[i - 1]).normalize(),
            (line[i + 1] - line[i]).normalize(),
        );
        if d1.dot(&d2) < 20f64.to_radians().cos() {
            starts.push(i);
        }
    }
    starts.push(line.len() - 1);
    let mut points = vec![target[0]];
    for w in starts.windows(2) {
        let (first, last) = (w[0], w[1]);
        let side = &line[first..=last];
        let lengths: Vec<f64> = side.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
        let total: f64 = lengths.iter().sum();
        let count = (total / max_spacing_mm).ceil().max(1.0) as usize;
        for k in 1..=count {
            let (i, t) = place_at(&lengths, total * k as f64 / count as f64);
            points.push(on_target((first + i, t)));
        }
    }
    points
}

/// The segment and the fraction along it at arc length `s` of a side with these segment
/// lengths.
fn place_at(lengths: &[f64], s: f64) -> (usize, f64) {
    let mut left = s;
    for (i, &l) in lengths.iter().enumerate() {
        if left <= l || i + 1 == lengths.len() {
            let t = if l > 0.0 {
                (left / l).clamp(0.0, 1.0)
            } else {
                0.0
            };
            return (i, t);
        }
        left -= l;
    }
    (lengths.len().saturating_sub(1), 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: Profile = Profile::Arch {
        width_mm: 4800.0,
        height_mm: 3600.0,
        wall_mm: 1200.0,
    };

    #[test]
    fn nearest_boundary_normal_points_out_of_roof_wall_and_floor() {
        let roof = nearest_boundary(&PAPER, Vector2::new(0.0, 3500.0));
        assert!(
            (roof.outward - Vector2::new(0.0, 1.0)).norm() < 1e-9,
            "{roof:?}"
        );
        assert!((roof.signed_distance_mm + 100.0).abs() < 0.1);
        let wall = nearest_boundary(&PAPER, Vector2::new(2300.0, 600.0));
        assert!((wall.outward - Vector2::new(1.0, 0.0)).norm() < 1e-9);
        let floor = nearest_boundary(&PAPER, Vector2::new(0.0, 50.0));
        assert!((floor.outward - Vector2::new(0.0, -1.0)).norm() < 1e-9);
        let out = nearest_boundary(&PAPER, Vector2::new(0.0, 3700.0));
        assert!((out.signed_distance_mm - 100.0).abs() < 0.1);
    }

    #[test]
    fn crossing_segments_have_zero_distance_and_skew_ones_their_gap() {
        let (d, s, t) = segment_distance(
            Vector3::new(-1.0, 0.0, 0.0),
            Vector3::new(1.0, 0.0, 2.0),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(-1.0, 0.0, 2.0),
        );
        assert!(d < 1e-12 && (s - 0.5).abs() < 1e-12 && (t - 0.5).abs() < 1e-12);
        let (d, _, _) = segment_distance(
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(0.0, 0.0, 10.0),
            Vector3::new(3.0, 4.0, -5.0),
            Vector3::new(3.0, 4.0, 20.0),
        );
        assert!((d - 5.0).abs() < 1e-12);
    }

    #[test]
    fn inner_chain_of_a_rectangle_is_mitred_at_the_roof_corners() {
        let rect = Profile::Rect {
            width_mm: 4000.0,
            height_mm: 3000.0,
        };
        let chain = inner_chain(&rect, 100.0, 500.0);
        assert_eq!(chain.len(), 4);
        assert!((chain[0] - Vector2::new(1900.0, 500.0)).norm() < 1e-9);
        assert!((chain[1] - Vector2::new(1900.0, 2900.0)).norm() < 1e-9);
        assert!((chain[2] - Vector2::new(-1900.0, 2900.0)).norm() < 1e-9);
        assert!((chain[3] - Vector2::new(-1900.0, 500.0)).norm() < 1e-9);
        let spaced = spaced_along(&chain, 1000.0);
        // Walls of 2.4 m get 3 intervals, the roof of 3.8 m gets 4: 3 + 4 + 3 + 1 points.
        assert_eq!(spaced.len(), 11);
        assert!(spaced.contains(&Vector2::new(1900.0, 2900.0)));
    }

    #[test]
    fn inner_chain_vanishes_when_the_offset_passes_the_crown() {
        assert!(inner_chain(&PAPER, 2500.0, 0.0).is_empty());
    }
}
