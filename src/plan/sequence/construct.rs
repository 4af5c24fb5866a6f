//! The constructive heuristic: greedy list scheduling with nearest-neighbour order.
//!
//! The boom whose clock is earliest takes the unassigned hole it reaches with the shortest
//! move from where it is, drills it, and its clock advances by move + drill. Work balances
//! because the boom that is behind always chooses next; order is nearest-neighbour in move
//! time. Conflicts are ignored here: the decoder orients them afterwards.

use super::model::{BOOMS, Problem};

/// Orders per boom covering every hole some boom reaches, each on a boom that reaches it.
pub fn greedy(p: &Problem) -> [Vec<usize>; BOOMS] {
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
        let next = (0..p.n)
            .filter(|&h| left[h] && p.reaches(k, h))
            .map(|h| (h, p.move_s(k, at[k], h)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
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
