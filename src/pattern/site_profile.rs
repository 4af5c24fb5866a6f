//! A pattern is drawn for one tunnel cross-section; planning it inside another is bad input.
//!
//! The collars, look-outs and lifter heights of a pattern are laid out against its own
//! profile (`Pattern.profile`). Planned inside a site whose profile (`Site.profile`) differs,
//! its contour holes would be collared in the rock or metres inside the line, silently. So
//! the pattern's profile and the site's must be the same shape with every dimension within
//! [`PROFILE_TOLERANCE_MM`]. The check is the caller's first step before planning: the
//! binary turns a [`ProfileMismatch`] into bad input (exit code 2).

use crate::site::{Profile, Site};

use super::resolve::Pattern;

/// How far each dimension (width, height, wall) of the pattern's profile may differ from the
/// site's, mm. One millimetre: both are written by hand or by `jumbo pattern generate` to the
/// millimetre, so a real difference is at least that, while a rounding difference (a profile
/// written as 4800.0 in one file and 4800.4 in the other) is well below anything the collars'
/// layout (placed to 0.1 mm, holes of 40 mm and more) could notice. The shape must match.
pub const PROFILE_TOLERANCE_MM: f64 = 1.0;

/// The pattern was drawn for another profile than the site's.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "pattern '{pattern}' is drawn for {} {pattern_profile}, but site '{site}' is {} {site_profile}; give a site of the pattern's profile (--site) or draw the pattern for this one",
    article(pattern_profile),
    article(site_profile)
)]
pub struct ProfileMismatch {
    /// The pattern's name.
    pub pattern: String,
    /// The profile the pattern is drawn for.
    pub pattern_profile: Profile,
    /// The site's name.
    pub site: String,
    /// The site's profile.
    pub site_profile: Profile,
}

fn article(p: &Profile) -> &'static str {
    match p {
        Profile::Arch { .. } => "an",
        Profile::Rect { .. } => "a",
    }
}

/// Whether `a` and `b` are the same shape with every dimension within
/// [`PROFILE_TOLERANCE_MM`].
pub fn same_profile(a: &Profile, b: &Profile) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= PROFILE_TOLERANCE_MM;
    match (*a, *b) {
        (
            Profile::Rect {
                width_mm: w1,
                height_mm: h1,
            },
            Profile::Rect {
                width_mm: w2,
                height_mm: h2,
            },
        ) => close(w1, w2) && close(h1, h2),
        (
            Profile::Arch {
                width_mm: w1,
                height_mm: h1,
                wall_mm: s1,
            },
            Profile::Arch {
                width_mm: w2,
                height_mm: h2,
                wall_mm: s2,
            },
        ) => close(w1, w2) && close(h1, h2) && close(s1, s2),
        _ => false,
    }
}

/// Checks that `pattern` is drawn for `site`'s profile ([`same_profile`]).
pub fn check_site_profile(pattern: &Pattern, site: &Site) -> Result<(), ProfileMismatch> {
    if same_profile(&pattern.profile, &site.profile) {
        Ok(())
    } else {
        Err(ProfileMismatch {
            pattern: pattern.name.clone(),
            pattern_profile: pattern.profile,
            site: site.name.clone(),
            site_profile: site.profile,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::site::paper_site;

    fn pattern_on(profile: Profile) -> Pattern {
        Pattern {
            name: "X".into(),
            note: String::new(),
            profile,
            round_mm: 3000.0,
            holes: Vec::new(),
        }
    }

    const LARGE: Profile = Profile::Arch {
        width_mm: 6000.0,
        height_mm: 5000.0,
        wall_mm: 2000.0,
    };

    #[test]
    fn the_paper_profile_agrees_with_the_paper_site_within_a_millimetre() {
        let site = paper_site();
        assert_eq!(check_site_profile(&pattern_on(site.profile), &site), Ok(()));
        let nudged = Profile::Arch {
            width_mm: 4800.9,
            height_mm: 3599.1,
            wall_mm: 1201.0,
        };
        assert_eq!(check_site_profile(&pattern_on(nudged), &site), Ok(()));
    }

    #[test]
    fn a_larger_arch_is_named_with_both_profiles() {
        let site = paper_site();
        let e = check_site_profile(&pattern_on(LARGE), &site).unwrap_err();
        assert_eq!(
            e.to_string(),
            "pattern 'X' is drawn for an arch 6000 × 5000 mm with 2000 mm walls, but site \
             'Wu & Gong 2019 test roadway' is an arch 4800 × 3600 mm with 1200 mm walls; give \
             a site of the pattern's profile (--site) or draw the pattern for this one"
        );
    }

    #[test]
    fn each_dimension_beyond_a_millimetre_and_the_shape_count() {
        let site = paper_site();
        for (w, h, s) in [
            (4801.1, 3600.0, 1200.0),
            (4800.0, 3598.9, 1200.0),
            (4800.0, 3600.0, 1201.1),
        ] {
            let p = Profile::Arch {
                width_mm: w,
                height_mm: h,
                wall_mm: s,
            };
            assert!(check_site_profile(&pattern_on(p), &site).is_err(), "{p}");
        }
        let rect = Profile::Rect {
            width_mm: 4800.0,
            height_mm: 3600.0,
        };
        let e = check_site_profile(&pattern_on(rect), &site).unwrap_err();
        assert!(
            e.to_string()
                .contains("drawn for a rectangle 4800 × 3600 mm, but"),
            "{e}"
        );
    }
}
