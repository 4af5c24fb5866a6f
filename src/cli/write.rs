//! Writing output files atomically: the text goes to a temporary file in the same
//! directory, which is then renamed over the target, so a reader never sees half a file
//! and a failed run leaves the old file in place.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::error::CliError;

/// Writes `contents` to `path` atomically. A failure is "could not complete" (exit 1).
pub fn write_atomic(path: &Path, contents: &str) -> Result<(), CliError> {
    let fail = |what: &str, e: std::io::Error| {
        CliError::Failed(format!("cannot {what} {}: {e}", path.display()))
    };
    let name = path.file_name().ok_or_else(|| {
        CliError::Failed(format!("cannot write {}: not a file name", path.display()))
    })?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents.as_bytes())?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    result.map_err(|e| {
        // Best effort: do not leave the temporary file behind.
        let _ = std::fs::remove_file(&tmp);
        fail("write", e)
    })
}
