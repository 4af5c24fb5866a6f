//! A boom's forward kinematics: `T_6^0 = A_1 · … · A_6` (eq. 2-3), every intermediate
//! frame, and the geometric Jacobian of any point fixed on the feed.

use nalgebra::{Matrix3x6, Vector3};

use super::Pose;
use super::dh::link_transform;
use crate::rig::{Boom, JOINTS, JointVector};

/// Frames {1}..{6} of a boom in its base frame {0}, for one joint vector.
#[derive(Debug, Clone)]
pub struct Chain {
    /// `frames[i]` is frame {i+1} in {0}.
    pub frames: [Pose; JOINTS],
    revolute: [bool; JOINTS],
}

impl Chain {
    /// The feed end {6} (the bit) in the base frame {0}: T_6^0.
    pub fn feed_in_base(&self) -> &Pose {
        &self.frames[JOINTS - 1]
    }

    /// Jacobian of a point fixed on the feed (given in {0} coordinates, `point_in_base`) with
    /// respect to the joints: column i is ∂p/∂q_i in {0}.
    pub fn point_jacobian(&self, point_in_base: &Vector3<f64>) -> Matrix3x6<f64> {
        let mut jac = Matrix3x6::zeros();
        for i in 0..JOINTS {
            let axis = self.frames[i].rotation.matrix().column(2).into_owned();
            let col = if self.revolute[i] {
                axis.cross(&(point_in_base - self.frames[i].translation.vector))
            } else {
                axis
            };
            jac.set_column(i, &col);
        }
        jac
    }

    /// Jacobian of a direction fixed on the feed (`dir_in_base`, in {0}): column i is
    /// ∂d/∂q_i (zero for prismatic joints).
    pub fn direction_jacobian(&self, dir_in_base: &Vector3<f64>) -> Matrix3x6<f64> {
        let mut jac = Matrix3x6::zeros();
        for i in 0..JOINTS {
            if self.revolute[i] {
                let axis = self.frames[i].rotation.matrix().column(2).into_owned();
                jac.set_column(i, &axis.cross(dir_in_base));
            }
        }
        jac
    }
}

impl Boom {
    /// All frames of the chain at `q` (eq. 1-2).
    pub fn chain(&self, q: &JointVector) -> Chain {
        let mut frames = [Pose::identity(); JOINTS];
        let mut acc = Pose::identity();
        for (i, joint) in self.joints.iter().enumerate() {
            acc *= link_transform(joint, q[i]);
            frames[i] = acc;
        }
        Chain {
            frames,
            revolute: std::array::from_fn(|i| self.joints[i].kind.is_revolute()),
        }
    }

    /// T_6^0: the feed end (bit) in the boom base frame.
    pub fn feed_in_base(&self, q: &JointVector) -> Pose {
        *self.chain(q).feed_in_base()
    }
}

#[cfg(test)]
mod tests {
    use crate::rig::paper_rig;
    use nalgebra::Vector3;

    #[test]
    fn reference_position_by_hand() {
        // Worked by hand from Table 1 at the reference position (0, 90, 180, 90, 90, 1739):
        //   {2}: X=(0,0,−1) Y=(−1,0,0) Z=(0,1,0), origin (180, 0, 0)
        //   {3}: X=(0,0,1)  Y=(0,−1,0) Z=(1,0,0), origin (180,0,0) + 53·X2 − 2598·Y2 = (2778, 0, −53)
        //   {4}: X=(1,0,0)  Y=(0,0,−1) Z=(0,1,0), origin (2778, 0, −53)
        //   {5}: X=(0,1,0)  Y=(−1,0,0) Z=(0,0,1), origin + 136·X4 − 529·Y4 = (2914, 0, 476)
        //   {6}: X=(0,1,0)  Y=(0,0,1)  Z=(1,0,0), origin − 1739·Y5 = (4653, 0, 476)
        // The boom and the feed point straight ahead along X_0.
        let rig = paper_rig();
        for boom in [&rig.left, &rig.right] {
            let t = boom.feed_in_base(&boom.reference());
            let r = t.rotation.matrix();
            assert!((r.column(0) - Vector3::y()).norm() < 1e-12);
            assert!((r.column(1) - Vector3::z()).norm() < 1e-12);
            assert!((r.column(2) - Vector3::x()).norm() < 1e-12);
            let p = t.translation.vector;
            assert!(
                (p - Vector3::new(4653.0, 0.0, 476.0)).norm() < 1e-9,
                "bit at reference: {p}"
            );
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let rig = paper_rig();
        let boom = &rig.left;
        let q = [0.3, 1.4, 3.3, 1.7, 1.2, 2100.0];
        let chain = boom.chain(&q);
        let p = chain.feed_in_base().translation.vector;
        let z = chain
            .feed_in_base()
            .rotation
            .matrix()
            .column(2)
            .into_owned();
        let jp = chain.point_jacobian(&p);
        let jz = chain.direction_jacobian(&z);
        for i in 0..6 {
            let h = if i == 5 { 1e-3 } else { 1e-7 };
            let mut qp = q;
            qp[i] += h;
            let mut qm = q;
            qm[i] -= h;
            let tp = boom.feed_in_base(&qp);
            let tm = boom.feed_in_base(&qm);
            let dp = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
            let dz = (tp.rotation.matrix().column(2) - tm.rotation.matrix().column(2)) / (2.0 * h);
            assert!(
                (dp - jp.column(i)).norm() < 1e-4 * (1.0 + dp.norm()),
                "joint {i}: {dp} vs {}",
                jp.column(i)
            );
            assert!((dz - jz.column(i)).norm() < 1e-6, "joint {i}");
        }
    }
}
