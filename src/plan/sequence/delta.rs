//! O(1) and O(segment) changes in a boom's work (moves + drills, s) for the search's moves,
//! used to skip candidates that cannot help before paying for a full decode.
//!
//! Conflict waits are not in these numbers, so they filter, they do not decide: every move
//! that passes is evaluated exactly by the decoder.

use super::model::Problem;

/// Move time of boom `k` from `a` (park if `None`) to `b`.
fn arc(p: &Problem, k: usize, a: Option<usize>, b: usize) -> f64 {
    p.move_s(k, a, b)
}

/// Moves inside `seg` plus its drill times, on boom `k`.
pub fn segment_work_s(p: &Problem, k: usize, seg: &[usize]) -> f64 {
    let moves: f64 = seg.windows(2).map(|w| arc(p, k, Some(w[0]), w[1])).sum();
    moves + seg.iter().map(|&h| p.drill_s[k][h]).sum::<f64>()
}

/// Work change of boom `k` when `order[i..i + len]` is taken out.
pub fn removal_s(p: &Problem, k: usize, order: &[usize], i: usize, len: usize) -> f64 {
    let seg = &order[i..i + len];
    let before = i.checked_sub(1).map(|j| order[j]);
    let after = order.get(i + len).copied();
    let mut d = -arc(p, k, before, seg[0]) - segment_work_s(p, k, seg);
    if let Some(b) = after {
        d += arc(p, k, before, b) - arc(p, k, Some(seg[len - 1]), b);
    }
    d
}

/// Work change of boom `k` when `seg` is put between `a` (start if `None`) and `b` (end if
/// `None`).
pub fn insertion_s(
    p: &Problem,
    k: usize,
    seg: &[usize],
    a: Option<usize>,
    b: Option<usize>,
) -> f64 {
    let mut d = arc(p, k, a, seg[0]) + segment_work_s(p, k, seg);
    if let Some(b) = b {
        d += arc(p, k, Some(seg[seg.len() - 1]), b) - arc(p, k, a, b);
    }
    d
}

/// Work change of boom `k` when `order[l..=r]` is reversed.
pub fn reversal_s(p: &Problem, k: usize, order: &[usize], l: usize, r: usize) -> f64 {
    let before = l.checked_sub(1).map(|j| order[j]);
    let mut d = arc(p, k, before, order[r]) - arc(p, k, before, order[l]);
    if let Some(&b) = order.get(r + 1) {
        d += arc(p, k, Some(order[l]), b) - arc(p, k, Some(order[r]), b);
    }
    for t in l..r {
        d += arc(p, k, Some(order[t + 1]), order[t]) - arc(p, k, Some(order[t]), order[t + 1]);
    }
    d
}

/// Work change of boom `k` when `order[i]` is replaced by hole `g`.
pub fn replacement_s(p: &Problem, k: usize, order: &[usize], i: usize, g: usize) -> f64 {
    let h = order[i];
    let before = i.checked_sub(1).map(|j| order[j]);
    let mut d = arc(p, k, before, g) - arc(p, k, before, h) + p.drill_s[k][g] - p.drill_s[k][h];
    if let Some(&b) = order.get(i + 1) {
        d += arc(p, k, Some(g), b) - arc(p, k, Some(h), b);
    }
    d
}
