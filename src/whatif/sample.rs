//! The sweep: which scenarios a what-if runs.
//!
//! Every scenario quantity is an [`Axis`]: a grid of values (`0:800:50`, every value
//! visited) or a uniform range (`4800:6000`, drawn per scenario from its own stream). The
//! sweep visits the Cartesian product of the grid axes `trials` times; scenario `i` is
//! defined by `i` and the seed alone, never by the order in which threads run.

use super::rng::Stream;
use super::scenario::Scenario;

/// One scenario quantity, in internal units (mm, radians).
#[derive(Debug, Clone, PartialEq)]
pub enum Axis {
    /// Every value, in order.
    Grid(Vec<f64>),
    /// Uniform in [lo, hi] (a fixed value when lo = hi).
    Uniform {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
}

impl Axis {
    /// A fixed value.
    pub fn fixed(v: f64) -> Axis {
        Axis::Uniform { lo: v, hi: v }
    }

    /// `lo, lo + step, …` up to `hi` inclusive (to 1e-9 of a step), or None if the step is
    /// not positive, the range is reversed or it has more than a million values.
    pub fn grid(lo: f64, hi: f64, step: f64) -> Option<Axis> {
        if !(step > 0.0 && hi >= lo && lo.is_finite() && hi.is_finite()) {
            return None;
        }
        let n = ((hi - lo) / step + 1e-9).floor();
        if n > 1e6 {
            return None;
        }
        Some(Axis::Grid(
            (0..=n as usize).map(|k| lo + step * k as f64).collect(),
        ))
    }

    /// The same axis with every value multiplied by `k` (a unit conversion).
    pub fn scaled(&self, k: f64) -> Axis {
        match self {
            Axis::Grid(v) => Axis::Grid(v.iter().map(|x| x * k).collect()),
            Axis::Uniform { lo, hi } => Axis::Uniform {
                lo: lo * k,
                hi: hi * k,
            },
        }
    }

    fn grid_len(&self) -> usize {
        match self {
            Axis::Grid(v) => v.len(),
            Axis::Uniform { .. } => 1,
        }
    }

    /// The value at grid position `k` (ignored for a range), drawing from `s` for a range.
    /// A range draws exactly once whatever its bounds, so the stream layout is fixed.
    fn value(&self, k: usize, s: &mut Stream) -> f64 {
        match self {
            Axis::Grid(v) => v[k],
            Axis::Uniform { lo, hi } => s.uniform(*lo, *hi),
        }
    }
}

/// What a what-if sweeps over.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// Mean muck height H, mm.
    pub muck_mm: Axis,
    /// Muck under the left track minus under the right, mm.
    pub muck_left_minus_right_mm: Axis,
    /// Muck under the front minus under the back, mm.
    pub muck_front_minus_back_mm: Axis,
    /// Park distance from the face at the left laser, mm.
    pub park_distance_mm: Axis,
    /// Yaw, radians.
    pub yaw_rad: Axis,
    /// Lateral offset E, mm.
    pub offset_mm: Axis,
    /// Face ahead at the left laser relative to the right, mm.
    pub left_ahead_mm: Axis,
    /// Scenarios per grid point.
    pub trials: usize,
}

impl SweepSpec {
    fn axes(&self) -> [&Axis; 7] {
        [
            &self.muck_mm,
            &self.muck_left_minus_right_mm,
            &self.muck_front_minus_back_mm,
            &self.park_distance_mm,
            &self.yaw_rad,
            &self.offset_mm,
            &self.left_ahead_mm,
        ]
    }

    /// Number of scenarios: the product of the grid sizes times the trials.
    pub fn len(&self) -> usize {
        self.axes().iter().map(|a| a.grid_len()).product::<usize>() * self.trials
    }

    /// Whether the sweep has no scenarios.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Scenario `index`, its random quantities drawn from `s` (the scenario's own stream).
    /// The grid position is `index / trials`, the first axis varying slowest.
    pub fn scenario(&self, index: u64, s: &mut Stream) -> Scenario {
        let axes = self.axes();
        let mut rest = index as usize / self.trials.max(1);
        let mut pos = [0usize; 7];
        for (k, a) in axes.iter().enumerate().rev() {
            let n = a.grid_len();
            pos[k] = rest % n;
            rest /= n;
        }
        let v: [f64; 7] = std::array::from_fn(|k| axes[k].value(pos[k], s));
        Scenario {
            index,
            muck_mm: v[0],
            muck_left_minus_right_mm: v[1],
            muck_front_minus_back_mm: v[2],
            park_distance_mm: v[3],
            yaw_rad: v[4],
            offset_mm: v[5],
            left_ahead_mm: v[6],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_inclusive_and_the_product_is_visited_in_order() {
        let Some(Axis::Grid(g)) = Axis::grid(0.0, 800.0, 50.0) else {
            panic!("grid")
        };
        assert_eq!(g.len(), 17);
        assert_eq!(g[16], 800.0);
        let spec = SweepSpec {
            muck_mm: Axis::Grid(vec![0.0, 100.0]),
            muck_left_minus_right_mm: Axis::Grid(vec![-1.0, 0.0, 1.0]),
            muck_front_minus_back_mm: Axis::fixed(0.0),
            park_distance_mm: Axis::Uniform {
                lo: 4800.0,
                hi: 6000.0,
            },
            yaw_rad: Axis::fixed(0.0),
            offset_mm: Axis::fixed(0.0),
            left_ahead_mm: Axis::fixed(0.0),
            trials: 2,
        };
        assert_eq!(spec.len(), 12);
        let s = |i| spec.scenario(i, &mut Stream::for_scenario(1, i));
        assert_eq!((s(0).muck_mm, s(0).muck_left_minus_right_mm), (0.0, -1.0));
        assert_eq!((s(3).muck_mm, s(3).muck_left_minus_right_mm), (0.0, 0.0));
        assert_eq!(
            (s(11).muck_mm, s(11).muck_left_minus_right_mm),
            (100.0, 1.0)
        );
        assert!((4800.0..=6000.0).contains(&s(5).park_distance_mm));
        assert_ne!(s(4).park_distance_mm, s(5).park_distance_mm);
        assert!(Axis::grid(1.0, 0.0, 1.0).is_none() && Axis::grid(0.0, 1.0, 0.0).is_none());
    }
}
