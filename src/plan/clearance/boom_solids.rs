//! One boom's solids at one joint vector, built once and queried many times.
//!
//! The solids follow the links of the D-H chain (`Boom::chain`), all placed in the carriage
//! frame {C} ({0} shifted by the boom's base offset):
//! - the boom arm, a capsule from the origin of {2} to that of {3};
//! - the boom head, a capsule from {4} to {5} with the same radius;
//! - the feed, a box along Z_6 from the bit (origin of {6}) back by the feed length;
//! - the rock drill, a box on the feed at its collaring position.
//!
//! For rock checks the feed is cut short by its standoff: its front touches the face by
//! design, so only the part further than `rock_standoff_mm` behind the bit is checked.

use nalgebra::{Translation3, Vector3};

use super::ClearanceError;
use super::geometry::BoomSolidsGeometry;
use super::name::{BoomPart, SolidName};
use super::solid::{Solid, parry_rotation};
use crate::kinematics::Pose;
use crate::rig::{Boom, JointVector, Side};

/// A boom's solids at one configuration, in {C}.
#[derive(Debug, Clone)]
pub struct PosedBoom {
    side: Side,
    joints: JointVector,
    /// Arm, head, feed, drill.
    solids: [Solid; 4],
    /// The feed without its front standoff, for rock checks.
    feed_for_rock: Solid,
}

impl PosedBoom {
    /// Builds the solids of `boom` at `joints`.
    pub(crate) fn new(
        boom: &Boom,
        geometry: &BoomSolidsGeometry,
        joints: &JointVector,
    ) -> Result<PosedBoom, ClearanceError> {
        if let Some(i) = joints.iter().position(|v| !v.is_finite()) {
            return Err(ClearanceError::NotFinite {
                what: format!("{} boom joint {}", boom.side, boom.joints[i].name),
                value: joints[i],
            });
        }
        let side = boom.side;
        let name = |part| SolidName::Boom { side, part };
        let chain = boom.chain(joints);
        let base = boom.base_in_carriage;
        let origin = |i: usize| base + chain.frames[i].translation.vector;
        let feed_in_carriage = Translation3::from(base) * chain.frames[5];
        let r = geometry.arm_radius_mm;
        let f = &geometry.feed;
        let d = &geometry.drill;
        // The feed's and the drill's boxes share the feed's rotation: convert it once.
        let turn = parry_rotation(&feed_in_carriage);
        let feed_box = |name, front_behind_bit: f64| {
            let len = f.length_mm - front_behind_bit;
            let centre = Vector3::new(0.0, f.centre_y_mm, -(front_behind_bit + len / 2.0));
            let half = Vector3::new(f.width_mm / 2.0, f.height_mm / 2.0, len / 2.0);
            Solid::cuboid_turned(name, &placed(&feed_in_carriage, centre), turn, half)
        };
        let drill_centre = Vector3::new(
            0.0,
            d.centre_y_mm,
            -(d.front_behind_bit_mm + d.length_mm / 2.0),
        );
        let drill_half = Vector3::new(d.width_mm / 2.0, d.height_mm / 2.0, d.length_mm / 2.0);
        Ok(PosedBoom {
            side,
            joints: *joints,
            solids: [
                // frames[i] is frame {i+1}.
                Solid::capsule(name(BoomPart::Arm), origin(1), origin(2), r),
                Solid::capsule(name(BoomPart::Head), origin(3), origin(4), r),
                feed_box(name(BoomPart::Feed), 0.0),
                Solid::cuboid_turned(
                    name(BoomPart::Drill),
                    &placed(&feed_in_carriage, drill_centre),
                    turn,
                    drill_half,
                ),
            ],
            feed_for_rock: feed_box(name(BoomPart::Feed), f.rock_standoff_mm),
        })
    }

    /// Which boom.
    pub fn side(&self) -> Side {
        self.side
    }

    /// The joint vector the solids were built at.
    pub fn joints(&self) -> &JointVector {
        &self.joints
    }

    /// All solids, for boom-to-boom and boom-to-carriage checks.
    pub(crate) fn solids(&self) -> &[Solid; 4] {
        &self.solids
    }

    /// The solids checked against rock: the feed without its front standoff.
    pub(crate) fn rock_solids(&self) -> [&Solid; 4] {
        [
            &self.solids[0],
            &self.solids[1],
            &self.feed_for_rock,
            &self.solids[3],
        ]
    }
}

/// `frame` shifted by `offset` given in its own axes.
fn placed(frame: &Pose, offset: Vector3<f64>) -> Pose {
    frame * Translation3::from(offset)
}
