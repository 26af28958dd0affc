//! Arguments from Python, checked before any work (ValueError for a bad value, TypeError for a
//! value of the wrong type), and results to Python (dicts of numpy arrays).

use ballscrew::analysis::poincare::RunSpec;
use ballscrew::model::decl::{self, ParamAccess, ParamDecl};
use ballscrew::model::{Model, ModelError, Params, N_STATE};
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt};

/// A ValueError with `msg`.
pub fn value_error(msg: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(msg.to_string())
}

/// A RuntimeError with `msg` (a run that failed: the solver, shooting, continuation).
pub fn run_error(msg: impl std::fmt::Display) -> PyErr {
    PyRuntimeError::new_err(msg.to_string())
}

/// The contract names of the parameters of `decls`, in declaration order.
pub fn parameter_names<P>(decls: &[ParamDecl<P>]) -> Vec<&'static str> {
    decls.iter().map(|d| d.name).collect()
}

/// Sets parameter `name` of `p` from a Python number or bool through its declaration in
/// `decls`: the declared range check and its message (the FMU's), integers whole, booleans 0/1
/// or True/False. An unknown name lists the valid ones (docs/model.md describes them).
pub fn set_param<P>(
    decls: &'static [ParamDecl<P>],
    p: &mut P,
    name: &str,
    value: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let Some(d) = decl::find(decls, name) else {
        return Err(value_error(format!(
            "unknown parameter `{name}` (see docs/model.md for the names: {})",
            parameter_names(decls).join(", ")
        )));
    };
    let v = if value.is_instance_of::<PyBool>() {
        if value.is_truthy()? {
            1.0
        } else {
            0.0
        }
    } else {
        match value.extract::<f64>() {
            Ok(v) => v,
            Err(_) => {
                return Err(value_error(format!(
                    "parameter `{name}` = {} is invalid: must be a number (range {})",
                    value.repr().map_or("?".into(), |r| r.to_string()),
                    d.range
                )))
            }
        }
    };
    if matches!(d.access, ParamAccess::Boolean(..)) && v != 0.0 && v != 1.0 {
        return Err(value_error(format!(
            "parameter `{name}` = {v} is invalid: must be True or False (1 or 0)"
        )));
    }
    d.set_f64(p, v).map_err(value_error)
}

/// Sets every item of `params` (a dict of name → value) through `decls`.
pub fn set_params<P>(
    decls: &'static [ParamDecl<P>],
    p: &mut P,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<()> {
    if let Some(d) = params {
        for (k, v) in d.iter() {
            let name: String = k
                .extract()
                .map_err(|_| PyTypeError::new_err("parameter names must be strings"))?;
            set_param(decls, p, &name, &v)?;
        }
    }
    Ok(())
}

/// The model of `p` after the cross-parameter rules; every failure is a ValueError (as the
/// command's exit status 2: the parameters admit no model).
pub fn build(p: Params) -> PyResult<Model> {
    p.validate().map_err(value_error)?;
    Model::new(p).map_err(|e: ModelError| value_error(e))
}

/// Every parameter of `p` by name: floats, ints and bools as declared in `decls`.
pub fn params_dict<'py, P>(
    py: Python<'py>,
    decls: &[ParamDecl<P>],
    p: &P,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for decl in decls {
        match decl.access {
            ParamAccess::Real(get, _) => d.set_item(decl.name, get(p))?,
            ParamAccess::Integer(get, _) => d.set_item(decl.name, get(p))?,
            ParamAccess::Boolean(get, _) => d.set_item(decl.name, get(p))?,
        }
    }
    Ok(d)
}

/// The declarations of `decls` with the defaults of `default`: (name, kind, default, unit,
/// range, tunable, description), as `ballscrew.parameters()` lists them.
pub fn declarations<'py, P>(
    py: Python<'py>,
    decls: &[ParamDecl<P>],
    default: &P,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let defaults = params_dict(py, decls, default)?;
    decls
        .iter()
        .map(|d| {
            let row = PyDict::new(py);
            row.set_item("name", d.name)?;
            row.set_item(
                "kind",
                match d.access {
                    ParamAccess::Real(..) => "real",
                    ParamAccess::Integer(..) => "integer",
                    ParamAccess::Boolean(..) => "boolean",
                },
            )?;
            row.set_item("default", defaults.get_item(d.name)?)?;
            row.set_item("unit", d.unit.unwrap_or(""))?;
            row.set_item("range", d.range.to_string())?;
            row.set_item("tunable", d.change == decl::Change::Tunable)?;
            row.set_item("description", d.description)?;
            Ok(row)
        })
        .collect()
}

/// The parameters of `p` that differ from `default`, as `name=value` (for `__repr__`).
pub fn changed<P>(decls: &[ParamDecl<P>], p: &P, default: &P) -> Vec<String> {
    decls
        .iter()
        .filter(|d| d.get_f64(p).to_bits() != d.get_f64(default).to_bits())
        .map(|d| format!("{}={}", d.name, d.get_f64(p)))
        .collect()
}

/// A real argument: any Python number except bool; NaN passes (the checks refuse it).
pub fn real(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    if v.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a number, not a bool"
        )));
    }
    v.extract::<f64>()
        .map_err(|_| PyTypeError::new_err(format!("{name} must be a number, not {}", type_name(v))))
}

/// A finite real argument.
pub fn finite(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let x = real(name, v)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(value_error(format!("{name} = {x} must be finite")))
    }
}

/// An integer argument in `lo..=hi` (ints only, not floats or bools).
pub fn int(name: &str, v: &Bound<'_, PyAny>, lo: i64, hi: i64) -> PyResult<i64> {
    if v.is_instance_of::<PyBool>() || !v.is_instance_of::<PyInt>() {
        // numpy integers are not PyInt but have __index__.
        if !v.is_instance_of::<PyBool>() && !v.is_instance_of::<PyFloat>() {
            if let Ok(i) = v.call_method0("__index__") {
                return int(name, &i, lo, hi);
            }
        }
        return Err(PyTypeError::new_err(format!(
            "{name} must be an integer, not {}",
            type_name(v)
        )));
    }
    match v.extract::<i64>() {
        Ok(i) if (lo..=hi).contains(&i) => Ok(i),
        _ => Err(value_error(format!(
            "{name} = {} must be an integer in {lo}..={hi}",
            v.repr().map_or("?".into(), |r| r.to_string())
        ))),
    }
}

/// An optional argument: `None` stays `None`.
pub fn opt<'py, T>(
    v: Option<&Bound<'py, PyAny>>,
    f: impl FnOnce(&Bound<'py, PyAny>) -> PyResult<T>,
) -> PyResult<Option<T>> {
    match v {
        Some(v) if !v.is_none() => f(v).map(Some),
        _ => Ok(None),
    }
}

fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string())
}

/// A state of ten finite numbers (x … w_y), from any sequence or array.
pub fn state(name: &str, v: &Bound<'_, PyAny>) -> PyResult<[f64; N_STATE]> {
    let bad = || {
        value_error(format!(
            "{name} must be {N_STATE} finite numbers (x, y, z, phi_x, phi_y, v_x, v_y, v_z, w_x, w_y)"
        ))
    };
    let a = float_array(v).map_err(|_| bad())?;
    let a = a.readonly();
    let s = a.as_array();
    if s.ndim() != 1 || s.len() != N_STATE || s.iter().any(|x| !x.is_finite()) {
        return Err(bad());
    }
    Ok(std::array::from_fn(|i| s[i]))
}

/// `numpy.asarray(v, dtype=float64)` as a one-dimensional array, or an error.
pub fn float_array<'py>(v: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let np = v.py().import("numpy")?;
    let a = np.call_method1("asarray", (v, "float64"))?;
    let a = np.call_method1("ascontiguousarray", (a,))?;
    Ok(a.cast_into::<PyArray1<f64>>()?)
}

/// `v` as a vector of floats when it is a 1-D sequence or array of numbers.
pub fn vector(v: &Bound<'_, PyAny>) -> Option<Vec<f64>> {
    let a = float_array(v).ok()?;
    let a = a.readonly();
    let a = a.as_array();
    (a.ndim() == 1).then(|| a.to_vec())
}

/// Most rows (samples) one call returns: bounds the memory a call takes (2e6 rows of the
/// 18 columns of `simulate` are 290 MB).
pub const MAX_SAMPLES: u64 = 2_000_000;

/// The output grid t_k = k·dt_out (k = 0 … n, n·dt_out = t_end) of `simulate`, checked:
/// both finite and > 0, t_end a whole number of steps, at most [`MAX_SAMPLES`] steps.
pub fn output_grid(t_end: &Bound<'_, PyAny>, dt_out: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let t_end = finite("t_end", t_end)?;
    let dt = finite("dt_out", dt_out)?;
    if !(dt > 0.0 && t_end > 0.0) {
        return Err(value_error(format!(
            "t_end = {t_end} s and dt_out = {dt} s must be > 0"
        )));
    }
    let n = (t_end / dt).round();
    if n > MAX_SAMPLES as f64 {
        return Err(value_error(format!(
            "t_end / dt_out = {} output steps is more than {MAX_SAMPLES}",
            t_end / dt
        )));
    }
    let n = (n as u64).max(1);
    if ((n as f64) * dt - t_end).abs() > 1e-9 * t_end {
        return Err(value_error(format!(
            "t_end = {t_end} s is not a whole number of dt_out = {dt} s steps"
        )));
    }
    Ok((0..=n).map(|k| k as f64 * dt).collect())
}

/// Most forcing periods of one run (transient or sampled): bounds a call's work.
pub const MAX_PERIODS: u64 = 10_000_000;

/// The run at each point, checked as the command checks it, and bounded: at most
/// [`MAX_PERIODS`] periods and [`MAX_SAMPLES`] samples per point times `points`.
pub fn run_spec(
    transient_periods: &Bound<'_, PyAny>,
    transient_time: &Bound<'_, PyAny>,
    periods: &Bound<'_, PyAny>,
    samples_per_period: u32,
    points: u64,
) -> PyResult<RunSpec> {
    let max = MAX_PERIODS as i64;
    let transient_periods = int("transient_periods", transient_periods, 0, max)? as u64;
    let transient_time = real("transient_time", transient_time)?;
    if !(transient_time >= 0.0 && transient_time.is_finite()) {
        return Err(value_error(format!(
            "transient_time = {transient_time} must be finite and >= 0"
        )));
    }
    let periods = int("periods", periods, 1, max)? as u64;
    let rows = periods
        .saturating_mul(samples_per_period.max(1) as u64)
        .saturating_mul(points.max(1));
    if rows > MAX_SAMPLES {
        return Err(value_error(format!(
            "{points} point(s) × {periods} periods × {} samples is more than {MAX_SAMPLES} samples",
            samples_per_period.max(1)
        )));
    }
    Ok(RunSpec {
        transient_periods,
        transient_time,
        periods,
        samples_per_period,
        tail: 10,
    })
}

/// A run's transient and sampled periods as given from Python; `None` takes the command's
/// defaults (300 transient periods, no transient time, 100 sampled periods).
#[derive(Clone, Copy)]
pub struct RunArgs<'a, 'py> {
    /// Transient in forcing periods.
    pub transient_periods: Option<&'a Bound<'py, PyAny>>,
    /// Transient in seconds (the larger of the two, in whole periods).
    pub transient_time: Option<&'a Bound<'py, PyAny>>,
    /// Sampled periods after the transient.
    pub periods: Option<&'a Bound<'py, PyAny>>,
}

impl<'py> RunArgs<'_, 'py> {
    /// The run at each of `points` points sampled `samples_per_period` times per period,
    /// checked and bounded as [`run_spec`].
    pub fn spec(&self, py: Python<'py>, samples_per_period: u32, points: u64) -> PyResult<RunSpec> {
        run_spec(
            &int_or(py, self.transient_periods, 300),
            &real_or(py, self.transient_time, 0.0),
            &int_or(py, self.periods, 100),
            samples_per_period,
            points,
        )
    }
}

/// Samples per forcing period: `v`, or `default` when not given; 2 … 1e6.
pub fn samples_per_period<'py>(
    py: Python<'py>,
    v: Option<&Bound<'py, PyAny>>,
    default: i64,
) -> PyResult<u32> {
    Ok(int("samples_per_period", &int_or(py, v, default), 2, 1_000_000)? as u32)
}

/// The transient of `run` at `omega`, bounded by [`MAX_PERIODS`].
pub fn check_transient(run: &RunSpec, omega: f64) -> PyResult<()> {
    if run.transient_time * omega / std::f64::consts::TAU > MAX_PERIODS as f64 {
        return Err(value_error(format!(
            "transient_time = {} s is more than {MAX_PERIODS} forcing periods at exc_omega = {omega} rad/s",
            run.transient_time
        )));
    }
    Ok(())
}

/// A 1-D float array.
pub fn array1<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// An (rows × N) float array from rows.
pub fn array2<'py, const N: usize>(
    py: Python<'py>,
    rows: &[[f64; N]],
) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    let a = Array2::from_shape_vec((rows.len(), N), flat).expect("rows × N elements");
    PyArray2::from_owned_array(py, a)
}

/// Column `i` of rows as a float array.
pub fn column<'py, const N: usize>(
    py: Python<'py>,
    rows: &[[f64; N]],
    i: usize,
) -> Bound<'py, PyArray1<f64>> {
    array1(py, rows.iter().map(|r| r[i]).collect())
}

/// `v`, or the integer `default` when not given.
pub fn int_or<'py>(
    py: Python<'py>,
    v: Option<&Bound<'py, PyAny>>,
    default: i64,
) -> Bound<'py, PyAny> {
    match v {
        Some(v) => v.clone(),
        None => default.into_pyobject(py).expect("int").into_any(),
    }
}

/// `v`, or the float `default` when not given.
pub fn real_or<'py>(
    py: Python<'py>,
    v: Option<&Bound<'py, PyAny>>,
    default: f64,
) -> Bound<'py, PyAny> {
    match v {
        Some(v) => v.clone(),
        None => default.into_pyobject(py).expect("float").into_any(),
    }
}
