//! `arm-sim spring`: size a torsion spring (thesis section 5.3, eq 5.1–5.11).

use super::positive_flag;
use crate::cli::out::outln;
use anyhow::Context;
use arm_sim::spring::SpringReport;
use clap::Args;
use sea_joint::analysis::spring_design::{Material, SpringDesignRequest, SpringShape};

/// Arguments of `arm-sim spring`.
#[derive(Debug, Args)]
pub struct SpringArgs {
    /// Material (Table 5.2): steel, aluminium, delrin, nylon66.
    #[arg(long)]
    pub material: Material,
    /// Section: cylinder (eq 5.1-5.5), plate (eq 5.6-5.8) or cross (eq 5.9-5.11).
    #[arg(long)]
    pub shape: SpringShape,
    /// Torque the spring must carry without yielding, N·m (thesis: 4).
    #[arg(long, value_name = "T")]
    pub max_torque_nm: f64,
    /// Twist at which it reaches that torque, degrees (thesis: 5).
    #[arg(long, value_name = "A")]
    pub yield_angle_deg: f64,
    /// Spring length, mm. Default: the minimum for a cylinder (eq 5.4), 76.2 for a plate or
    /// cross (Table 5.3).
    #[arg(long, value_name = "L")]
    pub length_mm: Option<f64>,
    /// Print JSON (SI units, named in the keys) instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Runs `arm-sim spring`.
pub fn run(args: &SpringArgs) -> anyhow::Result<()> {
    let request = SpringDesignRequest {
        max_torque_nm: positive_flag("--max-torque-nm", args.max_torque_nm)?,
        yield_angle_rad: positive_flag("--yield-angle-deg", args.yield_angle_deg)?.to_radians(),
        length_m: args
            .length_mm
            .map(|l| positive_flag("--length-mm", l).map(|l| l * 1e-3))
            .transpose()?,
    };
    let report = SpringReport::compute(args.material, args.shape, &request).with_context(|| {
        format!(
            "cannot size a {} {} spring for {} N·m at {}°",
            args.material, args.shape, args.max_torque_nm, args.yield_angle_deg
        )
    })?;
    if args.json {
        let text = serde_json::to_string_pretty(&report).context("cannot format the JSON")?;
        outln!("{text}");
    } else {
        outln!("{}", report.to_table());
    }
    Ok(())
}
