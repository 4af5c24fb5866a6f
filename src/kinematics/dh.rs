//! The modified (Craig) D-H link transform of eq. (1):
//! `A_i = RotX(α_{i−1}) · TransX(a_{i−1}) · RotZ(θ_i) · TransZ(d_i)`.

use nalgebra::{Matrix3, Translation3, Vector3};

use super::Pose;
use crate::rig::{Joint, JointKind};

/// A_i for `joint` at variable value `q` (radians for revolute, mm for prismatic), eq. (1).
pub fn link_transform(joint: &Joint, q: f64) -> Pose {
    let (theta, d) = match joint.kind {
        JointKind::Revolute { d } => (q, d),
        JointKind::Prismatic { theta } => (theta, q),
    };
    dh_matrix(joint.alpha_sin_cos(), joint.a_prev, theta, d)
}

/// The matrix of eq. (1) from its four parameters (radians, mm).
pub fn modified_dh(alpha_prev: f64, a_prev: f64, theta: f64, d: f64) -> Pose {
    dh_matrix(alpha_prev.sin_cos(), a_prev, theta, d)
}

/// [`modified_dh`] with α_{i−1} given by its sine and cosine.
fn dh_matrix((sa, ca): (f64, f64), a_prev: f64, theta: f64, d: f64) -> Pose {
    let (st, ct) = theta.sin_cos();
    let rot = Matrix3::new(ct, -st, 0.0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca);
    let pos = Vector3::new(a_prev, -d * sa, d * ca);
    Pose::from_parts(
        Translation3::from(pos),
        nalgebra::Rotation3::from_matrix_unchecked(rot),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Isometry3;
    use std::f64::consts::FRAC_PI_2;

    fn composed(alpha: f64, a: f64, theta: f64, d: f64) -> Isometry3<f64> {
        Isometry3::rotation(Vector3::x() * alpha)
            * Isometry3::translation(a, 0.0, 0.0)
            * Isometry3::rotation(Vector3::z() * theta)
            * Isometry3::translation(0.0, 0.0, d)
    }

    #[test]
    fn closed_form_equals_the_four_elementary_motions() {
        for &(alpha, a, theta, d) in &[
            (0.0, 0.0, 0.3, 0.0),
            (-FRAC_PI_2, 180.0, 1.2, 0.0),
            (FRAC_PI_2, 53.0, 3.0, 2598.0),
            (0.7, -12.0, -2.1, 44.0),
        ] {
            let m = modified_dh(alpha, a, theta, d).to_homogeneous();
            let c = composed(alpha, a, theta, d).to_homogeneous();
            assert!((m - c).abs().max() < 1e-12, "{m} vs {c}");
        }
    }

    #[test]
    fn hand_computed_row_two_of_table_one() {
        // α1 = −90°, a1 = 180, θ2 = 90°, d2 = 0, worked by hand from eq. (1):
        // rotation [[0,−1,0],[0,0,1],[−1,0,0]], origin (180, 0, 0).
        let m = modified_dh(-FRAC_PI_2, 180.0, FRAC_PI_2, 0.0);
        let expected = nalgebra::Matrix3::new(0.0, -1.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0);
        assert!((m.rotation.matrix() - expected).abs().max() < 1e-12);
        assert!((m.translation.vector - Vector3::new(180.0, 0.0, 0.0)).norm() < 1e-12);
    }
}
