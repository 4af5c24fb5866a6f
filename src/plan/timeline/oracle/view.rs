//! A candidate's progress grid as the timeline search's walk asks it, cell by cell from the
//! oracle's cache ([`View`]), and the search's incumbent, whose grid shares a corner with
//! every candidate's ([`Incumbent`]): there a candidate takes the incumbent's answer to
//! whether the round can still be finished.

use super::super::super::sequence::grid::{CellKind, Cells, LazyFinishable};
use super::super::super::sequence::model::BOOMS;
use super::{ActivityClearance, CLASH, Spot, UNKNOWN};

/// The code of a spot (see [`super::Verdicts`]).
pub(super) fn code(spot: Spot) -> u32 {
    // Spots and move ids are below the table sizes, which are held in memory.
    match spot {
        Spot::Stand(s) => s as u32,
        Spot::Move(id) => id as u32 + 1,
        Spot::Unknown => 0,
    }
}

/// The code of every activity of two chains, from their spots.
pub(super) fn codes(spots: [Vec<Spot>; BOOMS]) -> [Vec<u32>; BOOMS] {
    spots.map(|sp| sp.into_iter().map(code).collect())
}

impl ActivityClearance<'_> {
    /// Whether spots `left` and `right` conflict, from what is known (unknown counts as
    /// clear): what [`Self::fill_row`] writes for one cell.
    pub(super) fn known_clash(&self, left: Spot, right: Spot) -> bool {
        let moving = |s: Spot| !matches!(s, Spot::Stand(_));
        self.clash_by_code(moving(left), code(left), moving(right), code(right))
    }

    /// [`Self::known_clash`] by the two activities' codes, and whether each is a move.
    #[inline]
    fn clash_by_code(&self, left_moves: bool, x: u32, right_moves: bool, y: u32) -> bool {
        let (x, y, w) = (x as usize, y as usize, self.n + 1);
        let cell = match (left_moves, right_moves) {
            (false, false) => self.stand_clash[x * w + y],
            (true, false) => self.verdicts.vs_stand[0][x * w + y],
            (false, true) => self.verdicts.vs_stand[1][y * w + x],
            (true, true) => {
                if x == 0 || y == 0 {
                    return false;
                }
                self.verdicts.vs_move[x - 1]
                    .get(y - 1)
                    .copied()
                    .unwrap_or(UNKNOWN)
            }
        };
        cell == CLASH
    }
}

/// The search's incumbent, for its candidates: they share a corner of its progress grid.
///
/// A candidate's orders end, on each boom, with the same holes as the incumbent's (at least
/// the final park). From the first stay of that common tail on, both booms' activities are
/// the incumbent's, so the cells of the corner where both booms are in their tails are the
/// incumbent's cells, all settled when it was timed exactly. So is every cell a walk from
/// there can reach, and whether the round can be finished from such a cell is the
/// incumbent's answer: found once, lazily, for all the candidates that meet it.
pub(super) struct Incumbent {
    pub(super) orders: [Vec<usize>; BOOMS],
    pub(super) codes: [Vec<u32>; BOOMS],
    pub(super) last: [usize; BOOMS],
    /// Finishability of its grid without parks counting and with (by `enforce as usize`).
    pub(super) finish: [LazyFinishable; 2],
}

impl Incumbent {
    /// Where the corner it shares with `orders` starts, as standing cells of `orders`'
    /// grid and of its own (a boom's standing cell i + 1 is its stay i; 0 and holes + 1 are
    /// its parks); `None` if a boom has no holes in either (a lone park is not a final
    /// park).
    pub(super) fn corner(&self, orders: &[Vec<usize>; BOOMS]) -> Option<[[usize; BOOMS]; 2]> {
        let mut from = [[0; BOOMS]; 2];
        for k in 0..BOOMS {
            let (cand, own) = (&orders[k], &self.orders[k]);
            if cand.is_empty() || own.is_empty() {
                return None;
            }
            let tail = cand
                .iter()
                .rev()
                .zip(own.iter().rev())
                .take_while(|(a, b)| a == b)
                .count();
            // The whole chain is shared only when the orders are the same; else from the
            // tail's first stay (the move into it may differ), or the final park.
            if tail < cand.len() || tail < own.len() {
                from[0][k] = cand.len() - tail + 1;
                from[1][k] = own.len() - tail + 1;
            }
        }
        Some(from)
    }
}

/// A candidate's view of the incumbent's corner.
pub(super) struct Corner<'v> {
    pub(super) incumbent: &'v mut Incumbent,
    /// Where the corner starts in the candidate's grid and in the incumbent's.
    pub(super) from: [[usize; BOOMS]; 2],
}

/// One candidate's progress grid, cell by cell from the cache.
pub(super) struct View<'v, 'a> {
    pub(super) oracle: &'v ActivityClearance<'a>,
    /// The code of every activity of each chain (see [`super::Verdicts`]).
    pub(super) codes: &'v [Vec<u32>; BOOMS],
    /// Each chain's last activity (a park, as the first).
    pub(super) last: [usize; BOOMS],
    /// The corner shared with the search's incumbent, if known.
    pub(super) corner: Option<Corner<'v>>,
}

impl Cells for View<'_, '_> {
    #[inline]
    fn clash(&mut self, a: usize, b: usize, enforce_parks: bool) -> bool {
        if !enforce_parks && (a == 0 || b == 0 || a == self.last[0] || b == self.last[1]) {
            return false;
        }
        let (x, y) = (self.codes[0][a], self.codes[1][b]);
        self.oracle.clash_by_code(a % 2 == 1, x, b % 2 == 1, y)
    }

    #[inline]
    fn kind(&mut self, a: usize, b: usize) -> CellKind {
        let park = a == 0 || b == 0 || a == self.last[0] || b == self.last[1];
        let (x, y) = (self.codes[0][a], self.codes[1][b]);
        match (
            self.oracle.clash_by_code(a % 2 == 1, x, b % 2 == 1, y),
            park,
        ) {
            (false, _) => CellKind::Free,
            (true, true) => CellKind::Park,
            (true, false) => CellKind::Hard,
        }
    }

    /// In the corner shared with the incumbent, the incumbent's answer.
    fn known_finishable(&mut self, ia: usize, ib: usize, enforce_parks: bool) -> Option<bool> {
        let corner = self.corner.as_mut()?;
        let [cand, own] = corner.from;
        if ia < cand[0] || ib < cand[1] {
            return None;
        }
        let Incumbent {
            codes,
            last,
            finish,
            ..
        } = &mut *corner.incumbent;
        let mut cells = View {
            oracle: self.oracle,
            codes,
            last: *last,
            corner: None,
        };
        let at = [2 * (ia - cand[0] + own[0]), 2 * (ib - cand[1] + own[1])];
        Some(finish[usize::from(enforce_parks)].at(&mut cells, at))
    }
}
