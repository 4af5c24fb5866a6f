//! How far fixed orders are from keeping the parks apart: the fewest crossings of a park
//! conflict that finishing the round needs, on the progress grid of [`super::grid`].
//!
//! A round whose parks cannot be kept apart is refused, so a search among such orders needs
//! a measure that falls as the orders come nearer to it; the makespan does not. The
//! crossings do, and they are 0 exactly when the round can be finished on the progress grid
//! (one boom stepping at a time) with the parks counting ([`super::grid::Finishable`]); the
//! exact timing of a small round ([`super::safe_exact`]) may keep the parks apart where the
//! grid cannot.

use super::grid::{CellKind, Cells};
use super::model::BOOMS;

/// The fewest crossings of a park conflict on any way to finish the round from the start,
/// one step at a time as [`super::grid::Finishable`] takes them (`last` each chain's last activity):
/// each standing cell and each step's transit against where the other boom stands counts 1
/// if it conflicts only because a park counts, and may not conflict otherwise. `None` if
/// the round cannot be finished even with the parks not counting. 0 exactly when it can be
/// finished with them counting, so the count measures how far given orders are from
/// keeping the parks apart. One backward pass over every standing cell.
pub fn least_park_crossings(cells: &mut impl Cells, last: [usize; BOOMS]) -> Option<u32> {
    const NEVER: u32 = u32::MAX;
    let (na, nb) = (last[0] / 2 + 1, last[1] / 2 + 1);
    // What a cell or a step costs: 0 clear, 1 a park conflict, NEVER a hard one.
    let mut weight = |a: usize, b: usize| match cells.kind(a, b) {
        CellKind::Free => 0,
        CellKind::Park => 1,
        CellKind::Hard => NEVER,
    };
    let add = |x: u32, y: u32| {
        if x == NEVER || y == NEVER {
            NEVER
        } else {
            x + y
        }
    };
    // One row of the pass at a time: `next` is row ia + 1, `row` row ia.
    let mut next = vec![NEVER; nb];
    let mut row = vec![NEVER; nb];
    for ia in (0..na).rev() {
        for ib in (0..nb).rev() {
            let (a, b) = (2 * ia, 2 * ib);
            let here = weight(a, b);
            if here == NEVER {
                row[ib] = NEVER;
                continue;
            }
            let mut best = if ia + 1 == na && ib + 1 == nb {
                0
            } else {
                NEVER
            };
            if ia + 1 < na {
                best = best.min(add(weight(a + 1, b), next[ib]));
            }
            if ib + 1 < nb {
                best = best.min(add(weight(a, b + 1), row[ib + 1]));
            }
            row[ib] = add(here, best);
        }
        std::mem::swap(&mut next, &mut row);
    }
    (next[0] != NEVER).then_some(next[0])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::sequence::events::BoomChain;
    use crate::plan::sequence::grid::tests::unit;
    use crate::plan::sequence::grid::{ConflictTable, Finishable};

    fn chain(holes: usize) -> BoomChain {
        BoomChain {
            drill_s: vec![10.0; holes],
            transit_s: vec![1.0; holes + 1],
        }
    }

    /// Every monotone way through the standing cells from (ia, ib), by recursion: the
    /// fewest park crossings, counted as the docs say.
    fn brute(t: &mut &ConflictTable, ia: usize, ib: usize, n: [usize; 2]) -> Option<u32> {
        let w = |t: &mut &ConflictTable, a: usize, b: usize| {
            if t.clash(a, b, false) {
                None
            } else {
                Some(u32::from(t.clash(a, b, true)))
            }
        };
        let here = w(t, 2 * ia, 2 * ib)?;
        if ia + 1 == n[0] && ib + 1 == n[1] {
            return Some(here);
        }
        let mut best: Option<u32> = None;
        if ia + 1 < n[0]
            && let Some(step) = w(t, 2 * ia + 1, 2 * ib)
            && let Some(rest) = brute(t, ia + 1, ib, n)
        {
            best = Some(best.map_or(step + rest, |b| b.min(step + rest)));
        }
        if ib + 1 < n[1]
            && let Some(step) = w(t, 2 * ia, 2 * ib + 1)
            && let Some(rest) = brute(t, ia, ib + 1, n)
        {
            best = Some(best.map_or(step + rest, |b| b.min(step + rest)));
        }
        best.map(|b| b + here)
    }

    proptest::proptest! {
        #[test]
        fn the_crossings_are_the_fewest_on_any_path_and_zero_exactly_when_the_parks_hold(
            holes in (0usize..5, 0usize..5),
            density in 0.0f64..0.5,
            seed in 0u64..u64::MAX,
        ) {
            let chains = [chain(holes.0), chain(holes.1)];
            let t = ConflictTable::from_fn(&chains, |a, b| unit(seed, a, b) < density);
            let last = [chains[0].activities() - 1, chains[1].activities() - 1];
            let n = [last[0] / 2 + 1, last[1] / 2 + 1];
            let got = least_park_crossings(&mut &t, last);
            proptest::prop_assert_eq!(got, brute(&mut &t, 0, 0, n));
            let mut strict = t.clone();
            strict.enforce_parks = true;
            proptest::prop_assert_eq!(got == Some(0), Finishable::new(&strict, last).at([0, 0]));
            let mut lax = t.clone();
            lax.enforce_parks = false;
            proptest::prop_assert_eq!(got.is_some(), Finishable::new(&lax, last).at([0, 0]));
        }
    }

    #[test]
    fn a_hole_only_a_parked_partner_allows_costs_one_crossing_where_it_stands() {
        // One hole each. The left's stay (activity 2) clashes with the right's park at
        // either end, and with its stay: the round needs one crossing, wherever the right
        // stands while the left drills. Clear of the stay but not of the park: still one.
        let chains = [chain(1), chain(1)];
        let t = ConflictTable::from_fn(&chains, |a, b| a == 2 && (b == 0 || b == 4 || b == 2));
        assert_eq!(least_park_crossings(&mut &t, [4, 4]), Some(1));
        let t = ConflictTable::from_fn(&chains, |a, b| a == 2 && (b == 0 || b == 4));
        // The right can be out at its hole while the left drills: no crossing.
        assert_eq!(least_park_crossings(&mut &t, [4, 4]), Some(0));
        // Clear of the parks but not of the right's moves and stay: the right waits at
        // park while the left drills, no crossing; clashing with every right activity,
        // parks included, one crossing, at one of the ends.
        let t = ConflictTable::from_fn(&chains, |a, b| a == 2 && (1..=3).contains(&b));
        assert_eq!(least_park_crossings(&mut &t, [4, 4]), Some(0));
        let t = ConflictTable::from_fn(&chains, |a, _| a == 2);
        assert_eq!(least_park_crossings(&mut &t, [4, 4]), Some(1));
        // A move counts as its stay does: the left's move in clashing with the right
        // standing anywhere, at park or at its hole, is one crossing.
        let t = ConflictTable::from_fn(&chains, |a, b| a == 1 && b % 2 == 0);
        assert_eq!(least_park_crossings(&mut &t, [4, 4]), Some(1));
    }
}
