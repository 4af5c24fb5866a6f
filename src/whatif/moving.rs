//! A transit as [`super::transits`] tests it: the straight joint-space move of one boom, its
//! travel bound M and acceleration bound A, and the boxes and solids computed for it so far
//! (each once, shared by every stay and move it is tested against). The bounds and why they
//! hold are in [`super::transits`]'s module docs.

use std::collections::HashMap;
use std::collections::hash_map::Entry;

use super::transits::TransitCounts;
use crate::plan::clearance::{BoomBoxes, ClearanceError, ClearanceModel, MotionBound, PosedBoom};
use crate::rig::{JointVector, Side};

/// Deviation of the two grids' pieces from their ends' boxes at most, mm.
pub(super) const GRID_MM: [f64; 2] = [50.0, 5.0];

/// Grid levels at most (2^GRID_LEVELS pieces).
pub(super) const GRID_LEVELS: u32 = 7;

/// Deepest bisection level (pieces of 1/2^MAX_LEVEL of the move).
pub(super) const MAX_LEVEL: u32 = 12;

pub(super) fn t_of(k: u64) -> f64 {
    k as f64 / (1u64 << MAX_LEVEL) as f64
}

/// A transit: its ends, travel bound and the boxes computed so far.
pub(super) struct Move<'a> {
    pub(super) side: Side,
    pub(super) from: JointVector,
    pub(super) to: JointVector,
    /// Hole index and solids of each end (`None`: park).
    pub(super) ends: [(Option<usize>, &'a PosedBoom); 2],
    /// The ends' exact boxes.
    pub(super) end_boxes: [BoomBoxes; 2],
    /// M, mm.
    pub(super) travel_mm: f64,
    /// A, the bound on any point's acceleration |d²p/dt²|, mm.
    pub(super) accel_mm: f64,
    grids: [Option<Grid>; 2],
    fine: Option<BoomBoxes>,
    /// Solids and exact boxes at dyadic t = k / 2^MAX_LEVEL, by k.
    dyadic: HashMap<u64, (PosedBoom, BoomBoxes)>,
}

/// A move's grid of 2^g pieces, whose configurations are posed (the bisection starts there).
pub(super) struct Grid {
    /// Its level g (2^g pieces).
    pub(super) level: u32,
}

impl<'a> Move<'a> {
    /// The `side` boom's move from `from` (hole or park, with its solids) to `to`.
    pub(super) fn new(
        model: &ClearanceModel,
        side: Side,
        from: (Option<usize>, &JointVector, &'a PosedBoom),
        to: (Option<usize>, &JointVector, &'a PosedBoom),
    ) -> Move<'a> {
        let travel_mm = bound_of(model, side).travel_mm(from.1, to.1);
        let accel_mm = accel_mm(model, side, from.1, to.1);
        let end_boxes = [BoomBoxes::of(from.2), BoomBoxes::of(to.2)];
        Move {
            side,
            from: *from.1,
            to: *to.1,
            ends: [(from.0, from.2), (to.0, to.2)],
            end_boxes,
            travel_mm,
            accel_mm,
            grids: [None, None],
            fine: None,
            dyadic: HashMap::new(),
        }
    }

    /// The solids and exact boxes at t = k / 2^MAX_LEVEL, if computed (the ends always are).
    pub(super) fn posed(&self, k: u64) -> Option<(&PosedBoom, &BoomBoxes)> {
        if k == 0 {
            Some((self.ends[0].1, &self.end_boxes[0]))
        } else if k == 1 << MAX_LEVEL {
            Some((self.ends[1].1, &self.end_boxes[1]))
        } else {
            self.dyadic.get(&k).map(|(p, b)| (p, b))
        }
    }

    /// The solids and exact boxes at t = k / 2^MAX_LEVEL (computed once).
    pub(super) fn at_key(
        &mut self,
        model: &ClearanceModel,
        k: u64,
    ) -> Result<&(PosedBoom, BoomBoxes), ClearanceError> {
        if let Entry::Vacant(e) = self.dyadic.entry(k) {
            let t = t_of(k);
            let q: JointVector =
                std::array::from_fn(|j| self.from[j] + t * (self.to[j] - self.from[j]));
            let posed = model.pose(self.side, &q)?;
            let boxes = BoomBoxes::of(&posed);
            e.insert((posed, boxes));
        }
        self.dyadic.get(&k).ok_or(ClearanceError::Step(t_of(k)))
    }

    /// Grid `level` (0 or 1, computed once): 2^g pieces, g the least whose pieces deviate at
    /// most [`GRID_MM`]`[level]` from their ends' boxes (at most [`GRID_LEVELS`]).
    pub(super) fn grid(
        &mut self,
        model: &ClearanceModel,
        step_mm: f64,
        level: usize,
    ) -> Result<&Grid, ClearanceError> {
        let level = level.min(1);
        if self.grids[level].is_none() {
            let mut g = 0;
            while g < GRID_LEVELS
                && deviation_mm(self.travel_mm, self.accel_mm, t_piece(g)) > GRID_MM[level]
            {
                g += 1;
            }
            let n = 1u64 << g;
            for i in 1..n {
                self.at_key(model, i << (MAX_LEVEL - g))?;
            }
            self.grids[level] = Some(Grid { level: g });
        }
        self.grids[level]
            .as_ref()
            .ok_or(ClearanceError::Step(step_mm))
    }

    /// The definition's boxes, `ClearanceModel::swept_boxes` (computed once).
    pub(super) fn fine(
        &mut self,
        model: &ClearanceModel,
        step_mm: f64,
        counts: &mut TransitCounts,
    ) -> Result<&BoomBoxes, ClearanceError> {
        if self.fine.is_none() {
            counts.fine_boxes += 1;
            let step = step_mm.max(crate::plan::clearance::sweep::TIMELINE_BOXES_STEP_MM);
            self.fine = Some(model.swept_boxes(self.side, &self.from, &self.to, step)?);
        }
        self.fine.as_ref().ok_or(ClearanceError::Step(step_mm))
    }
}

/// 1/2^g.
pub(super) fn t_piece(g: u32) -> f64 {
    1.0 / (1u64 << g) as f64
}

/// How far a point of the solids can be, over a piece of `dt` of the move, from the boxes
/// of the piece's ends: min(M·dt/2, A·dt²/8), mm (module docs).
pub(super) fn deviation_mm(travel_mm: f64, accel_mm: f64, dt: f64) -> f64 {
    (travel_mm * dt / 2.0).min(accel_mm * dt * dt / 8.0)
}

/// A: a bound on |d²p/dt²| for every point p of the `side` boom's solids along the straight
/// move `from` → `to`, t ∈ [0, 1], mm: Σ_ij C_ij |Δq_i| |Δq_j| with C_ij = R_max(i,j) for
/// two revolute joints, 1 for a revolute joint before a prismatic one, 0 otherwise (module
/// docs).
fn accel_mm(model: &ClearanceModel, side: Side, from: &JointVector, to: &JointVector) -> f64 {
    let (boom, bound) = match side {
        Side::Left => (&model.left, &model.bound_left),
        Side::Right => (&model.right, &model.bound_right),
    };
    let revolute = |k: usize| boom.joints[k].kind.is_revolute();
    let d: JointVector = std::array::from_fn(|k| (to[k] - from[k]).abs());
    let mut a = 0.0;
    for i in 0..d.len() {
        for j in 0..d.len() {
            let (early, late) = (i.min(j), i.max(j));
            let c = match (revolute(early), revolute(late)) {
                (true, true) => bound.reach_mm[late],
                (true, false) => 1.0,
                _ => 0.0,
            };
            a += c * d[i] * d[j];
        }
    }
    a
}

/// The motion bound of the `side` boom.
fn bound_of(model: &ClearanceModel, side: Side) -> &MotionBound {
    match side {
        Side::Left => &model.bound_left,
        Side::Right => &model.bound_right,
    }
}
