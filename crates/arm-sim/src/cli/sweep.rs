//! `arm-sim sweep` and `arm-sim sweep-merge`: a scenario over a parameter grid or random sample,
//! in parallel, sharded and resumable; the merged table; the safety-envelope report.

use crate::cli::out::outln;
use anyhow::Context;
use arm_sim::output::{create_dir_all, refuse_overwriting_inputs, write_file_atomically};
use arm_sim::sweep::envelope::envelope;
use arm_sim::sweep::run::param_names;
use arm_sim::sweep::table::header;
use arm_sim::sweep::{merge, read_table, run_sweep, write_table, SweepError, Table};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// Arguments of `arm-sim sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The sweep file.
    pub sweep: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Run only shard I of N (0 ≤ I < N): the rows whose id ≡ I mod N. For batch schedulers:
    /// `--shard $SLURM_ARRAY_TASK_ID/N`.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Output folder (default: out/sweep-NAME). Rows already in its table are not run again
    /// (they must be this sweep's: same plan hash and values).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Allow a sweep of more than 100,000 rows (up to N).
    #[arg(long, value_name = "N")]
    pub max_rows: Option<usize>,
    /// Check every row and print the row count and the plan hash; run nothing, write nothing.
    #[arg(long)]
    pub dry_run: bool,
}

/// Arguments of `arm-sim sweep-merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The sweep file the shards ran.
    pub sweep: PathBuf,
    /// The shards' tables.
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
    /// Output folder for results.csv and the envelope report (default: out/sweep-NAME).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Allow a sweep of more than 100,000 rows (up to N).
    #[arg(long, value_name = "N")]
    pub max_rows: Option<usize>,
}

fn load(path: &Path, max_rows: Option<usize>) -> Result<arm_sim::sweep::LoadedSweep, SweepError> {
    arm_sim::sweep::load_sweep_limited(
        path,
        max_rows.unwrap_or(arm_sim::sweep::plan::DEFAULT_MAX_ROWS),
    )
}

fn parse_shard(s: &str) -> Result<(usize, usize), SweepError> {
    let bad = || SweepError::Shard(s.to_string());
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

fn bar(visible: bool) -> ProgressBar {
    if !visible {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(0);
    if let Ok(style) = ProgressStyle::with_template(
        "sweep [{bar:30}] {pos}/{len} runs, {elapsed} elapsed, {eta} left",
    ) {
        b.set_style(style.progress_chars("=> "));
    }
    b
}

/// The files a sweep writes into `dir` besides its envelope plots: its table (and the table's
/// partial file) and the report.
fn outputs(dir: &Path, table: &Path) -> Vec<PathBuf> {
    vec![
        table.to_path_buf(),
        arm_sim::output::partial_path(table),
        dir.join("envelope.md"),
        dir.join("envelope.json"),
    ]
}

/// Writes the envelope report of `table` into `dir` and prints its table.
fn report(sweep: &arm_sim::sweep::LoadedSweep, table: &Table, dir: &Path) -> anyhow::Result<()> {
    let env = envelope(sweep, table).context("cannot draw the envelope plots")?;
    for p in &env.plots {
        write_file_atomically(&dir.join(&p.file_name), p.svg.as_bytes())?;
    }
    let md = env.to_markdown();
    write_file_atomically(
        &dir.join("envelope.json"),
        serde_json::to_string_pretty(&env)
            .context("cannot format the JSON")?
            .as_bytes(),
    )?;
    write_file_atomically(&dir.join("envelope.md"), md.as_bytes())?;
    outln!("{md}");
    outln!(
        "wrote {}/envelope.md, envelope.json and the plots",
        dir.display()
    );
    Ok(())
}

/// Runs `arm-sim sweep`; `Ok` holds the exit code: [`EXIT_FAILURE`](super::EXIT_FAILURE) when
/// any row of the table failed (after the table and the report are written).
pub fn run(args: &SweepArgs) -> anyhow::Result<u8> {
    let sweep = load(&args.sweep, args.max_rows)?;
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    if args.jobs == Some(0) {
        return Err(super::UsageError("invalid value 0 for `--jobs`".to_string()).into());
    }
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/sweep-{}", sweep.sweep.name)));
    if args.dry_run {
        let (index, count) = shard.unwrap_or((0, 1));
        let mut n = 0;
        for r in arm_sim::sweep::plan::shard(&sweep, index, count) {
            arm_sim::sweep::plan::row_scenario(&sweep, &r)?;
            n += 1;
        }
        outln!(
            "sweep {}: {} rows ({n} in this shard), every one valid; plan {}",
            sweep.sweep.name,
            sweep.rows,
            sweep.plan_hash
        );
        return Ok(0);
    }
    // SIGINT/SIGTERM: no new row starts, the rows running stop at their next step, and the
    // finished rows stay in the partial table for a resume. (Not for --dry-run, which has no
    // step to stop at: there the default action ends it.)
    arm_sim::interrupt::install().context("cannot install the signal handlers")?;
    let (index, count) = shard.unwrap_or((0, 1));
    let table_path = match shard {
        Some((i, n)) => dir.join(format!("results.shard-{i}-of-{n}.csv")),
        None => dir.join("results.csv"),
    };
    refuse_overwriting_inputs(
        outputs(&dir, &table_path).iter().map(PathBuf::as_path),
        &[sweep.path.clone(), sweep.scenario_path.clone()],
    )?;
    // `run_sweep` checks every row before it makes the folder.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .context("cannot start the worker threads")?;
    let progress = bar(std::io::stderr().is_terminal());
    let outcome = pool.install(|| run_sweep(&sweep, &table_path, index, count, &progress))?;
    progress.finish_and_clear();
    outln!(
        "sweep {}: {} rows in this shard, {} already done, {} run ({} failed); table {}",
        sweep.sweep.name,
        outcome.rows,
        outcome.skipped,
        outcome.ran,
        outcome.failed,
        table_path.display()
    );
    if shard.is_none() {
        report(&sweep, &outcome.table, &dir)?;
    } else {
        outln!("merge the shards with `arm-sim sweep-merge` for the envelope report");
    }
    Ok(failed_exit(&outcome.table, &table_path))
}

/// Exit 1, with a word on stderr, when any row of `table` failed.
fn failed_exit(table: &Table, path: &Path) -> u8 {
    let failed = arm_sim::sweep::run::failed_rows(table);
    if failed == 0 {
        return 0;
    }
    eprintln!(
        "error: {failed} of {} rows failed; their `status` in `{}` says why",
        table.rows.len(),
        path.display()
    );
    super::EXIT_FAILURE
}

/// Runs `arm-sim sweep-merge`; `Ok` holds the exit code, as for [`run`].
pub fn run_merge(args: &MergeArgs) -> anyhow::Result<u8> {
    let sweep = load(&args.sweep, args.max_rows)?;
    let head = header(&param_names(&sweep));
    let mut tables = Vec::new();
    for p in &args.shards {
        let t = read_table(p)?;
        if t.header != head {
            return Err(SweepError::Foreign {
                path: p.clone(),
                sweep: args.sweep.clone(),
                message: "its columns are not this sweep's".to_string(),
            }
            .into());
        }
        arm_sim::sweep::table::check_table(&sweep, p, &t)?;
        tables.push((p.clone(), t));
    }
    let merged = merge(&tables)?;
    let expected = sweep.rows;
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/sweep-{}", sweep.sweep.name)));
    let out = dir.join("results.csv");
    let mut inputs = vec![sweep.path.clone(), sweep.scenario_path.clone()];
    inputs.extend(args.shards.iter().cloned());
    refuse_overwriting_inputs(outputs(&dir, &out).iter().map(PathBuf::as_path), &inputs)?;
    create_dir_all(&dir)?;
    let _lock = arm_sim::output::OutputLock::acquire(&out)?;
    write_table(&out, &merged)?;
    outln!(
        "merged {} shards: {} of {} rows{}; table {}",
        tables.len(),
        merged.rows.len(),
        expected,
        if merged.rows.len() < expected {
            " (PARTIAL: some rows are missing)"
        } else {
            ""
        },
        out.display()
    );
    report(&sweep, &merged, &dir)?;
    Ok(failed_exit(&merged, &out))
}
