//! Joint bounds for a solve: the rig's ranges shrunk by the margins, plus the scaling and
//! the deterministic seed set that the solver derives from them.

use crate::rig::{Boom, JOINTS, JointVector};

/// The ranges shrunk by the margins (internal units).
#[derive(Debug, Clone)]
pub struct Bounds {
    /// Lower bounds.
    pub lo: JointVector,
    /// Upper bounds.
    pub hi: JointVector,
}

impl Bounds {
    /// `boom`'s ranges shrunk by `margin_rad` (revolute) and `margin_mm` (prismatic); a
    /// margin is capped at 49 % of its range so that a bound never inverts, and a NaN margin
    /// counts as none (the loaders refuse one; this keeps a library caller from a panic).
    pub fn new(boom: &Boom, margin_rad: f64, margin_mm: f64) -> Bounds {
        let mut lo = [0.0; JOINTS];
        let mut hi = [0.0; JOINTS];
        for (i, j) in boom.joints.iter().enumerate() {
            let m = if j.kind.is_revolute() {
                margin_rad
            } else {
                margin_mm
            };
            let m = if m.is_nan() {
                0.0
            } else {
                m.clamp(0.0, 0.49 * j.span())
            };
            lo[i] = j.min + m;
            hi[i] = j.max - m;
        }
        Bounds { lo, hi }
    }

    /// `q` moved into the bounds.
    pub fn clamp(&self, q: &JointVector) -> JointVector {
        std::array::from_fn(|i| q[i].clamp(self.lo[i], self.hi[i]))
    }

    /// Width of each bound interval (never zero): the solver's variable scaling.
    pub fn spans(&self) -> JointVector {
        std::array::from_fn(|i| (self.hi[i] - self.lo[i]).max(1e-9))
    }

    /// Whether joint `i` of `q` sits on a bound.
    pub fn at_bound(&self, q: &JointVector, i: usize) -> bool {
        let tol = 1e-9 * self.spans()[i];
        q[i] <= self.lo[i] + tol || q[i] >= self.hi[i] - tol
    }

    /// The k-th point (k ≥ 1) of the Halton sequence in bases 2, 3, 5, 7, 11, 13, mapped
    /// into the box: a fixed, well-spread seed set.
    pub fn halton(&self, k: usize) -> JointVector {
        const BASES: [usize; JOINTS] = [2, 3, 5, 7, 11, 13];
        let span = self.spans();
        std::array::from_fn(|i| self.lo[i] + span[i] * radical_inverse(k, BASES[i]))
    }
}

/// The radical inverse of `k` in `base` (the van der Corput sequence), in [0, 1).
pub(crate) fn radical_inverse(mut k: usize, base: usize) -> f64 {
    let mut inv = 1.0 / base as f64;
    let mut x = 0.0;
    while k > 0 {
        x += (k % base) as f64 * inv;
        k /= base;
        inv /= base as f64;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halton_points_are_inside_and_distinct() {
        let rig = crate::rig::paper_rig();
        let b = Bounds::new(&rig.right, 0.01, 5.0);
        let pts: Vec<JointVector> = (1..40).map(|k| b.halton(k)).collect();
        for p in &pts {
            assert_eq!(b.clamp(p), *p);
        }
        assert!((radical_inverse(1, 2) - 0.5).abs() < 1e-15);
        assert!((radical_inverse(5, 3) - (2.0 / 3.0 + 1.0 / 9.0)).abs() < 1e-15);
        assert_ne!(pts[0], pts[1]);
    }

    #[test]
    fn nan_margin_counts_as_none_and_clamp_does_not_panic() {
        let rig = crate::rig::paper_rig();
        let b = Bounds::new(&rig.left, f64::NAN, f64::NAN);
        for (i, j) in rig.left.joints.iter().enumerate() {
            assert_eq!((b.lo[i], b.hi[i]), (j.min, j.max));
        }
        assert_eq!(b.clamp(&rig.left.reference()), rig.left.reference());
    }

    #[test]
    fn margins_shrink_and_never_invert() {
        let rig = crate::rig::paper_rig();
        let b = Bounds::new(&rig.right, 10.0, 1e6);
        for i in 0..JOINTS {
            assert!(b.lo[i] < b.hi[i]);
        }
    }
}
