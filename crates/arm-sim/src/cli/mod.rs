//! The command-line interface: argument definitions (clap derive), dispatch to the subcommands,
//! and how errors become messages and exit codes.
//!
//! This is the binary's glue, so it uses `anyhow`; the library it calls uses typed errors, which
//! are what decide the exit code: an error caused by the user's input (an actuator file, a
//! parameter, a preset name, a spring request, a flag) exits with [`EXIT_BAD_INPUT`], anything
//! else (a plot that cannot be drawn or written) with [`EXIT_FAILURE`].

mod analyze;
mod bench;
mod converge;
mod out;
mod rig;
mod run;
mod spring;
mod sweep;

use clap::{Parser, Subcommand};

/// Exit code for bad input or usage: the same code clap uses for its own usage errors. The
/// codes are listed for users in [`EXIT_CODES_HELP`] (`--help`) and the README.
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code for any other failure.
pub const EXIT_FAILURE: u8 = 1;
/// Exit code of `run` when the scenario ran but breached one of the limits it declares.
pub const EXIT_LIMIT_BREACHED: u8 = 3;

/// The exit codes, as `--help` states them (and the README).
const EXIT_CODES_HELP: &str = "\
Exit status:
  0  success
  2  bad input or usage: a scenario, URDF, actuator table or sweep file, a field, a flag
     (the message names the file, the field, the value and the allowed range)
  3  `run`: a limit the scenario declares was breached by the SEA arm
  1  anything else: an output that cannot be written, outputs another arm-sim process is
     writing, a sweep with failed rows, a run stopped by SIGINT/SIGTERM
A closed standard output (`arm-sim run ... | head -1`) stops the printing only: the command
still writes its files and exits with its own code.";

/// Series elastic actuator analysis after M. Williamson, "Series Elastic Actuators" (MIT, 1995).
#[derive(Debug, Parser)]
#[command(name = "arm-sim", version, about, long_about = None, after_help = EXIT_CODES_HELP)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Linear analysis of an actuator: natural frequency, closed-loop poles, passivity of the
    /// continuous and the sampled loop; optionally Bode plots and performance-limit maps.
    Analyze(analyze::AnalyzeArgs),
    /// Size a torsion spring for a maximum torque and yield angle (thesis section 5.3).
    Spring(spring::SpringArgs),
    /// Run a collision scenario headless: SEA arm (and optionally the stiff baseline), contact
    /// stability and shock-load metrics, plots, an MCAP log; exits 3 if a declared limit is
    /// breached.
    Run(run::RunArgs),
    /// Time a scenario on one core: steps per second and real-time factor, with and without
    /// the SEAs.
    Bench(bench::BenchArgs),
    /// Check each scenario's physics step and rapier sub-steps against a converged reference
    /// (a tenth of the step, 4 sub-steps): its headline results within 3 %?
    Converge(converge::ConvergeArgs),
    /// The virtual test rig: the thesis's chapter 6 experiments in simulation, each number
    /// beside the thesis's (Markdown report, JSON summary, SVG plots).
    Rig(rig::RigArgs),
    /// Run a scenario over a grid or a seeded random sample of its parameters (in parallel,
    /// sharded with --shard I/N, resumable) into one table, and report the safety envelope
    /// against ISO/TS 15066.
    Sweep(sweep::SweepArgs),
    /// Join the tables of a sharded sweep and report its safety envelope.
    SweepMerge(sweep::MergeArgs),
}

/// Input the user gave that is wrong, found by the CLI itself (a flag's value out of range).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

/// Runs the parsed command; `Ok` holds the exit code.
pub fn run(cli: Cli) -> anyhow::Result<u8> {
    match cli.command {
        Command::Analyze(args) => analyze::run(&args).map(|()| 0),
        Command::Spring(args) => spring::run(&args).map(|()| 0),
        Command::Run(args) => run::run_command(&args),
        Command::Bench(args) => bench::run_bench(&args).map(|()| 0),
        Command::Converge(args) => converge::run(&args).map(|()| 0),
        Command::Rig(args) => rig::run_rig(&args).map(|()| 0),
        Command::Sweep(args) => sweep::run(&args),
        Command::SweepMerge(args) => sweep::run_merge(&args),
    }
}

/// Whether an error in the chain of `e` is the user's input being wrong: a [`UsageError`], or a
/// library error that says so ([`arm_sim::input_error`]).
fn is_bad_input(e: &anyhow::Error) -> bool {
    e.chain()
        .any(|c| c.is::<UsageError>() || arm_sim::input_error::is_input_error(c))
}

/// The exit code for `e`: [`EXIT_BAD_INPUT`] when the input was wrong, else [`EXIT_FAILURE`].
pub fn exit_code(e: &anyhow::Error) -> u8 {
    if is_bad_input(e) {
        EXIT_BAD_INPUT
    } else {
        EXIT_FAILURE
    }
}

/// `error: <message>` followed by one `  caused by: <cause>` line per cause. A cause whose text
/// the line above already contains is left out: several library errors quote their source in
/// their own message, and saying it twice only hides the point.
pub fn render_error(e: &anyhow::Error) -> String {
    let mut out = format!("error: {e}");
    let mut previous = e.to_string();
    for cause in e.chain().skip(1) {
        let text = cause.to_string();
        if !previous.contains(&text) {
            out.push_str("\n  caused by: ");
            out.push_str(&text);
        }
        previous = text;
    }
    out
}

/// Checks a flag's value is finite and strictly positive.
pub(crate) fn positive_flag(flag: &str, value: f64) -> Result<f64, UsageError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(UsageError(format!(
            "invalid value {value} for `{flag}`: must be finite and > 0"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use arm_sim::rig::experiments::Experiment;
    use arm_sim::sim::Variant;

    fn parse(args: &[&str]) -> Result<Command, clap::Error> {
        Cli::try_parse_from([&["arm-sim"], args].concat()).map(|c| c.command)
    }

    #[test]
    fn library_enums_are_the_command_line_values() {
        for e in Experiment::ALL {
            let Ok(Command::Rig(args)) = parse(&["rig", e.name()]) else {
                panic!("`rig {}` parses", e.name());
            };
            assert_eq!(args.experiment.0, [e]);
        }
        let Ok(Command::Rig(args)) = parse(&["rig", "all"]) else {
            panic!("`rig all` parses");
        };
        assert_eq!(args.experiment.0, Experiment::ALL);
        assert!(parse(&["rig", "bogus"]).is_err());

        let Ok(Command::Run(args)) = parse(&[
            "run",
            "s.toml",
            "--baseline",
            "stiff-open-loop",
            "--baseline",
            "stiff",
        ]) else {
            panic!("`run --baseline` parses");
        };
        assert_eq!(args.baseline, [Variant::StiffOpenLoop, Variant::Stiff]);
        for v in &args.baseline {
            assert!(parse(&["run", "s.toml", "--baseline", v.file_label()]).is_ok());
        }
        assert!(
            parse(&["run", "s.toml", "--baseline", "sea"]).is_err(),
            "the SEA run is always made; it is no baseline"
        );
    }
}
