//! The distance between two segments, the inner loop of every capsule query (the bounding
//! capsules of [`super::solid`] are measured millions of times per plan and per what-if
//! sweep). Closed form after Ericson (*Real-Time Collision Detection*, 5.1.9): the closest
//! points of the two lines, clamped to the segments, one parameter at a time. parry's general
//! n-dimensional routine gives the same distances (the tests compare them) at several times
//! the cost, since it also classifies where the closest points lie.
//!
//! The two points it measures between lie on the segments, so the distance exceeds the true
//! least distance by rounding only, also for near-parallel segments, where the clamping has
//! freedom (the distance is flat along the common direction there).

use parry3d_f64::math::Vector;
use parry3d_f64::shape::Segment;

/// Squared lengths below this are points (mm²).
const POINT_MM2: f64 = 1e-18;

/// Least distance between segments `p` and `q` (same frame), mm.
pub(crate) fn segment_distance(p: &Segment, q: &Segment) -> f64 {
    let (d1, d2) = (p.b - p.a, q.b - q.a);
    let r = p.a - q.a;
    let (a, e, f) = (d1.dot(d1), d2.dot(d2), d2.dot(r));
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
            let ours = segment_distance(&p, &q);
            prop_assert!((ours - parry(&p, &q)).abs() < 1e-6, "{} {}", ours, parry(&p, &q));
        }
    }
}
