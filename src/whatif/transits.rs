//! Transit conflicts of a scenario plan: which moves of one boom may not overlap in time a
//! stay or a move of the other, with the same semantics as the full plan's timeline
//! (`plan::timeline`), and most pairs decided by certificates far cheaper than its tests.
//!
//! **What a conflict is** (as the timeline decides it, for the chains of
//! `plan::sequence::events`). A transit is the straight joint-space move q(t) = q_a +
//! t (q_b − q_a) between two configurations (park or hole); its *fine boxes* are
//! `ClearanceModel::swept_boxes` at the rig's `motion_step_mm` (`step`). A transit and a stay
//! of the other boom conflict when the fine boxes are not apart from the stay's exact boxes
//! (`BoomBoxes::of`, `ClearanceModel::boxes_apart`) and `ClearanceModel::motion_vs_boom`
//! does not certify the move clear of the stay; two transits conflict when their fine boxes
//! are not apart. A park (the first and the last activity of a chain) is not enforced, as in
//! the timeline: pairs with a park are not examined. Stay against stay is
//! [`super::conflicts`].
//!
//! **Certificates** ([`Pruning::Coarse`]; [`Pruning::None`] applies the definition to every
//! pair, the brute force the tests compare with). M is the move's
//! [`MotionBound::travel_mm`]: no point of the solids moves more than M·|t − t'| between
//! q(t) and q(t'). The *grid* of a move is its configurations at t_i = i/n, n = ⌈M / 100 mm⌉.
//!
//! 1. *Sweep boxes.* On [t_i, t_{i+1}] every point is within M/(2n) of where it is at a grid
//!    configuration, so the union of the grid's exact boxes grown by M/(2n) holds the sweep,
//!    solid by solid. The fine boxes are unions of exact boxes of configurations on the move
//!    (each inside the sweep's box) grown by step/2, so they lie inside the grid union grown
//!    by M/(2n) + step/2 (+ 1e-6 mm against rounding), the *coarse boxes*; n = 1 (the two ends) gives the *one-piece*
//!    boxes, free since the ends' solids are known. A box inside another is no nearer to
//!    anything, so coarse boxes apart imply fine boxes apart: **no conflict**.
//! 2. *Fine boxes touch.* The fine boxes hold the whole sweep (`plan::clearance::sweep`), so
//!    they contain every grid configuration's exact boxes and their union U. If U of one
//!    transit comes within a solid pair's margin (less 1e-6 mm) of U of the other, their
//!    fine boxes are not apart: a transit-transit **conflict**.
//! 3. *An end breaks the margin.* `motion_vs_boom` measures both ends of the move, and a
//!    measured slack below 0 makes it report the move unclear; the fine boxes hold the ends'
//!    solids, so they are not apart either. An end whose slack against the stay is below
//!    −1e-6 mm (measured already by [`super::conflicts`] for a hole, or here for the park)
//!    is a transit-stay **conflict**.
//! 4. *Far all along.* If the slack is at least step + 1e-6 mm everywhere on the move,
//!    `motion_vs_boom` reports it clear: each of its samples then has slack s ≥ step, so its
//!    next sample is max(step, s)/M ≤ s/M further, and its bound between them,
//!    (s + s' − M Δt)/2, is at least s'/2 ≥ 0. The gap between two boxes is a lower bound on
//!    the distance of what they hold, so with g_i the least over solid pairs of (gap − margin)
//!    between grid configuration i's exact boxes and the stay's, the slack on [t_i, t_{i+1}]
//!    is at least (g_i + g_{i+1} − M/n)/2; when that and every g_i clear step + 1e-6 mm:
//!    **no conflict**.
//!
//! Only what none of these decides goes to the definition (fine boxes, then the motion
//! check). `tests/whatif_plan.rs` compares with the brute force.

use std::cell::RefCell;

use super::conflicts::HoleConflicts;
use crate::plan::clearance::{BoomBoxes, ClearanceError, ClearanceModel, MotionBound, PosedBoom};
use crate::plan::sequence::events::{Activity, ActivityConflict, BoomChain};
use crate::rig::{JointVector, Side};

/// Boom travel between grid configurations, mm.
const GRID_MM: f64 = 100.0;

/// Deepest bisection level (pieces of 1/2^MAX_LEVEL of the move).
const MAX_LEVEL: u32 = 12;

fn t_of(k: u64) -> f64 {
    k as f64 / (1u64 << MAX_LEVEL) as f64
}

/// Slack or gap tolerance of the certificates, mm.
const TOL_MM: f64 = 1e-6;

/// Whether to decide pairs with the certificates before the definition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pruning {
    /// Certificates first (see the module docs): what the what-if runs.
    Coarse,
    /// Fine boxes and the motion check for every pair: the brute force.
    None,
}

/// How many transit conflicts of each kind, and what deciding them cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TransitCounts {
    /// A transit against a stay.
    pub transit_stay: usize,
    /// A transit against a transit.
    pub transit_transit: usize,
    /// Transits whose fine boxes were computed.
    pub fine_boxes: usize,
    /// `motion_vs_boom` checks run.
    pub motion_checks: usize,
}

/// What [`transit_conflicts`] needs of one boom.
pub struct BoomRound<'a> {
    /// The boom.
    pub side: Side,
    /// Its chain for the scenario's order.
    pub chain: &'a BoomChain,
    /// Each hole (index, joints, solids), in drilling order.
    pub stops: Vec<(usize, &'a JointVector, &'a PosedBoom)>,
    /// Its park joints and solids there.
    pub park: (&'a JointVector, &'a PosedBoom),
}

/// One activity of a chain, as the tests see it.
enum Place<'a> {
    Park,
    Stay(Option<usize>, &'a PosedBoom, BoomBoxes),
    Transit(Box<Move<'a>>),
}

/// A transit: its ends, travel bound and the boxes computed so far.
struct Move<'a> {
    side: Side,
    from: JointVector,
    to: JointVector,
    /// Hole index and solids of each end (`None`: park).
    ends: [(Option<usize>, &'a PosedBoom); 2],
    travel_mm: f64,
    one_piece: BoomBoxes,
    grid: Option<Grid>,
    fine: Option<BoomBoxes>,
    /// Solids at dyadic t = k / 2^MAX_LEVEL, by k.
    dyadic: std::collections::HashMap<u64, PosedBoom>,
}

/// A move's grid: exact boxes per configuration, their union, and the coarse boxes.
struct Grid {
    exact: Vec<BoomBoxes>,
    union: BoomBoxes,
    coarse: BoomBoxes,
    /// M/n, mm.
    piece_mm: f64,
}

/// Every transit conflict of the two rounds, in (left activity, right activity) order.
/// `holes` are the stay-against-stay results, whose slacks serve as the moves' ends.
pub fn transit_conflicts(
    model: &ClearanceModel,
    rounds: [BoomRound; 2],
    holes: &HoleConflicts,
    step_mm: f64,
    pruning: Pruning,
) -> Result<(Vec<ActivityConflict>, TransitCounts), ClearanceError> {
    let mut places = [
        places(model, &rounds[0], step_mm)?,
        places(model, &rounds[1], step_mm)?,
    ];
    let ctx = Ctx {
        model,
        step_mm,
        pruning,
        hole_slack_mm: RefCell::new(holes.slack_mm.clone()),
        measured: RefCell::new(holes.measured.clone()),
    };
    let mut counts = TransitCounts::default();
    let mut out = Vec::new();
    let [left, right] = &mut places;
    for (a, pa) in left.iter_mut().enumerate() {
        for (b, pb) in right.iter_mut().enumerate() {
            let clash = match (&mut *pa, &mut *pb) {
                (Place::Park, _) | (_, Place::Park) | (Place::Stay(..), Place::Stay(..)) => {
                    continue;
                }
                (Place::Transit(t), Place::Stay(h, p, bx))
                | (Place::Stay(h, p, bx), Place::Transit(t)) => {
                    let c = ctx.transit_vs_stay(t, *h, p, bx, &mut counts)?;
                    counts.transit_stay += usize::from(c);
                    c
                }
                (Place::Transit(t), Place::Transit(u)) => {
                    let c = ctx.transit_vs_transit(t, u, &mut counts)?;
                    counts.transit_transit += usize::from(c);
                    c
                }
            };
            if clash {
                out.push(ActivityConflict { left: a, right: b });
            }
        }
    }
    Ok((out, counts))
}

/// The places of one round, by activity index.
fn places<'a>(
    model: &ClearanceModel,
    round: &BoomRound<'a>,
    step_mm: f64,
) -> Result<Vec<Place<'a>>, ClearanceError> {
    let bound = bound_of(model, round.side);
    let m = round.stops.len();
    let park = (None, round.park.0, round.park.1);
    let at = |i: usize| {
        let (h, q, p) = round.stops[i];
        (Some(h), q, p)
    };
    let mut row = Vec::with_capacity(round.chain.activities());
    for j in 0..round.chain.activities() {
        row.push(match round.chain.activity(j) {
            Activity::Park => Place::Park,
            Activity::Stay(i) => {
                let (h, _, p) = at(i);
                Place::Stay(h, p, BoomBoxes::of(p))
            }
            Activity::Transit(i) => {
                let (hf, from, pf) = if i == 0 { park } else { at(i - 1) };
                let (ht, to, pt) = if i == m { park } else { at(i) };
                let travel_mm = bound.travel_mm(from, to);
                let ends = union(&BoomBoxes::of(pf), &BoomBoxes::of(pt));
                let by = travel_mm / 2.0 + fine_growth(travel_mm, step_mm) + TOL_MM;
                Place::Transit(Box::new(Move {
                    side: round.side,
                    from: *from,
                    to: *to,
                    ends: [(hf, pf), (ht, pt)],
                    travel_mm,
                    one_piece: grown(&ends, by),
                    grid: None,
                    fine: None,
                    dyadic: std::collections::HashMap::new(),
                }))
            }
        });
    }
    Ok(row)
}

/// What every pair test needs.
struct Ctx<'a> {
    model: &'a ClearanceModel,
    step_mm: f64,
    pruning: Pruning,
    /// Hole slacks: measured, or (where `measured` is false) a lower bound, until an end
    /// needs it and it is measured.
    hole_slack_mm: RefCell<Vec<Vec<f64>>>,
    measured: RefCell<Vec<Vec<bool>>>,
}

impl Ctx<'_> {
    /// Whether transit `t` of one boom conflicts with the other boom standing at `p` (hole
    /// `hole`, with exact boxes `boxes`).
    fn transit_vs_stay(
        &self,
        t: &mut Move,
        hole: Option<usize>,
        p: &PosedBoom,
        boxes: &BoomBoxes,
        counts: &mut TransitCounts,
    ) -> Result<bool, ClearanceError> {
        let model = self.model;
        if self.pruning == Pruning::Coarse {
            if model.boxes_apart(&t.one_piece, boxes) {
                return Ok(false);
            }
            let [s0, s1] = t
                .ends
                .map(|(end, posed)| self.end_slack_mm(t.side, end, posed, hole, p));
            if s0 < -TOL_MM || s1 < -TOL_MM {
                return Ok(true);
            }
            let g = t.grid(model, self.step_mm)?;
            if model.boxes_apart(&g.coarse, boxes) || self.far_all_along(g, boxes) {
                return Ok(false);
            }
            if let Some(c) = self.bisect(t, p, s0, s1)? {
                return Ok(c);
            }
        }
        if model.boxes_apart(t.fine(model, self.step_mm, counts)?, boxes) {
            return Ok(false);
        }
        counts.motion_checks += 1;
        let m = model.motion_vs_boom(t.side, &t.from, &t.to, p, self.step_mm)?;
        Ok(!m.is_clear())
    }

    /// Whether two transits (left `t`, right `u`) conflict.
    fn transit_vs_transit(
        &self,
        t: &mut Move,
        u: &mut Move,
        counts: &mut TransitCounts,
    ) -> Result<bool, ClearanceError> {
        let (model, step) = (self.model, self.step_mm);
        if self.pruning == Pruning::Coarse {
            if model.boxes_apart(&t.one_piece, &u.one_piece) {
                return Ok(false);
            }
            let (gt, gu) = (t.grid(model, step)?, u.grid(model, step)?);
            if model.boxes_apart(&gt.coarse, &gu.coarse) {
                return Ok(false);
            }
            if self.touching(&gt.union, &gu.union) {
                return Ok(true);
            }
        }
        let tf = *t.fine(model, step, counts)?;
        Ok(!model.boxes_apart(&tf, u.fine(model, step, counts)?))
    }

    /// The slack of a move's end (`end`: hole, or park with solids `posed`) on the `side`
    /// boom against the other boom at hole `hole` (solids `other`), mm.
    fn end_slack_mm(
        &self,
        side: Side,
        end: Option<usize>,
        posed: &PosedBoom,
        hole: Option<usize>,
        other: &PosedBoom,
    ) -> f64 {
        let measure = || {
            if side == Side::Left {
                self.model.boom_to_boom(posed, other).slack_mm()
            } else {
                self.model.boom_to_boom(other, posed).slack_mm()
            }
        };
        let (Some(e), Some(h)) = (end, hole) else {
            return measure();
        };
        let (a, b) = if side == Side::Left { (e, h) } else { (h, e) };
        let mut slack = self.hole_slack_mm.borrow_mut();
        let mut measured = self.measured.borrow_mut();
        match (
            slack.get_mut(a).and_then(|r| r.get_mut(b)),
            measured.get_mut(a).and_then(|r| r.get_mut(b)),
        ) {
            (Some(s), Some(m)) => {
                if !*m {
                    *s = measure();
                    *m = true;
                }
                *s
            }
            _ => measure(),
        }
    }

    /// Certificates 3 and 4 inside the move: bisects [0, 1] at dyadic t, measuring the exact
    /// slack against the stay there (solids cached per move), until a slack below −1e-6 mm
    /// (`Some(true)`), every piece's bound at least step + 1e-6 mm (`Some(false)`), or a
    /// piece too short to split (`None`: undecided).
    fn bisect(
        &self,
        t: &mut Move,
        other: &PosedBoom,
        s0: f64,
        s1: f64,
    ) -> Result<Option<bool>, ClearanceError> {
        let need = self.step_mm + TOL_MM;
        let least_mm = self.step_mm / 2.0;
        // (level, index, slack at start, slack at end): the piece [i, i+1] / 2^level.
        let mut stack = vec![(0u32, 0u64, s0, s1)];
        while let Some((level, i, sa, sb)) = stack.pop() {
            let len = t.travel_mm / (1u64 << level) as f64;
            if 0.5 * (sa + sb - len) >= need {
                continue;
            }
            if len <= least_mm || level >= MAX_LEVEL {
                return Ok(None);
            }
            let (l2, mid) = (level + 1, 2 * i + 1);
            let left = t.side == Side::Left;
            let posed = t.at(self.model, l2, mid)?;
            let sm = if left {
                self.model.boom_to_boom(posed, other).slack_mm()
            } else {
                self.model.boom_to_boom(other, posed).slack_mm()
            };
            if sm < -TOL_MM {
                return Ok(Some(true));
            }
            stack.push((l2, mid, sm, sb));
            stack.push((l2, 2 * i, sa, sm));
        }
        Ok(Some(false))
    }

    /// Certificate 4 of the module docs.
    fn far_all_along(&self, g: &Grid, stay: &BoomBoxes) -> bool {
        let need = self.step_mm + TOL_MM;
        let slack: Vec<f64> = g.exact.iter().map(|b| self.box_slack_mm(b, stay)).collect();
        slack.iter().all(|&s| s >= need)
            && slack
                .windows(2)
                .all(|w| 0.5 * (w[0] + w[1] - g.piece_mm) >= need)
    }

    /// min over solid pairs of (box gap − that pair's margin), mm.
    fn box_slack_mm(&self, a: &BoomBoxes, b: &BoomBoxes) -> f64 {
        let m = self.model.margins();
        let mut least = f64::INFINITY;
        for (i, ba) in a.boxes.iter().enumerate() {
            for (j, bb) in b.boxes.iter().enumerate() {
                let margin = if i == 0 && j == 0 {
                    m.arm_to_arm_mm
                } else {
                    m.boom_to_boom_mm
                };
                least = least.min(ba.gap_mm(bb) - margin);
            }
        }
        least
    }

    /// Whether some solid pair of `a` and `b` is nearer than its margin less [`TOL_MM`]
    /// (so `boxes_apart` of anything holding them is false).
    fn touching(&self, a: &BoomBoxes, b: &BoomBoxes) -> bool {
        self.box_slack_mm(a, b) < -TOL_MM
    }
}

impl Move<'_> {
    /// The solids at t = index / 2^level (computed once).
    fn at(
        &mut self,
        model: &ClearanceModel,
        level: u32,
        index: u64,
    ) -> Result<&PosedBoom, ClearanceError> {
        let k = index << (MAX_LEVEL - level);
        if !self.dyadic.contains_key(&k) {
            let t = k as f64 / (1u64 << MAX_LEVEL) as f64;
            let q: JointVector =
                std::array::from_fn(|j| self.from[j] + t * (self.to[j] - self.from[j]));
            self.dyadic.insert(k, model.pose(self.side, &q)?);
        }
        self.dyadic.get(&k).ok_or(ClearanceError::Step(t_of(k)))
    }

    /// The grid (computed once).
    fn grid(&mut self, model: &ClearanceModel, step_mm: f64) -> Result<&Grid, ClearanceError> {
        if self.grid.is_none() {
            let n = (self.travel_mm / GRID_MM).ceil().max(1.0) as usize;
            let mut exact = Vec::with_capacity(n + 1);
            exact.push(BoomBoxes::of(self.ends[0].1));
            for i in 1..n {
                let t = i as f64 / n as f64;
                let q: JointVector =
                    std::array::from_fn(|j| self.from[j] + t * (self.to[j] - self.from[j]));
                exact.push(BoomBoxes::of(&model.pose(self.side, &q)?));
            }
            exact.push(BoomBoxes::of(self.ends[1].1));
            let mut all = exact[0];
            for b in &exact[1..] {
                all = union(&all, b);
            }
            let piece_mm = self.travel_mm / n as f64;
            self.grid = Some(Grid {
                coarse: grown(
                    &all,
                    piece_mm / 2.0 + fine_growth(self.travel_mm, step_mm) + TOL_MM,
                ),
                union: all,
                exact,
                piece_mm,
            });
        }
        self.grid.as_ref().ok_or(ClearanceError::Step(step_mm))
    }

    /// The definition's boxes, `ClearanceModel::swept_boxes` (computed once).
    fn fine(
        &mut self,
        model: &ClearanceModel,
        step_mm: f64,
        counts: &mut TransitCounts,
    ) -> Result<&BoomBoxes, ClearanceError> {
        if self.fine.is_none() {
            counts.fine_boxes += 1;
            self.fine = Some(model.swept_boxes(self.side, &self.from, &self.to, step_mm)?);
        }
        self.fine.as_ref().ok_or(ClearanceError::Step(step_mm))
    }
}

/// The motion bound of the `side` boom.
fn bound_of(model: &ClearanceModel, side: Side) -> &MotionBound {
    match side {
        Side::Left => &model.bound_left,
        Side::Right => &model.bound_right,
    }
}

/// What the fine boxes add to the sweep's box: step/2 on a move, nothing when still.
fn fine_growth(travel_mm: f64, step_mm: f64) -> f64 {
    if travel_mm > 0.0 { step_mm / 2.0 } else { 0.0 }
}

fn union(a: &BoomBoxes, b: &BoomBoxes) -> BoomBoxes {
    BoomBoxes {
        side: a.side,
        boxes: std::array::from_fn(|i| a.boxes[i].union(&b.boxes[i])),
    }
}

fn grown(a: &BoomBoxes, by_mm: f64) -> BoomBoxes {
    BoomBoxes {
        side: a.side,
        boxes: a.boxes.map(|b| b.inflated(by_mm)),
    }
}
