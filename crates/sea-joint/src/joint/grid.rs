//! The joint's sub-step grid: where inside a controller period the sub-steps end.
//!
//! Each controller period `P` is cut into `n = ⌈P / max_substep_s⌉` equal cells of
//! `h = P / n`, counted from the period's tick. A sub-step normally is one whole cell, so its
//! length is the constant `h` — not a difference of two absolute times, whose last bits would
//! wobble with the clock's size — and the coefficients that depend on it (the winding's and the
//! filters' exponentials, the spring's rotation) are computed once per joint. An engine step
//! that ends inside a cell, or a delayed output that lands inside one, splits that cell in two;
//! only those pieces pay for their coefficients.

use crate::params::ActuatorParams;

/// The cells of one controller period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SubstepGrid {
    /// Cells per period.
    pub cells: u32,
    /// One cell's length, s.
    pub h: f64,
    /// `1 / h`, 1/s.
    inv_h: f64,
    /// `cells` as a float.
    cells_f64: f64,
}

impl SubstepGrid {
    /// The grid of `p`'s controller period and sub-step bound.
    pub(crate) fn new(p: &ActuatorParams) -> Self {
        let period = p.controller.period_s();
        // The tolerance keeps a bound that divides the period exactly (1 ms / 0.25 ms) from
        // being rounded up to one cell more by the division's last bit.
        let cells = (period / p.integrator.max_substep_s * (1.0 - 1e-12))
            .ceil()
            .max(1.0);
        // Both parameters are validated (rates ≥ 1 Hz, sub-steps ≥ 0.1 µs): at most 1e7 cells.
        let cells = cells as u32;
        let h = period / f64::from(cells);
        Self {
            cells,
            h,
            inv_h: 1.0 / h,
            cells_f64: f64::from(cells),
        }
    }

    /// Where the cell holding time `offset_s` after the last tick ends, as an offset from that
    /// tick (s), and whether `offset_s` is that cell's start (within `eps`, s). The last cell
    /// ends at `period` itself, which the caller gives so the grid lands on the next tick.
    pub(crate) fn cell_end(&self, offset_s: f64, period: f64, eps: f64) -> (f64, bool) {
        // `r` lies in [0, cells] (the clock never runs behind the last tick), so the casts
        // round and floor it exactly without the libm calls of `f64::round` and `floor`. The
        // product's rounding cannot move the floor: off the grid, `offset_s` is more than `eps`
        // from every cell boundary.
        let r = (offset_s * self.inv_h).max(0.0);
        let nearest = (r + 0.5) as i64 as f64;
        let on_grid = (offset_s - nearest * self.h).abs() <= eps;
        let next = if on_grid { nearest } else { r as i64 as f64 } + 1.0;
        let end = if next >= self.cells_f64 {
            period
        } else {
            next * self.h
        };
        (end, on_grid)
    }
}

#[cfg(test)]
mod tests {
    use super::SubstepGrid;
    use crate::preset::williamson1995;

    #[test]
    fn the_preset_cuts_its_millisecond_into_four_quarter_milliseconds() {
        let g = SubstepGrid::new(&williamson1995());
        assert_eq!(g.cells, 4);
        assert_eq!(g.h, 1e-3 / 4.0);
        assert_eq!(g.cell_end(0.0, 1e-3, 1e-9), (2.5e-4, true));
        assert_eq!(g.cell_end(2.5e-4 - 1e-12, 1e-3, 1e-9), (5e-4, true));
        assert_eq!(g.cell_end(3e-4, 1e-3, 1e-9), (5e-4, false));
        assert_eq!(g.cell_end(7.5e-4, 1e-3, 1e-9), (1e-3, true));
    }

    #[test]
    fn a_bound_longer_than_the_period_gives_one_cell() {
        let mut p = williamson1995();
        p.integrator.max_substep_s = 0.5;
        let g = SubstepGrid::new(&p);
        assert_eq!((g.cells, g.h), (1, 1e-3));
        assert_eq!(g.inv_h, 1e3);
        p.integrator.max_substep_s = 3e-4;
        assert_eq!(SubstepGrid::new(&p).cells, 4);
    }
}
