//! `ballscrew.DriveModel`: the feed drive BallScrewDrive (docs/model.md, "The feed drive")
//! built from its parameters, with its held equilibrium and modes, the time simulation the
//! FMU runs, and the statics and FRFs of `ballscrew drive`.

use crate::args::{self, array1, array2, column, value_error};
use crate::model::input_table;
use crate::run::{run_grid, run_long};
use ballscrew::analysis::feed_drive::{
    closed_loop_compliance, held_compliance, mass_diagonal, peak, stiffness_curve, table_mode,
    torque_to_table,
};
use ballscrew::companions::axis::{AxisParams, Feedback};
use ballscrew::companions::feed_axis::{FeedAxis, FeedAxisOptions};
use ballscrew::companions::servo_motor::ServoMotorParams;
use ballscrew::fmi::model::FmuModel;
use ballscrew::fmus::drive::{DriveFmu, BALL_EVALUATIONS_PER_STEP};
use ballscrew::model::drive::{
    DriveParams, DriveState, DRIVE_INPUT_NAMES, DRIVE_STATE_NAMES, HELD_COORDS, N_DRIVE_COORDS,
    N_DRIVE_INPUTS, N_DRIVE_STATE, N_HELD,
};
use ballscrew::simulation::DriveSimulation;
use numpy::{Complex64, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The outputs of the drive besides the states (BallScrewDrive.fmu's names): the contact's
/// loads, count, largest ball load and pressure, the coupling torque, the axial contact force,
/// the table's and the rotor's accelerations, the relative axial displacement u.
pub const DRIVE_OUTPUT_NAMES: [&str; 13] = [
    "F_Nx",
    "F_Ny",
    "F_Nz",
    "M_Nx",
    "M_Ny",
    "n_contact",
    "Q_max",
    "p_max",
    "T_c",
    "F_a",
    "a_t",
    "alpha_m",
    "u",
];

/// The feed drive with every parameter set by its contract name (SI units).
#[pyclass(frozen, module = "ballscrew")]
pub struct DriveModel {
    inner: ballscrew::model::drive::DriveModel,
}

/// The parameters of the feed drive in declaration order: (name, kind, default, unit, range,
/// tunable, description).
#[pyfunction]
pub fn drive_parameters(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    args::declarations(py, DriveParams::DECLS, &DriveParams::default())
}

/// The drive of `p`, refused (ValueError) exactly where BallScrewDrive.fmu refuses to
/// instantiate: the declared ranges, the ball screw's and the drive's rules, the RK4 step
/// against the fastest mode, a non-finite start.
fn build(p: &DriveParams) -> PyResult<ballscrew::model::drive::DriveModel> {
    let fmu = <DriveFmu as FmuModel>::instantiate(p, 0.0).map_err(value_error)?;
    Ok(fmu.simulation().model().clone())
}

/// The parameters of a motor or an axis controller from a dict, through their declarations.
fn companion<P>(
    decls: &'static [ballscrew::model::decl::ParamDecl<P>],
    mut p: P,
    given: Option<&Bound<'_, PyDict>>,
) -> PyResult<P> {
    args::set_params(decls, &mut p, given)?;
    Ok(p)
}

/// The state outputs and the other outputs at each row, into `d`, evaluated by `sim` set to
/// the row's state, excitation phase and inputs (those the accelerations at the row see).
fn states_and_outputs(
    d: &Bound<'_, PyDict>,
    sim: &mut DriveSimulation,
    states: &[DriveState],
    phases: &[f64],
    inputs: &[[f64; N_DRIVE_INPUTS]],
) -> PyResult<()> {
    let py = d.py();
    let mut out: Vec<[f64; 13]> = Vec::with_capacity(states.len());
    let mut n_contact: Vec<i64> = Vec::with_capacity(states.len());
    for ((y, u), phase) in states.iter().zip(inputs).zip(phases) {
        sim.set_state(*y);
        sim.set_phase(*phase);
        for (i, v) in u.iter().enumerate() {
            sim.set_input(i, *v);
        }
        let o = sim.outputs();
        let dy = sim.derivative();
        let c = o.contact;
        n_contact.push(c.n_contact as i64);
        out.push([
            c.load[0],
            c.load[1],
            c.load[2],
            c.load[3],
            c.load[4],
            0.0,
            c.q_max,
            c.p_max,
            o.loads.t_c,
            o.loads.f_a,
            dy[8 + 7],
            dy[8 + 6],
            sim.model().contact_coords(y)[2],
        ]);
    }
    for (i, name) in DRIVE_STATE_NAMES.iter().enumerate() {
        d.set_item(name, column(py, states, i))?;
    }
    for (i, name) in DRIVE_OUTPUT_NAMES.iter().enumerate() {
        if *name == "n_contact" {
            d.set_item(name, PyArray1::from_vec(py, n_contact.clone()))?;
        } else {
            d.set_item(name, column(py, &out, i))?;
        }
    }
    Ok(())
}

/// A frequency grid (Hz): `f` as given, or `points` log-spaced from `f_min` to `f_max` (the
/// command's grid).
fn frequencies(
    f: Option<&Bound<'_, PyAny>>,
    f_min: f64,
    f_max: f64,
    points: &Bound<'_, PyAny>,
) -> PyResult<Vec<f64>> {
    if let Some(f) = f.filter(|f| !f.is_none()) {
        let bad = || value_error("f must be a 1-D array of finite frequencies >= 0 (Hz)");
        let a = args::vector(f).ok_or_else(bad)?;
        if a.is_empty() || a.len() > args::MAX_SAMPLES as usize {
            return Err(value_error(format!(
                "f has {} frequencies: give 1 to {}",
                a.len(),
                args::MAX_SAMPLES
            )));
        }
        if a.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
            return Err(bad());
        }
        return Ok(a);
    }
    let n = args::int("points", points, 3, args::MAX_SAMPLES as i64)? as usize;
    if !(f_min > 0.0 && f_max > f_min && f_max.is_finite()) {
        return Err(value_error(format!(
            "f_min = {f_min} Hz and f_max = {f_max} Hz must satisfy 0 < f_min < f_max"
        )));
    }
    // As `ballscrew drive frf`.
    Ok((0..n)
        .map(|k| f_min * (f_max / f_min).powf(k as f64 / (n - 1) as f64))
        .collect())
}

fn complex(py: Python<'_>, h: impl Iterator<Item = (f64, f64)>) -> Bound<'_, PyArray1<Complex64>> {
    PyArray1::from_vec(py, h.map(|(re, im)| Complex64::new(re, im)).collect())
}

#[pymethods]
impl DriveModel {
    /// DriveModel(**params): every parameter of the feed drive by its contract name (SI); a
    /// bad name or value raises ValueError naming the parameter, its value and its range.
    #[new]
    #[pyo3(signature = (**params))]
    fn new(params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut p = DriveParams::default();
        args::set_params(DriveParams::DECLS, &mut p, params)?;
        Ok(DriveModel { inner: build(&p)? })
    }

    /// A copy with some parameters changed.
    #[pyo3(signature = (**params))]
    fn replace(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut p = self.inner.params().clone();
        args::set_params(DriveParams::DECLS, &mut p, params)?;
        Ok(DriveModel { inner: build(&p)? })
    }

    /// Every parameter by name.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        args::params_dict(py, DriveParams::DECLS, self.inner.params())
    }

    /// The calculated parameters (BallScrewDrive.fmu's): A, K, z_p, c_r, c_a, c_phi_x,
    /// c_phi_y, M_hold, f_nat_1 … f_nat_7, k_axial, p; and the contact's axial stiffness
    /// statically condensed (k_contact) and plain dF_Nz/du (k_contact_plain), N/m.
    fn calculated<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.inner.screw().derived();
        let d = self.inner.derived();
        let out = PyDict::new(py);
        for (k, v) in [
            ("A", s.A),
            ("K", s.K),
            ("z_p", s.z_p),
            ("c_r", s.c_r),
            ("c_a", s.c_a),
            ("c_phi_x", s.c_phi_x),
            ("c_phi_y", s.c_phi_y),
            ("M_hold", s.M_hold),
        ] {
            out.set_item(k, v)?;
        }
        for (i, f) in d.f_nat.iter().enumerate() {
            out.set_item(format!("f_nat_{}", i + 1), f)?;
        }
        out.set_item("k_axial", d.k_axial)?;
        out.set_item("p", d.p)?;
        out.set_item("k_contact", d.k_contact)?;
        out.set_item("k_contact_plain", d.k_contact_plain)?;
        Ok(out)
    }

    /// The static equilibrium as a state (16 numbers, x … v_t, at rest) with phi_m held at
    /// phi_m_start: with no loads, the state a run starts from when start_at_equilibrium is
    /// true; under a constant table force `F_t` (N) and shaft loads `shaft` (F_x, F_y, F_z,
    /// M_x, M_y), solved anew (the motor then holds T_m = -p·F_t; needs k_b > 0 and k_c > 0).
    #[pyo3(signature = (F_t=None, shaft=None))]
    #[allow(non_snake_case)]
    fn equilibrium<'py>(
        &self,
        py: Python<'py>,
        F_t: Option<&Bound<'py, PyAny>>,
        shaft: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let f_t = args::opt(F_t, |v| args::finite("F_t", v))?;
        let shaft = args::opt(shaft, |v| {
            let bad = || value_error("shaft must be 5 finite numbers (F_x, F_y, F_z, M_x, M_y)");
            let a = args::vector(v).ok_or_else(bad)?;
            if a.len() != 5 || a.iter().any(|x| !x.is_finite()) {
                return Err(bad());
            }
            Ok([a[0], a[1], a[2], a[3], a[4]])
        })?;
        if f_t.is_none() && shaft.is_none() {
            let mut y = vec![0.0; N_DRIVE_STATE];
            y[..N_DRIVE_COORDS].copy_from_slice(&self.inner.derived().q_eq);
            return Ok(array1(py, y));
        }
        let y = self
            .inner
            .equilibrium_under(f_t.unwrap_or(0.0), &shaft.unwrap_or([0.0; 5]))
            .map_err(value_error)?;
        Ok(array1(py, y.to_vec()))
    }

    /// Undamped natural frequencies with phi_m held (Hz, ascending: f_nat_1 … f_nat_7) and
    /// mass-normalised mode shapes (row i belongs to frequency i; columns the held coordinates
    /// `coordinates`: x, y, z, phi_x, phi_y, phi_s, z_t), the kinetic energy share of each
    /// coordinate in each mode (`energy_shares`, rows sum to 1), the table's axial mode (as
    /// `ballscrew drive modes`: `table_mode` index into `frequencies`, its share in z_t),
    /// `k_axial` (N/m) and the `equilibrium` coordinates (8, x … z_t).
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.inner.derived();
        let m = mass_diagonal(&self.inner);
        let shares: Vec<[f64; N_HELD]> = d
            .mode_shapes
            .iter()
            .map(|s| std::array::from_fn(|k| m[HELD_COORDS[k]] * s[k] * s[k]))
            .collect();
        let (table, _, share) = table_mode(&self.inner);
        let out = PyDict::new(py);
        out.set_item("frequencies", array1(py, d.f_nat.to_vec()))?;
        out.set_item("shapes", array2(py, &d.mode_shapes))?;
        out.set_item(
            "coordinates",
            PyList::new(py, HELD_COORDS.iter().map(|&i| DRIVE_STATE_NAMES[i]))?,
        )?;
        out.set_item("energy_shares", array2(py, &shares))?;
        out.set_item("table_mode", table)?;
        out.set_item("table_share", share)?;
        out.set_item("k_axial", d.k_axial)?;
        out.set_item("equilibrium", array1(py, d.q_eq.to_vec()))?;
        Ok(out)
    }

    /// Time simulation from t = 0 on the output grid t_k = k·dt_out (k = 0 … n, n·dt_out =
    /// t_end), as a host stepping BallScrewDrive.fmu by dt_out sees it: the inputs (T_m, F_t,
    /// F_x … M_y; numbers, arrays of n + 1 values or callables of time) set at t_k are held
    /// over the step to t_(k+1). `a_t` and `alpha_m` at t_k (k >= 1) are those after the step
    /// ending there, with the inputs held over it, as the host reads them; at t_0 with the
    /// inputs of t_0. Each step is bounded as the FMU's doStep (RuntimeError beyond).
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
        let table = input_table(&DRIVE_INPUT_NAMES, inputs, &times)?
            .unwrap_or_else(|| vec![[0.0; N_DRIVE_INPUTS]; times.len()]);
        for row in &table {
            for (i, v) in row.iter().enumerate() {
                <DriveFmu as FmuModel>::check_input(i, *v).map_err(value_error)?;
            }
        }
        let mut sim = DriveSimulation::new(self.inner.clone(), 0.0);
        let (states, phases) = run_grid(
            py,
            &mut sim,
            &times,
            Some(&table),
            BALL_EVALUATIONS_PER_STEP,
            progress,
        )?;
        // The inputs each row's accelerations see: those of t_0 at t_0, then those held over
        // the step ending at the row.
        let seen: Vec<[f64; N_DRIVE_INPUTS]> = (0..times.len())
            .map(|k| table[k.saturating_sub(1)])
            .collect();
        let d = PyDict::new(py);
        d.set_item("time", array1(py, times))?;
        let mut probe = DriveSimulation::new(self.inner.clone(), 0.0);
        states_and_outputs(&d, &mut probe, &states, &phases, &seen)?;
        Ok(d)
    }

    /// The static stiffness of the table against the frame with phi_m held, at each table
    /// force (`ballscrew drive stiffness`): `F_t` (N), `deflection` (m, from the unloaded
    /// equilibrium), `k_tangent` (N/m), `n_contact`, `Q_max` (N), the columns of its CSV.
    /// `forces` defaults to the command's grid, `points` forces from 0 to `f_max`.
    #[pyo3(signature = (forces=None, *, f_max=8000.0, points=None))]
    fn stiffness<'py>(
        &self,
        py: Python<'py>,
        forces: Option<&Bound<'py, PyAny>>,
        f_max: f64,
        points: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let forces: Vec<f64> = match forces.filter(|f| !f.is_none()) {
            Some(f) => {
                let bad = || value_error("forces must be a 1-D array of finite table forces (N)");
                let a = args::vector(f).ok_or_else(bad)?;
                if a.is_empty() || a.len() > 100_000 || a.iter().any(|x| !x.is_finite()) {
                    return Err(value_error(format!(
                        "forces must be 1 to 100000 finite table forces (N), not {} values",
                        a.len()
                    )));
                }
                a
            }
            None => {
                let n = args::int("points", &args::int_or(py, points, 161), 2, 100_000)? as usize;
                if !(f_max > 0.0 && f_max.is_finite()) {
                    return Err(value_error(format!("f_max = {f_max} N must be > 0")));
                }
                (0..n).map(|k| f_max * k as f64 / (n - 1) as f64).collect()
            }
        };
        let model = &self.inner;
        let curve =
            run_long(py, 0, None, |_| stiffness_curve(model, &forces))?.map_err(args::run_error)?;
        let d = PyDict::new(py);
        d.set_item("F_t", array1(py, curve.iter().map(|p| p.f_t).collect()))?;
        d.set_item(
            "deflection",
            array1(py, curve.iter().map(|p| p.deflection).collect()),
        )?;
        d.set_item(
            "k_tangent",
            array1(py, curve.iter().map(|p| p.k_tangent).collect()),
        )?;
        d.set_item(
            "n_contact",
            PyArray1::from_vec(
                py,
                curve.iter().map(|p| p.n_contact as i64).collect::<Vec<_>>(),
            ),
        )?;
        d.set_item("Q_max", array1(py, curve.iter().map(|p| p.q_max).collect()))?;
        Ok(d)
    }

    /// The table's compliance FRFs of the drive linearised at its held equilibrium (`ballscrew
    /// drive frf`): `held` z_t/F_t (m/N) with phi_m held and `torque_to_table` z_t/T_m
    /// (m/(N·m)) with the motor free, complex, at `f_Hz` (`f` as given, or `points`
    /// log-spaced from `f_min` to `f_max`), and their moduli as the command writes them
    /// (`held_abs`, `torque_to_table_abs`: numpy's `abs` may differ in the last bit); the held peak refined by a parabola (`peak_Hz`,
    /// `peak_m_per_N`) and the table's axial mode (`table_mode_Hz`).
    #[pyo3(signature = (f=None, *, f_min=20.0, f_max=1500.0, points=None))]
    fn frf<'py>(
        &self,
        py: Python<'py>,
        f: Option<&Bound<'py, PyAny>>,
        f_min: f64,
        f_max: f64,
        points: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let f = frequencies(f, f_min, f_max, &args::int_or(py, points, 2000))?;
        let model = &self.inner;
        let (h, g) = run_long(py, 0, None, |_| {
            (held_compliance(model, &f), torque_to_table(model, &f))
        })?;
        let (f_peak, h_peak) = peak(&f, &h);
        let (_, f_table, _) = table_mode(model);
        let d = PyDict::new(py);
        d.set_item("f_Hz", array1(py, f))?;
        d.set_item("held", complex(py, h.iter().map(|c| (c.re, c.im))))?;
        d.set_item("held_abs", array1(py, h.iter().map(|c| c.norm()).collect()))?;
        d.set_item(
            "torque_to_table",
            complex(py, g.iter().map(|c| (c.re, c.im))),
        )?;
        d.set_item(
            "torque_to_table_abs",
            array1(py, g.iter().map(|c| c.norm()).collect()),
        )?;
        d.set_item("peak_Hz", f_peak)?;
        d.set_item("peak_m_per_N", h_peak)?;
        d.set_item("table_mode_Hz", f_table)?;
        Ok(d)
    }

    /// The table's compliance z_t/F_t in closed loop (m/N) at each frequency `f` (Hz), by
    /// simulation as `ballscrew drive frf --closed-loop-points` computes it: the loop of the
    /// servo motor (`motor`, its parameters by name) and the axis controller holding its
    /// target, a table force `force`·sin(2π f t), the amplitude of z_t over `periods` whole
    /// periods (default max(4, ⌈0.05·f⌉), the command's) after `settle` seconds by a
    /// least-squares sine fit. `feedback` "full-closed" (the table's scale) or "semi-closed"
    /// (the motor's encoder). The frequencies run in parallel; each is the command's number.
    #[pyo3(signature = (f, *, motor=None, feedback="full-closed", force=200.0, settle=0.15, periods=None, progress=None))]
    #[allow(clippy::too_many_arguments)]
    fn closed_loop_compliance<'py>(
        &self,
        py: Python<'py>,
        f: &Bound<'py, PyAny>,
        motor: Option<&Bound<'py, PyDict>>,
        feedback: &str,
        force: f64,
        settle: f64,
        periods: Option<&Bound<'py, PyAny>>,
        progress: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let bad = || value_error("f must be a 1-D array of frequencies in (0, 1e5] Hz");
        let f = args::vector(f).ok_or_else(bad)?;
        if f.is_empty() || f.len() > 10_000 || f.iter().any(|x| !(*x > 0.0 && *x <= 1e5)) {
            return Err(bad());
        }
        let feedback = match feedback {
            "full-closed" => Feedback::FullClosed,
            "semi-closed" => Feedback::SemiClosed,
            other => {
                return Err(value_error(format!(
                    "feedback `{other}` must be full-closed or semi-closed"
                )))
            }
        };
        if !(force.is_finite() && force != 0.0 && force.abs() <= 1e9) {
            return Err(value_error(format!(
                "force = {force} N must be finite, non-zero and at most 1e9 in size"
            )));
        }
        if !(0.0..=100.0).contains(&settle) {
            return Err(value_error(format!(
                "settle = {settle} s must be in [0, 100]"
            )));
        }
        let periods = args::opt(periods, |v| args::int("periods", v, 1, 100_000))?;
        let m = companion(ServoMotorParams::DECLS, ServoMotorParams::default(), motor)?;
        m.validate().map_err(value_error)?;
        let n: Vec<u32> = f
            .iter()
            .map(|&fc| periods.map_or(((0.05 * fc).ceil() as u32).max(4), |p| p as u32))
            .collect();
        // Bounded work: at most 100 s of the loop per frequency.
        if let Some((fc, k)) = f
            .iter()
            .zip(&n)
            .find(|(fc, k)| settle + **k as f64 / **fc > 100.0)
        {
            return Err(value_error(format!(
                "at f = {fc} Hz, settle + {k} periods is more than 100 s of simulation"
            )));
        }
        let d = self.inner.params();
        let c = run_long(py, f.len() as u64, progress, |w| {
            use rayon::prelude::*;
            f.par_iter()
                .zip(&n)
                .map(|(&fc, &k)| {
                    let c = closed_loop_compliance(d, &m, feedback, fc, force, settle, k);
                    w.tick();
                    c
                })
                .collect::<Result<Vec<f64>, _>>()
        })?
        .map_err(args::run_error)?;
        let out = PyDict::new(py);
        out.set_item("f_Hz", array1(py, f))?;
        out.set_item("compliance", array1(py, c))?;
        Ok(out)
    }

    /// A point-to-point move in closed loop with the servo motor and the axis controller
    /// (`ballscrew drive move`): `motor` and `axis` are dicts of their parameters by name (the
    /// axis's `lead` defaults to the drive's), `F_t` a constant table force (N) from a loaded
    /// start. The columns of move.csv (every 4th sample): t, z_ref, z_t, e_pos, v_t, w_m,
    /// i_cmd, i, T_m, n_contact, F_a.
    #[pyo3(signature = (time=0.5, *, F_t=0.0, motor=None, axis=None, progress=None))]
    #[allow(non_snake_case)]
    fn r#move<'py>(
        &self,
        py: Python<'py>,
        time: f64,
        F_t: f64,
        motor: Option<&Bound<'py, PyDict>>,
        axis: Option<&Bound<'py, PyDict>>,
        progress: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if !(time > 0.0 && time <= 100.0) {
            return Err(value_error(format!("time = {time} s must be in (0, 100]")));
        }
        if !F_t.is_finite() {
            return Err(value_error(format!("F_t = {F_t} N must be finite")));
        }
        let d = self.inner.params().clone();
        let m = companion(ServoMotorParams::DECLS, ServoMotorParams::default(), motor)?;
        let x = companion(
            AxisParams::DECLS,
            AxisParams {
                lead: d.lead,
                ..AxisParams::default()
            },
            axis,
        )?;
        m.validate().map_err(value_error)?;
        x.validate().map_err(value_error)?;
        let mut fa = FeedAxis::new(d, m, x, FeedAxisOptions::default()).map_err(value_error)?;
        if F_t != 0.0 {
            fa.start_loaded(F_t).map_err(value_error)?;
        }
        // FeedAxis::run's loop (every 4th sample and the last), with a tick per step for
        // Ctrl-C and progress.
        let h = FeedAxisOptions::default().h;
        let steps = ((time - fa.time()) / h).round().max(0.0) as u64;
        let rec = run_long(py, steps, progress, |w| {
            let mut rec = vec![fa.sample()];
            for k in 1..=steps {
                fa.step()?;
                if k % 4 == 0 || k == steps {
                    rec.push(fa.sample());
                }
                w.tick();
            }
            Ok::<_, ballscrew::companions::feed_axis::FeedAxisError>(rec)
        })?
        .map_err(args::run_error)?;
        let out = PyDict::new(py);
        type Col = fn(&ballscrew::companions::feed_axis::FeedAxisSample) -> f64;
        let cols: [(&str, Col); 10] = [
            ("t", |s| s.t),
            ("z_ref", |s| s.z_ref),
            ("z_t", |s| s.z_t),
            ("e_pos", |s| s.e_pos),
            ("v_t", |s| s.v_t),
            ("w_m", |s| s.w_m),
            ("i_cmd", |s| s.i_cmd),
            ("i", |s| s.i),
            ("T_m", |s| s.t_m),
            ("F_a", |s| s.f_a),
        ];
        for (name, get) in cols {
            out.set_item(name, array1(py, rec.iter().map(get).collect()))?;
        }
        out.set_item(
            "n_contact",
            PyArray1::from_vec(
                py,
                rec.iter().map(|s| s.n_contact as i64).collect::<Vec<_>>(),
            ),
        )?;
        Ok(out)
    }

    fn __repr__(&self) -> String {
        let changed = args::changed(
            DriveParams::DECLS,
            self.inner.params(),
            &DriveParams::default(),
        );
        format!("ballscrew.DriveModel({})", changed.join(", "))
    }
}
