//! Eq. (8): O_C is the third vertex of a triangle whose other vertices are the laser points
//! and whose sides are L_L and L_R. Two circles, two roots.

use nalgebra::Vector2;

use super::LocateError;

/// The two intersections of the circle of radius `r_left` about `left` with the circle of
/// radius `r_right` about `right`, lower V first.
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
    if d > r_left + r_right {
        return Err(fail(
            "L_L + L_R is shorter than the distance between the lasers",
        ));
    }
    if d < (r_left - r_right).abs() {
        return Err(fail(
            "|L_L - L_R| is longer than the distance between the lasers",
        ));
    }
    // Distance from `left` along the baseline to the chord, and half the chord.
    let a = (r_left * r_left - r_right * r_right + d * d) / (2.0 * d);
    let half_chord = (r_left * r_left - a * a).max(0.0).sqrt();
    let along = d_vec / d;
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
    fn circles_too_far_apart_are_an_error_with_the_numbers() {
        let e = intersect(Vector2::new(0.0, 0.0), 1.0, Vector2::new(5.0, 0.0), 1.0).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("L_L = 1.0") && msg.contains("|O_L O_R| = 5.0"),
            "{msg}"
        );
    }
}
