//! What a pattern must be for a rig to plan it, before any work: at least one hole, and a
//! round and hole lengths the rig's rods can drill. (That the pattern and the site share a
//! profile is [`crate::pattern::check_site_profile`].)

use super::depth::DepthSettings;
use crate::pattern::Pattern;

/// Checks `pattern` against the rig's drillable lengths; the message names the field, the
/// value and the limit.
pub fn pattern_fits_rig(pattern: &Pattern, depth: &DepthSettings) -> Result<(), String> {
    if pattern.holes.is_empty() {
        return Err(format!(
            "pattern '{}' has no holes: there is nothing to plan",
            pattern.name
        ));
    }
    let max = depth.max_length_mm;
    let overdrill = depth.cut_overdrill_mm;
    if !(pattern.round_mm > 0.0 && pattern.round_mm + overdrill <= max) {
        return Err(format!(
            "pattern '{}': round_mm = {} mm is outside (0, {}] mm: the rig's longest hole (planning.depth.max_length_mm {max} mm) less the cut overdrill ({overdrill} mm)",
            pattern.name,
            pattern.round_mm,
            max - overdrill
        ));
    }
    for h in &pattern.holes {
        if !(h.length_mm > 0.0 && h.length_mm <= max) {
            return Err(format!(
                "pattern '{}', hole {}: length_mm = {} mm is outside (0, {max}] mm, the rig's longest hole (planning.depth.max_length_mm)",
                pattern.name, h.id, h.length_mm
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pattern::{Limits, check, parse};

    fn paper() -> Pattern {
        let parsed = parse(
            include_str!("../../patterns/paper-roadway-burn.ron"),
            "paper-roadway-burn.ron",
        )
        .unwrap();
        check(&parsed.file, &Limits::default())
            .valid()
            .unwrap()
            .clone()
    }

    #[test]
    fn the_paper_pattern_fits_and_near_misses_do_not() {
        let d = DepthSettings::default();
        let p = paper();
        assert_eq!(pattern_fits_rig(&p, &d), Ok(()));
        let mut long = p.clone();
        long.round_mm = d.max_length_mm - d.cut_overdrill_mm + 0.001;
        assert!(
            pattern_fits_rig(&long, &d)
                .unwrap_err()
                .contains("round_mm")
        );
        long.round_mm = d.max_length_mm - d.cut_overdrill_mm;
        assert_eq!(pattern_fits_rig(&long, &d), Ok(()));
        let mut hole = p.clone();
        hole.holes[3].length_mm = 1e9;
        let e = pattern_fits_rig(&hole, &d).unwrap_err();
        assert!(
            e.contains(&hole.holes[3].id) && e.contains("1000000000"),
            "{e}"
        );
        hole.holes[3].length_mm = f64::NAN;
        assert!(pattern_fits_rig(&hole, &d).is_err());
        let mut none = p;
        none.holes.clear();
        assert!(
            pattern_fits_rig(&none, &d)
                .unwrap_err()
                .contains("no holes")
        );
    }
}
