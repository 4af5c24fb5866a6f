//! Holes a boom could drill only while the other boom stands at its park, but cannot get
//! to or away from without passing the other boom's park: part of the clearance stage,
//! after [`super::park_blocked`].
//!
//! If boom k at hole h comes within the boom-to-boom margin of the other boom at every
//! hole that boom can drill, then while k stands at h the other boom is at its park: a
//! move of the other boom counts as close as its ends ([`super::clearance::certify`]), so
//! it conflicts with that stay too. Boom k moves into h just before, and out of h just
//! after, along a straight joint-space move between h and its park or another of its
//! holes. At the start of the stay the other boom is parked already, so the move in
//! overlaps it standing at park; or it is just arriving there, and then the two moves
//! overlap, which the timeline never allows here: moves against moves conflict unless their
//! swept boxes are apart, and these hold the configurations at h and at the other boom's
//! last hole, within the margin of each other. The same holds for the move out, so the
//! moves in and out (the same straight moves, run either way) overlap the other boom at
//! park. If every move between h and the rest of boom k's round comes within the margin of
//! the other boom at park, the parks cannot be kept apart with k at h, and a round whose
//! parks are not kept apart is refused. The pair is then ruled out with that reason, as
//! `park_blocked` rules out its own.
//!

use std::collections::HashMap;

use super::clearance::{self, BoomBoxes, ClearanceModel, PosedBoom, SweptMove};
use super::error::PlanError;
use super::park_blocked::{Parks, stand_clash};
use super::sequence::Conflict;
use super::targets::Target;
use crate::rig::{JointVector, Side};

/// A (hole, boom) pair ruled out, with how many holes the other boom could still drill and
/// how many moves into it were tried (its park's included).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct RuledOut {
    pub hole: usize,
    pub boom: usize,
    pub other_holes: usize,
    pub moves: usize,
}

/// The pairs ruled out (module docs): `allowed[h][k]` whether boom k may drill hole h,
/// `clash(h, k, r)` whether boom k at h comes within the margin of the other boom at r
/// (the same relation seen from either boom), and `passes_park(k, h, from)` whether boom
/// k's move between h and `from` (another of its holes, or `None` for its park) comes
/// within the margin of the other boom at park. In hole order.
///
/// One pass is enough, and the order does not matter: a pair ruled out takes away from
/// another pair only a hole of the other boom it clashes with (it clashed with every one),
/// or a move into it from its own boom that passes the park (every one did).
pub(crate) fn parked_only<E>(
    allowed: &[[bool; 2]],
    clash: impl Fn(usize, usize, usize) -> bool,
    mut passes_park: impl FnMut(usize, usize, Option<usize>) -> Result<bool, E>,
) -> Result<Vec<RuledOut>, E> {
    let n = allowed.len();
    let mut out = Vec::new();
    for h in 0..n {
        for k in 0..2 {
            if !allowed[h][k] {
                continue;
            }
            let o = 1 - k;
            let others = || (0..n).filter(|&r| r != h && allowed[r][o]);
            if !others().all(|r| clash(h, k, r)) {
                continue;
            }
            let from: Vec<Option<usize>> = std::iter::once(None)
                .chain((0..n).filter(|&g| g != h && allowed[g][k]).map(Some))
                .collect();
            let mut blocked = true;
            for &g in &from {
                if !passes_park(k, h, g)? {
                    blocked = false;
                    break;
                }
            }
            if blocked {
                out.push(RuledOut {
                    hole: h,
                    boom: k,
                    other_holes: others().count(),
                    moves: from.len(),
                });
            }
        }
    }
    Ok(out)
}

/// Rules out the pairs of [`parked_only`] on the plan's configurations (`posed`, their
/// joints in `targets`), the booms parked at `parks`, moves checked with the rig's
/// `step_mm`: the target becomes the reason, the pose is dropped, and so are its
/// conflicts. Returns how many pairs were ruled out.
pub(crate) fn rule_out_parked_only(
    model: &ClearanceModel,
    parks: &Parks,
    step_mm: f64,
    posed: &mut [[Option<(PosedBoom, f64)>; 2]],
    targets: &mut [[Target; 2]],
    slack_mm: &[Vec<f64>],
    conflicts: &mut Vec<Conflict>,
) -> Result<usize, PlanError> {
    let park_boxes = parks.posed.each_ref().map(BoomBoxes::of);
    let allowed: Vec<[bool; 2]> = posed
        .iter()
        .zip(targets.iter())
        .map(|(row, t)| std::array::from_fn(|k| row[k].is_some() && t[k].is_ok()))
        .collect();
    let clash = |h: usize, k: usize, r: usize| stand_clash(slack_mm, h, k, r);
    // Boom k's configuration at a spot (a hole, or None for its park), and its slack to the
    // other boom at park.
    let at = |k: usize, s: Option<usize>| -> Option<(JointVector, &PosedBoom, f64)> {
        match s {
            None => {
                let pose = &parks.posed[k];
                Some((parks.joints[k], pose, parks.slack_to_other(model, k, pose)))
            }
            Some(h) => Some((
                *targets[h][k].as_ref().ok()?,
                &posed[h][k].as_ref()?.0,
                parks.slack_mm[h][k]?,
            )),
        }
    };
    let mut known: HashMap<(usize, usize, Option<usize>), bool> = HashMap::new();
    let passes_park = |k: usize, h: usize, g: Option<usize>| -> Result<bool, PlanError> {
        if let Some(&v) = known.get(&(k, h, g)) {
            return Ok(v);
        }
        let (Some(a), Some(b)) = (at(k, Some(h)), at(k, g)) else {
            return Err(PlanError::Internal("a spot without a configuration".into()));
        };
        let o = 1 - k;
        let mut swept = SweptMove::new(model, Side::BOTH[k], (&b.0, b.1), (&a.0, a.1));
        let (clash, _) = clearance::move_vs_standing(
            model,
            step_mm,
            true,
            &mut swept,
            [b.2, a.2],
            &parks.posed[o],
            &park_boxes[o],
        )?;
        known.insert((k, h, g), clash);
        // The same move, run the other way.
        if let Some(g) = g {
            known.insert((k, g, Some(h)), clash);
        }
        Ok(clash)
    };
    let ruled = parked_only(&allowed, clash, passes_park)?;
    for r in &ruled {
        let (h, k) = (r.hole, r.boom);
        let (side, other) = (Side::BOTH[k], Side::BOTH[1 - k]);
        let elsewhere = match r.other_holes {
            0 => format!(
                "the {other} boom can drill no other hole, so it drills only while the {other} boom is parked"
            ),
            1 => format!(
                "standing there it comes within the boom-to-boom margin of the {other} boom at the one other hole that boom can drill, so it drills only while the {other} boom is parked"
            ),
            n => format!(
                "standing there it comes within the boom-to-boom margin of the {other} boom at each of the {n} other holes that boom can drill, so it drills only while the {other} boom is parked"
            ),
        };
        let moves = match r.moves {
            1 => "the move from its park".to_string(),
            n => format!(
                "every move into it (from its park and from the {} other holes it can drill)",
                n - 1
            ),
        };
        targets[h][k] = Err(format!(
            "{side} boom: {elsewhere}; and {moves} comes within the margin of the {other} boom at park, so no timing can drill it with the parks kept apart"
        ));
        posed[h][k] = None;
    }
    let allowed: Vec<[bool; 2]> = posed
        .iter()
        .map(|row| [row[0].is_some(), row[1].is_some()])
        .collect();
    conflicts.retain(|c| allowed[c.left][0] && allowed[c.right][1]);
    Ok(ruled.len())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::park_blocked::tests::clashes;

    type Moves = Vec<(usize, usize, Option<usize>)>;

    /// `passes_park` from the moves listed as passing it (either way).
    fn passing(moves: &Moves) -> impl FnMut(usize, usize, Option<usize>) -> Result<bool, ()> + '_ {
        move |k, h, g| {
            Ok(moves.iter().any(|&(mk, a, b)| {
                mk == k && ((a == h && b == g) || (Some(a) == g && b == Some(h)))
            }))
        }
    }

    #[test]
    fn a_hole_only_a_parked_partner_allows_is_ruled_out_when_every_move_into_it_passes_the_park() {
        // Left reaches 0 and 1, right reaches 2 and 3. Left at 0 clashes with both right
        // holes; the moves into it, from the park and from 1, both pass the right's park.
        let allowed = vec![[true, false], [true, false], [false, true], [false, true]];
        let all = [(0, 2), (0, 3)];
        let moves: Moves = vec![(0, 0, None), (0, 1, Some(0))];
        let got = parked_only(&allowed, clashes(&all), passing(&moves)).unwrap();
        assert_eq!(
            got,
            vec![RuledOut {
                hole: 0,
                boom: 0,
                other_holes: 2,
                moves: 2
            }]
        );
        // The near misses: one move clear of the park, or one right hole clear of it.
        let one: Moves = vec![(0, 0, None)];
        assert!(
            parked_only(&allowed, clashes(&all), passing(&one))
                .unwrap()
                .is_empty()
        );
        assert!(
            parked_only(&allowed, clashes(&all[..1]), passing(&moves))
                .unwrap()
                .is_empty()
        );
        // The same moves for a hole that does not need the partner parked: it stays.
        assert!(
            parked_only(&allowed, clashes(&[]), passing(&moves))
                .unwrap()
                .is_empty()
        );
    }

    #[test]
    fn both_booms_can_lose_a_hole_in_one_pass() {
        // Left reaches 0 and 1, right 2 and 3. Left 0 clashes with both right holes, right
        // 3 with both left holes; every move into either passes the other boom's park.
        let allowed = vec![[true, false], [true, false], [false, true], [false, true]];
        let pairs = [(0, 2), (0, 3), (1, 3)];
        let moves: Moves = vec![(0, 0, None), (0, 0, Some(1)), (1, 3, None), (1, 3, Some(2))];
        let got = parked_only(&allowed, clashes(&pairs), passing(&moves)).unwrap();
        let ruled: Vec<(usize, usize)> = got.iter().map(|r| (r.hole, r.boom)).collect();
        assert_eq!(ruled, vec![(0, 0), (3, 1)]);
        // A boom that reaches no other hole: the move from its park is the only one.
        let alone = vec![[true, true]];
        let got = parked_only(&alone, |_, _, _| false, |_, _, g| Ok::<_, ()>(g.is_none())).unwrap();
        assert_eq!(got.len(), 2);
        assert!(got.iter().all(|r| r.moves == 1 && r.other_holes == 0));
    }

    #[test]
    fn an_error_from_the_geometry_is_returned() {
        let allowed = vec![[true, false], [false, true]];
        let got = parked_only(&allowed, |_, _, _| true, |_, _, _| Err("boom"));
        assert_eq!(got, Err("boom"));
    }
}
