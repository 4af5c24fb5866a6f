//! The progress grid of two chains (see [`super::events`]): cell (a, b) is the left boom at
//! activity a while the right boom is at activity b. [`ConflictTable`] marks the cells whose
//! two activities may not overlap, [`Finishable`] the standing cells (both booms at a park or
//! a stay) from which the round can still be finished one step at a time. [`Cells`] is a grid
//! asked cell by cell (a table, or a cache that answers on demand), and [`LazyFinishable`]
//! finds finishability for just the cells asked, with the same answers.
//!
//! A cell is marked *hard* (always kept apart) or *park* (one of the two is a park, kept
//! apart only when the table enforces parks), so one table serves both policies of the
//! timeline: parks enforced when the round can be finished that way, else reported.

use super::events::{Activity, ActivityConflict, BoomChain};
use super::model::BOOMS;

const FREE: u8 = 0;
/// 1, what [`ConflictTable::from_rows`] callers write.
const HARD: u8 = 1;
const PARK: u8 = 2;

/// Conflicts as a lookup table, left activity × right activity.
#[derive(Debug, Clone)]
pub struct ConflictTable {
    cols: usize,
    cells: Vec<u8>,
    /// Whether conflicts with a park count.
    pub enforce_parks: bool,
}

impl ConflictTable {
    /// The table of `conflicts` (all hard) between chains with these activity counts.
    pub fn new(activities: [usize; BOOMS], conflicts: &[ActivityConflict]) -> ConflictTable {
        let mut cells = vec![FREE; activities[0] * activities[1]];
        for c in conflicts {
            if c.left < activities[0] && c.right < activities[1] {
                cells[c.left * activities[1] + c.right] = HARD;
            }
        }
        ConflictTable {
            cols: activities[1],
            cells,
            enforce_parks: true,
        }
    }

    /// The table of `chains` with `clash(a, b)` for every cell; cells where either activity
    /// is a park are park cells.
    pub fn from_fn(
        chains: &[BoomChain; BOOMS],
        mut clash: impl FnMut(usize, usize) -> bool,
    ) -> ConflictTable {
        let acts = [chains[0].activities(), chains[1].activities()];
        let mut cells = vec![FREE; acts[0] * acts[1]];
        for a in 0..acts[0] {
            let park_a = matches!(chains[0].activity(a), Activity::Park);
            for b in 0..acts[1] {
                if clash(a, b) {
                    let park = park_a || matches!(chains[1].activity(b), Activity::Park);
                    cells[a * acts[1] + b] = if park { PARK } else { HARD };
                }
            }
        }
        ConflictTable {
            cols: acts[1],
            cells,
            enforce_parks: true,
        }
    }

    /// The table of `chains` filled row by row: `fill(a, row)` sets `row[b]` to 1 where left
    /// activity a clashes with right activity b (the row comes zeroed); cells where either
    /// activity is a park become park cells. The same table as [`Self::from_fn`], for
    /// callers that can fill a row faster than cell by cell.
    pub fn from_rows(
        chains: &[BoomChain; BOOMS],
        mut fill: impl FnMut(usize, &mut [u8]),
    ) -> ConflictTable {
        let acts = [chains[0].activities(), chains[1].activities()];
        let (rows, cols) = (acts[0], acts[1]);
        let mut cells = vec![FREE; rows * cols];
        for (a, row) in cells.chunks_mut(cols.max(1)).enumerate().take(rows) {
            fill(a, row);
            // 1 is HARD; what touches a park is a park cell.
            let park = |c: &mut u8| {
                if *c != FREE {
                    *c = PARK;
                }
            };
            if a == 0 || a + 1 == rows {
                row.iter_mut().for_each(park);
            } else {
                row.first_mut().map(park);
                row.last_mut().map(park);
            }
        }
        ConflictTable {
            cols,
            cells,
            enforce_parks: true,
        }
    }

    /// Whether activity `a` of boom `k` conflicts with activity `b` of the other boom.
    pub fn clash(&self, k: usize, a: usize, b: usize) -> bool {
        let (l, r) = if k == 0 { (a, b) } else { (b, a) };
        match self.cells[l * self.cols + r] {
            FREE => false,
            PARK => self.enforce_parks,
            _ => true,
        }
    }

    /// The hard conflicts and the park conflicts, as lists.
    pub fn conflicts(&self) -> (Vec<ActivityConflict>, Vec<ActivityConflict>) {
        let (mut hard, mut park) = (Vec::new(), Vec::new());
        for (i, &c) in self.cells.iter().enumerate() {
            let ac = ActivityConflict {
                left: i / self.cols,
                right: i % self.cols,
            };
            match c {
                HARD => hard.push(ac),
                PARK => park.push(ac),
                _ => {}
            }
        }
        (hard, park)
    }
}

/// Cells of a progress grid asked one at a time, so that a caller can answer them lazily
/// (and cache what it computes) rather than fill a whole table.
pub trait Cells {
    /// Whether left activity `a` and right activity `b` may not overlap; a cell where either
    /// is a park counts only when `enforce_parks`.
    fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool;

    /// Whether the round can be finished from standing cell (ia, ib) (the booms at
    /// activities 2ia and 2ib), with parks counting when `enforce_parks`, if the grid knows
    /// it without a search (say, from another grid that shares that corner of this one);
    /// [`LazyFinishable`] then takes it as the answer. By default it does not.
    fn known_finishable(&mut self, _ia: usize, _ib: usize, _enforce_parks: bool) -> Option<bool> {
        None
    }

    /// What cell (a, b) is: [`CellKind::Free`], [`CellKind::Park`] (a conflict only when
    /// the parks count) or [`CellKind::Hard`]. By default from [`Self::clash`] asked both
    /// ways; an implementation may answer it in one lookup.
    fn kind(&mut self, a: usize, b: usize) -> CellKind {
        if self.clash(a, b, false) {
            CellKind::Hard
        } else if self.clash(a, b, true) {
            CellKind::Park
        } else {
            CellKind::Free
        }
    }
}

/// What a cell of the progress grid is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellKind {
    /// The two activities may overlap.
    Free,
    /// They may not when the parks count (one of them is a park).
    Park,
    /// They may never.
    Hard,
}

impl Cells for &ConflictTable {
    fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool {
        match self.cells[a * self.cols + b] {
            FREE => false,
            PARK => enforce_parks,
            _ => true,
        }
    }

    fn kind(&mut self, a: usize, b: usize) -> CellKind {
        match self.cells[a * self.cols + b] {
            FREE => CellKind::Free,
            PARK => CellKind::Park,
            _ => CellKind::Hard,
        }
    }
}

/// [`Finishable`] computed on demand: a cell's answer is found by a depth-first search
/// through the same recurrence and kept, so a walk that stays on finishable ground asks for
/// about as many cells as it takes steps rather than the whole grid.
///
/// The search keeps on its stack only cells whose configurations do not clash, each reached
/// from the one below by an unblocked step. So when it meets a cell known to be finishable,
/// every cell on the stack is finishable too, and it marks them all at once.
#[derive(Debug, Clone)]
pub struct LazyFinishable {
    /// Standing cells per boom (holes + 2).
    n: [usize; BOOMS],
    /// Per standing cell: 0 unknown, 1 finishable, 2 not.
    memo: Vec<u8>,
    /// Whether park cells count.
    pub enforce_parks: bool,
    /// The search's path: (ia, ib, steps tried so far).
    stack: Vec<(u32, u32, u8)>,
}

const UNSEEN: u8 = 0;
const YES: u8 = 1;
const NO: u8 = 2;

impl LazyFinishable {
    /// For chains whose last activities are `last`.
    pub fn new(last: [usize; BOOMS], enforce_parks: bool) -> LazyFinishable {
        let n = [last[0] / 2 + 1, last[1] / 2 + 1];
        LazyFinishable {
            n,
            memo: vec![UNSEEN; n[0] * n[1]],
            enforce_parks,
            // A search goes one step at a time, so it is never deeper than a path.
            stack: Vec::with_capacity(n[0] + n[1]),
        }
    }

    /// Forgets every answer, for chains whose last activities are `last`: the same as
    /// [`Self::new`], keeping the buffers.
    pub fn reset(&mut self, last: [usize; BOOMS], enforce_parks: bool) {
        self.n = [last[0] / 2 + 1, last[1] / 2 + 1];
        self.memo.clear();
        self.memo.resize(self.n[0] * self.n[1], UNSEEN);
        self.enforce_parks = enforce_parks;
        self.stack.clear();
    }

    /// The answer for standing cell (ia, ib) where it needs no search, kept: what `cells`
    /// knows; else not finishable if its configurations clash, finishable if it is the
    /// final cell; else unseen.
    fn standing(&mut self, cells: &mut impl Cells, ia: usize, ib: usize) -> u8 {
        let [na, nb] = self.n;
        let v = if let Some(known) = cells.known_finishable(ia, ib, self.enforce_parks) {
            if known { YES } else { NO }
        } else if cells.clash(2 * ia, 2 * ib, self.enforce_parks) {
            NO
        } else if ia + 1 == na && ib + 1 == nb {
            YES
        } else {
            return UNSEEN;
        };
        self.memo[ia * nb + ib] = v;
        v
    }

    /// Whether the round can be finished from activities `cur` (both even), if already
    /// found; no search.
    pub fn known(&self, cur: [usize; BOOMS]) -> Option<bool> {
        match self.memo[(cur[0] / 2) * self.n[1] + cur[1] / 2] {
            UNSEEN => None,
            v => Some(v == YES),
        }
    }

    /// Whether the round can be finished from the start (both booms at park): [`Self::at`]
    /// of [0, 0], but first ruling out a *cut*, a step of one boom (its transit and the
    /// stay or park it leads to) blocked wherever the other boom stands. Every way to finish
    /// takes each step of each boom once, with the other standing somewhere, so a cut leaves
    /// none; proving that by search would visit every cell reachable from the start.
    pub fn at_start(&mut self, cells: &mut impl Cells) -> bool {
        let [na, nb] = self.n;
        let enforce = self.enforce_parks;
        let left_cut = (0..na - 1).any(|i| {
            (0..nb).all(|ib| {
                cells.clash(2 * i + 1, 2 * ib, enforce) || cells.clash(2 * i + 2, 2 * ib, enforce)
            })
        });
        let cut = left_cut
            || (0..nb - 1).any(|j| {
                (0..na).all(|ia| {
                    cells.clash(2 * ia, 2 * j + 1, enforce)
                        || cells.clash(2 * ia, 2 * j + 2, enforce)
                })
            });
        if cut {
            self.mark_dead([0, 0]);
            return false;
        }
        self.at(cells, [0, 0])
    }

    /// Records that the round cannot be finished from activities `cur` (both even).
    fn mark_dead(&mut self, cur: [usize; BOOMS]) {
        self.memo[(cur[0] / 2) * self.n[1] + cur[1] / 2] = NO;
    }

    /// Whether the round can be finished with the booms standing at activities `cur`
    /// (both even), asking `cells` for what it needs.
    pub fn at(&mut self, cells: &mut impl Cells, cur: [usize; BOOMS]) -> bool {
        let [na, nb] = self.n;
        let enforce = self.enforce_parks;
        let (ra, rb) = (cur[0] / 2, cur[1] / 2);
        match self.memo[ra * nb + rb] {
            UNSEEN => {}
            v => return v == YES,
        }
        match self.standing(cells, ra, rb) {
            UNSEEN => {}
            v => return v == YES,
        }
        self.stack.clear();
        self.stack.push((ra as u32, rb as u32, 0));
        while let Some(top) = self.stack.last_mut() {
            let (ia, ib) = (top.0 as usize, top.1 as usize);
            let tried = top.2;
            if tried == 2 {
                self.memo[ia * nb + ib] = NO;
                self.stack.pop();
                continue;
            }
            top.2 += 1;
            // First the boom that is behind in its round: paths near the diagonal are the
            // likely ones, and the walk's own path runs there.
            let left = (tried == 0) == (ia * nb <= ib * na);
            let (a, b) = (2 * ia, 2 * ib);
            let (x, y) = if left {
                if ia + 1 == na || cells.clash(a + 1, b, enforce) {
                    continue;
                }
                (ia + 1, ib)
            } else {
                if ib + 1 == nb || cells.clash(a, b + 1, enforce) {
                    continue;
                }
                (ia, ib + 1)
            };
            let v = match self.memo[x * nb + y] {
                UNSEEN => self.standing(cells, x, y),
                v => v,
            };
            match v {
                YES => {
                    for &(pa, pb, _) in &self.stack {
                        self.memo[pa as usize * nb + pb as usize] = YES;
                    }
                    self.stack.clear();
                }
                NO => {}
                _ => self.stack.push((x as u32, y as u32, 0)),
            }
        }
        self.memo[ra * nb + rb] == YES
    }
}

/// Which standing cells of the progress grid the round can be finished from.
#[derive(Debug, Clone)]
pub struct Finishable {
    rows: usize,
    ok: Vec<bool>,
}

impl Finishable {
    /// One backward pass: a cell is finishable when its two configurations do not clash and
    /// it is the final cell, or an unblocked step of either boom (its transit and the stay
    /// it leads to, the other standing still) leads to a finishable cell. `last` is each
    /// chain's last activity.
    pub fn new(t: &ConflictTable, last: [usize; BOOMS]) -> Finishable {
        let (na, nb) = (last[0] / 2 + 1, last[1] / 2 + 1);
        let mut ok = vec![false; na * nb];
        for ia in (0..na).rev() {
            for ib in (0..nb).rev() {
                let (a, b) = (2 * ia, 2 * ib);
                if t.clash(0, a, b) {
                    continue;
                }
                let done = ia + 1 == na && ib + 1 == nb;
                let left = ia + 1 < na && !t.clash(0, a + 1, b) && ok[(ia + 1) * nb + ib];
                let right = ib + 1 < nb && !t.clash(1, b + 1, a) && ok[ia * nb + ib + 1];
                ok[ia * nb + ib] = done || left || right;
            }
        }
        Finishable { rows: nb, ok }
    }

    /// Whether the round can be finished with the booms standing at activities `cur`.
    pub fn at(&self, cur: [usize; BOOMS]) -> bool {
        self.ok[(cur[0] / 2) * self.rows + cur[1] / 2]
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A cheap deterministic hash of (seed, x, y) in [0, 1), for random grids.
    pub(crate) fn unit(seed: u64, x: usize, y: usize) -> f64 {
        let h = (seed ^ ((x as u64) << 32 | y as u64)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        (h >> 11) as f64 / (1u64 << 53) as f64
    }

    fn chain(holes: usize) -> BoomChain {
        BoomChain {
            drill_s: vec![10.0; holes],
            transit_s: vec![1.0; holes + 1],
        }
    }

    #[test]
    fn a_round_that_must_interleave_is_finishable() {
        // Two holes each; the left boom's park (start and end) clashes with the right's
        // second hole. Neither boom can do all its holes while the other stands at park,
        // yet right 1, left 1, right 2, right home, left 2, left home works.
        let chains = [chain(2), chain(2)];
        let t = ConflictTable::from_fn(&chains, |a, b| (a == 0 || a == 6) && b == 4);
        let f = Finishable::new(&t, [6, 6]);
        assert!(f.at([0, 0]));
        // With the left boom home, the right's second hole can never be drilled.
        assert!(!f.at([6, 2]));
        let mut lax = t.clone();
        lax.enforce_parks = false;
        assert!(Finishable::new(&lax, [6, 6]).at([6, 2]));
    }

    /// A table that knows the finishability of its corner from `from` on (standing cells),
    /// from `corner`: the backward pass's answers, or their negation when `lie`.
    struct Cornered<'t> {
        table: &'t ConflictTable,
        corner: &'t Finishable,
        from: [usize; BOOMS],
        lie: bool,
    }

    impl Cells for Cornered<'_> {
        fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool {
            Cells::clash(&mut self.table, a, b, enforce_parks)
        }

        fn known_finishable(&mut self, ia: usize, ib: usize, _: bool) -> Option<bool> {
            (ia >= self.from[0] && ib >= self.from[1])
                .then(|| self.corner.at([2 * ia, 2 * ib]) != self.lie)
        }
    }

    proptest::proptest! {
        #[test]
        fn lazy_finishable_agrees_with_the_backward_pass_and_takes_what_the_grid_knows(
            holes in (0usize..6, 0usize..6),
            density in 0.0f64..0.6,
            seed in 0u64..u64::MAX,
            enforce in proptest::bool::ANY,
            from in (0usize..8, 0usize..8),
        ) {
            let chains = [chain(holes.0), chain(holes.1)];
            // A cheap deterministic hash of the cell decides whether it clashes.
            let mut t = ConflictTable::from_fn(&chains, |a, b| unit(seed, a, b) < density);
            t.enforce_parks = enforce;
            let last = [chains[0].activities() - 1, chains[1].activities() - 1];
            let eager = Finishable::new(&t, last);
            // Asked in both orders, so that answers come from the memo and from searches.
            let (mut lazy, mut backwards) =
                (LazyFinishable::new(last, enforce), LazyFinishable::new(last, enforce));
            // From the start, with the cuts ruled out first.
            let mut start = LazyFinishable::new(last, enforce);
            proptest::prop_assert_eq!(start.at_start(&mut &t), eager.at([0, 0]));
            for a in (0..=last[0]).step_by(2) {
                for b in (0..=last[1]).step_by(2) {
                    proptest::prop_assert_eq!(lazy.at(&mut &t, [a, b]), eager.at([a, b]));
                    let (ra, rb) = (last[0] - a, last[1] - b);
                    proptest::prop_assert_eq!(backwards.at(&mut &t, [ra, rb]), eager.at([ra, rb]));
                }
            }
            // A grid that knows its corner from `from` on: its answers are taken there, true
            // or not, and a true corner changes no answer elsewhere.
            let from = [from.0, from.1];
            for lie in [false, true] {
                let mut cells = Cornered { table: &t, corner: &eager, from, lie };
                let mut lazy = LazyFinishable::new(last, enforce);
                for a in (0..=last[0]).step_by(2) {
                    for b in (0..=last[1]).step_by(2) {
                        let got = lazy.at(&mut cells, [a, b]);
                        if a / 2 >= from[0] && b / 2 >= from[1] {
                            proptest::prop_assert_eq!(got, eager.at([a, b]) != lie);
                        } else if !lie {
                            proptest::prop_assert_eq!(got, eager.at([a, b]));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn park_cells_count_only_when_enforced() {
        let chains = [chain(1), chain(1)];
        let mut t = ConflictTable::from_fn(&chains, |a, b| a == 0 && b == 2);
        assert!(t.clash(0, 0, 2));
        let (hard, park) = t.conflicts();
        assert!(hard.is_empty());
        assert_eq!(park, vec![ActivityConflict { left: 0, right: 2 }]);
        t.enforce_parks = false;
        assert!(!t.clash(1, 2, 0));
    }
}
