//! Unit conversions at the boundary: files and the command line speak millimetres and
//! degrees, the core speaks millimetres and radians. Every conversion goes through here so
//! that it happens once and visibly.

/// Degrees to radians.
pub fn rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees.
pub fn deg(rad: f64) -> f64 {
    rad.to_degrees()
}
