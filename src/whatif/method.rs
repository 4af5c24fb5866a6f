//! The positioning methods a what-if compares, and which half of the face is each one's
//! positioning side.
//!
//! `dual` and `fused` use both booms; `single-left`/`single-right` align one boom and assume
//! θ = 0 about its laser (the original method); `single-*-tilt` take θ from the tilt
//! sensor's roll instead.

use super::sensors::Sensed;
use crate::locate::{FusedOptions, Method, RootRule, ThetaSource};
use crate::rig::Side;

/// A positioning method as the what-if runs it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WhatifMethod {
    /// The dual-boom triangle with the root-agreement rule.
    Dual,
    /// The ten-condition least-squares fit.
    Fused,
    /// One boom, θ assumed 0.
    Single(Side),
    /// One boom, θ from the tilt sensor's roll.
    SingleTilt(Side),
}

impl WhatifMethod {
    /// Every method, in report order.
    pub const ALL: [WhatifMethod; 6] = [
        WhatifMethod::Dual,
        WhatifMethod::Fused,
        WhatifMethod::Single(Side::Left),
        WhatifMethod::Single(Side::Right),
        WhatifMethod::SingleTilt(Side::Left),
        WhatifMethod::SingleTilt(Side::Right),
    ];

    /// The name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            WhatifMethod::Dual => "dual",
            WhatifMethod::Fused => "fused",
            WhatifMethod::Single(Side::Left) => "single-left",
            WhatifMethod::Single(Side::Right) => "single-right",
            WhatifMethod::SingleTilt(Side::Left) => "single-left-tilt",
            WhatifMethod::SingleTilt(Side::Right) => "single-right-tilt",
        }
    }

    /// The method called `name`, if any.
    pub fn parse(name: &str) -> Option<WhatifMethod> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The half of the face counted as the positioning side: the aligned boom's half for a
    /// single-boom method, the left half (+X_G) for the two-boom methods.
    pub fn positioning_side(self) -> Side {
        match self {
            WhatifMethod::Dual | WhatifMethod::Fused => Side::Left,
            WhatifMethod::Single(s) | WhatifMethod::SingleTilt(s) => s,
        }
    }

    /// Whether the method uses one boom only (and so cannot see the face's tilt).
    pub fn is_single(self) -> bool {
        matches!(self, WhatifMethod::Single(_) | WhatifMethod::SingleTilt(_))
    }

    /// The locate method for this scenario's sensor data.
    pub fn locate_method(self, sensed: &Sensed) -> Method {
        match self {
            WhatifMethod::Dual => Method::Dual(RootRule::Agreement),
            WhatifMethod::Fused => Method::Fused(FusedOptions::default()),
            WhatifMethod::Single(s) => Method::Single(s, ThetaSource::Assumed(0.0)),
            WhatifMethod::SingleTilt(s) => {
                Method::Single(s, ThetaSource::Roll(sensed.tilt_roll_rad))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in WhatifMethod::ALL {
            assert_eq!(WhatifMethod::parse(m.name()), Some(m));
        }
        assert_eq!(WhatifMethod::parse("single"), None);
    }
}
