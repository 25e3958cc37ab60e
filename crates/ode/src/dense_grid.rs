//! Output on a uniform time grid from the dense output.

use crate::OdeError;

/// The points `t0 + i * dt` of a uniform grid, handed out as the integration passes them.
///
/// Grid times are computed as `t0 + i * dt` (never by accumulation), so that a long run keeps
/// its grid exact to round-off.
#[derive(Debug, Clone)]
pub struct UniformGrid {
    t0: f64,
    dt: f64,
    t_end: f64,
    next: u64,
}

impl UniformGrid {
    /// A grid from `t0` to `t_end` (inclusive, to round-off) with spacing `dt > 0`; finite
    /// bounds with `t_end >= t0` and a finite `dt > 0`, or [`OdeError::InvalidOption`].
    pub fn new(t0: f64, dt: f64, t_end: f64) -> Result<Self, OdeError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(OdeError::InvalidOption {
                field: "dt",
                value: dt.to_string(),
                allowed: "a finite grid spacing > 0",
            });
        }
        if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
            return Err(OdeError::InvalidOption {
                field: "t_end",
                value: format!("t0 = {t0}, t_end = {t_end}"),
                allowed: "finite bounds with t_end >= t0",
            });
        }
        Ok(Self {
            t0,
            dt,
            t_end,
            next: 0,
        })
    }

    /// Next grid time not yet handed out, if it is `<= t` (and within the grid).
    pub fn next_up_to(&mut self, t: f64) -> Option<f64> {
        let tg = self.t0 + self.next as f64 * self.dt;
        // Round-off of t0 + i dt only: a grid time never lies beyond `t` by more than the
        // dense output's own slack, so it is always inside the step just taken.
        let slack = |other: f64| 8.0 * f64::EPSILON * tg.abs().max(other.abs());
        if tg <= t + slack(t) && tg <= self.t_end + slack(self.t_end) {
            self.next += 1;
            Some(tg)
        } else {
            None
        }
    }

    /// The next grid time not yet handed out, or `f64::INFINITY` past the end of the grid.
    pub fn peek(&self) -> f64 {
        let tg = self.t0 + self.next as f64 * self.dt;
        let slack = 8.0 * f64::EPSILON * tg.abs().max(self.t_end.abs());
        if tg <= self.t_end + slack {
            tg
        } else {
            f64::INFINITY
        }
    }

    /// Number of grid points handed out so far.
    pub fn emitted(&self) -> u64 {
        self.next
    }
}
