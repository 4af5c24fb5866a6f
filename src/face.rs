//! The face as located: a plane through the two bit-contact points, level in the vertical.
//!
//! Locating gives where each aligned boom's bit touches the face
//! ([`crate::locate::contact`]). With no third point measured, the face is taken as the
//! plane through those two points that contains the vertical, so Z varies linearly with X_G:
//! the paper's face is 105.9 mm further ahead on the left.

use nalgebra::{Vector2, Vector3};

/// The current face: Z_G = `z_at_origin` + `dz_dx` · X_G, for every Y_G.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    /// Z_G of the face on the tunnel centreline (X_G = 0), mm.
    pub z_at_origin: f64,
    /// Change of the face's Z_G per mm of X_G (leftward).
    pub dz_dx: f64,
}

impl Face {
    /// A flat face perpendicular to the tunnel at Z_G = `z`.
    pub fn flat(z: f64) -> Face {
        Face {
            z_at_origin: z,
            dz_dx: 0.0,
        }
    }

    /// The vertical plane through the points `a` and `b` of {G} (the two bit contacts).
    pub fn through_points(a: Vector3<f64>, b: Vector3<f64>) -> Face {
        let dx = a.x - b.x;
        let dz_dx = if dx.abs() > 1e-9 {
            (a.z - b.z) / dx
        } else {
            0.0
        };
        Face {
            z_at_origin: a.z - dz_dx * a.x,
            dz_dx,
        }
    }

    /// The face through Z_G = 0 at the left laser point and Z_G = −`left_ahead` at the right:
    /// the face of a scene whose truth is given at the laser points (the what-if's).
    pub fn through_lasers(left: Vector2<f64>, right: Vector2<f64>, left_ahead: f64) -> Face {
        let dx = left.x - right.x;
        let dz_dx = if dx.abs() > 1e-9 {
            left_ahead / dx
        } else {
            0.0
        };
        Face {
            z_at_origin: -dz_dx * left.x,
            dz_dx,
        }
    }

    /// Z_G of the face at lateral position `x`.
    pub fn z_at(&self, x: f64) -> f64 {
        self.z_at_origin + self.dz_dx * x
    }

    /// The face point at (X_G, Y_G) = `p`.
    pub fn point(&self, p: Vector2<f64>) -> Vector3<f64> {
        Vector3::new(p.x, p.y, self.z_at(p.x))
    }

    /// Where the line through `point` along `dir` meets the face, if it is not parallel to it.
    pub fn intersect(&self, point: Vector3<f64>, dir: Vector3<f64>) -> Option<Vector3<f64>> {
        // (point + t dir).z − dz_dx (point + t dir).x − z0 = 0.
        let denom = dir.z - self.dz_dx * dir.x;
        if denom.abs() < 1e-12 {
            return None;
        }
        let t = (self.z_at(point.x) - point.z) / denom;
        Some(point + dir * t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_face_is_105_9_mm_ahead_on_the_left() {
        let f = Face::through_lasers(
            Vector2::new(1645.0, 1875.0),
            Vector2::new(-1580.0, 1840.0),
            105.9,
        );
        assert!(f.z_at(1645.0).abs() < 1e-12);
        assert!((f.z_at(-1580.0) + 105.9).abs() < 1e-12);
        let hit = f
            .intersect(Vector3::new(0.0, 1000.0, -5000.0), Vector3::z())
            .unwrap();
        assert!((hit.z - f.z_at(0.0)).abs() < 1e-12 && hit.x == 0.0);
    }
}
