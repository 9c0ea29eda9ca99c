//! The `arm-sim` command-line tool: parse the arguments, run the command, and turn an error into
//! an `error: ...` message and an exit code (2 for bad input or usage, 3 for a declared limit
//! breached, 1 for anything else; `arm-sim --help` lists them).

mod cli;

use clap::Parser;
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(args) => args,
        Err(e) => {
            // clap formats its own usage errors (and --help/--version, which go to stdout).
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(cli::EXIT_BAD_INPUT)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match cli::run(args) {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            // Not `eprintln!`, which panics when standard error is closed.
            let _ = writeln!(std::io::stderr(), "{}", cli::render_error(&e));
            ExitCode::from(cli::exit_code(&e))
        }
    }
}
