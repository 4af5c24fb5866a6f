//! `jumbo check PLAN.ron`: re-verify a plan against the rig, independently of the planner.
//! Exit 0 when it passes, 1 naming every failing hole and reason, 2 for an unreadable file.

use std::path::PathBuf;

use clap::Args;
use jumbo::plan::check::{CheckTolerances, check};
use jumbo::plan::file::PlanFile;

use super::error::CliError;
use super::inputs::{load_rig, read_text};
use super::out::outln;

/// Arguments of `jumbo check`.
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// The plan file (RON) to verify.
    pub plan: PathBuf,
    /// Rig description (RON). Default: the paper's rig.
    #[arg(long, value_name = "FILE")]
    pub rig: Option<PathBuf>,
}

/// Runs `jumbo check`.
pub fn run(a: &CheckArgs) -> Result<(), CliError> {
    let rig = load_rig(a.rig.as_deref())?;
    let text = read_text(&a.plan)?;
    let name = a.plan.display().to_string();
    let plan: PlanFile =
        jumbo::ron_text::parse(&text, &name).map_err(|e| CliError::ron(&e, &text))?;
    let failures = check(&plan, &rig, &CheckTolerances::default());
    if failures.is_empty() {
        outln!(
            "{name}: plan OK: {} holes on rig {}, makespan {:.1} s",
            plan.holes.len(),
            rig.id,
            plan.summary.makespan_s
        );
        return Ok(());
    }
    for f in &failures {
        eprintln!("{name}: {f}");
    }
    Err(CliError::Failed(format!(
        "{name}: {} check failures; first: {}",
        failures.len(),
        failures[0]
    )))
}
