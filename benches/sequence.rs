//! Assignment and sequencing on synthetic instances of 50, 100, 200 and 400 holes with 5 %
//! conflicts among near neighbours: the time of `solve` (construction, local search,
//! orientation, Clarabel cross-check), and, printed once per size, the makespan against the
//! lower bound.
//!
//! Run with `cargo bench --bench sequence`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use jumbo::plan::sequence::{SearchSettings, SyntheticSpec, solve, synthetic};

fn sequence(c: &mut Criterion) {
    let settings = SearchSettings::default();
    let mut group = c.benchmark_group("sequence");
    group.sample_size(20);
    for n in [50, 100, 200, 400] {
        let instance = synthetic(&SyntheticSpec::new(n, 7));
        match solve(&instance, &settings) {
            Ok(s) => {
                let search = s.search.as_ref();
                println!(
                    "{n} holes: makespan {:.1} s, bound {:.1} s, gap {:.2} %, constructive {:.1} s, \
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
            Err(e) => println!("{n} holes: {e}"),
        }
        group.bench_with_input(BenchmarkId::new("solve", n), &instance, |b, inst| {
            b.iter(|| solve(inst, &settings))
        });
        let no_lp = SearchSettings {
            lp_check: false,
            ..settings.clone()
        };
        group.bench_with_input(
            BenchmarkId::new("solve_without_lp", n),
            &instance,
            |b, inst| b.iter(|| solve(inst, &no_lp)),
        );
    }
    group.finish();
}

criterion_group!(benches, sequence);
criterion_main!(benches);
