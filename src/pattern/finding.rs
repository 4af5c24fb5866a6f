//! What checking a pattern found: errors that make it unusable and warnings that a planner
//! should read. A finding names the hole (by index) and, where it can, the field, so that
//! the binary can point at `pattern.ron:12:5` through [`super::spans::SourceMap`].

/// How serious a finding is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Reported, not fatal.
    Warning,
    /// The pattern must not be used.
    Error,
}

/// One thing a check found.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// Error or warning.
    pub severity: Severity,
    /// The hole it is about (index into the pattern's holes), if any.
    pub hole: Option<usize>,
    /// The field of that hole (or of the pattern) it is about, if one in particular.
    pub field: Option<&'static str>,
    /// The one-line reason, carrying the numbers.
    pub message: String,
}

impl Finding {
    /// An error about hole `hole`, field `field`.
    pub fn hole_error(hole: usize, field: &'static str, message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            hole: Some(hole),
            field: Some(field),
            message: message.into(),
        }
    }

    /// An error about the pattern as a whole, at field `field`.
    pub fn pattern_error(field: &'static str, message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            hole: None,
            field: Some(field),
            message: message.into(),
        }
    }

    /// A warning, about one hole or about the pattern.
    pub fn warning(
        hole: Option<usize>,
        field: Option<&'static str>,
        message: impl Into<String>,
    ) -> Self {
        Self {
            severity: Severity::Warning,
            hole,
            field,
            message: message.into(),
        }
    }

    /// Whether this finding is an error.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl std::fmt::Display for Finding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}
