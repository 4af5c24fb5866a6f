//! The paper's Section 3.4 what-if (Figs. 11-12), from one boom's real readings.
//!
//! Fig. 11: the left boom's T_C^L turned about O_L by an assumed θ_L; E and H follow from
//! eq. (10) and change with the assumption (METHOD.md §6: H = 782/501/224 mm at θ_L =
//! −10/0/+10°). Fig. 12: a hole planned at the other laser point from that pose, drilled from
//! the true pose (the dual method's T_C^GL, θ_L = 3.38°), lands a chord
//! 2·|O_L O_R|·sin(Δθ/2) away: about 752 mm at θ_L = −10°.

use nalgebra::Point3;

use crate::locate::alignment::of_side;
use crate::locate::{Inputs, LocateError, RootRule, dual};
use crate::rig::Side;

/// One point of Figs. 11-12. Lengths mm, angles radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThetaPoint {
    /// The assumed θ on the aligned side.
    pub theta_rad: f64,
    /// Assumed minus true θ.
    pub theta_error_rad: f64,
    /// E from the assumed θ.
    pub e_mm: f64,
    /// H from the assumed θ.
    pub h_mm: f64,
    /// How far a hole at the other laser point lands from it (Fig. 12).
    pub far_error_mm: f64,
    /// The same for a hole at the aligned laser point (zero: the turn is about it).
    pub near_error_mm: f64,
}

/// Figs. 11-12 for the boom on `side` at each assumed θ in `thetas_rad`, with the dual
/// method's pose on that side as the truth. `inputs` must carry both booms' readings.
pub fn theta_sweep(
    inputs: &Inputs,
    side: Side,
    thetas_rad: &[f64],
) -> Result<(f64, Vec<ThetaPoint>), LocateError> {
    let a = of_side(inputs, side, "single")?;
    let truth_loc = dual::locate(inputs, RootRule::Agreement)?;
    let (truth, theta_true) = match side {
        Side::Left => (truth_loc.pose_left, truth_loc.theta_left),
        Side::Right => (truth_loc.pose_right, truth_loc.theta_right),
    };
    let (Some(truth), Some(theta_true)) = (truth, theta_true) else {
        return Err(LocateError::MissingReadings {
            method: "dual",
            side: side.other(),
        });
    };
    let far = inputs.site.laser(side.other());
    let near = inputs.site.laser(side);
    let h = inputs.rig.carriage_height;
    let points = thetas_rad
        .iter()
        .map(|&theta| {
            let est = a.carriage_in_face(theta);
            let landed = |p: nalgebra::Vector2<f64>| {
                let point = Point3::new(p.x, p.y, 0.0);
                (truth * (est.inverse() * point) - point).norm()
            };
            let o = est.translation.vector;
            ThetaPoint {
                theta_rad: theta,
                theta_error_rad: theta - theta_true,
                e_mm: o.x,
                h_mm: o.y - h,
                far_error_mm: landed(far),
                near_error_mm: landed(near),
            }
        })
        .collect();
    Ok((theta_true, points))
}
