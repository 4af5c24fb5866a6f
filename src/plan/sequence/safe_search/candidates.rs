//! The safe-timeline search's moves: the candidate orders of one hole (relocations of the
//! runs it starts, swaps with the other boom, 2-opt on its own), each once.
//!
//! The search takes the first candidate that improves, so most of a hole's candidates are
//! never timed. [`Candidates`] therefore lists the moves as small descriptions first and
//! builds a candidate's orders only when the search asks for it; a duplicate (of the current
//! orders, or of an earlier candidate, found by hash and then compared) is skipped as it is
//! built. The order is fixed: relocations by run length, target boom and position, then
//! swaps, then 2-opt.

use super::super::model::{BOOMS, Problem};

/// A hash of `orders` (FNV-1a over the holes, each boom's ended by a marker).
fn orders_hash(orders: &[Vec<usize>; BOOMS]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for order in orders {
        for &x in order.iter().chain(std::iter::once(&usize::MAX)) {
            h = (h ^ x as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// Where hole `h` is: (boom, position), if scheduled.
fn locate(orders: &[Vec<usize>; BOOMS], h: usize) -> Option<(usize, usize)> {
    (0..BOOMS).find_map(|k| orders[k].iter().position(|&x| x == h).map(|i| (k, i)))
}

/// Which of a hole's moves to list: relocations of the runs of `runs.0` to `runs.1` holes
/// (inclusive), and, when `others`, the swaps and 2-opt moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Level {
    /// Shortest and longest run relocated.
    pub runs: (usize, usize),
    /// Whether swaps and 2-opt moves are listed.
    pub others: bool,
}

impl Level {
    /// The search's level `depth`: 1 is the single-hole relocations, the swaps and the
    /// 2-opt moves; L > 1 the relocations of runs of L holes.
    pub(super) fn at(depth: usize) -> Level {
        Level {
            runs: (depth, depth),
            others: depth == 1,
        }
    }

    /// Every move: runs of 1 to `segment_max` holes (at least 1), swaps and 2-opt.
    #[cfg(test)]
    pub(super) fn all(segment_max: usize) -> Level {
        Level {
            runs: (1, segment_max.max(1)),
            others: true,
        }
    }
}

/// One move of the hole at (boom k, position i).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Move {
    /// The run of `len` holes from i goes to position `at` of boom `t`'s order without it,
    /// reversed or not.
    Relocate {
        len: usize,
        t: usize,
        at: usize,
        reversed: bool,
    },
    /// The hole trades places with the hole at position j of the other boom.
    Swap { j: usize },
    /// Positions l..=r of boom k are reversed.
    TwoOpt { l: usize, r: usize },
}

/// The candidate orders of one hole, built one at a time in a fixed order, without
/// duplicates of the current orders or of each other.
pub(super) struct Candidates<'a> {
    orders: &'a [Vec<usize>; BOOMS],
    /// The hole's boom and position.
    k: usize,
    i: usize,
    moves: Vec<Move>,
    next: usize,
    /// Hashes and moves of the candidates given so far.
    given: Vec<(u64, Move)>,
}

impl<'a> Candidates<'a> {
    /// The candidates of hole `h` in `orders`: none if it is not scheduled.
    pub(super) fn new(
        p: &Problem,
        orders: &'a [Vec<usize>; BOOMS],
        near: &[Vec<Vec<usize>>; BOOMS],
        h: usize,
        level: Level,
    ) -> Candidates<'a> {
        let (k, i, moves) = match locate(orders, h) {
            Some((k, i)) => (k, i, moves_of(p, orders, near, h, k, i, level)),
            None => (0, 0, Vec::new()),
        };
        Candidates {
            orders,
            k,
            i,
            moves,
            next: 0,
            given: Vec::new(),
        }
    }

    /// The orders after `mv`.
    fn build(&self, mv: Move) -> [Vec<usize>; BOOMS] {
        let (k, i) = (self.k, self.i);
        let mut c = self.orders.clone();
        match mv {
            Move::Relocate {
                len,
                t,
                at,
                reversed,
            } => {
                let mut run: Vec<usize> = c[k].drain(i..i + len).collect();
                if reversed {
                    run.reverse();
                }
                c[t].splice(at..at, run);
            }
            Move::Swap { j } => {
                let o = 1 - k;
                let (a, b) = (c[k][i], c[o][j]);
                c[k][i] = b;
                c[o][j] = a;
            }
            Move::TwoOpt { l, r } => c[k][l..=r].reverse(),
        }
        c
    }
}

impl Iterator for Candidates<'_> {
    type Item = [Vec<usize>; BOOMS];

    fn next(&mut self) -> Option<Self::Item> {
        while let Some(&mv) = self.moves.get(self.next) {
            self.next += 1;
            let c = self.build(mv);
            if c == *self.orders {
                continue;
            }
            let hash = orders_hash(&c);
            let seen = self
                .given
                .iter()
                .any(|&(g, earlier)| g == hash && self.build(earlier) == c);
            if !seen {
                self.given.push((hash, mv));
                return Some(c);
            }
        }
        None
    }
}

/// Every move of hole `h` at (boom `k`, position `i`), duplicates included.
fn moves_of(
    p: &Problem,
    orders: &[Vec<usize>; BOOMS],
    near: &[Vec<Vec<usize>>; BOOMS],
    h: usize,
    k: usize,
    i: usize,
    level: Level,
) -> Vec<Move> {
    let mut out = Vec::new();
    // Relocations of the runs of the level's lengths that start at h.
    for len in level.runs.0.max(1)..=level.runs.1 {
        if i + len > orders[k].len() {
            break;
        }
        let run = &orders[k][i..i + len];
        for t in 0..BOOMS {
            if !run.iter().all(|&x| p.reaches(t, x)) {
                continue;
            }
            // Boom t's order without the run: its length, and where hole g is in it.
            let without_len = orders[t].len() - if t == k { len } else { 0 };
            let position = |g: usize| {
                let j = orders[t].iter().position(|&x| x == g)?;
                match t == k {
                    true if (i..i + len).contains(&j) => None,
                    true if j >= i + len => Some(j - len),
                    _ => Some(j),
                }
            };
            let mut positions = vec![0, without_len];
            for &g in &near[t][h] {
                if let Some(j) = position(g) {
                    positions.extend([j, j + 1]);
                }
            }
            for at in positions {
                for reversed in [false, true] {
                    if reversed && len == 1 {
                        continue;
                    }
                    out.push(Move::Relocate {
                        len,
                        t,
                        at,
                        reversed,
                    });
                }
            }
        }
    }
    if !level.others {
        return out;
    }
    // Swaps with the other boom.
    let o = 1 - k;
    if p.reaches(o, h) {
        for &g in &near[o][h] {
            if let Some(j) = orders[o].iter().position(|&x| x == g)
                && p.reaches(k, g)
            {
                out.push(Move::Swap { j });
            }
        }
    }
    // 2-opt on the same boom.
    for &g in &near[k][h] {
        if let Some(j) = orders[k].iter().position(|&x| x == g) {
            out.push(Move::TwoOpt {
                l: i.min(j),
                r: i.max(j),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::sequence::model::uniform_instance;
    use crate::plan::sequence::search::near_lists;
    use proptest::prelude::*;

    /// The candidates built all at once, as the search did before building them lazily:
    /// the reference.
    fn eager(
        p: &Problem,
        orders: &[Vec<usize>; BOOMS],
        near: &[Vec<Vec<usize>>; BOOMS],
        h: usize,
        segment_max: usize,
    ) -> Vec<[Vec<usize>; BOOMS]> {
        let Some((k, i)) = locate(orders, h) else {
            return Vec::new();
        };
        let mut out: Vec<[Vec<usize>; BOOMS]> = Vec::new();
        let push = |c: [Vec<usize>; BOOMS], out: &mut Vec<[Vec<usize>; BOOMS]>| {
            if c != *orders && !out.contains(&c) {
                out.push(c);
            }
        };
        for len in 1..=segment_max.max(1) {
            if i + len > orders[k].len() {
                break;
            }
            let run: Vec<usize> = orders[k][i..i + len].to_vec();
            let mut without = orders.clone();
            without[k].drain(i..i + len);
            for t in 0..BOOMS {
                if !run.iter().all(|&x| p.reaches(t, x)) {
                    continue;
                }
                let mut positions = vec![0, without[t].len()];
                for &g in &near[t][h] {
                    if let Some(j) = without[t].iter().position(|&x| x == g) {
                        positions.extend([j, j + 1]);
                    }
                }
                for at in positions {
                    for reversed in [false, true] {
                        if reversed && len == 1 {
                            continue;
                        }
                        let mut c = without.clone();
                        let mut r = run.clone();
                        if reversed {
                            r.reverse();
                        }
                        c[t].splice(at..at, r);
                        push(c, &mut out);
                    }
                }
            }
        }
        let o = 1 - k;
        if p.reaches(o, h) {
            for &g in &near[o][h] {
                if let Some(j) = orders[o].iter().position(|&x| x == g)
                    && p.reaches(k, g)
                {
                    let mut c = orders.clone();
                    c[k][i] = g;
                    c[o][j] = h;
                    push(c, &mut out);
                }
            }
        }
        for &g in &near[k][h] {
            if let Some(j) = orders[k].iter().position(|&x| x == g) {
                let (l, r) = (i.min(j), i.max(j));
                let mut c = orders.clone();
                c[k][l..=r].reverse();
                push(c, &mut out);
            }
        }
        out
    }

    proptest! {
        /// The lazy candidates are the eager ones, in the same order, on random rounds
        /// (some holes on one boom only, so that reach prunes moves) and orders.
        #[test]
        fn lazy_candidates_are_the_eager_ones(
            n in 1usize..12,
            seed in any::<u64>(),
            neighbours in 0usize..6,
            segment_max in 0usize..5,
        ) {
            let unit = |x: usize, y: usize| crate::plan::sequence::grid::tests::unit(seed, x, y);
            let mut inst = uniform_instance((0..n).map(|h| 1.0 + 9.0 * unit(0, h)).collect(), Vec::new());
            for (h, hole) in inst.holes.iter_mut().enumerate() {
                for (k, d) in hole.drill_s.iter_mut().enumerate() {
                    if unit(1 + k, h) < 0.2 {
                        *d = None;
                    }
                }
            }
            for (k, moves) in inst.moves.iter_mut().enumerate() {
                for (a, row) in moves.between_s.iter_mut().enumerate() {
                    for (b, m) in row.iter_mut().enumerate() {
                        *m = if a == b { 0.0 } else { 1.0 + 9.0 * unit(3 + k, a * n + b) };
                    }
                }
            }
            let p = Problem::new(&inst).expect("valid");
            // Each hole some boom reaches goes to a boom that reaches it, in shuffled order.
            let mut orders: [Vec<usize>; BOOMS] = [Vec::new(), Vec::new()];
            let mut holes: Vec<usize> = (0..n).collect();
            holes.sort_by(|&a, &b| unit(5, a).total_cmp(&unit(5, b)));
            for h in holes {
                let k = usize::from(unit(6, h) < 0.5);
                if p.reaches(k, h) {
                    orders[k].push(h);
                } else if p.reaches(1 - k, h) {
                    orders[1 - k].push(h);
                }
            }
            let near = near_lists(&p, neighbours);
            for h in 0..n {
                let lazy: Vec<_> = Candidates::new(&p, &orders, &near, h, Level::all(segment_max)).collect();
                prop_assert_eq!(lazy, eager(&p, &orders, &near, h, segment_max), "hole {}", h);
            }
        }
    }
}
