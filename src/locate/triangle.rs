//! Eq. (8): O_C is the third vertex of a triangle whose other vertices are the laser points
//! and whose sides are L_L and L_R. Two circles, two roots.

use nalgebra::Vector2;

use super::LocateError;

/// How far the circles may miss each other and still count as touching, mm. Near the line
/// through the lasers the two roots merge and reading noise can pull the circles a few
/// millimetres apart; the touching point is then the least-squares answer (and the dual
/// report warns that the triangle is degenerate). A larger miss is an error.
pub const TANGENT_TOLERANCE_MM: f64 = 30.0;

/// The two intersections of the circle of radius `r_left` about `left` with the circle of
/// radius `r_right` about `right`, lower V first. Circles that miss by at most
/// [`TANGENT_TOLERANCE_MM`] give the point on the baseline that best fits both radii, twice.
pub fn intersect(
    left: Vector2<f64>,
    r_left: f64,
    right: Vector2<f64>,
    r_right: f64,
) -> Result<[Vector2<f64>; 2], LocateError> {
    let d_vec = right - left;
    let d = d_vec.norm();
    let fail = |why| LocateError::NoIntersection {
        l_left: r_left,
        l_right: r_right,
        laser_distance: d,
        why,
    };
    let along = d_vec / d;
    if d > r_left + r_right {
        if d - (r_left + r_right) > TANGENT_TOLERANCE_MM {
            return Err(fail(
                "L_L + L_R is shorter than the distance between the lasers",
            ));
        }
        // Between the lasers: share the miss equally.
        let p = left + along * (r_left + 0.5 * (d - r_left - r_right));
        return Ok([p, p]);
    }
    if d < (r_left - r_right).abs() {
        if (r_left - r_right).abs() - d > TANGENT_TOLERANCE_MM {
            return Err(fail(
                "|L_L - L_R| is longer than the distance between the lasers",
            ));
        }
        // Beyond the nearer laser, on the baseline.
        let a = if r_left > r_right {
            0.5 * (r_left + d + r_right)
        } else {
            0.5 * (d - r_right - r_left)
        };
        let p = left + along * a;
        return Ok([p, p]);
    }
    // Distance from `left` along the baseline to the chord, and half the chord.
    let a = (r_left * r_left - r_right * r_right + d * d) / (2.0 * d);
    let half_chord = (r_left * r_left - a * a).max(0.0).sqrt();
    let normal = Vector2::new(-along.y, along.x);
    let foot = left + along * a;
    let p = foot + normal * half_chord;
    let q = foot - normal * half_chord;
    Ok(if p.y <= q.y { [p, q] } else { [q, p] })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_four_five_triangle() {
        let [lo, hi] = intersect(Vector2::new(0.0, 0.0), 3.0, Vector2::new(5.0, 0.0), 4.0).unwrap();
        assert!((lo - Vector2::new(1.8, -2.4)).norm() < 1e-12);
        assert!((hi - Vector2::new(1.8, 2.4)).norm() < 1e-12);
    }

    #[test]
    fn circles_that_just_miss_touch_at_the_least_squares_point() {
        // Gap of 2 between circles of radii 3 and 4 about points 9 apart.
        let [a, b] = intersect(Vector2::new(0.0, 0.0), 3.0, Vector2::new(9.0, 0.0), 4.0).unwrap();
        assert_eq!(a, b);
        assert!((a - Vector2::new(4.0, 0.0)).norm() < 1e-12);
        // Internal: radius 10 about 0 and 1 about 5: the best point is at 8 (misses by 2 and 2).
        let [c, _] = intersect(Vector2::new(0.0, 0.0), 10.0, Vector2::new(5.0, 0.0), 1.0).unwrap();
        assert!((c - Vector2::new(8.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn circles_too_far_apart_are_an_error_with_the_numbers() {
        let e = intersect(Vector2::new(0.0, 0.0), 1.0, Vector2::new(50.0, 0.0), 1.0).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("L_L = 1.0") && msg.contains("|O_L O_R| = 50.0"),
            "{msg}"
        );
    }
}
