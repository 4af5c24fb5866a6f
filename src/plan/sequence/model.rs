//! The schedule instance as data: what the planner hands the sequencer and what
//! `--dump-problem` writes as JSON so that any schedule can be replayed.
//!
//! The instance is abstract: drill times per (hole, boom), move times per boom between holes
//! and from the park configuration, and conflict pairs. It does not know about joints or
//! solids; the planner fills it from the IK and clearance results. [`Problem::new`] validates
//! it once into the flat form the algorithms use.

use serde::{Deserialize, Serialize};

/// Booms per rig, indexed left = 0, right = 1.
pub const BOOMS: usize = 2;

/// One hole of the instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HoleTimes {
    /// The hole's id in the pattern, passed through to the schedule.
    pub id: String,
    /// Drill time on the left and the right boom, s; `None` if that boom cannot reach it.
    pub drill_s: [Option<f64>; BOOMS],
    /// Why booms cannot reach it (from IK or clearance), reported if no boom can.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reasons: Vec<String>,
}

/// One boom's move times, s. Entries that involve a hole the boom cannot reach are ignored
/// (by convention 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoomMoves {
    /// From the boom's start (park) configuration to each hole.
    pub park_s: Vec<f64>,
    /// `between_s[i][j]`: from hole i's configuration to hole j's; n × n.
    pub between_s: Vec<Vec<f64>>,
}

/// Hole `left` drilled by the left boom and hole `right` by the right boom may not be drilled
/// at the same time: the intervals [start, end] must not overlap.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Conflict {
    /// Hole index when on the left boom.
    pub left: usize,
    /// Hole index when on the right boom.
    pub right: usize,
}

/// A whole schedule instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Instance {
    /// The holes, indexed 0..n in every other field.
    pub holes: Vec<HoleTimes>,
    /// Move times of the left and the right boom.
    pub moves: [BoomMoves; BOOMS],
    /// Pairs that may not overlap in time.
    pub conflicts: Vec<Conflict>,
}

/// Why an instance is malformed. Each variant carries the offending numbers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InstanceError {
    /// A drill time is negative, infinite or NaN.
    #[error(
        "hole {hole} (\"{id}\"): drill time on boom {boom} is {value} s, expected a finite value ≥ 0"
    )]
    BadDrillTime {
        /// Hole index.
        hole: usize,
        /// Hole id.
        id: String,
        /// Boom index (0 left, 1 right).
        boom: usize,
        /// The value given.
        value: f64,
    },
    /// A move-time table has the wrong shape.
    #[error("boom {boom}: {what} has {found} entries, expected {expected}")]
    Shape {
        /// Boom index.
        boom: usize,
        /// Which table or row.
        what: String,
        /// Entries found.
        found: usize,
        /// Entries expected (the number of holes).
        expected: usize,
    },
    /// A move time used by the schedule is negative, infinite or NaN.
    #[error("boom {boom}: move time {what} is {value} s, expected a finite value ≥ 0")]
    BadMoveTime {
        /// Boom index.
        boom: usize,
        /// Which move, e.g. "3 → 7" or "park → 2".
        what: String,
        /// The value given.
        value: f64,
    },
    /// A conflict names a hole that does not exist.
    #[error("conflict {conflict}: hole index {hole} out of range (there are {holes} holes)")]
    ConflictIndex {
        /// Conflict index.
        conflict: usize,
        /// The bad hole index.
        hole: usize,
        /// Number of holes.
        holes: usize,
    },
}

/// The validated instance in flat arrays. Unreachable entries hold `f64::INFINITY`.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Number of holes.
    pub n: usize,
    /// `drill_s[k][h]`, s; infinite where boom k cannot reach h.
    pub drill_s: [Vec<f64>; BOOMS],
    /// `park_s[k][h]`, s.
    pub park_s: [Vec<f64>; BOOMS],
    /// `move_s[k][i * n + j]`, s.
    pub move_s: [Vec<f64>; BOOMS],
    /// The conflicts, indexed as in the instance (a self-pair never binds and has no edges).
    pub conflicts: Vec<Conflict>,
    /// For each hole h: the conflicts (partner, conflict index) where h is the left hole.
    pub as_left: Vec<Vec<(usize, usize)>>,
    /// For each hole h: the conflicts (partner, conflict index) where h is the right hole.
    pub as_right: Vec<Vec<(usize, usize)>>,
}

impl Problem {
    /// Validates `instance`.
    pub fn new(instance: &Instance) -> Result<Problem, InstanceError> {
        let n = instance.holes.len();
        let mut drill_s = [vec![f64::INFINITY; n], vec![f64::INFINITY; n]];
        for (h, hole) in instance.holes.iter().enumerate() {
            for (k, given) in hole.drill_s.iter().enumerate() {
                if let Some(d) = *given {
                    if !(d.is_finite() && d >= 0.0) {
                        return Err(InstanceError::BadDrillTime {
                            hole: h,
                            id: hole.id.clone(),
                            boom: k,
                            value: d,
                        });
                    }
                    drill_s[k][h] = d;
                }
            }
        }
        let mut park_s = [Vec::new(), Vec::new()];
        let mut move_s = [Vec::new(), Vec::new()];
        for k in 0..BOOMS {
            let moves = &instance.moves[k];
            let shape = |what: &str, found: usize| InstanceError::Shape {
                boom: k,
                what: what.to_string(),
                found,
                expected: n,
            };
            if moves.park_s.len() != n {
                return Err(shape("park_s", moves.park_s.len()));
            }
            if moves.between_s.len() != n {
                return Err(shape("between_s", moves.between_s.len()));
            }
            let reach = |h: usize| drill_s[k][h].is_finite();
            let bad = |what: String, value: f64| InstanceError::BadMoveTime {
                boom: k,
                what,
                value,
            };
            let mut flat = vec![0.0; n * n];
            for (i, row) in moves.between_s.iter().enumerate() {
                if row.len() != n {
                    return Err(shape(&format!("between_s[{i}]"), row.len()));
                }
                for (j, &m) in row.iter().enumerate() {
                    if reach(i) && reach(j) && i != j {
                        if !(m.is_finite() && m >= 0.0) {
                            return Err(bad(format!("{i} → {j}"), m));
                        }
                        flat[i * n + j] = m;
                    }
                }
            }
            for (h, &m) in moves.park_s.iter().enumerate() {
                if reach(h) && !(m.is_finite() && m >= 0.0) {
                    return Err(bad(format!("park → {h}"), m));
                }
            }
            park_s[k] = moves.park_s.clone();
            move_s[k] = flat;
        }
        let mut as_left = vec![Vec::new(); n];
        let mut as_right = vec![Vec::new(); n];
        for (c, conflict) in instance.conflicts.iter().enumerate() {
            for hole in [conflict.left, conflict.right] {
                if hole >= n {
                    return Err(InstanceError::ConflictIndex {
                        conflict: c,
                        hole,
                        holes: n,
                    });
                }
            }
            // A hole cannot be on both booms, so a self-pair never binds.
            if conflict.left != conflict.right {
                as_left[conflict.left].push((conflict.right, c));
                as_right[conflict.right].push((conflict.left, c));
            }
        }
        Ok(Problem {
            n,
            drill_s,
            park_s,
            move_s,
            conflicts: instance.conflicts.clone(),
            as_left,
            as_right,
        })
    }

    /// Whether boom `k` can reach hole `h`.
    pub fn reaches(&self, k: usize, h: usize) -> bool {
        self.drill_s[k][h].is_finite()
    }

    /// Move time of boom `k` from hole `from` (or park if `None`) to hole `to`, s.
    pub fn move_s(&self, k: usize, from: Option<usize>, to: usize) -> f64 {
        match from {
            Some(i) => self.move_s[k][i * self.n + to],
            None => self.park_s[k][to],
        }
    }
}

/// A test instance: `n` holes of 10 s on either boom, 1 s between any two holes, park moves
/// `park_s` (the same on both booms), and `conflicts`.
#[cfg(test)]
pub(crate) fn uniform_instance(park_s: Vec<f64>, conflicts: Vec<Conflict>) -> Instance {
    let n = park_s.len();
    Instance {
        holes: (0..n)
            .map(|h| HoleTimes {
                id: format!("H{h}"),
                drill_s: [Some(10.0), Some(10.0)],
                reasons: Vec::new(),
            })
            .collect(),
        moves: std::array::from_fn(|_| BoomMoves {
            park_s: park_s.clone(),
            between_s: vec![vec![1.0; n]; n],
        }),
        conflicts,
    }
}
