//! A jumbo boom rebuilt as a k crate chain, so that k's `JacobianIkSolver` can be run on the
//! same kinematics and targets as jumbo's IK.
//!
//! **The chain.** Modified D-H, A_i = RotX(α_{i−1})·TransX(a_{i−1})·RotZ(θ_i)·TransZ(d_i).
//! TransZ commutes with RotZ, so a revolute joint is a k node with the fixed origin
//! RotX(α_{i−1})·TransX(a_{i−1})·TransZ(d_i) turning about its Z; the prismatic joint has the
//! origin RotX(α_{i−1})·TransX(a_{i−1})·RotZ(θ_i) and slides along its Z. k's limits are the
//! joint ranges. A fixed root node, the *task frame* {W}, sits above joint 1.
//!
//! **The 5-DOF target.** A hole fixes the bit and the drill axis and leaves the roll about
//! that axis free. k's `Constraints` switch off coordinates of the *world* frame, not of the
//! tool, so for each hole the task frame is turned to put Z_W on the drill direction and the
//! target pose in {W} is (collar, identity). Two ways then leave the roll free
//! ([`FreeRoll`]): switch `rotation_z` off, or add a seventh, unlimited revolute joint about
//! Z_6 and ask for the full pose (the virtual joint absorbs the roll). Either is the exact
//! 5-DOF problem, given to k with no more information than jumbo gets (the hole and a seed).
//! X_W is taken from the seed's X_6, so k starts with no roll error: k measures rotation
//! error as the axis-angle of the whole rotation, and with `rotation_z` off a large roll
//! error, though free, still bends the tilt part of that vector.
//!
//! k uses nalgebra 0.30 and jumbo 0.35, so poses cross between them as plain arrays.

use jumbo::ik::task::orthonormal_pair;
use jumbo::kinematics::Pose;
use jumbo::rig::{Boom, JointKind, JointVector};
use k::InverseKinematicsSolver;
use k::nalgebra as kna;

/// How a k chain leaves the roll about the drill axis free (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FreeRoll {
    /// k's `Constraints` with `rotation_z` off in a task frame whose Z is the drill axis.
    Constraint,
    /// A seventh, unlimited revolute joint about Z_6, and a full 6-DOF pose.
    VirtualJoint,
}

/// A boom as a k serial chain: the fixed task-frame node, then the six joints (and the
/// virtual roll joint, if asked for).
pub struct KBoom {
    arm: k::SerialChain<f64>,
    roll: FreeRoll,
}

impl KBoom {
    /// Builds the chain for `boom` (module docs).
    pub fn new(boom: &Boom, roll: FreeRoll) -> KBoom {
        let root: k::Node<f64> = k::NodeBuilder::new()
            .name("task_frame")
            .joint_type(k::JointType::Fixed)
            .into_node();
        // k holds parents weakly: `root` keeps every node alive until the chain holds them.
        let mut parent = root.clone();
        for joint in &boom.joints {
            let link = kna::Isometry3::rotation(kna::Vector3::x() * joint.alpha_prev())
                * kna::Isometry3::translation(joint.a_prev, 0.0, 0.0);
            let (origin, joint_type) = match joint.kind {
                JointKind::Revolute { d } => (
                    link * kna::Isometry3::translation(0.0, 0.0, d),
                    k::JointType::Rotational {
                        axis: kna::Vector3::z_axis(),
                    },
                ),
                JointKind::Prismatic { theta } => (
                    link * kna::Isometry3::rotation(kna::Vector3::z() * theta),
                    k::JointType::Linear {
                        axis: kna::Vector3::z_axis(),
                    },
                ),
            };
            let node = k::NodeBuilder::new()
                .name(&joint.name)
                .joint_type(joint_type)
                .origin(origin)
                .limits(Some(k::joint::Range::new(joint.min, joint.max)))
                .into_node();
            node.set_parent(&parent);
            parent = node;
        }
        if roll == FreeRoll::VirtualJoint {
            let node = k::NodeBuilder::new()
                .name("free_roll")
                .joint_type(k::JointType::Rotational {
                    axis: kna::Vector3::z_axis(),
                })
                .into_node();
            node.set_parent(&parent);
            parent = node;
        }
        KBoom {
            arm: k::SerialChain::from_end(&parent),
            roll,
        }
    }

    /// k's FK of frame {6} in the task frame {W} (the boom base {0} unless a solve turned it),
    /// with the virtual roll joint, if any, at zero.
    pub fn feed_in_task(&self, q: &JointVector) -> Pose {
        self.set_joints(q);
        from_k(&self.arm.end_transform())
    }

    /// Places the boom base in the task frame: {0} in {W}.
    pub fn set_base_in_task(&self, base_in_task: &Pose) {
        self.arm.set_origin(to_k(base_in_task));
    }

    /// Solves a hole from `seed`, leaving the roll free as chosen at construction (module
    /// docs). `Err` is k's own failure report; an `Ok` answer is still to be judged by the
    /// benchmark's check.
    pub fn solve_hole(
        &self,
        solver: &k::JacobianIkSolver<f64>,
        collar: &nalgebra::Vector3<f64>,
        axis: &nalgebra::Vector3<f64>,
        seed: &JointVector,
    ) -> Result<JointVector, k::Error> {
        let u = axis.normalize();
        // Start with no roll error: X_W is the seed's X_6 made ⟂ u (module docs).
        self.set_base_in_task(&Pose::identity());
        let seed_x6 = self
            .feed_in_task(seed)
            .rotation
            .matrix()
            .column(0)
            .into_owned();
        let e1 = (seed_x6 - u * u.dot(&seed_x6))
            .try_normalize(1e-9)
            .unwrap_or_else(|| orthonormal_pair(&u).0);
        let e2 = u.cross(&e1);
        // Columns e1, e2, u: the task frame's axes in {0}; its transpose places {0} in {W}.
        let task_in_base =
            nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[
                e1, e2, u,
            ]));
        let base_in_task =
            Pose::from_parts(nalgebra::Translation3::identity(), task_in_base.inverse());
        self.set_base_in_task(&base_in_task);
        let collar_in_task = base_in_task * nalgebra::Point3::from(*collar);
        let target = to_k(&Pose::from_parts(
            nalgebra::Translation3::from(collar_in_task.coords),
            nalgebra::Rotation3::identity(),
        ));
        let constraints = k::Constraints {
            rotation_z: self.roll == FreeRoll::VirtualJoint,
            ..Default::default()
        };
        solver.solve_with_constraints(&self.arm, &target, &constraints)?;
        Ok(self.joints())
    }

    /// Solves a full 6-DOF pose `feed_in_base` (roll fixed too) from `seed`.
    pub fn solve_pose(
        &self,
        solver: &k::JacobianIkSolver<f64>,
        feed_in_base: &Pose,
        seed: &JointVector,
    ) -> Result<JointVector, k::Error> {
        self.set_base_in_task(&Pose::identity());
        self.set_joints(seed);
        solver.solve(&self.arm, &to_k(feed_in_base))?;
        Ok(self.joints())
    }

    /// Sets the six boom joints to `q` (clamped into k's limits) and any roll joint to zero.
    fn set_joints(&self, q: &JointVector) {
        let mut all = q.to_vec();
        all.resize(self.arm.dof(), 0.0);
        self.arm.set_joint_positions_clamped(&all);
    }

    /// The six boom joints (a virtual roll joint is not part of the answer).
    fn joints(&self) -> JointVector {
        let q = self.arm.joint_positions();
        std::array::from_fn(|i| q[i])
    }
}

/// The solver with k's defaults, except an angle tolerance no looser than the benchmark's
/// check and an iteration budget of `max_iterations`.
pub fn k_solver(max_iterations: usize) -> k::JacobianIkSolver<f64> {
    let default = k::JacobianIkSolver::<f64>::default();
    k::JacobianIkSolver::new(
        default
            .allowable_target_distance
            .min(super::targets::TOL_POSITION_MM),
        default
            .allowable_target_angle
            .min(super::targets::TOL_ANGLE_RAD),
        default.jacobian_multiplier,
        max_iterations,
    )
}

/// k's default iteration budget (`num_max_try`).
pub fn k_default_iterations() -> usize {
    k::JacobianIkSolver::<f64>::default().num_max_try
}

/// jumbo pose → k pose, through arrays.
pub fn to_k(pose: &Pose) -> kna::Isometry3<f64> {
    let r = pose.rotation.matrix();
    let rows: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)]));
    let t = pose.translation.vector;
    let rot = kna::Rotation3::from_matrix_unchecked(kna::Matrix3::new(
        rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0],
        rows[2][1], rows[2][2],
    ));
    kna::Isometry3::from_parts(
        kna::Translation3::new(t.x, t.y, t.z),
        kna::UnitQuaternion::from_rotation_matrix(&rot),
    )
}

/// k pose → jumbo pose, through arrays.
pub fn from_k(pose: &kna::Isometry3<f64>) -> Pose {
    let r = pose.rotation.to_rotation_matrix();
    let m = r.matrix();
    let rows: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let t = pose.translation.vector;
    Pose::from_parts(
        nalgebra::Translation3::new(t.x, t.y, t.z),
        nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
            rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0],
            rows[2][1], rows[2][2],
        )),
    )
}
