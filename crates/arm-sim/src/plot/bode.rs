//! Bode plots: magnitude in dB and phase in degrees against frequency on a log axis, with one
//! labelled curve per series (e.g. open loop, closed loop, closed loop sampled).

use super::{finite_range, pad_range, PlotError, SERIES_COLOURS};
use num_complex::Complex64;
use plotters::prelude::*;

/// Size of a Bode plot, pixels.
const SIZE_PX: (u32, u32) = (900, 720);
/// Magnitudes more than this far below the largest are clipped, dB: a zero of the response (the
/// impedance is 0 at ω → 0) would otherwise squash every curve into a thin band.
const MAX_DB_SPAN: f64 = 120.0;

/// One curve of a Bode plot.
#[derive(Debug, Clone, PartialEq)]
pub struct BodeSeries {
    /// Legend text.
    pub label: String,
    /// Frequencies, rad/s, positive and increasing.
    pub frequencies_rad_s: Vec<f64>,
    /// The complex response at each frequency.
    pub response: Vec<Complex64>,
}

/// A Bode plot of several series sharing axes.
#[derive(Debug, Clone, PartialEq)]
pub struct BodePlot {
    /// Title over the magnitude panel.
    pub title: String,
    /// What the magnitude is, with its unit before the dB conversion, e.g. `|T_l/T_m|` or
    /// `|Z| re 1 N·m/rad`.
    pub magnitude_label: String,
    /// The curves.
    pub series: Vec<BodeSeries>,
    /// Where the legend goes on the magnitude panel: choose a corner the curves leave empty.
    pub legend: LegendCorner,
}

/// A corner of a panel, for the legend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendCorner {
    /// Top left.
    UpperLeft,
    /// Top right.
    UpperRight,
    /// Bottom left (clear for responses that fall with frequency).
    #[default]
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

impl LegendCorner {
    fn position(self) -> SeriesLabelPosition {
        match self {
            LegendCorner::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendCorner::UpperRight => SeriesLabelPosition::UpperRight,
            LegendCorner::LowerLeft => SeriesLabelPosition::LowerLeft,
            LegendCorner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
}

/// Unwrapped phase of `response`, degrees: successive points differ by less than 180°, so a curve
/// that passes −180° keeps going instead of jumping to +180°.
pub fn unwrapped_phase_deg(response: &[Complex64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(response.len());
    let mut last: Option<f64> = None;
    for z in response {
        let raw = z.arg().to_degrees();
        let phase = match last {
            Some(prev) if raw.is_finite() => raw + 360.0 * ((prev - raw) / 360.0).round(),
            _ => raw,
        };
        if phase.is_finite() {
            last = Some(phase);
        }
        out.push(phase);
    }
    out
}

/// Splits `(x, y)` points into runs of finite points, so that a non-finite value breaks the curve
/// rather than drawing a line to nowhere.
fn finite_runs(points: impl Iterator<Item = (f64, f64)>) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            if let Some(run) = runs.last_mut() {
                run.push((x, y));
            }
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// Renders `plot` to an SVG document.
pub fn render_bode(plot: &BodePlot) -> Result<String, PlotError> {
    let title = plot.title.as_str();
    if plot.series.is_empty() {
        return Err(PlotError::invalid(title, "no series"));
    }
    let mut curves = Vec::with_capacity(plot.series.len());
    for s in &plot.series {
        if s.frequencies_rad_s.len() != s.response.len() {
            return Err(PlotError::invalid(
                title,
                format!(
                    "series `{}` has {} frequencies but {} response values",
                    s.label,
                    s.frequencies_rad_s.len(),
                    s.response.len()
                ),
            ));
        }
        if let Some(w) = s
            .frequencies_rad_s
            .iter()
            .find(|w| !(w.is_finite() && **w > 0.0))
        {
            return Err(PlotError::invalid(
                title,
                format!(
                    "series `{}` has frequency {w} rad/s; a log axis needs finite frequencies > 0",
                    s.label
                ),
            ));
        }
        let db: Vec<f64> = s.response.iter().map(|z| 20.0 * z.norm().log10()).collect();
        curves.push((s, db, unwrapped_phase_deg(&s.response)));
    }

    let (w_lo, w_hi) = finite_range(plot.series.iter().flat_map(|s| s.frequencies_rad_s.clone()))
        .ok_or_else(|| PlotError::invalid(title, "no frequencies"))?;
    let (w_lo, w_hi) = if w_hi > w_lo {
        (w_lo, w_hi)
    } else {
        (w_lo / 2.0, w_hi * 2.0)
    };
    let (_, db_top) = finite_range(curves.iter().flat_map(|(_, db, _)| db.iter().copied()))
        .ok_or_else(|| PlotError::invalid(title, "no finite magnitude"))?;
    let db_floor = db_top - MAX_DB_SPAN;
    let (db_lo, db_hi) = finite_range(
        curves
            .iter()
            .flat_map(|(_, db, _)| db.iter().copied())
            .filter(|v| *v >= db_floor),
    )
    .map(|r| pad_range(r, 0.05))
    .ok_or_else(|| PlotError::invalid(title, "no finite magnitude"))?;
    let (ph_lo, ph_hi) = finite_range(curves.iter().flat_map(|(_, _, ph)| ph.iter().copied()))
        .map(|r| pad_range(r, 0.05))
        .ok_or_else(|| PlotError::invalid(title, "no finite phase"))?;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area();
        root.fill(&WHITE).map_err(|e| PlotError::draw(title, e))?;
        let (upper, lower) = root.split_vertically(SIZE_PX.1 / 2);

        let mut mag = ChartBuilder::on(&upper)
            .caption(title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(64)
            .build_cartesian_2d((w_lo..w_hi).log_scale(), db_lo..db_hi)
            .map_err(|e| PlotError::draw(title, e))?;
        mag.configure_mesh()
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .x_desc("frequency ω (rad/s)")
            .y_desc(format!("{} (dB)", plot.magnitude_label))
            .draw()
            .map_err(|e| PlotError::draw(title, e))?;

        let mut phase = ChartBuilder::on(&lower)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(64)
            .build_cartesian_2d((w_lo..w_hi).log_scale(), ph_lo..ph_hi)
            .map_err(|e| PlotError::draw(title, e))?;
        phase
            .configure_mesh()
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .x_desc("frequency ω (rad/s)")
            .y_desc("phase (deg)")
            .draw()
            .map_err(|e| PlotError::draw(title, e))?;

        for (i, (s, db, ph)) in curves.iter().enumerate() {
            let colour = SERIES_COLOURS[i % SERIES_COLOURS.len()];
            let style = colour.stroke_width(2);
            let mag_runs = finite_runs(
                s.frequencies_rad_s
                    .iter()
                    .zip(db)
                    .map(|(w, d)| (*w, if *d < db_floor { f64::NAN } else { *d })),
            );
            mag.draw_series(mag_runs.into_iter().map(|run| PathElement::new(run, style)))
                .map_err(|e| PlotError::draw(title, e))?
                .label(s.label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
            let ph_runs = finite_runs(s.frequencies_rad_s.iter().copied().zip(ph.iter().copied()));
            phase
                .draw_series(ph_runs.into_iter().map(|run| PathElement::new(run, style)))
                .map_err(|e| PlotError::draw(title, e))?;
        }
        super::draw_legend(&mut mag, plot.legend.position(), Some(14), title)?;
        root.present().map_err(|e| PlotError::draw(title, e))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_unwraps_through_minus_180() {
        let pts = [-170.0_f64, -179.0, -181.0, -200.0]
            .map(|d| Complex64::from_polar(1.0, d.to_radians()));
        let ph = unwrapped_phase_deg(&pts);
        for (got, want) in ph.iter().zip([-170.0, -179.0, -181.0, -200.0]) {
            assert!((got - want).abs() < 1e-9, "{ph:?}");
        }
    }

    #[test]
    fn renders_two_series() {
        let w: Vec<f64> = (0..50).map(|i| 10f64.powf(i as f64 / 10.0)).collect();
        let lowpass = |a: f64| -> Vec<Complex64> {
            w.iter()
                .map(|w| Complex64::new(a * a, 0.0) / (Complex64::new(a * a - w * w, 0.2 * a * w)))
                .collect()
        };
        let svg = render_bode(&BodePlot {
            title: "test".into(),
            magnitude_label: "|G|".into(),
            series: vec![
                BodeSeries {
                    label: "a".into(),
                    frequencies_rad_s: w.clone(),
                    response: lowpass(10.0),
                },
                BodeSeries {
                    label: "b".into(),
                    frequencies_rad_s: w.clone(),
                    response: lowpass(30.0),
                },
            ],
            legend: LegendCorner::default(),
        })
        .expect("renders");
        assert!(svg.starts_with("<svg") && svg.contains("phase (deg)"));
    }

    #[test]
    fn mismatched_lengths_are_an_error() {
        let r = render_bode(&BodePlot {
            title: "t".into(),
            magnitude_label: "|G|".into(),
            series: vec![BodeSeries {
                label: "a".into(),
                frequencies_rad_s: vec![1.0, 2.0],
                response: vec![Complex64::new(1.0, 0.0)],
            }],
            legend: LegendCorner::default(),
        });
        assert!(matches!(r, Err(PlotError::InvalidData { .. })));
    }
}
