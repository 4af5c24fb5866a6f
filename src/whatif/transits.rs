//! Transit conflicts of a scenario plan: which moves of one boom may not overlap in time a
//! stay or a move of the other, with the same semantics as the full plan's timeline
//! (`plan::timeline`), and most pairs decided by certificates far cheaper than its tests.
//!
//! **What a conflict is**: exactly the timeline's rules (`plan::timeline::oracle`), for the
//! chains of `plan::sequence::events`. A transit is the straight joint-space move q(t) =
//! q_a + t (q_b − q_a) between two configurations (park or hole); its *fine boxes* are
//! `ClearanceModel::swept_boxes` at the larger of the rig's `motion_step_mm` (`step`) and
//! `clearance::sweep::TIMELINE_BOXES_STEP_MM`, the timeline's boxes. A transit and the other
//! boom standing somewhere (a stay or its park) conflict when an end of the move already
//! breaks a margin; not when the ends' slacks add up to the move's travel bound M (the slack
//! changes by at most M over the move); not when the fine boxes are apart from the
//! standing configuration's exact boxes; else when `ClearanceModel::motion_vs_boom` does not
//! certify the move clear. Two transits conflict when their fine boxes are not apart. Pairs
//! with a park (the first and the last activity of a chain) are found the same way (a park
//! against a stay or a park exactly) and returned apart, since the timeline enforces them
//! only when the round can be finished that way. Stay against stay is
//! [`super::conflicts`].
//!
//! **Certificates** ([`Pruning::Coarse`]; [`Pruning::None`] applies the definition to every
//! pair, the brute force the tests compare with). Only 3 and 4 below decide pairs now, in
//! place of the motion check, since each implies its verdict; 1 and 2 are kept as the
//! reasoning behind the coarse grid the bisection starts from. Two bounds on how far a point p of the
//! moving boom's solids strays over a piece [t_a, t_b] of the move, Δt = t_b − t_a:
//!
//! - *first order*: |p(t) − p(t')| ≤ M |t − t'|, M the move's [`MotionBound::travel_mm`], so
//!   p(t) is within M Δt/2 of p(t_a) or p(t_b);
//! - *second order*: along a straight joint move p'' = Σ_ij ∂²p/∂q_i∂q_j Δq_i Δq_j. For
//!   revolute joints i ≤ j, ∂²p/∂q_i∂q_j = ω_i × (ω_j × (p − o_j)) (everything beyond joint i
//!   turns rigidly about its axis), of norm at most R_j, the reach of joint j
//!   (`MotionBound::reach_mm`: the farthest any point beyond j is from its axis); for a
//!   revolute i before a prismatic j it is ω_i × z_j, norm ≤ 1; a prismatic joint before
//!   any joint translates what follows, which changes no derivative, so 0. Hence |p''| ≤ A =
//!   Σ_ij C_ij |Δq_i||Δq_j| with C_ij = R_max(i,j), 1 or 0, and p(t) is within A Δt²/8 of the
//!   chord (1 − s) p(t_a) + s p(t_b) (linear interpolation error). Each solid is the convex
//!   hull of points fixed to links (a capsule: of two frame origins, plus a ball), so the
//!   chord points lie in the hull of the solid at t_a and at t_b, and so in the union of its
//!   two boxes.
//!
//! Either way the solid over the piece lies in the union of its boxes at t_a and t_b grown by
//! the *deviation* min(M Δt/2, A Δt²/8). The gap between boxes is a lower bound on the
//! distance of what they hold. Then, for a pair:
//!
//! 1. *Sweep boxes apart.* The fine boxes are unions of exact boxes of configurations on
//!    the move (each inside the sweep's box) grown by step/2, so they lie inside the union
//!    of a grid's boxes (2^g pieces) grown by the pieces' deviation + step/2 (+ 1e-6 mm
//!    against rounding): the *coarse boxes*, with g = 0 the *one-piece* boxes, free since
//!    the ends' solids are known. A box inside another is no nearer to anything, so coarse
//!    boxes apart imply fine boxes apart: **no conflict**.
//! 2. *Fine boxes touch.* The fine boxes hold the whole sweep (`plan::clearance::sweep`), so
//!    they contain every grid configuration's exact boxes and their union U. If U of one
//!    transit comes within a solid pair's margin (less 1e-6 mm) of U of the other, their
//!    fine boxes are not apart: a transit-transit **conflict**. Against a stay's boxes the
//!    same only says that the motion check decides (the fine boxes need not be built).
//! 3. *A configuration breaks the margin.* `motion_vs_boom` measures both ends, and its
//!    lower bound on the slack over the move is a guarantee, so a configuration on the move
//!    with a measured slack below −1e-6 mm makes it report the move unclear; the fine boxes
//!    hold that configuration's solids, so they are not apart either: a transit-stay
//!    **conflict**. The ends' slacks are [`super::conflicts`]'s (measured when only a bound
//!    is known) or, for the park, measured here; inside the move see 4.
//! 4. *Far all along.* If the slack is at least step/2 + 1e-6 mm everywhere on the move,
//!    `motion_vs_boom` reports it clear: its first sample is not below 0, and from a sample
//!    with slack s its next one is max(step, s)/M further, so its bound between them,
//!    (s + s' − M Δt)/2, is at least s'/2 when s ≥ step and (s + s' − step)/2 ≥ 0 otherwise.
//!    The move is bisected at dyadic t (solids cached per move, shared by every stay it
//!    meets), solid pair by solid pair (a pair cleared on a piece is cleared on its parts).
//!    On a piece, let D be the most any core vertex of the moving solid moved between the
//!    piece's ends (measured). The solid is the hull of its vertices swept by a ball, so at
//!    t_b it lies within D of itself at t_a (same barycentric weights, same ball offset), so
//!    the hull of the two lies within D of either, and the solid over the piece within
//!    D + deviation of either end. A pair is cleared on the piece when its signed distance
//!    at one end (from the bounding capsules, `Solid::distance_lower_bound`, when that is
//!    already enough, else measured) less D and the deviation, or the gap of the piece's
//!    grown boxes to the stay's, is at least its margin + step/2 + 1e-6 mm; **no conflict**
//!    once every pair is cleared on every piece. A measured slack below −1e-6 mm on the way
//!    is 3.
//!
//! Only what none of these decides (a move that passes within about step/2 of the stay's
//! margin, where pieces become too short to split) goes to the definition (fine boxes, then
//! the motion check). `tests/whatif_plan.rs` compares with the brute force.

use std::cell::RefCell;
use std::collections::HashMap;

use super::conflicts::HoleConflicts;
use super::moving::{MAX_LEVEL, Move, deviation_mm, t_piece};
use crate::plan::clearance::{BoomBoxes, ClearanceError, ClearanceModel, PosedBoom};
use crate::plan::sequence::events::{Activity, ActivityConflict, BoomChain};
use crate::rig::{JointVector, Side};

/// The most any core vertex of solid `solid` moved from `a` to `b` (one boom at two
/// configurations), mm.
fn vertex_shift_mm(a: &PosedBoom, b: &PosedBoom, solid: usize) -> f64 {
    let (va, n) = a.solids()[solid].core_vertices();
    let (vb, _) = b.solids()[solid].core_vertices();
    (0..n).map(|k| (vb[k] - va[k]).length()).fold(0.0, f64::max)
}

/// A cheap hash for the bisection's caches (keys are dyadic indices and pair bits).
#[derive(Default, Clone, Copy)]
struct Mix;

/// [`Mix`]'s hasher: one multiply of the u64 key.
#[derive(Default)]
struct MixHasher(u64);

impl std::hash::BuildHasher for Mix {
    type Hasher = MixHasher;
    fn build_hasher(&self) -> MixHasher {
        MixHasher(0)
    }
}

impl std::hash::Hasher for MixHasher {
    fn finish(&self) -> u64 {
        // The table picks buckets from the low bits; a product's low bits depend only on
        // the key's low bits, so fold the high half down.
        self.0 ^ (self.0 >> 32)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0 ^ v).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
}

/// Slack or gap tolerance of the certificates, mm.
pub(super) const TOL_MM: f64 = 1e-6;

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
    Park(&'a PosedBoom, Box<BoomBoxes>),
    Stay(Option<usize>, &'a PosedBoom, Box<BoomBoxes>),
    Transit(Box<Move<'a>>),
}

/// Every transit conflict of the two rounds, in (left activity, right activity) order.
/// `holes` are the stay-against-stay results, whose slacks serve as the moves' ends.
pub fn transit_conflicts(
    model: &ClearanceModel,
    rounds: [BoomRound; 2],
    holes: &HoleConflicts,
    step_mm: f64,
    pruning: Pruning,
) -> Result<TransitConflicts, ClearanceError> {
    let mut places = [places(model, &rounds[0])?, places(model, &rounds[1])?];
    let ctx = Ctx {
        model,
        step_mm,
        pruning,
        hole_slack_mm: RefCell::new(holes.slack_mm.clone()),
        measured: RefCell::new(holes.measured.clone()),
    };
    let mut counts = TransitCounts::default();
    let mut out = Vec::new();
    let mut parks = Vec::new();
    let [left, right] = &mut places;
    for (a, pa) in left.iter_mut().enumerate() {
        for (b, pb) in right.iter_mut().enumerate() {
            let clash = match (&mut *pa, &mut *pb) {
                (Place::Stay(..), Place::Stay(..)) => continue,
                (Place::Park(l, _), Place::Park(r, _))
                | (Place::Park(l, _), Place::Stay(_, r, _))
                | (Place::Stay(_, l, _), Place::Park(r, _)) => {
                    // A park against a stay or a park: exact, as the timeline measures it.
                    if model.boom_to_boom(l, r).slack_mm() < 0.0 {
                        parks.push(ActivityConflict { left: a, right: b });
                    }
                    continue;
                }
                (Place::Transit(t), Place::Park(p, bx))
                | (Place::Park(p, bx), Place::Transit(t)) => {
                    if ctx.transit_vs_stay(t, None, p, bx, &mut counts)? {
                        parks.push(ActivityConflict { left: a, right: b });
                    }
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
    Ok(TransitConflicts {
        hard: out,
        parks,
        counts,
    })
}

/// What [`transit_conflicts`] found, in (left activity, right activity) order.
pub struct TransitConflicts {
    /// Transit against stay or transit.
    pub hard: Vec<ActivityConflict>,
    /// Any pair with a park (enforced only when the round can be finished that way).
    pub parks: Vec<ActivityConflict>,
    /// Counts of the hard ones, and the cost.
    pub counts: TransitCounts,
}

/// The places of one round, by activity index.
fn places<'a>(
    model: &ClearanceModel,
    round: &BoomRound<'a>,
) -> Result<Vec<Place<'a>>, ClearanceError> {
    let m = round.stops.len();
    let park = (None, round.park.0, round.park.1);
    let at = |i: usize| {
        let (h, q, p) = round.stops[i];
        (Some(h), q, p)
    };
    let mut row = Vec::with_capacity(round.chain.activities());
    for j in 0..round.chain.activities() {
        row.push(match round.chain.activity(j) {
            Activity::Park => Place::Park(round.park.1, Box::new(BoomBoxes::of(round.park.1))),
            Activity::Stay(i) => {
                let (h, _, p) = at(i);
                Place::Stay(h, p, Box::new(BoomBoxes::of(p)))
            }
            Activity::Transit(i) => {
                let from = if i == 0 { park } else { at(i - 1) };
                let to = if i == m { park } else { at(i) };
                Place::Transit(Box::new(Move::new(model, round.side, from, to)))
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
        // The timeline's rules, in its order (`plan::timeline::oracle`): an end that
        // clashes; the ends' slacks exceeding the travel bound; the timeline's swept boxes
        // apart; else the motion check, which the bisection's certificates 3 and 4 settle
        // when they can (each implies its verdict).
        let [s0, s1] = t
            .ends
            .map(|(end, posed)| self.end_slack_mm(t.side, end, posed, hole, p));
        if s0 < 0.0 || s1 < 0.0 {
            return Ok(true);
        }
        if s0 + s1 >= t.travel_mm {
            return Ok(false);
        }
        if model.boxes_apart(t.fine(model, self.step_mm, counts)?, boxes) {
            return Ok(false);
        }
        if self.pruning == Pruning::Coarse
            && let Some(c) = self.bisect(t, p, boxes)?
        {
            return Ok(c);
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
        // The timeline's rule: the two moves' swept boxes not apart.
        let (model, step) = (self.model, self.step_mm);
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

    /// Certificates 3 and 4 inside the move, solid pair by solid pair: bisects [0, 1] at
    /// dyadic t (solids cached per move), until a measured slack below −1e-6 mm at a piece's
    /// end (`Some(true)`), every pair cleared on every piece (`Some(false)`), or a piece too
    /// short to split (`None`: undecided). A pair is cleared on a piece when its signed
    /// distance at one end, less the piece's vertex displacement D and deviation, or the gap of
    /// its boxes (the ends' union grown by the deviation) to the stay's, is at least its
    /// margin + step/2 + 1e-6 mm (module docs); the distance is the bounding capsules' when
    /// that suffices, else measured. A pair cleared on a piece stays cleared on its parts.
    fn bisect(
        &self,
        t: &mut Move,
        other: &PosedBoom,
        other_boxes: &BoomBoxes,
    ) -> Result<Option<bool>, ClearanceError> {
        let need = self.step_mm / 2.0 + TOL_MM;
        let least_mm = self.step_mm / 4.0;
        let m = self.model.margins();
        let margin = |i: usize, j: usize| {
            if i == 0 && j == 0 {
                m.arm_to_arm_mm
            } else {
                m.boom_to_boom_mm
            }
        };
        let full = 1u64 << MAX_LEVEL;
        // Capsule lower bounds and measured distances, by (end, solid pair).
        let mut capsule: HashMap<u64, f64, Mix> = HashMap::default();
        let mut exact: HashMap<u64, f64, Mix> = HashMap::default();
        // (level, index, pairs still to clear as a bit mask): the piece [i, i+1] / 2^level.
        // From the coarse grid's pieces (its solids are computed): coarser ones rarely clear.
        let g0 = t.grid(self.model, self.step_mm, 0)?.level;
        let mut stack: Vec<(u32, u64, u16)> =
            (0..1u64 << g0).rev().map(|i| (g0, i, u16::MAX)).collect();
        while let Some((level, i, mut active)) = stack.pop() {
            let dt = t_piece(level);
            let dev = deviation_mm(t.travel_mm, t.accel_mm, dt);
            let ends = [i << (MAX_LEVEL - level), (i + 1) << (MAX_LEVEL - level)];
            for k in ends {
                if k != 0 && k != full {
                    t.at_key(self.model, k)?;
                }
            }
            let (Some((pa, ba)), Some((pb, bb))) = (t.posed(ends[0]), t.posed(ends[1])) else {
                return Ok(None);
            };
            let mut shift = [f64::NAN; 4];
            for bit in 0..16 {
                if active & (1 << bit) == 0 {
                    continue;
                }
                let (si, sj) = (bit / 4, bit % 4);
                // The piece's boxes: the ends' union grown by the deviation.
                let piece = ba.boxes[si].union(&bb.boxes[si]).inflated(dev);
                if piece.gap_mm(&other_boxes.boxes[sj]) >= need + margin(si, sj) {
                    active &= !(1 << bit);
                    continue;
                }
                if shift[si].is_nan() {
                    shift[si] = vertex_shift_mm(pa, pb, si);
                }
                let req = need + margin(si, sj) + shift[si] + dev;
                let o = &other.solids()[sj];
                let ends = [(ends[0], pa), (ends[1], pb)];
                let key = |end: u64| (end << 4) | bit as u64;
                let cleared = ends.iter().any(|&(end, p)| {
                    *capsule
                        .entry(key(end))
                        .or_insert_with(|| p.solids()[si].distance_lower_bound(o))
                        >= req
                });
                if cleared {
                    active &= !(1 << bit);
                    continue;
                }
                for (end, p) in ends {
                    let d = *exact
                        .entry(key(end))
                        .or_insert_with(|| p.solids()[si].signed_distance(o));
                    if d - margin(si, sj) < -TOL_MM {
                        return Ok(Some(true));
                    }
                    if d >= req {
                        active &= !(1 << bit);
                        break;
                    }
                }
            }
            if active == 0 {
                continue;
            }
            if t.travel_mm * dt <= least_mm || level >= MAX_LEVEL {
                return Ok(None);
            }
            stack.push((level + 1, 2 * i + 1, active));
            stack.push((level + 1, 2 * i, active));
        }
        Ok(Some(false))
    }
}
