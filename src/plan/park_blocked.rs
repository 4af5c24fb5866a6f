//! Holes a boom can never drill because of where the other boom can stand: part of the
//! clearance stage, between the pairs and the depth compensation.
//!
//! While boom k stands at hole h, the other boom is somewhere: at its park, at one of its
//! holes, or moving between two of those. A move starts and ends at one, and the safe
//! timeline counts a move whose end is within the margin as a conflict
//! ([`super::clearance::certify`]). So if boom k at h comes within the boom-to-boom margin
//! of the other boom at its park and at every hole the other boom can drill, every activity
//! of the other boom conflicts with that stay, and no timing of any order drills h on k.
//! The pair is then unreachable, with that reason, before the depth compensation and the
//! sequencer see it: a hole neither boom can drill this way is reported as unplanned, and
//! the search is not left to discover, order by order, that it cannot be timed.

use super::clearance::{ClearanceModel, PosedBoom};
use super::error::PlanError;
use super::sequence::Conflict;
use super::targets::Target;
use crate::rig::{JointVector, Side};

/// Rules out every (hole, boom) pair that conflicts with the other boom at its park (`park`
/// joints, per boom) and at every other hole the other boom can drill (`slack_mm[l][r]`, the
/// stay-against-stay slacks, negative for a conflict): its target becomes the reason, its
/// pose is dropped, and so are its conflicts. Returns how many pairs were ruled out.
pub(crate) fn rule_out_park_blocked(
    model: &ClearanceModel,
    park: &[JointVector; 2],
    posed: &mut [[Option<(PosedBoom, f64)>; 2]],
    targets: &mut [[Target; 2]],
    slack_mm: &[Vec<f64>],
    conflicts: &mut Vec<Conflict>,
) -> Result<usize, PlanError> {
    let n = posed.len();
    let parks = [
        model.pose(Side::Left, &park[0])?,
        model.pose(Side::Right, &park[1])?,
    ];
    // Per (hole, boom): by how much it comes inside the margin of the other boom at park
    // (None when it keeps the margin or the boom has no configuration).
    let mut park_breach_mm = vec![[None::<f64>; 2]; n];
    for (h, row) in posed.iter().enumerate() {
        for k in 0..2 {
            let Some((pose, _)) = &row[k] else { continue };
            let c = if k == 0 {
                model.boom_to_boom(pose, &parks[1])
            } else {
                model.boom_to_boom(&parks[0], pose)
            };
            if !c.is_clear() {
                park_breach_mm[h][k] = Some(-c.slack_mm());
            }
        }
    }
    let clash = |h: usize, k: usize, r: usize| {
        let s = if k == 0 {
            slack_mm[h][r]
        } else {
            slack_mm[r][h]
        };
        s < 0.0
    };
    let reachable: Vec<[bool; 2]> = posed
        .iter()
        .map(|row| [row[0].is_some(), row[1].is_some()])
        .collect();
    let blocked_by_park: Vec<[bool; 2]> = park_breach_mm
        .iter()
        .map(|b| [b[0].is_some(), b[1].is_some()])
        .collect();
    let ruled = park_blocked(&reachable, &blocked_by_park, clash);
    let mut allowed = reachable;
    for r in &ruled {
        allowed[r.hole][r.boom] = false;
    }
    for r in &ruled {
        let (h, k) = (r.hole, r.boom);
        let (side, other) = (Side::BOTH[k], Side::BOTH[1 - k]);
        let breach = park_breach_mm[h][k].unwrap_or(0.0);
        let elsewhere = match r.other_holes {
            0 => format!("the {other} boom can drill no other hole"),
            1 => format!("within it at the one other hole the {other} boom can drill"),
            n => format!("within it at each of the {n} other holes the {other} boom can drill"),
        };
        targets[h][k] = Err(format!(
            "{side} boom: standing there it comes within the boom-to-boom margin of the {other} boom at park (by {breach:.0} mm), and {elsewhere}, so no timing can drill it"
        ));
        posed[h][k] = None;
    }
    conflicts.retain(|c| allowed[c.left][0] && allowed[c.right][1]);
    Ok(ruled.len())
}

/// A (hole, boom) pair ruled out, and how many holes the other boom could still drill
/// when it was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Ruled {
    pub hole: usize,
    pub boom: usize,
    pub other_holes: usize,
}

/// The pairs no timing can drill: `reachable[h][k]` whether boom k can drill hole h at all,
/// `blocked_by_park[h][k]` whether boom k at h comes within the margin of the other boom
/// at park, `clash(h, k, r)` whether boom k at h comes within it of the other boom at r
/// (the same relation seen from either boom). A reachable pair blocked by the park and
/// clashing with every other hole the other boom reaches is ruled out, in hole order.
///
/// One pass is enough: ruling out the other boom at r cannot rule out boom k at h, since
/// the other boom at r was ruled out for clashing with every hole of boom k, h among them,
/// so h clashed with r already.
pub(crate) fn park_blocked(
    reachable: &[[bool; 2]],
    blocked_by_park: &[[bool; 2]],
    clash: impl Fn(usize, usize, usize) -> bool,
) -> Vec<Ruled> {
    let n = reachable.len();
    let mut out = Vec::new();
    for h in 0..n {
        for k in 0..2 {
            if !reachable[h][k] || !blocked_by_park[h][k] {
                continue;
            }
            let o = 1 - k;
            let others = || (0..n).filter(|&r| r != h && reachable[r][o]);
            if others().all(|r| clash(h, k, r)) {
                out.push(Ruled {
                    hole: h,
                    boom: k,
                    other_holes: others().count(),
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four holes, both booms reach all: which pairs clash, by (left hole, right hole).
    fn clashes(pairs: &[(usize, usize)]) -> impl Fn(usize, usize, usize) -> bool + '_ {
        move |h, k, r| {
            let (l, rr) = if k == 0 { (h, r) } else { (r, h) };
            pairs.contains(&(l, rr))
        }
    }

    #[test]
    fn a_pair_is_ruled_out_only_when_the_park_and_every_other_hole_block_it() {
        let reach = vec![[true; 2]; 4];
        let mut park = vec![[false; 2]; 4];
        park[0][0] = true;
        // Left at 0 clashes with the right at 1, 2 and 3: ruled out.
        let all = [(0, 1), (0, 2), (0, 3)];
        assert_eq!(
            park_blocked(&reach, &park, clashes(&all)),
            vec![Ruled {
                hole: 0,
                boom: 0,
                other_holes: 3
            }]
        );
        // The near miss: one hole of the right boom clear of it, and it stays.
        assert!(park_blocked(&reach, &park, clashes(&all[..2])).is_empty());
        // Not blocked by the park: it stays, whatever it clashes with.
        assert!(park_blocked(&reach, &[[false; 2]; 4], clashes(&all)).is_empty());
        // The right boom reaching only holes 1 and 2: they are all it can be at.
        let mut less = reach.clone();
        less[3][1] = false;
        assert_eq!(park_blocked(&less, &park, clashes(&all[..2])).len(), 1);
    }

    #[test]
    fn both_booms_can_be_ruled_out_of_one_round() {
        // Left 0 and right 3, each blocked by the other's park and clashing with every
        // hole of the other boom: both go, in one pass.
        let reach = vec![[true, false], [true, false], [false, true], [false, true]];
        let mut park = vec![[false; 2]; 4];
        park[0][0] = true;
        park[3][1] = true;
        let pairs = [(0, 2), (0, 3), (1, 3)];
        assert_eq!(
            park_blocked(&reach, &park, clashes(&pairs)),
            vec![
                Ruled {
                    hole: 0,
                    boom: 0,
                    other_holes: 2
                },
                Ruled {
                    hole: 3,
                    boom: 1,
                    other_holes: 2
                },
            ]
        );
        // A boom that reaches no other hole: the park alone blocks it.
        let alone = vec![[true, true]];
        let park = vec![[true, false]];
        assert_eq!(
            park_blocked(&alone, &park, |_, _, _| false),
            vec![Ruled {
                hole: 0,
                boom: 0,
                other_holes: 0
            }]
        );
    }
}
