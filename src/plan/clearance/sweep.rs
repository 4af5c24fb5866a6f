//! Boxes around a boom's solids, at one configuration and swept along a move, for cheap
//! conservative answers to "can these two ever come within the margin?".
//!
//! A [`BoomBoxes`] holds one axis-aligned box (in {C}) per solid (arm, head, feed, drill),
//! from the solids' support functions, so it contains the solid exactly. A swept box set for
//! a straight joint-space move is the union of such boxes at configurations along the move,
//! grown by how far the solids can stray between them ([`super::SweptMove::fine`], whose
//! module gives the bounds).
//!
//! Two box sets are *apart* when every solid pair's boxes are at least that pair's margin
//! apart ([`ClearanceModel::boxes_apart`]); the gap between boxes is a lower bound on the
//! gap between what they hold, so apart boxes prove clearance, and boxes that are not apart
//! prove nothing (the caller then checks exactly, or treats the pair as a conflict).

use parry3d_f64::math::Vector;

use super::boom_solids::PosedBoom;
use super::model::ClearanceModel;
use crate::rig::Side;

/// Four times the deviation allowed for the swept boxes the timeline prunes and decides
/// move-against-move conflicts with ([`super::SweptMove::fine`]), mm (at least; the rig's
/// motion step if larger): the boxes are grown by at most a quarter of it, so they are cheap
/// and still sound.
pub const TIMELINE_BOXES_STEP_MM: f64 = 100.0;

/// An axis-aligned box in {C}, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Least x, y, z.
    pub min: [f64; 3],
    /// Greatest x, y, z.
    pub max: [f64; 3],
}

impl Aabb {
    /// The smallest box holding both.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: std::array::from_fn(|k| self.min[k].min(other.min[k])),
            max: std::array::from_fn(|k| self.max[k].max(other.max[k])),
        }
    }

    /// The box grown by `by_mm` on every side.
    pub fn inflated(&self, by_mm: f64) -> Aabb {
        Aabb {
            min: self.min.map(|v| v - by_mm),
            max: self.max.map(|v| v + by_mm),
        }
    }

    /// Euclidean gap between the boxes, mm (0 when they touch or overlap).
    pub fn gap_mm(&self, other: &Aabb) -> f64 {
        (0..3)
            .map(|k| {
                let g = (other.min[k] - self.max[k]).max(self.min[k] - other.max[k]);
                g.max(0.0).powi(2)
            })
            .sum::<f64>()
            .sqrt()
    }
}

/// One box per solid of a boom (arm, head, feed, drill), at a configuration or over a move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoomBoxes {
    /// Which boom.
    pub side: Side,
    /// Arm, head, feed, drill.
    pub boxes: [Aabb; 4],
}

impl BoomBoxes {
    /// The exact boxes of `posed`'s solids.
    pub fn of(posed: &PosedBoom) -> BoomBoxes {
        let axes = [Vector::X, Vector::Y, Vector::Z];
        let boxes = posed.solids().map(|s| Aabb {
            min: std::array::from_fn(|k| -s.support(-axes[k])),
            max: std::array::from_fn(|k| s.support(axes[k])),
        });
        BoomBoxes {
            side: posed.side(),
            boxes,
        }
    }

    /// Box by box, the smallest boxes holding both.
    pub fn union(&self, other: &BoomBoxes) -> BoomBoxes {
        BoomBoxes {
            side: self.side,
            boxes: std::array::from_fn(|i| self.boxes[i].union(&other.boxes[i])),
        }
    }
}

impl ClearanceModel {
    /// Whether every solid pair of `a` and `b` (boxes of the two booms) is at least its
    /// boom-to-boom margin apart, which proves that whatever the boxes hold keeps clear.
    pub fn boxes_apart(&self, a: &BoomBoxes, b: &BoomBoxes) -> bool {
        let m = &self.geometry.margins;
        (0..4).all(|i| {
            (0..4).all(|j| {
                let margin = if i == 0 && j == 0 {
                    m.arm_to_arm_mm
                } else {
                    m.boom_to_boom_mm
                };
                a.boxes[i].gap_mm(&b.boxes[j]) >= margin
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gap_between_boxes() {
        let a = Aabb {
            min: [0.0; 3],
            max: [1.0; 3],
        };
        let b = Aabb {
            min: [4.0, 5.0, 0.5],
            max: [6.0, 6.0, 2.0],
        };
        assert!((a.gap_mm(&b) - 5.0).abs() < 1e-12);
        assert_eq!(a.gap_mm(&a.inflated(1.0)), 0.0);
        assert_eq!(a.union(&b).max, [6.0, 6.0, 2.0]);
    }
}
