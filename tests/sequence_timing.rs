//! The schedule's timing: Clarabel's LP against an independent longest path (Bellman-Ford
//! over the constraint list, written here from the instance alone), a hand-solved instance,
//! conflict cycles, and bad instances.

use jumbo::plan::sequence::{
    BoomMoves, Conflict, HoleTimes, Instance, InstanceError, Outcome, ScheduleError,
    SearchSettings, Sequence, SyntheticSpec, evaluate, solve, synthetic,
};

/// Earliest starts by Bellman-Ford over s_v ≥ s_u + w, s ≥ release; `None` on a cycle.
fn bellman_ford(inst: &Instance, seq: &Sequence) -> Option<(Vec<f64>, f64)> {
    let n = inst.holes.len();
    let drill = |k: usize, h: usize| inst.holes[h].drill_s[k].unwrap_or(f64::NAN);
    let mut side = vec![None; n];
    let mut start = vec![f64::NAN; n];
    let mut edges: Vec<(usize, usize, f64)> = Vec::new();
    for (k, order) in seq.orders.iter().enumerate() {
        for (i, &h) in order.iter().enumerate() {
            side[h] = Some(k);
            start[h] = if i == 0 { inst.moves[k].park_s[h] } else { 0.0 };
            if let Some(&v) = order.get(i + 1) {
                edges.push((h, v, drill(k, h) + inst.moves[k].between_s[h][v]));
            }
        }
    }
    for (c, conflict) in inst.conflicts.iter().enumerate() {
        let (a, b) = (conflict.left, conflict.right);
        if a != b && side[a] == Some(0) && side[b] == Some(1) {
            if seq.left_first[c] {
                edges.push((a, b, drill(0, a)));
            } else {
                edges.push((b, a, drill(1, b)));
            }
        }
    }
    for round in 0..=n {
        let mut changed = false;
        for &(u, v, w) in &edges {
            if start[u] + w > start[v] + 1e-12 {
                start[v] = start[u] + w;
                changed = true;
            }
        }
        if !changed {
            let makespan = (0..n)
                .filter_map(|h| side[h].map(|k| start[h] + drill(k, h)))
                .fold(0.0, f64::max);
            return Some((start, makespan));
        }
        if round == n {
            break;
        }
    }
    None
}

/// A random sequence: random assignment among reaching booms, random orders, and the
/// orientation of a random merge of the two orders (always acyclic).
fn random_sequence(inst: &Instance, seed: u64) -> Sequence {
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move |m: usize| {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) as usize) % m.max(1)
    };
    let mut orders: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
    for (h, hole) in inst.holes.iter().enumerate() {
        match hole.drill_s {
            [Some(_), Some(_)] => orders[next(2)].push(h),
            [Some(_), None] => orders[0].push(h),
            [None, Some(_)] => orders[1].push(h),
            [None, None] => {}
        }
    }
    for order in orders.iter_mut() {
        for i in (1..order.len()).rev() {
            order.swap(i, next(i + 1));
        }
    }
    let mut rank = vec![0; inst.holes.len()];
    let (mut i, mut j, mut r) = (0, 0, 0);
    while i < orders[0].len() || j < orders[1].len() {
        let left = j >= orders[1].len() || (i < orders[0].len() && next(2) == 0);
        let h = if left {
            i += 1;
            orders[0][i - 1]
        } else {
            j += 1;
            orders[1][j - 1]
        };
        rank[h] = r;
        r += 1;
    }
    let left_first = inst
        .conflicts
        .iter()
        .map(|c| rank[c.left] < rank[c.right])
        .collect();
    Sequence { orders, left_first }
}

#[test]
fn clarabel_timing_lp_equals_independent_longest_path_on_random_instances() {
    for seed in 0..8u64 {
        let mut spec = SyntheticSpec::new(10 + 5 * seed as usize, seed);
        spec.conflict_fraction = 0.4;
        spec.unreachable_fraction = 0.1;
        let inst = synthetic(&spec);
        let seq = random_sequence(&inst, seed);
        let (start, makespan) = bellman_ford(&inst, &seq).expect("a merge orientation is acyclic");
        let Ok(Outcome::Scheduled(s)) = evaluate(&inst, &seq, true) else {
            panic!("seed {seed}: a merge orientation must be feasible");
        };
        let lp = s.lp.as_ref().expect("LP was requested");
        assert_eq!(lp.status, "Solved", "seed {seed}");
        assert!(
            (lp.makespan_s - makespan).abs() <= 1e-6,
            "seed {seed}: LP {} vs {makespan}",
            lp.makespan_s
        );
        assert!(
            (s.makespan_s - makespan).abs() <= 1e-9,
            "seed {seed}: longest path {}",
            s.makespan_s
        );
        for hole in &s.holes {
            assert!(
                (hole.start_s - start[hole.hole]).abs() <= 1e-9,
                "seed {seed}: hole {}",
                hole.hole
            );
        }
        assert!(
            lp.max_start_diff_s <= 1e-6,
            "seed {seed}: LP starts differ by {}",
            lp.max_start_diff_s
        );
    }
}

#[test]
fn solved_schedules_pass_the_lp_cross_check() {
    for seed in 0..4u64 {
        let mut spec = SyntheticSpec::new(40, 100 + seed);
        spec.conflict_fraction = 0.3;
        let s = solve(&synthetic(&spec), &SearchSettings::default()).unwrap();
        let lp = s.lp.as_ref().expect("checked by default");
        assert_eq!(lp.status, "Solved");
        assert!((lp.makespan_s - s.makespan_s).abs() <= 1e-6, "seed {seed}");
        assert!(
            lp.max_start_diff_s <= 1e-6,
            "seed {seed}: {}",
            lp.max_start_diff_s
        );
    }
}

/// n holes, each with the given drill times; park moves 1 s, moves between holes 2 s.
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

#[test]
fn three_mutually_conflicting_holes_take_25_s() {
    // H0: left only, 10 s. H1: right only, 10 s. H2: either boom, 4 s. Park moves 1 s,
    // moves 2 s. Conflicts: (H0 L, H1 R), (H2 L, H1 R), (H0 L, H2 R). Wherever H2 goes, the
    // three intervals are pairwise disjoint (same boom or a conflict), so the makespan is at
    // least 1 (first park move) + 10 + 10 + 4 = 25. H2 on the left achieves it:
    // L: H2 [1, 5]; R: H1 [5, 15] (waits for H2); L: H0 [15, 25] (waits for H1). H2 on the
    // right cannot: H0 must avoid both right holes, and the 2 s move between them is too
    // short for H0, so some boom ends at 27.
    let some = Some;
    let inst = uniform(
        &[
            [some(10.0), None],
            [None, some(10.0)],
            [some(4.0), some(4.0)],
        ],
        &[(0, 1), (2, 1), (0, 2)],
    );
    let s = solve(&inst, &SearchSettings::default()).unwrap();
    assert!(
        (s.makespan_s - 25.0).abs() < 1e-9,
        "makespan {}",
        s.makespan_s
    );
    assert_eq!(s.sequence.orders[1], vec![1]);
    let h2 = s.holes.iter().find(|h| h.hole == 2).unwrap();
    assert_eq!(h2.boom.name(), "left");
    assert_eq!(s.conflicts_resolved, 2);
}

/// L-only holes 0, 1 and R-only holes 2, 3; conflicts (0 L, 3 R) and (1 L, 2 R).
fn crossed() -> Instance {
    let some = Some;
    uniform(
        &[
            [some(10.0), None],
            [some(10.0), None],
            [None, some(10.0)],
            [None, some(10.0)],
        ],
        &[(0, 3), (1, 2)],
    )
}

#[test]
fn a_cyclic_orientation_is_infeasible_and_names_the_cycle() {
    // 3 before 0, 0 then 1 on the left, 1 before 2, 2 then 3 on the right: a circle.
    let seq = Sequence {
        orders: [vec![0, 1], vec![2, 3]],
        left_first: vec![false, true],
    };
    match evaluate(&crossed(), &seq, true).unwrap() {
        Outcome::Infeasible { cycle, reason } => {
            let mut sorted = cycle.clone();
            sorted.sort();
            assert_eq!(sorted, ["H0", "H1", "H2", "H3"], "{reason}");
        }
        Outcome::Scheduled(s) => panic!("cyclic orientation timed at {}", s.makespan_s),
    }
}

#[test]
fn an_instance_with_a_conflict_cycle_is_still_feasible() {
    // The same orders oriented 0 before 3 and 2 before 1 need no waiting: both booms run
    // 1 + 10 + 2 + 10 = 23 s, which is also the bound. The solver must find a feasible
    // orientation rather than report the instance infeasible.
    let inst = crossed();
    let acyclic = Sequence {
        orders: [vec![0, 1], vec![2, 3]],
        left_first: vec![true, false],
    };
    let Outcome::Scheduled(s) = evaluate(&inst, &acyclic, true).unwrap() else {
        panic!("acyclic orientation reported infeasible");
    };
    assert!((s.makespan_s - 23.0).abs() < 1e-9);
    let solved = solve(&inst, &SearchSettings::default()).unwrap();
    assert!(
        (solved.makespan_s - 23.0).abs() < 1e-9,
        "{}",
        solved.makespan_s
    );
    assert!((solved.lower_bound.best_s - 23.0).abs() < 1e-9);
}

#[test]
fn instance_round_trips_through_json_and_rejects_typos() {
    let inst = synthetic(&SyntheticSpec::new(12, 3));
    let text = serde_json::to_string(&inst).unwrap();
    let back: Instance = serde_json::from_str(&text).unwrap();
    assert_eq!(back, inst);
    let typo = text.replacen("\"conflicts\"", "\"conflict\"", 1);
    assert!(serde_json::from_str::<Instance>(&typo).is_err());
}

#[test]
fn bad_instances_are_errors_with_the_numbers() {
    let mut inst = crossed();
    inst.holes[2].drill_s[1] = Some(-3.0);
    let err = solve(&inst, &SearchSettings::default()).unwrap_err();
    assert!(
        matches!(
            err,
            ScheduleError::Instance(InstanceError::BadDrillTime {
                hole: 2,
                boom: 1,
                ..
            })
        ),
        "{err}"
    );
    let mut inst = crossed();
    inst.moves[0].between_s[1].pop();
    let err = solve(&inst, &SearchSettings::default()).unwrap_err();
    assert!(
        err.to_string()
            .contains("between_s[1] has 3 entries, expected 4"),
        "{err}"
    );
    let mut inst = crossed();
    inst.conflicts.push(Conflict { left: 0, right: 9 });
    let err = solve(&inst, &SearchSettings::default()).unwrap_err();
    assert!(
        matches!(
            err,
            ScheduleError::Instance(InstanceError::ConflictIndex { hole: 9, .. })
        ),
        "{err}"
    );
}

#[test]
fn a_sequence_that_puts_a_hole_on_a_boom_that_cannot_reach_it_is_rejected() {
    let seq = Sequence {
        orders: [vec![0, 1, 2], vec![3]],
        left_first: vec![true, true],
    };
    let err = evaluate(&crossed(), &seq, false).unwrap_err();
    assert!(err.to_string().contains("hole 2 is on boom 0"), "{err}");
}
