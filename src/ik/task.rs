//! The five scalar conditions an IK solve must meet, all in the boom base frame {0}.
//!
//! A boom has six joints and a drilling or alignment task fixes five things, so one
//! freedom (the roll of the feed about its own axis) is left for the solver's criterion.
//! Each [`Row`] is linear in either a point fixed on the feed or the feed axis Z_6, which
//! keeps the residual and its Jacobian exact and cheap.

use nalgebra::{Matrix3x6, SMatrix, SVector, Vector3};

use crate::kinematics::fk::Chain;

/// Number of conditions in a task.
pub const ROWS: usize = 5;

/// Axis rows are multiplied by this length (mm per unit of direction) so that 1 mrad of
/// axis error weighs like 1 mm of position error.
pub const AXIS_WEIGHT_MM: f64 = 1000.0;

/// One scalar condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Row {
    /// `dir · p − target = 0`, where p is the point `on_feed` (frame {6}) expressed in {0}.
    Point {
        /// The point, in frame {6} (the bit is the origin).
        on_feed: Vector3<f64>,
        /// Unit direction in {0} along which the point is measured.
        dir: Vector3<f64>,
        /// Required value, mm.
        target: f64,
    },
    /// `dir · Z_6 − target = 0` (Z_6 the drill axis in {0}).
    Axis {
        /// Unit direction in {0}.
        dir: Vector3<f64>,
        /// Required value (a cosine).
        target: f64,
    },
}

/// Five conditions plus the direction the drill axis must point along (so that the
/// antiparallel solution of the two axis rows is rejected).
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// The conditions.
    pub rows: [Row; ROWS],
    /// The drill axis must satisfy `Z_6 · forward > 0`; the rows put it along `forward`.
    pub forward: Vector3<f64>,
    /// Where the rows put the bit.
    pub bit: BitRegion,
}

/// A ball that holds the bit ({6}'s origin) whenever a task's rows are met (to within their
/// tolerance more): what `super::reach_proof` reasons from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BitRegion {
    /// Its centre in {0}, mm.
    pub centre: Vector3<f64>,
    /// Its radius, mm.
    pub radius_mm: f64,
}

/// Residual split by kind, for reporting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskError {
    /// Root-sum-square of the point rows, mm.
    pub position_mm: f64,
    /// Angle between Z_6 and the required axis, radians (from the axis rows).
    pub angle_rad: f64,
}

impl Task {
    /// A hole: the bit on `collar` with the drill axis along unit `direction`, both in {0}.
    pub fn hole(collar: Vector3<f64>, direction: Vector3<f64>) -> Task {
        let u = direction.normalize();
        let (e1, e2) = orthonormal_pair(&u);
        let origin = Vector3::zeros();
        Task {
            rows: [
                Row::Point {
                    on_feed: origin,
                    dir: Vector3::x(),
                    target: collar.x,
                },
                Row::Point {
                    on_feed: origin,
                    dir: Vector3::y(),
                    target: collar.y,
                },
                Row::Point {
                    on_feed: origin,
                    dir: Vector3::z(),
                    target: collar.z,
                },
                Row::Axis {
                    dir: e1,
                    target: 0.0,
                },
                Row::Axis {
                    dir: e2,
                    target: 0.0,
                },
            ],
            forward: u,
            bit: BitRegion {
                centre: collar,
                radius_mm: 0.0,
            },
        }
    }

    /// Weighted residuals and their Jacobian at `chain`.
    pub fn linearise(&self, chain: &Chain) -> (SVector<f64, ROWS>, SMatrix<f64, ROWS, 6>) {
        (self.residual(chain), self.jacobian(chain))
    }

    /// The weighted residuals at `chain` alone: what a trial step needs to be judged.
    pub fn residual(&self, chain: &Chain) -> SVector<f64, ROWS> {
        let feed = chain.feed_in_base();
        let z6 = feed.rotation.matrix().column(2).into_owned();
        SVector::<f64, ROWS>::from_fn(|k, _| match self.rows[k] {
            Row::Point {
                on_feed,
                dir,
                target,
            } => {
                let p = feed * nalgebra::Point3::from(on_feed);
                dir.dot(&p.coords) - target
            }
            Row::Axis { dir, target } => AXIS_WEIGHT_MM * (dir.dot(&z6) - target),
        })
    }

    /// The Jacobian of [`Self::residual`] at `chain` (a point's Jacobian computed once for
    /// rows that share it).
    pub fn jacobian(&self, chain: &Chain) -> SMatrix<f64, ROWS, 6> {
        let feed = chain.feed_in_base();
        let z6 = feed.rotation.matrix().column(2).into_owned();
        let mut jac = SMatrix::<f64, ROWS, 6>::zeros();
        let mut z_jac = None;
        let mut p_jac: Option<(Vector3<f64>, Matrix3x6<f64>)> = None;
        for (k, row) in self.rows.iter().enumerate() {
            match *row {
                Row::Point { on_feed, dir, .. } => {
                    let jp = match p_jac {
                        Some((at, jp)) if at == on_feed => jp,
                        _ => {
                            let p = feed * nalgebra::Point3::from(on_feed);
                            let jp = chain.point_jacobian(&p.coords);
                            p_jac = Some((on_feed, jp));
                            jp
                        }
                    };
                    jac.set_row(k, &(dir.transpose() * jp));
                }
                Row::Axis { dir, .. } => {
                    let jz = *z_jac.get_or_insert_with(|| chain.direction_jacobian(&z6));
                    jac.set_row(k, &(AXIS_WEIGHT_MM * dir.transpose() * jz));
                }
            }
        }
        jac
    }

    /// The unweighted error at `chain`, split into position and angle.
    pub fn error(&self, chain: &Chain) -> TaskError {
        let feed = chain.feed_in_base();
        let z6 = feed.rotation.matrix().column(2).into_owned();
        let mut pos2 = 0.0;
        let mut axis2 = 0.0;
        for row in &self.rows {
            match *row {
                Row::Point {
                    on_feed,
                    dir,
                    target,
                } => {
                    let p = feed * nalgebra::Point3::from(on_feed);
                    pos2 += (dir.dot(&p.coords) - target).powi(2);
                }
                Row::Axis { dir, target } => axis2 += (dir.dot(&z6) - target).powi(2),
            }
        }
        let mut angle = axis2.sqrt().min(1.0).asin();
        if z6.dot(&self.forward) < 0.0 {
            angle = std::f64::consts::PI - angle;
        }
        TaskError {
            position_mm: pos2.sqrt(),
            angle_rad: angle,
        }
    }
}

/// Two unit vectors completing `u` to an orthonormal basis, chosen deterministically.
pub fn orthonormal_pair(u: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if u.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let e1 = u.cross(&helper).normalize();
    let e2 = u.cross(&e1);
    (e1, e2)
}
