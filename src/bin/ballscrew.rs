//! `ballscrew`: the analysis tool. Each of the paper's Section 3 studies is one subcommand on
//! the same model core as the FMU. Parameter errors: one line on stderr, exit status 2.

#[path = "ballscrew/drive.rs"]
mod drive;
#[path = "ballscrew/figures/mod.rs"]
mod figures;
#[path = "ballscrew/map.rs"]
mod map;
#[path = "ballscrew/orbit.rs"]
mod orbit_cli;
#[path = "ballscrew/plot.rs"]
mod plot;

use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::poincare::{self, RunSpec};
use ballscrew::analysis::spectrum::{amplitude_spectrum, Window};
use ballscrew::analysis::sweep::{self, Mode, PointResult, SweepSpec};
use ballscrew::analysis::{rms::rms, setter, state_index, STATE_NAMES};
#[path = "ballscrew/identify.rs"]
mod identify_cli;
use ballscrew::model::{Model, Params};
use ballscrew::simulation::Simulation;
use clap::{Args, Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use plot::Series;
use rayon::prelude::*;
use std::f64::consts::TAU;
use std::fmt::Write as _;
use std::io::Write as _;
use std::process::ExitCode;

/// Nonlinear 5-DOF ball screw: time responses, bifurcation diagrams, spectra, RMS curves,
/// modes and motion classification.
#[derive(Parser)]
#[command(name = "ballscrew", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Time response at one operating point: CSV of states and outputs, four-panel plot.
    Simulate(SimulateArgs),
    /// Poincaré samples of the states against a swept parameter.
    Bifurcation(BifurcationArgs),
    /// Amplitude spectrum of one coordinate at each swept value (waterfall).
    Spectrum3d(Spectrum3dArgs),
    /// RMS amplitude-frequency curve (paper eq. 25), swept up and down in ω.
    Frf(FrfArgs),
    /// Static equilibrium, natural frequencies and mode shapes.
    Modes(ModesArgs),
    /// The feed drive (BallScrewDrive with servo motor and axis controller): modes, compliance
    /// FRFs, a move in closed loop, static stiffness past the loss of preload.
    Drive(drive::DriveArgs),
    /// Motion type (period-n, quasi-periodic, chaotic) at each point of a sweep.
    Classify(ClassifyArgs),
    /// Motion type and amplitude on a grid of two parameters: CSV and colour chart.
    Map(map::MapArgs),
    /// Join shard CSVs of one sweep into the file the unsharded sweep writes.
    Merge(MergeArgs),
    /// A short summary of the default model and a 0.05 s run.
    Summary,
    /// The paper's Section 3 studies: figures and the claim-by-claim comparison report.
    Figures(figures::FiguresArgs),
    /// Natural frequencies and damping ratios from a measured FRF (half-power and SDOF fit).
    Identify(identify_cli::IdentifyArgs),
    /// Simulated impact test on the model: FRF as CSV and SVG, identified against the model.
    Impact(identify_cli::ImpactArgs),
    /// Stiffness factor that puts the axial or radial mode at a measured frequency.
    Calibrate(identify_cli::CalibrateArgs),
    /// Model FRF against a measured FRF, with natural frequency differences.
    Compare(identify_cli::CompareArgs),
    /// Periodic orbit at one operating point by shooting, with its Floquet multipliers.
    Orbit(orbit_cli::OrbitArgs),
    /// Continuation of a branch of periodic orbits, with folds, period doublings, Neimark–Sacker.
    Continue(orbit_cli::ContinueArgs),
}

#[derive(Args, Clone)]
struct ModelArgs {
    /// Set any MODEL.md parameter, SI units: --set exc_F0=6000 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
}

#[derive(Args, Clone)]
struct RunArgs {
    /// Transient in forcing periods.
    #[arg(long, default_value_t = 300)]
    transient_periods: u64,
    /// Transient in seconds; the transient used is the larger of the two, in whole periods.
    #[arg(long, default_value_t = 0.0)]
    transient_time: f64,
    /// Sampled periods after the transient.
    #[arg(long, default_value_t = 100)]
    periods: u64,
}

#[derive(Clone, Copy, ValueEnum, PartialEq, Eq)]
enum ModeArg {
    Fresh,
    Up,
    Down,
}

#[derive(Args, Clone)]
struct SweepArgs {
    /// Swept parameter (any real or integer MODEL.md parameter).
    #[arg(long, default_value = "exc_omega")]
    param: String,
    /// First value (SI).
    #[arg(long)]
    from: f64,
    /// Last value (SI).
    #[arg(long)]
    to: f64,
    /// Number of points, both ends included.
    #[arg(long, default_value_t = 100)]
    points: usize,
    /// fresh: every point from equilibrium (parallel); up/down: continuation.
    #[arg(long, value_enum, default_value_t = ModeArg::Fresh)]
    mode: ModeArg,
    /// Run only shard K of N (contiguous blocks of points); join with `ballscrew merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Args)]
struct SimulateArgs {
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    model: ModelArgs,
    /// Samples per forcing period in the CSV and plots.
    #[arg(long, default_value_t = 64)]
    samples_per_period: u32,
    /// Coordinate shown in the plot.
    #[arg(long, default_value = "z")]
    coord: String,
    /// CSV of time, states and outputs over the sampled periods.
    #[arg(long)]
    out: Option<String>,
    /// Four-panel plot (PNG or SVG), in µm, mm/s, deg; its phase diagram is sampled at least
    /// 256 times per period (a second run of the same point when --samples-per-period is lower).
    #[arg(long)]
    plot: Option<String>,
    /// Plot the spectrum in dB (re 1 µm, 1 deg, …) instead of linear amplitude.
    #[arg(long)]
    db: bool,
}

#[derive(Args)]
struct BifurcationArgs {
    #[command(flatten)]
    sweep: SweepArgs,
    /// CSV of the Poincaré samples.
    #[arg(long)]
    out: Option<String>,
    /// Plot of one coordinate against the parameter (PNG or SVG).
    #[arg(long)]
    plot: Option<String>,
    /// Coordinate plotted.
    #[arg(long, default_value = "z")]
    coord: String,
}

#[derive(Args)]
struct Spectrum3dArgs {
    #[command(flatten)]
    sweep: SweepArgs,
    /// Coordinate analysed.
    #[arg(long, default_value = "z")]
    coord: String,
    /// Samples per forcing period.
    #[arg(long, default_value_t = 32)]
    samples_per_period: u32,
    /// Highest frequency written and plotted (Hz); 0 = Nyquist.
    #[arg(long, default_value_t = 0.0)]
    fmax_hz: f64,
    /// Window: rect (exact for forcing harmonics) or hann.
    #[arg(long, default_value = "rect")]
    window: String,
    /// CSV: param,freq_hz,amplitude.
    #[arg(long)]
    out: Option<String>,
    /// Waterfall plot (PNG or SVG).
    #[arg(long)]
    plot: Option<String>,
    /// Waterfall heights in dB (re 1 µm, 1 deg, …; 100 dB shown) instead of linear amplitude:
    /// sub-harmonics and other weak lines show.
    #[arg(long)]
    db: bool,
}

#[derive(Args)]
struct FrfArgs {
    /// Lowest ω (rad/s).
    #[arg(long)]
    from: f64,
    /// Highest ω (rad/s).
    #[arg(long)]
    to: f64,
    /// Number of ω values.
    #[arg(long, default_value_t = 100)]
    points: usize,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    model: ModelArgs,
    /// Samples per forcing period for the RMS.
    #[arg(long, default_value_t = 32)]
    samples_per_period: u32,
    /// Coordinate plotted.
    #[arg(long, default_value = "z")]
    coord: String,
    /// CSV: direction,exc_omega,rms_x,…,rms_phi_y.
    #[arg(long)]
    out: Option<String>,
    /// Plot (PNG or SVG).
    #[arg(long)]
    plot: Option<String>,
    /// brute: up and down sweeps (the attracting motion); continuation: the period-1 branch
    /// by `continue`, stable and unstable (docs/analysis.md).
    #[arg(long, default_value = "brute")]
    method: String,
    /// With --method continuation: the stable branches over the whole range by multi-start
    /// continuation from this many seeds (`continue --seeds N --locate stability`), instead of
    /// the one branch from --from; the runs follow each other in the CSV, each in arclength
    /// order.
    #[arg(long, value_name = "N")]
    seeds: Option<usize>,
}

#[derive(Args)]
struct ModesArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct ClassifyArgs {
    #[command(flatten)]
    sweep: SweepArgs,
    /// Tolerance on Poincaré points, relative to the response amplitude.
    #[arg(long, default_value_t = 1e-4)]
    tol: f64,
    /// Largest period n looked for.
    #[arg(long, default_value_t = 16)]
    max_period: usize,
    /// Forcing periods of the Lyapunov estimate (0: none, motion is then "aperiodic").
    #[arg(long, default_value_t = 200)]
    lyapunov_periods: u64,
    /// Chaotic when λ exceeds this many nepers per forcing period.
    #[arg(long, default_value_t = 0.01)]
    lyapunov_threshold: f64,
    /// CSV: param,motion,period,lyapunov_per_s,amplitude_m,drift.
    #[arg(long)]
    out: Option<String>,
}

#[derive(Args)]
struct MergeArgs {
    /// Shard CSVs (any order).
    files: Vec<String>,
    /// The merged CSV.
    #[arg(long)]
    out: String,
}

/// An error for the user: a parameter (exit 2) or a run failure (exit 1).
enum CliError {
    Param(String),
    Run(String),
}

type CliResult<T = ()> = Result<T, CliError>;

fn param<T>(msg: impl std::fmt::Display) -> CliResult<T> {
    Err(CliError::Param(msg.to_string()))
}

fn run_err(msg: impl std::fmt::Display) -> CliError {
    CliError::Run(msg.to_string())
}

fn main() -> ExitCode {
    // Like other Unix filters, end quietly when the reader of stdout goes away (`| head`)
    // instead of panicking in println!.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(a) => simulate(a),
        Command::Bifurcation(a) => bifurcation(a),
        Command::Spectrum3d(a) => spectrum3d(a),
        Command::Frf(a) => frf(a),
        Command::Modes(a) => modes(a),
        Command::Drive(a) => drive::run(a),
        Command::Classify(a) => classify_cmd(a),
        Command::Map(a) => map::run(a),
        Command::Merge(a) => merge(a),
        Command::Summary => summary(),
        Command::Figures(a) => figures::run(a),
        Command::Identify(a) => identify_cli::run_identify(&a).or_else(identify_error),
        Command::Impact(a) => identify_cli::run_impact(&a).or_else(identify_error),
        Command::Calibrate(a) => identify_cli::run_calibrate(&a).or_else(identify_error),
        Command::Compare(a) => identify_cli::run_compare(&a).or_else(identify_error),
        Command::Orbit(a) => orbit_cli::run_orbit(a),
        Command::Continue(a) => orbit_cli::run_continue(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Param(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(CliError::Run(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(1)
        }
    }
}

/// The identification tools report input errors (exit status 2) as one line.
fn identify_error(e: identify_cli::CliError) -> CliResult<()> {
    Err(CliError::Param(e.0))
}

fn params_from(args: &ModelArgs) -> CliResult<Params> {
    let mut p = Params::default();
    for a in &args.set {
        if let Err(e) = setter::apply_assignment(&mut p, a) {
            return param(e);
        }
    }
    if let Err(e) = p.validate() {
        return param(e);
    }
    Ok(p)
}

fn model_from(p: Params) -> CliResult<Model> {
    Model::new(p).or_else(param)
}

fn coord_index(name: &str, what: &str) -> CliResult<usize> {
    match state_index(name) {
        Some(i) => Ok(i),
        None => param(format!(
            "{what} `{name}` is not a state (one of {})",
            STATE_NAMES.join(", ")
        )),
    }
}

fn run_spec(r: &RunArgs, samples_per_period: u32) -> CliResult<RunSpec> {
    if !(r.transient_time >= 0.0 && r.transient_time.is_finite()) {
        return param(format!(
            "--transient-time {} must be finite and >= 0",
            r.transient_time
        ));
    }
    if r.periods == 0 {
        return param("--periods must be >= 1");
    }
    Ok(RunSpec {
        transient_periods: r.transient_periods,
        transient_time: r.transient_time,
        periods: r.periods,
        samples_per_period,
        tail: 10,
    })
}

fn parse_shard(s: &str, points: usize) -> CliResult<std::ops::Range<usize>> {
    let bad = || param(format!("--shard `{s}` must be K/N with 1 <= K <= N"));
    let Some((k, n)) = s.split_once('/') else {
        return bad();
    };
    let (Ok(k), Ok(n)) = (k.trim().parse::<usize>(), n.trim().parse::<usize>()) else {
        return bad();
    };
    if k == 0 || n == 0 || k > n {
        return bad();
    }
    Ok(sweep::shard_range(points, k, n))
}

/// Builds and checks a sweep; the models at both ends are built so errors show before any work.
fn sweep_spec(
    a: &SweepArgs,
    samples_per_period: u32,
) -> CliResult<(SweepSpec, std::ops::Range<usize>)> {
    let base = params_from(&a.model)?;
    match setter::kind(&a.param) {
        None => {
            return param(format!(
                "--param: unknown parameter `{}` (see docs/model.md for the names)",
                a.param
            ))
        }
        Some(setter::Kind::Boolean) => {
            return param(format!(
                "--param `{}` is a boolean and cannot be swept",
                a.param
            ))
        }
        _ => {}
    }
    if !a.from.is_finite() || !a.to.is_finite() {
        return param("--from and --to must be finite");
    }
    if a.points == 0 {
        return param("--points must be >= 1");
    }
    let spec = SweepSpec {
        base,
        param: a.param.clone(),
        values: sweep::linspace(a.from, a.to, a.points),
        mode: match a.mode {
            ModeArg::Fresh => Mode::Fresh,
            ModeArg::Up => Mode::Up,
            ModeArg::Down => Mode::Down,
        },
        run: run_spec(&a.run, samples_per_period)?,
    };
    for i in [0, a.points - 1] {
        if let Err(e) = spec.point_model(i) {
            return param(e);
        }
    }
    let range = match &a.shard {
        Some(s) => parse_shard(s, a.points)?,
        None => 0..a.points,
    };
    Ok((spec, range))
}

fn progress_bar(len: u64) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} points, {elapsed} elapsed, ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}

fn run_sweep(spec: &SweepSpec, range: std::ops::Range<usize>) -> CliResult<Vec<PointResult>> {
    let bar = progress_bar(range.len() as u64);
    let results = spec.run(range, &|| bar.inc(1)).map_err(run_err)?;
    bar.finish_and_clear();
    report_convergence(spec, &results, 1e-3);
    Ok(results)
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

/// Warns (stderr) about points whose last transient periods are not on the sampled set.
fn report_convergence(spec: &SweepSpec, results: &[PointResult], tol: f64) {
    let bad: Vec<&PointResult> = results
        .iter()
        .filter(|r| {
            classify::drift(&r.trajectory.tail, &r.trajectory.poincare, &metric_of(r)) > tol
        })
        .collect();
    if let Some(first) = bad.first() {
        eprintln!(
            "warning: {} of {} points have not converged: the last transient Poincaré points lie more than {tol:e} \
             of the amplitude from the sampled set (first at {} = {}); expected for quasi-periodic or chaotic motion, \
             otherwise lengthen --transient-time",
            bad.len(),
            results.len(),
            spec.param,
            first.value
        );
    }
}

fn write_file(path: &str, text: &str) -> CliResult {
    std::fs::write(path, text).map_err(|e| run_err(format!("writing {path}: {e}")))
}

fn plot_result(r: Result<(), Box<dyn std::error::Error>>, path: &str) -> CliResult {
    r.map_err(|e| run_err(format!("plotting {path}: {e}")))
}

/// The bifurcation CSV header (the contract of `--out`).
const BIFURCATION_HEADER: &str = "param,sample,x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y";

fn bifurcation_csv(results: &[PointResult]) -> String {
    let mut s = String::with_capacity(
        results.len() * results.first().map_or(0, |r| r.trajectory.poincare.len()) * 250,
    );
    s.push_str(BIFURCATION_HEADER);
    s.push('\n');
    for r in results {
        for (k, y) in r.trajectory.poincare.iter().enumerate() {
            let _ = write!(s, "{},{}", r.value, k + 1);
            for v in y {
                let _ = write!(s, ",{v:e}");
            }
            s.push('\n');
        }
    }
    s
}

fn bifurcation(a: BifurcationArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    let (spec, range) = sweep_spec(&a.sweep, 0)?;
    let results = run_sweep(&spec, range)?;
    let csv = bifurcation_csv(&results);
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        let (kp, pl) = plot::param_axis(&spec.param);
        let (k, unit) = plot::state_unit(&a.coord);
        let pts = results
            .iter()
            .flat_map(|r| {
                r.trajectory
                    .poincare
                    .iter()
                    .map(move |y| (kp * r.value, k * y[coord]))
            })
            .collect();
        let s = [Series::dots("", pts, 0)];
        plot_result(
            plot::chart(
                path,
                &format!("Bifurcation diagram, Poincaré samples of {}", a.coord),
                &pl,
                &format!("{} ({unit})", a.coord),
                &s,
            ),
            path,
        )?;
    }
    Ok(())
}

fn simulate(a: SimulateArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    if a.plot.is_some() && coord >= 5 {
        return param("--coord for --plot must be a displacement (x, y, z, phi_x, phi_y)");
    }
    let p = params_from(&a.model)?;
    if !(p.exc_omega > 0.0) {
        return param(format!("parameter `exc_omega` = {} is invalid: simulate needs exc_omega > 0 (--set exc_omega=…)", p.exc_omega));
    }
    if a.samples_per_period < 2 {
        return param("--samples-per-period must be >= 2");
    }
    let model = model_from(p)?;
    let spec = run_spec(&a.run, a.samples_per_period)?;
    let mut sim = Simulation::new(model.clone(), 0.0);
    let traj = poincare::run(&mut sim, &spec).map_err(run_err)?;
    let metric = Metric::new(
        &traj.poincare,
        &model.derived().q_eq,
        traj.omega,
        0.5 * model.params().d_m,
    );
    let period = classify::period(&traj.poincare, &metric, 1e-4, 16);
    let drift = classify::drift(&traj.tail, &traj.poincare, &metric);
    let mut line = format!(
        "omega = {} rad/s, transient {} periods; RMS:",
        traj.omega, traj.transient_periods
    );
    for i in 0..5 {
        let x: Vec<f64> = traj.dense.iter().map(|y| y[i]).collect();
        let _ = write!(line, " {}={:.4e}", STATE_NAMES[i], rms(&x));
    }
    eprintln!("{line}");
    eprintln!(
        "motion: {} (Poincaré tolerance 1e-4 of amplitude {:.3e} m); transient drift {:.2e}",
        period.map_or("not periodic up to 16 periods".to_string(), |n| format!(
            "period-{n}"
        )),
        metric.amplitude,
        drift
    );
    if drift > 1e-3 {
        eprintln!("warning: Poincaré points have not converged (drift {drift:.2e} of the amplitude); lengthen --transient-time if the motion should be periodic");
    }
    if let Some(path) = &a.out {
        let mut s = String::from("t,x,y,z,phi_x,phi_y,v_x,v_y,v_z,w_x,w_y,F_Nx,F_Ny,F_Nz,M_Nx,M_Ny,n_contact,Q_max,p_max\n");
        for (t, y) in traj.dense_times.iter().zip(&traj.dense) {
            let c = model.contact_state(&[y[0], y[1], y[2], y[3], y[4]]);
            let p_max = if c.q_max > 0.0 {
                model.max_pressure(c.q_max)
            } else {
                0.0
            };
            let _ = write!(s, "{t:e}");
            for v in y.iter().chain(c.load.iter()) {
                let _ = write!(s, ",{v:e}");
            }
            let _ = writeln!(s, ",{},{:e},{:e}", c.n_contact, c.q_max, p_max);
        }
        write_file(path, &s)?;
    }
    if let Some(path) = &a.plot {
        let (dense, spp) = if a.samples_per_period >= PHASE_SAMPLES {
            (traj, a.samples_per_period)
        } else {
            // The same point again, sampled densely for a smooth phase diagram.
            let spec = RunSpec {
                samples_per_period: PHASE_SAMPLES,
                ..spec
            };
            let mut sim = Simulation::new(model.clone(), 0.0);
            let t = poincare::run(&mut sim, &spec).map_err(run_err)?;
            (t, PHASE_SAMPLES)
        };
        response_plot(
            path,
            (1400, 1000),
            &model,
            &dense,
            coord,
            &a.coord,
            spp,
            a.db,
        )?;
    }
    Ok(())
}

/// Dense samples per forcing period behind a phase diagram: enough for a smooth curve.
const PHASE_SAMPLES: u32 = 256;

/// Spectra in dB show this many dB below their largest amplitude.
const DB_RANGE: f64 = 100.0;

/// The four panels of the paper's single-point figures (waveform, spectrum, phase diagram with
/// the Poincaré points, Poincaré section) of coordinate `coord` from a run with dense samples,
/// in display units (µm, mm/s, deg, deg/s); the spectrum in dB re 1 display unit when `db`.
#[allow(clippy::too_many_arguments)]
fn response_plot(
    path: &str,
    size: (u32, u32),
    model: &Model,
    traj: &poincare::Trajectory,
    coord: usize,
    coord_name: &str,
    samples_per_period: u32,
    db: bool,
) -> CliResult {
    let (k, unit) = plot::state_unit(coord_name);
    let vname = STATE_NAMES[coord + 5];
    let (kv, vunit) = plot::state_unit(vname);
    let x: Vec<f64> = traj.dense.iter().map(|y| y[coord]).collect();
    let dt = TAU / traj.omega / samples_per_period as f64;
    let spec_ = amplitude_spectrum(&x, dt, Window::Rectangular);
    let wave_short: Vec<(f64, f64)> = traj
        .dense_times
        .iter()
        .zip(&x)
        .map(|(t, v)| (*t, k * v))
        .take((20 * samples_per_period) as usize)
        .collect();
    let fmax = 3.0 * model.derived().f_nat[4].max(traj.omega / TAU);
    let amp: Vec<(f64, f64)> = spec_
        .freq_hz
        .iter()
        .zip(&spec_.amplitude)
        .skip(1)
        .filter(|(f, _)| **f <= fmax)
        .map(|(f, a)| (*f, k * a))
        .collect();
    let (spectrum_pts, spectrum_label) = if db {
        let top = amp.iter().map(|p| p.1).fold(0.0, f64::max);
        let floor = plot::to_db(top, 1.0, -300.0) - DB_RANGE;
        (
            amp.iter()
                .map(|(f, a)| (*f, plot::to_db(*a, 1.0, floor)))
                .collect(),
            format!("{coord_name} amplitude (dB re 1 {unit})"),
        )
    } else {
        (amp, format!("{coord_name} amplitude ({unit})"))
    };
    let phase: Vec<(f64, f64)> = traj
        .dense
        .iter()
        .map(|y| (k * y[coord], kv * y[coord + 5]))
        .collect();
    let pc: Vec<(f64, f64)> = traj
        .poincare
        .iter()
        .map(|y| (k * y[coord], kv * y[coord + 5]))
        .collect();
    let xl = format!("{coord_name} ({unit})");
    let vl = format!("{vname} ({vunit})");
    let panels = [
        (
            "Waveform (first 20 sampled periods)",
            "t (s)",
            xl.as_str(),
            vec![Series::line("", wave_short, 0)],
        ),
        (
            "Amplitude spectrum",
            "f (Hz)",
            spectrum_label.as_str(),
            vec![Series::line("", spectrum_pts, 0)],
        ),
        (
            "Phase diagram with Poincaré points",
            xl.as_str(),
            vl.as_str(),
            vec![
                Series::line(
                    format!("trajectory ({samples_per_period} samples per period)"),
                    phase,
                    0,
                ),
                Series::markers("Poincaré points", pc.clone(), plot::RED),
            ],
        ),
        (
            "Poincaré section",
            xl.as_str(),
            vl.as_str(),
            vec![Series::markers("", pc, plot::RED)],
        ),
    ];
    plot_result(plot::four_panels(path, size, panels), path)
}

fn spectrum3d(a: Spectrum3dArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    let window = match a.window.as_str() {
        "rect" => Window::Rectangular,
        "hann" => Window::Hann,
        w => return param(format!("--window `{w}` must be rect or hann")),
    };
    if a.samples_per_period < 2 {
        return param("--samples-per-period must be >= 2");
    }
    let (spec, range) = sweep_spec(&a.sweep, a.samples_per_period)?;
    let results = run_sweep(&spec, range)?;
    let mut csv = String::from("param,freq_hz,amplitude\n");
    let mut spectra = Vec::new();
    for r in &results {
        let x: Vec<f64> = r.trajectory.dense.iter().map(|y| y[coord]).collect();
        let dt = TAU / r.trajectory.omega / a.samples_per_period as f64;
        let s = amplitude_spectrum(&x, dt, window);
        let pts: Vec<(f64, f64)> = s
            .freq_hz
            .iter()
            .zip(&s.amplitude)
            .filter(|(f, _)| a.fmax_hz <= 0.0 || **f <= a.fmax_hz)
            .map(|(f, a)| (*f, *a))
            .collect();
        for (f, amp) in &pts {
            let _ = writeln!(csv, "{},{f:e},{amp:e}", r.value);
        }
        spectra.push((r.value, pts));
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        // Waterfall: each spectrum drawn at its swept value, heights up to 3 point spacings.
        let (kp, pl) = plot::param_axis(&spec.param);
        let (k, unit) = plot::state_unit(&a.coord);
        let shown: Vec<(f64, Vec<(f64, f64)>)> = spectra
            .iter()
            .map(|(v, pts)| {
                let p = pts.iter().skip(1).map(|(f, amp)| (*f, k * amp)).collect();
                (kp * v, p)
            })
            .collect();
        let (series, height) = plot::waterfall(&shown, 3.0, a.db.then_some(DB_RANGE), unit);
        let title = format!("3-D spectrum of {} ({height})", a.coord);
        plot_result(plot::chart(path, &title, "f (Hz)", &pl, &series), path)?;
    }
    Ok(())
}

fn frf(a: FrfArgs) -> CliResult {
    let coord = coord_index(&a.coord, "--coord")?;
    match a.method.as_str() {
        "brute" => {}
        "continuation" => {
            return orbit_cli::frf_continuation(
                &a.model, a.from, a.to, &a.coord, &a.out, &a.plot, a.seeds,
            )
        }
        m => return param(format!("--method `{m}` must be brute or continuation")),
    }
    if a.seeds.is_some() {
        return param("--seeds needs --method continuation");
    }
    let sweep_args = SweepArgs {
        param: "exc_omega".into(),
        from: a.from,
        to: a.to,
        points: a.points,
        mode: ModeArg::Up,
        shard: None,
        run: a.run.clone(),
        model: a.model.clone(),
    };
    if a.samples_per_period < 2 {
        return param("--samples-per-period must be >= 2");
    }
    let (up, range) = sweep_spec(&sweep_args, a.samples_per_period)?;
    let down = SweepSpec {
        mode: Mode::Down,
        ..up.clone()
    };
    let bar = progress_bar(2 * range.len() as u64);
    let tick = || bar.inc(1);
    // The two continuations are independent: run them side by side.
    let (ru, rd) = rayon::join(
        || up.run(range.clone(), &tick),
        || down.run(range.clone(), &tick),
    );
    bar.finish_and_clear();
    let (ru, rd) = (ru.map_err(run_err)?, rd.map_err(run_err)?);
    let rms_of = |r: &PointResult| -> [f64; 5] {
        std::array::from_fn(|i| rms(&r.trajectory.dense.iter().map(|y| y[i]).collect::<Vec<_>>()))
    };
    let mut csv = String::from("direction,exc_omega,rms_x,rms_y,rms_z,rms_phi_x,rms_phi_y\n");
    let mut series = Vec::new();
    for (name, rs, color) in [("up", &ru, 0), ("down", &rd, 1)] {
        let mut pts = Vec::new();
        for r in rs {
            let v = rms_of(r);
            let _ = writeln!(
                csv,
                "{name},{},{:e},{:e},{:e},{:e},{:e}",
                r.value, v[0], v[1], v[2], v[3], v[4]
            );
            if coord < 5 {
                pts.push((r.value, plot::state_unit(&a.coord).0 * v[coord]));
            }
        }
        series.push(Series::line(format!("sweep {name}"), pts, color));
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        if coord >= 5 {
            return param("--coord for frf must be a displacement (x, y, z, phi_x, phi_y)");
        }
        plot_result(
            plot::chart(
                path,
                &format!("RMS amplitude-frequency curve of {}", a.coord),
                "ω (rad/s)",
                &format!("RMS {} ({})", a.coord, plot::state_unit(&a.coord).1),
                &series,
            ),
            path,
        )?;
    }
    Ok(())
}

fn modes(a: ModesArgs) -> CliResult {
    let model = model_from(params_from(&a.model)?)?;
    let d = model.derived();
    if a.json {
        #[derive(serde::Serialize)]
        struct Equilibrium {
            x: f64,
            y: f64,
            z: f64,
            phi_x: f64,
            phi_y: f64,
        }
        #[derive(serde::Serialize)]
        struct ModesJson {
            equilibrium: Equilibrium,
            natural_frequencies_hz: [f64; 5],
            mode_shapes: [[f64; 5]; 5],
        }
        let q = d.q_eq;
        let v = ModesJson {
            equilibrium: Equilibrium {
                x: q[0],
                y: q[1],
                z: q[2],
                phi_x: q[3],
                phi_y: q[4],
            },
            natural_frequencies_hz: d.f_nat,
            mode_shapes: d.mode_shapes,
        };
        println!("{}", serde_json::to_string_pretty(&v).map_err(run_err)?);
    } else {
        println!("static equilibrium (x, y, z m; phi_x, phi_y rad):");
        for (name, q) in STATE_NAMES.iter().zip(&d.q_eq).take(5) {
            println!("  {name:6} = {q:+.6e}");
        }
        println!("M_hold = {:.6e} N·m", d.M_hold);
        println!("natural frequencies and mass-normalised mode shapes (x, y, z, phi_x, phi_y):");
        for i in 0..5 {
            let s: Vec<String> = d.mode_shapes[i]
                .iter()
                .map(|v| format!("{v:+.4e}"))
                .collect();
            println!("  {:9.3} Hz  [{}]", d.f_nat[i], s.join(", "));
        }
    }
    Ok(())
}

fn classify_cmd(a: ClassifyArgs) -> CliResult {
    if !(a.tol > 0.0) {
        return param(format!("--tol {} must be > 0", a.tol));
    }
    let (spec, range) = sweep_spec(&a.sweep, 0)?;
    let results = run_sweep(&spec, range)?;
    let bar = progress_bar(results.len() as u64);
    let rows: Vec<Result<String, String>> = results
        .par_iter()
        .map(|r| {
            let metric = metric_of(r);
            let period = classify::period(&r.trajectory.poincare, &metric, a.tol, a.max_period);
            let omega = r.model.params().exc_omega;
            let lyap = if period.is_none() && a.lyapunov_periods > 0 {
                Some(
                    classify::model_lyapunov(
                        &r.model,
                        &r.last_state,
                        metric.amplitude,
                        a.lyapunov_periods,
                    )
                    .map_err(|e| format!("Lyapunov at {} = {}: {e}", spec.param, r.value))?,
                )
            } else {
                None
            };
            let motion = classify::classify(period, lyap, a.lyapunov_threshold * omega / TAU);
            let drift = classify::drift(&r.trajectory.tail, &r.trajectory.poincare, &metric);
            bar.inc(1);
            Ok(format!(
                "{},{},{},{},{:e},{:e}\n",
                r.value,
                motion.label(),
                period.map_or(String::new(), |n| n.to_string()),
                lyap.map_or(String::new(), |l| format!("{l:e}")),
                metric.amplitude,
                drift
            ))
        })
        .collect();
    bar.finish_and_clear();
    let mut csv = String::from("param,motion,period,lyapunov_per_s,amplitude_m,drift\n");
    for r in rows {
        csv.push_str(&r.map_err(run_err)?);
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None => print!("{csv}"),
    }
    Ok(())
}

/// Joins shard CSVs: rows are grouped into points (consecutive rows with one param value) and
/// the points sorted along the sweep (the direction the files show: ascending when no file has
/// two points), samples kept in file order. The header must be the same in every file.
fn merge(a: MergeArgs) -> CliResult {
    if a.files.is_empty() {
        return param("merge needs at least one shard file");
    }
    let mut header: Option<String> = None;
    let mut points: Vec<(f64, Vec<String>)> = Vec::new();
    let mut descending = None;
    for f in &a.files {
        let text = std::fs::read_to_string(f).map_err(|e| run_err(format!("reading {f}: {e}")))?;
        let mut lines = text.lines();
        let h = lines.next().unwrap_or("").to_string();
        match &header {
            None => header = Some(h),
            Some(h0) if *h0 != h => {
                return param(format!("{f}: header differs from the first file's"))
            }
            _ => {}
        }
        let first = points.len();
        for line in lines.filter(|l| !l.is_empty()) {
            let key = line.split(',').next().unwrap_or("");
            let v: f64 = key
                .parse()
                .map_err(|_| CliError::Param(format!("{f}: bad param value `{key}`")))?;
            let in_this_file = points.len() > first;
            match points.last_mut() {
                Some((pv, rows)) if in_this_file && pv.to_bits() == v.to_bits() => {
                    rows.push(line.to_string())
                }
                _ => points.push((v, vec![line.to_string()])),
            }
        }
        if points.len() > first + 1 {
            descending = Some(points[first + 1].0 < points[first].0);
        }
    }
    let desc = descending.unwrap_or(false);
    points.sort_by(|a, b| {
        if desc {
            b.0.total_cmp(&a.0)
        } else {
            a.0.total_cmp(&b.0)
        }
    });
    for w in points.windows(2) {
        if w[0].0 == w[1].0 {
            return param(format!("point {} appears in more than one shard", w[0].0));
        }
    }
    let mut out = header.unwrap_or_default();
    out.push('\n');
    for (_, rows) in &points {
        for r in rows {
            out.push_str(r);
            out.push('\n');
        }
    }
    write_file(&a.out, &out)
}

fn summary() -> CliResult {
    let started = std::time::Instant::now();
    let p = Params {
        exc_F0: 6000.0,
        exc_omega: 1000.0,
        ..Params::default()
    };
    let model = model_from(p)?;
    let d = model.derived();
    println!("BallScrew default model (MODEL.md defaults)");
    println!("  Hertz constant K     = {:.4e} N/m^1.5", d.K);
    println!("  preload offset z_p   = {:.4e} m", d.z_p);
    println!(
        "  natural frequencies  = {} Hz",
        d.f_nat
            .iter()
            .map(|f| format!("{f:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut sim = Simulation::new(model, 0.0);
    let n = 500;
    let (mut xs, mut zs, mut min_contact) =
        (Vec::with_capacity(n), Vec::with_capacity(n), i32::MAX);
    for k in 1..=n {
        sim.advance(k as f64 * 1e-4).map_err(run_err)?;
        xs.push(sim.state()[0]);
        zs.push(sim.state()[2]);
        min_contact = min_contact.min(sim.outputs().n_contact);
    }
    println!(
        "  0.05 s at exc_F0 = 6000 N, exc_omega = 1000 rad/s (from equilibrium, adaptive solver):"
    );
    println!(
        "    RMS x = {:.4e} m, RMS z = {:.4e} m, balls in contact min {} of {}",
        rms(&xs),
        rms(&zs),
        min_contact,
        2 * Params::default().N_balls
    );
    println!(
        "    {} steps, {:.0} ms",
        sim.stats().accepted,
        started.elapsed().as_secs_f64() * 1e3
    );
    let _ = std::io::stdout().flush();
    Ok(())
}
