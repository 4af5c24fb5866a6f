//! `jumbo render PATTERN.ron -o face.svg`: the face drawing of a valid pattern.

use std::path::PathBuf;

use clap::Args;
use jumbo::render::{SvgOptions, face_scene, to_svg};

use super::error::CliError;
use super::out::outln;
use super::pattern_file::{LimitArgs, load};
use super::write::write_atomic;

/// Arguments of `jumbo render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The pattern file (RON).
    pub pattern: PathBuf,
    /// Output drawing (SVG).
    #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
    pub output: PathBuf,
    #[command(flatten)]
    pub limits: LimitArgs,
}

/// Runs `jumbo render`.
pub fn run(a: &RenderArgs) -> Result<(), CliError> {
    let loaded = load(&a.pattern, &a.limits.limits())?;
    let pattern = loaded.valid()?;
    for line in loaded.finding_lines() {
        eprintln!("jumbo: {line}");
    }
    let svg = to_svg(&face_scene(pattern), &SvgOptions::default());
    write_atomic(&a.output, &svg)?;
    outln!(
        "wrote {}: {} holes",
        a.output.display(),
        pattern.holes.len()
    );
    Ok(())
}
