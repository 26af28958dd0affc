//! Integrators for systems of N first-order ODEs: fixed-step classical RK4 and the adaptive
//! Dormand–Prince 5(4) pair. Both land exactly on the requested end time and report a
//! non-finite state or a step-size underflow as an error, leaving the caller's state unchanged.
//! Generic: no model, no FMI (the crate depends on neither).

#![deny(missing_docs)]
#![deny(unsafe_code)]

mod dopri5;
mod rk4;

pub use dopri5::{Dopri5, Dopri5Options};
pub use rk4::Rk4;

use thiserror::Error;

/// A system dy/dt = f(t, y) with N components.
pub trait OdeSystem<const N: usize> {
    /// Writes f(t, y) into `dy`; must not allocate.
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
}

/// Why an integration failed.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum SolverError {
    /// The state or its derivative became NaN or infinite.
    #[error("the state became non-finite at t = {t} s")]
    NonFinite {
        /// Time of the last finite state (s).
        t: f64,
    },
    /// The adaptive step fell below what the time resolution allows.
    #[error(
        "step size underflow at t = {t} s (h = {h:e} s): the problem is too stiff or singular"
    )]
    StepUnderflow {
        /// Time reached (s).
        t: f64,
        /// The step that was too small (s).
        h: f64,
    },
    /// The end time is before the start, or either is not finite.
    #[error("invalid time span [{t0}, {t1}]")]
    InvalidSpan {
        /// Start (s).
        t0: f64,
        /// End (s).
        t1: f64,
    },
    /// More steps than allowed in one call.
    #[error("more than {0} steps in one call")]
    TooManySteps(u64),
    /// The call would need more work than its stated budget; refused before any work is done
    /// (or as soon as the budget is used up), with the state unchanged.
    #[error("this span needs {needed:.3e} {unit}, more than the budget of {budget} per call")]
    Budget {
        /// What is counted (e.g. "RK4 steps", "controller samples").
        unit: &'static str,
        /// How many the step would need (at least).
        needed: f64,
        /// How many one call may take.
        budget: u64,
    },
}

/// Work counters of an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub evaluations: u64,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.accepted += o.accepted;
        self.rejected += o.rejected;
        self.evaluations += o.evaluations;
    }
}

/// The step-size controller of the embedded Runge–Kutta pairs: Gustafsson's PI control in
/// the form of Hairer & Wanner (Solving ODEs I, II.4, and II's dopri5 code), for an error
/// estimator of order `q`. Written once here so that every embedded pair steps the same way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PiControl {
    /// Exponent of the current error: 1/q − 0.75·β.
    alpha: f64,
    /// Exponent of the previous accepted error (the PI term).
    beta: f64,
    /// 1/q, the exponent after a rejection.
    inv_order: f64,
}

impl PiControl {
    /// Safety factor on every proposed step.
    const SAFETY: f64 = 0.9;
    /// Smallest factor a step may shrink by.
    const MIN_FACTOR: f64 = 0.2;
    /// Largest factor a step may grow by (1 right after a rejection).
    const MAX_FACTOR: f64 = 10.0;
    /// Smallest error norm remembered for the PI term.
    const MIN_LAST_ERROR: f64 = 1e-4;

    /// The controller for an error estimator of order `q`, β = 0.04.
    pub(crate) const fn for_order(q: u32) -> Self {
        let beta = 0.04;
        let inv_order = 1.0 / q as f64;
        PiControl {
            alpha: inv_order - 0.75 * beta,
            beta,
            inv_order,
        }
    }

    /// The factor for the next step after an accepted one with error `norm` (≤ 1), given the
    /// error of the previous accepted step, which it updates.
    pub(crate) fn accepted(&self, norm: f64, last_error: &mut f64, rejected_last: bool) -> f64 {
        let norm = norm.max(1e-10);
        let factor = Self::SAFETY * norm.powf(-self.alpha) * last_error.powf(self.beta);
        *last_error = norm.max(Self::MIN_LAST_ERROR);
        factor.clamp(
            Self::MIN_FACTOR,
            if rejected_last { 1.0 } else { Self::MAX_FACTOR },
        )
    }

    /// The factor for the retry after a rejected step with error `norm` (> 1).
    pub(crate) fn rejected(&self, norm: f64) -> f64 {
        (Self::SAFETY * norm.powf(-self.inv_order)).max(Self::MIN_FACTOR)
    }
}

fn check_span(t0: f64, t1: f64) -> Result<(), SolverError> {
    if t0.is_finite() && t1.is_finite() && t1 >= t0 {
        Ok(())
    } else {
        Err(SolverError::InvalidSpan { t0, t1 })
    }
}

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// Hairer's starting step for a method of order `order`: from the sizes of y, f(y) and a
/// finite-difference estimate of the second derivative (one extra evaluation).
fn initial_step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    options: &Dopri5Options<N>,
    order: i32,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    span: f64,
) -> f64 {
    let scale = |i: usize| options.abs_tol[i] + options.rel_tol * y[i].abs();
    let (mut d0, mut d1) = (0.0_f64, 0.0_f64);
    for i in 0..N {
        d0 = d0.max((y[i] / scale(i)).abs());
        d1 = d1.max((f0[i] / scale(i)).abs());
    }
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(options.max_step).min(span);
    let mut y1 = [0.0; N];
    for i in 0..N {
        y1[i] = y[i] + h0 * f0[i];
    }
    let mut f1 = [0.0; N];
    sys.rhs(t + h0, &y1, &mut f1);
    let mut d2 = 0.0_f64;
    for i in 0..N {
        d2 = d2.max(((f1[i] - f0[i]) / scale(i)).abs() / h0);
    }
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / order as f64)
    };
    (100.0 * h0).min(h1).min(options.max_step)
}
