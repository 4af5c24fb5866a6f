//! The constructive heuristic: greedy list scheduling with nearest-neighbour order.
//!
//! The boom whose clock is earliest takes the unassigned hole it reaches with the shortest
//! move from where it is, drills it, and its clock advances by move + drill. Work balances
//! because the boom that is behind always chooses next; order is nearest-neighbour in move
//! time. Conflicts are ignored here: the decoder orients them afterwards.
//!
//! [`greedy_apart`] is the same list scheduling for the safe timeline, where a boom occupies
//! its hole until it leaves: it prefers the nearest hole that does not conflict with where
//! the other boom stands now, and when every hole left does, takes the nearest one and waits
//! until the other boom has left. It knows only stay-against-stay conflicts; the walk that
//! times its orders keeps moves and parks apart as well.

use super::model::{BOOMS, Problem};

/// Orders per boom covering every hole some boom reaches, each on a boom that reaches it.
pub fn greedy(p: &Problem) -> [Vec<usize>; BOOMS] {
    list_schedule(p, false)
}

/// As [`greedy`], keeping each boom's next hole clear of where the other boom stands.
pub fn greedy_apart(p: &Problem) -> [Vec<usize>; BOOMS] {
    list_schedule(p, true)
}

fn list_schedule(p: &Problem, apart: bool) -> [Vec<usize>; BOOMS] {
    let n = p.n;
    let mut conflict = vec![false; if apart { n * n } else { 0 }];
    if apart {
        for c in &p.conflicts {
            conflict[c.left * n + c.right] = c.left != c.right;
        }
    }
    // Whether boom k at hole h conflicts with the other boom at hole g.
    let clash = |k: usize, h: usize, g: usize| {
        if k == 0 {
            conflict[h * n + g]
        } else {
            conflict[g * n + h]
        }
    };
    let mut orders: [Vec<usize>; BOOMS] = [Vec::new(), Vec::new()];
    let mut left: Vec<bool> = (0..p.n)
        .map(|h| p.reaches(0, h) || p.reaches(1, h))
        .collect();
    let mut remaining = [0usize; BOOMS];
    for (h, &open) in left.iter().enumerate() {
        for (k, r) in remaining.iter_mut().enumerate() {
            if open && p.reaches(k, h) {
                *r += 1;
            }
        }
    }
    let mut clock_s = [0.0f64; BOOMS];
    let mut at: [Option<usize>; BOOMS] = [None, None];
    loop {
        let k = match (remaining[0] > 0, remaining[1] > 0) {
            (false, false) => break,
            (true, false) => 0,
            (false, true) => 1,
            (true, true) => usize::from(clock_s[1] < clock_s[0]),
        };
        // The other boom still stands at its hole while it drills there or has more to do
        // (otherwise it has gone back to park).
        let o = 1 - k;
        let other_at = at[o].filter(|_| remaining[o] > 0 || clock_s[o] > clock_s[k]);
        let nearest = |compatible: bool| {
            (0..p.n)
                .filter(|&h| left[h] && p.reaches(k, h))
                .filter(|&h| !compatible || other_at.is_none_or(|g| !clash(k, h, g)))
                .map(|h| (h, p.move_s(k, at[k], h)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
        };
        let next = if apart {
            nearest(true).or_else(|| {
                // Every hole left conflicts with the other boom's: wait for it to leave.
                clock_s[k] = clock_s[k].max(clock_s[1 - k]);
                nearest(false)
            })
        } else {
            nearest(false)
        };
        let Some((h, move_s)) = next else {
            remaining[k] = 0;
            continue;
        };
        left[h] = false;
        for (j, r) in remaining.iter_mut().enumerate() {
            if p.reaches(j, h) {
                *r -= 1;
            }
        }
        clock_s[k] += move_s + p.drill_s[k][h];
        at[k] = Some(h);
        orders[k].push(h);
    }
    orders
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::sequence::model::{Conflict, uniform_instance};

    fn problem(conflicts: Vec<Conflict>) -> Problem {
        // From park the holes are nearer in index order; between holes all moves are 1 s.
        let inst = uniform_instance((0..4).map(|h| 1.0 + h as f64).collect(), conflicts);
        Problem::new(&inst).expect("valid")
    }

    #[test]
    fn list_scheduling_apart_avoids_the_hole_next_to_the_other_boom() {
        // Left takes hole 0 first; hole 1 on the right conflicts with it. Plain list
        // scheduling sends the right boom there anyway, the apart version to hole 2.
        let p = problem(vec![Conflict { left: 0, right: 1 }]);
        let plain = greedy(&p);
        let apart = greedy_apart(&p);
        assert_eq!((plain[0][0], plain[1][0]), (0, 1));
        assert_eq!(apart[0][0], 0);
        assert_eq!(apart[1][0], 2);
        let mut all: Vec<usize> = apart.iter().flatten().copied().collect();
        all.sort_unstable();
        assert_eq!(all, vec![0, 1, 2, 3]);
    }

    #[test]
    fn when_every_hole_left_conflicts_the_boom_waits_and_still_takes_one() {
        // Every right hole conflicts with left at 0: the right boom waits for the left one
        // to leave, and every hole is still scheduled once.
        let p = problem((1..4).map(|r| Conflict { left: 0, right: r }).collect());
        let apart = greedy_apart(&p);
        let mut all: Vec<usize> = apart.iter().flatten().copied().collect();
        all.sort_unstable();
        assert_eq!(all, vec![0, 1, 2, 3]);
    }
}
