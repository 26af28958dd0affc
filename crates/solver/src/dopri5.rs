use super::{all_finite, check_span, initial_step, OdeSystem, SolverError, Stats};

/// Tolerances and limits of [`Dopri5`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Options<const N: usize> {
    /// Relative tolerance (1), default 1e-8.
    pub rel_tol: f64,
    /// Absolute tolerance per component (component units), default 1e-12.
    pub abs_tol: [f64; N],
    /// Largest step (s), default 1e-3.
    pub max_step: f64,
    /// Most steps, accepted or rejected, in one `integrate` call, default 100 million.
    pub max_steps: u64,
}

impl<const N: usize> Default for Dopri5Options<N> {
    fn default() -> Self {
        Dopri5Options {
            rel_tol: 1e-8,
            abs_tol: [1e-12; N],
            max_step: 1e-3,
            max_steps: 100_000_000,
        }
    }
}

/// Adaptive Dormand–Prince 5(4) with FSAL and a PI step-size controller (Hairer, Nørsett &
/// Wanner, Solving ODEs I, II.4). The local error of every component stays below
/// `rel_tol·|y| + abs_tol` (maximum norm). The proposed next step is kept between calls, so a
/// run cut into many short spans does not restart its step-size search each time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5<const N: usize> {
    /// Tolerances and limits.
    pub options: Dopri5Options<N>,
    /// Step proposed for the next call (s); 0 lets the solver choose one.
    pub next_step: f64,
    /// Error norm of the last accepted step, for the PI controller.
    pub last_error: f64,
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A2: [f64; 1] = [0.2];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const ALPHA: f64 = 0.2 - 0.75 * BETA;

impl<const N: usize> Dopri5<N> {
    /// A solver with these options and no step history.
    pub fn new(options: Dopri5Options<N>) -> Self {
        Dopri5 {
            options,
            next_step: 0.0,
            last_error: 1e-4,
        }
    }

    fn error_norm(&self, y: &[f64; N], y_new: &[f64; N], err: &[f64; N]) -> f64 {
        let mut norm = 0.0_f64;
        for i in 0..N {
            let scale =
                self.options.abs_tol[i] + self.options.rel_tol * y[i].abs().max(y_new[i].abs());
            let e = (err[i] / scale).abs();
            // f64::max would drop a NaN: a non-finite trial must reject the step.
            if !(e.is_finite() && y_new[i].is_finite()) {
                return f64::INFINITY;
            }
            norm = norm.max(e);
        }
        norm
    }

    /// Advances `y` from `t0` to exactly `t1`. On error `y` keeps its value at `t0`.
    ///
    /// ```
    /// use ballscrew_solver::{Dopri5, Dopri5Options, OdeSystem};
    ///
    /// /// An undamped oscillator, x'' = −x.
    /// struct Oscillator;
    /// impl OdeSystem<2> for Oscillator {
    ///     fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
    ///         *dy = [y[1], -y[0]];
    ///     }
    /// }
    ///
    /// let mut solver = Dopri5::new(Dopri5Options { rel_tol: 1e-10, abs_tol: [1e-12; 2], ..Default::default() });
    /// let mut y = [1.0, 0.0];
    /// let stats = solver.integrate(&Oscillator, 0.0, std::f64::consts::PI, &mut y)?;
    /// assert!((y[0] + 1.0).abs() < 1e-8 && y[1].abs() < 1e-8);
    /// assert!(stats.accepted > 0);
    /// # Ok::<(), ballscrew_solver::SolverError>(())
    /// ```
    pub fn integrate<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t0: f64,
        t1: f64,
        y: &mut [f64; N],
    ) -> Result<Stats, SolverError> {
        check_span(t0, t1)?;
        let mut stats = Stats::default();
        if t1 == t0 {
            return Ok(stats);
        }
        // Every step is at most max_step long: a span that needs more steps than allowed is
        // refused at once rather than after the work.
        let at_least = (t1 - t0) / self.options.max_step;
        if at_least > self.options.max_steps as f64 {
            return Err(SolverError::Budget {
                unit: "adaptive steps (span / max_step)",
                needed: at_least,
                budget: self.options.max_steps,
            });
        }
        let mut t = t0;
        let mut cur = *y;
        let mut k = [[0.0_f64; N]; 7];
        let mut tmp = [0.0_f64; N];
        let mut y_new = [0.0_f64; N];
        let mut err = [0.0_f64; N];
        sys.rhs(t, &cur, &mut k[0]);
        stats.evaluations += 1;
        if !all_finite(&k[0]) {
            return Err(SolverError::NonFinite { t });
        }
        let mut h = if self.next_step > 0.0 {
            self.next_step
        } else {
            stats.evaluations += 1;
            initial_step(sys, &self.options, 5, t, &cur, &k[0], t1 - t0)
        };
        let mut rejected_last = false;
        loop {
            if stats.accepted + stats.rejected >= self.options.max_steps {
                return Err(SolverError::TooManySteps(self.options.max_steps));
            }
            h = h.min(self.options.max_step);
            let remaining = t1 - t;
            // Land exactly on t1; stretch by at most 1 % rather than leave a sliver step.
            let last = h >= remaining * 0.99;
            let h_step = if last { remaining } else { h };
            if h_step <= 16.0 * f64::EPSILON * t.abs().max(t1.abs()).max(1e-300) {
                return Err(SolverError::StepUnderflow { t, h: h_step });
            }
            let stages: [&[f64]; 5] = [&A2, &A3, &A4, &A5, &A6];
            for (s, a) in stages.iter().enumerate() {
                for i in 0..N {
                    let mut acc = 0.0;
                    for (j, aj) in a.iter().enumerate() {
                        acc += aj * k[j][i];
                    }
                    tmp[i] = cur[i] + h_step * acc;
                }
                let (_, tail) = k.split_at_mut(s + 1);
                sys.rhs(t + C[s + 1] * h_step, &tmp, &mut tail[0]);
            }
            for i in 0..N {
                let mut acc = 0.0;
                for (j, bj) in B.iter().enumerate() {
                    acc += bj * k[j][i];
                }
                y_new[i] = cur[i] + h_step * acc;
            }
            let t_new = if last { t1 } else { t + h_step };
            sys.rhs(t_new, &y_new, &mut k[6]);
            stats.evaluations += 6;
            for i in 0..N {
                let mut acc = 0.0;
                for (j, ej) in E.iter().enumerate() {
                    acc += ej * k[j][i];
                }
                err[i] = h_step * acc;
            }
            let norm = self.error_norm(&cur, &y_new, &err);
            if !norm.is_finite() {
                // A non-finite trial: shrink hard and retry; if the state keeps blowing up the
                // step underflows and the call fails with the last finite state untouched.
                stats.rejected += 1;
                h = 0.1 * h_step;
                rejected_last = true;
                continue;
            }
            if norm <= 1.0 {
                let norm = norm.max(1e-10);
                let mut factor = SAFETY * norm.powf(-ALPHA) * self.last_error.powf(BETA);
                factor = factor.clamp(0.2, if rejected_last { 1.0 } else { 10.0 });
                self.last_error = norm.max(1e-4);
                stats.accepted += 1;
                cur = y_new;
                k[0] = k[6];
                let h_next = h_step * factor;
                // A clipped last step says little about the natural step: keep the larger.
                let h_next = if last { h_next.max(h) } else { h_next };
                rejected_last = false;
                if last {
                    self.next_step = h_next.min(self.options.max_step);
                    *y = cur;
                    return Ok(stats);
                }
                t = t_new;
                h = h_next;
            } else {
                stats.rejected += 1;
                let factor = (SAFETY * norm.powf(-0.2)).max(0.2);
                h = h_step * factor;
                rejected_last = true;
            }
        }
    }
}
