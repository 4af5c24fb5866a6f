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
        let sum = |d: &Decoded| d.finish_s[0] + d.finish_s[1];
        earlier(self.makespan_s, sum(self), other.makespan_s, sum(other))
    }
}

/// The searches' comparison of finishes, lexicographic with a 1e-9 s tolerance: whether
/// (`makespan_s`, `sum_s`) beats (`than_makespan_s`, `than_sum_s`), the makespan first, then
/// the sum of the booms' finishes.
pub(crate) fn earlier(makespan_s: f64, sum_s: f64, than_makespan_s: f64, than_sum_s: f64) -> bool {
    const EPS_S: f64 = 1e-9;
    makespan_s < than_makespan_s - EPS_S
        || (makespan_s <= than_makespan_s + EPS_S && sum_s < than_sum_s - EPS_S)
}

/// One placement of a run.
#[derive(Debug, Clone, Copy)]
struct Step {
    boom: usize,
    hole: usize,
    start_s: f64,
    end_s: f64,
}

/// The run later runs resume from: its orders, its placements in order, and the step that
/// placed each boom's i-th hole.
#[derive(Debug, Clone, Default)]
struct Base {
    orders: [Vec<usize>; BOOMS],
    steps: Vec<Step>,
    step_of: [Vec<usize>; BOOMS],
}

impl Base {
    /// The first step at which a decode of `orders` can differ from this run: before it,
    /// each boom's next hole lies in the part of its order that `orders` shares, so every
    /// earlier step placed the same hole at the same time.
    fn resume_step(&self, orders: &[Vec<usize>; BOOMS]) -> usize {
        (0..BOOMS)
            .map(|k| {
                let shared = self.orders[k]
                    .iter()
                    .zip(&orders[k])
                    .take_while(|(a, b)| a == b)
                    .count();
                match shared.checked_sub(1) {
                    Some(i) => self.step_of[k][i] + 1,
                    None => 0,
                }
            })
            .min()
            .unwrap_or(0)
    }
}

/// Reusable buffers for decoding on one problem, and the last kept run (see
/// [`Decoder::try_run`]).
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
    /// The placements of the last run.
    steps: Vec<Step>,
    /// The holes the last run placed on each boom, in order (so their ends never decrease).
    placed_on: [Vec<usize>; BOOMS],
    base: Base,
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
            steps: Vec::with_capacity(n),
            placed_on: [Vec::with_capacity(n), Vec::with_capacity(n)],
            base: Base::default(),
        }
    }

    /// Decodes `orders` (each hole at most once, on a boom that reaches it) from the start,
    /// and keeps the run for [`Decoder::try_run`]; `p` is the problem the decoder was made
    /// for.
    pub fn run(&mut self, p: &Problem, orders: &[Vec<usize>; BOOMS]) -> Decoded {
        let decoded = self.decode_from(p, orders, 0, None);
        self.keep(orders);
        // Without an incumbent a decode is never cut short.
        decoded.unwrap_or(Decoded {
            makespan_s: f64::NAN,
            finish_s: [f64::NAN; BOOMS],
        })
    }

    /// Decodes `orders` like [`Decoder::run`], with two shortcuts that do not change the
    /// result:
    /// - it resumes the kept run at the first step where the two can differ (the booms'
    ///   orders agree up to there), instead of starting again;
    /// - it stops as soon as `orders` provably cannot be [`Decoded::better_than`]
    ///   `incumbent`, and returns `None`. The proof: a boom's finish is at least its
    ///   current end plus the moves and drilling still ahead of it in its order (waits
    ///   only add to that).
    ///
    /// The run is not kept unless [`Decoder::keep`] is called.
    pub fn try_run(
        &mut self,
        p: &Problem,
        orders: &[Vec<usize>; BOOMS],
        incumbent: &Decoded,
    ) -> Option<Decoded> {
        let resume = self.base.resume_step(orders);
        self.decode_from(p, orders, resume, Some(incumbent))
    }

    /// Keeps the last run, of `orders`, as the one [`Decoder::try_run`] resumes from.
    pub fn keep(&mut self, orders: &[Vec<usize>; BOOMS]) {
        debug_assert_eq!(
            self.steps.len(),
            orders[0].len() + orders[1].len(),
            "keep the orders of the last run, decoded to the end"
        );
        let base = &mut self.base;
        for k in 0..BOOMS {
            base.orders[k].clone_from(&orders[k]);
            base.step_of[k].clear();
        }
        base.steps.clone_from(&self.steps);
        for (i, st) in self.steps.iter().enumerate() {
            base.step_of[st.boom].push(i);
        }
    }

    /// The decode itself, from the kept run's state before step `resume`.
    fn decode_from(
        &mut self,
        p: &Problem,
        orders: &[Vec<usize>; BOOMS],
        resume: usize,
        incumbent: Option<&Decoded>,
    ) -> Option<Decoded> {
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
        self.steps.clear();
        self.placed_on.iter_mut().for_each(Vec::clear);
        for i in 0..resume.min(self.base.steps.len()) {
            let st = self.base.steps[i];
            self.place(st, i);
            next[st.boom] += 1;
            prev[st.boom] = Some(st.hole);
            free_s[st.boom] = st.end_s;
        }
        // Each boom's next hole and its tentative start, kept up to date: a placement on the
        // other boom can only delay it, by the placed hole's end if the two conflict.
        let mut tentative: [Option<(usize, f64)>; BOOMS] = std::array::from_fn(|k| {
            orders[k]
                .get(next[k])
                .map(|&h| (h, self.tentative_s(p, k, h, prev[k], free_s[k])))
        });
        // Work (moves and drilling) still ahead of each boom, s.
        let mut ahead_s: [f64; BOOMS] =
            std::array::from_fn(|k| own_work_s(p, k, prev[k], &orders[k][next[k]..]));
        loop {
            if let Some(inc) = incumbent
                && cannot_beat(free_s, ahead_s, inc)
            {
                return None;
            }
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
            ahead_s[k] -= arrival_s(p, k, prev[k], h) + p.drill_s[k][h];
            let step = Step {
                boom: k,
                hole: h,
                start_s: t,
                end_s: end,
            };
            self.place(step, self.steps.len());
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
        Some(Decoded {
            makespan_s: free_s[0].max(free_s[1]),
            finish_s: free_s,
        })
    }

    /// Records `st` as this run's placement number `rank`.
    fn place(&mut self, st: Step, rank: usize) {
        let h = st.hole;
        self.start_s[h] = st.start_s;
        self.end_s[h] = st.end_s;
        self.rank[h] = rank;
        self.boom[h] = st.boom;
        self.stamp[h] = self.epoch;
        self.steps.push(st);
        self.placed_on[st.boom].push(h);
    }

    fn tentative_s(
        &self,
        p: &Problem,
        k: usize,
        h: usize,
        prev: Option<usize>,
        free_s: f64,
    ) -> f64 {
        let mut t = free_s + arrival_s(p, k, prev, h);
        // The latest end among the other boom's placed holes that conflict with h: its ends
        // never decrease, so scan back from its last hole to the first conflicting one, and
        // stop early at one that ends by t.
        for &j in self.placed_on[1 - k].iter().rev() {
            let end = self.end_s[j];
            if end <= t {
                break;
            }
            let (l, r) = if k == 0 { (h, j) } else { (j, h) };
            if self.pair[l * p.n + r] {
                t = end;
                break;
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

/// Boom `k`'s move into `h`: from its previous hole, or from park (its start is then 0).
fn arrival_s(p: &Problem, k: usize, prev: Option<usize>, h: usize) -> f64 {
    match prev {
        Some(u) => p.move_s[k][u * p.n + h],
        None => p.park_s[k][h],
    }
}

/// Boom `k`'s moves and drilling along `order`, from `prev` (park if `None`), s.
fn own_work_s(p: &Problem, k: usize, mut prev: Option<usize>, order: &[usize]) -> f64 {
    let mut total = 0.0;
    for &h in order {
        total += arrival_s(p, k, prev, h) + p.drill_s[k][h];
        prev = Some(h);
    }
    total
}

/// Whether finishes of at least `free_s + ahead_s` per boom rule out beating `inc` (with
/// [`Decoded::better_than`]'s tolerance, and a further [`BOUND_SLACK_S`] for the rounding of
/// the running sums).
fn cannot_beat(free_s: [f64; BOOMS], ahead_s: [f64; BOOMS], inc: &Decoded) -> bool {
    let least = |k: usize| free_s[k] + ahead_s[k] - BOUND_SLACK_S;
    let inc_sum = inc.finish_s[0] + inc.finish_s[1];
    !earlier(
        least(0).max(least(1)),
        least(0) + least(1),
        inc.makespan_s,
        inc_sum,
    )
}

/// Allowance for the rounding of the work still ahead (a running difference of sums), s.
const BOUND_SLACK_S: f64 = 1e-6;
