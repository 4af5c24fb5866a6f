//! The schedule search: every reachable hole exactly once on a boom that reaches it, no
//! conflicting pair ever overlapped, the search beats its starting point, the exact
//! orientation search matches brute force, and the bound is a bound.

use jumbo::plan::sequence::decode::Decoder;
use jumbo::plan::sequence::longest_path::{Timing, longest_path, longest_path_active};
use jumbo::plan::sequence::model::Problem;
use jumbo::plan::sequence::order::{active_conflicts, placement};
use jumbo::plan::sequence::{
    Instance, Outcome, Schedule, SearchSettings, Sequence, SyntheticSpec, evaluate, solve,
    synthetic,
};
use proptest::prelude::*;

fn spec(holes: usize, seed: u64, conflicts: f64, unreachable: f64) -> SyntheticSpec {
    SyntheticSpec {
        conflict_fraction: conflicts,
        unreachable_fraction: unreachable,
        ..SyntheticSpec::new(holes, seed)
    }
}

/// Every active conflict's intervals are disjoint, and each boom's holes follow each other
/// with the move in between.
fn check_feasible(inst: &Instance, s: &Schedule) -> Result<(), String> {
    let mut placed = vec![None; inst.holes.len()];
    for h in &s.holes {
        placed[h.hole] = Some((h.boom.name(), h.start_s, h.end_s));
    }
    for c in &inst.conflicts {
        if let (Some(("left", sa, ea)), Some(("right", sb, eb))) = (placed[c.left], placed[c.right])
        {
            if c.left != c.right && sb < ea - 1e-9 && sa < eb - 1e-9 {
                return Err(format!(
                    "conflict {c:?} overlaps: [{sa}, {ea}] and [{sb}, {eb}]"
                ));
            }
        }
    }
    for (k, order) in s.sequence.orders.iter().enumerate() {
        for w in order.windows(2) {
            let (_, _, end) = placed[w[0]].ok_or("unplaced")?;
            let (_, start, _) = placed[w[1]].ok_or("unplaced")?;
            let need = end + inst.moves[k].between_s[w[0]][w[1]];
            if start < need - 1e-9 {
                return Err(format!(
                    "boom {k}: hole {} starts at {start} before {need}",
                    w[1]
                ));
            }
        }
    }
    Ok(())
}

#[test]
fn conflicting_pairs_never_overlap_on_random_instances() {
    for seed in 0..10u64 {
        let inst = synthetic(&spec(20 + 4 * seed as usize, seed, 0.4, 0.05));
        let s = solve(&inst, &SearchSettings::default()).unwrap();
        check_feasible(&inst, &s).unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        assert!(
            s.makespan_s >= s.lower_bound.best_s - 1e-9,
            "seed {seed}: below the bound"
        );
    }
}

#[test]
fn dense_conflicts_use_the_flip_search_and_stay_feasible() {
    let inst = synthetic(&spec(120, 11, 0.6, 0.0));
    let s = solve(
        &inst,
        &SearchSettings {
            max_exhaustive: 0,
            ..SearchSettings::default()
        },
    )
    .unwrap();
    check_feasible(&inst, &s).unwrap();
    assert!(s.conflicts_resolved > 0);
    let lp = s.lp.as_ref().unwrap();
    assert_eq!(lp.status, "Solved");
    assert!(lp.max_start_diff_s <= 1e-6, "{}", lp.max_start_diff_s);
}

#[test]
fn local_search_improves_on_the_greedy_construction_at_50_holes() {
    let s = solve(
        &synthetic(&SyntheticSpec::new(50, 7)),
        &SearchSettings::default(),
    )
    .unwrap();
    let r = s.search.as_ref().unwrap();
    assert!(
        r.local_search_s < r.constructive_s - 1.0,
        "{} vs {}",
        r.local_search_s,
        r.constructive_s
    );
    assert!(s.makespan_s <= r.local_search_s + 1e-9);
    assert!(s.gap < 0.05, "gap {}", s.gap);
}

#[test]
fn exact_orientation_equals_brute_force_over_all_orientations() {
    let mut checked = 0;
    for seed in 0..30u64 {
        let inst = synthetic(&spec(16, 200 + seed, 0.5, 0.0));
        let s = solve(&inst, &SearchSettings::default()).unwrap();
        let p = Problem::new(&inst).unwrap();
        let at = placement(&p, &s.sequence.orders).unwrap();
        let active = jumbo::plan::sequence::order::active_conflicts(&p, &at);
        if active.is_empty() || active.len() > 10 {
            continue;
        }
        checked += 1;
        let mut best = f64::INFINITY;
        for mask in 0..1u32 << active.len() {
            let mut lf = s.sequence.left_first.clone();
            for (bit, &c) in active.iter().enumerate() {
                lf[c] = mask >> bit & 1 == 1;
            }
            let seq = Sequence {
                orders: s.sequence.orders.clone(),
                left_first: lf,
            };
            if let Outcome::Scheduled(t) = evaluate(&inst, &seq, false).unwrap() {
                best = best.min(t.makespan_s);
            }
        }
        assert!(
            (s.makespan_s - best).abs() < 1e-9,
            "seed {seed}: {} vs brute force {best}",
            s.makespan_s
        );
    }
    assert!(
        checked >= 5,
        "only {checked} instances had active conflicts"
    );
}

#[test]
fn decoder_times_equal_the_longest_path_of_its_orientation() {
    for seed in 0..10u64 {
        let inst = synthetic(&spec(40, 300 + seed, 0.5, 0.1));
        let p = Problem::new(&inst).unwrap();
        let orders = jumbo::plan::sequence::construct::greedy(&p);
        let mut dec = Decoder::new(&p);
        let d = dec.run(&p, &orders);
        let at = placement(&p, &orders).unwrap();
        let Timing::Feasible(t) = longest_path(&p, &orders, &at, &dec.left_first(&p)) else {
            panic!("seed {seed}: decoded orientation has a cycle");
        };
        assert!((t.makespan_s - d.makespan_s).abs() < 1e-9, "seed {seed}");
        for h in orders.iter().flatten() {
            assert!(
                (t.start_s[*h] - dec.start_s()[*h]).abs() < 1e-9,
                "seed {seed}, hole {h}"
            );
        }
    }
}

#[test]
fn the_longest_path_over_the_active_conflicts_is_the_longest_path() {
    // Random orientations of every conflict, cycles included: the same times, or the same
    // cycle.
    let mut cycles = 0;
    for seed in 0..40u64 {
        let inst = synthetic(&spec(30, 500 + seed, 0.5, 0.1));
        let p = Problem::new(&inst).unwrap();
        let orders = jumbo::plan::sequence::construct::greedy(&p);
        let at = placement(&p, &orders).unwrap();
        let active = active_conflicts(&p, &at);
        let left_first: Vec<bool> = (0..inst.conflicts.len())
            .map(|c| (c as u64 * 0x9e37_79b9 + seed).count_ones() % 2 == 0)
            .collect();
        let all = longest_path(&p, &orders, &at, &left_first);
        cycles += usize::from(matches!(all, Timing::Cycle(_)));
        // Unscheduled holes start at NaN, so compare what is printed.
        let ours = longest_path_active(&p, &orders, &at, &active, &left_first);
        assert_eq!(format!("{ours:?}"), format!("{all:?}"), "seed {seed}");
    }
    assert!(
        cycles > 0 && cycles < 40,
        "{cycles} of 40 orientations had a cycle"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    #[test]
    fn every_reachable_hole_is_scheduled_once_on_a_boom_that_reaches_it(
        holes in 0usize..40,
        seed in any::<u64>(),
        conflicts in 0.0f64..0.6,
        unreachable in 0.0f64..0.3,
    ) {
        let inst = synthetic(&spec(holes, seed, conflicts, unreachable));
        let s = solve(&inst, &SearchSettings::default()).unwrap();
        let mut seen = vec![0usize; holes];
        for h in &s.holes {
            seen[h.hole] += 1;
            let k = usize::from(h.boom.name() == "right");
            prop_assert!(inst.holes[h.hole].drill_s[k].is_some(), "hole {} on a boom that cannot reach it", h.hole);
        }
        for (h, hole) in inst.holes.iter().enumerate() {
            let reachable = hole.drill_s.iter().any(Option::is_some);
            prop_assert_eq!(seen[h], usize::from(reachable), "hole {}", h);
            let reported = s.unreachable.iter().filter(|u| u.hole == h).count();
            prop_assert_eq!(reported, usize::from(!reachable));
        }
        for u in &s.unreachable {
            prop_assert!(!u.reasons.is_empty(), "reasons lost for {}", u.id);
        }
        prop_assert!(check_feasible(&inst, &s).is_ok());
        prop_assert!(s.makespan_s >= s.lower_bound.best_s - 1e-9);
    }
}

/// A random relocation of one hole (to a boom that reaches it), from an xorshift stream.
fn relocate_one(p: &Problem, orders: &mut [Vec<usize>; 2], state: &mut u64) {
    let mut draw = |below: usize| {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        (*state % below.max(1) as u64) as usize
    };
    let total = orders[0].len() + orders[1].len();
    if total == 0 {
        return;
    }
    let at = draw(total);
    let (k, i) = if at < orders[0].len() {
        (0, at)
    } else {
        (1, at - orders[0].len())
    };
    let h = orders[k].remove(i);
    let kk = if p.reaches(1 - k, h) && draw(2) == 1 {
        1 - k
    } else {
        k
    };
    let to = draw(orders[kk].len() + 1);
    orders[kk].insert(to, h);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    /// The search's resumed, cut-short decode gives exactly what a fresh decode gives,
    /// and cuts short only orders a fresh decode shows cannot beat the incumbent.
    #[test]
    fn resumed_decodes_equal_fresh_ones(
        holes in 1usize..40,
        seed in any::<u64>(),
        conflicts in 0.0f64..0.6,
    ) {
        let inst = synthetic(&spec(holes, seed, conflicts, 0.1));
        let p = Problem::new(&inst).unwrap();
        let mut orders = jumbo::plan::sequence::construct::greedy(&p);
        let mut dec = Decoder::new(&p);
        let mut incumbent = dec.run(&p, &orders);
        let never = jumbo::plan::sequence::decode::Decoded {
            makespan_s: f64::INFINITY,
            finish_s: [f64::INFINITY; 2],
        };
        let mut state = seed | 1;
        for step in 0..60 {
            // One to three relocations: the candidates differ from the kept run in one place
            // or in several.
            let mut candidate = orders.clone();
            for _ in 0..=(step % 3) {
                relocate_one(&p, &mut candidate, &mut state);
            }
            let mut fresh_dec = Decoder::new(&p);
            let fresh = fresh_dec.run(&p, &candidate);
            let whole = dec.try_run(&p, &candidate, &never);
            prop_assert_eq!(whole, Some(fresh), "step {}", step);
            for h in candidate.iter().flatten() {
                prop_assert_eq!(dec.start_s()[*h].to_bits(), fresh_dec.start_s()[*h].to_bits());
            }
            prop_assert_eq!(dec.left_first(&p), fresh_dec.left_first(&p), "step {}", step);
            match dec.try_run(&p, &candidate, &incumbent) {
                None => prop_assert!(!fresh.better_than(&incumbent), "step {}: cut short a better one", step),
                Some(d) => prop_assert_eq!(d, fresh),
            }
            if fresh.better_than(&incumbent) || step % 7 == 0 {
                // keep() takes the last run's orders: decode them to the end first.
                prop_assert_eq!(dec.try_run(&p, &candidate, &never), Some(fresh));
                dec.keep(&candidate);
                incumbent = fresh;
                orders = candidate;
            }
        }
    }
}
