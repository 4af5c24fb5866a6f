//! Placing the holes of a generated round, zone by zone, with the Holmberg rules.
//!
//! The method fixes burdens and spacings; it leaves open where the cut sits, how far
//! inside the line contour collars start, and similar layout details. Those are the
//! `house` constants below, each said to be a choice rather than a rule, and the collar
//! positions of [`Collars`], which come from the rig's feed (`super::feed_room`).
//!
//! Contour holes and lifters are collared inside their line (contour, floor) by the room
//! the feed needs, and lean out (look out, look down) so that their bottoms end one
//! drilling deviation F beyond the line: a hole that deviates by F still reaches it, and the
//! bottom stays well within Holmberg's look-out of 0.1 m + 0.03 m/m. Burdens next to these
//! holes are held at the hole bottoms, where the lean makes them largest.

use nalgebra::{Vector2, Vector3};

use super::geometry::{
    distance_to_polyline, inner_chain, segment_distance, spaced_along, spaced_onto,
};
use super::holmberg as rule;
use super::model::{DirectionFile, HoleKind};
use super::resolve::direction;
use super::validate::DEFAULT_MIN_AXIS_DISTANCE_MM;
use crate::site::Profile;

/// House choice: the cut centre sits on the centreline at this fraction of the face height.
const CUT_HEIGHT_PER_FACE_HEIGHT: f64 = 0.4;
/// House choice: neighbouring relief holes are this many relief diameters apart, centre to
/// centre, so they act as one equivalent hole.
const RELIEF_SPACING_PER_DIA: f64 = 1.5;
/// House choice: at most this many burn-cut sections.
const MAX_CUT_SECTIONS: usize = 5;
/// House choice: the bottoms of a V-cut pair are this far apart, mm.
const V_CUT_BOTTOM_GAP_MM: f64 = 200.0;
/// House choice: rows of V-cut pairs.
const V_CUT_ROWS: usize = 3;
/// House choice: V-cut rows are this fraction of the stoping burden apart, so the wedge
/// breaks as one body.
const V_CUT_ROW_SPACING_PER_BURDEN: f64 = 0.5;
/// House choice: no stoping hole within this fraction of the stoping burden of another
/// collar, or of the cut's bounding box: it would steal the other hole's burden.
const STOPING_CLEARANCE_PER_BURDEN: f64 = 0.5;
/// House choice: stoping holes keep this much more than the validation minimum between
/// axes.
const AXIS_MARGIN: f64 = 1.1;
/// Rings of stoping holes tried at most.
const MAX_RINGS: usize = 30;

/// A hole placed by the generator, before it gets an id.
#[derive(Debug, Clone, PartialEq)]
pub struct Planned {
    /// Its kind.
    pub kind: HoleKind,
    /// Collar, face frame, mm.
    pub collar_mm: Vector2<f64>,
    /// Direction as it will be written (None: parallel to the tunnel axis).
    pub direction: Option<DirectionFile>,
    /// Nominal length, mm.
    pub length_mm: f64,
    /// Bit diameter, mm.
    pub bit_mm: f64,
    /// Collar and bottom in {G}, mm, for clearance checks.
    axis: (Vector3<f64>, Vector3<f64>),
}

/// Where the contour and lifter collars sit, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collars {
    /// Contour collars this far inside the profile line (and the corner lifters this far
    /// inside the walls).
    pub contour_inset_mm: f64,
    /// Lifter collars this far above the floor datum.
    pub lifter_height_mm: f64,
}

/// The round being laid out.
pub struct Layout {
    profile: Profile,
    bit_mm: f64,
    depth_mm: f64,
    collars: Collars,
    /// Drilling deviation F at the hole depth; also how far contour and lifter bottoms end
    /// beyond their line, mm.
    beyond_mm: f64,
    /// Holes placed so far, in layout order.
    pub holes: Vec<Planned>,
    /// Largest contour spacing used, mm.
    pub contour_spacing_mm: f64,
    /// Practical lifter burden, mm.
    pub lifter_burden_mm: f64,
    /// Practical stoping burden, mm.
    pub stoping_burden_mm: f64,
    cut_centre_mm: Vector2<f64>,
    /// Bounding box of the cut collars (min, max), once a cut is laid out.
    cut_box: Option<(Vector2<f64>, Vector2<f64>)>,
}

impl Layout {
    /// An empty layout for `profile`, bit `bit_mm`, holes `depth_mm` deep, contour and
    /// lifter collars at `collars`.
    pub fn new(profile: Profile, bit_mm: f64, depth_mm: f64, collars: Collars) -> Self {
        let beyond_mm = rule::deviation_mm(depth_mm);
        Self {
            profile,
            bit_mm,
            depth_mm,
            collars,
            beyond_mm,
            holes: Vec::new(),
            contour_spacing_mm: 0.0,
            lifter_burden_mm: rule::practical_lifter_burden_mm(
                bit_mm,
                depth_mm,
                collars.lifter_height_mm + beyond_mm,
            ),
            stoping_burden_mm: rule::practical_zone_burden_mm(rule::STOPING_UP, bit_mm, depth_mm),
            cut_centre_mm: Vector2::new(0.0, CUT_HEIGHT_PER_FACE_HEIGHT * profile.height()),
            cut_box: None,
        }
    }

    fn push(
        &mut self,
        kind: HoleKind,
        collar_mm: Vector2<f64>,
        dir: Option<DirectionFile>,
        length_mm: f64,
        bit_mm: f64,
    ) {
        let unit = match &dir {
            None => Vector3::z(),
            // The generator writes only directions that resolve; straight ahead otherwise.
            Some(d) => direction(d, collar_mm, length_mm, &self.profile)
                .map_or(Vector3::z(), |u| u.into_inner()),
        };
        let c = Vector3::new(collar_mm.x, collar_mm.y, 0.0);
        self.holes.push(Planned {
            kind,
            collar_mm,
            direction: dir,
            length_mm,
            bit_mm,
            axis: (c, c + unit * length_mm),
        });
    }

    /// The lowest wall contour hole sits one contour spacing above the corner lifter's
    /// collar (house choice: the corner lifter, which looks out like the contour holes,
    /// is the wall's lowest contour hole).
    fn lowest_contour_y(&self) -> f64 {
        self.collars.lifter_height_mm + rule::contour_spacing_max_mm(self.bit_mm)
    }

    /// The height up to which the lifters break: collar height plus the lifter burden.
    fn lifter_reach_y(&self) -> f64 {
        self.collars.lifter_height_mm + self.lifter_burden_mm
    }

    /// How far the contour and lifter bottoms lie from their collars, across the line:
    /// the collar inset plus F, mm.
    pub fn contour_look_out_mm(&self) -> f64 {
        self.collars.contour_inset_mm + self.beyond_mm
    }

    /// How far below its collar a lifter's bottom lies: collar height plus F, mm.
    pub fn lifter_drop_mm(&self) -> f64 {
        self.collars.lifter_height_mm + self.beyond_mm
    }

    /// Distance of the first stoping ring inside the profile line: the contour burden
    /// S/0.8 held at the contour bottoms (F outside the line), and never closer to the
    /// contour collars than a stoping hole may come to any collar, mm.
    pub fn contour_ring_mm(&self) -> f64 {
        (rule::contour_burden_mm(self.contour_spacing_mm) - self.beyond_mm).max(
            self.collars.contour_inset_mm + STOPING_CLEARANCE_PER_BURDEN * self.stoping_burden_mm,
        )
    }

    /// Contour holes along roof and walls at S ≤ 16 d, collared the feed's room inside the
    /// line and looking out so that their bottoms end F outside it.
    pub fn contour(&mut self) {
        // Spaced along the contour line itself, where the holes must break it, and collared
        // at the same places of the inset line.
        let line = inner_chain(&self.profile, 0.0, self.lowest_contour_y());
        let chain = inner_chain(
            &self.profile,
            self.collars.contour_inset_mm,
            self.lowest_contour_y(),
        );
        let spacing = rule::contour_spacing_max_mm(self.bit_mm);
        self.contour_spacing_mm = spaced_along(&line, spacing)
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .fold(0.0, f64::max);
        let points = spaced_onto(&line, &chain, spacing);
        let look = DirectionFile::Look {
            out_mm: Some(self.contour_look_out_mm()),
            out_deg: None,
            down_mm: None,
            down_deg: None,
        };
        for p in points {
            self.push(
                HoleKind::Contour,
                p,
                Some(look.clone()),
                self.depth_mm,
                self.bit_mm,
            );
        }
    }

    /// Lifters across the floor, N = int((W + 2 H sin γ)/B + 2), collars evenly between the
    /// corners (the contour inset inside the walls) at the lifter height, all looking down
    /// so that their bottoms end F below the floor, the two corner ones also looking out
    /// like the contour holes above them. The corner directions are written as unit
    /// vectors: at a collar as far from the wall as from the floor, "out" would be ambiguous.
    pub fn lifters(&mut self) {
        let n = rule::lifter_count(self.profile.width(), self.depth_mm, self.bit_mm).max(2);
        let half = self.profile.width() / 2.0 - self.collars.contour_inset_mm;
        let down = self.lifter_drop_mm() / self.depth_mm;
        let out = self.contour_look_out_mm() / self.depth_mm;
        for i in 0..n {
            let x = -half + 2.0 * half * i as f64 / (n - 1) as f64;
            let corner = i == 0 || i + 1 == n;
            let dir = if corner {
                let sx = out.copysign(x);
                DirectionFile::Unit {
                    x: sx,
                    y: -down,
                    z: (1.0 - sx * sx - down * down).max(0.0).sqrt(),
                }
            } else {
                DirectionFile::Look {
                    out_mm: None,
                    out_deg: None,
                    down_mm: Some(self.lifter_drop_mm()),
                    down_deg: None,
                }
            };
            self.push(
                HoleKind::Lifter,
                Vector2::new(x, self.collars.lifter_height_mm),
                Some(dir),
                self.depth_mm,
                self.bit_mm,
            );
        }
    }

    /// A burn cut: relief holes at the cut centre, then square sections at Holmberg's
    /// burdens while the side stays within √X. Returns the section burdens, mm.
    pub fn burn_cut(&mut self, relief_mm: f64, relief_count: usize, round_mm: f64) -> Vec<f64> {
        let c = self.cut_centre_mm;
        let n = relief_count.max(1);
        let radius = if n == 1 {
            0.0
        } else {
            RELIEF_SPACING_PER_DIA * relief_mm / 2.0 / (std::f64::consts::PI / n as f64).sin()
        };
        for k in 0..n {
            let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            self.push(
                HoleKind::Relief,
                c + Vector2::new(a.cos(), a.sin()) * radius,
                None,
                self.depth_mm,
                relief_mm,
            );
        }
        let f = rule::deviation_mm(self.depth_mm);
        let equiv = rule::equivalent_relief_mm(relief_mm, n);
        let mut burdens = vec![rule::first_section_burden_mm(equiv, self.depth_mm)];
        let mut side = std::f64::consts::SQRT_2 * burdens[0];
        let mut opening = std::f64::consts::SQRT_2 * (burdens[0] - f);
        // Sections alternate between the diagonals and the axes, starting on the diagonals so
        // that the outermost section reaches less far up and down.
        self.square(c, burdens[0], std::f64::consts::FRAC_PI_4);
        while burdens.len() < MAX_CUT_SECTIONS {
            let b = rule::section_burden_mm(opening, self.bit_mm);
            let next_side = rule::section_side_mm(b, side);
            let reach = side / 2.0 + b;
            let turn = if burdens.len() % 2 == 0 {
                std::f64::consts::FRAC_PI_4
            } else {
                0.0
            };
            if next_side > rule::max_cut_side_mm(round_mm)
                || !self.fits_inside_contour(c, reach, turn)
            {
                break;
            }
            self.square(c, reach, turn);
            opening = rule::section_side_mm(b - f, opening);
            side = next_side;
            burdens.push(b);
        }
        self.close_cut();
        burdens
    }

    /// Four cut holes at `distance` from `c`, at angles `turn` + k·90°.
    fn square(&mut self, c: Vector2<f64>, distance: f64, turn: f64) {
        for k in 0..4 {
            let a = turn + std::f64::consts::FRAC_PI_2 * k as f64;
            self.push(
                HoleKind::Cut,
                c + Vector2::new(a.cos(), a.sin()) * distance,
                None,
                self.depth_mm,
                self.bit_mm,
            );
        }
    }

    /// Whether a cut section of four holes `reach` from `c` at angles `turn` + k·90° stays
    /// a contour burden inside the contour line and clear of the lifters.
    fn fits_inside_contour(&self, c: Vector2<f64>, reach: f64, turn: f64) -> bool {
        let margin = self.contour_ring_mm();
        let roof_and_walls = inner_chain(&self.profile, 0.0, 0.0);
        let floor_clearance =
            self.collars.lifter_height_mm + STOPING_CLEARANCE_PER_BURDEN * self.stoping_burden_mm;
        (0..4).all(|k| {
            let a = turn + std::f64::consts::FRAC_PI_2 * k as f64;
            let p = c + Vector2::new(a.cos(), a.sin()) * reach;
            self.profile.contains(p)
                && p.y >= floor_clearance
                && distance_to_polyline(&roof_and_walls, p) >= margin
        })
    }

    /// A V cut: rows of pairs leaning half the wedge angle towards the centreline, bottoms
    /// a small gap apart.
    pub fn v_cut(&mut self) {
        let half = rule::V_CUT_APEX_RAD / 2.0;
        let spacing = V_CUT_ROW_SPACING_PER_BURDEN * self.stoping_burden_mm;
        let reach_x = V_CUT_BOTTOM_GAP_MM / 2.0 + self.depth_mm * half.tan();
        let length = self.depth_mm / half.cos();
        for row in 0..V_CUT_ROWS {
            let y = self.cut_centre_mm.y + (row as f64 - (V_CUT_ROWS - 1) as f64 / 2.0) * spacing;
            for side in [1.0, -1.0] {
                let dir = DirectionFile::Unit {
                    x: -side * half.sin(),
                    y: 0.0,
                    z: half.cos(),
                };
                self.push(
                    HoleKind::Cut,
                    Vector2::new(side * reach_x, y),
                    Some(dir),
                    length,
                    self.bit_mm,
                );
            }
        }
        self.close_cut();
    }

    fn close_cut(&mut self) {
        let cut: Vec<Vector2<f64>> = self
            .holes
            .iter()
            .filter(|h| h.kind.is_cut_family())
            .map(|h| h.collar_mm)
            .collect();
        let lo = cut
            .iter()
            .fold(Vector2::repeat(f64::INFINITY), |m, p| m.inf(p));
        let hi = cut
            .iter()
            .fold(Vector2::repeat(f64::NEG_INFINITY), |m, p| m.sup(p));
        self.cut_box = (!cut.is_empty()).then_some((lo, hi));
    }

    /// Stoping rings parallel to the contour: the first one contour burden inside the
    /// contour bottoms ([`Self::contour_ring_mm`]), then one stoping burden apart, holes
    /// 1.25 B apart along each.
    pub fn stoping_rings(&mut self) {
        let first = self.contour_ring_mm();
        let spacing = rule::STOPING_UP.spacing_per_burden * self.stoping_burden_mm;
        for k in 0..MAX_RINGS {
            let chain = inner_chain(
                &self.profile,
                first + k as f64 * self.stoping_burden_mm,
                self.lifter_reach_y(),
            );
            if chain.is_empty() {
                break;
            }
            for p in spaced_along(&chain, spacing) {
                self.try_stoping(p);
            }
        }
    }

    /// Rows below the cut, breaking upwards into it, evenly between the cut's lowest
    /// collars and the lifters' reach, no more than a stoping burden apart.
    pub fn stoping_rows_below_cut(&mut self) {
        let Some((lo, _)) = self.cut_box else { return };
        let gap = lo.y - self.lifter_reach_y();
        if gap < STOPING_CLEARANCE_PER_BURDEN * self.stoping_burden_mm {
            return;
        }
        let rows = (gap / self.stoping_burden_mm).ceil() as usize;
        let half = self.profile.width() / 2.0 - self.contour_ring_mm();
        let spacing = rule::STOPING_UP.spacing_per_burden * self.stoping_burden_mm;
        for j in 1..=rows {
            let y = lo.y - gap * j as f64 / rows as f64;
            let row = [Vector2::new(half, y), Vector2::new(-half, y)];
            for p in spaced_along(&row, spacing) {
                self.try_stoping(p);
            }
        }
    }

    /// Adds a stoping hole at `p` unless it would crowd the cut or another hole.
    fn try_stoping(&mut self, p: Vector2<f64>) {
        let clearance = STOPING_CLEARANCE_PER_BURDEN * self.stoping_burden_mm;
        if let Some((lo, hi)) = self.cut_box {
            let (lo, hi) = (lo.add_scalar(-clearance), hi.add_scalar(clearance));
            if p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y {
                return;
            }
        }
        let c = Vector3::new(p.x, p.y, 0.0);
        let axis = (c, c + Vector3::z() * self.depth_mm);
        let crowded = self.holes.iter().any(|h| {
            (h.collar_mm - p).norm() < clearance
                || segment_distance(axis.0, axis.1, h.axis.0, h.axis.1).0
                    < DEFAULT_MIN_AXIS_DISTANCE_MM * AXIS_MARGIN
        });
        if !crowded && self.profile.contains(p) {
            self.push(HoleKind::Stoping, p, None, self.depth_mm, self.bit_mm);
        }
    }
}
