//! Searches stow (park) joints for each boom of the paper rig, for the default plan
//! (`jumbo plan`: the paper's readings, dual locate, `patterns/paper-roadway-burn.ron`).
//!
//! A boom stands at its stow before its first hole and after its last
//! (`planning.stow_deg`). The timeline can keep a park apart in time from all of the other
//! boom's work only if the park is clear of every configuration the other boom drills from,
//! because the final park never ends. A stow here
//!
//! 1. keeps the margins to rock and carriage at the located pose, with `MIN_STATIC_SLACK_MM`
//!    to spare so that moves out of it can be certified by the motion checks' sampling;
//! 2. has the feed retracted (d6 `FEED_ABOVE_MIN_MM` above its minimum), the feed axis no
//!    lower than `MIN_ELEVATION_DEG`, and every revolute joint `LIMIT_MARGIN_DEG` inside its
//!    range.
//!
//! Its score is the least boom-to-boom slack (distance less the margin, 300 mm, 50 mm arm to
//! arm) against every hole configuration of the other boom, the ones the plan uses: the IK
//! targets, re-solved with the feed turned where too close to rock or carriage, as
//! `plan::pairs::static_clearance` does. Candidates are a Halton sample of θ1..θ5 (and d6 when
//! freed), refined by a coordinate pattern search from the best `STARTS`, in two passes: the
//! largest slack; then the shortest slowest move (max |Δq| ÷ joint speed) to the boom's own
//! holes among stows with `WANT_SLACK_MM`, or within `GIVE_MM` of the largest slack when
//! none has it. It prints both, the laser alignment (the default park) for comparison, the
//! tightest holes, the stow-to-stow clearance and which moves stow → hole break a margin.
//!
//! On the paper rig no stow clears every hole of the other boom: the stowed arm is held
//! between the arch (rock margin) and the other boom's feed reaching across the centreline
//! (the right boom at C9 and L5 for the left stow, the left boom at L3, C10 and C7 for the
//! right stow). With 100 000 samples the largest slacks are −23 mm (left) and −101 mm (right),
//! against −287 mm and −379 mm at the laser alignment; relaxing the stow (any feed
//! extension, any elevation, no spare rock slack, 10⁶ samples) gives −20 mm and −62 mm.
//!
//! `cargo run --release --example find_stow -- [SAMPLES]` (default 20 000). Relax the stow
//! with the environment: `FREE_FEED_MM` (feed travel above the stowed extension),
//! `MIN_ELEVATION_DEG`, `MIN_STATIC_SLACK_MM`, `STARTS`.

use jumbo::face::Face;
use jumbo::ik::IkOptions;
use jumbo::kinematics::Pose;
use jumbo::locate::{Inputs, Method, RootRule, locate};
use jumbo::obs::paper_observation;
use jumbo::pattern::{Limits, Pattern, check, parse};
use jumbo::plan::clearance::{ClearanceModel, DEFAULT_MOTION_STEP_MM, PosedBoom};
use jumbo::plan::collars::{PlacedHole, place};
use jumbo::plan::pipeline::face_plane;
use jumbo::plan::targets::{alternative_preferences, hole_task, joint_targets, solve_target};
use jumbo::rig::{JOINTS, JointVector, Rig, Side, paper_rig};
use jumbo::site::paper_site;
use nalgebra::Vector3;

/// The default pattern, as the binary embeds it.
const DEFAULT_PATTERN: &str = include_str!("../patterns/paper-roadway-burn.ron");
/// Margin kept from every revolute joint limit, degrees.
const LIMIT_MARGIN_DEG: f64 = 2.0;
/// The stowed feed extension above its minimum, mm.
const FEED_ABOVE_MIN_MM: f64 = 10.0;
/// Lowest elevation of the feed axis in the face frame (Y_G up), degrees.
const MIN_ELEVATION_DEG: f64 = -5.0;
/// Slack to rock and carriage a stow keeps beyond the margins, mm: more than the motion
/// checks' step, so that moves out of the stow can be certified.
const MIN_STATIC_SLACK_MM: f64 = 30.0;
/// Starts refined per pass.
const STARTS: usize = 12;
/// Boom-to-boom slack beyond the margin wanted against every hole of the other boom, mm.
const WANT_SLACK_MM: f64 = 100.0;
/// Slack given up for shorter moves when the wanted slack is out of reach, mm.
const GIVE_MM: f64 = 10.0;

/// One boom's hole configurations, as the plan poses them.
struct Spots {
    ids: Vec<String>,
    joints: Vec<JointVector>,
    posed: Vec<PosedBoom>,
}

/// How a candidate stow fares.
#[derive(Clone, Copy)]
struct Eval {
    q: JointVector,
    /// Slack to rock and carriage, mm.
    static_slack_mm: f64,
    /// Least boom-to-boom slack against the other boom's holes, mm, and which hole.
    slack_mm: f64,
    worst_hole: usize,
    /// Slowest move to one of the boom's own holes, s (with settling).
    move_max_s: f64,
    elevation_deg: f64,
}

struct Search<'a> {
    rig: &'a Rig,
    model: &'a ClearanceModel,
    carriage_in_face: &'a Pose,
    side: Side,
    own: &'a Spots,
    other: &'a Spots,
    lo: JointVector,
    hi: JointVector,
    min_elevation_deg: f64,
    min_static_slack_mm: f64,
}

impl Search<'_> {
    /// `q` if it is a stow: inside the box, feed not pointing down, clear of rock and
    /// carriage.
    fn eval(&self, q: &JointVector) -> Option<Eval> {
        if (0..JOINTS).any(|i| q[i] < self.lo[i] || q[i] > self.hi[i]) {
            return None;
        }
        let e = self.assess(q)?;
        (e.elevation_deg >= self.min_elevation_deg && e.static_slack_mm >= self.min_static_slack_mm)
            .then_some(e)
    }

    /// How `q` fares, stow or not.
    fn assess(&self, q: &JointVector) -> Option<Eval> {
        let boom = self.rig.boom(self.side);
        let dir = self.carriage_in_face.rotation * boom.feed_in_carriage(q).rotation * Vector3::z();
        let elevation_deg = dir.y.clamp(-1.0, 1.0).asin().to_degrees();
        let p = self.model.pose(self.side, q).ok()?;
        let c = self.model.worst(&p, None);
        let (mut slack_mm, mut worst_hole) = (f64::INFINITY, 0);
        for (h, o) in self.other.posed.iter().enumerate() {
            let s = self.model.boom_to_boom(&p, o).slack_mm();
            if s < slack_mm {
                (slack_mm, worst_hole) = (s, h);
            }
        }
        let timing = &self.rig.planning.timing;
        let move_max_s = self
            .own
            .joints
            .iter()
            .filter_map(|h| timing.move_s(boom, q, h).ok())
            .fold(0.0, f64::max);
        Some(Eval {
            q: *q,
            static_slack_mm: c.slack_mm(),
            slack_mm,
            worst_hole,
            move_max_s,
            elevation_deg,
        })
    }

    /// Coordinate pattern search on `score` from `start`, steps 4° halving to 1/16°.
    fn refine(&self, start: Eval, score: &dyn Fn(&Eval) -> f64) -> Eval {
        let mut best = start;
        let mut step = 4f64.to_radians();
        while step > (1.0 / 16.0f64).to_radians() {
            let mut improved = false;
            for i in 0..JOINTS {
                for sign in [-1.0, 1.0] {
                    let mut q = best.q;
                    // The feed moves 25 mm per degree of step.
                    let scale = if i == 5 { 25f64.to_degrees() } else { 1.0 };
                    q[i] += sign * step * scale;
                    if let Some(e) = self.eval(&q)
                        && score(&e) > score(&best)
                    {
                        best = e;
                        improved = true;
                    }
                }
            }
            if !improved {
                step /= 2.0;
            }
        }
        best
    }
}

/// The environment variable `name` parsed, or `default`.
fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The i-th element of the van der Corput sequence in `base`, in [0, 1).
fn halton(mut i: usize, base: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= base as f64;
        r += f * (i % base) as f64;
        i /= base;
    }
    r
}

fn user(rig: &Rig, side: Side, q: &JointVector) -> [f64; JOINTS] {
    let boom = rig.boom(side);
    std::array::from_fn(|i| boom.joints[i].to_user(q[i]))
}

fn show(rig: &Rig, side: Side, e: &Eval, other: &Spots) -> String {
    let u = user(rig, side, &e.q);
    format!(
        "({:.1}, {:.1}, {:.1}, {:.1}, {:.1}, {:.1}): rock/carriage slack {:.0} mm, \
         slack to the other boom's holes {:.0} mm (at {}), slowest move to an own hole {:.1} s, \
         feed elevation {:.1}°",
        u[0],
        u[1],
        u[2],
        u[3],
        u[4],
        u[5],
        e.static_slack_mm,
        e.slack_mm,
        other.ids[e.worst_hole],
        e.move_max_s,
        e.elevation_deg
    )
}

/// Each boom's hole configurations as the plan poses them: the IK targets where clear of
/// rock and carriage, else re-solved with the feed turned (`plan::pairs::static_clearance`).
fn hole_spots(
    rig: &Rig,
    pose: &Pose,
    model: &ClearanceModel,
    holes: &[PlacedHole],
    ik: &IkOptions,
) -> [Spots; 2] {
    let targets = joint_targets(rig, pose, holes, ik);
    Side::BOTH.map(|side| {
        let k = usize::from(side == Side::Right);
        let alternatives = alternative_preferences(rig, side);
        let mut out = Spots {
            ids: Vec::new(),
            joints: Vec::new(),
            posed: Vec::new(),
        };
        for (h, hole) in holes.iter().enumerate() {
            let Ok(q) = targets[h][k] else { continue };
            let p = model.pose(side, &q).expect("finite");
            let found = if model.worst(&p, None).is_clear() {
                Some((q, p))
            } else {
                let task = hole_task(rig, pose, hole, side);
                alternatives.iter().find_map(|pref| {
                    let q2 = solve_target(rig, side, &task, Some(pref), ik).ok()?;
                    let p2 = model.pose(side, &q2).ok()?;
                    model.worst(&p2, None).is_clear().then_some((q2, p2))
                })
            };
            if let Some((q, p)) = found {
                out.ids.push(hole.id.clone());
                out.joints.push(q);
                out.posed.push(p);
            }
        }
        out
    })
}

fn main() {
    let samples: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20000);
    let free_feed_mm = env_or("FREE_FEED_MM", 0.0);
    let min_elevation_deg = env_or("MIN_ELEVATION_DEG", MIN_ELEVATION_DEG);
    let min_static_slack_mm = env_or("MIN_STATIC_SLACK_MM", MIN_STATIC_SLACK_MM);
    let starts = env_or("STARTS", STARTS);
    let rig = paper_rig();
    let site = paper_site();
    let obs = paper_observation();
    let inputs = Inputs {
        rig: &rig,
        site: &site,
        left: obs.left_readings(),
        right: obs.right_readings(),
        survey: None,
    };
    let loc = locate(&inputs, &Method::Dual(RootRule::Agreement)).expect("the paper locates");
    let pose = loc.carriage_in_face.expect("dual gives a pose");
    let face = Face::through_lasers(
        site.laser_left,
        site.laser_right,
        loc.left_ahead.expect("dual gives the skew"),
    );
    let parsed = parse(DEFAULT_PATTERN, "patterns/paper-roadway-burn.ron").expect("parses");
    let pattern: Pattern = check(&parsed.file, &Limits::default())
        .valid()
        .expect("valid")
        .clone();
    let holes = place(&pattern, &face);
    let s = &rig.planning;
    let ik = IkOptions {
        margin_rad: s.ik_margin_deg.to_radians(),
        margin_mm: s.ik_margin_mm,
        ..IkOptions::default()
    };
    let model = ClearanceModel::new(&rig, &s.clearance, &site.profile, &face_plane(&face), &pose)
        .expect("clearance model");

    let spots = hole_spots(&rig, &pose, &model, &holes, &ik);
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        println!("{side} boom: {} hole configurations", spots[k].ids.len());
    }

    // The default park, as `jumbo plan` starts the booms.
    let alignment = Side::BOTH.map(|side| {
        let r = match side {
            Side::Left => inputs.left,
            Side::Right => inputs.right,
        };
        r.and_then(|r| rig.boom(side).joints_from_readings(&r).ok())
            .unwrap_or_else(|| rig.boom(side).reference())
    });
    let mut best: Vec<Eval> = Vec::new();
    for (k, side) in Side::BOTH.into_iter().enumerate() {
        let boom = rig.boom(side);
        let margin = LIMIT_MARGIN_DEG.to_radians();
        let lo: JointVector = std::array::from_fn(|i| {
            let j = &boom.joints[i];
            if j.kind.is_revolute() {
                j.min + margin
            } else {
                j.min + FEED_ABOVE_MIN_MM
            }
        });
        let hi: JointVector = std::array::from_fn(|i| {
            let j = &boom.joints[i];
            if j.kind.is_revolute() {
                j.max - margin
            } else {
                j.min + FEED_ABOVE_MIN_MM + free_feed_mm
            }
        });
        let search = Search {
            rig: &rig,
            model: &model,
            carriage_in_face: &pose,
            side,
            own: &spots[k],
            other: &spots[1 - k],
            lo,
            hi,
            min_elevation_deg,
            min_static_slack_mm,
        };
        const BASES: [usize; 5] = [2, 3, 5, 7, 11];
        let mut feasible: Vec<Eval> = (1..=samples)
            .filter_map(|n| {
                let q: JointVector = std::array::from_fn(|i| {
                    let t = if i < 5 {
                        halton(n, BASES[i])
                    } else {
                        halton(n, 13)
                    };
                    lo[i] + t * (hi[i] - lo[i])
                });
                search.eval(&q)
            })
            .collect();
        println!(
            "{side} boom: {} of {samples} samples are stows",
            feasible.len()
        );
        let refine = |feasible: &mut Vec<Eval>, score: &dyn Fn(&Eval) -> f64| {
            feasible.sort_by(|a, b| score(b).total_cmp(&score(a)));
            feasible
                .iter()
                .take(starts)
                .map(|e| search.refine(*e, score))
                .max_by(|a, b| score(a).total_cmp(&score(b)))
        };
        let Some(widest) = refine(&mut feasible, &|e: &Eval| e.slack_mm) else {
            println!("{side} boom: no feasible stow");
            return;
        };
        println!(
            "{side} boom, largest slack: {}",
            show(&rig, side, &widest, &spots[1 - k])
        );
        // Shortest moves among stows with the wanted slack, or, when none has it, within
        // `GIVE_MM` of the largest.
        let want = WANT_SLACK_MM.min(widest.slack_mm - GIVE_MM);
        let by_move = |e: &Eval| {
            if e.slack_mm >= want {
                -e.move_max_s
            } else {
                e.slack_mm - 1e4
            }
        };
        let quick = refine(&mut feasible, &by_move).unwrap_or(widest);
        println!(
            "{side} boom, shortest moves at slack >= {want:.0} mm: {}",
            show(&rig, side, &quick, &spots[1 - k])
        );
        if let Some(e) = search.assess(&alignment[k]) {
            println!(
                "{side} boom, laser alignment (the default park): {}",
                show(&rig, side, &e, &spots[1 - k])
            );
        }
        best.push(quick);
    }
    let [l, r] = best.as_slice() else {
        println!("no stow pair");
        return;
    };
    for (k, (side, e)) in [(Side::Left, l), (Side::Right, r)].into_iter().enumerate() {
        let p = model.pose(side, &e.q).expect("finite");
        let mut rows: Vec<(f64, String)> = spots[1 - k]
            .posed
            .iter()
            .zip(&spots[1 - k].ids)
            .map(|(o, id)| {
                let c = model.boom_to_boom(&p, o);
                (c.slack_mm(), format!("{id} {c}"))
            })
            .collect();
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        println!("{side} stow against the other boom's holes, tightest first:");
        for (sl, t) in rows.iter().take(8) {
            println!("    slack {sl:6.0}  {t}");
        }
        println!("    worst to rock/carriage: {}", model.worst(&p, None));
    }
    let pl = model.pose(Side::Left, &l.q).expect("finite");
    let pr = model.pose(Side::Right, &r.q).expect("finite");
    println!("stow to stow: {}", model.boom_to_boom(&pl, &pr));
    for (k, (side, e, other_stow)) in [(Side::Left, l, &pr), (Side::Right, r, &pl)]
        .into_iter()
        .enumerate()
    {
        let mut rock_clash = Vec::new();
        let mut stow_clash = Vec::new();
        for (h, q) in spots[k].joints.iter().enumerate() {
            let m = model
                .motion(side, &e.q, q, None, DEFAULT_MOTION_STEP_MM)
                .expect("step");
            if !m.is_clear() {
                rock_clash.push(spots[k].ids[h].clone());
            }
            let m = model
                .motion_vs_boom(side, &e.q, q, other_stow, DEFAULT_MOTION_STEP_MM)
                .expect("step");
            if !m.is_clear() {
                stow_clash.push(spots[k].ids[h].clone());
            }
        }
        println!(
            "{side} boom: moves stow <-> hole too close to rock or carriage: {rock_clash:?}; \
             too close to the other boom's stow: {stow_clash:?}"
        );
    }
    let u = |side, e: &Eval| {
        user(&rig, side, &e.q)
            .iter()
            .map(|v| format!("{v:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "stow_deg: Some((({}), ({})))",
        u(Side::Left, l),
        u(Side::Right, r)
    );
}
