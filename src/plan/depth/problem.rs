//! The assembled depth QP as plain data, so that it can be dumped to JSON, inspected and
//! re-solved (STYLE.md "Replayable problems").
//!
//! The problem is Clarabel's standard form: minimise ½ xᵀPx + qᵀx + `objective_constant`
//! subject to Ax + s = b, s in the cones, with P given by its upper triangle only (Clarabel
//! reads no more). A dumped file may have been edited by hand, so [`DepthProblem::check`]
//! verifies every index and length before anything reaches the solver.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{NonnegativeConeT, SupportedConeT, ZeroConeT};
use serde::{Deserialize, Serialize};

use super::error::DepthError;

/// The current `schema` of a dumped problem.
pub const PROBLEM_SCHEMA: u32 = 1;

/// A sparse matrix in compressed sparse column form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Csc {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// Column starts into `rowval`/`nzval`, `cols + 1` entries.
    pub colptr: Vec<usize>,
    /// Row of each stored entry, increasing within a column.
    pub rowval: Vec<usize>,
    /// Value of each stored entry.
    pub nzval: Vec<f64>,
}

/// One block of constraint rows, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Cone {
    /// `n` rows with s = 0: equalities.
    Zero(usize),
    /// `n` rows with s ≥ 0: Ax ≤ b.
    Nonnegative(usize),
}

/// The assembled depth programme: variables are hole lengths in mm, named by hole id.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DepthProblem {
    /// Format version, [`PROBLEM_SCHEMA`].
    pub schema: u32,
    /// Variable names (hole ids), in variable order.
    pub variables: Vec<String>,
    /// P, upper triangle only.
    pub p_upper: Csc,
    /// q.
    pub q: Vec<f64>,
    /// The constant that makes the objective value the true weighted sum of squares, mm².
    pub objective_constant: f64,
    /// A.
    pub a: Csc,
    /// b.
    pub b: Vec<f64>,
    /// The cones of Ax + s = b, covering A's rows in order.
    pub cones: Vec<Cone>,
}

fn malformed(reason: String) -> DepthError {
    DepthError::MalformedProblem { reason }
}

impl Csc {
    /// Builds from (row, col, value) triplets; repeated entries are added. Indices must be
    /// inside `rows × cols` (the assembler's own; a dumped problem is checked instead).
    pub(crate) fn from_triplets(
        rows: usize,
        cols: usize,
        mut entries: Vec<(usize, usize, f64)>,
    ) -> Csc {
        entries.sort_by_key(|&(r, c, _)| (c, r));
        let mut colptr = vec![0; cols + 1];
        let mut rowval: Vec<usize> = Vec::with_capacity(entries.len());
        let mut nzval: Vec<f64> = Vec::with_capacity(entries.len());
        let mut last: Option<(usize, usize)> = None;
        for (r, c, v) in entries {
            if last == Some((r, c)) {
                if let Some(x) = nzval.last_mut() {
                    *x += v;
                }
                continue;
            }
            last = Some((r, c));
            rowval.push(r);
            nzval.push(v);
            colptr[c + 1] += 1;
        }
        for c in 0..cols {
            colptr[c + 1] += colptr[c];
        }
        Csc {
            rows,
            cols,
            colptr,
            rowval,
            nzval,
        }
    }

    fn check(&self, name: &str) -> Result<(), DepthError> {
        if self.colptr.len() != self.cols + 1 || self.colptr.first() != Some(&0) {
            return Err(malformed(format!(
                "{name}: colptr has {} entries, expected {} starting at 0",
                self.colptr.len(),
                self.cols + 1
            )));
        }
        let nnz = self.colptr[self.cols];
        if self.rowval.len() != nnz || self.nzval.len() != nnz {
            return Err(malformed(format!(
                "{name}: colptr says {nnz} entries, rowval has {}, nzval {}",
                self.rowval.len(),
                self.nzval.len()
            )));
        }
        for c in 0..self.cols {
            let (start, end) = (self.colptr[c], self.colptr[c + 1]);
            if start > end {
                return Err(malformed(format!("{name}: colptr decreases at column {c}")));
            }
            let column = &self.rowval[start..end];
            if column.windows(2).any(|w| w[0] >= w[1]) {
                return Err(malformed(format!(
                    "{name}: rows not increasing in column {c}"
                )));
            }
            if let Some(&r) = column.iter().find(|&&r| r >= self.rows) {
                return Err(malformed(format!(
                    "{name}: row {r} in column {c} is past {} rows",
                    self.rows
                )));
            }
        }
        if let Some(v) = self.nzval.iter().find(|v| !v.is_finite()) {
            return Err(malformed(format!("{name}: entry {v} is not finite")));
        }
        Ok(())
    }

    fn is_upper(&self) -> bool {
        (0..self.cols).all(|c| {
            self.rowval[self.colptr[c]..self.colptr[c + 1]]
                .iter()
                .all(|&r| r <= c)
        })
    }

    fn to_clarabel(&self) -> CscMatrix<f64> {
        CscMatrix::new(
            self.rows,
            self.cols,
            self.colptr.clone(),
            self.rowval.clone(),
            self.nzval.clone(),
        )
    }
}

/// The problem in Clarabel's types: P (upper), A and the cones.
pub(super) type ClarabelData = (CscMatrix<f64>, CscMatrix<f64>, Vec<SupportedConeT<f64>>);

impl DepthProblem {
    /// Number of variables (holes).
    pub fn len(&self) -> usize {
        self.variables.len()
    }

    /// Whether there are no variables.
    pub fn is_empty(&self) -> bool {
        self.variables.is_empty()
    }

    /// Checks that every size, index and number fits, so the solver is never handed data
    /// it would panic on.
    pub fn check(&self) -> Result<(), DepthError> {
        let n = self.variables.len();
        if self.schema != PROBLEM_SCHEMA {
            return Err(malformed(format!(
                "schema {} is not {PROBLEM_SCHEMA}",
                self.schema
            )));
        }
        self.p_upper.check("P")?;
        self.a.check("A")?;
        if self.p_upper.rows != n || self.p_upper.cols != n || !self.p_upper.is_upper() {
            return Err(malformed(format!(
                "P must be the upper triangle of a {n}×{n} matrix"
            )));
        }
        if self.q.len() != n || self.a.cols != n {
            return Err(malformed(format!(
                "{n} variables but q has {} entries and A {} columns",
                self.q.len(),
                self.a.cols
            )));
        }
        let cone_rows: usize = self
            .cones
            .iter()
            .map(|c| match c {
                Cone::Zero(k) | Cone::Nonnegative(k) => *k,
            })
            .sum();
        if self.b.len() != self.a.rows || cone_rows != self.a.rows {
            return Err(malformed(format!(
                "A has {} rows, b {} entries, the cones {cone_rows} rows",
                self.a.rows,
                self.b.len()
            )));
        }
        let vectors = self.q.iter().chain(&self.b);
        if let Some(v) = vectors
            .chain([&self.objective_constant])
            .find(|v| !v.is_finite())
        {
            return Err(malformed(format!("q, b or the constant holds {v}")));
        }
        Ok(())
    }

    /// Converts to Clarabel's types after [`DepthProblem::check`].
    pub(super) fn to_clarabel(&self) -> Result<ClarabelData, DepthError> {
        self.check()?;
        let cones = self
            .cones
            .iter()
            .map(|c| match *c {
                Cone::Zero(k) => ZeroConeT(k),
                Cone::Nonnegative(k) => NonnegativeConeT(k),
            })
            .collect();
        Ok((self.p_upper.to_clarabel(), self.a.to_clarabel(), cones))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny() -> DepthProblem {
        DepthProblem {
            schema: PROBLEM_SCHEMA,
            variables: vec!["a".into(), "b".into()],
            p_upper: Csc::from_triplets(2, 2, vec![(0, 0, 2.0), (0, 1, -1.0), (1, 1, 2.0)]),
            q: vec![-1.0, -1.0],
            objective_constant: 0.0,
            a: Csc::from_triplets(2, 2, vec![(0, 0, 1.0), (1, 1, 1.0)]),
            b: vec![10.0, 10.0],
            cones: vec![Cone::Nonnegative(2)],
        }
    }

    #[test]
    fn triplets_are_sorted_and_repeats_added() {
        let m = Csc::from_triplets(2, 2, vec![(1, 1, 1.0), (0, 1, 2.0), (1, 1, 3.0)]);
        assert_eq!(m.colptr, vec![0, 0, 2]);
        assert_eq!(m.rowval, vec![0, 1]);
        assert_eq!(m.nzval, vec![2.0, 4.0]);
    }

    #[test]
    fn json_round_trip_is_exact() {
        let text = serde_json::to_string(&tiny()).unwrap();
        let back: DepthProblem = serde_json::from_str(&text).unwrap();
        assert_eq!(back, tiny());
    }

    #[test]
    fn an_entry_below_the_diagonal_is_refused() {
        let mut p = tiny();
        p.p_upper = Csc::from_triplets(2, 2, vec![(0, 0, 2.0), (1, 0, -1.0), (1, 1, 2.0)]);
        assert!(matches!(
            p.check(),
            Err(DepthError::MalformedProblem { .. })
        ));
    }

    #[test]
    fn edited_sizes_are_refused_not_panicked_on() {
        let mut short_colptr = tiny();
        short_colptr.a.colptr.pop();
        assert!(short_colptr.to_clarabel().is_err());
        let mut stray_row = tiny();
        stray_row.a.rowval[1] = 7;
        assert!(stray_row.to_clarabel().is_err());
        let mut cones = tiny();
        cones.cones = vec![Cone::Nonnegative(1)];
        assert!(cones.to_clarabel().is_err());
        let mut nan = tiny();
        nan.q[0] = f64::NAN;
        assert!(nan.to_clarabel().is_err());
        let mut future = tiny();
        future.schema = 2;
        assert!(future.check().is_err());
        assert!(tiny().to_clarabel().is_ok());
    }
}
