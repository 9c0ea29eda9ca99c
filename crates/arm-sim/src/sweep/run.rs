//! Running a sweep: every row of the (sharded) plan that the results table does not already
//! hold, in parallel on all cores. While it runs, rows are appended as they finish to
//! `TABLE.partial` (so an interrupted sweep keeps them, and its table is plainly marked
//! unfinished); when every row is done the table is written whole to `TABLE`, in id order, and
//! the partial file removed. A resumed sweep reads both, and refuses them unless every row in
//! them is this sweep's (same plan hash, an id of the plan, the plan's values).

use super::plan::{row, row_scenario, shard};
use super::spec::{LoadedSweep, SweepError};
use super::table::{check_table, header, read_table, record, write_table, Appender, Table};
use crate::sim::{run, RunOptions, Variant};
use indicatif::ProgressBar;
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// What [`run_sweep`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOutcome {
    /// Rows in this shard.
    pub rows: usize,
    /// Rows already in the table (resumed past).
    pub skipped: usize,
    /// Rows run now.
    pub ran: usize,
    /// Rows run now whose run failed (their `status` says why).
    pub failed: usize,
    /// Rows of the finished table whose run failed, these and earlier ones.
    pub failed_in_table: usize,
    /// The finished table.
    pub table: Table,
}

/// Where an unfinished table is kept: `TABLE.partial`.
pub fn partial_path(table_path: &Path) -> std::path::PathBuf {
    crate::output::partial_path(table_path)
}

/// The parameter names of `sweep`, in row order.
pub fn param_names(sweep: &LoadedSweep) -> Vec<String> {
    let mut names: Vec<String> = sweep.sweep.grid.keys().cloned().collect();
    if let Some(r) = &sweep.sweep.random {
        names.extend(r.parameters.keys().cloned());
    }
    names
}

/// Runs the rows of shard `index`/`count` of `sweep` missing from `table_path`, with `bar`
/// counting them. Every row's scenario is built and checked before any run starts, and every
/// row already in the table is checked to be this sweep's ([`check_table`]).
pub fn run_sweep(
    sweep: &LoadedSweep,
    table_path: &Path,
    index: usize,
    count: usize,
    bar: &ProgressBar,
) -> Result<SweepOutcome, SweepError> {
    // Checked one at a time and dropped: the rows are made again when they run, so no list of
    // every row's scenario is held.
    let mut rows = 0;
    for r in shard(sweep, index, count) {
        row_scenario(sweep, &r)?;
        rows += 1;
    }
    // One writer per table: a second sweep resuming the same table would append the same rows
    // to the same partial file.
    let _lock = crate::output::OutputLock::acquire(table_path)?;
    let head = header(&param_names(sweep));
    let partial = partial_path(table_path);
    let mut existing = Table {
        header: head.clone(),
        rows: Default::default(),
    };
    for path in [table_path, partial.as_path()] {
        if path.exists() {
            let t = read_table(path)?;
            if t.header != head {
                return Err(SweepError::Foreign {
                    path: path.to_path_buf(),
                    sweep: sweep.path.clone(),
                    message: "its columns are not this sweep's: resume only with the same sweep \
                              file (and the same arm-sim)"
                        .to_string(),
                });
            }
            check_table(sweep, path, &t)?;
            for (id, r) in t.rows {
                if existing.rows.get(&id).is_some_and(|prev| *prev != r) {
                    return Err(SweepError::Table {
                        path: path.to_path_buf(),
                        message: format!(
                            "row {id} differs from that of `{}`",
                            table_path.display()
                        ),
                    });
                }
                existing.rows.insert(id, r);
            }
        }
    }
    // Start the partial file from what is done, without any torn last line, so appends start on
    // a fresh line.
    write_table(&partial, &existing)?;
    let todo: Vec<usize> = (index..sweep.rows)
        .step_by(count.max(1))
        .filter(|id| !existing.rows.contains_key(id))
        .collect();
    let skipped = rows - todo.len();
    bar.set_length(todo.len() as u64);
    let appender = Mutex::new(Appender::open(&partial, &head)?);
    let failed = AtomicUsize::new(0);
    let metrics = crate::summary::MetricTable::standard();
    todo.par_iter()
        .map(|&id| {
            // Once a stop is asked for, no new row starts (the rows not run stay missing from
            // the partial table, for a resume).
            if crate::interrupt::requested() {
                return Ok(());
            }
            let row = row(sweep, id);
            let scenario = row_scenario(sweep, &row)?;
            let opts = RunOptions {
                variant: row.variant,
                dt_s: match row.variant {
                    Variant::Sea => None,
                    _ => Some(sweep.sweep.stiff_dt_s),
                },
                ..RunOptions::default()
            };
            let result = run(&scenario, &opts).map_err(|e| e.to_string());
            if result.as_ref().is_ok_and(|r| r.interrupted_at_s.is_some()) {
                // Cut short: not this row's result. A resume runs it again.
                return Ok(());
            }
            if result.is_err() {
                failed.fetch_add(1, Ordering::Relaxed);
            }
            let rec = record(&row, &sweep.plan_hash, &result, &metrics);
            let written = appender
                .lock()
                .map_err(|_| SweepError::Table {
                    path: partial.clone(),
                    message: "a worker panicked while writing".to_string(),
                })?
                .append(&rec);
            bar.inc(1);
            written
        })
        .collect::<Result<Vec<()>, SweepError>>()?;
    drop(appender);
    if crate::interrupt::requested() {
        return Err(SweepError::Interrupted { partial });
    }
    let table = read_table(&partial)?;
    write_table(table_path, &table)?;
    std::fs::remove_file(&partial).map_err(|e| SweepError::Table {
        path: partial.clone(),
        message: format!("cannot remove it after writing the whole table: {e}"),
    })?;
    Ok(SweepOutcome {
        rows,
        skipped,
        ran: todo.len(),
        failed: failed.into_inner(),
        failed_in_table: failed_rows(&table),
        table,
    })
}

/// How many rows of `table` record a failed run (`status` = `error: ...`).
pub fn failed_rows(table: &Table) -> usize {
    let Some(col) = table.column("status") else {
        return 0;
    };
    table
        .rows
        .values()
        .filter(|r| r.get(col).is_some_and(|s| s.starts_with("error")))
        .count()
}
