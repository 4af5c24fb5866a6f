//! Assignment and sequencing on synthetic instances of 50, 100, 200 and 400 holes with 5 %
//! conflicts among near neighbours (and 50 and 400 holes with 30 %): the time of `solve` (construction, local search,
//! orientation, Clarabel cross-check), of the lower bound alone (clique and overlap LP
//! included), and, printed once per size, the makespan against the lower bound.
//!
//! Run with `cargo bench --bench sequence`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use jumbo::plan::sequence::bound::lower_bound;
use jumbo::plan::sequence::model::Problem;
use jumbo::plan::sequence::{SearchSettings, SyntheticSpec, solve, synthetic};

fn sequence(c: &mut Criterion) {
    let settings = SearchSettings::default();
    let mut group = c.benchmark_group("sequence");
    group.sample_size(20);
    let cases = [
        (50, 0.05),
        (100, 0.05),
        (200, 0.05),
        (400, 0.05),
        (50, 0.3),
        (400, 0.3),
    ];
    for (n, conflict_fraction) in cases {
        let instance = synthetic(&SyntheticSpec {
            conflict_fraction,
            ..SyntheticSpec::new(n, 7)
        });
        let pct = (100.0 * conflict_fraction).round();
        let name = format!("{n}_holes_{pct}pct_conflicts");
        match solve(&instance, &settings) {
            Ok(s) => {
                let search = s.search.as_ref();
                println!(
                    "{name}: makespan {:.1} s, bound {:.1} s, gap {:.2} %, constructive {:.1} s, \
                     without conflicts {:.1} s, conflicts {} active / {} binding, orientation {:?}, \
                     LP {} diff {:.1e} s",
                    s.makespan_s,
                    s.lower_bound.best_s,
                    100.0 * s.gap,
                    search.map_or(f64::NAN, |r| r.constructive_s),
                    s.without_conflicts_s,
                    s.conflicts_resolved,
                    s.conflicts_binding,
                    search.and_then(|r| r.orientation),
                    s.lp.as_ref().map_or("-", |lp| lp.status.as_str()),
                    s.lp.as_ref().map_or(f64::NAN, |lp| lp.max_start_diff_s),
                );
            }
            Err(e) => println!("{name}: {e}"),
        }
        group.bench_with_input(BenchmarkId::new("solve", &name), &instance, |b, inst| {
            b.iter(|| solve(inst, &settings))
        });
        let no_lp = SearchSettings {
            lp_check: false,
            ..settings.clone()
        };
        group.bench_with_input(
            BenchmarkId::new("solve_without_lp", &name),
            &instance,
            |b, inst| b.iter(|| solve(inst, &no_lp)),
        );
        if let Ok(p) = Problem::new(&instance) {
            let b = lower_bound(&p);
            println!(
                "{name}: conflict bound {:.1} s by {:?} ({}-hole clique, {} LP cells)",
                b.conflict_s, b.conflict_method, b.clique_holes, b.lp_cells
            );
            group.bench_with_input(BenchmarkId::new("lower_bound", &name), &p, |bch, p| {
                bch.iter(|| lower_bound(p))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, sequence);
criterion_main!(benches);
