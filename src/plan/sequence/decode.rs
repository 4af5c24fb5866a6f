//! Fast schedule decoding for the search: given only the orders, merge the two booms in time
//! and orient each active conflict the way the merge meets it.
//!
//! At each step the next hole of each boom gets a tentative start: its boom is free and has
//! moved there, and every conflicting hole already placed on the other boom has ended. The
//! hole with the earlier tentative start (left on a tie) is placed. So every conflict is
//! oriented "placed first, drilled first", the placement order is a topological order of the
//! oriented DAG, and the start times are exactly that orientation's longest paths: a decoded
//! sequence is always feasible, and its timing equals [`super::longest_path`]'s.

use super::model::{BOOMS, Problem};

/// Makespan and per-boom finish of a decoded sequence, s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decoded {
    /// max of `finish_s`.
    pub makespan_s: f64,
    /// When each boom ends its last hole.
    pub finish_s: [f64; BOOMS],
}

impl Decoded {
    /// The search's objective, lexicographic: makespan first, then the sum of finishes (which
    /// rewards shortening the non-critical boom and breaks the makespan's plateaus).
    pub fn better_than(&self, other: &Decoded) -> bool {
        const EPS_S: f64 = 1e-9;
        let sum = |d: &Decoded| d.finish_s[0] + d.finish_s[1];
        self.makespan_s < other.makespan_s - EPS_S
            || (self.makespan_s <= other.makespan_s + EPS_S && sum(self) < sum(other) - EPS_S)
    }
}

/// Reusable buffers for decoding on one problem.
#[derive(Debug, Clone)]
pub struct Decoder {
    start_s: Vec<f64>,
    end_s: Vec<f64>,
    rank: Vec<usize>,
    boom: Vec<usize>,
    stamp: Vec<u32>,
    epoch: u32,
    /// Left hole × right hole: whether they conflict.
    pair: Vec<bool>,
}

impl Decoder {
    /// Buffers for the holes of `p`, and its conflicts as a table.
    pub fn new(p: &Problem) -> Decoder {
        let n = p.n;
        let mut pair = vec![false; n * n];
        for c in &p.conflicts {
            pair[c.left * n + c.right] = true;
        }
        Decoder {
            start_s: vec![f64::NAN; n],
            end_s: vec![0.0; n],
            rank: vec![0; n],
            boom: vec![0; n],
            stamp: vec![0; n],
            epoch: 0,
            pair,
        }
    }

    /// Decodes `orders` (each hole at most once, on a boom that reaches it); `p` is the
    /// problem the decoder was made for.
    pub fn run(&mut self, p: &Problem, orders: &[Vec<usize>; BOOMS]) -> Decoded {
        debug_assert_eq!(
            self.pair.len(),
            p.n * p.n,
            "a decoder is made for one problem"
        );
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.epoch = 1;
        }
        let mut next = [0usize; BOOMS];
        let mut prev: [Option<usize>; BOOMS] = [None, None];
        let mut free_s = [0.0f64; BOOMS];
        let mut placed = 0;
        // Each boom's next hole and its tentative start, kept up to date: a placement on the
        // other boom can only delay it, by the placed hole's end if the two conflict.
        let mut tentative: [Option<(usize, f64)>; BOOMS] = std::array::from_fn(|k| {
            orders[k]
                .first()
                .map(|&h| (h, self.tentative_s(p, k, h, None, 0.0)))
        });
        loop {
            let mut best: Option<(usize, usize, f64)> = None;
            for (k, slot) in tentative.iter().enumerate() {
                if let Some((h, t)) = *slot
                    && best.is_none_or(|(_, _, bt)| t < bt)
                {
                    best = Some((k, h, t));
                }
            }
            let Some((k, h, t)) = best else { break };
            let end = t + p.drill_s[k][h];
            self.start_s[h] = t;
            self.end_s[h] = end;
            self.rank[h] = placed;
            self.boom[h] = k;
            self.stamp[h] = self.epoch;
            placed += 1;
            free_s[k] = end;
            prev[k] = Some(h);
            next[k] += 1;
            tentative[k] = orders[k]
                .get(next[k])
                .map(|&g| (g, self.tentative_s(p, k, g, prev[k], free_s[k])));
            let o = 1 - k;
            if let Some((g, to)) = &mut tentative[o] {
                let (l, r) = if o == 0 { (*g, h) } else { (h, *g) };
                if self.pair[l * p.n + r] {
                    *to = to.max(end);
                }
            }
        }
        Decoded {
            makespan_s: free_s[0].max(free_s[1]),
            finish_s: free_s,
        }
    }

    fn tentative_s(
        &self,
        p: &Problem,
        k: usize,
        h: usize,
        prev: Option<usize>,
        free_s: f64,
    ) -> f64 {
        let mut t = match prev {
            Some(u) => free_s + p.move_s[k][u * p.n + h],
            None => p.park_s[k][h],
        };
        let partners = if k == 0 {
            &p.as_left[h]
        } else {
            &p.as_right[h]
        };
        for &(j, _) in partners {
            if self.stamp[j] == self.epoch && self.boom[j] != k {
                t = t.max(self.end_s[j]);
            }
        }
        t
    }

    /// Start times of the last run, s (`NAN` or stale for holes it did not place).
    pub fn start_s(&self) -> &[f64] {
        &self.start_s
    }

    /// The orientation the last run chose, one entry per conflict (`true` for inactive ones).
    pub fn left_first(&self, p: &Problem) -> Vec<bool> {
        p.conflicts
            .iter()
            .map(|c| {
                let placed = |h: usize| self.stamp[h] == self.epoch;
                let active = c.left != c.right
                    && placed(c.left)
                    && placed(c.right)
                    && self.boom[c.left] == 0
                    && self.boom[c.right] == 1;
                !active || self.rank[c.left] < self.rank[c.right]
            })
            .collect()
    }
}
