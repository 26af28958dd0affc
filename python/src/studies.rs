//! The module functions: the command's sweeps and studies (`bifurcation`, `frf`, `classify`,
//! `map`, `continue`) and the Lyapunov exponent at one point, with the command's options,
//! defaults and checks, results as dicts of numpy arrays with the command's column names.

use crate::args::{self, array1, array2, column, int_or, value_error, RunArgs};
use crate::model::{multipliers, orbit_dict, shoot_options, Model, ShootDefaults};
use crate::run::run_long;
use ballscrew::analysis::attractor;
use ballscrew::analysis::branches::{seeded_search_from, sweep_seed_states, SeedOutcome};
use ballscrew::analysis::classify::{self as motion, Metric};
use ballscrew::analysis::continuation::{
    self, BallScrewFamily, Branch, ContError, ContOptions, Family, Locate,
};
use ballscrew::analysis::map::{Axis, ClassifyOptions, MapSpec};
use ballscrew::analysis::orbit::{ForcedSystem, ShootOptions, BALLSCREW_AUG};
use ballscrew::analysis::poincare;
use ballscrew::analysis::rms::rms;
use ballscrew::analysis::setter::{self, Kind};
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use ballscrew::analysis::sweep::{self, Mode, PointResult, SweepSpec};
use ballscrew::model::{Params, N_STATE, STATE_NAMES};
use ballscrew::simulation::Simulation;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::f64::consts::TAU;
use std::ops::Range;

/// Most points of one sweep, map or seeded search (their results are held in memory).
const MAX_POINTS: i64 = 1_000_000;

fn base_params(model: Option<PyRef<'_, Model>>) -> Params {
    model.map_or_else(Params::default, |m| m.inner.params().clone())
}

/// A swept parameter: real or integer, not boolean.
fn swept(what: &str, name: &str) -> PyResult<()> {
    match setter::kind(name) {
        None => Err(value_error(format!(
            "{what}: unknown parameter `{name}` (see docs/model.md for the names)"
        ))),
        Some(Kind::Boolean) => Err(value_error(format!(
            "{what}: parameter `{name}` is a boolean and cannot be swept"
        ))),
        _ => Ok(()),
    }
}

/// `shard = (k, n)`: contiguous block k (1-based) of n, as `--shard K/N`.
fn shard_range(shard: Option<&Bound<'_, PyAny>>, points: usize) -> PyResult<Range<usize>> {
    let Some(s) = shard.filter(|s| !s.is_none()) else {
        return Ok(0..points);
    };
    let bad = || value_error("shard must be a pair (k, n) with 1 <= k <= n");
    let (k, n): (Bound<'_, PyAny>, Bound<'_, PyAny>) = s.extract().map_err(|_| bad())?;
    let n = args::int("shard n", &n, 1, MAX_POINTS)? as usize;
    let k = args::int("shard k", &k, 1, n as i64)? as usize;
    Ok(sweep::shard_range(points, k, n))
}

/// The sweep of `bifurcation`, `spectrum3d`, `frf` and `classify`, checked as the command
/// checks it: `points` values (default 100) of `param`, each run as `run` says with
/// `samples_per_period` samples per period, `runs` runs per point (bounding the samples).
#[allow(clippy::too_many_arguments)]
fn sweep_spec<'py>(
    py: Python<'py>,
    model: Option<PyRef<'_, Model>>,
    param: &str,
    (from, to): (&Bound<'py, PyAny>, &Bound<'py, PyAny>),
    points: Option<&Bound<'py, PyAny>>,
    mode: &str,
    run: RunArgs<'_, 'py>,
    samples_per_period: u32,
    runs: u64,
) -> PyResult<SweepSpec> {
    let points = args::int("points", &int_or(py, points, 100), 1, MAX_POINTS)? as usize;
    let run = run.spec(py, samples_per_period, runs * points as u64)?;
    swept("param", param)?;
    let from = args::finite("from_", from)?;
    let to = args::finite("to", to)?;
    let mode = match mode {
        "fresh" => Mode::Fresh,
        "up" => Mode::Up,
        "down" => Mode::Down,
        m => return Err(value_error(format!("mode `{m}` must be fresh, up or down"))),
    };
    let spec = SweepSpec {
        base: base_params(model),
        param: param.to_string(),
        values: sweep::linspace(from, to, points),
        mode,
        run,
    };
    for i in [0, points - 1] {
        let m = spec.point_model(i).map_err(value_error)?;
        args::check_transient(&spec.run, m.params().exc_omega)?;
    }
    Ok(spec)
}

/// The motion classification options of `classify` and `map` (the command's defaults), with
/// `max_period` at least `min_period`.
fn classify_options<'py>(
    py: Python<'py>,
    tol: f64,
    max_period: Option<&Bound<'py, PyAny>>,
    min_period: i64,
    lyapunov_periods: Option<&Bound<'py, PyAny>>,
    lyapunov_threshold: f64,
) -> PyResult<ClassifyOptions> {
    if tol.is_nan() || tol <= 0.0 {
        return Err(value_error(format!("tol = {tol} must be > 0")));
    }
    if !lyapunov_threshold.is_finite() {
        return Err(value_error("lyapunov_threshold must be finite"));
    }
    let max_period = int_or(py, max_period, 16);
    let lyapunov_periods = int_or(py, lyapunov_periods, 200);
    Ok(ClassifyOptions {
        tol,
        max_period: args::int("max_period", &max_period, min_period, 100_000)? as usize,
        lyapunov_periods: args::int(
            "lyapunov_periods",
            &lyapunov_periods,
            0,
            args::MAX_PERIODS as i64,
        )? as u64,
        lyapunov_threshold,
    })
}

fn run_sweep(
    py: Python<'_>,
    spec: &SweepSpec,
    range: Range<usize>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<PointResult>> {
    run_long(py, range.len() as u64, progress, |w| {
        spec.run(range.clone(), &|| w.tick())
    })?
    .map_err(args::run_error)
}

fn metric_of(r: &PointResult) -> Metric {
    let m = &r.model;
    Metric::new(
        &r.trajectory.poincare,
        &m.derived().q_eq,
        m.params().exc_omega,
        0.5 * m.params().d_m,
    )
}

/// Poincaré samples of the states against a swept parameter (`ballscrew bifurcation`): the
/// columns of its CSV (`param`, `sample`, x … w_y, one row per sample), `values` (the swept
/// values) and `poincare` (points × periods × 10).
#[pyfunction]
#[pyo3(signature = (model=None, from_=None, to=None, points=None, *, param="exc_omega", mode="fresh", transient_periods=None, transient_time=None, periods=None, shard=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn bifurcation<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    from_: Option<&Bound<'py, PyAny>>,
    to: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    param: &str,
    mode: &str,
    transient_periods: Option<&Bound<'py, PyAny>>,
    transient_time: Option<&Bound<'py, PyAny>>,
    periods: Option<&Bound<'py, PyAny>>,
    shard: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let run = RunArgs {
        transient_periods,
        transient_time,
        periods,
    };
    let spec = sweep_spec(
        py,
        model,
        param,
        range_args(from_, to)?,
        points,
        mode,
        run,
        0,
        1,
    )?;
    let range = shard_range(shard, spec.values.len())?;
    let results = run_sweep(py, &spec, range, progress)?;
    let d = PyDict::new(py);
    let rows: Vec<[f64; N_STATE]> = results
        .iter()
        .flat_map(|r| r.trajectory.poincare.iter().copied())
        .collect();
    d.set_item(
        "param",
        array1(
            py,
            results
                .iter()
                .flat_map(|r| std::iter::repeat_n(r.value, r.trajectory.poincare.len()))
                .collect(),
        ),
    )?;
    d.set_item(
        "sample",
        PyArray1::from_vec(
            py,
            results
                .iter()
                .flat_map(|r| 1..=r.trajectory.poincare.len() as u64)
                .collect::<Vec<u64>>(),
        ),
    )?;
    for (i, name) in STATE_NAMES.iter().enumerate() {
        d.set_item(name, column(py, &rows, i))?;
    }
    d.set_item("name", param)?;
    d.set_item(
        "values",
        array1(py, results.iter().map(|r| r.value).collect()),
    )?;
    let per = results.first().map_or(0, |r| r.trajectory.poincare.len());
    let np = py.import("numpy")?;
    let cube = np.call_method1(
        "reshape",
        (array2(py, &rows), (results.len(), per, N_STATE)),
    )?;
    d.set_item("poincare", cube)?;
    Ok(d)
}

/// The amplitude spectrum of one coordinate at each point of a sweep (`ballscrew
/// spectrum3d`): the columns of its CSV (`param`, `freq_hz`, `amplitude`, one row per bin up
/// to `fmax_hz`, 0 = Nyquist), and `spectra` (one record per point: `value`, `freq_hz`,
/// `amplitude`). The run samples `samples_per_period` times per forcing period; `window` is
/// "rect" (exact for the forcing's harmonics) or "hann".
#[pyfunction]
#[pyo3(signature = (model=None, from_=None, to=None, points=None, *, param="exc_omega", mode="fresh", coord="z", samples_per_period=None, fmax_hz=0.0, window="rect", transient_periods=None, transient_time=None, periods=None, shard=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn spectrum3d<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    from_: Option<&Bound<'py, PyAny>>,
    to: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    param: &str,
    mode: &str,
    coord: &str,
    samples_per_period: Option<&Bound<'py, PyAny>>,
    fmax_hz: f64,
    window: &str,
    transient_periods: Option<&Bound<'py, PyAny>>,
    transient_time: Option<&Bound<'py, PyAny>>,
    periods: Option<&Bound<'py, PyAny>>,
    shard: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (from, to) = range_args(from_, to)?;
    let Some(c) = STATE_NAMES.iter().position(|n| *n == coord) else {
        return Err(value_error(format!(
            "coord `{coord}` is not a state (one of {})",
            STATE_NAMES.join(", ")
        )));
    };
    let window = match window {
        "rect" => Window::Rectangular,
        "hann" => Window::Hann,
        w => return Err(value_error(format!("window `{w}` must be rect or hann"))),
    };
    if fmax_hz.is_nan() {
        return Err(value_error("fmax_hz must be a number (0: Nyquist)"));
    }
    let spp = args::samples_per_period(py, samples_per_period, 32)?;
    let run = RunArgs {
        transient_periods,
        transient_time,
        periods,
    };
    let spec = sweep_spec(py, model, param, (from, to), points, mode, run, spp, 1)?;
    let range = shard_range(shard, spec.values.len())?;
    let results = run_sweep(py, &spec, range, progress)?;
    let (mut value, mut freq, mut amp) = (Vec::new(), Vec::new(), Vec::new());
    let spectra = PyList::empty(py);
    for r in &results {
        let x: Vec<f64> = r.trajectory.dense.iter().map(|y| y[c]).collect();
        let dt = TAU / r.trajectory.omega / spp as f64;
        let s = amplitude_spectrum(&x, dt, window);
        let (f, a): (Vec<f64>, Vec<f64>) = s
            .freq_hz
            .iter()
            .zip(&s.amplitude)
            .filter(|(f, _)| fmax_hz <= 0.0 || **f <= fmax_hz)
            .map(|(f, a)| (*f, *a))
            .unzip();
        value.extend(std::iter::repeat_n(r.value, f.len()));
        freq.extend_from_slice(&f);
        amp.extend_from_slice(&a);
        let one = PyDict::new(py);
        one.set_item("value", r.value)?;
        one.set_item("freq_hz", array1(py, f))?;
        one.set_item("amplitude", array1(py, a))?;
        spectra.append(one)?;
    }
    let d = PyDict::new(py);
    d.set_item("param", array1(py, value))?;
    d.set_item("freq_hz", array1(py, freq))?;
    d.set_item("amplitude", array1(py, amp))?;
    d.set_item("name", param)?;
    d.set_item("coord", coord)?;
    d.set_item("spectra", spectra)?;
    Ok(d)
}

fn range_args<'a, 'py>(
    from: Option<&'a Bound<'py, PyAny>>,
    to: Option<&'a Bound<'py, PyAny>>,
) -> PyResult<(&'a Bound<'py, PyAny>, &'a Bound<'py, PyAny>)> {
    match (from, to) {
        (Some(f), Some(t)) => Ok((f, t)),
        _ => Err(pyo3::exceptions::PyTypeError::new_err(
            "from_ and to are required",
        )),
    }
}

/// The RMS amplitude-frequency curve (`ballscrew frf`): method "brute" sweeps ω up and down
/// (direction "up"/"down"); method "continuation" follows the period-1 branch from `from_`
/// (direction "stable"/"unstable"), or with `seeds=N` the stable branches over the range by
/// the multi-start search. Columns `direction`, `exc_omega`, `rms_x` … `rms_phi_y`.
#[pyfunction]
#[pyo3(signature = (model=None, from_=None, to=None, points=None, *, method="brute", seeds=None, sweep_points=None, transient_periods=None, transient_time=None, periods=None, samples_per_period=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn frf<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    from_: Option<&Bound<'py, PyAny>>,
    to: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    method: &str,
    seeds: Option<&Bound<'py, PyAny>>,
    sweep_points: Option<&Bound<'py, PyAny>>,
    transient_periods: Option<&Bound<'py, PyAny>>,
    transient_time: Option<&Bound<'py, PyAny>>,
    periods: Option<&Bound<'py, PyAny>>,
    samples_per_period: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let sweep_points = sweep_points_arg(sweep_points, seeds.is_some())?;
    let (from, to) = range_args(from_, to)?;
    let mut direction: Vec<&'static str> = Vec::new();
    let mut omega = Vec::new();
    let mut rms_rows: Vec<[f64; 5]> = Vec::new();
    match method {
        "brute" => {
            if args::opt(seeds, |_| Ok(()))?.is_some() {
                return Err(value_error("seeds needs method=\"continuation\""));
            }
            let spp = args::samples_per_period(py, samples_per_period, 32)?;
            let run = RunArgs {
                transient_periods,
                transient_time,
                periods,
            };
            let up = sweep_spec(
                py,
                model,
                "exc_omega",
                (from, to),
                points,
                "up",
                run,
                spp,
                2,
            )?;
            let down = SweepSpec {
                mode: Mode::Down,
                ..up.clone()
            };
            let range = 0..up.values.len();
            let (ru, rd) = run_long(py, 2 * range.len() as u64, progress, |w| {
                rayon::join(
                    || up.run(range.clone(), &|| w.tick()),
                    || down.run(range.clone(), &|| w.tick()),
                )
            })?;
            let (ru, rd) = (ru.map_err(args::run_error)?, rd.map_err(args::run_error)?);
            for (name, rs) in [("up", &ru), ("down", &rd)] {
                for r in rs {
                    direction.push(name);
                    omega.push(r.value);
                    rms_rows.push(std::array::from_fn(|i| {
                        rms(&r.trajectory.dense.iter().map(|y| y[i]).collect::<Vec<_>>())
                    }));
                }
            }
        }
        "continuation" => {
            let from = args::finite("from_", from)?;
            let to = args::finite("to", to)?;
            if !(from > 0.0 && to > 0.0) || from == to {
                return Err(value_error(
                    "from_ and to must be finite, > 0 and different",
                ));
            }
            let seeds = args::opt(seeds, |v| args::int("seeds", v, 1, MAX_POINTS))?;
            let mut base = base_params(model);
            base.exc_omega = from;
            base.validate().map_err(value_error)?;
            let fam = BallScrewFamily::new(base.clone(), "exc_omega").map_err(value_error)?;
            let sys0 = fam.at(from).map_err(value_error)?;
            let opts = ContOptions {
                from,
                to,
                shoot: ShootOptions {
                    tol: ballscrew::analysis::orbit::newton_tol(base.rel_tol),
                    // As the command: one branch after the transient rule, the seeds after
                    // their short default transient.
                    transient_periods: match seeds {
                        Some(_) => ShootOptions::default().transient_periods,
                        None => attractor::periods_for(
                            attractor::default_transient_time(&sys0),
                            sys0.omega(),
                        ),
                    },
                    ..ShootOptions::default()
                },
                ..ContOptions::default()
            };
            let runs: Vec<Branch<N_STATE>> = match seeds {
                None => vec![run_long(py, 0, progress, |w| {
                    continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(
                        &fam,
                        &sys0.equilibrium(),
                        &opts,
                        &|_| w.tick(),
                    )
                })?
                .map_err(args::run_error)?],
                Some(n) => {
                    let opts = ContOptions {
                        locate: Locate::StabilityChanges,
                        ..opts
                    };
                    run_long(py, 0, progress, |w| {
                        let states = sweep_states(&base, "exc_omega", (from, to), sweep_points, 1)?;
                        seeded_search_from(&fam, n as usize, None, &states, &opts, &|_| w.tick())
                            .map_err(search_error)
                    })??
                    .branches
                }
            };
            for p in runs.iter().flat_map(|b| &b.points) {
                direction.push(if p.orbit.stable { "stable" } else { "unstable" });
                omega.push(p.param);
                rms_rows.push(std::array::from_fn(|i| p.orbit.rms[i]));
            }
        }
        m => {
            return Err(value_error(format!(
                "method `{m}` must be brute or continuation"
            )))
        }
    }
    let d = PyDict::new(py);
    d.set_item("direction", PyList::new(py, direction)?)?;
    d.set_item("exc_omega", array1(py, omega))?;
    for (i, name) in STATE_NAMES.iter().take(5).enumerate() {
        d.set_item(format!("rms_{name}"), column(py, &rms_rows, i))?;
    }
    Ok(d)
}

/// The motion type at each point of a sweep (`ballscrew classify`): columns `param`,
/// `motion` ("period-n", "quasi-periodic", "chaotic", "aperiodic"), `period` (0 where none),
/// `lyapunov_per_s` (NaN where not computed), `amplitude_m`, `drift`.
#[pyfunction]
#[pyo3(signature = (model=None, from_=None, to=None, points=None, *, param="exc_omega", mode="fresh", transient_periods=None, transient_time=None, periods=None, tol=1e-4, max_period=None, lyapunov_periods=None, lyapunov_threshold=0.01, shard=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn classify<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    from_: Option<&Bound<'py, PyAny>>,
    to: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    param: &str,
    mode: &str,
    transient_periods: Option<&Bound<'py, PyAny>>,
    transient_time: Option<&Bound<'py, PyAny>>,
    periods: Option<&Bound<'py, PyAny>>,
    tol: f64,
    max_period: Option<&Bound<'py, PyAny>>,
    lyapunov_periods: Option<&Bound<'py, PyAny>>,
    lyapunov_threshold: f64,
    shard: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let range = range_args(from_, to)?;
    let ClassifyOptions {
        tol,
        max_period,
        lyapunov_periods: lyap_periods,
        lyapunov_threshold,
    } = classify_options(py, tol, max_period, 1, lyapunov_periods, lyapunov_threshold)?;
    let run = RunArgs {
        transient_periods,
        transient_time,
        periods,
    };
    let spec = sweep_spec(py, model, param, range, points, mode, run, 0, 1)?;
    let range = shard_range(shard, spec.values.len())?;
    let total = 2 * range.len() as u64;
    let rows = run_long(py, total, progress, |w| {
        use rayon::prelude::*;
        let results = spec
            .run(range.clone(), &|| w.tick())
            .map_err(|e| e.to_string())?;
        let rows: Vec<Result<_, String>> = results
            .par_iter()
            .map(|r| {
                let metric = metric_of(r);
                let period = motion::period(&r.trajectory.poincare, &metric, tol, max_period);
                let omega = r.model.params().exc_omega;
                let lyap = if period.is_none() && lyap_periods > 0 {
                    Some(
                        motion::model_lyapunov(
                            &r.model,
                            &r.last_state,
                            metric.amplitude,
                            lyap_periods,
                        )
                        .map_err(|e| format!("Lyapunov at {} = {}: {e}", spec.param, r.value))?,
                    )
                } else {
                    None
                };
                let motion = motion::classify(period, lyap, lyapunov_threshold * omega / TAU);
                let drift = motion::drift(&r.trajectory.tail, &r.trajectory.poincare, &metric);
                w.tick();
                Ok((
                    r.value,
                    motion.label(),
                    period,
                    lyap,
                    metric.amplitude,
                    drift,
                ))
            })
            .collect();
        Ok::<_, String>(rows)
    })?
    .map_err(args::run_error)?;
    let rows: Vec<_> = rows
        .into_iter()
        .collect::<Result<_, String>>()
        .map_err(args::run_error)?;
    let d = PyDict::new(py);
    d.set_item("param", array1(py, rows.iter().map(|r| r.0).collect()))?;
    d.set_item("motion", PyList::new(py, rows.iter().map(|r| r.1.clone()))?)?;
    d.set_item(
        "period",
        PyArray1::from_vec(py, rows.iter().map(|r| r.2.unwrap_or(0) as i64).collect()),
    )?;
    d.set_item(
        "lyapunov_per_s",
        array1(py, rows.iter().map(|r| r.3.unwrap_or(f64::NAN)).collect()),
    )?;
    d.set_item(
        "amplitude_m",
        array1(py, rows.iter().map(|r| r.4).collect()),
    )?;
    d.set_item("drift", array1(py, rows.iter().map(|r| r.5).collect()))?;
    d.set_item("name", param)?;
    Ok(d)
}

/// The largest Lyapunov exponent at one operating point, as `classify` computes it: a run of
/// the transient and `sampled_periods` periods from the equilibrium (its Poincaré points give
/// the amplitude that scales the separation), then the estimate over `periods` forcing periods
/// from the last state.
#[pyfunction]
#[pyo3(signature = (model=None, *, periods=None, transient_periods=None, transient_time=None, sampled_periods=None, progress=None))]
pub fn lyapunov<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    periods: Option<&Bound<'py, PyAny>>,
    transient_periods: Option<&Bound<'py, PyAny>>,
    transient_time: Option<&Bound<'py, PyAny>>,
    sampled_periods: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let p = base_params(model);
    let m = args::build(p)?;
    let omega = m.params().exc_omega;
    if omega.is_nan() || omega <= 0.0 {
        return Err(value_error(format!(
            "parameter `exc_omega` = {omega} is invalid: this needs exc_omega > 0"
        )));
    }
    let lyap_periods = args::int(
        "periods",
        &int_or(py, periods, 200),
        1,
        args::MAX_PERIODS as i64,
    )? as u64;
    let run = RunArgs {
        transient_periods,
        transient_time,
        periods: sampled_periods,
    }
    .spec(py, 0, 1)?;
    args::check_transient(&run, omega)?;
    let (lambda, amplitude) = run_long(py, 0, progress, |_| {
        let mut sim = Simulation::new(m.clone(), 0.0);
        let traj = poincare::run(&mut sim, &run)?;
        let metric = Metric::new(
            &traj.poincare,
            &m.derived().q_eq,
            omega,
            0.5 * m.params().d_m,
        );
        let l = motion::model_lyapunov(&m, sim.state(), metric.amplitude, lyap_periods)?;
        Ok::<_, ballscrew::solver::SolverError>((l, metric.amplitude))
    })?
    .map_err(args::run_error)?;
    let d = PyDict::new(py);
    d.set_item("lyapunov_per_s", lambda)?;
    d.set_item("nepers_per_period", lambda * TAU / omega)?;
    d.set_item("amplitude_m", amplitude)?;
    Ok(d)
}

/// An axis `(name, from, to, points)` of `map`.
fn axis(what: &str, v: &Bound<'_, PyAny>) -> PyResult<(String, f64, f64, usize)> {
    let bad = || {
        value_error(format!(
            "{what} must be (name, from, to, points), e.g. (\"exc_omega\", 500.0, 12000.0, 100)"
        ))
    };
    let (name, from, to, points): (
        Bound<'_, PyAny>,
        Bound<'_, PyAny>,
        Bound<'_, PyAny>,
        Bound<'_, PyAny>,
    ) = v.extract().map_err(|_| bad())?;
    let name: String = name.extract().map_err(|_| bad())?;
    match setter::kind(&name) {
        None => {
            return Err(value_error(format!(
                "{what}: unknown parameter `{name}` (see docs/model.md for the names)"
            )))
        }
        Some(Kind::Boolean) => {
            return Err(value_error(format!(
                "{what}: parameter `{name}` is a boolean and cannot be mapped"
            )))
        }
        _ => {}
    }
    let from = args::finite(&format!("{what} from"), &from)?;
    let to = args::finite(&format!("{what} to"), &to)?;
    let points = args::int(&format!("{what} points"), &points, 1, MAX_POINTS)? as usize;
    Ok((name, from, to, points))
}

/// The motion type and amplitude on a grid of two parameters (`ballscrew map`): columns
/// `point`, `ix`, `iy`, the two parameter names, `motion`, `period` (0 where none),
/// `lyapunov_per_s` (NaN where not computed), `amplitude_m`, `drift`.
#[pyfunction]
#[pyo3(signature = (model=None, x=None, y=None, *, transient_periods=None, transient_time=None, periods=None, tol=1e-4, max_period=None, lyapunov_periods=None, lyapunov_threshold=0.01, shard=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn map<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    x: Option<&Bound<'py, PyAny>>,
    y: Option<&Bound<'py, PyAny>>,
    transient_periods: Option<&Bound<'py, PyAny>>,
    transient_time: Option<&Bound<'py, PyAny>>,
    periods: Option<&Bound<'py, PyAny>>,
    tol: f64,
    max_period: Option<&Bound<'py, PyAny>>,
    lyapunov_periods: Option<&Bound<'py, PyAny>>,
    lyapunov_threshold: f64,
    shard: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (Some(x), Some(y)) = (x, y) else {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "map needs x and y: (name, from, to, points)",
        ));
    };
    let (xn, x0, x1, nx) = axis("x", x)?;
    let (yn, y0, y1, ny) = axis("y", y)?;
    if xn == yn {
        return Err(value_error(format!(
            "x and y are both `{xn}`: map two different parameters"
        )));
    }
    let cells = (nx as u64).saturating_mul(ny as u64);
    let classify = classify_options(py, tol, max_period, 0, lyapunov_periods, lyapunov_threshold)?;
    let run = RunArgs {
        transient_periods,
        transient_time,
        periods,
    };
    let spec = MapSpec {
        base: base_params(model),
        x: Axis::linspace(&xn, x0, x1, nx),
        y: Axis::linspace(&yn, y0, y1, ny),
        run: run.spec(py, 0, 1)?,
        classify,
    };
    for k in spec.corners() {
        let m = spec.point_model(k).map_err(value_error)?;
        args::check_transient(&spec.run, m.params().exc_omega)?;
    }
    let range = shard_range(shard, spec.len())?;
    if range.len() as u64 * spec.run.periods > args::MAX_SAMPLES * 10 || cells > 1_000_000_000 {
        return Err(value_error(format!(
            "{nx} × {ny} points is too many for one call: run the map in shards (shard=(k, n))"
        )));
    }
    let pts = run_long(py, range.len() as u64, progress, |w| {
        spec.run(range.clone(), &|| w.tick())
    })?
    .map_err(args::run_error)?;
    let d = PyDict::new(py);
    let ints = |f: &dyn Fn(&ballscrew::analysis::map::MapPoint) -> i64| {
        PyArray1::from_vec(py, pts.iter().map(f).collect::<Vec<i64>>())
    };
    d.set_item("point", ints(&|p| p.index as i64))?;
    d.set_item("ix", ints(&|p| p.ix as i64))?;
    d.set_item("iy", ints(&|p| p.iy as i64))?;
    d.set_item(&xn, array1(py, pts.iter().map(|p| p.x).collect()))?;
    d.set_item(&yn, array1(py, pts.iter().map(|p| p.y).collect()))?;
    d.set_item(
        "motion",
        PyList::new(py, pts.iter().map(|p| p.motion.label()))?,
    )?;
    d.set_item("period", ints(&|p| p.period.unwrap_or(0) as i64))?;
    d.set_item(
        "lyapunov_per_s",
        array1(
            py,
            pts.iter().map(|p| p.lyapunov.unwrap_or(f64::NAN)).collect(),
        ),
    )?;
    d.set_item(
        "amplitude_m",
        array1(py, pts.iter().map(|p| p.amplitude).collect()),
    )?;
    d.set_item("drift", array1(py, pts.iter().map(|p| p.drift).collect()))?;
    d.set_item("x_name", xn)?;
    d.set_item("y_name", yn)?;
    Ok(d)
}

/// Bad settings found by the search are argument errors, as in the command.
/// `sweep_points=K` (`--sweep-points`): 0 or None for none; it needs `seeds`.
fn sweep_points_arg(v: Option<&Bound<'_, PyAny>>, seeded: bool) -> PyResult<usize> {
    let k = args::opt(v, |v| args::int("sweep_points", v, 0, 10_000))?.unwrap_or(0) as usize;
    if k > 0 && !seeded {
        return Err(value_error(
            "sweep_points seeds the multi-start search: it needs seeds",
        ));
    }
    Ok(k)
}

/// The start states of `sweep_points=K` (none for 0): brute-force sweeps up and down.
fn sweep_states(
    base: &ballscrew::model::Params,
    param: &str,
    range: (f64, f64),
    points: usize,
    period: u32,
) -> PyResult<Vec<(f64, ballscrew::model::State)>> {
    if points == 0 {
        return Ok(Vec::new());
    }
    sweep_seed_states(base, param, range, points, period)
        .map_err(|e| value_error(format!("sweep_points: {e}")))
}

fn search_error(e: ContError) -> PyErr {
    match e {
        ContError::Orbit(o) => value_error(o),
        e => args::run_error(e),
    }
}

/// A branch of periodic orbits by pseudo-arclength continuation with its bifurcations
/// (`ballscrew continue`), or with `seeds=N` the stable branches over the range by the
/// multi-start search. The points as the columns of `continue --out` (`param`, `arclength`,
/// `stable`, `max_abs_multiplier`, `amp_x` …, `rms_x` …, x … w_y) and `branch` (the run each
/// point belongs to); `branches` (one record per run); `bifurcations` (the records of
/// `--bifurcations`, with their `branch`); `seeds` (parameter, outcome) with `seeds=N`.
#[pyfunction]
#[pyo3(signature = (model=None, from_=None, to=None, *, param="exc_omega", step=0.01, max_step=0.05, min_step=1e-6, max_points=None, locate_tol=1e-6, stop_unstable=None, seeds=None, seed_transient=None, sweep_points=None, locate="all", detect=true, window_check=true, switch=false, period=None, transient_periods=None, tol=None, max_iter=None, restarts=None, samples_per_period=None, start=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn continue_branch<'py>(
    py: Python<'py>,
    model: Option<PyRef<'py, Model>>,
    from_: Option<&Bound<'py, PyAny>>,
    to: Option<&Bound<'py, PyAny>>,
    param: &str,
    step: f64,
    max_step: f64,
    min_step: f64,
    max_points: Option<&Bound<'py, PyAny>>,
    locate_tol: f64,
    stop_unstable: Option<f64>,
    seeds: Option<&Bound<'py, PyAny>>,
    seed_transient: Option<f64>,
    sweep_points: Option<&Bound<'py, PyAny>>,
    locate: &str,
    detect: bool,
    window_check: bool,
    switch: bool,
    period: Option<&Bound<'py, PyAny>>,
    transient_periods: Option<&Bound<'py, PyAny>>,
    tol: Option<&Bound<'py, PyAny>>,
    max_iter: Option<&Bound<'py, PyAny>>,
    restarts: Option<&Bound<'py, PyAny>>,
    samples_per_period: Option<&Bound<'py, PyAny>>,
    start: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (from, to) = range_args(from_, to)?;
    let mut base = base_params(model);
    match setter::kind(param) {
        Some(Kind::Real) => {}
        Some(_) => {
            return Err(value_error(format!(
                "param `{param}` is not a real parameter"
            )))
        }
        None => {
            return Err(value_error(format!(
                "param: unknown parameter `{param}` (see docs/model.md for the names)"
            )))
        }
    }
    let from = args::finite("from_", from)?;
    let to = args::finite("to", to)?;
    if from == to {
        return Err(value_error("from_ and to must be finite and different"));
    }
    let locate = match locate {
        "all" => Locate::All,
        "stability" => Locate::StabilityChanges,
        l => {
            return Err(value_error(format!(
                "locate `{l}` must be all or stability"
            )))
        }
    };
    setter::set_value(&mut base, param, from).map_err(value_error)?;
    base.validate().map_err(value_error)?;
    if base.exc_omega.is_nan() || base.exc_omega <= 0.0 {
        return Err(value_error(format!(
            "parameter `exc_omega` = {} is invalid: this needs exc_omega > 0",
            base.exc_omega
        )));
    }
    let d = ShootDefaults::new(py);
    let shoot = shoot_options(
        &base,
        period.unwrap_or(&d.period),
        transient_periods.unwrap_or(&d.transient_periods),
        tol,
        max_iter.unwrap_or(&d.max_iter),
        restarts.unwrap_or(&d.restarts),
        samples_per_period.unwrap_or(&d.samples_per_period),
    )?;
    let opts = ContOptions {
        from,
        to,
        h0: step,
        h_min: min_step,
        h_max: max_step,
        max_points: args::int("max_points", &int_or(py, max_points, 5000), 1, 1_000_000)? as usize,
        shoot,
        locate_tol,
        detect,
        window_check,
        stop_unstable,
        locate,
        ..ContOptions::default()
    };
    opts.check().map_err(value_error)?;
    let fam = BallScrewFamily::new(base.clone(), param).map_err(value_error)?;
    if let Err(e) = fam.at(to) {
        return Err(value_error(format!("at to = {to}: {e}")));
    }
    let sys0 = fam.at(from).map_err(value_error)?;
    let start = args::opt(start, |v| args::state("start", v))?;
    let seeds = args::opt(seeds, |v| args::int("seeds", v, 1, MAX_POINTS))?;
    let sweep_points = sweep_points_arg(sweep_points, seeds.is_some())?;
    // One branch starts from the orbit after the command's transient rule; the seeds of
    // `seeds=` keep their short transient beside `seed_transient`, as in the command.
    let mut opts = opts;
    if seeds.is_none() && transient_periods.is_none() {
        opts.shoot.transient_periods =
            attractor::periods_for(attractor::default_transient_time(&sys0), sys0.omega());
    }
    if let Some(t) = seed_transient {
        if !(t > 0.0 && t <= 10_000.0) {
            return Err(value_error(format!(
                "seed_transient = {t} s must be in (0, 10000]"
            )));
        }
    }
    let (runs, seed_outcomes) = match seeds {
        Some(n) => {
            if start.is_some() || switch {
                return Err(value_error(
                    "seeds starts from each seed's equilibrium: no start or switch",
                ));
            }
            let found = run_long(py, 0, progress, |w| {
                let states =
                    sweep_states(&base, param, (from, to), sweep_points, opts.shoot.period)?;
                seeded_search_from(&fam, n as usize, seed_transient, &states, &opts, &|_| {
                    w.tick()
                })
                .map_err(search_error)
            })??;
            (found.branches, Some(found.seeds))
        }
        None => {
            let start = start.unwrap_or_else(|| sys0.equilibrium());
            let b = run_long(py, 0, progress, |w| {
                continuation::continue_branch::<_, N_STATE, BALLSCREW_AUG>(
                    &fam,
                    &start,
                    &opts,
                    &|_| w.tick(),
                )
            })?
            .map_err(args::run_error)?;
            (vec![b], None)
        }
    };
    let mut runs = runs;
    let switched = if switch {
        let (from_to, name) = ((from, to), param);
        Some(run_long(py, 0, progress, |w| {
            ballscrew::analysis::ballscrew::switch_branch(
                &fam,
                &runs[0],
                &opts,
                from_to,
                name,
                &|_| w.tick(),
            )
        })?)
    } else {
        None
    };
    let switch_outcome = switched.map(|s| match s {
        Ok(b) => {
            runs.push(b);
            "continued".to_string()
        }
        Err(why) => why,
    });
    let d = branch_dict(py, param, &runs, seed_outcomes.as_deref())?;
    d.set_item("switch", switch_outcome)?;
    Ok(d)
}

fn branch_dict<'py>(
    py: Python<'py>,
    param: &str,
    runs: &[Branch<N_STATE>],
    seeds: Option<&[(f64, SeedOutcome)]>,
) -> PyResult<Bound<'py, PyDict>> {
    let pts: Vec<(usize, &continuation::BranchPoint<N_STATE>)> = runs
        .iter()
        .enumerate()
        .flat_map(|(k, b)| b.points.iter().map(move |p| (k, p)))
        .collect();
    let d = PyDict::new(py);
    d.set_item("name", param)?;
    d.set_item("param", array1(py, pts.iter().map(|p| p.1.param).collect()))?;
    d.set_item(
        "arclength",
        array1(py, pts.iter().map(|p| p.1.arclength).collect()),
    )?;
    d.set_item(
        "stable",
        PyArray1::from_vec(
            py,
            pts.iter().map(|p| p.1.orbit.stable).collect::<Vec<bool>>(),
        ),
    )?;
    d.set_item(
        "max_abs_multiplier",
        array1(
            py,
            pts.iter().map(|p| p.1.orbit.max_abs_multiplier).collect(),
        ),
    )?;
    for (i, name) in STATE_NAMES.iter().take(5).enumerate() {
        d.set_item(
            format!("amp_{name}"),
            array1(py, pts.iter().map(|p| p.1.orbit.amplitude[i]).collect()),
        )?;
    }
    for (i, name) in STATE_NAMES.iter().take(5).enumerate() {
        d.set_item(
            format!("rms_{name}"),
            array1(py, pts.iter().map(|p| p.1.orbit.rms[i]).collect()),
        )?;
    }
    let states: Vec<[f64; N_STATE]> = pts.iter().map(|p| p.1.orbit.state).collect();
    for (i, name) in STATE_NAMES.iter().enumerate() {
        d.set_item(name, column(py, &states, i))?;
    }
    d.set_item("state", array2(py, &states))?;
    d.set_item(
        "branch",
        PyArray1::from_vec(py, pts.iter().map(|p| p.0 as i64).collect::<Vec<i64>>()),
    )?;
    let branches = PyList::empty(py);
    let bifurcations = PyList::empty(py);
    for (k, b) in runs.iter().enumerate() {
        let r = PyDict::new(py);
        r.set_item("period", b.points.first().map_or(0, |p| p.orbit.period))?;
        r.set_item("points", b.points.len())?;
        r.set_item("stop", &b.stop)?;
        r.set_item("joined", b.joined)?;
        r.set_item("rhs", b.work.total_rhs())?;
        branches.append(r)?;
        for f in &b.bifurcations {
            let r = PyDict::new(py);
            r.set_item("type", f.kind.name())?;
            r.set_item("param", f.param)?;
            r.set_item("period", f.orbit.period)?;
            r.set_item("located", f.located)?;
            r.set_item("state", array1(py, f.orbit.state.to_vec()))?;
            r.set_item("multipliers", multipliers(py, &f.orbit))?;
            r.set_item("branch", k)?;
            r.set_item("orbit", orbit_dict(py, &f.orbit)?)?;
            bifurcations.append(r)?;
        }
    }
    d.set_item("branches", branches)?;
    d.set_item("bifurcations", bifurcations)?;
    if let Some(s) = seeds {
        let l = PyList::empty(py);
        for (p, o) in s {
            l.append((*p, o.name()))?;
        }
        d.set_item("seeds", l)?;
    }
    Ok(d)
}
