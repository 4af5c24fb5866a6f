//! The carriage chain of eq. (4)-(6): a feed in the carriage frame, and the carriage in the
//! laser frame of its boom at θ = 0.

use nalgebra::{Translation3, Vector3};

use super::Pose;
use crate::rig::{Boom, JointVector};

impl Boom {
    /// T_{6}^{C}: the feed end (bit) in the carriage frame {C}, eq. (4). {0} is {C} shifted by
    /// the boom's base offset (±ε along Y_C on the paper's rig), with no rotation.
    pub fn feed_in_carriage(&self, q: &JointVector) -> Pose {
        Translation3::from(self.base_in_carriage) * self.feed_in_base(q)
    }

    /// The laser target (where the laser meets the feed) as a point of frame {6}.
    pub fn target_on_feed(&self) -> Vector3<f64> {
        Vector3::new(self.laser_target.x, self.laser_target.y, 0.0)
    }

    /// T_C^L at θ = 0, eq. (5)-(6): the carriage in the laser frame of this boom, whose origin
    /// is where the laser meets the target and whose axes are frame {6}'s.
    pub fn carriage_in_laser(&self, q: &JointVector) -> Pose {
        let carriage_in_feed = self.feed_in_carriage(q).inverse();
        Translation3::from(-self.target_on_feed()) * carriage_in_feed
    }
}
