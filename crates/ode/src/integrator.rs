//! The stepping loop: internal steps, event location on the dense output, restarts.

use crate::events::{crossing, illinois, Direction};
use crate::methods::{AnyMethod, StepMethod};
use crate::{Method, OdeError, OdeSystem, Options, Stats};

/// A located sign change of switching function `index`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// Event time (the first time resolved past the sign change, to the event tolerance).
    pub t: f64,
    /// Which switching function changed sign.
    pub index: usize,
    /// Direction of the change.
    pub direction: Direction,
}

/// Why [`Integrator::step`] returned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// An internal step was accepted; the integrator is at its end time.
    Step {
        /// End time of the step.
        t: f64,
    },
    /// An event was located; the integrator is at the event time, inside the current step.
    /// Call [`Integrator::step`] to go on, or [`Integrator::restart`] after changing the system.
    Event(Event),
    /// The requested stop time was reached exactly.
    Stopped {
        /// The stop time.
        t: f64,
    },
}

/// An integrator for one system, advanced by the caller one step at a time.
pub struct Integrator {
    method: AnyMethod,
    opts: Options,
    stats: Stats,
    n_events: usize,
    /// Current time: the end of the step, or an event inside it.
    t: f64,
    y: Vec<f64>,
    /// Switching functions at the current time.
    g: Vec<f64>,
    g_trial: Vec<f64>,
    /// Sample times and switching values of the step being scanned (reused buffers).
    sample_t: Vec<f64>,
    sample_g: Vec<f64>,
    /// The states at the interior sample times, one block of `n` per sample (only the
    /// components the switching functions read are written).
    sample_y: Vec<f64>,
    /// The screening's coarse interpolant at the same samples.
    sample_y_coarse: Vec<f64>,
    /// Whether the current step still has unscanned time after `t`.
    window_open: bool,
    y_tmp: Vec<f64>,
    /// The next time the caller will ask for dense output ([`Integrator::set_next_output_time`]);
    /// `-inf`: every step.
    next_output: f64,
    /// Screening: the largest gap, per switching function, between the screening and the
    /// coarse interpolant over the samples.
    screen_margin: Vec<f64>,
    screen_which: Vec<usize>,
    /// The gap at each sample, then the bound by which each sample may move.
    screen_gap: Vec<f64>,
}

/// Headroom of the screening bound over the coarse interpolant's error estimate.
const SCREEN_SAFETY: f64 = 4.0;

impl Integrator {
    /// Starts `method` on `sys` from `y0` at `t0`.
    pub fn new<S: OdeSystem + ?Sized>(
        sys: &S,
        method: Method,
        opts: Options,
        t0: f64,
        y0: &[f64],
    ) -> Result<Self, OdeError> {
        let n = sys.dimension();
        opts.validate(n, method)?;
        if y0.len() != n {
            return Err(OdeError::InvalidOption {
                field: "y0",
                value: format!("{} components", y0.len()),
                allowed: "one value per state component",
            });
        }
        if !t0.is_finite() || y0.iter().any(|v| !v.is_finite()) {
            return Err(OdeError::InvalidOption {
                field: "y0",
                value: format!("t0 = {t0}, y0 = {y0:?}"),
                allowed: "finite initial time and state",
            });
        }
        let m = sys.event_count();
        let opts_samples = opts.event_samples;
        let mut me = Self {
            method: AnyMethod::new(method, n),
            opts,
            stats: Stats::default(),
            n_events: m,
            t: t0,
            y: y0.to_vec(),
            g: vec![0.0; m],
            g_trial: vec![0.0; m],
            sample_t: Vec::with_capacity(opts_samples + 3),
            sample_g: Vec::with_capacity((opts_samples + 3) * m),
            sample_y: Vec::with_capacity((opts_samples + 1) * n),
            sample_y_coarse: Vec::with_capacity((opts_samples + 1) * n),
            window_open: false,
            y_tmp: vec![0.0; n],
            next_output: f64::NEG_INFINITY,
            screen_margin: vec![0.0; m],
            screen_which: Vec::with_capacity(n),
            screen_gap: Vec::with_capacity((opts_samples + 3) * m),
        };
        me.method.reset(sys, t0, y0, &me.opts, &mut me.stats);
        sys.switching(t0, y0, &mut me.g);
        Ok(me)
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Switching-function values at the current time.
    pub fn switching_values(&self) -> &[f64] {
        &self.g
    }

    /// Time span of the dense output now available: the last accepted step.
    pub fn window(&self) -> (f64, f64) {
        self.method.window()
    }

    /// Dense output at `t` within [`Integrator::window`] (to round-off), written into `out`.
    /// Outside it the interpolant would extrapolate: [`OdeError::OutsideWindow`]. In a step that
    /// ends before the time announced by [`Integrator::set_next_output_time`] the dense output
    /// may not be formed: [`OdeError::DenseNotFormed`].
    pub fn dense(&self, t: f64, out: &mut [f64]) -> Result<(), OdeError> {
        let (start, end) = self.method.window();
        let slack = 16.0 * f64::EPSILON * start.abs().max(end.abs());
        if !(t >= start - slack && t <= end + slack) {
            return Err(OdeError::OutsideWindow { t, start, end });
        }
        if !self.method.dense_ready() {
            return Err(OdeError::DenseNotFormed {
                t,
                start,
                end,
                promised: self.next_output,
            });
        }
        self.method.interpolate(t, out);
        Ok(())
    }

    /// Announces the next time at which the caller will ask for dense output
    /// ([`Integrator::dense`]); `f64::INFINITY` if it never will. Until it is called, every step
    /// forms its dense output. Once it is, a DOP853 step that ends before `t` (to round-off)
    /// forms its dense output (three more right-hand-side calls and the interpolant's
    /// coefficients) only if a switching function may change sign in it: each is screened first
    /// on a cheap interpolant (the quintic Hermite through the ends of this step and the one
    /// before; the first step after a start or restart is always searched) with an estimated
    /// bound of its distance from the dense output, and only a step where some function comes
    /// within that bound of zero, or changes sign, is searched on the dense output. The events
    /// found are the same as without the announcement as long as the bound holds. Other methods
    /// form their dense output with every step anyway.
    pub fn set_next_output_time(&mut self, t: f64) {
        self.next_output = t;
        self.method.set_deferred_dense(true);
    }

    /// Step statistics so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The options in force.
    pub fn options(&self) -> &Options {
        &self.opts
    }

    /// Restarts from state `y` at time `t`, typically the located state of an event after the
    /// caller changed its system. One-step methods keep their step size; the Adams method
    /// rebuilds its history.
    pub fn restart<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, y: &[f64]) {
        self.t = t;
        self.y.copy_from_slice(y);
        self.method.reset(sys, t, y, &self.opts, &mut self.stats);
        sys.switching(t, y, &mut self.g);
        self.window_open = false;
        self.stats.restarts += 1;
    }

    /// Advances to the next accepted step end, located event or `t_stop`, whichever comes
    /// first, and says which. After an event the step it lies in is already taken, so
    /// `t_stop` must not fall inside it ([`OdeError::StopInsideStep`]); restart first to stop
    /// earlier.
    pub fn step<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_stop: f64,
    ) -> Result<StepOutcome, OdeError> {
        if self.window_open {
            let step_end = self.method.window().1;
            if t_stop < step_end {
                return Err(OdeError::StopInsideStep { t_stop, step_end });
            }
        } else {
            if self.t >= t_stop {
                return Ok(StepOutcome::Stopped { t: self.t });
            }
            self.method
                .advance(sys, t_stop, &self.opts, &mut self.stats)?;
            if self.method.dense_ready() || self.dense_needed(sys) {
                // On failure the method is back at the step's start, with no window open.
                self.method.form_dense(sys, &mut self.stats)?;
                self.stats.dense_formed += 1;
            }
            self.window_open = true;
        }
        let (t0, t1) = self.method.window();
        if self.n_events > 0 && self.method.dense_ready() {
            if let Some(event) = self.scan_events(sys, t1 - t0) {
                self.stats.events += 1;
                return Ok(StepOutcome::Event(event));
            }
        }
        self.window_open = false;
        self.t = t1;
        self.y.copy_from_slice(self.method.state());
        if self.n_events > 0 {
            sys.switching(self.t, &self.y, &mut self.g);
        }
        Ok(if t1 >= t_stop {
            StepOutcome::Stopped { t: t1 }
        } else {
            StepOutcome::Step { t: t1 }
        })
    }

    /// Whether the step just taken, whose dense output is deferred, needs it: it holds the next
    /// output time, or a switching function may change sign in it (see
    /// [`Integrator::set_next_output_time`]).
    fn dense_needed<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> bool {
        let (t0, t1) = self.method.window();
        let slack = 16.0 * f64::EPSILON * t0.abs().max(t1.abs());
        if self.next_output <= t1 + slack {
            return true;
        }
        self.n_events > 0 && self.screen_events(sys)
    }

    /// The event search's sample times in the step (t, t1], shared by the screening and the
    /// search so that both look at the same points: t, t + delta, m - 1 interior points,
    /// t1 - delta and t1, with delta = 1e-3 of a sample spacing.
    fn fill_sample_times(&mut self, t1: f64, m: usize) {
        let span = t1 - self.t;
        let delta = 1e-3 * span / m as f64;
        self.sample_t.clear();
        self.sample_t.push(self.t);
        self.sample_t.push(self.t + delta);
        for j in 1..m {
            self.sample_t.push(self.t + span * j as f64 / m as f64);
        }
        self.sample_t.push(t1 - delta);
        self.sample_t.push(t1);
    }
    /// The screening of [`Integrator::set_next_output_time`]: samples every switching function
    /// at the times [`Integrator::scan_events`] uses, on the screening interpolant (DOP853: the
    /// quintic Hermite through the last two steps' end values and slopes), and says whether the
    /// search on the dense output could find anything. The bound `M` of a function's distance
    /// between the two at a sample is [`SCREEN_SAFETY`] times the difference there between the
    /// function on the screening interpolant and on the cubic Hermite of the step alone (the
    /// error estimate of the lower order, as an embedded pair's), or the largest such
    /// difference shaped to the sample's place in the step, if larger. The search cannot
    /// find a sign change if all samples have one sign and lie farther than `M` from zero; it
    /// cannot start a hidden-crossing search if no sample could be nearer zero than both
    /// neighbours after moving each by up to `M`.
    fn screen_events<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> bool {
        let (_, t1) = self.method.window();
        let m = self.opts.event_samples;
        let ne = self.n_events;
        let span = t1 - self.t;
        if span <= 0.0 {
            return false;
        }
        let mut which = std::mem::take(&mut self.screen_which);
        which.clear();
        match sys.switching_reads() {
            Some(w) => which.extend_from_slice(w),
            None => which.extend(0..self.y.len()),
        }
        let prepared = self.method.screen_prepare(&which);
        if !prepared {
            self.screen_which = which;
            return true;
        }
        self.fill_sample_times(t1, m);
        let count = self.sample_t.len();
        self.sample_g.resize(count * ne, 0.0);
        self.sample_g[..ne].copy_from_slice(&self.g);
        self.screen_margin.iter_mut().for_each(|v| *v = 0.0);
        self.screen_gap.clear();
        self.screen_gap.resize(count * ne, 0.0);
        // Both interpolants at every interior sample in one pass, then the functions.
        let n = self.y.len();
        let interior = count - 2;
        self.sample_y.resize(interior * n, 0.0);
        self.sample_y_coarse.resize(interior * n, 0.0);
        self.method.screen_interpolate_samples(
            &self.sample_t[1..count - 1],
            &which,
            &mut self.sample_y,
            &mut self.sample_y_coarse,
        );
        for k in 1..count {
            let tk = self.sample_t[k];
            let gk = &mut self.sample_g[k * ne..(k + 1) * ne];
            if k == count - 1 {
                sys.switching(tk, self.method.state(), gk);
            } else {
                let block = (k - 1) * n..k * n;
                sys.switching(tk, &self.sample_y[block.clone()], gk);
                sys.switching(tk, &self.sample_y_coarse[block], &mut self.g_trial);
                let gaps = &mut self.screen_gap[k * ne..(k + 1) * ne];
                let coarse = &self.g_trial[..ne];
                let margin = &mut self.screen_margin[..ne];
                for i in 0..ne {
                    // A NaN gap forms the dense output.
                    let gap = (gk[i] - coarse[i]).abs();
                    let gap = if gap.is_nan() { f64::INFINITY } else { gap };
                    gaps[i] = gap;
                    margin[i] = margin[i].max(gap);
                }
            }
        }
        self.screen_which = which;
        // Both interpolants, and the dense output, match the values and slopes at the step's
        // ends, so their differences vanish there like W(s) = s^2 (1 - s)^2: the bound at a
        // sample is the larger of its own gap and the largest gap scaled by 16 W(s).
        let margin = &self.screen_margin[..ne];
        for k in 1..count - 1 {
            let s_k = (self.sample_t[k] - self.t) / span;
            let shape = 16.0 * (s_k * (1.0 - s_k)).powi(2);
            let gaps = &mut self.screen_gap[k * ne..(k + 1) * ne];
            for (gap, &m) in gaps.iter_mut().zip(margin) {
                *gap = SCREEN_SAFETY * gap.max(shape * m);
            }
        }
        let (gs, bounds) = (&self.sample_g[..count * ne], &self.screen_gap[..count * ne]);
        for i in 0..ne {
            if sys.switching_is_constant(i) {
                continue;
            }
            let hidden = sys.search_hidden_crossings(i);
            let g = |k: usize| gs[k * ne + i];
            // The exact samples (start, end) count as they are; the others may move by their
            // bound.
            let moves = |k: usize| bounds[k * ne + i];
            let g0 = g(0).to_bits();
            if (0..count).all(|k| g(k).to_bits() == g0 && moves(k) == 0.0) {
                // One value throughout (a frozen degree of freedom's rate, or a function that
                // is a constant without a stator): the search finds no sign change in it, and
                // none of its samples is nearer zero than another.
                continue;
            }
            for k in 0..count {
                let gk = g(k);
                // False for a NaN sample.
                let clear_of_zero = gk.abs() > moves(k);
                if !clear_of_zero || (k > 0 && crossing(g(k - 1), gk).is_some()) {
                    return true;
                }
                if hidden && k > 0 && k + 1 < count {
                    let nearest = gk.abs() - moves(k);
                    if nearest < g(k - 1).abs() + moves(k - 1)
                        && nearest <= g(k + 1).abs() + moves(k + 1)
                    {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Looks for the earliest sign change in (t, window end]. Each switching function is
    /// sampled at `event_samples` points plus two points close to the ends (which give the
    /// slope there). A sign change between samples is refined by the Illinois method; a sample
    /// nearer zero than both neighbours, with all three of one sign, marks an excursion towards
    /// zero that may hide a pair of sign changes, and a golden-section search for the extremum
    /// decides. On success moves the current time to the event.
    fn scan_events<S: OdeSystem + ?Sized>(&mut self, sys: &S, step: f64) -> Option<Event> {
        let (_, t1) = self.method.window();
        let m = self.opts.event_samples;
        let ne = self.n_events;
        let span = t1 - self.t;
        if span <= 0.0 {
            return None;
        }
        let tol = (self.opts.event_time_tol * step.abs()).max(4.0 * f64::EPSILON * t1.abs());
        self.fill_sample_times(t1, m);
        let count = self.sample_t.len();
        self.sample_g.resize(count * ne, 0.0);
        self.sample_g[..ne].copy_from_slice(&self.g);
        // The interior samples' states in one pass over the interpolant (each component's
        // coefficients read once), then the switching functions sample by sample.
        let n = self.y.len();
        let interior = count - 2;
        self.sample_y.resize(interior * n, 0.0);
        match sys.switching_reads() {
            Some(which) => self.method.interpolate_samples(
                &self.sample_t[1..count - 1],
                which,
                &mut self.sample_y,
            ),
            None => {
                for (k, &tk) in self.sample_t[1..count - 1].iter().enumerate() {
                    self.method
                        .interpolate(tk, &mut self.sample_y[k * n..(k + 1) * n]);
                }
            }
        }
        for k in 1..count {
            let tk = self.sample_t[k];
            let gk = &mut self.sample_g[k * ne..(k + 1) * ne];
            if k == count - 1 {
                sys.switching(tk, self.method.state(), gk);
            } else {
                sys.switching(tk, &self.sample_y[(k - 1) * n..k * n], gk);
            }
        }
        let mut best: Option<Event> = None;
        for i in (0..ne).filter(|&i| !sys.switching_is_constant(i)) {
            if let Some(event) = self.first_root(sys, i, tol, best.map(|b| b.t)) {
                if best.is_none_or(|b| event.t < b.t) {
                    best = Some(event);
                }
            }
        }
        let event = best?;
        self.t = event.t;
        self.method.interpolate(event.t, &mut self.y);
        sys.switching(event.t, &self.y, &mut self.g);
        // The located function is past its sign change by construction; pin its sign so that
        // round-off at the root cannot report it twice.
        let i = event.index;
        let before = self.sample_g[i];
        let g_before = if before == 0.0 { self.g[i] } else { before };
        if crossing(g_before, self.g[i]).is_none() {
            self.g[i] = 0.0;
        }
        Some(event)
    }

    /// Earliest root of switching function `i` among the current samples, if any comes before
    /// `not_after`.
    fn first_root<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        i: usize,
        tol: f64,
        not_after: Option<f64>,
    ) -> Option<Event> {
        // The samples are lent out while the refinement borrows the integrator (it reads
        // neither).
        let ts = std::mem::take(&mut self.sample_t);
        let gs = std::mem::take(&mut self.sample_g);
        let found = self.first_root_among(sys, i, tol, not_after, &ts, &gs);
        self.sample_t = ts;
        self.sample_g = gs;
        found
    }

    /// [`Integrator::first_root`] on the sample times `ts` and values `gs`.
    fn first_root_among<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        i: usize,
        tol: f64,
        not_after: Option<f64>,
        ts: &[f64],
        gs: &[f64],
    ) -> Option<Event> {
        let ne = self.n_events;
        let count = ts.len();
        // Asked once, not per sample; the slices are checked once, not per index.
        let hidden = sys.search_hidden_crossings(i);
        let limit = not_after.unwrap_or(f64::INFINITY);
        let gs = &gs[..count * ne];
        let g0 = gs[i].to_bits();
        if (1..count).all(|k| gs[k * ne + i].to_bits() == g0) {
            // One value at every sample (a constant function): no sign change between samples
            // and no sample nearer zero than its neighbours, so nothing below would start.
            return None;
        }
        for k in 1..count {
            let (ta, tb) = (ts[k - 1], ts[k]);
            if ta > limit {
                return None;
            }
            let (ga, gb) = (gs[(k - 1) * ne + i], gs[k * ne + i]);
            if let Some(direction) = crossing(ga, gb) {
                let t = self.refine(sys, i, (ta, ga), (tb, gb), tol);
                return Some(Event {
                    t,
                    index: i,
                    direction,
                });
            }
            if hidden && k + 1 < count {
                let gc = gs[(k + 1) * ne + i];
                let same_sign =
                    (ga > 0.0 && gb > 0.0 && gc > 0.0) || (ga < 0.0 && gb < 0.0 && gc < 0.0);
                if same_sign && gb.abs() < ga.abs() && gb.abs() <= gc.abs() {
                    let tc = ts[k + 1];
                    if let Some((t_ext, g_ext)) =
                        self.hidden_crossing(sys, i, [ta, tb, tc], gb, tol)
                    {
                        let direction = crossing(ga, g_ext)?;
                        let t = self.refine(sys, i, (ta, ga), (t_ext, g_ext), tol);
                        return Some(Event {
                            t,
                            index: i,
                            direction,
                        });
                    }
                }
            }
        }
        None
    }

    /// Value of switching function `i` on the dense output at `t`.
    fn g_dense<S: OdeSystem + ?Sized>(&mut self, sys: &S, i: usize, t: f64) -> f64 {
        match sys.switching_reads() {
            Some(which) => self.method.interpolate_some(t, which, &mut self.y_tmp),
            None => self.method.interpolate(t, &mut self.y_tmp),
        }
        sys.switching(t, &self.y_tmp, &mut self.g_trial);
        self.g_trial[i]
    }

    /// Golden-section search of the bracket `a < b < c` (|g(b)| below both ends, same sign) for
    /// a point where `g` has reached zero or changed sign. Returns that point and its value.
    fn hidden_crossing<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        i: usize,
        [mut a, mut b, mut c]: [f64; 3],
        gb: f64,
        tol: f64,
    ) -> Option<(f64, f64)> {
        const GOLD: f64 = 0.381_966_011_250_105_1;
        let sign = gb.signum();
        let mut fb = sign * gb;
        for _ in 0..100 {
            if c - a <= tol.max(1e-9 * (c - a).abs().max(f64::MIN_POSITIVE)) {
                break;
            }
            let x = if b - a > c - b {
                b - GOLD * (b - a)
            } else {
                b + GOLD * (c - b)
            };
            let gx = self.g_dense(sys, i, x);
            let fx = sign * gx;
            if fx <= 0.0 {
                return Some((x, gx));
            }
            if fx < fb {
                if x < b {
                    c = b;
                } else {
                    a = b;
                }
                b = x;
                fb = fx;
            } else if x < b {
                a = x;
            } else {
                c = x;
            }
            if c - a <= 4.0 * f64::EPSILON * b.abs() {
                break;
            }
        }
        None
    }

    /// Illinois refinement of a sign change of function `i` between `a` and `b`.
    fn refine<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        i: usize,
        (ta, ga): (f64, f64),
        (tb, gb): (f64, f64),
        tol: f64,
    ) -> f64 {
        if gb == 0.0 {
            return tb;
        }
        let (method, y_tmp, g_tmp) = (&self.method, &mut self.y_tmp, &mut self.g_trial);
        let which = sys.switching_reads();
        illinois(
            |t| {
                match which {
                    Some(w) => method.interpolate_some(t, w, y_tmp),
                    None => method.interpolate(t, y_tmp),
                }
                sys.switching_one(t, y_tmp, i, g_tmp)
            },
            ta,
            ga,
            tb,
            gb,
            tol,
        )
    }
}
