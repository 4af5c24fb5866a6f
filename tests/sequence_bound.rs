//! The conflict-aware lower bound: exact on hand-solved instances where conflicts force
//! holes one after another, never above the true optimum (found by enumerating every
//! assignment, order and conflict orientation) on small random instances, and above the
//! conflict-blind bounds where conflicts dominate.

use jumbo::plan::sequence::bound::{lower_bound, min_work_s};
use jumbo::plan::sequence::clique::clique_bound;
use jumbo::plan::sequence::longest_path::{Timing, longest_path};
use jumbo::plan::sequence::model::Problem;
use jumbo::plan::sequence::order::{active_conflicts, placement};
use jumbo::plan::sequence::overlap_lp::{OverlapLp, overlap_lp};
use jumbo::plan::sequence::{
    BoomMoves, Conflict, ConflictBound, HoleTimes, Instance, SearchSettings, solve,
};
use proptest::prelude::*;

/// Holes with the given drill times; park moves 1 s, moves between holes 2 s.
fn uniform(drill_s: &[[Option<f64>; 2]], conflicts: &[(usize, usize)]) -> Instance {
    let n = drill_s.len();
    let moves = || BoomMoves {
        park_s: vec![1.0; n],
        between_s: vec![vec![2.0; n]; n],
    };
    Instance {
        holes: drill_s
            .iter()
            .enumerate()
            .map(|(h, &d)| HoleTimes {
                id: format!("H{h}"),
                drill_s: d,
                reasons: Vec::new(),
            })
            .collect(),
        moves: [moves(), moves()],
        conflicts: conflicts
            .iter()
            .map(|&(left, right)| Conflict { left, right })
            .collect(),
    }
}

/// Every ordered pair (i, j), i ≠ j, of `n` holes.
fn all_pairs(n: usize) -> Vec<(usize, usize)> {
    (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .filter(|&(i, j)| i != j)
        .collect()
}

/// All permutations of `items`.
fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
    if items.is_empty() {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for (i, &first) in items.iter().enumerate() {
        let mut rest = items.to_vec();
        rest.remove(i);
        for mut tail in permutations(&rest) {
            tail.insert(0, first);
            out.push(tail);
        }
    }
    out
}

/// The optimal makespan over every assignment, pair of orders and orientation of the
/// active conflicts, by enumeration.
fn brute_force_optimum(p: &Problem) -> f64 {
    let holes: Vec<usize> = (0..p.n)
        .filter(|&h| p.reaches(0, h) || p.reaches(1, h))
        .collect();
    let mut best = f64::INFINITY;
    for mask in 0..1u32 << holes.len() {
        let side = |i: usize| (mask >> i & 1) as usize;
        if (0..holes.len()).any(|i| !p.reaches(side(i), holes[i])) {
            continue;
        }
        let sets: [Vec<usize>; 2] = std::array::from_fn(|k| {
            (0..holes.len())
                .filter(|&i| side(i) == k)
                .map(|i| holes[i])
                .collect()
        });
        for left in permutations(&sets[0]) {
            for right in permutations(&sets[1]) {
                let orders = [left.clone(), right];
                let at = placement(p, &orders).unwrap();
                let active = active_conflicts(p, &at);
                for flips in 0..1u32 << active.len() {
                    let mut left_first = vec![true; p.conflicts.len()];
                    for (bit, &c) in active.iter().enumerate() {
                        left_first[c] = flips >> bit & 1 == 1;
                    }
                    if let Timing::Feasible(t) = longest_path(p, &orders, &at, &left_first) {
                        best = best.min(t.makespan_s);
                    }
                }
            }
        }
    }
    if best.is_finite() { best } else { 0.0 }
}

#[test]
fn holes_that_all_conflict_are_drilled_one_after_another() {
    // Three holes on either boom, 10 s each, every (left, right) pair a conflict: their
    // intervals are pairwise disjoint, so C ≥ 1 (first park move) + 3 × 10 = 31, and the
    // booms alternating (L [1, 11], R [11, 21] after waiting, L [21, 31]) achieve it. The
    // conflict-blind bound is only (3 × 12 − 2) ÷ 2 = 17.
    let ten = Some(10.0);
    let inst = uniform(&[[ten, ten]; 3], &all_pairs(3));
    let p = Problem::new(&inst).unwrap();
    let b = lower_bound(&p);
    assert!((b.half_work_s - 17.0).abs() < 1e-9, "{b:?}");
    assert!((b.conflict_s - 31.0).abs() < 1e-5, "{b:?}");
    assert!((b.best_s - 31.0).abs() < 1e-5, "{b:?}");
    assert_eq!(b.clique_holes, 3);
    assert!((brute_force_optimum(&p) - 31.0).abs() < 1e-9);
    let s = solve(&inst, &SearchSettings::default()).unwrap();
    assert!((s.makespan_s - 31.0).abs() < 1e-9, "{}", s.makespan_s);
    assert!(s.gap.abs() < 1e-6, "gap {}", s.gap);
}

#[test]
fn the_25_s_instance_is_now_bounded_exactly() {
    // tests/sequence_timing.rs' hand-solved instance: H0 left only 10 s, H1 right only
    // 10 s, H2 either boom 4 s, conflicts (H0 L, H1 R), (H2 L, H1 R), (H0 L, H2 R). The three
    // are pairwise exclusive, so the bound is 1 + 10 + 10 + 4 = 25, the optimum.
    let some = Some;
    let inst = uniform(
        &[
            [some(10.0), None],
            [None, some(10.0)],
            [some(4.0), some(4.0)],
        ],
        &[(0, 1), (2, 1), (0, 2)],
    );
    let p = Problem::new(&inst).unwrap();
    let b = lower_bound(&p);
    assert!((b.best_s - 25.0).abs() < 1e-5, "{b:?}");
    assert!((clique_bound(&p).value_s - 25.0).abs() < 1e-12);
    assert!((brute_force_optimum(&p) - 25.0).abs() < 1e-9);
}

#[test]
fn the_lp_sees_that_only_one_pair_can_overlap() {
    // Four holes on either boom, 10 s each, all pairs conflicting except (H0 L, H1 R). The
    // largest clique has three holes ({H0, H2, H3}: 1 + 30 = 31), but all four can overlap
    // only as H0 with H1, so the LP's drilling time is at least 40 − 10 = 30, plus the
    // moves the left boom needs while the right drills alone. It must beat the clique and
    // stay below the optimum.
    let ten = Some(10.0);
    let pairs: Vec<(usize, usize)> = all_pairs(4)
        .into_iter()
        .filter(|&pair| pair != (0, 1))
        .collect();
    let inst = uniform(&[[ten, ten]; 4], &pairs);
    let p = Problem::new(&inst).unwrap();
    let clique = clique_bound(&p);
    assert!((clique.value_s - 31.0).abs() < 1e-12, "{clique:?}");
    let OverlapLp::Solved { value_s, .. } = overlap_lp(&p, &min_work_s(&p), usize::MAX) else {
        panic!("LP not solved");
    };
    let optimum = brute_force_optimum(&p);
    assert!(value_s >= 31.0 - 1e-5, "LP {value_s}");
    assert!(
        value_s <= optimum + 1e-6,
        "LP {value_s} > optimum {optimum}"
    );
    let b = lower_bound(&p);
    assert!(b.best_s >= 31.0 - 1e-5, "{b:?}");
}

/// A random instance of up to 5 holes: drill 1-20 s, moves 0-8 s (asymmetric), park 0-8 s,
/// reachability and conflicts (self-pairs included) at random.
fn random_instance() -> impl Strategy<Value = Instance> {
    (1usize..=5).prop_flat_map(|n| {
        (
            prop::collection::vec((1.0f64..20.0, 0u8..8), n),
            prop::collection::vec(prop::collection::vec(0.0f64..8.0, n * n + n), 2),
            prop::collection::vec(0.0f64..1.0, n * n),
            0.0f64..1.0,
        )
            .prop_map(move |(holes, moves, draws, density)| {
                let holes: Vec<HoleTimes> = holes
                    .iter()
                    .enumerate()
                    .map(|(h, &(d, r))| HoleTimes {
                        id: format!("H{h}"),
                        // r = 0: nobody; 1-2: left only; 3-4: right only; else both.
                        drill_s: [
                            (r != 0 && !(3..=4).contains(&r)).then_some(d),
                            (r >= 3).then_some(d * 1.3),
                        ],
                        reasons: Vec::new(),
                    })
                    .collect();
                let moves = std::array::from_fn(|k| BoomMoves {
                    park_s: moves[k][n * n..].to_vec(),
                    between_s: (0..n)
                        .map(|i| moves[k][i * n..(i + 1) * n].to_vec())
                        .collect(),
                });
                let conflicts = (0..n * n)
                    .filter(|&c| draws[c] < density)
                    .map(|c| Conflict {
                        left: c / n,
                        right: c % n,
                    })
                    .collect();
                Instance {
                    holes,
                    moves,
                    conflicts,
                }
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    #[test]
    fn every_bound_is_at_most_the_brute_force_optimum(inst in random_instance()) {
        let p = Problem::new(&inst).unwrap();
        let optimum = brute_force_optimum(&p);
        let b = lower_bound(&p);
        prop_assert!(b.best_s <= optimum + 1e-6, "bound {b:?} > optimum {optimum}");
        prop_assert!(b.conflict_s <= optimum + 1e-6);
        prop_assert!(clique_bound(&p).value_s <= optimum + 1e-6);
        if let OverlapLp::Solved { value_s, .. } = overlap_lp(&p, &min_work_s(&p), usize::MAX) {
            prop_assert!(value_s <= optimum + 1e-6, "LP {value_s} > optimum {optimum}");
        }
        let old = b.single_hole_s.max(b.exclusive_s).max(b.half_work_s);
        prop_assert!(b.best_s >= old);
    }
}

#[test]
fn the_conflict_bound_beats_the_conflict_blind_ones_when_everything_conflicts() {
    // Where every pair conflicts, conflict_s is at least Σ min drill + first park (the
    // clique), above half the work, and (checked up to 4 holes) at most the optimum.
    for n in 2..=6 {
        let drills: Vec<[Option<f64>; 2]> = (0..n)
            .map(|h| [Some(5.0 + h as f64), Some(6.0 + 2.0 * h as f64)])
            .collect();
        let inst = uniform(&drills, &all_pairs(n));
        let p = Problem::new(&inst).unwrap();
        let b = lower_bound(&p);
        let expect = 1.0 + (0..n).map(|h| 5.0 + h as f64).sum::<f64>();
        assert!(b.conflict_s >= expect - 1e-5, "n {n}: {b:?}");
        assert!(b.conflict_s > b.half_work_s, "n {n}: {b:?}");
        if n <= 4 {
            let optimum = brute_force_optimum(&p);
            assert!(b.conflict_s <= optimum + 1e-6, "n {n}: {b:?} > {optimum}");
        }
        assert_ne!(b.conflict_method, ConflictBound::None);
    }
}
