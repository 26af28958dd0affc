//! `ballscrew`: the analysis tool. Each of the paper's Section 3 studies is one subcommand on
//! the same model core as the FMU. Parameter errors: one line on stderr, exit status 2.

#[path = "ballscrew/bifurcation.rs"]
mod bifurcation;
#[path = "ballscrew/classify.rs"]
mod classify_cmd;
#[path = "ballscrew/drive.rs"]
mod drive;
#[path = "ballscrew/figures/mod.rs"]
mod figures;
#[path = "ballscrew/frf.rs"]
mod frf;
#[path = "ballscrew/map.rs"]
mod map;
#[path = "ballscrew/merge.rs"]
mod merge;
#[path = "ballscrew/modes.rs"]
mod modes;
#[path = "ballscrew/orbit.rs"]
mod orbit_cli;
#[path = "ballscrew/plot.rs"]
mod plot;
#[path = "ballscrew/simulate.rs"]
mod simulate;
#[path = "ballscrew/spectrum3d.rs"]
mod spectrum3d;
#[path = "ballscrew/summary.rs"]
mod summary;

use ballscrew::analysis::classify::{self, Metric};
use ballscrew::analysis::poincare::RunSpec;
use ballscrew::analysis::sweep::{self, Mode, PointResult, SweepSpec};
use ballscrew::analysis::{setter, state_index, STATE_NAMES};
#[path = "ballscrew/identify.rs"]
mod identify_cli;
use ballscrew::model::{Model, Params};
use clap::{Args, Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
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
    /// Set a parameter, SI units: --set exc_F0=6000 (repeatable; see docs/model.md for the
    /// names).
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
    /// Swept parameter (any real or integer parameter; see docs/model.md for the names).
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
    /// With --method continuation --seeds N: also seed from brute-force sweeps up and down of
    /// this many points, one slowest decay time each (`continue --sweep-points`); finds the
    /// resonant branch of a hysteresis loop that only a sweep stays on. 0 (default): none.
    #[arg(long, value_name = "K", default_value_t = 0)]
    sweep_points: usize,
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
        Command::Simulate(a) => simulate::run(a),
        Command::Bifurcation(a) => bifurcation::run(a),
        Command::Spectrum3d(a) => spectrum3d::run(a),
        Command::Frf(a) => frf::run(a),
        Command::Modes(a) => modes::run(a),
        Command::Drive(a) => drive::run(a),
        Command::Classify(a) => classify_cmd::run(a),
        Command::Map(a) => map::run(a),
        Command::Merge(a) => merge::run(a),
        Command::Summary => summary::run(),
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

/// Dense samples per forcing period behind a phase diagram: enough for a smooth curve.
const PHASE_SAMPLES: u32 = 256;

/// Spectra in dB show this many dB below their largest amplitude.
const DB_RANGE: f64 = 100.0;
