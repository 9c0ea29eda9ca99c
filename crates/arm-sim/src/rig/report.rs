//! The rig's report: every experiment's numbers beside the thesis's, as Markdown (with the plots
//! linked) and as one JSON document.

use super::experiments::ExperimentOutput;
use serde::Serialize;

/// Everything one `arm-sim rig` invocation produced.
#[derive(Debug, Clone, Serialize)]
pub struct RigReport {
    /// The actuator's name.
    pub actuator: String,
    /// Where it came from.
    pub actuator_source: String,
    /// The rig model file.
    pub model: String,
    /// Worker threads the sweeps ran on.
    pub threads: usize,
    /// The command that made the report.
    pub command: String,
    /// The experiments, in the order run.
    pub experiments: Vec<ExperimentOutput>,
}

/// `|` and line breaks would break a Markdown table cell.
fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

impl RigReport {
    /// The Markdown report.
    pub fn to_markdown(&self) -> String {
        let mut out = String::new();
        out.push_str("# Virtual test rig: thesis chapter 6 in simulation\n\n");
        out.push_str(&format!(
            "Actuator `{}` ({}), rig `{}`, {} worker threads. Made by `{}`.\n\n",
            self.actuator, self.actuator_source, self.model, self.threads, self.command
        ));
        out.push_str(
            "Each table puts the simulated number beside the thesis's (M. Williamson, *Series \
             Elastic Actuators*, MIT 1995) with its section; the note says where they agree or \
             why they differ. Nothing in the actuator was tuned to a chapter 6 number.\n\n",
        );
        for e in &self.experiments {
            out.push_str(&format!(
                "## {} (`{}`, thesis {})\n\n",
                e.title,
                e.experiment.name(),
                e.section
            ));
            out.push_str(&format!("{}\n\n", e.method));
            out.push_str("| quantity | simulation | thesis | section | note |\n");
            out.push_str("|---|---|---|---|---|\n");
            for c in &e.comparisons {
                out.push_str(&format!(
                    "| {} | {} | {} | {} | {} |\n",
                    cell(&c.quantity),
                    cell(&c.simulation),
                    cell(&c.thesis),
                    cell(&c.section),
                    cell(&c.note)
                ));
            }
            out.push('\n');
            for f in &e.findings {
                out.push_str(&format!("- {f}\n"));
            }
            if !e.findings.is_empty() {
                out.push('\n');
            }
            for p in &e.plot_files {
                out.push_str(&format!("![{p}]({p})\n"));
            }
            out.push_str(&format!("\n*Wall time {:.1} s.*\n\n", e.wall_time_s));
        }
        out
    }
}
