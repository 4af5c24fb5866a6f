//! Tests of the safe-timeline order search (`safe_search.rs`).

use super::*;
use crate::plan::sequence::model::{Conflict, Instance, uniform_instance};

/// The grid tests' hash of (seed, i) in [0, 1).
fn unit(seed: u64, i: u64) -> f64 {
    crate::plan::sequence::grid::tests::unit(seed, 0, i as usize)
}

/// Stay-against-stay conflicts, and the left boom's park against the right boom's stays at
/// some holes.
struct WithParks {
    stays: Vec<Conflict>,
    /// Holes whose stay on the right boom the left boom's park blocks.
    left_park_blocks: Vec<usize>,
}

impl ChainConflicts for WithParks {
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
                (Activity::Stay(i), Activity::Stay(j)) => self.stays.contains(&Conflict {
                    left: orders[0][i],
                    right: orders[1][j],
                }),
                (Activity::Park, Activity::Stay(j)) => {
                    self.left_park_blocks.contains(&orders[1][j])
                }
                _ => false,
            }
        }))
    }

    fn bad_moves(&self, _orders: &[Vec<usize>; BOOMS]) -> usize {
        0
    }
}

/// Stay-against-stay conflicts of instance holes, nothing else.
fn stays_only(stays: Vec<Conflict>) -> WithParks {
    WithParks {
        stays,
        left_park_blocks: Vec::new(),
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
    let mut oracle = stays_only(conflicts);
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
            restarts: true,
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
        cross_shift in proptest::sample::select(vec![-1i64, 0, 1]),
    ) {
        let unit = |i: u64| unit(seed, i);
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
        let mut full = walk_cost_cells(&chains, &mut &table, None, &mut WalkScratch::default());
        full.bad_moves = bad;
        let incumbent = SafeCost {
            bad_moves: inc_bad,
            parks_enforced: inc_parks,
            park_crossings: if inc_parks {
                0
            } else {
                u32::try_from((i64::from(full.park_crossings.min(10)) + cross_shift).max(0)).unwrap_or(0)
            },
            makespan_s: if full.makespan_s.is_finite() { full.makespan_s + shift } else { 1e4 },
            finish_s: [
                full.finish_s[0].min(1e4) + shift + sum_shift,
                full.finish_s[1].min(1e4) + shift,
            ],
        };
        proptest::prop_assert_eq!(
            walk_beats(&chains, &mut &table, bad, &incumbent, None, &mut WalkScratch::default()),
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
        let unit = |i: u64| unit(seed, i);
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
            let fresh = walk_cost_cells(&chains, &mut &table, None, &mut WalkScratch::default());
            let reused = walk_cost_cells(&chains, &mut &table, None, &mut kept);
            proptest::prop_assert_eq!(reused, fresh);
            // A screening walk against a slightly better incumbent stops early, leaving the
            // scratch half used for the next round.
            let mut incumbent = fresh;
            incumbent.makespan_s -= 1.0;
            walk_beats(&chains, &mut &table, 0, &incumbent, None, &mut kept);
        }
    }
}

/// A round of labelled holes, each boom's order a list of labels (label `PARK` is the
/// park): drill and move times and every clash are functions of what the activities are,
/// so two rounds whose orders share a prefix share those activities' cells and times.
mod labelled {
    use super::*;

    pub const PARK: usize = usize::MAX;

    /// What activity j of boom k's order is: (from, to), equal for a stay.
    fn what(order: &[usize], j: usize) -> (usize, usize) {
        let spot = |i: usize| if i < order.len() { order[i] } else { PARK };
        if j % 2 == 0 {
            let s = if j == 0 { PARK } else { spot(j / 2 - 1) };
            (s, s)
        } else {
            let i = j / 2;
            (if i == 0 { PARK } else { order[i - 1] }, spot(i))
        }
    }

    fn key(k: usize, (a, b): (usize, usize)) -> u64 {
        let f = |x: usize| if x == PARK { 999 } else { x as u64 };
        (k as u64) << 40 | f(a) << 20 | f(b)
    }

    pub fn chains(seed: u64, orders: &[Vec<usize>; BOOMS]) -> [BoomChain; BOOMS] {
        std::array::from_fn(|k| {
            let o = &orders[k];
            let m = o.len();
            BoomChain {
                drill_s: o
                    .iter()
                    .map(|&h| 50.0 + 50.0 * unit(seed, key(k, (h, h))))
                    .collect(),
                transit_s: if m == 0 {
                    Vec::new()
                } else {
                    (0..=m)
                        .map(|i| 5.0 + 20.0 * unit(seed ^ 77, key(k, what(o, 2 * i + 1))))
                        .collect()
                },
            }
        })
    }

    pub fn table(seed: u64, orders: &[Vec<usize>; BOOMS], density: f64) -> ConflictTable {
        let chains = chains(seed, orders);
        ConflictTable::from_fn(&chains, |a, b| {
            let (x, y) = (key(0, what(&orders[0], a)), key(1, what(&orders[1], b)));
            unit(seed ^ 5555, x.wrapping_mul(31) ^ y) < density
        })
    }
}

proptest::proptest! {
    /// A walk that replays the first steps of an incumbent's walk (the steps its chains
    /// share, [`WalkPath::shared_steps`]) finds the cost, and the screening verdict, of the
    /// walk from the start, for candidates that keep a prefix of each boom's order and
    /// change the rest.
    #[test]
    fn a_walk_resumed_from_the_incumbents_path_is_the_walk_from_the_start(
        sizes in (0usize..7, 0usize..7),
        keep in (0usize..8, 0usize..8),
        new_sizes in (0usize..4, 0usize..4),
        density in 0.0f64..0.4,
        seed in 0u64..u64::MAX,
        shift in proptest::sample::select(vec![-5.0, 0.0, 5.0]),
    ) {
        use crate::plan::sequence::walk::first_differing;
        use labelled::*;
        let own: [Vec<usize>; BOOMS] = [(0..sizes.0).collect(), (10..10 + sizes.1).collect()];
        // Each boom keeps a prefix of its order and appends other holes (shuffled labels).
        let cand: [Vec<usize>; BOOMS] = std::array::from_fn(|k| {
            let keep = [keep.0, keep.1][k].min(own[k].len());
            let extra = [new_sizes.0, new_sizes.1][k];
            let mut o = own[k][..keep].to_vec();
            let mut rest: Vec<usize> = (20 * (k + 1)..20 * (k + 1) + extra)
                .chain(own[k][keep..].iter().copied())
                .collect();
            rest.sort_by(|&a, &b| unit(seed, a as u64).total_cmp(&unit(seed, b as u64)));
            o.extend(rest);
            o
        });
        let (own_chains, cand_chains) = (chains(seed, &own), chains(seed, &cand));
        let (own_table, cand_table) = (table(seed, &own, density), table(seed, &cand, density));
        let mut scratch = WalkScratch::default();
        let inc = walk_cost_cells(&own_chains, &mut &own_table, None, &mut scratch);
        proptest::prop_assume!(inc.makespan_s.is_finite());
        let path = scratch.path(inc.parks_enforced);
        let resume = Resume { path: &path, steps: path.shared_steps(first_differing(&cand, &own)) };
        let full = walk_cost_cells(&cand_chains, &mut &cand_table, None, &mut WalkScratch::default());
        let resumed = walk_cost_cells(&cand_chains, &mut &cand_table, Some(resume), &mut scratch);
        proptest::prop_assert_eq!(resumed, full);
        let mut incumbent = full;
        incumbent.makespan_s = if full.makespan_s.is_finite() { full.makespan_s + shift } else { 1e4 };
        incumbent.finish_s = [incumbent.makespan_s; BOOMS];
        proptest::prop_assert_eq!(
            walk_beats(&cand_chains, &mut &cand_table, 0, &incumbent, Some(resume), &mut scratch),
            walk_beats(&cand_chains, &mut &cand_table, 0, &incumbent, None, &mut WalkScratch::default())
        );
    }
}

#[test]
fn a_resume_state_the_candidate_cannot_finish_from_is_walked_from_the_start() {
    use crate::plan::sequence::walk::first_differing;
    // Both rounds: left holes 1 then 2 (candidate: 5), right holes 3 then 4 (candidate: 6).
    // Right's move out of park clashes with the left boom at its first hole (cell (2, 1)),
    // in both. The incumbent's walk steps the left boom first; the candidate's second left
    // move clashes with the right boom at park (cell (3, 0)), so after that first step
    // neither boom could go on: its walk must step the right boom first instead.
    let own = [vec![1, 2], vec![3, 4]];
    let cand = [vec![1, 5], vec![3, 6]];
    let chain = || BoomChain {
        drill_s: vec![10.0; 2],
        transit_s: vec![1.0; 3],
    };
    let chains = [chain(), chain()];
    let own_table = ConflictTable::from_fn(&chains, |a, b| (a, b) == (2, 1));
    let cand_table = ConflictTable::from_fn(&chains, |a, b| matches!((a, b), (2, 1) | (3, 0)));
    let mut scratch = WalkScratch::default();
    let inc = walk_cost_cells(&chains, &mut &own_table, None, &mut scratch);
    assert!(inc.parks_enforced);
    let path = scratch.path(true);
    let steps = path.shared_steps(first_differing(&cand, &own));
    assert_eq!(steps, 1, "only the first step is shared");
    let full = walk_cost_cells(&chains, &mut &cand_table, None, &mut WalkScratch::default());
    assert!(full.parks_enforced && full.makespan_s.is_finite());
    let resume = Resume { path: &path, steps };
    assert_eq!(
        walk_cost_cells(&chains, &mut &cand_table, Some(resume), &mut scratch),
        full
    );
}

/// A random round of `n` holes: stay conflicts of each ordered pair with probability
/// `density`, drill times of 5-25 s and moves of 1-5 s per boom, and each hole on a boom at
/// random; the problem, its conflicts and the orders.
fn random_round(
    n: usize,
    density: f64,
    seed: u64,
) -> (Problem, Vec<Conflict>, [Vec<usize>; BOOMS]) {
    let unit = |i: u64| unit(seed, i);
    let mut conflicts = Vec::new();
    for a in 0..n {
        for b in 0..n {
            if a != b && unit((a * n + b) as u64) < density {
                conflicts.push(Conflict { left: a, right: b });
            }
        }
    }
    let mut inst = instance(n, conflicts.clone());
    for (h, hole) in inst.holes.iter_mut().enumerate() {
        hole.drill_s = [0, 1].map(|k| Some(5.0 + 20.0 * unit(1000 + 10 * h as u64 + k)));
    }
    for (k, moves) in inst.moves.iter_mut().enumerate() {
        for (a, row) in moves.between_s.iter_mut().enumerate() {
            for (b, m) in row.iter_mut().enumerate() {
                let key = 2000 + 1000 * k as u64 + (a * n + b) as u64;
                *m = if a == b { 0.0 } else { 1.0 + 4.0 * unit(key) };
            }
        }
    }
    let p = Problem::new(&inst).expect("valid");
    let mut orders: [Vec<usize>; BOOMS] = [Vec::new(), Vec::new()];
    for h in 0..n {
        orders[usize::from(unit(5000 + h as u64) < 0.5)].push(h);
    }
    (p, conflicts, orders)
}

proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config::with_cases(96))]
    /// A search that no limit stopped ends in a local optimum of every level of moves: no
    /// relocation of a run of up to `segment_max` holes, swap, 2-opt or gather candidate
    /// of its orders is better, and its cost is their exact cost. Random stay conflicts
    /// (dense enough for exclusive holes), random moves and drill times, random orders.
    #[test]
    fn an_unstopped_search_ends_where_no_move_of_any_level_improves(
        n in 4usize..14,
        density in 0.1f64..0.7,
        seed in 0u64..u64::MAX,
        segment_max in 1usize..4,
    ) {
        let (p, conflicts, mut orders) = random_round(n, density, seed);
        let mut oracle = stays_only(conflicts);
        let limits = SafeSearchLimits {
            neighbours: 3,
            segment_max,
            max_evaluations: 1_000_000,
            max_cells: u64::MAX,
            restarts: false,
        };
        let (cost, stats) = improve_safe(&p, &mut oracle, &mut orders, limits).expect("search");
        proptest::prop_assert!(!stats.stopped_by_limit);
        proptest::prop_assert_eq!(cost, safe_cost(&p, &mut oracle, &orders).expect("cost"));
        let near = near_lists(&p, limits.neighbours);
        let mut others: Vec<[Vec<usize>; BOOMS]> = gather::gathered(&p, &orders);
        for h in 0..n {
            others.extend(Candidates::new(&p, &orders, &near, h, Level::all(segment_max)));
        }
        for cand in others {
            let c = safe_cost(&p, &mut oracle, &cand).expect("cost");
            proptest::prop_assert!(!c.better_than(&cost), "{:?} beats {:?}: {:?}", cand, orders, c);
        }
    }
}

#[test]
fn the_search_takes_the_holes_only_a_parked_partner_allows_to_where_the_parks_are_kept() {
    // Holes 5 and 6 conflict with every other hole, so each can be drilled only while the
    // other boom stands at park; on the right boom the left boom's park blocks them. Kept
    // apart on the right, no single move (of up to three holes, a swap or a 2-opt) takes
    // both to the left, where the parks can be enforced; but each one moved lowers the
    // crossings of a park that finishing the round needs, and the search follows them.
    let mut stays = Vec::new();
    for x in [5, 6] {
        for g in (0..7).filter(|&g| g != x) {
            stays.push(Conflict { left: x, right: g });
            stays.push(Conflict { left: g, right: x });
        }
    }
    let p = Problem::new(&instance(7, stays.clone())).expect("valid");
    let mut oracle = WithParks {
        stays,
        left_park_blocks: vec![5, 6],
    };
    let mut orders = [vec![0, 1, 2], vec![5, 3, 4, 6]];
    let start = safe_cost(&p, &mut oracle, &orders).expect("cost");
    assert!(!start.parks_enforced);
    assert_eq!(start.park_crossings, 2, "{start:?}");
    let limits = SafeSearchLimits {
        neighbours: 6,
        segment_max: 3,
        max_evaluations: 10_000,
        max_cells: u64::MAX,
        restarts: false,
    };
    let (cost, stats) = improve_safe(&p, &mut oracle, &mut orders, limits).expect("search");
    assert!(cost.parks_enforced, "{orders:?} {cost:?} {stats:?}");
    assert_eq!(cost.park_crossings, 0);
    assert!(orders[1].iter().all(|&h| h != 5 && h != 6), "{orders:?}");
}

/// The search of `round` from its orders with restarts or without, 3,000 candidates.
fn search_round(
    round: &(Problem, Vec<Conflict>, [Vec<usize>; BOOMS]),
    restarts: bool,
) -> (SafeCost, SafeSearchStats, [Vec<usize>; BOOMS]) {
    let (p, conflicts, orders) = round;
    let mut orders = orders.clone();
    let limits = SafeSearchLimits {
        neighbours: 3,
        segment_max: 3,
        max_evaluations: 3_000,
        max_cells: u64::MAX,
        restarts,
    };
    let mut oracle = stays_only(conflicts.clone());
    let (cost, stats) = improve_safe(p, &mut oracle, &mut orders, limits).expect("search");
    let exact = safe_cost(p, &mut oracle, &orders).expect("cost");
    assert_eq!(
        cost, exact,
        "the cost returned is that of the orders returned"
    );
    (cost, stats, orders)
}

#[test]
fn restarts_never_lose_the_first_local_optimum_and_often_beat_it() {
    // The search with restarts follows the one without up to its local optimum, so it is
    // never worse; over these random rounds the kicks find better orders in some.
    let (mut better, mut restarted) = (0, 0);
    for seed in 0..40 {
        let round = random_round(10, 0.4, seed);
        let (plain, plain_stats, _) = search_round(&round, false);
        let (with, stats, orders) = search_round(&round, true);
        assert!(
            !plain.better_than(&with),
            "seed {seed}: {plain:?} beats {with:?}"
        );
        assert!(
            !plain_stats.stopped_by_limit,
            "seed {seed}: {plain_stats:?}"
        );
        let mut all: Vec<usize> = orders.iter().flatten().copied().collect();
        all.sort_unstable();
        assert_eq!(all, (0..10).collect::<Vec<_>>());
        restarted += usize::from(stats.restarts > 0);
        better += usize::from(with.better_than(&plain));
    }
    assert_eq!(restarted, 40);
    assert!(better >= 20, "restarts improved {better} of 40 rounds");
}
