//! The total-station survey of Sec. 3.1: ground truth for E, roll and pitch.
//!
//! E = (y_L + y_R)/2 − offset(GF); roll = atan((z_L − z_R)/(y_L − y_R)); pitch =
//! atan((z_1 − z_2)/(x_1 − x_2)). The survey does not give the carriage's height, its yaw or
//! its distance to the face; H is filled in only when the muck height was measured.

use super::{LocateError, Location};
use crate::obs::TotalStation;

/// Locates from a survey. `carriage_height` is h, to report V = H + h when H is measured.
pub fn locate(s: &TotalStation, carriage_height: f64) -> Result<Location, LocateError> {
    let m = |p: (f64, f64, f64)| (p.0 * 1000.0, p.1 * 1000.0, p.2 * 1000.0);
    let (wl, wr, w1, w2) = (m(s.w_left_m), m(s.w_right_m), m(s.w_front_m), m(s.w_back_m));
    let all = [wl, wr, w1, w2];
    if !all
        .iter()
        .all(|p| p.0.is_finite() && p.1.is_finite() && p.2.is_finite())
        || !s.reference_line_offset_mm.is_finite()
    {
        return Err(LocateError::DegenerateSurvey(
            "a coordinate is not a finite number",
        ));
    }
    if (wl.1 - wr.1).abs() < 1.0 {
        return Err(LocateError::DegenerateSurvey(
            "W_L and W_R must be apart across the carriage",
        ));
    }
    if (w1.0 - w2.0).abs() < 1.0 {
        return Err(LocateError::DegenerateSurvey(
            "W_1 and W_2 must be apart along the carriage",
        ));
    }
    let mut loc = Location::empty("total-station");
    let e = 0.5 * (wl.1 + wr.1) - s.reference_line_offset_mm;
    loc.u = Some(e);
    loc.e = Some(e);
    loc.roll = Some(((wl.2 - wr.2) / (wl.1 - wr.1)).atan());
    loc.pitch = Some(((w1.2 - w2.2) / (w1.0 - w2.0)).atan());
    if let Some(h) = s.muck_mm {
        loc.h = Some(h);
        loc.v = Some(h + carriage_height);
    }
    Ok(loc)
}
