//! Drill-direction policies for a reach map, in the face frame {G}.

use nalgebra::{Vector2, Vector3};

use crate::site::Profile;

/// How holes are pointed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DirectionPolicy {
    /// Along the tunnel (Z_G).
    Parallel,
    /// Tilted outward by this angle (radians), radially away from the profile's centre.
    LookOut(f64),
    /// Tilted down by this angle (radians), as lifters are.
    LookDown(f64),
}

impl DirectionPolicy {
    /// The unit drill direction for a hole collared at face point `p`.
    pub fn direction(&self, profile: &Profile, p: Vector2<f64>) -> Vector3<f64> {
        let tilt = |angle: f64, outward: Vector2<f64>| {
            let (s, c) = angle.sin_cos();
            Vector3::new(s * outward.x, s * outward.y, c)
        };
        match *self {
            DirectionPolicy::Parallel => Vector3::z(),
            DirectionPolicy::LookDown(a) => tilt(a, Vector2::new(0.0, -1.0)),
            DirectionPolicy::LookOut(a) => tilt(a, outward(profile, p)),
        }
    }

    /// A short name for reports, e.g. `lookdown:10`.
    pub fn label(&self) -> String {
        match *self {
            DirectionPolicy::Parallel => "parallel".into(),
            DirectionPolicy::LookOut(a) => format!("lookout:{}", a.to_degrees()),
            DirectionPolicy::LookDown(a) => format!("lookdown:{}", a.to_degrees()),
        }
    }
}

/// Outward unit direction in the face plane at `p`: radially away from the profile's
/// centre (the arch's circle centre; mid-height for a rectangle).
fn outward(profile: &Profile, p: Vector2<f64>) -> Vector2<f64> {
    let centre_y = profile
        .arch_circle()
        .map_or(profile.height() / 2.0, |(y, _)| y);
    let v = Vector2::new(p.x, p.y - centre_y);
    if v.norm() < 1e-9 {
        Vector2::new(0.0, 1.0)
    } else {
        v.normalize()
    }
}
