//! Command-line glue of the identification tools (`identify`, `impact`, `calibrate`,
//! `compare`): clap argument structs and one `run_*` function per subcommand. File I/O and
//! printing live here; the computations, the parsing of list arguments and the formatting of the
//! tables are in the pure library `ballscrew::identify`. Every error is one line naming the file
//! row or the parameter; the binary exits with status 2 on it.

use ballscrew::identify::calibrate::{calibrate, Limits, TargetMode};
use ballscrew::identify::compare::{compare, Quantity};
use ballscrew::identify::impact::{simulate, Axis, ImpactConfig};
use ballscrew::identify::text;
use ballscrew::identify::{frf_csv, halfpower, identify, svg, Frf, IdentifyOptions, ModeEstimate};
use ballscrew::model::Params;
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};

/// A failed command: one line for stderr.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct CliError(pub String);

/// The coordinate hit and measured (the library's [`Axis`] on the command line).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AxisArg {
    /// Radial x (force F_x, acceleration of x).
    X,
    /// Radial y.
    Y,
    /// Axial z.
    Z,
    /// Rocking about x (moment M_x, angular acceleration).
    #[value(name = "phi_x")]
    PhiX,
    /// Rocking about y.
    #[value(name = "phi_y")]
    PhiY,
}

impl From<AxisArg> for Axis {
    fn from(a: AxisArg) -> Axis {
        match a {
            AxisArg::X => Axis::X,
            AxisArg::Y => Axis::Y,
            AxisArg::Z => Axis::Z,
            AxisArg::PhiX => Axis::PhiX,
            AxisArg::PhiY => Axis::PhiY,
        }
    }
}

/// What the FRF relates the force to (the library's [`Quantity`] on the command line).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum QuantityArg {
    /// Displacement per force (m/N).
    Receptance,
    /// Velocity per force (m/s/N).
    Mobility,
    /// Acceleration per force (m/s²/N), what an accelerometer and `impact` give.
    Accelerance,
}

impl From<QuantityArg> for Quantity {
    fn from(q: QuantityArg) -> Quantity {
        match q {
            QuantityArg::Receptance => Quantity::Receptance,
            QuantityArg::Mobility => Quantity::Mobility,
            QuantityArg::Accelerance => Quantity::Accelerance,
        }
    }
}

/// Model parameters on the command line (defaults are the contract's).
#[derive(Args, Clone, Debug, Default)]
pub struct ModelArgs {
    /// Factor on the Hertz constant (1), default 1.
    #[arg(long)]
    pub stiffness_factor: Option<f64>,
    /// Any other real parameter by its contract name, e.g. `--set F_preload=2000` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

impl ModelArgs {
    /// The parameters: defaults, then `--set` in order, then `--stiffness-factor`.
    pub fn params(&self) -> Result<Params, CliError> {
        let mut p = Params::default();
        for item in &self.set {
            ballscrew::analysis::setter::apply_assignment(&mut p, item)
                .map_err(|e| CliError(e.to_string()))?;
        }
        if let Some(s) = self.stiffness_factor {
            p.stiffness_factor = s;
        }
        p.validate().map_err(|e| CliError(e.to_string()))?;
        Ok(p)
    }
}

fn read_frf(path: &Path) -> Result<Frf, CliError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| CliError(format!("{}: {e}", path.display())))?;
    frf_csv::parse(&text).map_err(|e| CliError(format!("{}: {e}", path.display())))
}

fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|e| CliError(format!("{}: {e}", path.display())))
}

/// `identify`: natural frequencies and damping ratios from a measured FRF.
#[derive(Args, Clone, Debug)]
pub struct IdentifyArgs {
    /// The FRF as CSV: header `frequency_hz,magnitude`, `frequency_hz,magnitude_db`,
    /// `frequency_hz,real,imag` or `frequency_hz,magnitude,phase_deg`; `#` lines are comments.
    #[arg(long, required_unless_present = "half_power")]
    pub frf: Option<PathBuf>,
    /// Print `{"modes": [...]}` as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Instead of a file: three reported frequencies F1,FN,F2 (Hz) for eq. 26, checked for bracketing.
    #[arg(long, value_name = "F1,FN,F2", conflicts_with = "frf")]
    pub half_power: Option<String>,
    /// Smallest peak prominence counted as a resonance (dB), default 3.
    #[arg(long, default_value_t = 3.0)]
    pub min_prominence_db: f64,
    /// Fewer samples inside a half-power band than this trigger a warning, default 5.
    #[arg(long, default_value_t = 5)]
    pub min_band_samples: usize,
}

/// Runs `identify`.
pub fn run_identify(args: &IdentifyArgs) -> Result<(), CliError> {
    if let Some(points) = &args.half_power {
        let v = text::parse_half_power(points).map_err(CliError)?;
        let (zeta, warning) = halfpower::from_points(v[0], v[1], v[2]);
        let mode = ModeEstimate {
            natural_frequency_hz: v[1],
            damping_ratio: Some(zeta),
            fit: None,
            warnings: warning.into_iter().collect(),
            half_power_points: (Some(v[0]), Some(v[2])),
        };
        return output(args.json, std::slice::from_ref(&mode));
    }
    let path = args
        .frf
        .as_ref()
        .ok_or_else(|| CliError("--frf FILE is required".into()))?;
    let frf = read_frf(path)?;
    if !args.min_prominence_db.is_finite() || args.min_prominence_db < 0.0 {
        return Err(CliError(format!(
            "--min-prominence-db {}: must be finite and >= 0",
            args.min_prominence_db
        )));
    }
    let opt = IdentifyOptions {
        min_prominence: 10f64.powf(args.min_prominence_db / 20.0),
        min_band_samples: args.min_band_samples,
        ..IdentifyOptions::default()
    };
    output(args.json, &identify(&frf, &opt).modes)
}

fn output(json: bool, modes: &[ModeEstimate]) -> Result<(), CliError> {
    if json {
        let doc = ballscrew::identify::Identification {
            modes: modes.to_vec(),
        };
        println!(
            "{}",
            serde_json::to_string(&doc).map_err(|e| CliError(e.to_string()))?
        );
    } else {
        print!("{}", text::modes_table(modes));
    }
    Ok(())
}

/// `impact`: a simulated impact test on the model, written as an FRF CSV and an SVG plot.
#[derive(Args, Clone, Debug)]
pub struct ImpactArgs {
    /// Coordinate hit and measured (driving point).
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// Peak of the half-sine pulse (N, or N·m for phi_x/phi_y).
    #[arg(long, default_value_t = 10.0)]
    pub peak_force: f64,
    /// Pulse duration (s).
    #[arg(long, default_value_t = 3e-4)]
    pub pulse_duration: f64,
    /// Sample rate (Hz).
    #[arg(long, default_value_t = 20480.0)]
    pub sample_rate: f64,
    /// Samples per record (power of two); default: 20 decay times of the slowest mode.
    #[arg(long)]
    pub samples: Option<usize>,
    /// Exponential window time constant on the response (s); identified ζ are corrected for it.
    #[arg(long)]
    pub exp_window_tau: Option<f64>,
    /// Accelerometer noise RMS relative to the peak response.
    #[arg(long, default_value_t = 0.0)]
    pub noise: f64,
    /// H1 averages.
    #[arg(long, default_value_t = 1)]
    pub averages: usize,
    /// Noise seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output CSV (`frequency_hz,real,imag`, accelerance).
    #[arg(long, default_value = "impact.csv")]
    pub out: PathBuf,
    /// Output SVG plot of |H| in dB; default: the CSV name with .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
}

/// Runs `impact`: simulates, writes CSV and plot, identifies the FRF and prints it against the model.
pub fn run_impact(args: &ImpactArgs) -> Result<(), CliError> {
    let params = args.model.params()?;
    let axis = Axis::from(args.axis);
    let cfg = ImpactConfig {
        axis,
        peak_force: args.peak_force,
        pulse_duration: args.pulse_duration,
        sample_rate: args.sample_rate,
        samples: args.samples,
        exp_window_tau: args.exp_window_tau,
        noise: args.noise,
        averages: args.averages,
        seed: args.seed,
        ..ImpactConfig::default()
    };
    let rec = simulate(&params, &cfg).map_err(|e| CliError(e.to_string()))?;
    let mut comments = vec![
        format!("ballscrew impact: driving-point accelerance on {} (m/s^2/N or rad/s^2/(N m)), H1, {} average(s)", axis.name(), cfg.averages),
        format!("half-sine pulse {} (N or N m) for {} s; {} samples at {} Hz", cfg.peak_force, cfg.pulse_duration, rec.force.len(), cfg.sample_rate),
        match cfg.exp_window_tau {
            Some(t) => format!("exponential window on the response, tau = {t} s: identified damping includes 1/(omega tau)"),
            None => "no window (the record spans >= 20 decay times of the slowest mode)".into(),
        },
    ];
    comments.extend(rec.warnings.iter().map(|w| format!("warning: {w}")));
    write_file(&args.out, &frf_csv::write(&rec.frf, &comments))?;
    let plot_path = args
        .plot
        .clone()
        .unwrap_or_else(|| args.out.with_extension("svg"));
    let db: Vec<f64> = rec
        .frf
        .magnitude()
        .iter()
        .map(|m| 20.0 * m.log10())
        .collect();
    let marks: Vec<f64> = rec
        .expected
        .iter()
        .map(|m| m.natural_frequency_hz)
        .collect();
    let series = [svg::Series {
        label: "impact H1",
        x: &rec.frf.frequency_hz,
        y: db,
        color: "#1f77b4",
    }];
    let title = format!(
        "Simulated impact test, driving point {} (dashed: linear natural frequencies)",
        axis.name()
    );
    write_file(
        &plot_path,
        &svg::plot(
            &title,
            "frequency [Hz]",
            "|accelerance| [dB re 1 SI]",
            &series,
            &marks,
        ),
    )?;
    for w in &rec.warnings {
        println!("warning: {w}");
    }
    println!("wrote {} and {}", args.out.display(), plot_path.display());
    let ident = identify(&rec.frf, &IdentifyOptions::default());
    print!(
        "{}",
        text::impact_table(&rec.expected, &ident, cfg.exp_window_tau)
    );
    Ok(())
}

/// `calibrate`: the stiffness factor that puts a linearised mode at a measured frequency.
#[derive(Args, Clone, Debug)]
#[group(id = "target", required = true, multiple = false, args = ["target_axial_hz", "target_radial_hz"])]
pub struct CalibrateArgs {
    /// Target frequency of the axial mode (Hz).
    #[arg(long)]
    pub target_axial_hz: Option<f64>,
    /// Target frequency of the radial mode (Hz), the one along `--radial-direction`.
    #[arg(long)]
    pub target_radial_hz: Option<f64>,
    /// Which radial mode: the one dominated by x or by y.
    #[arg(long, value_enum, default_value = "x")]
    pub radial_direction: RadialDirection,
    /// Largest preload deflection δ0 as a fraction of A.
    #[arg(long, default_value_t = 0.1)]
    pub max_deflection_ratio: f64,
    /// Allowed contact angle at preload (deg), as MIN,MAX.
    #[arg(long, default_value = "30,60", value_name = "MIN,MAX")]
    pub contact_angle_range_deg: String,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
    /// The model (its stiffness factor is the starting point).
    #[command(flatten)]
    pub model: ModelArgs,
}

/// Radial direction of the calibrated mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum RadialDirection {
    /// Mode dominated by x.
    X,
    /// Mode dominated by y.
    Y,
}

/// Runs `calibrate`.
pub fn run_calibrate(args: &CalibrateArgs) -> Result<(), CliError> {
    let params = args.model.params()?;
    let (mode, target) = match (args.target_axial_hz, args.target_radial_hz) {
        (Some(f), _) => (TargetMode::Axial, f),
        (None, Some(f)) => (
            match args.radial_direction {
                RadialDirection::X => TargetMode::RadialX,
                RadialDirection::Y => TargetMode::RadialY,
            },
            f,
        ),
        (None, None) => {
            return Err(CliError(
                "give --target-axial-hz or --target-radial-hz".into(),
            ))
        }
    };
    let range = text::parse_angle_range(&args.contact_angle_range_deg).map_err(CliError)?;
    if args.max_deflection_ratio.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(CliError(format!(
            "--max-deflection-ratio {}: must be > 0",
            args.max_deflection_ratio
        )));
    }
    let limits = Limits {
        max_deflection_ratio: args.max_deflection_ratio,
        min_contact_angle: range.0.to_radians(),
        max_contact_angle: range.1.to_radians(),
    };
    let cal = calibrate(&params, mode, target, &limits).map_err(|e| CliError(e.to_string()))?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string(&cal).map_err(|e| CliError(e.to_string()))?
        );
    } else {
        print!("{}", text::calibration_text(&cal));
    }
    Ok(())
}

/// `compare`: the model's linear FRF against a measured FRF, with natural frequency differences.
#[derive(Args, Clone, Debug)]
pub struct CompareArgs {
    /// The measured FRF (same formats as `identify`).
    #[arg(long)]
    pub frf: PathBuf,
    /// Driving-point coordinate the measurement was taken on.
    #[arg(long, value_enum, default_value = "z")]
    pub axis: AxisArg,
    /// What the measured FRF is.
    #[arg(long, value_enum, default_value = "accelerance")]
    pub quantity: QuantityArg,
    /// Output SVG plot; default: the FRF name with `.compare.svg`.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the frequency pairs as JSON.
    #[arg(long)]
    pub json: bool,
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
}

/// Runs `compare`.
pub fn run_compare(args: &CompareArgs) -> Result<(), CliError> {
    let params = args.model.params()?;
    let (axis, quantity) = (Axis::from(args.axis), Quantity::from(args.quantity));
    let model = ballscrew::model::Model::new(params).map_err(|e| CliError(e.to_string()))?;
    let measured = read_frf(&args.frf)?;
    let cmp = compare(
        &model,
        &measured,
        axis,
        quantity,
        &IdentifyOptions::default(),
    );
    let plot_path = args
        .plot
        .clone()
        .unwrap_or_else(|| args.frf.with_extension("compare.svg"));
    let db = |v: Vec<f64>| v.iter().map(|m| 20.0 * m.log10()).collect::<Vec<f64>>();
    let series = [
        svg::Series {
            label: "measured",
            x: &measured.frequency_hz,
            y: db(measured.magnitude()),
            color: "#1f77b4",
        },
        svg::Series {
            label: "model (linear)",
            x: &measured.frequency_hz,
            y: db(cmp.model_frf.iter().map(|h| h.norm()).collect()),
            color: "#d62728",
        },
    ];
    let title = format!(
        "Model vs measured FRF, {} on {}",
        format!("{quantity:?}").to_lowercase(),
        axis.name()
    );
    write_file(
        &plot_path,
        &svg::plot(
            &title,
            "frequency [Hz]",
            "|H| [dB re 1 SI]",
            &series,
            &model.derived().f_nat,
        ),
    )?;
    if args.json {
        println!("{}", serde_json::json!({ "pairs": cmp.pairs }));
    } else {
        println!("wrote {}", plot_path.display());
        print!("{}", text::compare_table(&cmp));
    }
    Ok(())
}
