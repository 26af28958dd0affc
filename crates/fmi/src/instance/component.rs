//! The model-independent face of an instance: the [`Component`] trait object the C shims
//! call, one method per FMI function, implemented for every [`Instance`].

use super::*;

/// The FMI API of one instance, whatever its model: what the C shims in `export.rs` call.
/// Every method first checks that it may be called in the current [`Phase`].
pub trait Component: super::me::ModelExchange {
    /// The instance name given to fmi2Instantiate.
    fn name(&self) -> &str;
    /// The current phase.
    fn phase(&self) -> Phase;
    /// The one place where a refused call becomes a logger message: returns its status.
    fn report(&self, api: Api, error: &FmiError) -> Status;
    /// Marks the instance unusable after a panic inside `api` and logs why.
    fn set_fatal(&mut self, api: Api, why: &str);
    /// Checks that `api` may be called in the current phase, before any argument is looked at
    /// (a call with no values is refused where one with values would be).
    fn check_call(&self, api: Api) -> Result<(), FmiError>;
    /// The independent variable `time` (s), readable wherever `api` (a getter) may be called.
    fn independent_time(&mut self, api: Api) -> Result<f64, FmiError>;
    /// The value of Integer parameter `vr` as set so far, in any phase (FMI 3.0 reads its
    /// structural parameters in Configuration Mode, before the FMI 2.0 machine allows reads).
    fn integer_parameter(&self, vr: u32) -> Result<i32, FmiError>;
    /// fmi2SetDebugLogging: switches the listed categories on or off; none listed (or
    /// logAll) switches the debug messages (logEvents). Refusals (logStatusDiscard,
    /// logStatusError, logStatusFatal) are always logged; warnings unless
    /// logStatusWarning is switched off by name.
    fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<Status, FmiError>;
    /// fmi2SetupExperiment: start and stop time. A defined tolerance sets the model's
    /// tolerance parameter ([`FmuModel::tolerance_parameter`], the ball screw's `rel_tol`)
    /// unless that parameter was set explicitly (before or after this call): an explicit
    /// value wins.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, FmiError>;
    /// fmi2EnterInitializationMode.
    fn enter_initialization_mode(&mut self) -> Result<Status, FmiError>;
    /// fmi2ExitInitializationMode: builds the run if not done yet. If that fails the instance
    /// stays in initialization mode, so parameters can be corrected.
    fn exit_initialization_mode(&mut self) -> Result<Status, FmiError>;
    /// fmi2Terminate.
    fn terminate(&mut self) -> Result<Status, FmiError>;
    /// fmi3EnterConfigurationMode: from `Instantiated` into [`Phase::ConfigurationMode`].
    fn enter_configuration_mode(&mut self) -> Result<Status, FmiError>;
    /// fmi3ExitConfigurationMode: back to `Instantiated`, with the structural parameters set.
    fn exit_configuration_mode(&mut self) -> Result<Status, FmiError>;
    /// fmi2Reset: back to `Instantiated` with the start values; every value set is discarded.
    fn reset(&mut self) -> Result<Status, FmiError>;
    /// fmi2GetReal.
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError>;
    /// fmi2GetInteger.
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError>;
    /// fmi2GetBoolean (values as fmi2Boolean: 1 true, 0 false).
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError>;
    /// fmi2GetString / fmi2SetString: there are no String variables.
    fn strings(&mut self, api: Api, vrs: &[u32]) -> Result<Status, FmiError>;
    /// fmi2SetReal.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, FmiError>;
    /// fmi2SetInteger.
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError>;
    /// fmi2SetBoolean (any non-zero fmi2Boolean is true).
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError>;
    /// fmi2SetRealInputDerivatives: first derivatives only; the inputs are then extrapolated
    /// linearly inside the following steps, until the input is set again.
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Status, FmiError>;
    /// fmi2GetRealOutputDerivatives, order 1, as the model provides them.
    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Status, FmiError>;
    /// fmi2DoStep: advances from the current time to the next communication point. While all
    /// steps are equal the time is t_start + n·h exactly; afterwards steps accumulate.
    fn do_step(&mut self, current: f64, h: f64) -> Result<Status, FmiError>;
    /// fmi2GetStatus: only fmi2DoStepStatus, which is always fmi2OK (steps are synchronous).
    fn status(&mut self, kind: i32) -> Result<Status, FmiError>;
    /// fmi2GetRealStatus: fmi2LastSuccessfulTime (s).
    fn real_status(&mut self, kind: i32) -> Result<f64, FmiError>;
    /// fmi2GetBooleanStatus: fmi2Terminated, always false (the FMU never ends a run itself).
    fn boolean_status(&mut self, kind: i32) -> Result<bool, FmiError>;
    /// fmi2GetIntegerStatus / fmi2GetStringStatus: none available.
    fn no_status(&mut self, api: Api, kind: i32) -> Result<Status, FmiError>;
    /// fmi2CancelStep: steps are synchronous, so this is always an illegal call.
    fn cancel_step(&mut self) -> Result<Status, FmiError>;
    /// The elements of a Real array output (FMI 3.0), readable where fmi2GetReal is.
    fn array_values(&mut self, name: &str) -> Result<Vec<f64>, FmiError>;
    /// fmi2GetFMUstate.
    fn get_fmu_state(&self) -> Result<FmuState, FmiError>;
    /// fmi2SetFMUstate.
    fn set_fmu_state(&mut self, saved: &FmuState) -> Result<Status, FmiError>;
    /// Checks that fmi2FreeFMUstate may be called.
    fn free_fmu_state(&self) -> Result<Status, FmiError>;
    /// fmi2SerializedFMUstateSize / fmi2SerializeFMUstate: the portable byte form.
    fn serialize_fmu_state(&self, api: Api, saved: &FmuState) -> Result<Vec<u8>, FmiError>;
    /// fmi2DeSerializeFMUstate: validates and rebuilds a saved state.
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, FmiError>;
}

impl<M: FmuModel> Component for Instance<M> {
    fn name(&self) -> &str {
        &self.name
    }

    fn phase(&self) -> Phase {
        self.core.phase
    }

    fn report(&self, api: Api, error: &FmiError) -> Status {
        let status = error.status();
        let category = if status == Status::Discard {
            Category::Discard
        } else {
            Category::Error
        };
        match error {
            FmiError::IllegalCall { .. } => self.log(status, category, &error.to_string()),
            _ => self.log(status, category, &format!("{}: {error}", api.name())),
        }
        status
    }

    fn set_fatal(&mut self, api: Api, why: &str) {
        self.core.phase = Phase::Fatal;
        self.log(
            Status::Fatal,
            Category::Fatal,
            &format!(
                "{}: internal error: {why}; the instance is unusable",
                api.name()
            ),
        );
    }

    fn check_call(&self, api: Api) -> Result<(), FmiError> {
        self.require(api)
    }

    fn independent_time(&mut self, api: Api) -> Result<f64, FmiError> {
        self.require(api)?;
        Ok(self.time())
    }

    fn integer_parameter(&self, vr: u32) -> Result<i32, FmiError> {
        let var = Self::variable(vr, Kind::Integer)?;
        match var.param_value(&self.core.params) {
            Some(Value::Integer(n)) => Ok(n),
            _ => invalid(format!("variable `{}` is not a parameter", var.name)),
        }
    }

    fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<Status, FmiError> {
        // All categories (none listed, or logAll) means the debug messages; a warning category
        // named explicitly switches the warnings; refusals are logged whatever is asked.
        let mut log_on = self.log_on;
        if categories.is_empty() {
            log_on[Category::Events as usize] = logging_on;
        }
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(5) => log_on[Category::Events as usize] = logging_on,
                Some(i) => log_on[i] = logging_on,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    return invalid(format!(
                        "unknown log category `{name}` (known: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        self.log_on = log_on;
        Ok(Status::Ok)
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, FmiError> {
        self.require(Api::SetupExperiment)?;
        if !start.is_finite() {
            return invalid(format!("startTime = {start} s is not finite"));
        }
        if start.abs() > MAX_START_TIME {
            return invalid(format!(
                "startTime = {start:e} s is beyond +-{MAX_START_TIME:e} s, where the time \
                 resolution of a double (spacing {:e} s there) no longer resolves the smallest \
                 step the FMU may take (1e-9 s); shift the time origin",
                f64::EPSILON * start.abs()
            ));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return invalid(format!(
                    "stopTime = {stop} s must be finite and >= startTime = {start} s"
                ));
            }
        }
        if let Some(tol) = tolerance {
            self.apply_tolerance(tol);
        }
        self.core.start_time = start;
        self.core.stop_time = stop;
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self) -> Result<Status, FmiError> {
        self.require(Api::EnterInitializationMode)?;
        self.core.phase = Phase::InitializationMode;
        self.log_event("entered initialization mode");
        Ok(Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> Result<Status, FmiError> {
        self.require(Api::ExitInitializationMode)?;
        self.simulation_mut()?;
        // Before the phase changes: a start outside the validity domain that the parameters
        // make an error leaves the instance in initialization mode, to be corrected.
        let status = self.check_limits().map_err(|e| match e {
            FmiError::OutsideDomain(m) => FmiError::Invalid(format!("the start state: {m}")),
            e => e,
        })?;
        self.core.phase = if self.model_exchange {
            Phase::EventMode
        } else {
            Phase::StepComplete
        };
        self.core.steps = 0;
        self.core.uniform_step = None;
        self.log_event(&format!("initialized at t = {} s", self.core.start_time));
        Ok(status)
    }

    fn terminate(&mut self) -> Result<Status, FmiError> {
        self.require(Api::Terminate)?;
        self.core.phase = Phase::Terminated;
        self.log_event("terminated");
        Ok(Status::Ok)
    }

    fn enter_configuration_mode(&mut self) -> Result<Status, FmiError> {
        self.require(Api::EnterConfigurationMode)?;
        self.core.phase = Phase::ConfigurationMode;
        Ok(Status::Ok)
    }

    fn exit_configuration_mode(&mut self) -> Result<Status, FmiError> {
        self.require(Api::ExitConfigurationMode)?;
        self.core.phase = Phase::Instantiated;
        Ok(Status::Ok)
    }

    fn reset(&mut self) -> Result<Status, FmiError> {
        self.require(Api::Reset)?;
        self.core = Core::new();
        self.explicit.clear();
        self.log_event("reset to the start values");
        Ok(Status::Ok)
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, FmiError> {
        self.get_values(Api::GetReal, Kind::Real, vrs, |i, v| {
            if let Value::Real(x) = v {
                out[i] = x;
            }
        })
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError> {
        self.get_values(Api::GetInteger, Kind::Integer, vrs, |i, v| {
            if let Value::Integer(x) = v {
                out[i] = x;
            }
        })
    }

    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, FmiError> {
        self.get_values(Api::GetBoolean, Kind::Boolean, vrs, |i, v| {
            if let Value::Boolean(b) = v {
                out[i] = b as i32;
            }
        })
    }

    fn strings(&mut self, api: Api, vrs: &[u32]) -> Result<Status, FmiError> {
        self.require(api)?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(&vr) => match find(M::variables(), vr) {
                None => Err(FmiError::BadValueReference(vr)),
                Some(var) => invalid(format!(
                    "variable `{}` (value reference {vr}) is not a String",
                    var.name
                )),
            },
        }
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, FmiError> {
        self.set_values(Api::SetReal, Kind::Real, vrs, |i| Value::Real(values[i]))
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError> {
        self.set_values(Api::SetInteger, Kind::Integer, vrs, |i| {
            Value::Integer(values[i])
        })
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, FmiError> {
        self.set_values(Api::SetBoolean, Kind::Boolean, vrs, |i| {
            Value::Boolean(values[i] != 0)
        })
    }

    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Status, FmiError> {
        self.require(Api::SetRealInputDerivatives)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let (_, name) = Self::input_index(vr)?;
            check_order(orders[k], name)?;
            if !values[k].is_finite() {
                return Err(FmiError::NonFinite {
                    name,
                    value: values[k],
                });
            }
        }
        let running = self.core.phase == Phase::StepComplete;
        for (k, &vr) in vrs.iter().enumerate() {
            let (i, _) = Self::input_index(vr)?;
            self.core.input_rates[i] = values[k];
            if running {
                self.simulation_mut()?.set_input_rate(i, values[k]);
            } else {
                self.core.sim = None;
            }
        }
        Ok(Status::Ok)
    }

    fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Status, FmiError> {
        self.require(Api::GetRealOutputDerivatives)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let var = Self::variable(vr, Kind::Real)?;
            check_order(orders[k], var.name)?;
            let o = match var.access {
                Access::Output(_, o) if var.causality == Causality::Output => o,
                _ => return invalid(format!("variable `{}` is not a Real output", var.name)),
            };
            out[k] = match self.simulation_mut()?.output_derivative(o) {
                Some(d) => d,
                None => {
                    return invalid(format!(
                        "the derivative of `{}` is not provided (maxOutputDerivativeOrder = {})",
                        var.name,
                        M::INFO.max_output_derivative_order
                    ))
                }
            };
        }
        Ok(Status::Ok)
    }

    fn do_step(&mut self, current: f64, h: f64) -> Result<Status, FmiError> {
        self.require(Api::DoStep)?;
        let t = self.time();
        if !(current.is_finite() && (current - t).abs() <= time_tolerance(t)) {
            return invalid(format!(
                "currentCommunicationPoint = {current} s is not the FMU's time {t} s"
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return invalid(format!(
                "communicationStepSize = {h} s must be finite and > 0"
            ));
        }
        let core = &mut self.core;
        let uniform = match core.uniform_step {
            Some(h0) => h0 == h,
            None => core.steps == 0,
        };
        let t_end = if uniform {
            core.start_time + (core.steps + 1) as f64 * h
        } else {
            t + h
        };
        if !(t_end > t) {
            return invalid(format!(
                "communicationStepSize = {h:e} s is below the time resolution at t = {t:e} s: \
                 the step would end where it starts (t + h == t in double precision)"
            ));
        }
        if let Some(stop) = core.stop_time {
            if t_end > stop + time_tolerance(stop) {
                return invalid(format!(
                    "a step to {t_end} s would pass the stop time {stop} s"
                ));
            }
        }
        let sim = self.simulation_mut()?;
        if let Err(error) = sim.do_step(t_end) {
            self.core.phase = Phase::StepFailed;
            return Err(FmiError::Solver { error, t_last: t });
        }
        let core = &mut self.core;
        core.uniform_step = if uniform { Some(h) } else { None };
        core.steps += 1;
        self.check_limits()
    }

    fn status(&mut self, kind: i32) -> Result<Status, FmiError> {
        self.require(Api::GetStatus)?;
        match kind {
            0 => Ok(Status::Ok),
            _ => invalid(format!(
                "status kind {kind} is not available (steps are never pending)"
            )),
        }
    }

    fn real_status(&mut self, kind: i32) -> Result<f64, FmiError> {
        self.require(Api::GetRealStatus)?;
        match kind {
            2 => Ok(self.time()),
            _ => invalid(format!(
                "status kind {kind} is not a Real status (only fmi2LastSuccessfulTime)"
            )),
        }
    }

    fn boolean_status(&mut self, kind: i32) -> Result<bool, FmiError> {
        self.require(Api::GetBooleanStatus)?;
        match kind {
            3 => Ok(false),
            _ => invalid(format!(
                "status kind {kind} is not a Boolean status (only fmi2Terminated)"
            )),
        }
    }

    fn no_status(&mut self, api: Api, kind: i32) -> Result<Status, FmiError> {
        self.require(api)?;
        invalid(format!(
            "status kind {kind} is not available from {}",
            api.name()
        ))
    }

    fn cancel_step(&mut self) -> Result<Status, FmiError> {
        self.require(Api::CancelStep)?;
        Ok(Status::Ok)
    }

    fn array_values(&mut self, name: &str) -> Result<Vec<f64>, FmiError> {
        self.require(Api::GetReal)?;
        self.simulation_mut()?.array_output(name).ok_or_else(|| {
            FmiError::Invalid(format!("{} has no array `{name}`", M::INFO.identifier))
        })
    }

    fn get_fmu_state(&self) -> Result<FmuState, FmiError> {
        self.require(Api::GetFMUstate)?;
        Ok(FmuState(Box::new(self.core.clone())))
    }

    fn set_fmu_state(&mut self, saved: &FmuState) -> Result<Status, FmiError> {
        self.require(Api::SetFMUstate)?;
        let core = saved.core::<M>()?;
        let me_phase = matches!(core.phase, Phase::EventMode | Phase::ContinuousTimeMode);
        let cs_phase = matches!(core.phase, Phase::StepComplete | Phase::StepFailed);
        if (me_phase && !self.model_exchange) || (cs_phase && self.model_exchange) {
            return invalid(format!(
                "FMUstate in phase {} was saved by a {} instance",
                core.phase,
                if me_phase {
                    "Model Exchange"
                } else {
                    "co-simulation"
                }
            ));
        }
        self.core = core.clone();
        self.log_event(&format!(
            "FMU state restored: {} at t = {} s",
            self.core.phase,
            self.time()
        ));
        Ok(Status::Ok)
    }

    fn free_fmu_state(&self) -> Result<Status, FmiError> {
        self.require(Api::FreeFMUstate)?;
        Ok(Status::Ok)
    }

    fn serialize_fmu_state(&self, api: Api, saved: &FmuState) -> Result<Vec<u8>, FmiError> {
        self.require(api)?;
        Ok(state::serialize(saved.core::<M>()?))
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<FmuState, FmiError> {
        self.require(Api::DeSerializeFMUstate)?;
        state::deserialize::<M>(bytes)
            .map(|core| FmuState(Box::new(core)))
            .map_err(|e| FmiError::Invalid(e.to_string()))
    }
}
