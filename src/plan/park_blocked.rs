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

/// The booms standing at their parks, and how far each configuration keeps from the other
/// boom parked there: what both park rules (this module's and [`super::parked_only`]'s)
/// read.
pub(crate) struct Parks {
    /// The park joints, per boom.
    pub joints: [JointVector; 2],
    /// The booms posed at them.
    pub posed: [PosedBoom; 2],
    /// Per hole and boom k: the slack, mm, of boom k at the hole to the other boom at park
    /// (None where boom k has no configuration).
    pub slack_mm: Vec<[Option<f64>; 2]>,
}

impl Parks {
    /// The parks at `joints`, measured against every configuration of `posed`.
    pub(crate) fn new(
        model: &ClearanceModel,
        joints: &[JointVector; 2],
        posed: &[[Option<(PosedBoom, f64)>; 2]],
    ) -> Result<Parks, PlanError> {
        let mut parks = Parks {
            joints: *joints,
            posed: [
                model.pose(Side::Left, &joints[0])?,
                model.pose(Side::Right, &joints[1])?,
            ],
            slack_mm: Vec::new(),
        };
        parks.slack_mm = posed
            .iter()
            .map(|row| {
                std::array::from_fn(|k| {
                    let (pose, _) = row[k].as_ref()?;
                    Some(parks.slack_to_other(model, k, pose))
                })
            })
            .collect();
        Ok(parks)
    }

    /// The slack, mm, of boom k posed at `pose` to the other boom at its park.
    pub(crate) fn slack_to_other(&self, model: &ClearanceModel, k: usize, pose: &PosedBoom) -> f64 {
        if k == 0 {
            model.boom_to_boom(pose, &self.posed[1])
        } else {
            model.boom_to_boom(&self.posed[0], pose)
        }
        .slack_mm()
    }
}

/// Whether boom k at hole h comes within the margin of the other boom at hole r, by the
/// stay-against-stay slacks `slack_mm[l][r]` (negative for a conflict).
pub(crate) fn stand_clash(slack_mm: &[Vec<f64>], h: usize, k: usize, r: usize) -> bool {
    let s = if k == 0 {
        slack_mm[h][r]
    } else {
        slack_mm[r][h]
    };
    s < 0.0
}

/// Rules out every (hole, boom) pair that conflicts with the other boom at its park
/// (`parks`) and at every other hole the other boom can drill (`slack_mm[l][r]`, the
/// stay-against-stay slacks, negative for a conflict): its target becomes the reason, its
/// pose is dropped, and so are its conflicts. Returns how many pairs were ruled out.
pub(crate) fn rule_out_park_blocked(
    parks: &Parks,
    posed: &mut [[Option<(PosedBoom, f64)>; 2]],
    targets: &mut [[Target; 2]],
    slack_mm: &[Vec<f64>],
    conflicts: &mut Vec<Conflict>,
) -> usize {
    // Per (hole, boom): by how much it comes inside the margin of the other boom at park
    // (None when it keeps the margin or the boom has no configuration).
    let park_breach_mm: Vec<[Option<f64>; 2]> = parks
        .slack_mm
        .iter()
        .map(|row| row.map(|s| s.filter(|&s| s < 0.0).map(|s| -s)))
        .collect();
    let clash = |h: usize, k: usize, r: usize| stand_clash(slack_mm, h, k, r);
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
    ruled.len()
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
pub(crate) mod tests {
    use super::*;

    /// Which pairs clash, by (left hole, right hole), as `clash(h, k, r)`.
    pub(crate) fn clashes(pairs: &[(usize, usize)]) -> impl Fn(usize, usize, usize) -> bool + '_ {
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
