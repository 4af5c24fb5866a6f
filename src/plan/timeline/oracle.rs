//! Which activities of the two booms conflict, by what they are rather than where they fall
//! in a chain: standing at a spot (a hole's configuration or the park), or moving from one
//! spot to another. The timeline search ([`crate::plan::sequence::safe_search`]) asks for the
//! conflict table of many candidate orders that share most of their moves, so every answer
//! is computed once and kept.
//!
//! - standing against standing: a hole against a hole is the clearance stage's exact
//!   boom-to-boom conflict; a park against a hole or a park is the exact distance between
//!   the two configurations, computed up front;
//! - a move against standing: [`crate::plan::clearance::move_vs_standing`], the rule the what-if applies too: a
//!   conflict when an end of the move already clashes; clear when the ends' slacks add up to
//!   the move's travel bound M, or when the move's swept boxes are a margin away from the
//!   standing configuration's boxes; else certificates from a bisection of the move that
//!   each imply the motion check's verdict, and only where they cannot decide, the certified
//!   conservative sampling of [`ClearanceModel::motion_vs_boom`];
//! - a move against a move: their swept boxes apart, else a conflict. Conservative (the two
//!   moves might not come close at the times they would overlap), and cheap: a move lasts
//!   seconds, so keeping two moves apart in time costs little.
//!
//! Each new move is also checked once against rock and carriage ([`ClearanceModel::motion`]),
//! which timing cannot fix, so that the search can avoid such moves. New moves of a table are
//! boxed and checked, and their unknown pairs settled move by move (a move keeps the solids
//! posed along it for every standing configuration it meets), on both cores (rayon); the
//! results do not depend on the thread count. The geometry itself (a move's boxes, its rock
//! verdict, its verdicts against standing spots) is computed once for all the oracles of a
//! plan (`shared.rs`); what each oracle knows, and so what its search sees, is its own.

use std::sync::Arc;

use rayon::prelude::*;

use super::super::clearance::{self, BoomBoxes, ClearanceModel, PosedBoom, SweptMove};
use super::super::error::PlanError;
use super::super::pairs::Posed;
use super::super::sequence::events::{Activity, BoomChain};
use super::super::sequence::grid::{ConflictTable, LazyFinishable};
use super::super::sequence::model::BOOMS;
use super::super::sequence::safe_search::{ChainConflicts, SafeCost, walk_beats, walk_cost_cells};
use super::super::sequence::walk::{Resume, WalkPath, WalkScratch, first_differing};
use super::super::targets::Target;
use crate::rig::{JointVector, Side};

mod move_ids;
mod settle;
mod shared;
mod view;
use move_ids::MoveIds;
use shared::MoveGeometry;
pub(crate) use shared::SharedGeometry;
use view::{Corner, Incumbent, View, code, codes};

/// What a chain activity is: standing at spot s (a hole index, or n for the park), or the
/// move with this id.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Spot {
    Stand(usize),
    Move(usize),
    /// A move not boxed yet (optimistic tables only).
    Unknown,
}

/// A move this oracle has met.
struct Move {
    from: usize,
    to: usize,
    /// The move, its swept boxes and rock verdict (computed when some oracle of the plan first
    /// met it), and the verdicts computed against standing spots.
    geom: Arc<MoveGeometry>,
}

/// What is known of the moves against the other boom, kept apart from the bulky [`Move`]s
/// in flat tables so that the walk's many lookups stay in cache.
///
/// A walk looks a cell up by *codes*: a standing activity's code is its spot, a move's is
/// its row in `vs_stand` (its id + 1; row 0, all unknown, stands for a move not boxed yet,
/// which an optimistic table takes as clear). Activities alternate, standing at even
/// indices and moving at odd ones, so a cell's two indices say which table holds it.
struct Verdicts {
    /// Per boom, row by move code, column by the other boom's standing spot: unknown, clear,
    /// conflict or pending.
    vs_stand: [Vec<u8>; BOOMS],
    /// Per left move id: against each right move by id (grown on demand), as `vs_stand`.
    vs_move: Vec<Vec<u8>>,
}

/// The cached conflicts of one plan.
pub(crate) struct ActivityClearance<'a> {
    model: &'a ClearanceModel,
    /// The geometry this oracle shares with the plan's other oracles.
    shared: &'a SharedGeometry,
    step_mm: f64,
    n: usize,
    /// Configurations per boom and spot (None where the boom has no target).
    q: [Vec<Option<JointVector>>; BOOMS],
    poses: [Vec<Option<PosedBoom>>; BOOMS],
    boxes: [Vec<Option<BoomBoxes>>; BOOMS],
    /// Left spot × right spot, standing against standing: the least distance less its
    /// margin, mm (infinite where a boom has no configuration).
    stand_slack: Vec<f64>,
    /// The same cells, [`CLASH`] where the slack is negative, else [`CLEAR`].
    stand_clash: Vec<u8>,
    /// Move id by (from spot, to spot), per boom.
    ids: [MoveIds; BOOMS],
    moves: [Vec<Move>; BOOMS],
    /// Verdicts of the moves against the other boom.
    verdicts: Verdicts,
    /// The search's incumbent, when [`Self::reuse_incumbent`].
    incumbent: Option<Incumbent>,
    /// Whether candidates take the finishability of the corner they share with the
    /// incumbent from the incumbent (the same answers, for less work).
    pub reuse_incumbent: bool,
    /// The walks' buffers, kept from candidate to candidate.
    scratch: WalkScratch,
    /// The codes of the chains walked last (a buffer, kept from candidate to candidate).
    codes: [Vec<u32>; BOOMS],
    /// The incumbent's orders and exact walk, whose first steps a candidate's walk replays
    /// where they are its own (when [`Self::reuse_incumbent`]).
    incumbent_path: Option<([Vec<usize>; BOOMS], WalkPath)>,
}

const UNKNOWN: u8 = 0;
const CLEAR: u8 = 1;
const CLASH: u8 = 2;
const PENDING: u8 = 3;

impl<'a> ActivityClearance<'a> {
    /// The spots of every (hole, boom) with a target, the park joints `park`, and the
    /// stay-against-stay slacks of the clearance stage (`slack_mm[left][right]`, whose
    /// negative entries are its conflicts).
    pub(crate) fn new(
        model: &'a ClearanceModel,
        shared: &'a SharedGeometry,
        step_mm: f64,
        targets: &[[Target; 2]],
        posed: &Posed,
        park: &[JointVector; BOOMS],
        slack_mm: &[Vec<f64>],
    ) -> Result<ActivityClearance<'a>, PlanError> {
        let n = targets.len();
        let mut q: [Vec<Option<JointVector>>; BOOMS] = [Vec::new(), Vec::new()];
        let mut poses: [Vec<Option<PosedBoom>>; BOOMS] = [Vec::new(), Vec::new()];
        for (k, side) in Side::BOTH.into_iter().enumerate() {
            for h in 0..=n {
                let qh = if h == n {
                    Some(park[k])
                } else {
                    targets[h][k].as_ref().ok().copied()
                };
                let pose = match (&qh, posed.get(h).and_then(|row| row[k].as_ref())) {
                    (_, Some((p, _))) => Some(p.clone()),
                    (Some(qh), None) => Some(model.pose(side, qh)?),
                    (None, None) => None,
                };
                q[k].push(qh);
                poses[k].push(pose);
            }
        }
        let boxes = std::array::from_fn(|k| {
            poses[k]
                .iter()
                .map(|p| p.as_ref().map(BoomBoxes::of))
                .collect()
        });
        let w = n + 1;
        let mut stand_slack = vec![f64::INFINITY; w * w];
        for l in 0..w {
            for r in 0..w {
                stand_slack[l * w + r] = if l < n && r < n {
                    slack_mm[l][r]
                } else if let (Some(a), Some(b)) = (&poses[0][l], &poses[1][r]) {
                    // A park against every spot of the other boom, exactly.
                    model.boom_to_boom(a, b).slack_mm()
                } else {
                    f64::INFINITY
                };
            }
        }
        Ok(ActivityClearance {
            model,
            shared,
            step_mm,
            n,
            q,
            poses,
            boxes,
            stand_clash: stand_slack
                .iter()
                .map(|&x| if x < 0.0 { CLASH } else { CLEAR })
                .collect(),
            stand_slack,
            ids: [MoveIds::new(w), MoveIds::new(w)],
            moves: [Vec::new(), Vec::new()],
            verdicts: Verdicts {
                vs_stand: [vec![UNKNOWN; w], vec![UNKNOWN; w]],
                vs_move: Vec::new(),
            },
            incumbent: None,
            reuse_incumbent: true,
            scratch: WalkScratch::default(),
            codes: [Vec::new(), Vec::new()],
            incumbent_path: None,
        })
    }

    /// The spot of every activity of `chain` (the chain of `order` on boom `k`), boxing new
    /// moves.
    fn spots(
        &mut self,
        k: usize,
        order: &[usize],
        chain: &BoomChain,
        exact: bool,
    ) -> Result<Vec<Spot>, PlanError> {
        let n = self.n;
        let m = order.len();
        let spot_of = |i: usize| if i >= m { n } else { order[i] };
        let mut new: Vec<(usize, usize)> = Vec::new();
        let mut out = Vec::with_capacity(chain.activities());
        for j in 0..chain.activities() {
            out.push(match chain.activity(j) {
                Activity::Park => Spot::Stand(n),
                Activity::Stay(i) => Spot::Stand(order[i]),
                Activity::Transit(i) => {
                    let from = if i == 0 { n } else { order[i - 1] };
                    let key = (from, spot_of(i));
                    let known = self.moves[k].len();
                    let id = match self.ids[k].get(key) {
                        Some(id) => id,
                        None if !exact => {
                            out.push(Spot::Unknown);
                            continue;
                        }
                        None => match new.iter().position(|x| *x == key) {
                            Some(p) => known + p,
                            None => {
                                new.push(key);
                                known + new.len() - 1
                            }
                        },
                    };
                    Spot::Move(id)
                }
            });
        }
        let side = Side::BOTH[k];
        let (model, step) = (self.model, self.step_mm);
        let (q, poses) = (&self.q[k], &self.poses[k]);
        let end = |s: usize| match (&q[s], &poses[s]) {
            (Some(q), Some(p)) => Ok((q, p)),
            _ => Err(PlanError::Internal(
                "scheduled hole without a target".into(),
            )),
        };
        let shared = self.shared;
        let made: Vec<Result<Arc<MoveGeometry>, PlanError>> = new
            .par_iter()
            .map(|&key| {
                if let Some(known) = shared.get(k, key) {
                    return Ok(known);
                }
                let (a, b) = (end(key.0)?, end(key.1)?);
                let mut swept = SweptMove::new(model, side, a, b);
                let fine = *swept.fine(model, step)?;
                let (rock_clear, _) = clearance::move_clear_of_rock(model, step, &mut swept)?;
                let made = MoveGeometry::new(swept, fine, rock_clear, n + 1);
                Ok(shared.publish(k, key, made))
            })
            .collect();
        for (key, found) in new.into_iter().zip(made) {
            let geom = found?;
            let id = self.moves[k].len();
            self.ids[k].insert(key, id);
            self.moves[k].push(Move {
                from: key.0,
                to: key.1,
                geom,
            });
            self.verdicts.vs_stand[k].extend(std::iter::repeat_n(UNKNOWN, n + 1));
            if k == 0 {
                self.verdicts.vs_move.push(Vec::new());
            }
        }
        Ok(out)
    }

    /// The spots of both chains' activities; when `exact`, every pair among them settled.
    fn chain_spots(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        exact: bool,
    ) -> Result<[Vec<Spot>; BOOMS], PlanError> {
        let spots = [
            self.spots(0, &orders[0], &chains[0], exact)?,
            self.spots(1, &orders[1], &chains[1], exact)?,
        ];
        if exact {
            self.settle(&spots)?;
            self.settle_move_pairs(&spots);
        }
        Ok(spots)
    }

    /// `walk` run on a [`View`] of the chains' spots (settled first when `exact`), with the
    /// orders' bad moves (the walk only reads the cache, so they are the same before and
    /// after it).
    fn walk_with<R>(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        exact: bool,
        walk: impl FnOnce(&mut View<'_, '_>, usize, Option<Resume<'_>>, &mut WalkScratch) -> R,
    ) -> Result<R, PlanError> {
        let mut codes = std::mem::take(&mut self.codes);
        let bad_moves = if exact {
            let spots = self.chain_spots(orders, chains, true)?;
            for (k, c) in codes.iter_mut().enumerate() {
                c.clear();
                c.extend(spots[k].iter().map(|&s| code(s)));
            }
            self.bad_moves(orders)
        } else {
            let bad = self.known_codes(orders, &mut codes);
            debug_assert_eq!(codes, view::codes(self.chain_spots(orders, chains, false)?));
            debug_assert_eq!(bad, self.bad_moves(orders));
            bad
        };
        let mut incumbent = self.incumbent.take();
        let mut scratch = std::mem::take(&mut self.scratch);
        let path = self.incumbent_path.take();
        let resume = path.as_ref().map(|(own, path)| Resume {
            path,
            steps: path.shared_steps(first_differing(orders, own)),
        });
        let corner = incumbent.as_mut().and_then(|incumbent| {
            let from = incumbent.corner(orders)?;
            Some(Corner { incumbent, from })
        });
        let mut view = View {
            oracle: self,
            codes: &codes,
            last: [chains[0].activities() - 1, chains[1].activities() - 1],
            corner,
        };
        let out = walk(&mut view, bad_moves, resume, &mut scratch);
        self.incumbent = incumbent;
        self.scratch = scratch;
        self.incumbent_path = path;
        self.codes = codes;
        Ok(out)
    }

    /// The codes of both chains' activities from what is already known, as
    /// `codes(chain_spots(orders, chains, false))` gives them (a move not boxed yet is
    /// code 0), straight from the orders into `out`; returns [`ChainConflicts::bad_moves`]
    /// of `orders`, counted on the way.
    fn known_codes(&self, orders: &[Vec<usize>; BOOMS], out: &mut [Vec<u32>; BOOMS]) -> usize {
        let park = self.n;
        let mut bad = 0;
        for (k, (order, codes)) in orders.iter().zip(out.iter_mut()).enumerate() {
            codes.clear();
            codes.push(park as u32);
            if order.is_empty() {
                continue;
            }
            let (ids, moves) = (&self.ids[k], &self.moves[k]);
            let mut mv = |from: usize, to: usize| {
                ids.get((from, to)).map_or(0, |id| {
                    bad += usize::from(!moves[id].geom.rock_clear);
                    id as u32 + 1
                })
            };
            let mut from = park;
            for &h in order {
                codes.push(mv(from, h));
                codes.push(h as u32);
                from = h;
            }
            codes.push(mv(from, park));
            codes.push(park as u32);
        }
        bad
    }

    /// Row `left` of a table against the right chain's spots `right`: 1 where they conflict.
    /// What is not known (a move not boxed yet, or a pair not settled) counts as clear.
    fn fill_row(&self, left: Spot, right: &[Spot], row: &mut [u8]) {
        for (c, r) in row.iter_mut().zip(right) {
            *c = u8::from(self.known_clash(left, *r));
        }
    }
}

impl ChainConflicts for ActivityClearance<'_> {
    type Error = PlanError;

    fn table(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        exact: bool,
    ) -> Result<ConflictTable, PlanError> {
        let spots = self.chain_spots(orders, chains, exact)?;
        let this = &*self;
        Ok(ConflictTable::from_rows(chains, |a, row| {
            this.fill_row(spots[0][a], &spots[1], row);
        }))
    }

    /// The walk asks for the cells it needs, answered from the cache (settled first, as for
    /// [`Self::table`], when `exact`), rather than a whole table: the same cells, so the same
    /// cost.
    fn cost(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        exact: bool,
    ) -> Result<SafeCost, PlanError> {
        self.walk_with(orders, chains, exact, |view, bad_moves, resume, scratch| {
            let mut cost = walk_cost_cells(chains, view, resume, scratch);
            cost.bad_moves = bad_moves;
            cost
        })
    }

    /// The walk stops as soon as the candidate cannot beat `incumbent` ([`walk_beats`]).
    fn screen(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        incumbent: &SafeCost,
    ) -> Result<bool, PlanError> {
        self.walk_with(orders, chains, false, |view, bad_moves, resume, scratch| {
            walk_beats(chains, view, bad_moves, incumbent, resume, scratch)
        })
    }

    /// Keeps `orders`' codes and a fresh finishability search of its grid for the candidates
    /// to come, when [`ActivityClearance::reuse_incumbent`].
    fn incumbent(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
    ) -> Result<(), PlanError> {
        self.incumbent = None;
        self.incumbent_path = None;
        if !self.reuse_incumbent {
            return Ok(());
        }
        // Its exact walk, from the start, for the candidates to replay.
        let cost = self.walk_with(orders, chains, true, |view, _, _, scratch| {
            let cost = walk_cost_cells(chains, view, None, scratch);
            cost.makespan_s
                .is_finite()
                .then(|| scratch.path(cost.parks_enforced))
        })?;
        self.incumbent_path = cost.map(|path| (orders.clone(), path));
        // Timed exactly already, so nothing is left to settle.
        let spots = self.chain_spots(orders, chains, true)?;
        let last = [chains[0].activities() - 1, chains[1].activities() - 1];
        self.incumbent = Some(Incumbent {
            orders: orders.clone(),
            codes: codes(spots),
            last,
            finish: [false, true].map(|enforce| LazyFinishable::new(last, enforce)),
        });
        Ok(())
    }

    fn bad_moves(&self, orders: &[Vec<usize>; BOOMS]) -> usize {
        let n = self.n;
        (0..BOOMS)
            .map(|k| {
                let o = &orders[k];
                let m = o.len();
                (0..if m == 0 { 0 } else { m + 1 })
                    .filter(|&i| {
                        let from = if i == 0 { n } else { o[i - 1] };
                        let to = if i == m { n } else { o[i] };
                        self.ids[k]
                            .get((from, to))
                            .is_some_and(|id| !self.moves[k][id].geom.rock_clear)
                    })
                    .count()
            })
            .sum()
    }
}
