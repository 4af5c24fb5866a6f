//! The safe-timeline order search on random rounds: whatever it returns is a real safe
//! schedule of the same holes, never worse than where it started, and its cost is what the
//! walk gives those orders.
//!
//! Conflicts are random but *by what the activities are* (a stay at a hole, a park, a move
//! between two spots), as the plan's clearance gives them, so that a hole keeps its
//! conflicts wherever the search puts it.

use jumbo::plan::sequence::events::{Activity, BoomChain, span};
use jumbo::plan::sequence::grid::ConflictTable;
use jumbo::plan::sequence::model::Problem;
use jumbo::plan::sequence::safe_search::{
    ChainConflicts, SafeSearchLimits, chains_of, improve_safe, walk_cost,
};
use jumbo::plan::sequence::walk::walk_table;
use jumbo::plan::sequence::{BoomMoves, HoleTimes, Instance};
use proptest::prelude::*;

/// Spot of an activity: 0..n a hole, n the park; a move is (from, to).
#[derive(Clone, Copy, PartialEq)]
enum Spot {
    Stand(usize),
    Move(usize, usize),
}

/// Random conflicts by spot, from a seed (an LCG hash, deterministic).
#[derive(Clone, Debug)]
struct RandomClearance {
    n: usize,
    seed: u64,
    /// Probability, in 1/256, that two stands conflict; moves are a quarter as likely.
    density: u64,
    parks: bool,
}

impl RandomClearance {
    fn hash(&self, a: u64, b: u64) -> u64 {
        let mut x = self.seed ^ a.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ b.rotate_left(29);
        x ^= x >> 33;
        x = x.wrapping_mul(0xff51_afd7_ed55_8ccd);
        x ^= x >> 33;
        x & 0xff
    }

    fn clash(&self, l: Spot, r: Spot) -> bool {
        let w = self.n as u64 + 1;
        let code = |s: Spot| match s {
            Spot::Stand(h) => h as u64,
            Spot::Move(f, t) => w + f as u64 * w + t as u64,
        };
        let park = matches!(l, Spot::Stand(h) if h == self.n)
            || matches!(r, Spot::Stand(h) if h == self.n);
        if park && !self.parks {
            return false;
        }
        let d = match (l, r) {
            (Spot::Stand(_), Spot::Stand(_)) => self.density,
            _ => self.density / 4,
        };
        self.hash(code(l), code(r)) < d
    }

    fn spots(&self, order: &[usize], chain: &BoomChain) -> Vec<Spot> {
        let (n, m) = (self.n, order.len());
        (0..chain.activities())
            .map(|j| match chain.activity(j) {
                Activity::Park => Spot::Stand(n),
                Activity::Stay(i) => Spot::Stand(order[i]),
                Activity::Transit(i) => Spot::Move(
                    if i == 0 { n } else { order[i - 1] },
                    if i == m { n } else { order[i] },
                ),
            })
            .collect()
    }
}

impl ChainConflicts for RandomClearance {
    type Error = ();

    fn table(
        &mut self,
        orders: &[Vec<usize>; 2],
        chains: &[BoomChain; 2],
        _exact: bool,
    ) -> Result<ConflictTable, ()> {
        let (l, r) = (
            self.spots(&orders[0], &chains[0]),
            self.spots(&orders[1], &chains[1]),
        );
        Ok(ConflictTable::from_fn(chains, |a, b| {
            self.clash(l[a], r[b])
        }))
    }

    fn bad_moves(&self, _orders: &[Vec<usize>; 2]) -> usize {
        0
    }
}

fn round() -> impl Strategy<Value = (Instance, [Vec<usize>; 2], RandomClearance)> {
    (2usize..9, any::<u64>(), 0u64..120, any::<bool>()).prop_flat_map(
        |(n, seed, density, parks)| {
            (
                prop::collection::vec((10.0f64..100.0, 0u8..4), n),
                prop::collection::vec(1.0f64..10.0, 2 * n * n + 2 * n),
            )
                .prop_map(move |(holes, moves)| {
                    // Reach: 0 both, 1 left only, 2 right only, 3 both.
                    let holes: Vec<HoleTimes> = holes
                        .iter()
                        .enumerate()
                        .map(|(h, &(d, reach))| HoleTimes {
                            id: format!("H{h}"),
                            drill_s: [(reach != 2).then_some(d), (reach != 1).then_some(d)],
                            reasons: Vec::new(),
                        })
                        .collect();
                    let moves = std::array::from_fn(|k| {
                        let base = k * (n * n + n);
                        BoomMoves {
                            park_s: moves[base..base + n].to_vec(),
                            between_s: (0..n)
                                .map(|i| moves[base + n + i * n..base + n + (i + 1) * n].to_vec())
                                .collect(),
                        }
                    });
                    // Start: each hole on the first boom that reaches it, in index order.
                    let mut orders = [Vec::new(), Vec::new()];
                    for (h, hole) in holes.iter().enumerate() {
                        let k = usize::from(hole.drill_s[0].is_none());
                        orders[k].push(h);
                    }
                    let inst = Instance {
                        holes,
                        moves,
                        conflicts: Vec::new(),
                    };
                    let oracle = RandomClearance {
                        n,
                        seed,
                        density,
                        parks,
                    };
                    (inst, orders, oracle)
                })
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn the_search_returns_a_safe_schedule_no_worse_than_its_start(
        (inst, start, oracle) in round()
    ) {
        let p = Problem::new(&inst).unwrap();
        let mut c = oracle.clone();
        let chains0 = chains_of(&p, &start);
        let mut t0 = c.table(&start, &chains0, true).unwrap();
        let before = walk_cost(&chains0, &mut t0);
        let mut orders = start.clone();
        let limits = SafeSearchLimits { neighbours: 4, segment_max: 3, max_evaluations: 400, max_cells: u64::MAX, restarts: true };
        let (after, _) = improve_safe(&p, &mut c, &mut orders, limits).unwrap();
        // The same holes, each once, on a boom that reaches it.
        let mut all: Vec<usize> = orders.iter().flatten().copied().collect();
        all.sort_unstable();
        prop_assert_eq!(all, (0..p.n).collect::<Vec<_>>());
        for (k, o) in orders.iter().enumerate() {
            for &h in o {
                prop_assert!(p.reaches(k, h), "hole {} on boom {}", h, k);
            }
        }
        // Never worse, and its cost is the walk's on the returned orders.
        prop_assert!(!before.better_than(&after), "{:?} then {:?}", before, after);
        let chains = chains_of(&p, &orders);
        let mut table = c.table(&orders, &chains, true).unwrap();
        let again = walk_cost(&chains, &mut table);
        prop_assert_eq!(again, after);
        // A finite cost is a real safe schedule: every conflict it enforces is apart.
        if after.makespan_s.is_finite() {
            table.enforce_parks = after.parks_enforced;
            let times = walk_table(&chains, &table).unwrap();
            let (hard, parks) = table.conflicts();
            let enforced = hard.iter().chain(parks.iter().filter(|_| after.parks_enforced));
            for x in enforced {
                let (l, r) = (span(&times[0], x.left), span(&times[1], x.right));
                prop_assert!(l.1 <= r.0 + 1e-6 || r.1 <= l.0 + 1e-6, "{:?} {:?} {:?}", x, l, r);
            }
        }
    }
}
