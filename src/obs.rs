//! An observation: what the rig measured at one parking. Boom readings after laser
//! alignment, and optionally a total-station survey (Sec. 3.1) as ground truth.

use serde::{Deserialize, Serialize};

use crate::rig::reading::Readings;
use crate::ron_text::RonError;

/// The paper's observation (Sec. 3.1-3.2), embedded as the default.
pub const PAPER_OBS_RON: &str = include_str!("../examples/paper/obs.ron");

/// An observation file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Observation {
    /// Left boom readings r1..r6 (deg ×5, mm), if aligned.
    #[serde(default)]
    pub left: Option<(f64, f64, f64, f64, f64, f64)>,
    /// Right boom readings r1..r6, if aligned.
    #[serde(default)]
    pub right: Option<(f64, f64, f64, f64, f64, f64)>,
    /// A total-station survey of the carriage.
    #[serde(default)]
    pub total_station: Option<TotalStation>,
}

/// Total-station points (Sec. 3.1), metres, in the station's frame: station at F, zero
/// bearing along FG; x along FG, y across (away from line GF), z up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TotalStation {
    /// W_L, a point on the carriage's left side.
    pub w_left_m: (f64, f64, f64),
    /// W_R, the matching point on the right side.
    pub w_right_m: (f64, f64, f64),
    /// W_1, the front point on the right side panel.
    pub w_front_m: (f64, f64, f64),
    /// W_2, the back point on the right side panel.
    pub w_back_m: (f64, f64, f64),
    /// Distance of the line GF (y = 0) from the tunnel centreline, mm.
    pub reference_line_offset_mm: f64,
    /// Muck height under the tracks measured directly, mm, if it was.
    #[serde(default)]
    pub muck_mm: Option<f64>,
}

impl Observation {
    /// Left readings as an array.
    pub fn left_readings(&self) -> Option<Readings> {
        self.left.map(tuple6)
    }

    /// Right readings as an array.
    pub fn right_readings(&self) -> Option<Readings> {
        self.right.map(tuple6)
    }
}

fn tuple6(t: (f64, f64, f64, f64, f64, f64)) -> Readings {
    [t.0, t.1, t.2, t.3, t.4, t.5]
}

/// The most muck a survey may report under the tracks, mm.
pub const MAX_MUCK_MM: f64 = 3000.0;

/// Parses an observation from RON text named `source_name`; a survey's numbers must be
/// finite and its muck in [0, [`MAX_MUCK_MM`]] (the error points at the field).
pub fn from_ron(text: &str, source_name: &str) -> Result<Observation, RonError> {
    let obs: Observation = crate::ron_text::parse(text, source_name)?;
    if let Some(ts) = &obs.total_station {
        let at = |field: &str, message: String| {
            let (line, column) = field_position(text, field);
            RonError::at(source_name, line, column, message)
        };
        let points = [
            ("w_left_m", ts.w_left_m),
            ("w_right_m", ts.w_right_m),
            ("w_front_m", ts.w_front_m),
            ("w_back_m", ts.w_back_m),
        ];
        for (field, (x, y, z)) in points {
            if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                return Err(at(
                    field,
                    format!("total_station.{field} ({x}, {y}, {z}) is not finite"),
                ));
            }
        }
        if !ts.reference_line_offset_mm.is_finite() {
            return Err(at(
                "reference_line_offset_mm",
                format!(
                    "total_station.reference_line_offset_mm = {} is not finite",
                    ts.reference_line_offset_mm
                ),
            ));
        }
        if let Some(m) = ts.muck_mm
            && !(0.0..=MAX_MUCK_MM).contains(&m)
        {
            return Err(at(
                "muck_mm",
                format!("total_station.muck_mm = {m} mm is outside [0, {MAX_MUCK_MM}] mm"),
            ));
        }
    }
    Ok(obs)
}

/// The 1-based line and column of the first `field:` in `text`, or (1, 1).
fn field_position(text: &str, field: &str) -> (usize, usize) {
    let key = format!("{field}:");
    text.lines()
        .enumerate()
        .find_map(|(i, l)| l.find(&key).map(|c| (i + 1, c + 1)))
        .unwrap_or((1, 1))
}

/// The paper's observation.
pub fn paper_observation() -> Observation {
    // Embedded and covered by tests.
    from_ron(PAPER_OBS_RON, "examples/paper/obs.ron").expect("embedded paper observation is valid")
}
