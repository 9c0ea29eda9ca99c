//! Standard output for the commands. A closed pipe (`arm-sim run ... | head -1`) made
//! `println!` panic and skipped the remaining scenarios' files; here it stops the printing
//! quietly, once and for all, and the command goes on to finish its files and exit with its own
//! code (the reader has what it asked for). Any other write error (a full disk behind a
//! redirect) is an error of the command, exit 1.

use std::fmt::Arguments;
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once standard output is found closed: nothing more is written to it.
static CLOSED: AtomicBool = AtomicBool::new(false);

/// Standard output could not be written (for a reason other than a closed pipe).
#[derive(Debug, thiserror::Error)]
#[error("cannot write to standard output: {0}")]
pub struct StdoutError(#[from] std::io::Error);

/// Writes `args` to standard output and flushes it; a closed pipe is not an error.
pub fn write(args: Arguments<'_>) -> Result<(), StdoutError> {
    if CLOSED.load(Ordering::Relaxed) {
        return Ok(());
    }
    let mut out = std::io::stdout().lock();
    match out.write_fmt(args).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            CLOSED.store(true, Ordering::Relaxed);
            Ok(())
        }
        other => other.map_err(StdoutError),
    }
}

/// `print!` through [`write`]; returns from the enclosing function on a write error.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::out::write(format_args!($($arg)*))?
    };
}

/// `println!` through [`write`]; returns from the enclosing function on a write error.
macro_rules! outln {
    () => {
        $crate::cli::out::write(format_args!("\n"))?
    };
    ($($arg:tt)*) => {
        $crate::cli::out::write(format_args!("{}\n", format_args!($($arg)*)))?
    };
}

pub(crate) use {out, outln};
