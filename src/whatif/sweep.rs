//! Running a sweep: every scenario in parallel (rayon), results in scenario order.
//!
//! Each scenario is computed from `(seed, index)` alone (see [`super::rng`]), so the output
//! is identical whatever the thread count. `on_done` is called once per finished scenario
//! (from any thread) so that the binary can drive a progress bar; the core does no IO.

use rayon::prelude::*;

use super::context::Context;
use super::evaluate::{ScenarioOutcome, run_scenario};
use super::sample::SweepSpec;

/// Runs every scenario of `spec`.
pub fn sweep(
    ctx: &Context,
    spec: &SweepSpec,
    seed: u64,
    on_done: &(dyn Fn() + Sync),
) -> Vec<ScenarioOutcome> {
    (0..spec.len() as u64)
        .into_par_iter()
        .map(|i| {
            let out = run_scenario(ctx, spec, seed, i);
            on_done();
            out
        })
        .collect()
}
