//! What `jumbo park` writes for machines: every spot as JSON `{best, candidates, seconds}`,
//! or one CSV row per spot; and the ranked spots both they and the text report
//! (`park_text.rs`) read.

use std::fmt::Write as _;

use jumbo::kinematics::rows::pose_rows;
use jumbo::park::{Evaluation, InRock, RankKey, Verdict, undrillable};
use serde_json::{Value, json};

/// The evaluated spots with their order.
pub struct Ranked<'a> {
    /// Every spot: the given one (where the observation locates the rig, evaluated the same
    /// way) first, then the grid's in grid order.
    pub evals: &'a [Evaluation],
    /// Indices into `evals` of the spots not screened out, best first.
    pub order: Vec<usize>,
    /// The hole-error threshold, mm.
    pub max_hole_error_mm: f64,
    /// Holes in the pattern.
    pub holes: usize,
    /// The (hole, boom) pairs whose feed stands in the rock wherever the rig stops.
    pub in_rock: &'a [InRock],
    /// Whether the search screened before planning.
    pub screen: bool,
}

impl Ranked<'_> {
    /// The given spot.
    pub fn given(&self) -> &Evaluation {
        &self.evals[0]
    }

    /// The best spot, if any.
    pub fn best(&self) -> Option<&Evaluation> {
        self.order.first().map(|&i| &self.evals[i])
    }

    /// Whether `e` is marked (its hole error over the threshold, or unknown).
    pub fn marked(&self, e: &Evaluation) -> bool {
        RankKey::of(e).marked(self.max_hole_error_mm)
    }

    /// Each spot's rank (1 = best; 0 when screened out, unranked), in grid order.
    fn ranks(&self) -> Vec<usize> {
        let mut r = vec![0; self.evals.len()];
        for (k, &i) in self.order.iter().enumerate() {
            r[i] = k + 1;
        }
        r
    }
}

/// A finite number, or null.
fn f(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { json!(null) }
}

fn opt(v: Option<f64>) -> Value {
    v.map_or(json!(null), f)
}

/// Why a spot has no plan, in a few words, or None when it has one.
pub fn why_not(e: &Evaluation) -> Option<String> {
    match &e.verdict {
        Verdict::Planned { .. } => None,
        Verdict::CannotAlign(failed) => {
            let why = |f: &jumbo::ik::AimError| {
                format!(
                    "best attempt misses by {:.0} mm and {:.1} deg, joints at a limit: {}",
                    f.position_mm, f.angle_deg, f.limited
                )
            };
            Some(match failed.as_slice() {
                [one] => format!(
                    "the {} boom cannot align with its laser ({})",
                    one.side.name(),
                    why(one)
                ),
                _ => format!(
                    "neither boom can align with its laser ({})",
                    failed
                        .iter()
                        .map(|f| format!("{}: {}", f.side.name(), why(f)))
                        .collect::<Vec<_>>()
                        .join("; ")
                ),
            })
        }
        Verdict::NotLocated(m) => Some(format!("cannot be located: {m}")),
        Verdict::NoneReachable { .. } => Some("no hole can be drilled from here".into()),
        Verdict::Unsafe(m) => Some(format!("cannot be drilled safely: {m}")),
        Verdict::Failed(m) => Some(format!("planner failed: {m}")),
        Verdict::Screened(m) => Some(format!("not planned, it cannot win: {m}")),
    }
}

/// A spot's bound as JSON, or null.
fn bound_json(e: &Evaluation) -> Value {
    e.bound.as_ref().map_or(json!(null), |b| {
        json!({
            "blastable_possible": b.blastable_possible,
            "planned_at_most": b.planned_at_most,
            "makespan_at_least_s": f(b.makespan_at_least_s),
            "cut_lost": b.cut_lost.iter().map(|(hole, why)| json!({"hole": hole, "reason": why})).collect::<Vec<_>>(),
        })
    })
}

/// Whether a spot is blastable: null when it was screened out and its bound allows it.
fn blastable_json(e: &Evaluation) -> Value {
    match (e.screened(), &e.bound) {
        (Some(_), Some(b)) if b.blastable_possible => json!(null),
        _ => json!(e.blastable()),
    }
}

fn candidate_json(e: &Evaluation, rank: usize, marked: bool, given: bool) -> Value {
    let s = &e.spot;
    let readings = |k: usize| e.readings[k].map_or(json!(null), |r| json!(r.map(f)));
    let rows = pose_rows(&e.carriage_in_face).map(|row| row.map(f));
    let screened = e.screened();
    let unless_screened = |v: Value| if screened.is_some() { json!(null) } else { v };
    json!({
        "rank": if rank == 0 { json!(null) } else { json!(rank) },
        "given": given,
        "distance_mm": f(s.distance_mm),
        "offset_mm": f(s.offset_mm),
        "yaw_deg": f(s.yaw_deg),
        "muck_mm": f(s.muck_mm),
        "pose": rows,
        "left": readings(0),
        "right": readings(1),
        "blastable": blastable_json(e),
        "planned": unless_screened(json!(e.planned())),
        "unreachable": e.unreachable(),
        "makespan_s": opt(e.makespan_s()),
        "amplification": opt(e.amplification),
        "hole_error_mm": opt(e.hole_error_mm),
        "marked": marked,
        "no_plan": why_not(e),
        "screened": screened,
        "bound": bound_json(e),
    })
}

/// The holes no spot can drill, as JSON: one entry per hole and boom.
fn in_rock_json(r: &Ranked) -> Value {
    let lost = undrillable(r.in_rock);
    let entries: Vec<Value> = r
        .in_rock
        .iter()
        .filter(|x| lost.iter().any(|l| l.hole == x.hole))
        .map(|x| {
            json!({
                "hole": x.hole,
                "boom": x.side.name(),
                "solid": x.solid,
                "behind_bit_mm": f(x.behind_bit_mm),
                "depth_mm": f(x.depth_mm),
            })
        })
        .collect();
    json!(entries)
}

/// `{best, candidates, seconds}`: `best` is the best candidate, `candidates` every spot
/// with its rank, the given spot first (`"given": true`), then the grid's in grid order;
/// also `screen` (whether the search screened), `undrillable` (holes whose feed stands in
/// the rock at any spot, per boom).
pub fn json(r: &Ranked, seconds: f64) -> Value {
    let ranks = r.ranks();
    let candidates: Vec<Value> = r
        .evals
        .iter()
        .zip(&ranks)
        .enumerate()
        .map(|(i, (e, &k))| candidate_json(e, k, r.marked(e), i == 0))
        .collect();
    let best = r
        .order
        .first()
        .map_or(json!(null), |&i| candidates[i].clone());
    json!({
        "best": best,
        "candidates": candidates,
        "seconds": f(seconds),
        "screen": r.screen,
        "undrillable": in_rock_json(r),
    })
}

/// One row per spot, in grid order.
pub fn csv(r: &Ranked) -> String {
    let mut out = String::from(
        "rank,given,distance_mm,offset_mm,yaw_deg,muck_mm,aligned,blastable,planned,unreachable,makespan_s,amplification,hole_error_mm,marked,planned_at_most,makespan_at_least_s,screened\n",
    );
    let num = |v: Option<f64>| {
        v.filter(|x| x.is_finite())
            .map_or(String::new(), |x| format!("{x:.3}"))
    };
    for (i, (e, k)) in r.evals.iter().zip(r.ranks()).enumerate() {
        let s = &e.spot;
        let rank = if k == 0 { String::new() } else { k.to_string() };
        let unknown = |v: String| {
            if e.screened().is_some() {
                String::new()
            } else {
                v
            }
        };
        let blastable = match blastable_json(e) {
            Value::Bool(b) => b.to_string(),
            _ => String::new(),
        };
        let _ = writeln!(
            out,
            "{rank},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            i == 0,
            s.distance_mm,
            s.offset_mm,
            s.yaw_deg,
            s.muck_mm,
            e.readings.iter().all(Option::is_some),
            blastable,
            unknown(e.planned().to_string()),
            e.unreachable().map_or(String::new(), |u| u.to_string()),
            num(e.makespan_s()),
            num(e.amplification),
            num(e.hole_error_mm),
            r.marked(e),
            e.bound
                .as_ref()
                .map_or(String::new(), |b| b.planned_at_most.to_string()),
            num(e.bound.as_ref().map(|b| b.makespan_at_least_s)),
            e.screened().map_or(String::new(), quoted),
        );
    }
    out
}

/// A CSV field in double quotes, its own quotes doubled.
fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\""))
}
