//! Local search over assignments and orders, each candidate timed by the decoder.
//!
//! Moves, tried hole by hole with first improvement until a pass finds nothing:
//! - **or-opt**: a run of 1 to `segment_max` holes moves next to (before or after) one of the
//!   first hole's nearest neighbours, on the same boom or on the other one (which moves holes
//!   between booms);
//! - **swap**: a hole and a near neighbour on the other boom trade places;
//! - **2-opt**: reversing the run between a hole and a near neighbour on the same boom.
//!
//! Neighbours are the `neighbours` holes with the shortest round-trip move on the target
//! boom. A candidate is decoded only if its work change ([`super::delta`]) can help: it must
//! shorten a boom, or shift work off the critical boom without making the other one longer
//! than the makespan. The objective is [`Decoded::better_than`].

use super::decode::{Decoded, Decoder};
use super::delta::{insertion_s, removal_s, replacement_s, reversal_s};
use super::model::{BOOMS, Problem};

const EPS_S: f64 = 1e-9;
const UNPLACED: (usize, usize) = (usize::MAX, usize::MAX);

/// What the search did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SearchStats {
    /// Passes over the holes.
    pub passes: usize,
    /// Candidates decoded.
    pub evaluations: usize,
    /// Moves accepted.
    pub accepted: usize,
}

/// Nearest holes of each hole on each boom, by round-trip move time.
pub fn near_lists(p: &Problem, count: usize) -> [Vec<Vec<usize>>; BOOMS] {
    std::array::from_fn(|k| {
        (0..p.n)
            .map(|h| {
                if !p.reaches(k, h) {
                    return Vec::new();
                }
                let round = |j: usize| p.move_s[k][h * p.n + j] + p.move_s[k][j * p.n + h];
                let mut js: Vec<usize> = (0..p.n).filter(|&j| j != h && p.reaches(k, j)).collect();
                let c = count.min(js.len());
                if c < js.len() {
                    js.select_nth_unstable_by(c, |&a, &b| round(a).total_cmp(&round(b)));
                    js.truncate(c);
                }
                js.sort_by(|&a, &b| round(a).total_cmp(&round(b)));
                js
            })
            .collect()
    })
}

struct Search<'a> {
    p: &'a Problem,
    orders: [Vec<usize>; BOOMS],
    pos: Vec<(usize, usize)>,
    near: [Vec<Vec<usize>>; BOOMS],
    dec: Decoder,
    cost: Decoded,
    segment_max: usize,
    stats: SearchStats,
}

/// Improves `orders` in place and returns their decoded cost.
pub fn improve(
    p: &Problem,
    orders: &mut [Vec<usize>; BOOMS],
    neighbours: usize,
    segment_max: usize,
    max_passes: usize,
) -> (Decoded, SearchStats) {
    let mut dec = Decoder::new(p);
    let cost = dec.run(p, orders);
    let mut s = Search {
        p,
        orders: std::mem::take(orders),
        pos: vec![UNPLACED; p.n],
        near: near_lists(p, neighbours),
        dec,
        cost,
        segment_max: segment_max.max(1),
        stats: SearchStats::default(),
    };
    s.reindex();
    for _ in 0..max_passes {
        s.stats.passes += 1;
        let before = s.stats.accepted;
        for h in 0..p.n {
            if s.pos[h] != UNPLACED && s.improve_hole(h) {
                s.stats.accepted += 1;
            }
        }
        if s.stats.accepted == before {
            break;
        }
    }
    *orders = s.orders;
    (s.cost, s.stats)
}

impl Search<'_> {
    fn reindex(&mut self) {
        for (k, order) in self.orders.iter().enumerate() {
            for (i, &h) in order.iter().enumerate() {
                self.pos[h] = (k, i);
            }
        }
    }

    /// Decodes the current orders and keeps them if better.
    fn accept_if_better(&mut self) -> bool {
        self.stats.evaluations += 1;
        match self.dec.try_run(self.p, &self.orders, &self.cost) {
            Some(c) if c.better_than(&self.cost) => {
                self.dec.keep(&self.orders);
                self.cost = c;
                self.reindex();
                true
            }
            _ => false,
        }
    }

    fn improve_hole(&mut self, h: usize) -> bool {
        let (k, i) = self.pos[h];
        for len in 1..=self.segment_max {
            if i + len > self.orders[k].len() {
                break;
            }
            if self.try_relocate(k, i, len) {
                return true;
            }
        }
        self.try_swap(h) || self.try_two_opt(h)
    }

    /// Whether taking work out of boom `from` (`removal`, ≤ 0 usually) and putting it on `to`
    /// (`insertion`) is worth decoding.
    fn worth_moving(&self, from: usize, to: usize, removal: f64, insertion: f64) -> bool {
        let f = self.cost.finish_s;
        let ms = self.cost.makespan_s;
        if from == to {
            return removal + insertion < -EPS_S;
        }
        let critical = f[from] >= ms - EPS_S;
        f[to] + insertion < ms - EPS_S && (critical || removal + insertion < -EPS_S)
    }

    fn try_relocate(&mut self, k: usize, i: usize, len: usize) -> bool {
        let p = self.p;
        let seg: Vec<usize> = self.orders[k][i..i + len].to_vec();
        let removal = removal_s(p, k, &self.orders[k], i, len);
        for kk in 0..BOOMS {
            if !seg.iter().all(|&h| p.reaches(kk, h)) {
                continue;
            }
            // Index `r` of boom kk's order once the segment is out.
            let removed = |orders: &[Vec<usize>; BOOMS], r: usize| -> Option<usize> {
                if kk == k && r >= i {
                    orders[kk].get(r + len).copied()
                } else {
                    orders[kk].get(r).copied()
                }
            };
            let mut anchors: Vec<(usize, Option<usize>, Option<usize>)> = Vec::new();
            if self.orders[kk].is_empty() {
                anchors.push((0, None, None));
            }
            for &g in &self.near[kk][seg[0]] {
                let (kg, jg) = self.pos[g];
                if kg != kk || seg.contains(&g) {
                    continue;
                }
                let jr = if kk == k && jg > i { jg - len } else { jg };
                let prev = jr.checked_sub(1).and_then(|r| removed(&self.orders, r));
                anchors.push((jr, prev, Some(g)));
                anchors.push((jr + 1, Some(g), removed(&self.orders, jr + 1)));
            }
            for (at, a, b) in anchors {
                let insertion = insertion_s(p, kk, &seg, a, b);
                if !self.worth_moving(k, kk, removal, insertion) {
                    continue;
                }
                self.orders[k].drain(i..i + len);
                self.orders[kk].splice(at..at, seg.iter().copied());
                if self.accept_if_better() {
                    return true;
                }
                self.orders[kk].drain(at..at + len);
                self.orders[k].splice(i..i, seg.iter().copied());
            }
        }
        false
    }

    fn try_swap(&mut self, h: usize) -> bool {
        let p = self.p;
        let (k, i) = self.pos[h];
        let kk = 1 - k;
        if !p.reaches(kk, h) {
            return false;
        }
        for t in 0..self.near[kk][h].len() {
            let g = self.near[kk][h][t];
            let (kg, j) = self.pos[g];
            if kg != kk || !p.reaches(k, g) {
                continue;
            }
            let dk = replacement_s(p, k, &self.orders[k], i, g);
            let dkk = replacement_s(p, kk, &self.orders[kk], j, h);
            let f = self.cost.finish_s;
            let worst = (f[k] + dk).max(f[kk] + dkk);
            let ms = self.cost.makespan_s;
            if !(worst < ms - EPS_S || (worst <= ms + EPS_S && dk + dkk < -EPS_S)) {
                continue;
            }
            self.orders[k][i] = g;
            self.orders[kk][j] = h;
            if self.accept_if_better() {
                return true;
            }
            self.orders[k][i] = h;
            self.orders[kk][j] = g;
        }
        false
    }

    fn try_two_opt(&mut self, h: usize) -> bool {
        let p = self.p;
        let (k, i) = self.pos[h];
        for t in 0..self.near[k][h].len() {
            let g = self.near[k][h][t];
            let (kg, j) = self.pos[g];
            if kg != k {
                continue;
            }
            let (l, r) = if j > i + 1 {
                (i + 1, j)
            } else if j + 1 < i {
                (j + 1, i)
            } else {
                continue;
            };
            if reversal_s(p, k, &self.orders[k], l, r) >= -EPS_S {
                continue;
            }
            self.orders[k][l..=r].reverse();
            if self.accept_if_better() {
                return true;
            }
            self.orders[k][l..=r].reverse();
        }
        false
    }
}
