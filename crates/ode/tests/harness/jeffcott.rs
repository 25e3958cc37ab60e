//! A damped Jeffcott rotor at constant speed with a stiff piecewise-linear rub contact: the
//! integrator test and benchmark problem closest to rotorsim's use.
#![allow(dead_code)]

use ode::{Direction, Integrator, Method, OdeError, OdeSystem, Options, StepOutcome, UniformGrid};

/// Disk of mass `mass` on a shaft of stiffness `k`, spinning at `speed` with unbalance
/// `unbalance` (kg m), inside a stator of radial clearance `clearance` and stiffness `k_contact`
/// with Coulomb friction `friction` (sliding forward). `in_contact` is the caller's mode.
pub struct Jeffcott {
    pub mass: f64,
    pub k: f64,
    pub c: f64,
    pub unbalance: f64,
    pub speed: f64,
    pub clearance: f64,
    pub k_contact: f64,
    pub friction: f64,
    pub in_contact: bool,
}

impl Jeffcott {
    /// The benchmark case: 16.47 kg, 5e5 N/m, damping ratio 0.0175, 1.5e-5 kg m at 174.2 rad/s,
    /// clearance 2.6e-5 m, contact stiffness 5e8 N/m, friction 0.2.
    pub fn benchmark() -> Self {
        let (mass, k) = (16.47, 5e5);
        Self {
            mass,
            k,
            c: 2.0 * 0.0175 * (k * mass).sqrt(),
            unbalance: 1.5e-5,
            speed: 174.2,
            clearance: 2.6e-5,
            k_contact: 5e8,
            friction: 0.2,
            in_contact: false,
        }
    }

    /// Initial state: centred, with a lateral kick of 0.004 m/s so that it impacts (14 contacts
    /// in 2 s). Kicks of 0.006 m/s and more throw it into friction-driven backward whirl in
    /// sustained contact (dry whip) within 0.1 s, at any tolerance: the forward-sliding friction
    /// law feeds that whirl.
    pub fn kicked_start() -> [f64; 4] {
        [0.0, 0.0, 0.004, 0.0]
    }
}

impl OdeSystem for Jeffcott {
    fn dimension(&self) -> usize {
        4
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        let (x, yy, vx, vy) = (y[0], y[1], y[2], y[3]);
        let phase = self.speed * t;
        let f_unb = self.unbalance * self.speed * self.speed;
        let mut fx = f_unb * phase.cos() - self.k * x - self.c * vx;
        let mut fy = f_unb * phase.sin() - self.k * yy - self.c * vy;
        if self.in_contact {
            let r = x.hypot(yy);
            let s = self.k_contact * (r - self.clearance) / r;
            fx += s * (-x + self.friction * yy);
            fy += s * (-self.friction * x - yy);
        }
        d[0] = vx;
        d[1] = vy;
        d[2] = fx / self.mass;
        d[3] = fy / self.mass;
    }
    fn event_count(&self) -> usize {
        1
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0].hypot(y[1]) - self.clearance;
    }
}

/// Result of a run: final state, contact onsets, grid samples of the radius, statistics.
pub struct JeffcottRun {
    pub y: Vec<f64>,
    pub onsets: Vec<f64>,
    pub radius_on_grid: Vec<f64>,
    pub stats: ode::Stats,
}

/// Runs to `t_end`, switching the contact mode at every located onset and release and
/// recording the radius every `dt_out`.
pub fn run(
    sys: &mut Jeffcott,
    method: Method,
    opts: Options,
    t_end: f64,
    dt_out: f64,
) -> Result<JeffcottRun, OdeError> {
    sys.in_contact = false;
    let y0 = Jeffcott::kicked_start();
    let mut integ = Integrator::new(&*sys, method, opts, 0.0, &y0)?;
    let mut grid = UniformGrid::new(0.0, dt_out, t_end)?;
    let mut onsets = Vec::new();
    let mut radius = Vec::with_capacity((t_end / dt_out) as usize + 2);
    let mut buf = [0.0; 4];
    loop {
        let outcome = integ.step(&*sys, t_end)?;
        while let Some(tg) = grid.next_up_to(integ.t()) {
            integ.dense(tg, &mut buf).expect("inside the step");
            radius.push(buf[0].hypot(buf[1]));
        }
        match outcome {
            StepOutcome::Event(e) => {
                sys.in_contact = e.direction == Direction::Rising;
                if sys.in_contact {
                    onsets.push(e.t);
                }
                buf.copy_from_slice(integ.y());
                integ.restart(&*sys, e.t, &buf);
            }
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => break,
        }
    }
    Ok(JeffcottRun {
        y: integ.y().to_vec(),
        onsets,
        radius_on_grid: radius,
        stats: integ.stats(),
    })
}
