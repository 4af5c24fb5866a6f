//! An independent model of a boom's reach for a fixed drill direction, from forward
//! kinematics and the closed-form wrist of the paper's rig, sharing nothing with the IK.
//!
//! On Table 1's chain the drill axis in frame {3} is
//! `Z_6 = (sin θ5 cos θ4, cos θ5, sin θ5 sin θ4)` (α3 = α4 = α5 = 90°, a3 = d4 = 0), so for a
//! wanted axis w the wrist angles follow from (θ1, θ2, θ3) directly: cos θ5 = w·Y_3 and
//! θ4 = atan2(w·Z_3, w·X_3) (two branches, ±θ5). The model samples (θ1, θ2, θ3) on a grid,
//! solves the wrist, verifies the axis by FK (so a rig where the formula does not hold
//! yields no points rather than wrong ones), slides the feed (d6, the last joint) until the
//! bit touches the face, and keeps the configurations inside every range.

use nalgebra::{Point3, Translation3, Vector2, Vector3};

use crate::face::Face;
use crate::kinematics::Pose;
use crate::kinematics::dh::link_transform;
use crate::rig::{Boom, JOINTS, JointVector};

/// Face points (X_G, Y_G) where `boom` can place its bit with the drill axis exactly along
/// `direction_in_face`, from an `n`×`n`×`n` grid over θ1, θ2, θ3.
pub fn sampled_face_points(
    boom: &Boom,
    carriage_in_face: &Pose,
    face: &Face,
    direction_in_face: Vector3<f64>,
    n: usize,
) -> Vec<Vector2<f64>> {
    let base_in_face = carriage_in_face * Translation3::from(boom.base_in_carriage);
    let want_face = direction_in_face.normalize();
    let want_base = base_in_face.rotation.inverse() * want_face;
    let j = &boom.joints;
    let grid = |i: usize, k: usize| j[i].min + j[i].span() * (k as f64 + 0.5) / n as f64;
    let mut out = Vec::new();
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                let mut q: JointVector = [grid(0, a), grid(1, b), grid(2, c), 0.0, 0.0, j[5].min];
                let frame3 = link_transform(&j[0], q[0])
                    * link_transform(&j[1], q[1])
                    * link_transform(&j[2], q[2]);
                let w3 = frame3.rotation.inverse() * want_base;
                let theta5 = w3.y.clamp(-1.0, 1.0).acos();
                for t5 in [theta5, -theta5] {
                    let s5 = t5.sin();
                    if s5.abs() < 1e-9 {
                        continue;
                    }
                    q[3] = into_range(boom, 3, (w3.z / s5).atan2(w3.x / s5));
                    q[4] = into_range(boom, 4, t5);
                    if let Some(p) = landed(boom, &base_in_face, face, &want_face, &q) {
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

/// The angle `v` shifted by whole turns into joint `i`'s range, if any shift fits.
fn into_range(boom: &Boom, i: usize, v: f64) -> f64 {
    let j = &boom.joints[i];
    let tau = std::f64::consts::TAU;
    [v, v + tau, v - tau]
        .into_iter()
        .find(|x| *x >= j.min && *x <= j.max)
        .unwrap_or(v)
}

/// The face point the bit reaches at `q` (with the feed slid to the face), if the axis is
/// right and every joint, the slid feed included, is inside its range.
fn landed(
    boom: &Boom,
    base_in_face: &Pose,
    face: &Face,
    want: &Vector3<f64>,
    q: &JointVector,
) -> Option<Vector2<f64>> {
    if !boom.within_ranges(q, 0.0, 0.0) {
        return None;
    }
    let feed = base_in_face * boom.feed_in_base(q);
    let axis = feed.rotation * Vector3::z();
    if (axis - want).norm() > 1e-9 {
        return None;
    }
    let bit = feed * Point3::origin();
    let hit = face.intersect(bit.coords, axis)?;
    let d6 = q[JOINTS - 1] + (hit - bit.coords).dot(&axis);
    let feed_joint = &boom.joints[JOINTS - 1];
    (d6 >= feed_joint.min && d6 <= feed_joint.max).then(|| Vector2::new(hit.x, hit.y))
}
