//! One candidate spot, evaluated: the readings an operator would see there (both booms
//! aimed at their lasers the what-if's way, [`crate::whatif::sensors::aim_side`]), the dual
//! method's conditioning, the expected hole error under the default sensor noise (a seeded
//! Monte Carlo), and the round `jumbo plan` would make from those readings. [`prepare`] does
//! everything before the plan, [`plan_prepared`] the plan, so that a search can screen in
//! between ([`mod@super::search`]).

use nalgebra::Point3;

use super::bound::Bound;
use super::candidate::Spot;
use crate::ik::AimError;
use crate::kinematics::Pose;
use crate::locate::Location;
use crate::pattern::Pattern;
use crate::plan::from_readings::{NoPlan, Start, locate_dual, request, start_from};
use crate::plan::pipeline::{PlanError, plan_with};
use crate::plan::replay::Sampling;
use crate::rig::reading::Readings;
use crate::rig::{Rig, Side};
use crate::site::Site;
use crate::whatif::rng::Stream;
use crate::whatif::sensors::{AlignmentHabit, NoiseModel, aim_side, sense};

/// What every candidate of one search shares.
pub struct ParkContext<'a> {
    /// The rig.
    pub rig: &'a Rig,
    /// The site.
    pub site: &'a Site,
    /// The pattern to plan.
    pub pattern: &'a Pattern,
    /// How much further the face has advanced at the left laser than at the right, mm.
    pub left_ahead_mm: f64,
    /// How the operator aligns each boom.
    pub habit: AlignmentHabit,
    /// The sensor noise of the hole-error Monte Carlo.
    pub noise: NoiseModel,
    /// Noisy alignments per candidate in the Monte Carlo.
    pub trials: u64,
    /// Seed of the Monte Carlo (trial k uses the stream of (seed, k) at every candidate).
    pub seed: u64,
}

impl<'a> ParkContext<'a> {
    /// A context with the paper's alignment habit, the what-if's default noise, 16 trials
    /// and seed 1.
    pub fn new(rig: &'a Rig, site: &'a Site, pattern: &'a Pattern, left_ahead_mm: f64) -> Self {
        ParkContext {
            rig,
            site,
            pattern,
            left_ahead_mm,
            habit: AlignmentHabit::paper(rig),
            noise: NoiseModel::DEFAULT,
            trials: 16,
            seed: 1,
        }
    }
}

/// How the round came out at a candidate.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// A boom cannot align with its laser here (these booms, each with its best attempt
    /// and the joints at a limit in it), so nothing was planned.
    CannotAlign(Vec<AimError>),
    /// The readings could not be located.
    NotLocated(String),
    /// A plan was made.
    Planned {
        /// Whether every cut and relief hole is planned.
        blastable: bool,
        /// Holes planned.
        planned: usize,
        /// Holes no boom can drill.
        unreachable: usize,
        /// The round's makespan, s.
        makespan_s: f64,
    },
    /// No hole can be drilled from here.
    NoneReachable {
        /// Holes no boom can drill (all of them).
        unreachable: usize,
    },
    /// The orders cannot be timed so that the booms keep apart (`jumbo plan` exits 3).
    Unsafe(String),
    /// The planner failed for another reason.
    Failed(String),
    /// Not planned: its bound shows it cannot beat the best spot planned (why, in words).
    Screened(String),
}

/// One candidate's evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The spot.
    pub spot: Spot,
    /// T_C^G there.
    pub carriage_in_face: Pose,
    /// The readings of each boom aligned there (left, right), None when it cannot align.
    pub readings: [Option<Readings>; 2],
    /// The round.
    pub verdict: Verdict,
    /// The dual method's amplification of a length error into O_C (`DualDetails`).
    pub amplification: Option<f64>,
    /// Mean collar error over the pattern's holes and the noisy trials, mm.
    pub hole_error_mm: Option<f64>,
    /// The best its round can be, when the search screened it.
    pub bound: Option<Bound>,
}

impl Evaluation {
    /// Whether the round is blastable.
    pub fn blastable(&self) -> bool {
        matches!(
            self.verdict,
            Verdict::Planned {
                blastable: true,
                ..
            }
        )
    }

    /// Holes planned (0 without a plan).
    pub fn planned(&self) -> usize {
        match self.verdict {
            Verdict::Planned { planned, .. } => planned,
            _ => 0,
        }
    }

    /// Holes unreachable, when a plan said so.
    pub fn unreachable(&self) -> Option<usize> {
        match self.verdict {
            Verdict::Planned { unreachable, .. } | Verdict::NoneReachable { unreachable } => {
                Some(unreachable)
            }
            _ => None,
        }
    }

    /// The makespan, s, when planned.
    pub fn makespan_s(&self) -> Option<f64> {
        match self.verdict {
            Verdict::Planned { makespan_s, .. } => Some(makespan_s),
            _ => None,
        }
    }

    /// Whether the search left it unplanned because it cannot win.
    pub fn screened(&self) -> Option<&str> {
        match &self.verdict {
            Verdict::Screened(why) => Some(why),
            _ => None,
        }
    }
}

/// A spot aimed and located, not yet planned.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// Its evaluation so far: readings, amplification, hole error; the verdict is final
    /// when `start` is None.
    pub eval: Evaluation,
    /// What a plan starts from, with the location, when both booms align and locate.
    pub start: Option<(Start, [Readings; 2], Location)>,
}

/// The verdict of a plan that failed.
pub fn verdict_of(e: NoPlan) -> Verdict {
    match e {
        NoPlan::NotLocated(e) => Verdict::NotLocated(e),
        NoPlan::Plan(PlanError::NoneReachable(lost)) => Verdict::NoneReachable {
            unreachable: lost.len(),
        },
        NoPlan::Plan(PlanError::Unsafe(e)) => Verdict::Unsafe(e),
        NoPlan::Plan(e) => Verdict::Failed(e.to_string()),
    }
}

/// Evaluates `spot`: aim, locate, plan, and the hole-error Monte Carlo.
pub fn evaluate(ctx: &ParkContext, spot: &Spot) -> Evaluation {
    plan_prepared(ctx, &prepare(ctx, spot))
}

/// Aims both booms at `spot`, locates from their readings and runs the hole-error Monte
/// Carlo: everything but the plan.
pub fn prepare(ctx: &ParkContext, spot: &Spot) -> Prepared {
    let pose = spot.carriage_in_face(ctx.rig);
    let aim =
        |side: Side, face_z: f64| aim_side(ctx.rig, ctx.site, &pose, side, face_z, &ctx.habit);
    let aimed = [aim(Side::Left, 0.0), aim(Side::Right, -ctx.left_ahead_mm)];
    let readings = [aimed[0].clone().ok(), aimed[1].clone().ok()];
    let mut eval = Evaluation {
        spot: *spot,
        carriage_in_face: pose,
        readings,
        verdict: Verdict::CannotAlign(Vec::new()),
        amplification: None,
        hole_error_mm: None,
        bound: None,
    };
    let [Some(left), Some(right)] = readings else {
        let failed = aimed.into_iter().filter_map(Result::err).collect();
        eval.verdict = Verdict::CannotAlign(failed);
        return Prepared { eval, start: None };
    };
    let ideal = [left, right];
    let location = match locate_dual(ctx.rig, ctx.site, &ideal) {
        Ok(l) => l,
        Err(e) => {
            eval.verdict = Verdict::NotLocated(e);
            return Prepared { eval, start: None };
        }
    };
    eval.amplification = location.dual.as_ref().map(|d| d.amplification);
    eval.hole_error_mm = hole_error_mm(ctx, &pose, &ideal);
    match start_from(ctx.rig, &ideal, &location) {
        Ok(start) => Prepared {
            eval,
            start: Some((start, ideal, location)),
        },
        Err(e) => {
            eval.verdict = verdict_of(e);
            Prepared { eval, start: None }
        }
    }
}

/// The full plan of a prepared spot, exactly as `jumbo plan --method dual` makes it from
/// its readings; a spot without a start keeps its verdict.
pub fn plan_prepared(ctx: &ParkContext, p: &Prepared) -> Evaluation {
    let mut out = p.eval.clone();
    let Some((start, _, location)) = &p.start else {
        return out;
    };
    // The spot's verdict, holes and makespan are all a candidate keeps: the replay is
    // sampled for its verdict only (the same plan, without the clearance figures).
    let req = request(ctx.rig, ctx.site, ctx.pattern, start, location);
    out.verdict = match plan_with(&req, Sampling::Verdict) {
        Ok(p) => Verdict::Planned {
            blastable: p.file.blastable,
            planned: p.file.holes.len(),
            unreachable: p.file.summary.unreachable.len(),
            makespan_s: p.file.summary.makespan_s,
        },
        Err(e) => verdict_of(NoPlan::Plan(e)),
    };
    out
}

/// The mean collar error over the pattern's holes of `ctx.trials` noisy alignments at the
/// true pose `truth`, each located with the dual method: a collar planned at p on the
/// estimated face lands at T_true · T_est⁻¹ · p. None when no trial could be located.
pub fn hole_error_mm(ctx: &ParkContext, truth: &Pose, ideal: &[Readings; 2]) -> Option<f64> {
    let (mut sum, mut n) = (0.0, 0usize);
    for k in 0..ctx.trials {
        let mut stream = Stream::for_scenario(ctx.seed, k);
        let sensed = sense(ideal, truth, &ctx.noise, &mut stream);
        let Ok(loc) = locate_dual(ctx.rig, ctx.site, &[sensed.left, sensed.right]) else {
            continue;
        };
        let Some(est) = loc.carriage_in_face else {
            continue;
        };
        let moved = truth * est.inverse();
        for hole in &ctx.pattern.holes {
            let p = Point3::new(hole.collar_in_face_mm.x, hole.collar_in_face_mm.y, 0.0);
            sum += (moved * p - p).norm();
            n += 1;
        }
    }
    (n > 0).then(|| sum / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::paper_rig;
    use crate::site::paper_site;

    fn burn() -> Pattern {
        use crate::pattern::{Limits, check, parse};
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
    fn a_spot_too_close_for_the_right_boom_to_align_is_not_planned() {
        let (rig, site, pattern) = (paper_rig(), paper_site(), burn());
        let ctx = ParkContext::new(&rig, &site, &pattern, 105.9);
        let spot = Spot {
            distance_mm: 3800.0,
            offset_mm: 0.0,
            yaw_deg: 0.0,
            muck_mm: 400.0,
        };
        let e = evaluate(&ctx, &spot);
        let Verdict::CannotAlign(failed) = &e.verdict else {
            panic!("{:?}", e.verdict)
        };
        assert!(failed.iter().any(|f| f.side == Side::Right), "{failed:?}");
        // The verdict says which joints held the aim back, as `jumbo locate`'s aim does.
        assert!(
            failed.iter().all(|f| f.limited != "see jumbo ik"),
            "{failed:?}"
        );
        assert_eq!(
            (e.planned(), e.makespan_s(), e.hole_error_mm),
            (0, None, None)
        );
    }

    #[test]
    fn the_paper_spot_aligns_locates_back_and_plans_a_blastable_burn_cut() {
        let (rig, site, pattern) = (paper_rig(), paper_site(), burn());
        let ctx = ParkContext::new(&rig, &site, &pattern, 105.9);
        let spot = Spot {
            distance_mm: 5439.2,
            offset_mm: 45.0,
            yaw_deg: 0.0,
            muck_mm: 420.0,
        };
        let e = evaluate(&ctx, &spot);
        assert!(e.blastable(), "{:?}", e.verdict);
        assert_eq!(e.planned(), pattern.holes.len());
        let loc = locate_dual(
            &rig,
            &site,
            &[e.readings[0].unwrap(), e.readings[1].unwrap()],
        )
        .unwrap();
        let est = loc.carriage_in_face.unwrap();
        assert!((est.translation.vector - e.carriage_in_face.translation.vector).norm() < 1e-6);
        // Noise of 0.05° per encoder moves the collars by millimetres, not metres.
        let h = e.hole_error_mm.unwrap();
        assert!(h > 0.1 && h < 50.0, "{h}");
        assert!(e.amplification.unwrap() >= 1.0);
    }
}
