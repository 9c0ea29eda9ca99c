//! The safety envelope of a sweep: per body region, pose and actuator variant, the largest strike
//! speed whose peak contact force stays within the ISO/TS 15066 permissible force, next to the
//! standard's own estimate `v_max = F_max/√(μ·k)`, `μ = (1/m_H + 1/m_R)⁻¹` (for a clamped
//! region `μ = m_R`); with plots of peak force and gearbox torque against speed and a
//! pose-by-speed pass/fail map.
//!
//! The envelope speed is where the peak force reaches the limit: with the rows of a group sorted
//! by measured impact speed, the first row over the limit and the one before it bracket it, and
//! the force ratio is interpolated linearly between them (exact for the standard's linear
//! model, where force is proportional to speed). When every row passes, the envelope is at
//! least the fastest speed tried; when none does, below the slowest.

use super::spec::{parse_variant, LoadedSweep};
use super::table::Table;
use crate::plot::{render_xy, HLine, PlotError, XyPlot, XySeries};
use crate::report::RenderedPlot;
use crate::safety::body::body_region;
use serde::Serialize;
use std::collections::BTreeMap;

/// How the envelope speed of a group was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// Interpolated where the force crosses the limit.
    Crossing,
    /// Every speed tried passed: the envelope is at least the fastest.
    AtLeast,
    /// No speed tried passed: the envelope is below the slowest.
    Below,
}

/// One group's envelope.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvelopeRow {
    /// Body region.
    pub region: String,
    /// The pose parameter's value ("—" without one).
    pub pose: String,
    /// Actuator variant.
    pub variant: String,
    /// Runs in the group.
    pub runs: usize,
    /// The envelope speed, m/s (see [`Bound`]).
    pub speed_m_s: f64,
    /// How it was found.
    pub bound: Bound,
    /// The permissible force used, N.
    pub limit_n: f64,
    /// The standard's closed form, m/s, when the sweep gives the variant's effective mass.
    pub closed_form_m_s: Option<f64>,
    /// Largest gearbox torque over its rating among the group's passing runs.
    pub gearbox_ratio_within: f64,
}

/// The whole envelope report.
#[derive(Debug, Clone, Serialize)]
pub struct Envelope {
    /// The sweep's name.
    pub sweep: String,
    /// The parameter whose values are the poses, if any.
    pub pose_parameter: Option<String>,
    /// One row per group.
    pub rows: Vec<EnvelopeRow>,
    /// Plots.
    #[serde(skip)]
    pub plots: Vec<RenderedPlot>,
}

/// A parsed table row of interest.
#[derive(Debug, Clone)]
struct Point {
    region: String,
    pose: String,
    variant: String,
    speed: f64,
    peak: f64,
    limit: f64,
    ratio: f64,
    gearbox_nm: f64,
    gearbox_ratio: f64,
}

fn field(t: &Table, r: &[String], name: &str) -> Option<String> {
    t.column(name).and_then(|i| r.get(i)).cloned()
}

fn float(t: &Table, r: &[String], name: &str) -> f64 {
    field(t, r, name)
        .and_then(|s| match s.as_str() {
            "inf" => Some(f64::INFINITY),
            _ => s.parse().ok(),
        })
        .unwrap_or(f64::NAN)
}

fn slug(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect()
}

/// The envelope of `table`, a finished table of `sweep`.
pub fn envelope(sweep: &LoadedSweep, table: &Table) -> Result<Envelope, PlotError> {
    let pose_param = sweep
        .sweep
        .envelope
        .as_ref()
        .and_then(|e| e.pose_parameter.clone());
    let masses = sweep
        .sweep
        .envelope
        .as_ref()
        .map(|e| e.robot_effective_mass_kg.clone())
        .unwrap_or_default();
    let points: Vec<Point> = table
        .rows
        .values()
        .filter(|r| field(table, r, "status").as_deref() == Some("ok"))
        .filter_map(|r| {
            let region = field(table, r, "region").filter(|s| !s.is_empty())?;
            let speed = float(table, r, "impact_speed_m_s");
            speed.is_finite().then(|| Point {
                region,
                pose: pose_param
                    .as_ref()
                    .and_then(|p| field(table, r, p))
                    .unwrap_or_else(|| "—".to_string()),
                variant: field(table, r, "variant").unwrap_or_default(),
                speed,
                peak: float(table, r, "peak_force_n"),
                limit: float(table, r, "applicable_limit_n"),
                ratio: float(table, r, "peak_force_ratio"),
                gearbox_nm: float(table, r, "peak_gearbox_torque_nm"),
                gearbox_ratio: float(table, r, "gearbox_rating_ratio"),
            })
        })
        .collect();
    let mut groups: BTreeMap<(String, String, String), Vec<&Point>> = BTreeMap::new();
    for p in &points {
        groups
            .entry((p.region.clone(), p.pose.clone(), p.variant.clone()))
            .or_default()
            .push(p);
    }
    let mut rows = Vec::new();
    for ((region, pose, variant), mut g) in groups {
        g.sort_by(|a, b| a.speed.total_cmp(&b.speed));
        // A NaN ratio (no limit applies) fails too.
        let first_fail = g.iter().position(|p| p.ratio.is_nan() || p.ratio > 1.0);
        let (speed, bound) = match first_fail {
            None => (g[g.len() - 1].speed, Bound::AtLeast),
            Some(0) => (g[0].speed, Bound::Below),
            Some(i) => {
                let (a, b) = (g[i - 1], g[i]);
                let s = if b.ratio.is_finite() && b.ratio > a.ratio {
                    a.speed + (1.0 - a.ratio) * (b.speed - a.speed) / (b.ratio - a.ratio)
                } else {
                    a.speed
                };
                (s, Bound::Crossing)
            }
        };
        let limit = g
            .iter()
            .map(|p| p.limit)
            .find(|l| l.is_finite())
            .unwrap_or(f64::NAN);
        let closed_form = body_region(&region).ok().and_then(|r| {
            let m_r = *masses.get(&variant)?;
            if parse_variant(&variant).is_none() || !limit.is_finite() {
                return None;
            }
            let clamped =
                (limit - r.quasi_static_force_n).abs() < 1e-9 && r.transient_force_n != Some(limit);
            let mu = if clamped { m_r } else { r.reduced_mass_kg(m_r) };
            Some(limit / (mu * r.stiffness_n_per_m).sqrt())
        });
        let gearbox_within = g
            .iter()
            .filter(|p| p.ratio <= 1.0)
            .map(|p| p.gearbox_ratio)
            .fold(0.0f64, f64::max);
        rows.push(EnvelopeRow {
            region,
            pose,
            variant,
            runs: g.len(),
            speed_m_s: speed,
            bound,
            limit_n: limit,
            closed_form_m_s: closed_form,
            gearbox_ratio_within: gearbox_within,
        });
    }

    let mut plots = Vec::new();
    let regions: Vec<String> = {
        let mut r: Vec<String> = points.iter().map(|p| p.region.clone()).collect();
        r.sort();
        r.dedup();
        r
    };
    let variants: Vec<String> = {
        let mut v: Vec<String> = points.iter().map(|p| p.variant.clone()).collect();
        v.sort();
        v.dedup();
        v
    };
    for region in &regions {
        let limit = points
            .iter()
            .find(|p| &p.region == region && p.limit.is_finite())
            .map(|p| p.limit);
        let series = variants
            .iter()
            .map(|v| XySeries {
                label: v.clone(),
                points: points
                    .iter()
                    .filter(|p| &p.region == region && &p.variant == v)
                    .map(|p| (p.speed, p.peak))
                    .collect(),
                line: false,
            })
            .collect();
        plots.push(RenderedPlot {
            file_name: format!("envelope_force_{}.svg", slug(region)),
            svg: render_xy(&XyPlot {
                title: format!("Peak contact force against impact speed: {region}"),
                x_label: "impact speed, m/s".to_string(),
                y_label: "peak contact force, N".to_string(),
                series,
                hlines: limit
                    .map(|y| HLine {
                        y,
                        label: format!("ISO/TS 15066 limit {y} N"),
                    })
                    .into_iter()
                    .collect(),
            })?,
        });
        // Poses as numbers when they are numbers, else by their order.
        let poses: Vec<String> = {
            let mut v: Vec<String> = points.iter().map(|p| p.pose.clone()).collect();
            v.sort();
            v.dedup();
            v
        };
        let numeric = poses.iter().all(|p| p.parse::<f64>().is_ok());
        let pose_label = if numeric {
            pose_param.clone().unwrap_or_else(|| "pose".to_string())
        } else {
            format!(
                "pose ({})",
                poses
                    .iter()
                    .enumerate()
                    .map(|(i, p)| format!("{i} = {p}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        };
        for v in &variants {
            let pose_y = |p: &Point| {
                if numeric {
                    p.pose.parse::<f64>().unwrap_or(0.0)
                } else {
                    poses.iter().position(|q| q == &p.pose).unwrap_or(0) as f64
                }
            };
            let pick = |pass: bool| -> Vec<(f64, f64)> {
                points
                    .iter()
                    .filter(|p| &p.region == region && &p.variant == v)
                    .filter(|p| (p.ratio <= 1.0) == pass)
                    .map(|p| (p.speed, pose_y(p)))
                    .collect()
            };
            plots.push(RenderedPlot {
                file_name: format!("envelope_passfail_{}_{}.svg", slug(region), slug(v)),
                svg: render_xy(&XyPlot {
                    title: format!("Within the ISO/TS 15066 limit? {region}, {v}"),
                    x_label: "impact speed, m/s".to_string(),
                    y_label: pose_label.clone(),
                    series: vec![
                        XySeries {
                            label: "within".to_string(),
                            points: pick(true),
                            line: false,
                        },
                        XySeries {
                            label: "over".to_string(),
                            points: pick(false),
                            line: false,
                        },
                    ],
                    hlines: Vec::new(),
                })?,
            });
        }
    }
    let rating = points
        .iter()
        .find(|p| p.gearbox_ratio > 0.0 && p.gearbox_nm.is_finite())
        .map(|p| p.gearbox_nm / p.gearbox_ratio);
    if !points.is_empty() {
        plots.push(RenderedPlot {
            file_name: "envelope_gearbox.svg".to_string(),
            svg: render_xy(&XyPlot {
                title: "Peak gearbox torque against impact speed".to_string(),
                x_label: "impact speed, m/s".to_string(),
                y_label: "peak gearbox torque, N·m".to_string(),
                series: variants
                    .iter()
                    .map(|v| XySeries {
                        label: v.clone(),
                        points: points
                            .iter()
                            .filter(|p| &p.variant == v)
                            .map(|p| (p.speed, p.gearbox_nm))
                            .collect(),
                        line: false,
                    })
                    .collect(),
                hlines: rating
                    .map(|y| HLine {
                        y,
                        label: format!("intermittent rating {y:.2} N·m"),
                    })
                    .into_iter()
                    .collect(),
            })?,
        });
    }
    Ok(Envelope {
        sweep: sweep.sweep.name.clone(),
        pose_parameter: pose_param.clone(),
        rows,
        plots,
    })
}

impl Envelope {
    /// The report as Markdown, plots linked.
    pub fn to_markdown(&self) -> String {
        let mut out = format!(
            "# Safety envelope: {}\n\nLargest impact speed whose peak contact force stays within \
             the ISO/TS 15066 permissible force (transient for a free body region, quasi-static \
             for a clamped one), per region, pose and actuator, next to the standard's closed \
             form v_max = F_max/√(μ·k), μ = (1/m_H + 1/m_R)⁻¹ for a free region and μ = m_R \
             for a clamped one, with m_R the sweep file's `robot_effective_mass_kg`.\n\n\
             ≥: every speed tried was within the limit; <: none was (for the head, ISO/TS 15066 \
             permits no transient contact). \"gearbox / rating within\": the largest peak gearbox \
             torque over its intermittent rating among the runs within the limit.\n\n\
             | region | pose | variant | runs | envelope speed (m/s) | closed form v_max (m/s) | \
             sim / closed form | limit (N) | gearbox / rating within |\n\
             |---|---|---|---|---|---|---|---|---|\n",
            self.sweep
        );
        if let Some(p) = &self.pose_parameter {
            out.insert_str(
                out.find("| region |").unwrap_or(out.len()),
                &format!(
                    "\"pose\": the value of the sweep parameter `{p}` (for a body kind: \
                     `effective_mass` = free, `fixed` = clamped).\n\n"
                ),
            );
        }
        for r in &self.rows {
            let speed = match r.bound {
                Bound::Crossing => format!("{:.3}", r.speed_m_s),
                Bound::AtLeast => format!("≥ {:.3}", r.speed_m_s),
                Bound::Below => format!("< {:.3}", r.speed_m_s),
            };
            let prefix = match r.bound {
                Bound::Crossing => "",
                Bound::AtLeast => "≥ ",
                Bound::Below => "< ",
            };
            let (cf, ratio) = match r.closed_form_m_s {
                Some(v) => (format!("{v:.3}"), format!("{prefix}{:.3}", r.speed_m_s / v)),
                None => ("—".to_string(), "—".to_string()),
            };
            let limit = if r.limit_n.is_finite() {
                format!("{}", r.limit_n)
            } else {
                "none permitted".to_string()
            };
            out.push_str(&format!(
                "| {} | {} | {} | {} | {speed} | {cf} | {ratio} | {limit} | {:.2} |\n",
                r.region, r.pose, r.variant, r.runs, r.gearbox_ratio_within
            ));
        }
        out.push('\n');
        for p in &self.plots {
            out.push_str(&format!("![{0}]({0})\n", p.file_name));
        }
        out
    }
}
