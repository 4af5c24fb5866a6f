//! Tests of the safe-timeline order search (`safe_search.rs`).

use super::*;
use crate::plan::sequence::model::{Conflict, Instance, uniform_instance};

/// Stay-against-stay conflicts of instance holes, nothing else.
struct StaysOnly(Vec<Conflict>);

impl ChainConflicts for StaysOnly {
    type Error = ();
    fn table(
        &mut self,
        orders: &[Vec<usize>; BOOMS],
        chains: &[BoomChain; BOOMS],
        _exact: bool,
    ) -> Result<ConflictTable, ()> {
        use crate::plan::sequence::events::Activity;
        Ok(ConflictTable::from_fn(chains, |a, b| {
            match (chains[0].activity(a), chains[1].activity(b)) {
                (Activity::Stay(i), Activity::Stay(j)) => self.0.contains(&Conflict {
                    left: orders[0][i],
                    right: orders[1][j],
                }),
                _ => false,
            }
        }))
    }

    fn bad_moves(&self, _orders: &[Vec<usize>; BOOMS]) -> usize {
        0
    }
}

fn instance(n: usize, conflicts: Vec<Conflict>) -> Instance {
    uniform_instance(vec![1.0; n], conflicts)
}

#[test]
fn a_hole_that_blocks_the_other_boom_moves_to_the_start() {
    // Hole 0 on the left conflicts with every other hole on the right, so drilled in the
    // middle of the left round it blocks the right boom; drilled first it does not.
    let conflicts: Vec<Conflict> = (1..=6).map(|r| Conflict { left: 0, right: r }).collect();
    let inst = instance(7, conflicts.clone());
    let p = Problem::new(&inst).expect("valid");
    let mut orders = [vec![4, 5, 0, 6], vec![1, 2, 3]];
    let mut oracle = StaysOnly(conflicts);
    let chains = chains_of(&p, &orders);
    let mut t0 = oracle.table(&orders, &chains, true).expect("table");
    let start = walk_cost(&chains, &mut t0);
    let (cost, stats) = improve_safe(
        &p,
        &mut oracle,
        &mut orders,
        SafeSearchLimits {
            neighbours: 6,
            segment_max: 3,
            max_evaluations: 500,
            max_cells: u64::MAX,
        },
    )
    .expect("search");
    assert!(
        cost.makespan_s < start.makespan_s - 1.0,
        "{cost:?} {start:?}"
    );
    assert!(stats.accepted > 0);
    // Seven 10 s holes on two booms with 1 s moves: at best 4 holes on one boom.
    assert!(cost.makespan_s >= 4.0 * 11.0 - 1e-9);
    let mut all: Vec<usize> = orders.iter().flatten().copied().collect();
    all.sort_unstable();
    assert_eq!(all, (0..7).collect::<Vec<_>>());
}

proptest::proptest! {
    /// The screening's early stop never changes its verdict: `walk_beats` is the full
    /// walk's cost compared with the incumbent, for incumbents around that cost.
    #[test]
    fn a_stopped_screening_walk_gives_the_full_walks_verdict(
        holes in (0usize..6, 0usize..6),
        density in 0.0f64..0.5,
        seed in 0u64..u64::MAX,
        enforce in proptest::bool::ANY,
        bad in 0usize..3,
        inc_bad in 0usize..3,
        inc_parks in proptest::bool::ANY,
        shift in proptest::sample::select(vec![-5.0, -1e-7, -1e-10, 0.0, 1e-10, 1e-7, 5.0]),
        sum_shift in proptest::sample::select(vec![-3.0, 0.0, 3.0]),
    ) {
        let unit = |i: u64| {
            let h = (seed ^ i).wrapping_mul(0x9e37_79b9_7f4a_7c15);
            (h >> 11) as f64 / (1u64 << 53) as f64
        };
        let chain = |k: u64, m: usize| BoomChain {
            drill_s: (0..m as u64).map(|i| 50.0 + 50.0 * unit(100 * k + i)).collect(),
            transit_s: if m == 0 {
                Vec::new()
            } else {
                (0..=m as u64).map(|i| 5.0 + 20.0 * unit(1000 + 100 * k + i)).collect()
            },
        };
        let chains = [chain(0, holes.0), chain(1, holes.1)];
        let mut table = ConflictTable::from_fn(&chains, |a, b| {
            unit(5000 + ((a as u64) << 20 | b as u64)) < density
        });
        table.enforce_parks = enforce;
        let mut full = walk_cost_cells(&chains, &mut &table, &mut WalkScratch::default());
        full.bad_moves = bad;
        let incumbent = SafeCost {
            bad_moves: inc_bad,
            parks_enforced: inc_parks,
            makespan_s: if full.makespan_s.is_finite() { full.makespan_s + shift } else { 1e4 },
            finish_s: [
                full.finish_s[0].min(1e4) + shift + sum_shift,
                full.finish_s[1].min(1e4) + shift,
            ],
        };
        proptest::prop_assert_eq!(
            walk_beats(&chains, &mut &table, bad, &incumbent, &mut WalkScratch::default()),
            full.better_than(&incumbent)
        );
    }
}

proptest::proptest! {
    /// A scratch kept from walk to walk (rounds of other sizes, other tables, the screening
    /// stopped or not) gives every walk the cost a fresh one gives.
    #[test]
    fn a_reused_walk_scratch_changes_no_cost(
        rounds in proptest::collection::vec((0usize..7, 0usize..7, 0.0f64..0.5), 1..6),
        seed in 0u64..u64::MAX,
    ) {
        let unit = |i: u64| {
            let h = (seed ^ i).wrapping_mul(0x9e37_79b9_7f4a_7c15);
            (h >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut kept = WalkScratch::default();
        for (r, &(left, right, density)) in rounds.iter().enumerate() {
            let salt = 1_000_000 * r as u64;
            let chain = |k: u64, m: usize| BoomChain {
                drill_s: (0..m as u64).map(|i| 50.0 + 50.0 * unit(salt + 100 * k + i)).collect(),
                transit_s: if m == 0 {
                    Vec::new()
                } else {
                    (0..=m as u64).map(|i| 5.0 + 20.0 * unit(salt + 1000 + 100 * k + i)).collect()
                },
            };
            let chains = [chain(0, left), chain(1, right)];
            let table = ConflictTable::from_fn(&chains, |a, b| {
                unit(salt + 5000 + ((a as u64) << 20 | b as u64)) < density
            });
            let fresh = walk_cost_cells(&chains, &mut &table, &mut WalkScratch::default());
            let reused = walk_cost_cells(&chains, &mut &table, &mut kept);
            proptest::prop_assert_eq!(reused, fresh);
            // A screening walk against a slightly better incumbent stops early, leaving the
            // scratch half used for the next round.
            let mut incumbent = fresh;
            incumbent.makespan_s -= 1.0;
            walk_beats(&chains, &mut &table, 0, &incumbent, &mut kept);
        }
    }
}
