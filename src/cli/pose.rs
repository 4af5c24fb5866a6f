//! Locating for the commands that need a full pose (`reach`, `plan`): the dual or fused
//! method, the carriage pose and the face offset, with one error path.

use clap::ValueEnum;
use jumbo::kinematics::Pose;
use jumbo::locate::{FusedOptions, Inputs, Location, Method, RootRule, locate};

use super::error::CliError;
use super::inputs::Loaded;

/// Positioning methods that give a full pose and the face offset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PoseMethod {
    /// The paper's dual-boom triangle.
    Dual,
    /// The ten-condition least-squares fit.
    Fused,
}

/// A location with its pose and face offset known.
pub struct Located {
    /// Everything the method found.
    pub location: Location,
    /// T_C^G.
    pub carriage_in_face: Pose,
    /// How much further the face has advanced at the left laser, mm.
    pub left_ahead_mm: f64,
}

/// The inputs of `loaded` for the boom-based methods.
pub fn inputs(loaded: &Loaded) -> Inputs<'_> {
    Inputs {
        rig: &loaded.rig,
        site: &loaded.site,
        left: loaded.obs.left_readings(),
        right: loaded.obs.right_readings(),
        survey: None,
    }
}

/// Locates with `method`; bad readings or lasers are bad input.
pub fn locate_pose(loaded: &Loaded, method: PoseMethod) -> Result<Located, CliError> {
    let method = match method {
        PoseMethod::Dual => Method::Dual(RootRule::Agreement),
        PoseMethod::Fused => Method::Fused(FusedOptions::default()),
    };
    let location = locate(&inputs(loaded), &method).map_err(CliError::input)?;
    let (Some(carriage_in_face), Some(left_ahead_mm)) =
        (location.carriage_in_face, location.left_ahead)
    else {
        return Err(CliError::Failed("the method gave no full pose".into()));
    };
    Ok(Located {
        location,
        carriage_in_face,
        left_ahead_mm,
    })
}
