//! The motion law a plan assumes and `check` verifies: how a boom goes from one
//! configuration to the next between the times the plan gives.
//!
//! A plan states, per boom, when each move starts (the previous stay's `depart_s`, or the
//! time it leaves park) and when it ends (the next hole's `start_s`, or the time it is back
//! at park). Its clearance figures and its timeline hold only if the boom is where the law
//! puts it at every moment in between, so the plan file records the law and the rig's
//! controller must follow it.

use serde::{Deserialize, Serialize};

/// The law's name as the plan file records it ([`MotionLaw::JointLinear`]).
pub const MOTION_LAW: &str = "joint_linear";

/// How a boom moves between two configurations of a plan, as the rig's controller must
/// execute it for the plan's clearance guarantees to hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionLaw {
    /// Each move is a synchronised straight line in joint space over its stated duration.
    ///
    /// For a rig integrator: a move from joints q_a (leaving at t_a) to q_b (arriving at
    /// t_b) must put every joint i at q_a,i + u (q_b,i − q_a,i) at time t, with
    /// u = (t − t_a) / (t_b − t_a), for all six joints together — all start at t_a and all
    /// arrive at t_b, none ahead of the others, with no detour through other
    /// configurations. A controller that moves each joint at its own top speed, or that
    /// plans its own path in Cartesian space, sweeps other volumes and is not covered by
    /// the plan's check. Slowing down uniformly (arriving later, the same path) keeps the
    /// path but not the timing the plan's other boom relies on.
    #[default]
    JointLinear,
}

impl MotionLaw {
    /// The law's name in the plan file.
    pub fn name(self) -> &'static str {
        match self {
            MotionLaw::JointLinear => MOTION_LAW,
        }
    }

    /// Where a move from `from` at `t0` to `to` at `t1` is at time `t` (clamped to the
    /// move; a move of no or non-finite duration is at `from`).
    pub fn at<const N: usize>(
        self,
        from: &[f64; N],
        to: &[f64; N],
        t0: f64,
        t1: f64,
        t: f64,
    ) -> [f64; N] {
        let span = t1 - t0;
        let u = if span.is_finite() && span > 0.0 {
            ((t - t0) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        std::array::from_fn(|i| from[i] + u * (to[i] - from[i]))
    }
}

impl std::fmt::Display for MotionLaw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_law_serialises_under_its_recorded_name() {
        let json = serde_json::to_string(&MotionLaw::JointLinear).unwrap();
        assert_eq!(json, format!("\"{MOTION_LAW}\""));
        let text = ron::to_string(&MotionLaw::JointLinear).unwrap();
        assert_eq!(text, MOTION_LAW);
        assert_eq!(MotionLaw::JointLinear.to_string(), MOTION_LAW);
        let back: MotionLaw = ron::from_str(&text).unwrap();
        assert_eq!(back, MotionLaw::JointLinear);
    }

    #[test]
    fn joint_linear_is_linear_in_time_and_clamped() {
        let law = MotionLaw::JointLinear;
        let (a, b) = ([0.0, 10.0], [4.0, 2.0]);
        assert_eq!(law.at(&a, &b, 1.0, 5.0, 2.0), [1.0, 8.0]);
        assert_eq!(law.at(&a, &b, 1.0, 5.0, 9.0), b);
        assert_eq!(law.at(&a, &b, 1.0, 5.0, 0.0), a);
        assert_eq!(law.at(&a, &b, 1.0, f64::NAN, 3.0), a);
    }
}
