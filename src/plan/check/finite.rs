//! Every number in the plan finite: the first of `check`'s passes, before any work that
//! scales with the values.
//!
//! The plan is walked as a JSON tree, where a NaN or an infinity becomes `null`. The plan
//! file's only optional fields are named in [`OPTIONAL`]; every other `null` is a
//! non-finite number. Each one is reported with its field's path, and under the hole's id
//! where it sits in a hole.

use serde_json::Value;

use super::report::Failures;
use crate::plan::file::PlanFile;

/// Reports every non-finite number of `plan`.
pub(crate) fn check_finite(plan: &PlanFile, out: &mut Failures) {
    let tree = match serde_json::to_value(plan) {
        Ok(t) => t,
        Err(e) => {
            out.plan(format!("the plan cannot be read as numbers: {e}"));
            return;
        }
    };
    let mut paths = Vec::new();
    walk(&tree, &mut String::new(), &mut paths);
    for path in paths {
        let id = hole_of(plan, &path);
        out.push(
            id,
            format!("{path} is not a finite number (NaN or infinite)"),
        );
    }
}

/// The plan file's optional fields (by their last name), which may be `null`: where the
/// other boom is at a clearance report's figure, for the kinds of one boom alone.
const OPTIONAL: [&str; 1] = ["other"];

fn walk(v: &Value, path: &mut String, found: &mut Vec<String>) {
    match v {
        Value::Null => {
            let last = path.rsplit(['.', '[']).next().unwrap_or_default();
            if !OPTIONAL.contains(&last) {
                found.push(path.clone());
            }
        }
        Value::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                let len = path.len();
                path.push_str(&format!("[{i}]"));
                walk(item, path, found);
                path.truncate(len);
            }
        }
        Value::Object(fields) => {
            for (name, item) in fields {
                let len = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(name);
                walk(item, path, found);
                path.truncate(len);
            }
        }
        _ => {}
    }
}

/// The hole a path like `holes[3].joints[1]` or `design[2].length_mm` is in.
fn hole_of<'a>(plan: &'a PlanFile, path: &str) -> Option<&'a str> {
    let index = |prefix: &str| -> Option<usize> {
        let rest = path.strip_prefix(prefix)?.strip_prefix('[')?;
        rest.split(']').next()?.parse().ok()
    };
    if let Some(i) = index("holes") {
        return plan.holes.get(i).map(|h| h.id.as_str());
    }
    if let Some(i) = index("design") {
        return plan.design.get(i).map(|h| h.id.as_str());
    }
    None
}
