//! The safe-timeline search's moves: the candidate orders of one hole (relocations of the
//! runs it starts, swaps with the other boom, 2-opt on its own), each once.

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

/// The candidates of hole `h`, in a fixed order, without duplicates of the current orders.
pub(super) fn candidates(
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
    // Each candidate's hash, so that a duplicate is looked for among the equal hashes only.
    let mut hashes: Vec<u64> = Vec::new();
    let mut push = |c: [Vec<usize>; BOOMS], out: &mut Vec<[Vec<usize>; BOOMS]>| {
        let h = orders_hash(&c);
        let seen = hashes
            .iter()
            .zip(out.iter())
            .any(|(&g, o)| g == h && *o == c);
        if c != *orders && !seen {
            hashes.push(h);
            out.push(c);
        }
    };
    // Relocations of the run of 1 to `segment_max` holes that starts at h.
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
    // Swaps with the other boom.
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
    // 2-opt on the same boom.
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
