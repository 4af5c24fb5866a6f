//! The safe timeline on random instances: with no conflicts against the parks, the
//! deadlock-free walk always finds a timing, every conflicting pair of activities is apart
//! in it, every transit lasts exactly its move and every stay at least its drilling, and
//! Clarabel's timing LP on the same orientation gives the same event times.

use jumbo::plan::sequence::events::{Activity, ActivityConflict, BoomChain, span};
use jumbo::plan::sequence::safe::{SafeOutcome, TimelineProblem};
use jumbo::plan::sequence::safe_lp::check_safe_timing;
use proptest::prelude::*;

fn chain(drill: Vec<f64>, transit: Vec<f64>) -> BoomChain {
    BoomChain {
        drill_s: drill,
        transit_s: transit,
    }
}

fn instance() -> impl Strategy<Value = TimelineProblem> {
    (1usize..7, 1usize..7)
        .prop_flat_map(|(m0, m1)| {
            (
                prop::collection::vec(10.0f64..100.0, m0),
                prop::collection::vec(1.0f64..10.0, m0 + 1),
                prop::collection::vec(10.0f64..100.0, m1),
                prop::collection::vec(1.0f64..10.0, m1 + 1),
                prop::collection::vec(any::<bool>(), (2 * m0 + 3) * (2 * m1 + 3)),
            )
        })
        .prop_map(|(d0, t0, d1, t1, bits)| {
            let chains = [chain(d0, t0), chain(d1, t1)];
            let (a0, a1) = (chains[0].activities(), chains[1].activities());
            let mut conflicts = Vec::new();
            for a in 0..a0 {
                for b in 0..a1 {
                    let park = matches!(chains[0].activity(a), Activity::Park)
                        || matches!(chains[1].activity(b), Activity::Park);
                    if bits[a * a1 + b] && !park {
                        conflicts.push(ActivityConflict { left: a, right: b });
                    }
                }
            }
            TimelineProblem {
                chains,
                conflicts,
                max_flips: 50,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn every_random_instance_is_timed_with_every_conflict_apart(p in instance()) {
        let SafeOutcome::Timed(t) = p.solve() else {
            return Err(TestCaseError::fail("unresolved"));
        };
        for c in &p.conflicts {
            let (l, r) = (span(&t.times[0], c.left), span(&t.times[1], c.right));
            prop_assert!(l.1 <= r.0 + 1e-6 || r.1 <= l.0 + 1e-6, "{:?} {:?} {:?}", c, l, r);
        }
        for (k, ch) in p.chains.iter().enumerate() {
            let e = &t.times[k];
            for j in 0..ch.activities() - 1 {
                let d = e[j + 1] - e[j];
                match ch.activity(j) {
                    Activity::Transit(i) => prop_assert!((d - ch.transit_s[i]).abs() < 1e-6),
                    Activity::Stay(i) => prop_assert!(d >= ch.drill_s[i] - 1e-6),
                    Activity::Park => prop_assert!(d >= -1e-9),
                }
            }
        }
        // Clarabel's timing LP on the same orientation finds the same times.
        let lp = check_safe_timing(&p.chains, &p.conflicts, &t.left_first, &t.times).unwrap();
        prop_assert!(lp.solved, "{}", lp.status);
        prop_assert!(lp.max_time_diff_s < 1e-6, "{}", lp.max_time_diff_s);
        prop_assert!((lp.makespan_s - t.makespan_s).abs() < 1e-6);
        // No boom can end before its own drilling and moves into its holes are done.
        for ch in &p.chains {
            let m = ch.holes();
            let own = ch.drill_s.iter().sum::<f64>() + ch.transit_s[..m].iter().sum::<f64>();
            prop_assert!(t.makespan_s >= own - 1e-6);
        }
    }
}
