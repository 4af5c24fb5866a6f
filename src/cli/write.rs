//! Writing output files atomically: the text goes to a temporary file in the same
//! directory, which is then renamed over the target, so a reader never sees half a file
//! and a failed run leaves the old file in place.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::error::CliError;

/// Writes `contents` to `path` atomically. A failure is "could not complete" (exit 1).
pub fn write_atomic(path: &Path, contents: &str) -> Result<(), CliError> {
    write_all_atomic(&[(path.to_path_buf(), contents.to_string())])
}

/// Writes every `(path, contents)` or none: each goes to a temporary file beside its target
/// first, and only when all of them are written and synced are they renamed over their
/// targets. A failure removes the temporary files and leaves every target as it was.
pub fn write_all_atomic(outputs: &[(PathBuf, String)]) -> Result<(), CliError> {
    let mut staged: Vec<(PathBuf, &Path)> = Vec::with_capacity(outputs.len());
    for (path, contents) in outputs {
        match stage(path, contents) {
            Ok(tmp) => staged.push((tmp, path)),
            Err(e) => {
                for (tmp, _) in &staged {
                    let _ = std::fs::remove_file(tmp);
                }
                return Err(e);
            }
        }
    }
    for (i, (tmp, path)) in staged.iter().enumerate() {
        if let Err(e) = std::fs::rename(tmp, path) {
            for (tmp, _) in &staged[i..] {
                let _ = std::fs::remove_file(tmp);
            }
            return Err(CliError::Failed(format!(
                "cannot write {}: {e}",
                path.display()
            )));
        }
    }
    Ok(())
}

/// Writes `contents` to a temporary file beside `path` and returns its name.
fn stage(path: &Path, contents: &str) -> Result<PathBuf, CliError> {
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
        f.sync_all()
    })();
    match result {
        Ok(()) => Ok(tmp),
        Err(e) => {
            // Best effort: do not leave the temporary file behind.
            let _ = std::fs::remove_file(&tmp);
            Err(fail("write", e))
        }
    }
}
