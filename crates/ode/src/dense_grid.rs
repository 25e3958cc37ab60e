//! Output on a uniform time grid from the dense output.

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
    /// A grid from `t0` to `t_end` (inclusive, to round-off) with spacing `dt > 0`.
    pub fn new(t0: f64, dt: f64, t_end: f64) -> Self {
        Self {
            t0,
            dt,
            t_end,
            next: 0,
        }
    }

    /// Next grid time not yet handed out, if it is `<= t` (and within the grid).
    pub fn next_up_to(&mut self, t: f64) -> Option<f64> {
        let tg = self.t0 + self.next as f64 * self.dt;
        let slack = 1e-9 * self.dt;
        if tg <= t + slack && tg <= self.t_end + slack {
            self.next += 1;
            Some(tg)
        } else {
            None
        }
    }

    /// Number of grid points handed out so far.
    pub fn emitted(&self) -> u64 {
        self.next
    }
}
