//! Why a step of a model or a companion was refused: the integrator's errors and the model's
//! own (an overflowing value, an input out of range, the validity domain).

use crate::solver::SolverError;
use thiserror::Error;

/// Why a step of a model or a companion was refused; the run is unchanged.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum RunError {
    /// The integration failed, or the step needs more work than the call may take.
    #[error(transparent)]
    Solver(#[from] SolverError),
    /// A computed output or state component is NaN or infinite (overflowed).
    #[error("`{name}` = {value} is not finite at t = {t} s (overflow)")]
    NonFiniteValue {
        /// The variable.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Time (s).
        t: f64,
    },
    /// An input is so large that the model's state would overflow; the step is refused.
    #[error("input `{name}` = {value:e} is outside the range the model accepts ({allowed}); the step is refused")]
    InputRange {
        /// The input.
        name: &'static str,
        /// Its value at the time it would be used.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The run left the model's validity domain and the model is set to refuse that.
    #[error("the run would leave the model's validity domain at t = {t} s: {what} = {value:.4e} exceeds {limit:.4e} (on_invalid = 2 refuses the step)")]
    OutsideDomain {
        /// The quantity, in words.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The limit.
        limit: f64,
        /// Time (s).
        t: f64,
    },
}
