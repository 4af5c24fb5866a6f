//! Solving an assembled [`DepthProblem`] with Clarabel, and saying how the solve ended.
//!
//! A problem the solver cannot satisfy (say, an edited dump whose bounds cross) is an
//! outcome, [`QpOutcome::Failed`], with Clarabel's status mirrored in [`SolveStatus`] and a
//! sentence of reason. Only data that does not fit together is an error.

use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus};
use serde::{Deserialize, Serialize};

use super::error::DepthError;
use super::polish::{objective, polish};
use super::problem::DepthProblem;

/// How the solve ended; mirrors Clarabel's `SolverStatus`, plus `SetupFailed` for data
/// Clarabel refused before iterating.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SolveStatus {
    /// The solver did not run.
    Unsolved,
    /// Solved to full accuracy.
    Solved,
    /// Solved to reduced accuracy.
    AlmostSolved,
    /// No lengths satisfy the bounds.
    PrimalInfeasible,
    /// No lengths satisfy the bounds (reduced accuracy).
    AlmostPrimalInfeasible,
    /// The objective is unbounded below.
    DualInfeasible,
    /// The objective is unbounded below (reduced accuracy).
    AlmostDualInfeasible,
    /// Iteration limit reached.
    MaxIterations,
    /// Time limit reached.
    MaxTime,
    /// Numerical error.
    NumericalError,
    /// No progress.
    InsufficientProgress,
    /// Stopped by a callback.
    CallbackTerminated,
    /// Clarabel rejected the data or the settings.
    SetupFailed,
}

impl SolveStatus {
    fn of(status: SolverStatus) -> SolveStatus {
        match status {
            SolverStatus::Unsolved => SolveStatus::Unsolved,
            SolverStatus::Solved => SolveStatus::Solved,
            SolverStatus::AlmostSolved => SolveStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible => SolveStatus::PrimalInfeasible,
            SolverStatus::AlmostPrimalInfeasible => SolveStatus::AlmostPrimalInfeasible,
            SolverStatus::DualInfeasible => SolveStatus::DualInfeasible,
            SolverStatus::AlmostDualInfeasible => SolveStatus::AlmostDualInfeasible,
            SolverStatus::MaxIterations => SolveStatus::MaxIterations,
            SolverStatus::MaxTime => SolveStatus::MaxTime,
            SolverStatus::NumericalError => SolveStatus::NumericalError,
            SolverStatus::InsufficientProgress => SolveStatus::InsufficientProgress,
            SolverStatus::CallbackTerminated => SolveStatus::CallbackTerminated,
        }
    }

    /// Whether the lengths can be used.
    pub fn is_solved(self) -> bool {
        matches!(self, SolveStatus::Solved | SolveStatus::AlmostSolved)
    }

    /// A sentence saying what the status means for a depth programme.
    pub fn reason(self) -> &'static str {
        match self {
            SolveStatus::Solved | SolveStatus::AlmostSolved => "solved",
            SolveStatus::PrimalInfeasible | SolveStatus::AlmostPrimalInfeasible => {
                "no set of lengths satisfies every hole's length bounds"
            }
            SolveStatus::DualInfeasible | SolveStatus::AlmostDualInfeasible => {
                "the objective is unbounded: P is not positive semidefinite"
            }
            SolveStatus::MaxIterations | SolveStatus::MaxTime => {
                "the solver ran out of iterations or time"
            }
            SolveStatus::NumericalError | SolveStatus::InsufficientProgress => {
                "the solver stalled numerically"
            }
            SolveStatus::CallbackTerminated | SolveStatus::Unsolved => "the solve did not finish",
            SolveStatus::SetupFailed => "the solver rejected the problem data",
        }
    }
}

/// The lengths found, in the problem's variable order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QpSolution {
    /// `Solved` or `AlmostSolved`.
    pub status: SolveStatus,
    /// L_i, mm, in variable order.
    pub lengths_mm: Vec<f64>,
    /// The objective, mm² (weighted sum of squared misses and steps).
    pub objective_mm2: f64,
    /// Whether the active-set polish (`polish`) refined the interior-point lengths.
    pub polished: bool,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Wall-clock solve time reported by Clarabel, s.
    pub solve_time_s: f64,
}

/// A solve that produced no usable lengths.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QpFailure {
    /// How it ended.
    pub status: SolveStatus,
    /// Why, in words.
    pub reason: String,
}

/// How solving a depth problem ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum QpOutcome {
    /// Lengths were found.
    Solved(QpSolution),
    /// They were not.
    Failed(QpFailure),
}

fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        ..DefaultSettings::default()
    }
}

/// Solves a problem, freshly assembled or loaded from a dump.
pub fn solve_problem(problem: &DepthProblem) -> Result<QpOutcome, DepthError> {
    let (p, a, cones) = problem.to_clarabel()?;
    let mut solver = match DefaultSolver::new(&p, &problem.q, &a, &problem.b, &cones, settings()) {
        Ok(solver) => solver,
        Err(e) => {
            return Ok(QpOutcome::Failed(QpFailure {
                status: SolveStatus::SetupFailed,
                reason: format!("{}: {e}", SolveStatus::SetupFailed.reason()),
            }));
        }
    };
    solver.solve();
    let solution = &solver.solution;
    let status = SolveStatus::of(solution.status);
    if !status.is_solved() {
        return Ok(QpOutcome::Failed(QpFailure {
            status,
            reason: format!(
                "{} ({status:?} after {} iterations)",
                status.reason(),
                solution.iterations
            ),
        }));
    }
    let polished = polish(problem, &solution.x, &solution.z, &solution.s);
    let lengths_mm = polished.clone().unwrap_or_else(|| solution.x.clone());
    Ok(QpOutcome::Solved(QpSolution {
        status,
        objective_mm2: objective(problem, &lengths_mm),
        lengths_mm,
        polished: polished.is_some(),
        iterations: solution.iterations,
        solve_time_s: solution.solve_time,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::depth::{Cone, Csc, PROBLEM_SCHEMA};

    /// min (x − 3)² = ½·2x² − 6x + 9, with x ≤ b0 and −x ≤ b1.
    fn one_variable(b: [f64; 2]) -> DepthProblem {
        DepthProblem {
            schema: PROBLEM_SCHEMA,
            variables: vec!["x".into()],
            p_upper: Csc::from_triplets(1, 1, vec![(0, 0, 2.0)]),
            q: vec![-6.0],
            objective_constant: 9.0,
            a: Csc::from_triplets(2, 1, vec![(0, 0, 1.0), (1, 0, -1.0)]),
            b: b.to_vec(),
            cones: vec![Cone::Nonnegative(2)],
        }
    }

    #[test]
    fn an_unconstrained_minimum_is_found() {
        match solve_problem(&one_variable([10.0, 10.0])) {
            Ok(QpOutcome::Solved(s)) => {
                assert!((s.lengths_mm[0] - 3.0).abs() < 1e-9);
                assert!(s.objective_mm2.abs() < 1e-9);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn crossed_bounds_are_reported_infeasible() {
        // x ≤ 1 and x ≥ 2.
        match solve_problem(&one_variable([1.0, -2.0])) {
            Ok(QpOutcome::Failed(f)) => {
                assert_eq!(f.status, SolveStatus::PrimalInfeasible);
                assert!(f.reason.contains("length bounds"), "{}", f.reason);
            }
            other => panic!("{other:?}"),
        }
    }
}
