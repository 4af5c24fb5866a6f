//! On random rounds of up to five holes, the safe sequencer (the timeline's calls in its
//! order: the drilling-only orders, the safe-timeline search, the small round's enumeration,
//! whether the parks can be enforced, and the final timing of `TimelineProblem::solve`)
//! finds the optimum that an exhaustive search finds.
//!
//! The safe problem: each boom stands at park, moves (exactly its move time), stands at a
//! hole at least its drill time, ..., moves back and stands at park for good; activities of
//! the two booms that conflict may not overlap in time; the makespan is the last end of
//! drilling. Conflicts with a park count if some timing of some orders keeps them all
//! apart (then only such timings count); else the round is refused, and only that verdict
//! is compared. Conflicts are random but by
//! what the activities are (a stand at a hole or at park, a move between two spots), as the
//! plan's clearance gives them.
//!
//! The exhaustive search here shares no code with the sequencer: every assignment, every
//! order of each boom, every orientation of the conflicting pairs, each timed by relaxing
//! the event constraints to a fixed point.

use jumbo::plan::sequence::events::{Activity, BoomChain};
use jumbo::plan::sequence::grid::ConflictTable;
use jumbo::plan::sequence::model::Problem;
use jumbo::plan::sequence::safe::{SafeOutcome, TimelineProblem};
use jumbo::plan::sequence::safe_exact::{exact_safe, parks_enforceable};
use jumbo::plan::sequence::safe_search::{ChainConflicts, SafeSearchLimits, improve_safe};
use jumbo::plan::sequence::{BoomMoves, HoleTimes, Instance, SearchSettings, solve};
use proptest::prelude::*;

/// Where an activity is: 0..n a hole, n the park; a move is (from, to).
#[derive(Clone, Copy, PartialEq, Debug)]
enum Spot {
    Stand(usize),
    Move(usize, usize),
}

/// Random conflicts by spot, from a seed.
#[derive(Clone, Debug)]
struct Clearance {
    n: usize,
    seed: u64,
    /// Probability, in 1/256, that two stands conflict; a move is a quarter as likely.
    density: u64,
    /// Only stands conflict (moves never do).
    stands_only: bool,
}

impl Clearance {
    fn clash(&self, l: Spot, r: Spot) -> bool {
        let w = self.n as u64 + 1;
        let code = |s: Spot| match s {
            Spot::Stand(h) => h as u64,
            Spot::Move(f, t) => w + f as u64 * w + t as u64,
        };
        let mut x =
            self.seed ^ code(l).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ code(r).rotate_left(29);
        x ^= x >> 33;
        x = x.wrapping_mul(0xff51_afd7_ed55_8ccd);
        x ^= x >> 33;
        let d = match (l, r) {
            (Spot::Stand(_), Spot::Stand(_)) => self.density,
            _ if self.stands_only => 0,
            _ => self.density / 4,
        };
        (x & 0xff) < d
    }

    /// The spots of the activities of a boom drilling `order`: park, then move, stand, ...,
    /// move back, park.
    fn spots(&self, order: &[usize]) -> Vec<Spot> {
        let park = self.n;
        if order.is_empty() {
            return vec![Spot::Stand(park)];
        }
        let mut s = vec![Spot::Stand(park)];
        let mut from = park;
        for &h in order {
            s.push(Spot::Move(from, h));
            s.push(Spot::Stand(h));
            from = h;
        }
        s.push(Spot::Move(from, park));
        s.push(Spot::Stand(park));
        s
    }
}

impl ChainConflicts for Clearance {
    type Error = ();

    fn table(
        &mut self,
        orders: &[Vec<usize>; 2],
        chains: &[BoomChain; 2],
        _exact: bool,
    ) -> Result<ConflictTable, ()> {
        // The sequencer's own activity numbering, mapped to spots.
        let spots = |k: usize| -> Vec<Spot> {
            let (n, m, order) = (self.n, orders[k].len(), &orders[k]);
            (0..chains[k].activities())
                .map(|j| match chains[k].activity(j) {
                    Activity::Park => Spot::Stand(n),
                    Activity::Stay(i) => Spot::Stand(order[i]),
                    Activity::Transit(i) => Spot::Move(
                        if i == 0 { n } else { order[i - 1] },
                        if i == m { n } else { order[i] },
                    ),
                })
                .collect()
        };
        let (l, r) = (spots(0), spots(1));
        Ok(ConflictTable::from_fn(chains, |a, b| {
            self.clash(l[a], r[b])
        }))
    }

    fn bad_moves(&self, _orders: &[Vec<usize>; 2]) -> usize {
        0
    }
}

fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
    if items.len() <= 1 {
        return vec![items.to_vec()];
    }
    let mut out = Vec::new();
    for i in 0..items.len() {
        let mut rest = items.to_vec();
        let first = rest.remove(i);
        for p in permutations(&rest) {
            out.push(std::iter::once(first).chain(p).collect());
        }
    }
    out
}

/// Durations of a boom's activities for `order`: park (free), then move (exact), stand
/// (at least the drill time), ...; the last park has no end. `true` marks an exact one.
fn durations(inst: &Instance, k: usize, order: &[usize]) -> Vec<(f64, bool)> {
    if order.is_empty() {
        return vec![(0.0, false)];
    }
    let m = &inst.moves[k];
    let mut d = vec![(0.0, false), (m.park_s[order[0]], true)];
    for (i, &h) in order.iter().enumerate() {
        d.push((inst.holes[h].drill_s[k].unwrap_or(0.0), false));
        let next = order.get(i + 1).map_or(m.park_s[h], |&j| m.between_s[h][j]);
        d.push((next, true));
    }
    d.push((0.0, false));
    d
}

/// The makespan of `orders` under `conflicts` (pairs of activity indices, left and right)
/// oriented by the bits of `orient` (clear: the left activity first); `None` if infeasible.
fn time(
    dur: &[Vec<(f64, bool)>; 2],
    orders: &[&Vec<usize>; 2],
    inst: &Instance,
    conflicts: &[(usize, usize)],
    orient: u32,
) -> Option<f64> {
    let off = [0, dur[0].len()];
    let node = |k: usize, j: usize| off[k] + j;
    let total = dur[0].len() + dur[1].len();
    let mut edges = Vec::new();
    for (k, acts) in dur.iter().enumerate() {
        for (j, &(d, exact)) in acts.iter().enumerate().take(acts.len() - 1) {
            edges.push((node(k, j), node(k, j + 1), d));
            if exact {
                edges.push((node(k, j + 1), node(k, j), -d));
            }
        }
    }
    for (i, &(a, b)) in conflicts.iter().enumerate() {
        let ((k1, x), (k2, y)) = if (orient >> i) & 1 == 0 {
            ((0, a), (1, b))
        } else {
            ((1, b), (0, a))
        };
        // The first activity's end is the next event; the last park never ends.
        if x + 1 == dur[k1].len() {
            return None;
        }
        edges.push((node(k1, x + 1), node(k2, y), 0.0));
    }
    let mut t = vec![0.0f64; total];
    for round in 0..=total {
        let mut changed = false;
        for &(u, v, w) in &edges {
            if t[v] < t[u] + w - 1e-9 {
                t[v] = t[u] + w;
                changed = true;
            }
        }
        if !changed {
            break;
        }
        if round == total {
            return None;
        }
    }
    // Both rounds start at park at time 0.
    if t[node(0, 0)] > 1e-9 || t[node(1, 0)] > 1e-9 {
        return None;
    }
    let finish = |k: usize| {
        let m = orders[k].len();
        if m == 0 {
            0.0
        } else {
            t[node(k, 2 * m)] + inst.holes[orders[k][m - 1]].drill_s[k].unwrap_or(0.0)
        }
    };
    Some(finish(0).max(finish(1)))
}

/// The exhaustive optimum: (parks enforced, makespan), or `None` if some orders have more
/// conflicting pairs than the enumeration takes.
fn brute_force(inst: &Instance, clear: &Clearance) -> Option<(bool, f64)> {
    let n = inst.holes.len();
    let mut best = [f64::INFINITY; 2]; // [parks dropped, parks enforced]
    for mask in 0u32..(1 << n) {
        let boom = |h: usize| ((mask >> h) & 1) as usize;
        if (0..n).any(|h| inst.holes[h].drill_s[boom(h)].is_none()) {
            continue;
        }
        let mine: [Vec<usize>; 2] =
            std::array::from_fn(|k| (0..n).filter(|&h| boom(h) == k).collect());
        for lo in permutations(&mine[0]) {
            for ro in permutations(&mine[1]) {
                let orders = [&lo, &ro];
                let (sl, sr) = (clear.spots(&lo), clear.spots(&ro));
                let dur = [durations(inst, 0, &lo), durations(inst, 1, &ro)];
                let mut all = Vec::new();
                for (a, &l) in sl.iter().enumerate() {
                    for (b, &r) in sr.iter().enumerate() {
                        if clear.clash(l, r) {
                            all.push((a, b));
                        }
                    }
                }
                if all.len() > 14 {
                    return None;
                }
                let is_park = |k: usize, j: usize| j == 0 || j + 1 == dur[k].len();
                let hard: Vec<(usize, usize)> = all
                    .iter()
                    .copied()
                    .filter(|&(a, b)| !is_park(0, a) && !is_park(1, b))
                    .collect();
                for (enforced, list) in [(1, &all), (0, &hard)] {
                    for orient in 0u32..(1 << list.len()) {
                        if let Some(m) = time(&dur, &orders, inst, list, orient) {
                            best[enforced] = best[enforced].min(m);
                        }
                    }
                }
            }
        }
    }
    Some(if best[1].is_finite() {
        (true, best[1])
    } else {
        (false, best[0])
    })
}

fn round() -> impl Strategy<Value = (Instance, Clearance)> {
    (1usize..=5, any::<u64>(), 0u64..70).prop_flat_map(|(n, seed, density)| {
        (
            prop::collection::vec((20.0f64..120.0, 0u8..4), n),
            prop::collection::vec(1.0f64..15.0, 2 * n * n + 2 * n),
        )
            .prop_map(move |(holes, moves)| {
                let holes = holes
                    .iter()
                    .enumerate()
                    .map(|(h, &(d, reach))| HoleTimes {
                        id: format!("H{h}"),
                        drill_s: [(reach != 2).then_some(d), (reach != 1).then_some(d * 0.9)],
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
                let inst = Instance {
                    holes,
                    moves,
                    conflicts: Vec::new(),
                };
                let stands_only = false;
                (
                    inst,
                    Clearance {
                        n,
                        seed,
                        density,
                        stands_only,
                    },
                )
            })
    })
}

/// The sequencer, as the timeline calls it: (parks enforced, makespan).
fn sequencer(inst: &Instance, clear: &Clearance) -> (bool, f64) {
    let p = Problem::new(inst).unwrap();
    let mut c = clear.clone();
    let mut orders = solve(inst, &SearchSettings::default())
        .unwrap()
        .sequence
        .orders;
    let limits = SafeSearchLimits {
        neighbours: 8,
        segment_max: 3,
        max_evaluations: 4000,
        max_cells: u64::MAX,
        restarts: true,
    };
    let (cost, _) = improve_safe(&p, &mut c, &mut orders, limits).unwrap();
    if let Some(best) = exact_safe(&p, &mut c, &cost).unwrap() {
        orders = best.orders;
    }
    let chains = jumbo::plan::sequence::safe_search::chains_of(&p, &orders);
    let (hard, mut park) = c.table(&orders, &chains, true).unwrap().conflicts();
    let enforced = parks_enforceable(&chains, &hard, &park).unwrap();
    let mut conflicts = hard;
    if enforced {
        conflicts.append(&mut park);
        conflicts.sort_unstable_by_key(|c| (c.left, c.right));
    }
    let problem = TimelineProblem {
        chains,
        conflicts,
        max_flips: 2000,
    };
    let SafeOutcome::Timed(t) = problem.solve() else {
        panic!("no safe timing")
    };
    (enforced, t.makespan_s)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    #[test]
    fn the_safe_sequencer_finds_the_exhaustive_optimum((inst, clear) in round()) {
        let Some((enforced, optimum)) = brute_force(&inst, &clear) else { return Ok(()) };
        let (got_enforced, got) = sequencer(&inst, &clear);
        prop_assert_eq!(got_enforced, enforced);
        // A round whose parks cannot be kept apart is refused, and among such orders the
        // search looks for the fewest crossings of a park, not the shortest makespan: only
        // the verdict is the exhaustive one's.
        if !enforced {
            return Ok(());
        }
        prop_assert!(
            (got - optimum).abs() <= 1e-6 * optimum.max(1.0),
            "sequencer {} s, exhaustive {} s", got, optimum
        );
    }
}

/// The near miss: the exhaustive search sees what a stay conflict costs, and that a boom
/// whose park blocks the other's only hole can still be enforced by leaving first.
#[test]
fn the_exhaustive_search_sees_what_a_conflict_costs() {
    let two = Instance {
        holes: (0..2)
            .map(|h| HoleTimes {
                id: format!("H{h}"),
                drill_s: if h == 0 {
                    [Some(10.0), None]
                } else {
                    [None, Some(10.0)]
                },
                reasons: Vec::new(),
            })
            .collect(),
        moves: std::array::from_fn(|_| BoomMoves {
            park_s: vec![1.0, 1.0],
            between_s: vec![vec![1.0; 2]; 2],
        }),
        conflicts: Vec::new(),
    };
    let free = Clearance {
        n: 2,
        seed: 1,
        density: 0,
        stands_only: true,
    };
    assert_eq!(brute_force(&two, &free), Some((true, 11.0)));
    assert_eq!(sequencer(&two, &free), (true, 11.0));
    // Every stand conflicts with every stand: the final parks can never both be kept
    // apart, so the parks are dropped, and the stays at the holes take turns: one boom
    // leaves its hole at 11 s, the other drills from 11 to 21 s.
    let stands = Clearance {
        n: 2,
        seed: 1,
        density: 256,
        stands_only: true,
    };
    assert_eq!(brute_force(&two, &stands), Some((false, 21.0)));
    let (got_enforced, got) = sequencer(&two, &stands);
    assert!(!got_enforced);
    assert!((got - 21.0).abs() < 1e-9, "{got}");
}
