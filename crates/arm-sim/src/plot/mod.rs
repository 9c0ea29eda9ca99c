//! SVG plots: Bode plots of transfer functions and impedances, heat maps of a scalar over the
//! complex impedance plane (the performance-limit maps of chapter 4), and time series of runs.
//!
//! Plots render to an in-memory SVG string, so a caller can build every plot first and write files
//! only once all of them succeeded (see [`crate::output::write_file_atomically`]).

pub mod bode;
pub mod heatmap;
pub mod scatter;
pub mod timeseries;

pub use bode::{render_bode, BodePlot, BodeSeries, LegendCorner};
pub use heatmap::{render_heatmap, HeatMap, Marker};
pub use scatter::{render_xy, HLine, XyPlot, XySeries};
pub use timeseries::{render_timeseries, Panel, TimePlot, TimeSeries};

/// Draws the chart's legend at `position` on a light box, its labels in `font_px` (plotters'
/// default size when `None`).
pub(crate) fn draw_legend<'a, DB, CT>(
    chart: &mut plotters::chart::ChartContext<'a, DB, CT>,
    position: plotters::chart::SeriesLabelPosition,
    font_px: Option<u32>,
    title: &str,
) -> Result<(), PlotError>
where
    DB: plotters::prelude::DrawingBackend + 'a,
    CT: plotters::coord::CoordTranslate,
{
    use plotters::style::{Color, BLACK, WHITE};
    let mut legend = chart.configure_series_labels();
    if let Some(px) = font_px {
        legend.label_font(("sans-serif", px));
    }
    legend
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| PlotError::draw(title, e))
}

/// Why a plot could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlotError {
    /// The data handed to the plot cannot be drawn (empty, mismatched lengths, no finite point).
    #[error("cannot plot `{plot}`: {reason}")]
    InvalidData {
        /// Title of the plot.
        plot: String,
        /// What was wrong with the data.
        reason: String,
    },
    /// The drawing library failed.
    #[error("drawing `{plot}` failed: {message}")]
    Draw {
        /// Title of the plot.
        plot: String,
        /// The library's message.
        message: String,
    },
}

impl PlotError {
    /// Wraps a plotters error for the plot titled `plot`.
    pub(crate) fn draw(plot: &str, e: impl std::fmt::Display) -> Self {
        PlotError::Draw {
            plot: plot.to_string(),
            message: e.to_string(),
        }
    }

    /// Bad data for the plot titled `plot`.
    pub(crate) fn invalid(plot: &str, reason: impl Into<String>) -> Self {
        PlotError::InvalidData {
            plot: plot.to_string(),
            reason: reason.into(),
        }
    }
}

/// Colours for successive series: dark enough on white, distinguishable in grey print.
pub(crate) const SERIES_COLOURS: [plotters::style::RGBColor; 6] = [
    plotters::style::RGBColor(31, 119, 180),
    plotters::style::RGBColor(214, 39, 40),
    plotters::style::RGBColor(44, 160, 44),
    plotters::style::RGBColor(148, 103, 189),
    plotters::style::RGBColor(255, 127, 14),
    plotters::style::RGBColor(23, 190, 207),
];

/// Lowest and highest finite values of `values`, or `None` if there is none.
pub(crate) fn finite_range(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// Widens `(lo, hi)` by `fraction` of its span each side, and to a unit span if it is empty, so a
/// flat curve still gets a drawable axis.
pub(crate) fn pad_range((lo, hi): (f64, f64), fraction: f64) -> (f64, f64) {
    let span = hi - lo;
    if span <= f64::EPSILON * hi.abs().max(1.0) {
        (lo - 0.5, hi + 0.5)
    } else {
        (lo - fraction * span, hi + fraction * span)
    }
}
