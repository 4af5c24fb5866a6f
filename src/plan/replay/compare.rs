//! A plan's clearance figures against the replay's: `check` recomputes the report from the
//! plan's timeline and every figure the file states must agree within a tolerance.

use super::report::{ClearanceReport, SlackAt, SlackKind};

/// How far a stated slack may be from the replayed one, mm (the file's rounding and the
/// planner's own arithmetic).
pub const SLACK_TOLERANCE_MM: f64 = 0.5;

/// One figure of the file that the replay does not confirm.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportMismatch {
    /// Which figure, e.g. "least rock slack", "hole C4 arm_to_arm slack".
    pub what: String,
    /// The file's value, mm, if it states one.
    pub file_mm: Option<f64>,
    /// The replay's, mm, if it measured one.
    pub replayed_mm: Option<f64>,
}

impl std::fmt::Display for ReportMismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let show = |v: Option<f64>| v.map_or("none".to_string(), |v| format!("{v:.1} mm"));
        write!(
            f,
            "{}: the plan states {}, the replay finds {}",
            self.what,
            show(self.file_mm),
            show(self.replayed_mm)
        )
    }
}

/// Every figure of `file` (the plan's report) that differs from `replayed` by more than
/// `tolerance_mm`, or that one of them has and the other has not; a NaN never agrees.
pub fn compare_reports(
    file: &ClearanceReport,
    replayed: &ClearanceReport,
    tolerance_mm: f64,
) -> Vec<ReportMismatch> {
    let mut out = Vec::new();
    if file.motion_law != replayed.motion_law {
        out.push(ReportMismatch {
            what: format!(
                "motion law {} (the replay assumes {})",
                file.motion_law, replayed.motion_law
            ),
            file_mm: None,
            replayed_mm: None,
        });
    }
    let mut figure = |what: String, a: Option<&SlackAt>, b: Option<&SlackAt>| {
        let (a, b) = (a.map(|s| s.slack_mm), b.map(|s| s.slack_mm));
        let agree = match (a, b) {
            (Some(a), Some(b)) => (a - b).abs() <= tolerance_mm,
            (None, None) => true,
            _ => false,
        };
        if !agree {
            out.push(ReportMismatch {
                what,
                file_mm: a,
                replayed_mm: b,
            });
        }
    };
    for kind in SlackKind::ALL {
        let what = format!("least {kind} slack");
        figure(what, file.least(kind), replayed.least(kind));
    }
    for h in &file.holes {
        let mine = replayed
            .holes
            .iter()
            .find(|r| r.id == h.id && r.boom == h.boom);
        for kind in SlackKind::ALL {
            let what = format!("hole {} {kind} slack", h.id);
            figure(what, h.get(kind), mine.and_then(|m| m.get(kind)));
        }
    }
    for r in &replayed.holes {
        if !file.holes.iter().any(|h| h.id == r.id && h.boom == r.boom) {
            let what = format!("hole {} ({} boom) figures", r.id, r.boom);
            figure(what, None, r.tightest());
        }
    }
    out
}
