//! The rules of the Swedish tunnel-round design method, each written once with its source.
//!
//! Sources: R. Holmberg, "Charge calculations for tunnelling", in *Underground Mining
//! Methods Handbook* (W. A. Hustrulid, ed.), SME, 1982; restated with worked examples in
//! P.-A. Persson, R. Holmberg, J. Lee, *Rock Blasting and Explosives Engineering*, CRC
//! Press, 1994, ch. 12, and in C. López Jimeno et al., *Drilling and Blasting of Rocks*,
//! Balkema, 1995, ch. 26. The formulas are in metres and kg/m as printed; the functions
//! take and return millimetres and convert inside.
//!
//! Holmberg's burdens take the charge concentration in kg of ANFO per metre. Every charged
//! hole is taken loaded with cartridged emulsion ([`EMULSION_DENSITY_KG_M3`], cartridges
//! [`CARTRIDGE_CLEARANCE_MM`] narrower than the hole, weight strength
//! [`EMULSION_STRENGTH_ANFO`] relative to ANFO), as in face drilling with 42-48 mm bits.

use std::f64::consts::PI;

/// Advance per round as a fraction of the drilled depth: X = 0.95 H (Holmberg 1982).
pub const ADVANCE_PER_DEPTH: f64 = 0.95;

/// Angular drilling deviation α, m per m of hole (Holmberg 1982, F = α H + e′).
pub const ANGULAR_DEVIATION: f64 = 0.01;
/// Collaring error e′, m (Holmberg 1982).
pub const COLLARING_ERROR_M: f64 = 0.02;

/// Rock constant c, kg of ANFO per m³ (Holmberg 1982: c = 0.4 for most hard rocks).
pub const ROCK_CONSTANT: f64 = 0.4;

/// Density of a cartridged emulsion explosive, kg/m³ (typical manufacturers' data; the
/// explosive is a house choice, not part of the method).
pub const EMULSION_DENSITY_KG_M3: f64 = 1150.0;
/// Weight strength of that emulsion relative to ANFO, s_ANFO (typical manufacturers' data).
pub const EMULSION_STRENGTH_ANFO: f64 = 0.89;
/// Cartridges are this much narrower than the hole so that they can be pushed in, mm
/// (house choice: 35 mm cartridges in 45 mm holes).
pub const CARTRIDGE_CLEARANCE_MM: f64 = 10.0;

/// Smooth-blasting contour spacing, in bit diameters: S = K d with K = 15-16 (Holmberg 1982;
/// Persson et al. 1994 §12.5). The generator never exceeds the upper value.
pub const CONTOUR_SPACING_MAX_BITS: f64 = 16.0;
/// Smooth-blasting spacing/burden ratio S/B = 0.8 (Holmberg 1982).
pub const CONTOUR_SPACING_PER_BURDEN: f64 = 0.8;

/// Look-out of contour holes: the bottom may lie 0.1 m + 0.03 m per metre of hole outside
/// the contour (Persson et al. 1994 §12.5; López Jimeno et al. 1995 ch. 26). Constant part, mm.
pub const LOOK_OUT_BASE_MM: f64 = 100.0;
/// … and the part per metre of hole, mm.
pub const LOOK_OUT_PER_M_MM: f64 = 30.0;

/// Look-out (and look-down) angle of lifters, γ = 3° (Holmberg 1982), in radians. The lifter
/// count uses it as printed; the generator's look-down is at least this much, more when the
/// lifters are collared higher (see `layout`).
pub const LIFTER_LOOK_RAD: f64 = 3.0 * PI / 180.0;

/// Fixation factor and spacing/burden ratio of each zone (Holmberg 1982, table of f and S/B).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zone {
    /// Fixation factor f: how hard the burden is held.
    pub fixation: f64,
    /// Spacing/burden ratio S/B.
    pub spacing_per_burden: f64,
}

/// Lifters: f = 1.45, S/B = 1.
pub const LIFTERS: Zone = Zone {
    fixation: 1.45,
    spacing_per_burden: 1.0,
};
/// Stoping holes breaking upwards or horizontally: f = 1.45, S/B = 1.25.
pub const STOPING_UP: Zone = Zone {
    fixation: 1.45,
    spacing_per_burden: 1.25,
};
/// Stoping holes breaking downwards: f = 1.20, S/B = 1.25.
pub const STOPING_DOWN: Zone = Zone {
    fixation: 1.20,
    spacing_per_burden: 1.25,
};

/// Largest V-cut advance as a fraction of the tunnel width: 45-50 % (López Jimeno et al.
/// 1995 ch. 26; Persson et al. 1994 §12.3); the lower value is used.
pub const V_CUT_ADVANCE_PER_WIDTH: f64 = 0.45;
/// Smallest inner angle of a V-cut wedge, 60° (López Jimeno et al. 1995 ch. 26), in radians;
/// each hole leans half of it off the tunnel axis.
pub const V_CUT_APEX_RAD: f64 = 60.0 * PI / 180.0;

/// Equivalent diameter of `count` empty holes of diameter `dia_mm`: φ₂ = φ √n, mm.
pub fn equivalent_relief_mm(dia_mm: f64, count: usize) -> f64 {
    dia_mm * (count as f64).sqrt()
}

/// Largest drilled depth a parallel cut can pull with an empty hole of (equivalent)
/// diameter φ₂: H = 0.15 + 34.1 φ₂ − 39.4 φ₂² (m), in mm.
pub fn max_cut_depth_mm(relief_equiv_mm: f64) -> f64 {
    let phi = relief_equiv_mm / 1000.0;
    (0.15 + 34.1 * phi - 39.4 * phi * phi) * 1000.0
}

/// Drilling deviation at the bottom of a hole of `depth_mm`: F = α H + e′, mm.
pub fn deviation_mm(depth_mm: f64) -> f64 {
    (ANGULAR_DEVIATION * depth_mm / 1000.0 + COLLARING_ERROR_M) * 1000.0
}

/// ANFO-equivalent charge concentration q·s_ANFO of a hole of `bit_mm` loaded with
/// emulsion cartridges: ρ π d_c²/4 · s_ANFO, d_c = d − clearance, kg/m.
pub fn charge_kg_per_m(bit_mm: f64) -> f64 {
    let d = (bit_mm - CARTRIDGE_CLEARANCE_MM).max(0.0) / 1000.0;
    EMULSION_DENSITY_KG_M3 * PI * d * d / 4.0 * EMULSION_STRENGTH_ANFO
}

/// Burden of the first cut section, centre to centre from the empty hole(s):
/// B₁ = 1.7 φ₂ − F, mm.
pub fn first_section_burden_mm(relief_equiv_mm: f64, depth_mm: f64) -> f64 {
    1.7 * relief_equiv_mm - deviation_mm(depth_mm)
}

/// Burden of a later cut section opposite an opening `opening_mm` wide:
/// B = 8.8·10⁻² √(A_h q s_ANFO / (d c)) (m), never more than 2 A_h (beyond that the charge only
/// craters), mm.
pub fn section_burden_mm(opening_mm: f64, bit_mm: f64) -> f64 {
    let a = opening_mm / 1000.0;
    let b = 8.8e-2 * (a * charge_kg_per_m(bit_mm) / (bit_mm / 1000.0 * ROCK_CONSTANT)).sqrt();
    (b * 1000.0).min(2.0 * opening_mm)
}

/// Side of a cut section placed at burden `burden_mm` outside an opening `opening_mm`
/// wide: A = √2 (B + A_h / 2), mm.
pub fn section_side_mm(burden_mm: f64, opening_mm: f64) -> f64 {
    std::f64::consts::SQRT_2 * (burden_mm + opening_mm / 2.0)
}

/// Cut sections are added while the side stays within √X (X the advance, m): the cut then
/// opens a hole big enough for the stoping holes (Holmberg 1982), mm.
pub fn max_cut_side_mm(advance_mm: f64) -> f64 {
    (advance_mm / 1000.0).sqrt() * 1000.0
}

/// Maximum burden of a zone: B = 0.9 √(q s_ANFO / (c̄ f S/B)) (m), with the corrected rock
/// constant c̄ = c + 0.05 for B ≥ 1.4 m and c + 0.07/B below, in mm.
pub fn zone_burden_mm(zone: Zone, bit_mm: f64) -> f64 {
    let q = charge_kg_per_m(bit_mm);
    let burden = |c_bar: f64| 0.9 * (q / (c_bar * zone.fixation * zone.spacing_per_burden)).sqrt();
    let large = burden(ROCK_CONSTANT + 0.05);
    if large >= 1.4 {
        return large * 1000.0;
    }
    // Below 1.4 m c̄ depends on B: B = 0.9 √(q / ((c + 0.07/B) f S/B)) by fixed point.
    let mut b = large;
    for _ in 0..50 {
        b = burden(ROCK_CONSTANT + 0.07 / b);
    }
    b * 1000.0
}

/// Practical burden of a zone for holes `depth_mm` deep: B − F, mm.
pub fn practical_zone_burden_mm(zone: Zone, bit_mm: f64, depth_mm: f64) -> f64 {
    zone_burden_mm(zone, bit_mm) - deviation_mm(depth_mm)
}

/// Practical lifter burden: B − H sin γ − F, where H sin γ = `drop_mm` is how far the hole
/// bottom lies below its collar, mm.
pub fn practical_lifter_burden_mm(bit_mm: f64, depth_mm: f64, drop_mm: f64) -> f64 {
    zone_burden_mm(LIFTERS, bit_mm) - drop_mm - deviation_mm(depth_mm)
}

/// Number of lifters across a floor `width_mm` wide: N = int((W + 2 H sin γ) / B + 2).
pub fn lifter_count(width_mm: f64, depth_mm: f64, bit_mm: f64) -> usize {
    let reach = width_mm + 2.0 * depth_mm * LIFTER_LOOK_RAD.sin();
    (reach / zone_burden_mm(LIFTERS, bit_mm) + 2.0).floor() as usize
}

/// Largest contour spacing for `bit_mm`: S = K d, mm.
pub fn contour_spacing_max_mm(bit_mm: f64) -> f64 {
    CONTOUR_SPACING_MAX_BITS * bit_mm
}

/// Contour burden for a spacing: B = S / 0.8, mm.
pub fn contour_burden_mm(spacing_mm: f64) -> f64 {
    spacing_mm / CONTOUR_SPACING_PER_BURDEN
}

/// Contour look-out for a hole of `length_mm`: 0.1 m + 0.03 m/m, mm.
pub fn look_out_mm(length_mm: f64) -> f64 {
    LOOK_OUT_BASE_MM + LOOK_OUT_PER_M_MM * length_mm / 1000.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_102_mm_relief_hole_pulls_about_3_2_m() {
        // 0.15 + 34.1·0.102 − 39.4·0.102² = 3.218 m.
        assert!((max_cut_depth_mm(102.0) - 3218.0).abs() < 1.0);
    }

    #[test]
    fn lifter_burden_satisfies_its_own_fixed_point() {
        let b = zone_burden_mm(LIFTERS, 45.0) / 1000.0;
        let q = charge_kg_per_m(45.0);
        let again = 0.9 * (q / ((ROCK_CONSTANT + 0.07 / b) * 1.45 * 1.0)).sqrt();
        assert!(b < 1.4 && (b - again).abs() < 1e-9, "{b} vs {again}");
    }

    #[test]
    fn section_burden_is_capped_at_twice_the_opening() {
        assert!((section_burden_mm(50.0, 45.0) - 100.0).abs() < 1e-9);
        assert!(section_burden_mm(500.0, 45.0) < 1000.0);
    }
}
