//! Settling the oracle's unknown pairs among two chains' activities: each move against the
//! other boom's standing spots by [`clearance::move_vs_standing`], move by move on both cores,
//! and each move against the other boom's moves by their swept boxes. Every answer is kept
//! in the oracle's verdict tables.

use rayon::prelude::*;

use super::super::super::clearance;
use super::super::super::error::PlanError;
use super::super::super::sequence::model::BOOMS;
use super::{ActivityClearance, CLASH, CLEAR, PENDING, Spot, UNKNOWN};

impl ActivityClearance<'_> {
    /// Settles every unknown move-against-standing pair of the two chains' spots, move by
    /// move in parallel.
    pub(super) fn settle(&mut self, spots: &[Vec<Spot>; BOOMS]) -> Result<(), PlanError> {
        let mut todo: [Vec<Vec<usize>>; BOOMS] =
            std::array::from_fn(|k| vec![Vec::new(); self.moves[k].len()]);
        let w = self.n + 1;
        for k in 0..BOOMS {
            let o = 1 - k;
            for sp in &spots[k] {
                let Spot::Move(id) = *sp else { continue };
                let row = &mut self.verdicts.vs_stand[k][(id + 1) * w..(id + 2) * w];
                for other in &spots[o] {
                    if let Spot::Stand(s) = *other
                        && row[s] == UNKNOWN
                    {
                        row[s] = PENDING;
                        todo[k][id].push(s);
                    }
                }
            }
        }
        let (model, step) = (self.model, self.step_mm);
        let (stand_slack, poses, boxes) = (&self.stand_slack, &self.poses, &self.boxes);
        for k in 0..BOOMS {
            let o = 1 - k;
            // The slack of spot x of boom k against spot s of the other boom.
            let slack = |x: usize, s: usize| {
                if k == 0 {
                    stand_slack[x * w + s]
                } else {
                    stand_slack[s * w + x]
                }
            };
            let shared = self.shared;
            self.moves[k]
                .par_iter()
                .zip(self.verdicts.vs_stand[k][w..].par_chunks_mut(w))
                .zip(todo[k].par_iter())
                .filter(|(_, stands)| !stands.is_empty())
                .try_for_each(|((mv, verdicts), stands)| {
                    let mut swept = None;
                    for &s in stands {
                        // Another oracle's answer, before and after locking the move.
                        if let Some(v) = mv.geom.verdict(s) {
                            verdicts[s] = v;
                            continue;
                        }
                        let swept = swept.get_or_insert_with(|| mv.geom.lock());
                        if let Some(v) = mv.geom.verdict(s) {
                            verdicts[s] = v;
                            continue;
                        }
                        let (Some(other), Some(other_boxes)) = (&poses[o][s], &boxes[o][s]) else {
                            return Err(PlanError::Internal(
                                "a spot without a configuration".into(),
                            ));
                        };
                        let ends = [slack(mv.from, s), slack(mv.to, s)];
                        let (clash, _) = clearance::move_vs_standing(
                            model,
                            step,
                            true,
                            swept,
                            ends,
                            other,
                            other_boxes,
                        )?;
                        let v = if clash { CLASH } else { CLEAR };
                        mv.geom.set_verdict(s, v);
                        shared.count_computed();
                        verdicts[s] = v;
                    }
                    Ok(())
                })?;
        }
        Ok(())
    }

    /// Settles every unknown move-against-move pair of the two chains' spots: their swept
    /// boxes not apart is a conflict.
    pub(super) fn settle_move_pairs(&mut self, spots: &[Vec<Spot>; BOOMS]) {
        let right: Vec<usize> = spots[1]
            .iter()
            .filter_map(|s| match s {
                Spot::Move(id) => Some(*id),
                _ => None,
            })
            .collect();
        let (model, [left_moves, right_moves]) = (self.model, &self.moves);
        for sp in &spots[0] {
            let Spot::Move(a) = *sp else { continue };
            let mv = &left_moves[a];
            let verdicts = &mut self.verdicts.vs_move[a];
            for &b in &right {
                if verdicts.len() <= b {
                    verdicts.resize(b + 1, UNKNOWN);
                }
                if verdicts[b] != UNKNOWN {
                    continue;
                }
                let clash = !model.boxes_apart(&mv.geom.fine, &right_moves[b].geom.fine);
                verdicts[b] = if clash { CLASH } else { CLEAR };
            }
        }
    }
}
