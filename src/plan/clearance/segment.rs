//! The distance between two segments, the inner loop of every capsule query (the bounding
//! capsules of [`super::solid`] are measured millions of times per plan and per what-if
//! sweep). Closed form after Ericson (*Real-Time Collision Detection*, 5.1.9): the closest
//! points of the two lines, clamped to the segments, one parameter at a time. parry's general
//! n-dimensional routine gives the same distances (the tests compare them) at several times
//! the cost, since it also classifies where the closest points lie.
//!
//! The two points it measures between lie on the segments, so the distance is never below
//! the true least distance, less rounding. Nearly parallel segments (an angle θ below about
//! 1e-7 rad) are where rounding bites: the normal equations degenerate and picking the ends
//! from them can overestimate by up to θ·L (a review measured 6.7e-5 mm on 4 m segments).
//! There the distance is the least of the four endpoint-to-segment distances instead, which
//! is exact unless the closest points of both are interior, and then over by at most θ·L <
//! 1e-7·L (under 1e-3 mm for the rig's solids, all shorter than 10 m). The capsule lower
//! bound built on it (`Solid::distance_lower_bound`) subtracts [`ROUNDING_MM`] for that. The
//! tests compare 3,000 such pairs with an independent reference (a ternary search of the
//! point-to-segment distance, which is convex).

use parry3d_f64::math::Vector;
use parry3d_f64::shape::Segment;

/// What the capsule lower bound subtracts for rounding in [`segment_distance`], mm.
pub(crate) const ROUNDING_MM: f64 = 1e-3;

/// Squared lengths below this are points (mm²).
const POINT_MM2: f64 = 1e-18;

/// |d1 × d2|² at most this fraction of |d1|² |d2|² (an angle below about 1e-7 rad): the
/// normal equations are degenerate to rounding (module docs).
const PARALLEL: f64 = 1e-14;

/// Least distance from point `x` to segment `s`, mm.
fn point_segment(x: Vector, s: &Segment) -> f64 {
    let d = s.b - s.a;
    let len2 = d.dot(d);
    let t = if len2 <= POINT_MM2 {
        0.0
    } else {
        ((x - s.a).dot(d) / len2).clamp(0.0, 1.0)
    };
    (x - (s.a + d * t)).length()
}

/// Least distance between segments `p` and `q` (same frame), mm.
pub(crate) fn segment_distance(p: &Segment, q: &Segment) -> f64 {
    let (d1, d2) = (p.b - p.a, q.b - q.a);
    let r = p.a - q.a;
    let (a, e, f) = (d1.dot(d1), d2.dot(d2), d2.dot(r));
    if a > POINT_MM2 && e > POINT_MM2 {
        let b = d1.dot(d2);
        if a * e - b * b <= PARALLEL * a * e {
            return point_segment(p.a, q)
                .min(point_segment(p.b, q))
                .min(point_segment(q.a, p))
                .min(point_segment(q.b, p));
        }
    }
    let (s, t) = if a <= POINT_MM2 && e <= POINT_MM2 {
        (0.0, 0.0)
    } else if a <= POINT_MM2 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(r);
        if e <= POINT_MM2 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            // Parallel lines: any s; take the start and let t follow.
            let s = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let t = (b * s + f) / e;
            if t < 0.0 {
                ((-c / a).clamp(0.0, 1.0), 0.0)
            } else if t > 1.0 {
                (((b - c) / a).clamp(0.0, 1.0), 1.0)
            } else {
                (s, t)
            }
        }
    };
    let gap: Vector = (p.a + d1 * s) - (q.a + d2 * t);
    gap.length()
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry3d_f64::math::Pose;
    use parry3d_f64::query::details::distance_segment_segment;
    use proptest::prelude::*;

    fn seg(a: [f64; 3], b: [f64; 3]) -> Segment {
        Segment::new(Vector::new(a[0], a[1], a[2]), Vector::new(b[0], b[1], b[2]))
    }

    fn parry(p: &Segment, q: &Segment) -> f64 {
        distance_segment_segment(&Pose::IDENTITY, p, q)
    }

    #[test]
    fn known_distances() {
        // Crossing at 100 mm height; end to end along X; parallel and offset; a point.
        let x = seg([-1000.0, 0.0, 0.0], [1000.0, 0.0, 0.0]);
        assert!(
            (segment_distance(&x, &seg([0.0, -5.0, 100.0], [0.0, 5.0, 100.0])) - 100.0).abs()
                < 1e-12
        );
        assert!(
            (segment_distance(&x, &seg([1500.0, 0.0, 0.0], [2500.0, 0.0, 0.0])) - 500.0).abs()
                < 1e-12
        );
        let parallel = seg([500.0, 300.0, 400.0], [3000.0, 300.0, 400.0]);
        assert!((segment_distance(&x, &parallel) - 500.0).abs() < 1e-12);
        let point = seg([1300.0, 400.0, 0.0], [1300.0, 400.0, 0.0]);
        assert!((segment_distance(&x, &point) - 500.0).abs() < 1e-12);
        assert!((segment_distance(&point, &x) - 500.0).abs() < 1e-12);
    }

    /// An independent reference: the distance from p(s) to segment q is convex in s, so a
    /// long ternary search finds its least value.
    fn reference(p: &Segment, q: &Segment) -> f64 {
        let at = |s: f64| point_segment(p.a + (p.b - p.a) * s, q);
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..200 {
            let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
            if at(m1) <= at(m2) {
                hi = m2;
            } else {
                lo = m1;
            }
        }
        at(0.5 * (lo + hi)).min(at(0.0)).min(at(1.0))
    }

    #[test]
    fn nearly_parallel_segments_far_from_their_lines_closest_approach() {
        // 4 m segments a few 1e-8 rad apart, 252 mm apart sideways, the second shifted along
        // so that the lines' closest approach lies outside both: the normal equations are
        // degenerate there and may pick the wrong ends, overestimating by about θ·L.
        let mut worst: f64 = 0.0;
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..3000 {
            let theta = 5e-8 * (2.0 * unit() - 1.0);
            let (len_p, len_q) = (1000.0 + 4000.0 * unit(), 1000.0 + 4000.0 * unit());
            let shift = -5000.0 + 10000.0 * unit();
            let (side, up) = (500.0 * unit(), 100.0 * unit());
            let p = seg([0.0, 0.0, 0.0], [len_p, 0.0, 0.0]);
            let (c, s) = (theta.cos(), theta.sin());
            let q = seg([shift, side, up], [shift + len_q * c, side + len_q * s, up]);
            worst = worst.max(segment_distance(&p, &q) - reference(&p, &q));
        }
        assert!(worst < 1e-6, "overestimates by {worst} mm");
    }

    fn coord() -> impl Strategy<Value = [f64; 3]> {
        prop::array::uniform3(-5000.0f64..5000.0)
    }

    proptest! {
        #[test]
        fn matches_parry(a in coord(), b in coord(), c in coord(), d in coord()) {
            let (p, q) = (seg(a, b), seg(c, d));
            let ours = segment_distance(&p, &q);
            prop_assert!((ours - parry(&p, &q)).abs() < 1e-6, "{} {}", ours, parry(&p, &q));
            prop_assert!((ours - segment_distance(&q, &p)).abs() < 1e-6);
        }

        #[test]
        fn matches_parry_near_parallel(
            a in coord(),
            dir in prop::array::uniform3(-1.0f64..1.0),
            tilt in prop::array::uniform3(-1e-6f64..1e-6),
            offset in coord(),
            len in (1.0f64..6000.0, 1.0f64..6000.0),
            shift in -3000.0f64..3000.0,
        ) {
            let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
            prop_assume!(n > 1e-3);
            let u = dir.map(|x| x / n);
            let b = [0, 1, 2].map(|k| a[k] + u[k] * len.0);
            let c = [0, 1, 2].map(|k| a[k] + offset[k] * 0.1 + u[k] * shift);
            let d = [0, 1, 2].map(|k| c[k] + (u[k] + tilt[k]) * len.1);
            let (p, q) = (seg(a, b), seg(c, d));
            // Against the independent reference, not parry: parry's own routine overestimates
            // nearly parallel pairs by up to the angle times the length (seen: 4.5e-5 mm).
            let ours = segment_distance(&p, &q);
            let truth = reference(&p, &q);
            prop_assert!((ours - truth).abs() < 1e-6, "{} against {}", ours, truth);
            prop_assert!(ours <= truth + ROUNDING_MM, "{} above {}", ours, truth);
        }
    }
}
