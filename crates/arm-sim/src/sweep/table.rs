//! The results table: one CSV row per run, written as each run finishes so that an interrupted
//! sweep keeps what it did; read back to resume (finished ids are skipped), and rewritten in id
//! order when the sweep completes, so the same sweep always ends with the same file. Merging
//! shards is reading them all and writing the union in id order.

use super::plan::{row, value_text, Row};
use super::spec::{LoadedSweep, SweepError};
use crate::sim::RunResult;
use crate::summary::MetricTable;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

/// The header of a sweep's table: `id`, `plan` (the plan hash, [`super::plan::plan_hash`]),
/// `variant`, the parameters, then the result columns of the metric table
/// ([`MetricTable::columns`]).
pub fn header(param_names: &[String]) -> Vec<String> {
    let mut h = vec!["id".to_string(), "plan".to_string(), "variant".to_string()];
    h.extend(param_names.iter().cloned());
    h.extend(MetricTable::standard().columns().map(str::to_string));
    h
}

/// The table row of `row`'s run in the sweep of plan hash `plan` (`Err` text: the run failed,
/// and why, in the first result column), its results from `metrics`.
pub fn record(
    row: &Row,
    plan: &str,
    result: &Result<RunResult, String>,
    metrics: &MetricTable,
) -> Vec<String> {
    let mut r = vec![
        row.id.to_string(),
        plan.to_string(),
        row.variant.file_label().to_string(),
    ];
    r.extend(row.params.iter().map(|(_, v)| value_text(v)));
    match result {
        Err(e) => {
            r.push(format!("error: {e}"));
            r.extend(std::iter::repeat_n(
                String::new(),
                metrics.columns().count() - 1,
            ));
        }
        Ok(res) => r.extend(metrics.csv_cells(res)),
    }
    r
}

/// A table read back: its header and its rows by id.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows by id.
    pub rows: BTreeMap<usize, Vec<String>>,
}

impl Table {
    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }
}

fn table_err(path: &Path, message: impl Into<String>) -> SweepError {
    SweepError::Table {
        path: path.to_path_buf(),
        message: message.into(),
    }
}

/// Reads a table. A last line cut short (a run killed while writing it) is dropped; any other
/// malformed line is an error, and so are two different rows with one id.
pub fn read_table(path: &Path) -> Result<Table, SweepError> {
    let text = std::fs::read_to_string(path).map_err(|e| table_err(path, e.to_string()))?;
    // Only a final line without its newline can be a torn write.
    let complete = match text.rfind('\n') {
        Some(i) if i + 1 < text.len() => &text[..=i],
        _ => &text[..],
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(complete.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| table_err(path, e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    if header.first().map(String::as_str) != Some("id") {
        return Err(table_err(path, "not a sweep table (no `id` column first)"));
    }
    let mut rows = BTreeMap::new();
    for (n, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| table_err(path, format!("line {}: {e}", n + 2)))?;
        let fields: Vec<String> = rec.iter().map(str::to_string).collect();
        let id: usize = fields[0]
            .parse()
            .map_err(|_| table_err(path, format!("line {}: id `{}`", n + 2, fields[0])))?;
        if let Some(prev) = rows.get(&id) {
            if *prev != fields {
                return Err(table_err(
                    path,
                    format!("line {}: a second, different row with id {id}", n + 2),
                ));
            }
        }
        rows.insert(id, fields);
    }
    Ok(Table { header, rows })
}

/// Checks that every row of `table` (read from `path`) belongs to `sweep`: its id is in the
/// plan, it carries the sweep's plan hash, and its variant and parameter values are those the
/// plan gives that id. The header is checked by the caller.
pub fn check_table(sweep: &LoadedSweep, path: &Path, table: &Table) -> Result<(), SweepError> {
    let foreign = |message: String| SweepError::Foreign {
        path: path.to_path_buf(),
        sweep: sweep.path.clone(),
        message,
    };
    let plan_col = table
        .column("plan")
        .ok_or_else(|| foreign("it has no `plan` column (written before plan hashes)".into()))?;
    for (&id, cells) in &table.rows {
        if id >= sweep.rows {
            return Err(foreign(format!(
                "row {id} is outside the plan, which has rows 0 to {}",
                sweep.rows.saturating_sub(1)
            )));
        }
        let hash = cells.get(plan_col).map(String::as_str).unwrap_or("");
        if hash != sweep.plan_hash {
            return Err(foreign(format!(
                "row {id} has plan hash `{hash}`, this sweep's is `{}`: it was written by another \
                 sweep, or before this one's grid, random sample, variants, stiff_dt_s or base \
                 scenario changed; run it into another --out, or remove the old table",
                sweep.plan_hash
            )));
        }
        let expected = row(sweep, id);
        let mut want = vec![expected.variant.file_label().to_string()];
        want.extend(expected.params.iter().map(|(_, v)| value_text(v)));
        let got = cells.get(plan_col + 1..plan_col + 1 + want.len());
        if got != Some(&want[..]) {
            return Err(foreign(format!(
                "row {id} has the values {:?}, the plan gives it {:?}",
                got.unwrap_or_default(),
                want
            )));
        }
    }
    Ok(())
}

/// Writes `table` to `path` in id order, whole or not at all.
pub fn write_table(path: &Path, table: &Table) -> Result<(), SweepError> {
    let mut w = csv::WriterBuilder::new().from_writer(Vec::new());
    w.write_record(&table.header)
        .map_err(|e| table_err(path, e.to_string()))?;
    for r in table.rows.values() {
        w.write_record(r)
            .map_err(|e| table_err(path, e.to_string()))?;
    }
    let bytes = w.into_inner().map_err(|e| table_err(path, e.to_string()))?;
    crate::output::write_file_atomically(path, &bytes).map_err(|e| table_err(path, e.to_string()))
}

/// Appends rows to a table file as they finish (the header first if the file is new).
#[derive(Debug)]
pub struct Appender {
    file: std::fs::File,
    path: std::path::PathBuf,
}

impl Appender {
    /// Opens `path` for appending, writing `header` if it is empty.
    pub fn open(path: &Path, header: &[String]) -> Result<Self, SweepError> {
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(|e| table_err(path, e.to_string()))?;
        let empty = file
            .metadata()
            .map_err(|e| table_err(path, e.to_string()))?
            .len()
            == 0;
        if empty {
            let line = csv_line(header).map_err(|e| table_err(path, e))?;
            file.write_all(&line)
                .map_err(|e| table_err(path, e.to_string()))?;
        }
        Ok(Self {
            file,
            path: path.to_path_buf(),
        })
    }

    /// Appends one row and flushes it to the file.
    pub fn append(&mut self, record: &[String]) -> Result<(), SweepError> {
        let line = csv_line(record).map_err(|e| table_err(&self.path, e))?;
        self.file
            .write_all(&line)
            .and_then(|()| self.file.flush())
            .map_err(|e| table_err(&self.path, e.to_string()))
    }
}

fn csv_line(fields: &[String]) -> Result<Vec<u8>, String> {
    let mut w = csv::WriterBuilder::new().from_writer(Vec::new());
    w.write_record(fields).map_err(|e| e.to_string())?;
    w.into_inner().map_err(|e| e.to_string())
}

/// The union of `tables` (shards of one sweep): the headers must agree, and a row present in
/// several must be identical in each.
pub fn merge(tables: &[(std::path::PathBuf, Table)]) -> Result<Table, SweepError> {
    let Some((first_path, first)) = tables.first() else {
        return Ok(Table::default());
    };
    let mut out = Table {
        header: first.header.clone(),
        rows: BTreeMap::new(),
    };
    for (path, t) in tables {
        if t.header != out.header {
            return Err(table_err(
                path,
                format!(
                    "its columns differ from those of `{}`",
                    first_path.display()
                ),
            ));
        }
        for (id, r) in &t.rows {
            if let Some(prev) = out.rows.get(id) {
                if prev != r {
                    return Err(table_err(
                        path,
                        format!("row {id} differs from another shard's"),
                    ));
                }
            }
            out.rows.insert(*id, r.clone());
        }
    }
    Ok(out)
}
