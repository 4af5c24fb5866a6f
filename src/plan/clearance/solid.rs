//! A named convex solid and the signed distance between two of them, in parry3d.
//!
//! Every solid is a convex core (a segment or a box) swept by a ball of some radius: a
//! capsule is a segment with its radius, a box has radius zero. The signed distance of two
//! solids is the distance of their cores less both radii; when the cores overlap, parry's
//! EPA gives the penetration depth, so overlaps come out negative rather than as zero. All
//! solids of one query live in the same frame (the carriage frame {C} in this module), so
//! segments carry world coordinates and boxes a pose.

use nalgebra::Vector3;
use parry3d_f64::math::{Mat3, Pose as ParryPose, Rotation, Vector};
use parry3d_f64::query::details::{contact_support_map_support_map, distance_cuboid_cuboid};
use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};
use parry3d_f64::shape::{Cuboid, Segment};

use super::name::SolidName;
use super::segment::{ROUNDING_MM, segment_distance};
use crate::kinematics::Pose;

/// The convex core of a solid.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Core {
    /// A segment, endpoints in the query frame (mm).
    Segment(Segment),
    /// A box with its pose in the query frame (half extents in mm), and its three half axes
    /// (edge directions scaled by the half extents) in the query frame.
    Cuboid(Cuboid, ParryPose, [Vector; 3]),
}

/// A named convex solid: a core swept by a ball of `radius_mm`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Solid {
    pub name: SolidName,
    pub core: Core,
    pub radius_mm: f64,
    /// A capsule holding the whole solid (the solid itself for a capsule; for a box, its
    /// longest axis swept by the half-diagonal of its cross-section), for cheap lower bounds.
    pub bound_axis: Segment,
    pub bound_radius_mm: f64,
}

impl Solid {
    /// A capsule from `a` to `b` (mm, query frame).
    pub fn capsule(name: SolidName, a: Vector3<f64>, b: Vector3<f64>, radius_mm: f64) -> Solid {
        let (a, b) = (vector(&a), vector(&b));
        Solid {
            name,
            core: Core::Segment(Segment::new(a, b)),
            radius_mm,
            bound_axis: Segment::new(a, b),
            bound_radius_mm: radius_mm,
        }
    }

    /// A box of `half_extents_mm` centred at and aligned with `centre_pose` (query frame).
    pub fn cuboid(name: SolidName, centre_pose: &Pose, half_extents_mm: Vector3<f64>) -> Solid {
        Self::cuboid_turned(
            name,
            centre_pose,
            parry_rotation(centre_pose),
            half_extents_mm,
        )
    }

    /// [`Self::cuboid`] with `centre_pose`'s rotation already converted ([`parry_rotation`]),
    /// for boxes that share it.
    pub fn cuboid_turned(
        name: SolidName,
        centre_pose: &Pose,
        rotation: Rotation,
        half_extents_mm: Vector3<f64>,
    ) -> Solid {
        let pose = ParryPose::from_parts(vector(&centre_pose.translation.vector), rotation);
        let half = vector(&half_extents_mm);
        let h = half_extents_mm;
        let (long, cross) = if h.x >= h.y && h.x >= h.z {
            (Vector::new(h.x, 0.0, 0.0), h.y.hypot(h.z))
        } else if h.y >= h.z {
            (Vector::new(0.0, h.y, 0.0), h.x.hypot(h.z))
        } else {
            (Vector::new(0.0, 0.0, h.z), h.x.hypot(h.y))
        };
        let r = centre_pose.rotation.matrix();
        let half_axes: [Vector; 3] =
            std::array::from_fn(|k| vector(&(r.column(k).into_owned() * half_extents_mm[k])));
        Solid {
            name,
            core: Core::Cuboid(Cuboid::new(half), pose, half_axes),
            radius_mm: 0.0,
            bound_axis: Segment::new(pose.transform_point(-long), pose.transform_point(long)),
            bound_radius_mm: cross,
        }
    }

    /// A lower bound on the signed distance to `other`, from the bounding capsules, less a
    /// margin for rounding ([`ROUNDING_MM`]), mm.
    pub fn distance_lower_bound(&self, other: &Solid) -> f64 {
        segment_distance(&self.bound_axis, &other.bound_axis)
            - ROUNDING_MM
            - self.bound_radius_mm
            - other.bound_radius_mm
    }

    /// max over the solid of `dir · x` (`dir` a unit vector in the query frame), mm: the
    /// support function, in closed form (a segment's better end; a box's centre plus
    /// Σ |dir · half axis|).
    pub fn support(&self, dir: Vector) -> f64 {
        let core = match &self.core {
            Core::Segment(s) => dir.dot(s.a).max(dir.dot(s.b)),
            Core::Cuboid(_, pose, [u, v, w]) => {
                dir.dot(pose.translation)
                    + dir.dot(*u).abs()
                    + dir.dot(*v).abs()
                    + dir.dot(*w).abs()
            }
        };
        core + self.radius_mm
    }

    /// The core's vertices in the query frame: a segment's two ends, or a box's eight
    /// corners, and how many of the eight slots are used. The solid is their convex hull
    /// swept by a ball of `radius_mm`; the vertices are fixed to the boom's links.
    pub fn core_vertices(&self) -> ([Vector; 8], usize) {
        let mut out = [Vector::ZERO; 8];
        match &self.core {
            Core::Segment(s) => {
                out[0] = s.a;
                out[1] = s.b;
                (out, 2)
            }
            Core::Cuboid(_, pose, [u, v, w]) => {
                for (k, o) in out.iter_mut().enumerate() {
                    let sign = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
                    *o = pose.translation + *u * sign(1) + *v * sign(2) + *w * sign(4);
                }
                (out, 8)
            }
        }
    }

    /// Signed distance to `other`, mm: the gap when apart, minus the penetration depth when
    /// they overlap.
    pub fn signed_distance(&self, other: &Solid) -> f64 {
        core_signed_distance(&self.core, &other.core, true) - self.radius_mm - other.radius_mm
    }

    /// [`Self::signed_distance`] wherever that is at least `breach_mm`. Where the cores
    /// overlap and −(both radii) is already below `breach_mm`, it gives −(both radii)
    /// instead: the distance at which the cores touch. That is below `breach_mm` and no
    /// lower than the signed distance; the penetration depth (an EPA) is not measured. For
    /// tests that only need to know that the solids are closer than `breach_mm`.
    pub fn signed_distance_upto(&self, other: &Solid, breach_mm: f64) -> f64 {
        self.signed_distance_upto_from(other, breach_mm, None).0
    }

    /// [`Self::signed_distance_upto`] with GJK started along `toward` (the separating
    /// direction of the same pair of solids nearby, from a segment to a box, in the query
    /// frame), and the separating direction this query ends on (`None` where it ran no GJK
    /// or the cores overlap). GJK converges from any start to its tolerance, so only the last
    /// digits can differ from a cold start, far inside the certificates' 1e-3 mm.
    pub fn signed_distance_upto_from(
        &self,
        other: &Solid,
        breach_mm: f64,
        toward: Option<Vector>,
    ) -> (f64, Option<Vector>) {
        let radii = self.radius_mm + other.radius_mm;
        let depth = -radii >= breach_mm;
        let (d, dir) = match (&self.core, &other.core) {
            (Core::Segment(s), Core::Cuboid(c, p, _))
            | (Core::Cuboid(c, p, _), Core::Segment(s)) => {
                segment_cuboid_from(s, c, p, depth, toward)
            }
            (a, b) => (core_signed_distance(a, b, depth), None),
        };
        (d - radii, dir)
    }
}

/// The segment-box case of [`core_signed_distance`], GJK started along `toward` (else as
/// parry's `distance_support_map_support_map` starts it: the segment is in query
/// coordinates, at the identity pose, and the box at `p`), with the separating direction it
/// ends on.
fn segment_cuboid_from(
    s: &Segment,
    c: &Cuboid,
    p: &ParryPose,
    depth: bool,
    toward: Option<Vector>,
) -> (f64, Option<Vector>) {
    let dir = toward.unwrap_or(-p.translation);
    let eps = parry3d_f64::math::DEFAULT_EPSILON;
    let start = if dir.length_squared() > eps * eps {
        dir.normalize()
    } else {
        Vector::X
    };
    let mut simplex = VoronoiSimplex::new();
    simplex.reset(CsoPoint::from_shapes(p, s, c, start));
    let (d, dir) = match gjk::closest_points(p, s, c, f64::MAX, true, &mut simplex) {
        GJKResult::ClosestPoints(p1, p2, dir) => ((p1 - p2).length(), Some(dir)),
        _ => (0.0, None),
    };
    if d > 0.0 || !depth {
        (d, dir)
    } else {
        let c = contact_support_map_support_map(p, s, c, 0.0).map_or(0.0, |c| c.dist.min(0.0));
        (c, None)
    }
}

/// The cores' signed distance; where they overlap, minus the penetration depth if `depth`,
/// else 0.
fn core_signed_distance(a: &Core, b: &Core, depth: bool) -> f64 {
    match (a, b) {
        (Core::Segment(s1), Core::Segment(s2)) => segment_distance(s1, s2),
        (Core::Cuboid(c1, p1, _), Core::Cuboid(c2, p2, _)) => {
            let pos12 = p1.inv_mul(p2);
            let d = distance_cuboid_cuboid(&pos12, c1, c2);
            if d > 0.0 || !depth {
                d
            } else {
                // EPA rather than parry's cuboid SAT contact, which reports 0 when a vertex
                // of one box lies on a face plane of the other.
                contact_support_map_support_map(&pos12, c1, c2, 0.0)
                    .map_or(0.0, |c| c.dist.min(0.0))
            }
        }
        (Core::Segment(s), Core::Cuboid(c, p, _)) | (Core::Cuboid(c, p, _), Core::Segment(s)) => {
            segment_cuboid_from(s, c, p, depth, None).0
        }
    }
}

/// A nalgebra vector as parry's.
pub(crate) fn vector(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// A nalgebra pose (rotation matrix + translation) as parry's (quaternion + translation).
#[cfg(test)]
pub(crate) fn parry_pose(pose: &Pose) -> ParryPose {
    ParryPose::from_parts(vector(&pose.translation.vector), parry_rotation(pose))
}

/// A nalgebra pose's rotation matrix as parry's quaternion.
pub(crate) fn parry_rotation(pose: &Pose) -> Rotation {
    let m = pose.rotation.matrix();
    // glam matrices are column-major.
    let cols = [
        m[(0, 0)],
        m[(1, 0)],
        m[(2, 0)],
        m[(0, 1)],
        m[(1, 1)],
        m[(2, 1)],
        m[(0, 2)],
        m[(1, 2)],
        m[(2, 2)],
    ];
    Rotation::from_mat3(&Mat3::from_cols_array(&cols))
}

#[cfg(test)]
#[path = "solid_tests.rs"]
mod tests;
