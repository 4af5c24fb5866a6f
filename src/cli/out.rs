//! Printing to stdout for the reports. `println!` panics when the reader has gone away
//! (`jumbo plan | head`); [`outln!`] and [`out!`] instead end the process quietly with
//! success on a broken pipe, as command-line tools do. Output files are written before
//! anything is printed, and atomically, so stopping here loses nothing.

use std::io::Write;

/// Writes `args` to stdout; on a broken pipe exits with success, on any other error reports
/// it on stderr and exits with 1.
pub fn write_out(args: std::fmt::Arguments<'_>) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|()| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("jumbo: error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

/// `println!` that stops quietly when stdout is closed.
macro_rules! outln {
    () => { $crate::cli::out::write_out(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::cli::out::write_out(format_args!("{}\n", format_args!($($arg)*))) };
}

/// `print!` that stops quietly when stdout is closed.
macro_rules! out {
    ($($arg:tt)*) => { $crate::cli::out::write_out(format_args!($($arg)*)) };
}

pub(crate) use {out, outln};

/// `text` with every control character (escape sequences, carriage returns, newlines)
/// written as an escape, so that text from a file cannot rewrite the terminal.
pub fn printable(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}
