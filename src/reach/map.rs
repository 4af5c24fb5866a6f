//! The reach map: for every grid point of the face inside the profile, whether each boom can
//! collar a hole there with the policy's direction, inside its joint ranges.

use nalgebra::{Point3, Translation3, Vector2};

use super::policy::DirectionPolicy;
use crate::face::Face;
use crate::ik::{IkOptions, Task, solve};
use crate::kinematics::Pose;
use crate::rig::{JointVector, Rig, Side};
use crate::site::Profile;

/// Grid and solver settings.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachOptions {
    /// Grid spacing on the face, mm.
    pub step_mm: f64,
    /// IK settings (margins, seeds).
    pub ik: IkOptions,
}

impl Default for ReachOptions {
    fn default() -> Self {
        // Fewer seeds than a hole solve: most unreachable cells are far out of reach, and
        // neighbouring cells warm-start each other.
        ReachOptions {
            step_mm: 100.0,
            ik: IkOptions {
                extra_seeds: 12,
                ..IkOptions::default()
            },
        }
    }
}

/// One grid point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachCell {
    /// Face point (X_G, Y_G), mm.
    pub at_mm: Vector2<f64>,
    /// Whether the left boom reaches it.
    pub left: bool,
    /// Whether the right boom reaches it.
    pub right: bool,
}

/// A whole map.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachMap {
    /// Grid points inside the profile, row by row from the floor up.
    pub cells: Vec<ReachCell>,
    /// Grid spacing, mm.
    pub step_mm: f64,
    /// The policy used.
    pub policy: DirectionPolicy,
}

impl ReachMap {
    /// Fraction of the cells `side` reaches.
    pub fn fraction(&self, side: Side) -> f64 {
        let n = self.cells.iter().filter(|c| reaches(c, side)).count();
        n as f64 / self.cells.len().max(1) as f64
    }

    /// Fraction of the cells neither boom reaches.
    pub fn unreached_fraction(&self) -> f64 {
        let n = self.cells.iter().filter(|c| !c.left && !c.right).count();
        n as f64 / self.cells.len().max(1) as f64
    }

    /// The lowest Y_G at which some boom reaches a cell with |X_G| ≤ `half_width`, mm.
    pub fn lowest_reached(&self, half_width: f64) -> Option<f64> {
        self.cells
            .iter()
            .filter(|c| c.at_mm.x.abs() <= half_width && (c.left || c.right))
            .map(|c| c.at_mm.y)
            .min_by(f64::total_cmp)
    }
}

fn reaches(c: &ReachCell, side: Side) -> bool {
    match side {
        Side::Left => c.left,
        Side::Right => c.right,
    }
}

/// Most grid cells a reach map may solve (each is an IK solve per boom); a finer `step_mm`
/// over the profile's bounding box is refused by the binary before any solve.
pub const MAX_REACH_CELLS: usize = 1_000_000;

/// How many cells the grid over `profile`'s bounding box has at `step_mm` (an upper bound on
/// [`grid`]'s length), as a float so that a tiny step cannot overflow.
pub fn grid_cells_bound(profile: &Profile, step_mm: f64) -> f64 {
    let step = step_mm.max(1.0);
    (profile.width() / step).ceil() * (profile.height() / step).ceil()
}

/// Grid points inside `profile`, `step` apart, offset half a step from the floor and walls.
pub fn grid(profile: &Profile, step: f64) -> Vec<Vector2<f64>> {
    let half = profile.width() / 2.0;
    let mut pts = Vec::new();
    let mut y = step / 2.0;
    while y < profile.height() {
        let mut x = -half + step / 2.0;
        while x < half {
            let p = Vector2::new(x, y);
            if profile.contains(p) {
                pts.push(p);
            }
            x += step;
        }
        y += step;
    }
    pts
}

/// The reach map of both booms for the carriage at `carriage_in_face` and the face `face`.
pub fn reach_map(
    rig: &Rig,
    profile: &Profile,
    carriage_in_face: &Pose,
    face: &Face,
    policy: DirectionPolicy,
    opts: &ReachOptions,
) -> ReachMap {
    let points = grid(profile, opts.step_mm.max(1.0));
    let mut cells: Vec<ReachCell> = points
        .iter()
        .map(|&p| ReachCell {
            at_mm: p,
            left: false,
            right: false,
        })
        .collect();
    for side in Side::BOTH {
        let boom = rig.boom(side);
        let face_in_base = (carriage_in_face * Translation3::from(boom.base_in_carriage)).inverse();
        let mut warm: Option<JointVector> = None;
        for cell in &mut cells {
            let collar = face_in_base * Point3::from(face.point(cell.at_mm));
            let dir = face_in_base.rotation * policy.direction(profile, cell.at_mm);
            let out = solve(
                boom,
                &Task::hole(collar.coords, dir),
                warm.as_ref(),
                &opts.ik,
            );
            if out.solved {
                warm = Some(out.joints);
            }
            match side {
                Side::Left => cell.left = out.solved,
                Side::Right => cell.right = out.solved,
            }
        }
    }
    ReachMap {
        cells,
        step_mm: opts.step_mm,
        policy,
    }
}
