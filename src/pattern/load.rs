//! Pattern text in and out: parse RON with positions, resolve and validate in one call, and
//! write a pattern back as RON under a header comment. No file IO: text in, text out.

use super::finding::Finding;
use super::model::PatternFile;
use super::resolve::{Pattern, resolve};
use super::spans::{SourceMap, map_source};
use super::validate::{Limits, validate};
use crate::ron_text::RonError;

/// A parsed pattern text: the file model and where each part of it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedPattern {
    /// The file model.
    pub file: PatternFile,
    /// Positions of its fields and holes in the text.
    pub source: SourceMap,
}

/// What checking a pattern gave.
#[derive(Debug, Clone, PartialEq)]
pub struct Checked {
    /// The resolved pattern, unless its directions or numbers could not be resolved.
    pub pattern: Option<Pattern>,
    /// Every error and warning, in check order.
    pub findings: Vec<Finding>,
}

impl Checked {
    /// The errors only.
    pub fn errors(&self) -> impl Iterator<Item = &Finding> {
        self.findings.iter().filter(|f| f.is_error())
    }

    /// The warnings only.
    pub fn warnings(&self) -> impl Iterator<Item = &Finding> {
        self.findings.iter().filter(|f| !f.is_error())
    }

    /// The pattern, if it resolved and has no errors.
    pub fn valid(&self) -> Option<&Pattern> {
        if self.errors().next().is_some() {
            None
        } else {
            self.pattern.as_ref()
        }
    }
}

/// Most holes a pattern may have (checking spacing compares every pair of holes).
pub const MAX_PATTERN_HOLES: usize = 2_000;

/// Parses pattern text named `source_name` (syntax and schema errors point at the text, as
/// does a hole list longer than [`MAX_PATTERN_HOLES`]).
pub fn parse(text: &str, source_name: &str) -> Result<ParsedPattern, RonError> {
    let file: PatternFile = crate::ron_text::parse(text, source_name)?;
    let source = map_source(text);
    if file.holes.len() > MAX_PATTERN_HOLES {
        let at = source
            .fields
            .iter()
            .find(|(n, _)| n == "holes")
            .map_or(source.start, |(_, p)| *p);
        return Err(RonError::at(
            source_name,
            at.line,
            at.column,
            format!(
                "holes: {} holes is out of range; allowed: at most {MAX_PATTERN_HOLES} (MAX_PATTERN_HOLES)",
                file.holes.len()
            ),
        ));
    }
    Ok(ParsedPattern { file, source })
}

/// Resolves and validates a pattern file.
pub fn check(file: &PatternFile, limits: &Limits) -> Checked {
    match resolve(file) {
        Ok(pattern) => Checked {
            findings: validate(&pattern, limits),
            pattern: Some(pattern),
        },
        Err(findings) => Checked {
            pattern: None,
            findings,
        },
    }
}

/// A finding placed in the text: `source_name:line:column: message`.
pub fn located(finding: &Finding, source_name: &str, source: &SourceMap) -> RonError {
    let at = source.locate(finding);
    RonError::at(source_name, at.line, at.column, finding.message.clone())
}

/// Writes `file` as RON, one hole per line, under `header` lines given as `//` comments.
pub fn to_ron(file: &PatternFile, header: &[String]) -> Result<String, ron::Error> {
    let pretty = ron::ser::PrettyConfig::new()
        .struct_names(true)
        .depth_limit(2)
        .separate_tuple_members(false)
        .indentor("    ".to_string());
    let options =
        ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    let body = options.to_string_pretty(file, pretty)?;
    let mut out = String::new();
    for line in header {
        out.push_str("// ");
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&body);
    out.push('\n');
    Ok(out)
}
