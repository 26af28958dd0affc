//! A safe FMU instance: one state machine around any [`FmuModel`] for FMI 2.0 and 3.0,
//! co-simulation and Model Exchange (`me.rs`).
//!
//! Every API method first checks that it may be called in the current [`Phase`] (as the
//! Reference-FMUs do) and returns `Result<Status, FmiError>`; the C shims (`export.rs`, `export_me.rs`, `export3.rs`) turn an
//! error into a status and one logger message through [`Instance::report`].
//!
//! Calculated parameters and outputs are available from initialization mode on: the first read
//! builds a provisional model from the parameters set so far (any later set discards it), and
//! `fmi2ExitInitializationMode` keeps that model for the run.
//!
//! Recoverable errors (bad value reference, NaN, fixed parameter, wrong communication point, …)
//! leave the instance unchanged and in its phase, so a master can correct the call and go on.
//! Only a failed integration changes the phase (to `StepFailed`), and a panic (to `Fatal`).

mod component;
mod error;
pub mod fmi3;
mod log;
mod machine;
mod me;

pub use component::Component;
pub(crate) use error::invalid;
pub use error::FmiError;
pub use log::{log_categories, Category, Logger, LOG_CATEGORIES};
pub use machine::{Api, Phase, Status};
pub use me::{EventInfo, ModelExchange};

use super::model::FmuModel;
use super::state;
use super::variables::{find, Access, Causality, Kind, Value, Variability, Variable};
use std::any::Any;

/// The largest |start time| (s) accepted: at 1e5 s the spacing of doubles is 1.5e-11 s, so
/// the smallest step any solver here may take (1e-9 s, the lower bound of `step_size`,
/// `max_step` and the Controller's `Ts`) is still resolved to 1.5 % and stays above the
/// adaptive solver's underflow guard (16 eps |t| = 3.6e-10 s); further out a step would
/// be mostly rounding, and at 1e17 s a 1 ms step vanishes (t + h == t).
pub const MAX_START_TIME: f64 = 1e5;

/// Relative time tolerance for communication points and the stop time: time values come from
/// the master's own arithmetic, equal only to rounding.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Everything an FMU state saves: the whole evolving part of an instance (not its name, logger
/// or logging settings).
#[derive(Clone, Debug)]
pub struct Core<M: FmuModel> {
    pub(crate) phase: Phase,
    /// Parameters as set (tunable changes included).
    pub(crate) params: M::Params,
    /// Inputs as last set.
    pub(crate) inputs: Vec<f64>,
    /// Input derivatives as last set.
    pub(crate) input_rates: Vec<f64>,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    /// DoSteps since initialisation.
    pub(crate) steps: u64,
    /// The communication step of all steps so far, while they are all equal.
    pub(crate) uniform_step: Option<f64>,
    /// Present from the first read in initialization mode on.
    pub(crate) sim: Option<M>,
    /// Bit k: limit k of the model has been exceeded (warned once).
    pub(crate) warned: u8,
}

impl<M: FmuModel> Core<M> {
    fn new() -> Self {
        Core {
            phase: Phase::Instantiated,
            params: M::Params::default(),
            inputs: vec![0.0; M::N_INPUTS],
            input_rates: vec![0.0; M::N_INPUTS],
            start_time: 0.0,
            stop_time: None,
            steps: 0,
            uniform_step: None,
            sim: None,
            warned: 0,
        }
    }
}

/// A saved FMU state (fmi2GetFMUstate / fmi2DeSerializeFMUstate) of any model.
pub struct FmuState(Box<dyn Any>);

impl FmuState {
    /// The saved core, if it belongs to model `M`.
    fn core<M: FmuModel>(&self) -> Result<&Core<M>, FmiError> {
        self.0.downcast_ref::<Core<M>>().ok_or_else(|| {
            FmiError::Invalid(format!(
                "FMUstate was saved by another model, not by {}",
                M::INFO.identifier
            ))
        })
    }
}

/// One FMU instance of model `M`.
pub struct Instance<M: FmuModel> {
    name: String,
    logger: Box<dyn Logger>,
    /// Per [`Category`]: forward messages of this category. Errors and fatal ones always are.
    log_on: [bool; 5],
    core: Core<M>,
    /// Instantiated as fmi2ModelExchange (fixed for the instance's lifetime).
    model_exchange: bool,
    /// Names of the parameters set since instantiation or reset (a tolerance from
    /// fmi2SetupExperiment does not override them).
    explicit: Vec<&'static str>,
}

impl<M: FmuModel> Instance<M> {
    /// A new instance in phase `Instantiated` with the start values.
    pub fn new(name: &str, logger: Box<dyn Logger>, logging_on: bool) -> Self {
        let instance = Instance {
            name: name.to_string(),
            logger,
            log_on: [logging_on, true, true, true, true],
            core: Core::new(),
            model_exchange: false,
            explicit: Vec::new(),
        };
        instance.log_event(&format!(
            "instantiated `{}` of {}, GUID {}",
            instance.name,
            M::INFO.identifier,
            super::guid_of::<M>()
        ));
        instance
    }

    /// The running model, once built.
    pub fn run(&self) -> Option<&M> {
        self.core.sim.as_ref()
    }

    /// Refusals (Discard, Error, Fatal) are always logged: debug logging governs the debug
    /// messages (logEvents) and, when named, the warnings.
    fn log(&self, status: Status, category: Category, message: &str) {
        let forced = matches!(
            category,
            Category::Discard | Category::Error | Category::Fatal
        );
        if forced || self.log_on[category as usize] {
            self.logger.log(status, category.name(), message);
        }
    }

    fn log_event(&self, message: &str) {
        self.log(Status::Ok, Category::Events, message);
    }

    fn require(&self, api: Api) -> Result<(), FmiError> {
        if api
            .model_exchange_only()
            .is_some_and(|me| me != self.model_exchange)
        {
            return Err(FmiError::WrongInterface {
                api,
                model_exchange: self.model_exchange,
            });
        }
        if api.allowed().contains(&self.core.phase) {
            Ok(())
        } else {
            Err(FmiError::IllegalCall {
                api,
                phase: self.core.phase,
            })
        }
    }

    /// The run, building the provisional one in initialization mode if needed.
    fn simulation_mut(&mut self) -> Result<&mut M, FmiError> {
        let core = &mut self.core;
        if core.sim.is_none() {
            let mut sim = M::instantiate(&core.params, core.start_time).map_err(FmiError::Model)?;
            for i in 0..M::N_INPUTS {
                sim.set_input(i, core.inputs[i]);
                if core.input_rates[i] != 0.0 {
                    sim.set_input_rate(i, core.input_rates[i]);
                }
            }
            core.sim = Some(sim);
        }
        Ok(core.sim.as_mut().expect("just built"))
    }

    /// Logs a warning (logStatusWarning) the first time each of the model's limits is exceeded
    /// in a run; the call still returns OK, since a warning the user asked for must not end a
    /// run in a host that stops on any status above OK. Where the parameters make leaving a
    /// limit an error ([`FmuModel::limits_are_errors`]), it is refused with fmi2Discard instead
    /// (co-simulation steps are refused by the model before this).
    fn check_limits(&mut self) -> Result<Status, FmiError> {
        for k in 0..M::INFO.limits.len() {
            if self.core.warned & (1 << k) != 0 {
                continue;
            }
            let params = self.core.params.clone();
            if let Some(message) = self.simulation_mut()?.limit_exceeded(&params, k) {
                let t = self.time();
                if M::limits_are_errors(&params) {
                    return Err(FmiError::OutsideDomain(format!(
                        "{message} at t = {t} s, an error with these parameters (on_invalid = 2)"
                    )));
                }
                self.core.warned |= 1 << k;
                self.log(
                    Status::Warning,
                    Category::Warning,
                    &format!("{message} at t = {t} s (warned once per run; the call returns OK)"),
                );
            }
        }
        Ok(Status::Ok)
    }

    /// Current time (s): the run's, or the start time before there is one.
    pub fn time(&self) -> f64 {
        self.core.sim.as_ref().map_or(self.core.start_time, M::time)
    }

    fn variable(vr: u32, kind: Kind) -> Result<&'static Variable<M::Params, M::Output>, FmiError> {
        let var = find(M::variables(), vr).ok_or(FmiError::BadValueReference(vr))?;
        if var.kind() != kind {
            return Err(FmiError::WrongType {
                name: var.name,
                vr,
                actual: var.kind(),
                expected: kind,
            });
        }
        Ok(var)
    }

    fn value(&mut self, var: &Variable<M::Params, M::Output>) -> Result<Value, FmiError> {
        if let Some(v) = var.param_value(&self.core.params) {
            return Ok(v);
        }
        Ok(match var.access {
            Access::Input(i) => Value::Real(self.core.inputs[i]),
            Access::Output(_, o) => self.simulation_mut()?.output(o),
            _ => unreachable!("parameters are handled above"),
        })
    }

    fn get_values(
        &mut self,
        api: Api,
        kind: Kind,
        vrs: &[u32],
        mut put: impl FnMut(usize, Value),
    ) -> Result<Status, FmiError> {
        self.require(api)?;
        for (i, &vr) in vrs.iter().enumerate() {
            let var = Self::variable(vr, kind)?;
            let value = self.value(var)?;
            // The last guard: no non-finite Real ever leaves with fmi2OK.
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return invalid(format!(
                        "`{}` evaluated to {x}: the model left the range it can compute",
                        var.name
                    ));
                }
            }
            put(i, value);
        }
        Ok(Status::Ok)
    }

    /// Checks every value first, then applies them all, so a refused element changes nothing.
    fn set_values(
        &mut self,
        api: Api,
        kind: Kind,
        vrs: &[u32],
        value_at: impl Fn(usize) -> Value,
    ) -> Result<Status, FmiError> {
        self.require(api)?;
        let running = matches!(
            self.core.phase,
            Phase::StepComplete | Phase::EventMode | Phase::ContinuousTimeMode
        );
        let mut params = None::<M::Params>;
        let mut inputs = self.core.inputs.clone();
        let mut inputs_set = vec![false; M::N_INPUTS];
        let mut set_names = Vec::new();
        for (k, &vr) in vrs.iter().enumerate() {
            let var = Self::variable(vr, kind)?;
            match var.causality {
                Causality::Parameter | Causality::Input => {}
                causality => {
                    return Err(FmiError::NotSettable {
                        name: var.name,
                        causality,
                    })
                }
            }
            if running
                && var.causality == Causality::Parameter
                && var.variability == Variability::Fixed
            {
                return Err(FmiError::Fixed(var.name));
            }
            if self.core.phase == Phase::ContinuousTimeMode && var.causality == Causality::Parameter
            {
                return invalid(format!(
                    "parameter `{}` can be changed in event mode only, not in continuous-time mode",
                    var.name
                ));
            }
            let value = value_at(k);
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return Err(FmiError::NonFinite {
                        name: var.name,
                        value: x,
                    });
                }
            }
            if let (Access::Input(i), Value::Real(x)) = (var.access, value) {
                // The model's input range (a value the equations cannot take finitely).
                M::check_input(i, x).map_err(FmiError::Invalid)?;
                inputs[i] = x;
                inputs_set[i] = true;
                continue;
            }
            let p = params.get_or_insert_with(|| self.core.params.clone());
            set_names.push(var.name);
            match (var.access, value) {
                (Access::Real(_, set), Value::Real(x)) => set(p, x),
                (Access::Integer(_, set), Value::Integer(n)) => set(p, n)?,
                (Access::Boolean(_, set), Value::Boolean(b)) => set(p, b),
                _ => return invalid(format!("variable `{}` cannot be set", var.name)),
            }
        }
        if let Some(p) = &params {
            // The current parameters are valid, so any range error is in the new values.
            M::validate(p)?;
        }
        // Apply.
        for name in set_names {
            if !self.explicit.contains(&name) {
                self.explicit.push(name);
            }
        }
        if let Some(p) = params {
            if running {
                self.simulation_mut()?.set_tunables(&p)?;
            } else {
                self.core.sim = None;
            }
            self.core.params = p;
        }
        for i in (0..M::N_INPUTS).filter(|&i| inputs_set[i]) {
            self.core.inputs[i] = inputs[i];
            self.core.input_rates[i] = 0.0;
            if running {
                self.simulation_mut()?.set_input(i, inputs[i]);
            } else {
                self.core.sim = None;
            }
        }
        Ok(Status::Ok)
    }

    /// fmi2SetupExperiment's tolerance into the model's tolerance parameter, unless that was
    /// set explicitly; logged either way.
    fn apply_tolerance(&mut self, tol: f64) {
        let Some(name) = M::tolerance_parameter() else {
            self.log_event(&format!(
                "tolerance {tol:e} not used: {} has no tolerance parameter",
                M::INFO.identifier
            ));
            return;
        };
        if self.explicit.contains(&name) {
            self.log_event(&format!(
                "tolerance {tol:e} not used: `{name}` was set explicitly and wins"
            ));
            return;
        }
        let Some(Access::Real(_, set)) = M::variables()
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.access)
        else {
            return;
        };
        let mut p = self.core.params.clone();
        set(&mut p, tol);
        match M::validate(&p) {
            Ok(()) => {
                self.core.params = p;
                self.core.sim = None;
                self.log_event(&format!("tolerance {tol:e} sets `{name}`"));
            }
            Err(e) => self.log(
                Status::Warning,
                Category::Warning,
                &format!("tolerance {tol:e} not used for `{name}`: {e}"),
            ),
        }
    }

    fn input_index(vr: u32) -> Result<(usize, &'static str), FmiError> {
        let var = Self::variable(vr, Kind::Real)?;
        match var.access {
            Access::Input(i) => Ok((i, var.name)),
            _ => invalid(format!("variable `{}` is not an input", var.name)),
        }
    }
}

pub(crate) fn check_order(order: i32, name: &str) -> Result<(), FmiError> {
    if order == 1 {
        Ok(())
    } else {
        invalid(format!(
            "derivative order {order} of `{name}` is not supported (only order 1)"
        ))
    }
}
