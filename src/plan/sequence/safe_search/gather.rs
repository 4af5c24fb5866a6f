//! The gather move of the safe-timeline search: a hole whose stay conflicts with every hole
//! of the other boom can be drilled only while the other boom stands at park, before its
//! first move or after its last. The one-hole moves reach such orders slowly, and with the
//! parks enforced (no activity near the standing park) often not at all: a hole the other
//! boom's park blocks has to go to the boom whose partner's park does not, and all of them
//! into one run at an end of the round. The gather candidates move these *exclusive* holes
//! together, as one run in their current order, to the start or the end of one boom, or
//! keep each on its boom and put one boom's run at its start and the other's at its end.
//! The walk then decides which, if any, is better.

use super::super::model::{BOOMS, Problem};

/// Per boom, its exclusive holes in `orders`, in order: those whose stay conflicts with
/// the stay at every hole of the other boom's order (none if that boom has no holes).
pub(super) fn exclusive(p: &Problem, orders: &[Vec<usize>; BOOMS]) -> [Vec<usize>; BOOMS] {
    // Which boom each hole is on.
    let mut boom = vec![usize::MAX; p.n];
    for (k, order) in orders.iter().enumerate() {
        for &h in order {
            boom[h] = k;
        }
    }
    let mut seen = vec![usize::MAX; p.n];
    std::array::from_fn(|k| {
        let o = 1 - k;
        if orders[o].is_empty() {
            return Vec::new();
        }
        orders[k]
            .iter()
            .copied()
            .filter(|&h| {
                let partners = if k == 0 {
                    &p.as_left[h]
                } else {
                    &p.as_right[h]
                };
                // Distinct partners on the other boom, each counted once.
                let mut on_other = 0;
                for &(g, _) in partners {
                    if boom[g] == o && seen[g] != h {
                        seen[g] = h;
                        on_other += 1;
                    }
                }
                on_other == orders[o].len()
            })
            .collect()
    })
}

/// The gather candidates of `orders`: distinct, none equal to `orders`, and each hole on a
/// boom that reaches it; none when no hole is exclusive.
pub(super) fn gathered(p: &Problem, orders: &[Vec<usize>; BOOMS]) -> Vec<[Vec<usize>; BOOMS]> {
    let runs = exclusive(p, orders);
    let all: Vec<usize> = runs.iter().flatten().copied().collect();
    if all.is_empty() {
        return Vec::new();
    }
    let mut is_run = vec![false; p.n];
    for &h in &all {
        is_run[h] = true;
    }
    let without: [Vec<usize>; BOOMS] =
        std::array::from_fn(|k| orders[k].iter().copied().filter(|&h| !is_run[h]).collect());
    let place = |c: &mut [Vec<usize>; BOOMS], t: usize, front: bool, run: &[usize]| {
        if front {
            c[t].splice(0..0, run.iter().copied());
        } else {
            c[t].extend_from_slice(run);
        }
    };
    let mut out: Vec<[Vec<usize>; BOOMS]> = Vec::new();
    let mut push = |c: [Vec<usize>; BOOMS]| {
        if c != *orders && !out.contains(&c) {
            out.push(c);
        }
    };
    // All of them on one boom, at its start or its end.
    for t in 0..BOOMS {
        if all.iter().all(|&h| p.reaches(t, h)) {
            for front in [true, false] {
                let mut c = without.clone();
                place(&mut c, t, front, &all);
                push(c);
            }
        }
    }
    // Each on its boom: one boom's run first in the round, the other's last.
    if runs.iter().all(|r| !r.is_empty()) {
        for front in [true, false] {
            let mut c = without.clone();
            place(&mut c, 0, front, &runs[0]);
            place(&mut c, 1, !front, &runs[1]);
            push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::sequence::model::{Conflict, uniform_instance};

    /// Five holes; hole 0 conflicts with 2 and 3, hole 1 with 3 only, hole 4 with nothing.
    fn problem() -> Problem {
        let conflicts = [(0, 2), (0, 3), (1, 3)]
            .into_iter()
            .flat_map(|(a, b)| {
                [
                    Conflict { left: a, right: b },
                    Conflict { left: b, right: a },
                ]
            })
            .collect();
        Problem::new(&uniform_instance(vec![5.0; 5], conflicts)).expect("valid")
    }

    #[test]
    fn a_hole_is_exclusive_when_it_conflicts_with_every_hole_of_the_other_boom() {
        let p = problem();
        // Left 0, 1, 4 against right 2, 3: hole 0 conflicts with both, 1 only with 3;
        // right 3 conflicts with 0 and 1 but not 4, right 2 only with 0.
        let orders = [vec![0, 1, 4], vec![2, 3]];
        assert_eq!(exclusive(&p, &orders), [vec![0], vec![]]);
        // With hole 4 on the right instead, left hole 0 no longer conflicts with all of it,
        // and right hole 3 conflicts with all the left has.
        let orders = [vec![0, 1], vec![2, 3, 4]];
        assert_eq!(exclusive(&p, &orders), [vec![], vec![3]]);
        // An idle boom leaves nothing exclusive.
        let idle: [Vec<usize>; BOOMS] = [vec![0, 1, 2, 3, 4], vec![]];
        assert_eq!(exclusive(&p, &idle), [Vec::<usize>::new(), Vec::new()]);
    }

    #[test]
    fn the_gather_candidates_put_the_exclusive_holes_at_the_ends_of_the_round() {
        let p = problem();
        // Right hole 3 only: to either end of either boom.
        let orders = [vec![1, 0], vec![2, 3, 4]];
        let want: Vec<[Vec<usize>; BOOMS]> = vec![
            [vec![3, 1, 0], vec![2, 4]],
            [vec![1, 0, 3], vec![2, 4]],
            [vec![1, 0], vec![3, 2, 4]],
            [vec![1, 0], vec![2, 4, 3]],
        ];
        assert_eq!(gathered(&p, &orders), want);
        // Left 0 and right 3: together at either end of either boom, or each on its own
        // boom, one at the start of the round and the other at its end.
        let orders = [vec![0, 1], vec![3, 2]];
        let want: Vec<[Vec<usize>; BOOMS]> = vec![
            [vec![0, 3, 1], vec![2]],
            [vec![1, 0, 3], vec![2]],
            [vec![1], vec![0, 3, 2]],
            [vec![1], vec![2, 0, 3]],
            [vec![0, 1], vec![2, 3]],
            [vec![1, 0], vec![3, 2]],
        ];
        assert_eq!(gathered(&p, &orders), want);
        // Nothing exclusive, nothing to gather.
        assert!(gathered(&p, &[vec![4], vec![1, 2]]).is_empty());
    }
}
