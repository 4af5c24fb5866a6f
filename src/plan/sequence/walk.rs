//! A deadlock-free chronological construction of the timeline (see [`super::events`]): the
//! two booms step forward in time, one move at a time, never overlapping a conflicting pair
//! and never entering a state from which the round cannot be finished.
//!
//! A state is where each boom stands now (an open activity: a park or a stay, whose end is
//! not decided yet). A step of boom k is its next transit and the stay (or final park) it
//! leads to. It is *blocked* when either conflicts with where the other boom stands now;
//! otherwise it starts when k has drilled its current hole and after every conflicting
//! activity of the other boom that has ended. A state is *safe* when one boom can finish all
//! its remaining activities while the other stands still, and the other can then finish
//! with the first back at park (a witness, as in the banker's algorithm). Only steps into
//! safe states are taken, so from a safe start there is always a step: the witness's next
//! one. Among the allowed steps, the earliest goes (left on a tie).
//!
//! Every conflicting pair is kept apart in the walk's times, so its orientation is feasible;
//! [`super::safe`] then takes the earliest times of that orientation and improves it.

use super::events::{ActivityConflict, BoomChain};
use super::model::BOOMS;

/// Conflicts as a lookup table, left activity × right activity.
pub struct ConflictTable {
    cols: usize,
    bits: Vec<bool>,
}

impl ConflictTable {
    /// The table of `conflicts` between chains with these activity counts.
    pub fn new(activities: [usize; BOOMS], conflicts: &[ActivityConflict]) -> ConflictTable {
        let mut bits = vec![false; activities[0] * activities[1]];
        for c in conflicts {
            if c.left < activities[0] && c.right < activities[1] {
                bits[c.left * activities[1] + c.right] = true;
            }
        }
        ConflictTable {
            cols: activities[1],
            bits,
        }
    }

    /// Whether activity `a` of boom `k` conflicts with activity `b` of the other boom.
    pub fn clash(&self, k: usize, a: usize, b: usize) -> bool {
        let (l, r) = if k == 0 { (a, b) } else { (b, a) };
        self.bits[l * self.cols + r]
    }
}

/// Whether boom `k` can do all its activities after `from` while the other stands at
/// `other_at`, and the other can then do all of its own with `k` at its final park.
fn witness(t: &ConflictTable, last: [usize; BOOMS], cur: [usize; BOOMS], k: usize) -> bool {
    let o = 1 - k;
    ((cur[k] + 1)..=last[k]).all(|a| !t.clash(k, a, cur[o]))
        && ((cur[o] + 1)..=last[o]).all(|b| !t.clash(o, b, last[k]))
}

fn safe(t: &ConflictTable, last: [usize; BOOMS], cur: [usize; BOOMS]) -> bool {
    witness(t, last, cur, 0) || witness(t, last, cur, 1)
}

/// Walks the chains; `None` if even the start (both booms at park) is unsafe.
pub fn walk(
    chains: &[BoomChain; BOOMS],
    conflicts: &[ActivityConflict],
) -> Option<[Vec<f64>; BOOMS]> {
    let acts = [chains[0].activities(), chains[1].activities()];
    let table = ConflictTable::new(acts, conflicts);
    let last = [acts[0] - 1, acts[1] - 1];
    let mut cur = [0usize; BOOMS];
    let mut start: [Vec<f64>; BOOMS] = [vec![0.0; acts[0]], vec![0.0; acts[1]]];
    if !safe(&table, last, cur) {
        return None;
    }
    while cur[0] < last[0] || cur[1] < last[1] {
        let mut best: Option<(f64, usize)> = None;
        for k in 0..BOOMS {
            let j = cur[k];
            if j == last[k] {
                continue;
            }
            let o = 1 - k;
            let (tr, st) = (j + 1, j + 2);
            if table.clash(k, tr, cur[o]) || table.clash(k, st, cur[o]) {
                continue;
            }
            let mut next = cur;
            next[k] = st;
            if !safe(&table, last, next) {
                continue;
            }
            let chain = &chains[k];
            let drill = if j == 0 {
                0.0
            } else {
                chain.drill_s[j / 2 - 1]
            };
            let m = chain.transit_s[(tr - 1) / 2];
            let mut t = start[k][j] + drill;
            for b in 0..cur[o] {
                let end = start[o][b + 1];
                if table.clash(k, tr, b) {
                    t = t.max(end);
                }
                if table.clash(k, st, b) {
                    t = t.max(end - m);
                }
            }
            if best.is_none_or(|(bt, _)| t < bt) {
                best = Some((t, k));
            }
        }
        // A safe state always has the witness's step; this only guards the invariant.
        let (t, k) = best?;
        let j = cur[k];
        start[k][j + 1] = t;
        start[k][j + 2] = t + chains[k].transit_s[j / 2];
        cur[k] = j + 2;
    }
    Some(start)
}
