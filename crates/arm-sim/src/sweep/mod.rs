//! Sweeps: one scenario run over a grid or a seeded random sample of its parameters, in
//! parallel, sharded and resumable, into one results table; and the safety-envelope report made
//! from such a table (`arm-sim sweep`, `arm-sim sweep-merge`).

pub mod envelope;
pub mod plan;
pub mod run;
pub mod spec;
pub mod table;

pub use plan::{plan, row, row_count, rows, Row};
pub use run::{run_sweep, SweepOutcome};
pub use spec::{load_sweep, load_sweep_limited, parse_sweep, LoadedSweep, SweepError, SweepFile};
pub use table::{merge, read_table, write_table, Table};
