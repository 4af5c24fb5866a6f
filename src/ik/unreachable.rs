//! Why a target is out of reach, as a value: the cause that [`super::diagnose()`] found and
//! the numbers behind it, in the user's units (degrees, mm), with the sentence the plan and
//! `jumbo ik` print.
//!
//! Three causes are told apart, because they ask for different remedies: only the planning
//! margin blocks the target (a smaller margin would do), a joint limit blocks it (the joint
//! named would have to travel further), or no widening of the limits that was tried reaches
//! it (the target lies outside the boom's workspace).

use std::fmt;

use super::task::TaskError;
use crate::rig::JointVector;

/// One joint of a configuration that reaches the target, at a value the plan does not allow.
#[derive(Debug, Clone, PartialEq)]
pub struct JointNeed {
    /// Index of the joint (0-based).
    pub joint: usize,
    /// Its name.
    pub name: String,
    /// The value it would need (user unit).
    pub needed: f64,
    /// Its range, lower end (user unit).
    pub min: f64,
    /// Its range, upper end (user unit).
    pub max: f64,
    /// The planning margin kept inside each end of the range (user unit).
    pub margin: f64,
    /// "deg" or "mm".
    pub unit: &'static str,
}

impl JointNeed {
    /// How far `needed` lies past the range (user unit, positive), 0 inside it.
    pub fn past_limit(&self) -> f64 {
        (self.min - self.needed)
            .max(self.needed - self.max)
            .max(0.0)
    }

    /// How far `needed` lies inside the margin at the nearer end (user unit), 0 outside it.
    pub fn into_margin(&self) -> f64 {
        if self.past_limit() > 0.0 {
            return 0.0;
        }
        let from_end = (self.needed - self.min).min(self.max - self.needed);
        (self.margin - from_end).max(0.0)
    }

    /// The end of the range `needed` is nearer to, as a word and a value.
    fn nearer_end(&self) -> (&'static str, f64) {
        if self.needed - self.min < self.max - self.needed {
            ("min", self.min)
        } else {
            ("max", self.max)
        }
    }
}

/// Which limits a diagnosis solve widened.
#[derive(Debug, Clone, PartialEq)]
pub enum Relaxed {
    /// One joint's limits, by `amount` (user unit) at each end.
    One {
        /// Index of the joint.
        joint: usize,
        /// Its name.
        name: String,
        /// The widening at each end (user unit).
        amount: f64,
        /// "deg" or "mm".
        unit: &'static str,
    },
    /// Every joint's limits, each by `fraction` of its range (a revolute joint's by at
    /// most what makes its range a full turn).
    Every {
        /// The widening as a fraction of each range.
        fraction: f64,
    },
}

/// The cause of an unreachable target.
#[derive(Debug, Clone, PartialEq)]
pub enum Cause {
    /// A solve with no margin reaches the target inside the true ranges: only the planning
    /// margin blocks it. The joints listed would sit inside their margins.
    Margin(Vec<JointNeed>),
    /// A solve with `relaxed` limits reaches the target; the joints listed would go past
    /// their limits (the one nearest its limit, relative to its range, first).
    Limits {
        /// The joints past their limits.
        joints: Vec<JointNeed>,
        /// The widening that reached the target.
        relaxed: Relaxed,
    },
    /// No solve reached the target, the widest relaxation tried (`relaxed`) included.
    Workspace {
        /// The widest relaxation tried.
        relaxed: Relaxed,
        /// Whether that solve proved the target out of reach of the widened box (not only
        /// failed to find it).
        proven: bool,
    },
    /// A solve started from the closest configuration reaches the target inside the
    /// margins: the planning solve's seeds missed it.
    Missed,
}

/// Why a target is unreachable.
#[derive(Debug, Clone, PartialEq)]
pub struct Unreachable {
    /// The closest configuration found inside the margins.
    pub closest: JointVector,
    /// Its remaining error.
    pub error: TaskError,
    /// What keeps the target out of reach.
    pub cause: Cause,
}

impl Unreachable {
    /// The joint that blocks the target, if a limit (not the margin, not the workspace) does.
    pub fn blocking(&self) -> Option<&JointNeed> {
        match &self.cause {
            Cause::Limits { joints, .. } => joints.first(),
            _ => None,
        }
    }
}

/// A number with at most `digits` decimals and no trailing zeros ("3039", "0.21").
fn num(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".to_string() } else { s }
}

/// A miss with the decimals its size needs: "74.5", "0.42", "0.004".
fn short(v: f64) -> String {
    let digits = match v.abs() {
        a if a >= 10.0 => 1,
        a if a >= 0.1 => 2,
        _ => 3,
    };
    format!("{v:.digits$}")
}

fn write_list<T>(
    f: &mut fmt::Formatter<'_>,
    items: &[T],
    each: impl Fn(&mut fmt::Formatter<'_>, &T) -> fmt::Result,
) -> fmt::Result {
    for (k, item) in items.iter().enumerate() {
        match k {
            0 => {}
            _ if k + 1 == items.len() => f.write_str(" and ")?,
            _ => f.write_str(", ")?,
        }
        each(f, item)?;
    }
    Ok(())
}

impl fmt::Display for Relaxed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Relaxed::One {
                name, amount, unit, ..
            } => write!(f, "{name}'s limits widened by {amount:.1} {unit}"),
            Relaxed::Every { fraction } if *fraction == 1.0 => {
                f.write_str("every joint's limits widened by its whole range")
            }
            Relaxed::Every { fraction } if *fraction > 1.0 => write!(
                f,
                "every joint's limits widened by {} times its range",
                num(*fraction, 2)
            ),
            Relaxed::Every { fraction } => write!(
                f,
                "every joint's limits widened by {} % of its range",
                num(100.0 * fraction, 1)
            ),
        }
    }
}

impl fmt::Display for Unreachable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.cause {
            Cause::Margin(joints) => {
                let margins: Vec<String> = joints
                    .iter()
                    .map(|j| format!("{} {}", num(j.margin, 2), j.unit))
                    .fold(Vec::new(), |mut v, m| {
                        if !v.contains(&m) {
                            v.push(m);
                        }
                        v
                    });
                let (noun, verb) = match margins.len() {
                    1 => ("margin", "blocks"),
                    _ => ("margins", "block"),
                };
                write!(
                    f,
                    "reachable inside the joint ranges; only the {} planning {noun} {verb} it: ",
                    margins.join(" and ")
                )?;
                write_list(f, joints, |f, j| {
                    let (end, at) = j.nearer_end();
                    let u = j.unit;
                    write!(
                        f,
                        "{} would sit {:.2} {u} inside it (at {:.2} {u}, {end} {:.1} {u})",
                        j.name,
                        j.into_margin(),
                        j.needed,
                        at
                    )
                })?;
            }
            Cause::Limits { joints, relaxed } => {
                write_list(f, joints, |f, j| {
                    let (end, at) = j.nearer_end();
                    let u = j.unit;
                    write!(
                        f,
                        "joint {} would need {:.1} {u}, {:.1} {u} past its {end} {at:.1} {u}",
                        j.name,
                        j.needed,
                        j.past_limit()
                    )
                })?;
                write!(f, " (reached with {relaxed})")?;
            }
            Cause::Workspace { relaxed, proven } => {
                f.write_str("outside the boom's workspace: ")?;
                f.write_str(if *proven {
                    "proven out of reach"
                } else {
                    "not reached"
                })?;
                write!(
                    f,
                    " even with {relaxed} (revolute joints to at most a full turn)"
                )?;
            }
            Cause::Missed => f.write_str(
                "not reached by the planning solve, yet a solve from its closest configuration \
                 reaches it inside the margins",
            )?,
        }
        write!(
            f,
            "; closest configuration misses by {} mm and {} deg",
            short(self.error.position_mm),
            short(self.error.angle_rad.to_degrees())
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn need(needed: f64) -> JointNeed {
        JointNeed {
            joint: 5,
            name: "d6".into(),
            needed,
            min: 1739.0,
            max: 3039.0,
            margin: 5.0,
            unit: "mm",
        }
    }

    #[test]
    fn excess_and_margin_depth_are_measured_from_the_nearer_end() {
        assert_eq!(need(3045.5).past_limit(), 6.5);
        assert_eq!(need(3045.5).into_margin(), 0.0);
        assert_eq!(need(1730.0).past_limit(), 9.0);
        assert_eq!(need(3037.0).into_margin(), 3.0);
        assert_eq!(need(1740.0).into_margin(), 4.0);
        assert_eq!(need(2000.0).into_margin(), 0.0);
        assert_eq!(need(2000.0).past_limit(), 0.0);
    }

    #[test]
    fn numbers_print_without_noise() {
        assert_eq!(num(3039.0, 2), "3039");
        assert_eq!(num(0.5, 2), "0.5");
        assert_eq!(num(-0.0001, 2), "0");
        assert_eq!(short(74.51), "74.5");
        assert_eq!(short(0.4249), "0.42");
        assert_eq!(short(0.0042), "0.004");
    }

    #[test]
    fn lists_join_with_commas_and_a_final_and() {
        let why = Unreachable {
            closest: [0.0; 6],
            error: TaskError {
                position_mm: 12.0,
                angle_rad: 0.0,
            },
            cause: Cause::Limits {
                joints: vec![need(3100.0), need(3050.0), need(1700.0)],
                relaxed: Relaxed::Every { fraction: 1.0 },
            },
        };
        assert_eq!(
            why.to_string(),
            "joint d6 would need 3100.0 mm, 61.0 mm past its max 3039.0 mm, \
             joint d6 would need 3050.0 mm, 11.0 mm past its max 3039.0 mm and \
             joint d6 would need 1700.0 mm, 39.0 mm past its min 1739.0 mm \
             (reached with every joint's limits widened by its whole range); \
             closest configuration misses by 12.0 mm and 0.000 deg"
        );
    }
}
