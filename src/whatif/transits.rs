//! Transit conflicts of a scenario plan: which moves of one boom may not overlap in time a
//! stay or a move of the other, with the same semantics as the full plan's timeline
//! (`plan::timeline`), and most pairs decided by certificates far cheaper than its tests.
//!
//! **What a conflict is**: exactly the timeline's rules (`plan::timeline::oracle`), for the
//! chains of `plan::sequence::events`. A transit is the straight joint-space move q(t) =
//! q_a + t (q_b − q_a) between two configurations (park or hole); its *fine boxes* are
//! `SweptMove::fine`, the timeline's swept boxes for the rig's `motion_step_mm` (`step`). A
//! transit and the other boom standing somewhere (a stay or its park) conflict when an end
//! of the move already breaks a margin; not when the ends' slacks add up to the move's
//! travel bound M (the slack changes by at most M over the move); not when the fine boxes
//! are apart from the standing configuration's exact boxes; else when
//! `ClearanceModel::motion_vs_boom` does not certify the move clear. Two transits conflict when their fine boxes are not apart. Pairs
//! with a park (the first and the last activity of a chain) are found the same way (a park
//! against a stay or a park exactly) and returned apart, since the timeline enforces them
//! only when the round can be finished that way. Stay against stay is
//! [`super::conflicts`].
//!
//! **The ends' slacks**: that rule reads them twice, for an end that breaks a margin (rule 1:
//! the sign alone) and for ends whose slacks add up to the travel bound (rule 2: a clear,
//! which is also the motion check's verdict, so the rules after it decide a pair the same way
//! when lower bounds keep rule 2 from deciding it). So an end whose lower bound is already
//! ≥ 0 (the stay pairs' bounds of [`super::conflicts`], or the bounding capsules',
//! `ClearanceModel::boom_to_boom_sign_mm`) is not measured.
//!
//! **Which pairs**: [`TransitCells`] decides a pair when it is first asked (the scenario
//! plan's timing asks only the pairs it needs) and keeps the verdict; [`transit_conflicts`]
//! decides every pair, the reference the tests compare with.
//!
//! **Deciding a pair**: [`crate::plan::clearance::certify::move_vs_standing`], the rule the
//! timeline oracle applies too, whose certificates in front of the motion check (the
//! bisection, and at its tight end a breach or a narrow interval) each imply its verdict ([`Pruning::Coarse`]; [`Pruning::None`] skips the bisection and applies the
//! definition to every pair, the brute force the tests compare with). `tests/whatif_plan.rs`
//! compares the two.

use std::cell::RefCell;

use super::conflicts::HoleConflicts;
use crate::plan::clearance::{
    BoomBoxes, ClearanceError, ClearanceModel, DecidedBy, PosedBoom, SweptMove, move_vs_standing,
};
use crate::plan::sequence::events::{Activity, ActivityConflict, BoomChain};
use crate::plan::sequence::grid::Cells;
use crate::rig::{JointVector, Side};

/// Whether to decide pairs with the certificates before the definition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pruning {
    /// Certificates first (see the module docs): what the what-if runs.
    Coarse,
    /// Fine boxes and the motion check for every pair: the brute force.
    None,
}

/// Which pairs of activities a scenario plan decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pairs {
    /// Only those the safe timing asks about ([`TransitCells`]): what the what-if runs.
    Needed,
    /// Every pair, before the timing: the reference the tests compare with.
    All,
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
    /// Pairs decided at the bisection's tight end without the motion check (a breach or a
    /// narrow interval, `plan::clearance::certify`'s rule 5).
    pub tight_ends: usize,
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
    Transit(Box<Transit>),
}

/// The two rounds' pairs, decided one at a time as asked and kept: the transit rules above,
/// the stay-against-stay conflicts of [`super::conflicts`], and parks by the slack's sign.
/// As [`Cells`] it answers the safe timing's questions
/// (`plan::sequence::safe_lazy`), which asks only the pairs that can change the times.
pub struct TransitCells<'a> {
    places: [Vec<Place<'a>>; 2],
    ctx: Ctx<'a>,
    /// Per cell (left activity × right activity): 0 not decided, 1 clear, 2 clash.
    verdict: Vec<u8>,
    /// The decided pairs' transit conflicts by kind, and the cost.
    pub counts: TransitCounts,
    /// Pairs with a park decided to clash (whether or not parks are enforced).
    pub park_conflicts: usize,
    /// The first error met (a pair that met one counts as a clash until it is read).
    error: Option<ClearanceError>,
}

impl<'a> TransitCells<'a> {
    /// The pairs of `rounds`, none decided yet; `holes` are the stay-against-stay results
    /// (a pair of holes conflicts when its slack is below 0), whose slacks also serve as
    /// the moves' ends.
    pub fn new(
        model: &'a ClearanceModel,
        rounds: [BoomRound<'a>; 2],
        holes: &'a HoleConflicts,
        step_mm: f64,
        pruning: Pruning,
    ) -> Result<TransitCells<'a>, ClearanceError> {
        let places = [places(model, &rounds[0])?, places(model, &rounds[1])?];
        let cells = places[0].len() * places[1].len();
        Ok(TransitCells {
            ctx: Ctx {
                model,
                step_mm,
                pruning,
                hole_slack_mm: &holes.slack_mm,
                park_slack_mm: std::array::from_fn(|_| {
                    RefCell::new(vec![f64::NAN; holes.slack_mm.len()])
                }),
            },
            verdict: vec![0; cells],
            counts: TransitCounts::default(),
            park_conflicts: 0,
            error: None,
            places,
        })
    }

    /// Whether left activity `a` and right activity `b` may not overlap (parks included),
    /// decided now if not yet.
    pub fn decide(&mut self, a: usize, b: usize) -> Result<bool, ClearanceError> {
        let cols = self.places[1].len();
        match self.verdict[a * cols + b] {
            1 => return Ok(false),
            2 => return Ok(true),
            _ => {}
        }
        let (ctx, counts) = (&self.ctx, &mut self.counts);
        let [left, right] = &mut self.places;
        let (pa, pb) = (&mut left[a], &mut right[b]);
        let left_parked = matches!(pa, Place::Park(..));
        let any_park = left_parked || matches!(pb, Place::Park(..));
        let clash = match (pa, pb) {
            // Holes conflict when their slack (or its lower bound) is below 0.
            (Place::Stay(Some(ha), ..), Place::Stay(Some(hb), ..)) => ctx
                .hole_slack_mm
                .get(*ha)
                .and_then(|r| r.get(*hb))
                .is_some_and(|s| *s < 0.0),
            (Place::Stay(..), Place::Stay(..)) => false,
            // A park against a stay or a park: the slack's sign, exactly as the timeline
            // decides it (a park's slack against a hole is also a move's end, so kept).
            (Place::Park(l, _), Place::Park(r, _)) => ctx.model.boom_to_boom_sign_mm(l, r) < 0.0,
            (Place::Park(l, _), Place::Stay(h, r, _))
            | (Place::Stay(h, l, _), Place::Park(r, _)) => {
                let parked = if left_parked { Side::Left } else { Side::Right };
                let measure = || ctx.model.boom_to_boom_sign_mm(l, r);
                match h {
                    Some(h) => ctx.park_slack(parked, *h, measure) < 0.0,
                    None => measure() < 0.0,
                }
            }
            (Place::Transit(t), Place::Park(p, bx)) | (Place::Park(p, bx), Place::Transit(t)) => {
                ctx.transit_vs_stay(t, None, p, bx, counts)?
            }
            (Place::Transit(t), Place::Stay(h, p, bx))
            | (Place::Stay(h, p, bx), Place::Transit(t)) => {
                let c = ctx.transit_vs_stay(t, *h, p, bx, counts)?;
                counts.transit_stay += usize::from(c);
                c
            }
            (Place::Transit(t), Place::Transit(u)) => {
                let c = ctx.transit_vs_transit(t, u, counts)?;
                counts.transit_transit += usize::from(c);
                c
            }
        };
        self.park_conflicts += usize::from(clash && any_park);
        self.verdict[a * cols + b] = 1 + u8::from(clash);
        Ok(clash)
    }

    /// The first error any question met, if one did.
    pub fn error(&mut self) -> Option<ClearanceError> {
        self.error.take()
    }

    /// Whether activity `j` of boom `k` is a park.
    fn is_park(&self, k: usize, j: usize) -> bool {
        matches!(self.places[k][j], Place::Park(..))
    }
}

impl Cells for TransitCells<'_> {
    fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool {
        if !enforce_parks && (self.is_park(0, a) || self.is_park(1, b)) {
            return false;
        }
        match self.decide(a, b) {
            Ok(c) => c,
            Err(e) => {
                // Kept for the caller, who fails the scenario on it.
                self.error.get_or_insert(e);
                true
            }
        }
    }
}

/// Every transit conflict of the two rounds, in (left activity, right activity) order: every
/// pair of [`TransitCells`] decided (the what-if asks only the ones its timing needs).
pub fn transit_conflicts(
    model: &ClearanceModel,
    rounds: [BoomRound; 2],
    holes: &HoleConflicts,
    step_mm: f64,
    pruning: Pruning,
) -> Result<TransitConflicts, ClearanceError> {
    let mut cells = TransitCells::new(model, rounds, holes, step_mm, pruning)?;
    let (mut out, mut parks) = (Vec::new(), Vec::new());
    for a in 0..cells.places[0].len() {
        for b in 0..cells.places[1].len() {
            let stays = matches!(cells.places[0][a], Place::Stay(..))
                && matches!(cells.places[1][b], Place::Stay(..));
            if stays || !cells.decide(a, b)? {
                continue;
            }
            let c = ActivityConflict { left: a, right: b };
            if cells.is_park(0, a) || cells.is_park(1, b) {
                parks.push(c);
            } else {
                out.push(c);
            }
        }
    }
    Ok(TransitConflicts {
        hard: out,
        parks,
        counts: cells.counts,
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
                Place::Transit(Box::new(Transit {
                    holes: [from.0, to.0],
                    mv: SweptMove::new(model, round.side, (from.1, from.2), (to.1, to.2)),
                }))
            }
        });
    }
    Ok(row)
}

/// A transit and the holes at its ends (`None`: park).
struct Transit {
    holes: [Option<usize>; 2],
    mv: SweptMove,
}

/// What every pair test needs.
struct Ctx<'a> {
    model: &'a ClearanceModel,
    step_mm: f64,
    pruning: Pruning,
    /// Hole slacks, or lower bounds on them with their sign ([`HoleConflicts::slack_mm`]).
    hole_slack_mm: &'a [Vec<f64>],
    /// `park_slack_mm[k][h]`: the slack of boom k at its park against the other boom at
    /// hole h, or a lower bound with its sign, mm, once measured (NaN until then): a park is
    /// the end of two transits and a standing configuration twice, so each is needed up to
    /// four times.
    park_slack_mm: [RefCell<Vec<f64>>; 2],
}

impl Ctx<'_> {
    /// Whether transit `t` of one boom conflicts with the other boom standing at `p` (hole
    /// `hole`, with exact boxes `boxes`): the timeline's rule.
    fn transit_vs_stay(
        &self,
        t: &mut Transit,
        hole: Option<usize>,
        p: &PosedBoom,
        boxes: &BoomBoxes,
        counts: &mut TransitCounts,
    ) -> Result<bool, ClearanceError> {
        let ends = [0, 1].map(|e| self.end_slack_mm(t.mv.side, t.holes[e], &t.mv.ends[e], hole, p));
        let had_fine = t.mv.has_fine();
        let (clash, by) = move_vs_standing(
            self.model,
            self.step_mm,
            self.pruning == Pruning::Coarse,
            &mut t.mv,
            ends,
            p,
            boxes,
        )?;
        counts.fine_boxes += usize::from(!had_fine && t.mv.has_fine());
        counts.motion_checks += usize::from(by == DecidedBy::Motion);
        counts.tight_ends += usize::from(matches!(by, DecidedBy::Probe | DecidedBy::Narrow));
        Ok(clash)
    }

    /// Whether two transits (left `t`, right `u`) conflict: the timeline's rule, their swept
    /// boxes not apart.
    fn transit_vs_transit(
        &self,
        t: &mut Transit,
        u: &mut Transit,
        counts: &mut TransitCounts,
    ) -> Result<bool, ClearanceError> {
        let (model, step) = (self.model, self.step_mm);
        counts.fine_boxes += usize::from(!t.mv.has_fine()) + usize::from(!u.mv.has_fine());
        let tf = *t.mv.fine(model, step)?;
        Ok(!model.boxes_apart(&tf, u.mv.fine(model, step)?))
    }

    /// The slack (or a lower bound with its sign) of the `park_side` boom at its park
    /// against the other boom at hole `hole`, measured (`measure`) the first time it is asked
    /// for.
    fn park_slack(&self, park_side: Side, hole: usize, measure: impl Fn() -> f64) -> f64 {
        let mut cache = self.park_slack_mm[usize::from(park_side == Side::Right)].borrow_mut();
        match cache.get_mut(hole) {
            Some(s) => {
                if s.is_nan() {
                    *s = measure();
                }
                *s
            }
            None => measure(),
        }
    }

    /// A lower bound with its sign on the slack of a move's end (`end`: hole, or park with
    /// solids `posed`) on the `side` boom against the other boom at hole `hole` (solids
    /// `other`), mm: all that the end rules of `move_vs_standing` need (module docs).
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
                self.model.boom_to_boom_sign_mm(posed, other)
            } else {
                self.model.boom_to_boom_sign_mm(other, posed)
            }
        };
        let (e, h) = match (end, hole) {
            (Some(e), Some(h)) => (e, h),
            (None, Some(h)) => return self.park_slack(side, h, measure),
            (Some(e), None) => return self.park_slack(side.other(), e, measure),
            (None, None) => return measure(),
        };
        let (a, b) = if side == Side::Left { (e, h) } else { (h, e) };
        match self.hole_slack_mm.get(a).and_then(|r| r.get(b)) {
            Some(s) if s.is_finite() => *s,
            _ => measure(),
        }
    }
}
