//! `ballscrew.Model`: the rig model of docs/model.md built from its parameters, with its
//! equilibrium, modes, time simulation, the command's periodic run and periodic orbits.

use crate::args::{self, array1, array2, column, value_error};
use crate::run::{run_grid, run_long};
use ballscrew::analysis::attractor::{self, AttractorOptions};
use ballscrew::analysis::orbit::{BallScrew, ForcedSystem, Orbit, ShootOptions};
use ballscrew::analysis::poincare;
use ballscrew::model::{Params, N_STATE, STATE_NAMES};
use ballscrew::simulation::Simulation;
use numpy::{Complex64, PyArray1, PyArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The inputs of the rig model (N, N·m), in order.
pub const INPUT_NAMES: [&str; 5] = ["F_x", "F_y", "F_z", "M_x", "M_y"];
/// The outputs besides the states: restoring loads, contact count, largest ball load and
/// contact pressure (the FMU's output names).
pub const OUTPUT_NAMES: [&str; 8] = [
    "F_Nx",
    "F_Ny",
    "F_Nz",
    "M_Nx",
    "M_Ny",
    "n_contact",
    "Q_max",
    "p_max",
];

/// The rig model of docs/model.md with every parameter set by its contract name (SI units).
#[pyclass(frozen, module = "ballscrew")]
pub struct Model {
    pub inner: ballscrew::model::Model,
}

/// The parameters of the rig model in declaration order: (name, kind, default, unit, range,
/// tunable, description).
#[pyfunction]
pub fn parameters(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    args::declarations(py, Params::DECLS, &Params::default())
}

/// Start of a run: the forcing must be on (exc_omega > 0) for periodic runs and orbits.
fn forced(p: &Params) -> PyResult<f64> {
    if p.exc_omega.is_nan() || p.exc_omega <= 0.0 {
        return Err(value_error(format!(
            "parameter `exc_omega` = {} is invalid: this needs exc_omega > 0 (a forcing period)",
            p.exc_omega
        )));
    }
    Ok(p.exc_omega)
}

/// The ten columns of states and the eight of outputs at each of `states`, into `d`.
fn states_and_outputs(
    d: &Bound<'_, PyDict>,
    model: &ballscrew::model::Model,
    states: &[[f64; N_STATE]],
) -> PyResult<()> {
    let py = d.py();
    let mut out = vec![[0.0; 8]; states.len()];
    let mut n_contact = Vec::with_capacity(states.len());
    for (o, y) in out.iter_mut().zip(states) {
        let c = model.contact_state(&[y[0], y[1], y[2], y[3], y[4]]);
        o[..5].copy_from_slice(&c.load);
        o[6] = c.q_max;
        o[7] = if c.q_max > 0.0 {
            model.max_pressure(c.q_max)
        } else {
            0.0
        };
        n_contact.push(c.n_contact);
    }
    for (i, name) in STATE_NAMES.iter().enumerate() {
        d.set_item(name, column(py, states, i))?;
    }
    for (i, name) in OUTPUT_NAMES.iter().enumerate() {
        if *name == "n_contact" {
            d.set_item(name, PyArray1::from_vec(py, n_contact.clone()))?;
        } else {
            d.set_item(name, column(py, &out, i))?;
        }
    }
    Ok(())
}

/// The input values at the n + 1 output times: `inputs` maps an input name to a number, an
/// array of n + 1 values or a callable of time (called at each output time before the run).
pub fn input_table<const N: usize>(
    names: &[&str; N],
    inputs: Option<&Bound<'_, PyAny>>,
    times: &[f64],
) -> PyResult<Option<Vec<[f64; N]>>> {
    let Some(inputs) = inputs.filter(|v| !v.is_none()) else {
        return Ok(None);
    };
    let d = inputs
        .cast::<PyDict>()
        .map_err(|_| PyTypeError::new_err("inputs must be a dict of input name -> value"))?;
    let mut table = vec![[0.0; N]; times.len()];
    for (k, v) in d.iter() {
        let name: String = k
            .extract()
            .map_err(|_| PyTypeError::new_err("input names must be strings"))?;
        let Some(i) = names.iter().position(|n| *n == name) else {
            return Err(value_error(format!(
                "unknown input `{name}` (one of {})",
                names.join(", ")
            )));
        };
        let bad = |what: String| {
            value_error(format!(
                "input `{name}`: {what}; give a number, an array of len(time) = {} values or a callable of time",
                times.len()
            ))
        };
        if v.is_callable() {
            for (row, t) in table.iter_mut().zip(times) {
                let u = v.call1((*t,))?;
                let u: f64 = u.extract().map_err(|_| {
                    bad(format!(
                        "the callable returned {u:?} at t = {t}, not a number"
                    ))
                })?;
                if !u.is_finite() {
                    return Err(bad(format!("the callable returned {u} at t = {t}")));
                }
                row[i] = u;
            }
        } else if let Ok(u) = v.extract::<f64>() {
            if !u.is_finite() {
                return Err(bad(format!("{u} is not finite")));
            }
            for row in table.iter_mut() {
                row[i] = u;
            }
        } else {
            let a = args::float_array(&v).map_err(|_| bad("not a 1-D array of numbers".into()))?;
            let a = a.readonly();
            let a = a.as_array();
            if a.len() != times.len() {
                return Err(bad(format!("{} values", a.len())));
            }
            if let Some(x) = a.iter().find(|x| !x.is_finite()) {
                return Err(bad(format!("{x} is not finite")));
            }
            for (row, u) in table.iter_mut().zip(a.iter()) {
                row[i] = *u;
            }
        }
    }
    Ok(Some(table))
}

/// The orbit as the fields of `ballscrew orbit --json` (the multipliers as complex numbers).
pub fn orbit_dict<'py>(py: Python<'py>, o: &Orbit<N_STATE>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("converged", o.converged)?;
    d.set_item("period", o.period)?;
    d.set_item("iterations", o.iterations)?;
    d.set_item("residual", o.residual)?;
    d.set_item("state", array1(py, o.state.to_vec()))?;
    d.set_item("floquet_multipliers", multipliers(py, o))?;
    d.set_item("max_abs_multiplier", o.max_abs_multiplier)?;
    d.set_item("stable", o.stable)?;
    d.set_item("amplitude", coords(py, &o.amplitude)?)?;
    d.set_item("rms", coords(py, &o.rms)?)?;
    let w = PyDict::new(py);
    w.set_item("rhs", o.work.rhs)?;
    w.set_item("augmented", o.work.augmented)?;
    d.set_item("work", w)?;
    Ok(d)
}

/// Floquet multipliers, largest modulus first.
pub fn multipliers<'py>(py: Python<'py>, o: &Orbit<N_STATE>) -> Bound<'py, PyArray1<Complex64>> {
    PyArray1::from_vec(
        py,
        o.multipliers
            .iter()
            .map(|m| Complex64::new(m.re, m.im))
            .collect(),
    )
}

/// The five displacements of a state-sized vector by name.
fn coords<'py>(py: Python<'py>, v: &[f64; N_STATE]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for i in 0..5 {
        d.set_item(STATE_NAMES[i], v[i])?;
    }
    Ok(d)
}

/// The shooting options of `orbit` and `continue` (the command's defaults and checks).
#[allow(clippy::too_many_arguments)]
pub fn shoot_options(
    p: &Params,
    period: &Bound<'_, PyAny>,
    transient_periods: &Bound<'_, PyAny>,
    tol: Option<&Bound<'_, PyAny>>,
    max_iter: &Bound<'_, PyAny>,
    restarts: &Bound<'_, PyAny>,
    samples_per_period: &Bound<'_, PyAny>,
) -> PyResult<ShootOptions> {
    let o = ShootOptions {
        period: args::int("period", period, 1, 1000)? as u32,
        tol: args::opt(tol, |v| args::real("tol", v))?
            .unwrap_or(ballscrew::analysis::orbit::newton_tol(p.rel_tol)),
        max_iter: args::int("max_iter", max_iter, 0, u32::MAX as i64)? as u32,
        transient_periods: args::int(
            "transient_periods",
            transient_periods,
            0,
            args::MAX_PERIODS as i64,
        )? as u64,
        max_restarts: args::int("restarts", restarts, 0, 1000)? as u32,
        samples_per_period: args::int("samples_per_period", samples_per_period, 0, 1_000_000)?
            as u32,
        ..ShootOptions::default()
    };
    o.check().map_err(value_error)?;
    Ok(o)
}

#[pymethods]
impl Model {
    /// Model(**params): every parameter by its contract name (SI); a bad name or value raises
    /// ValueError naming the parameter, its value and its range.
    #[new]
    #[pyo3(signature = (**params))]
    fn new(params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut p = Params::default();
        args::set_params(Params::DECLS, &mut p, params)?;
        Ok(Model {
            inner: args::build(p)?,
        })
    }

    /// A copy with some parameters changed.
    #[pyo3(signature = (**params))]
    fn replace(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut p = self.inner.params().clone();
        args::set_params(Params::DECLS, &mut p, params)?;
        Ok(Model {
            inner: args::build(p)?,
        })
    }

    /// Every parameter by name.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        args::params_dict(py, Params::DECLS, self.inner.params())
    }

    /// The calculated parameters (the FMU's): A, K, z_p, c_r, c_a, c_phi_x, c_phi_y, M_hold,
    /// f_nat_1 … f_nat_5.
    fn calculated<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.inner.derived();
        let out = PyDict::new(py);
        for (k, v) in [
            ("A", d.A),
            ("K", d.K),
            ("z_p", d.z_p),
            ("c_r", d.c_r),
            ("c_a", d.c_a),
            ("c_phi_x", d.c_phi_x),
            ("c_phi_y", d.c_phi_y),
            ("M_hold", d.M_hold),
        ] {
            out.set_item(k, v)?;
        }
        for (i, f) in d.f_nat.iter().enumerate() {
            out.set_item(format!("f_nat_{}", i + 1), f)?;
        }
        Ok(out)
    }

    /// The static equilibrium as a state (x, y, z, phi_x, phi_y at rest; ten numbers).
    fn equilibrium<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let mut y = vec![0.0; N_STATE];
        y[..5].copy_from_slice(&self.inner.derived().q_eq);
        array1(py, y)
    }

    /// Natural frequencies (Hz, ascending) and mass-normalised mode shapes (row i belongs to
    /// frequency i; columns x, y, z, phi_x, phi_y) at the static equilibrium.
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.inner.derived();
        let out = PyDict::new(py);
        out.set_item("frequencies", array1(py, d.f_nat.to_vec()))?;
        out.set_item("shapes", array2(py, &d.mode_shapes))?;
        out.set_item("equilibrium", array1(py, d.q_eq.to_vec()))?;
        Ok(out)
    }

    /// Time simulation from t = 0 on the output grid t_k = k·dt_out (k = 0 … n, n·dt_out =
    /// t_end), as an FMU host stepping by dt_out sees it.
    #[pyo3(signature = (t_end, dt_out, inputs=None, progress=None))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        t_end: &Bound<'py, PyAny>,
        dt_out: &Bound<'py, PyAny>,
        inputs: Option<&Bound<'py, PyAny>>,
        progress: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let times = args::output_grid(t_end, dt_out)?;
        let table = input_table(&INPUT_NAMES, inputs, &times)?;
        let mut sim = Simulation::new(self.inner.clone(), 0.0);
        let (states, _) = run_grid(py, &mut sim, &times, table.as_deref(), u64::MAX, progress)?;
        let d = PyDict::new(py);
        d.set_item("time", array1(py, times))?;
        states_and_outputs(&d, &self.inner, &states)?;
        Ok(d)
    }

    /// The command's `ballscrew simulate` run: a transient of whole forcing periods, then
    /// `periods` periods sampled `samples_per_period` times each (the columns of its CSV), and
    /// the Poincaré points.
    #[pyo3(signature = (transient_periods=None, transient_time=None, periods=None, samples_per_period=None))]
    fn response<'py>(
        &self,
        py: Python<'py>,
        transient_periods: Option<&Bound<'py, PyAny>>,
        transient_time: Option<&Bound<'py, PyAny>>,
        periods: Option<&Bound<'py, PyAny>>,
        samples_per_period: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let omega = forced(self.inner.params())?;
        let spp = args::samples_per_period(py, samples_per_period, 64)?;
        let spec = args::RunArgs {
            transient_periods,
            transient_time,
            periods,
        }
        .spec(py, spp, 1)?;
        args::check_transient(&spec, omega)?;
        let model = &self.inner;
        let traj = run_long(py, 0, None, |_| {
            let mut sim = Simulation::new(model.clone(), 0.0);
            poincare::run(&mut sim, &spec)
        })?
        .map_err(args::run_error)?;
        let d = PyDict::new(py);
        d.set_item("time", array1(py, traj.dense_times.clone()))?;
        states_and_outputs(&d, model, &traj.dense)?;
        d.set_item("poincare", array2(py, &traj.poincare))?;
        d.set_item("transient_periods", traj.transient_periods)?;
        d.set_item("omega", traj.omega)?;
        Ok(d)
    }

    /// A periodic orbit by Newton shooting and its Floquet multipliers: the fields of
    /// `ballscrew orbit --json`, with the command's options and defaults. Without
    /// `transient_periods` the transient is the command's rule (5 slowest decay times of the
    /// linearised model, in whole forcing periods); when the orbit found is unstable and
    /// `check` is true, a brute-force run looks for the attracting motion as the command does
    /// (`attracting`, `found_by`, `motion`, `verdict`, `unstable_orbit`).
    #[pyo3(signature = (period=None, transient_periods=None, tol=None, max_iter=None, restarts=None, samples_per_period=None, start=None, check=true))]
    #[allow(clippy::too_many_arguments)]
    fn orbit<'py>(
        &self,
        py: Python<'py>,
        period: Option<&Bound<'py, PyAny>>,
        transient_periods: Option<&Bound<'py, PyAny>>,
        tol: Option<&Bound<'py, PyAny>>,
        max_iter: Option<&Bound<'py, PyAny>>,
        restarts: Option<&Bound<'py, PyAny>>,
        samples_per_period: Option<&Bound<'py, PyAny>>,
        start: Option<&Bound<'py, PyAny>>,
        check: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let p = self.inner.params();
        forced(p)?;
        let d = ShootDefaults::new(py);
        let sys = BallScrew::new(self.inner.clone());
        let rule = attractor::periods_for(attractor::default_transient_time(&sys), sys.omega());
        let rule_periods = rule.into_pyobject(py)?.into_any();
        let opts = shoot_options(
            p,
            period.unwrap_or(&d.period),
            transient_periods.unwrap_or(&rule_periods),
            tol,
            max_iter.unwrap_or(&d.max_iter),
            restarts.unwrap_or(&d.restarts),
            samples_per_period.unwrap_or(&d.samples_per_period),
        )?;
        let start = match args::opt(start, |v| args::state("start", v))? {
            Some(s) => s,
            None => sys.equilibrium(),
        };
        let attractor_opts = AttractorOptions {
            shoot: opts,
            check,
            check_periods: 2 * rule.max(opts.transient_periods),
        };
        let r = run_long(py, 0, None, |_| {
            attractor::find_attractor(&sys, &start, &attractor_opts)
        })?
        .map_err(args::run_error)?;
        let out = orbit_dict(py, &r.result)?;
        out.set_item("attracting", r.attracting)?;
        out.set_item("found_by", &r.found_by)?;
        out.set_item("decay_time", r.decay_time)?;
        out.set_item("transient_time", r.transient_time)?;
        out.set_item("transient_periods", r.transient_periods)?;
        out.set_item("motion", r.motion.as_deref())?;
        out.set_item("lyapunov_per_s", r.lyapunov_per_s)?;
        out.set_item("verdict", r.verdict.as_deref())?;
        out.set_item(
            "unstable_orbit_max_abs_multiplier",
            r.unstable_orbit.as_ref().map(|u| u.max_abs_multiplier),
        )?;
        Ok(out)
    }

    /// Every periodic orbit of `period` forcing periods that the seeds of `ballscrew orbit
    /// --all` reach (rest, up and down sweeps, mirror images, random states), each once with
    /// its stability, multipliers and seeds: the keys of `orbit --all --json`, with the
    /// command's options and defaults.
    #[pyo3(signature = (*, period=None, transient_periods=None, transient_time=None, tol=None, max_iter=None, samples_per_period=None, sweep_steps=None, sweep_span=None, random=None, box_size=None, rng_seed=None))]
    #[allow(clippy::too_many_arguments)]
    fn all_orbits<'py>(
        &self,
        py: Python<'py>,
        period: Option<&Bound<'py, PyAny>>,
        transient_periods: Option<&Bound<'py, PyAny>>,
        transient_time: Option<&Bound<'py, PyAny>>,
        tol: Option<&Bound<'py, PyAny>>,
        max_iter: Option<&Bound<'py, PyAny>>,
        samples_per_period: Option<&Bound<'py, PyAny>>,
        sweep_steps: Option<&Bound<'py, PyAny>>,
        sweep_span: Option<&Bound<'py, PyAny>>,
        random: Option<&Bound<'py, PyAny>>,
        box_size: Option<&Bound<'py, PyAny>>,
        rng_seed: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        forced(self.inner.params())?;
        let int = |v, d| args::int_or(py, v, d);
        let real = |v, d| args::real_or(py, v, d);
        crate::coexist::all_orbits(
            py,
            &self.inner,
            crate::coexist::AllArgs {
                period,
                transient_periods,
                transient_time,
                tol,
                max_iter,
                samples_per_period,
                sweep_steps: &int(sweep_steps, 10),
                sweep_span: &real(sweep_span, 0.1),
                random: &int(random, 8),
                box_size: &real(box_size, 2.0),
                rng_seed: &int(rng_seed, 1),
            },
        )
    }

    fn __repr__(&self) -> String {
        let changed = args::changed(Params::DECLS, self.inner.params(), &Params::default());
        format!("ballscrew.Model({})", changed.join(", "))
    }
}

/// The command's shooting defaults as Python objects (`orbit` and `continue`).
pub struct ShootDefaults<'py> {
    pub period: Bound<'py, PyAny>,
    pub transient_periods: Bound<'py, PyAny>,
    pub max_iter: Bound<'py, PyAny>,
    pub restarts: Bound<'py, PyAny>,
    pub samples_per_period: Bound<'py, PyAny>,
}

impl<'py> ShootDefaults<'py> {
    pub fn new(py: Python<'py>) -> Self {
        let int = |v: i64| v.into_pyobject(py).expect("int").into_any();
        ShootDefaults {
            period: int(1),
            transient_periods: int(20),
            max_iter: int(20),
            restarts: int(3),
            samples_per_period: int(64),
        }
    }
}
