//! `ballscrew drive`: the feed drive (`BallScrewDrive` with the servo motor and the axis
//! controller) for a drive engineer: modes, compliance FRFs, a move in closed loop, and the
//! static stiffness against a table force. Numbers on stdout, CSV and PNG into `--out`.

use super::plot::{self, Series};
use super::{param, run_err, CliResult};
use ballscrew::analysis::feed_drive::{
    closed_loop_compliance, free_compliance, held_compliance, peak, stiffness_curve, table_mode,
    torque_to_table,
};
use ballscrew::companions::axis::{AxisParams, Feedback};
use ballscrew::companions::feed_axis::{FeedAxis, FeedAxisOptions};
use ballscrew::companions::servo_motor::ServoMotorParams;
use ballscrew::model::drive::{DriveModel, DriveParams, DRIVE_STATE_NAMES, HELD_COORDS};
use clap::{Args, Subcommand};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The feed drive's analyses.
#[derive(Args)]
pub struct DriveArgs {
    #[command(subcommand)]
    what: DriveCommand,
}

#[derive(Subcommand)]
enum DriveCommand {
    /// Natural frequencies with the motor held, the table's axial mode, k_axial.
    Modes(Common),
    /// The table's compliance z_t/F_t (motor held, and in closed loop), and z_t/T_m.
    Frf(FrfArgs),
    /// A point-to-point move in closed loop: position, following error, current, n_contact.
    Move(MoveArgs),
    /// Static stiffness and balls in contact against the table force, past the loss of preload.
    Stiffness(StiffnessArgs),
}

#[derive(Args, Clone)]
struct Common {
    /// A drive parameter, NAME=VALUE (any BallScrewDrive parameter; repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// A servo motor parameter, NAME=VALUE (repeatable).
    #[arg(long = "motor", value_name = "NAME=VALUE")]
    motor: Vec<String>,
    /// An axis controller parameter, NAME=VALUE (repeatable).
    #[arg(long = "axis", value_name = "NAME=VALUE")]
    axis: Vec<String>,
    /// Directory for the CSV and PNG files (none written without it).
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Args)]
struct FrfArgs {
    #[command(flatten)]
    common: Common,
    /// Lowest frequency (Hz).
    #[arg(long, default_value_t = 20.0)]
    f_min: f64,
    /// Highest frequency (Hz).
    #[arg(long, default_value_t = 1500.0)]
    f_max: f64,
    /// Frequencies of the held FRF.
    #[arg(long, default_value_t = 2000)]
    points: usize,
    /// Frequencies of the closed-loop FRF (simulated; 0: none).
    #[arg(long, default_value_t = 0)]
    closed_loop_points: usize,
    /// Preloads (N) of the held FRF, comma separated (default: the drive's own).
    #[arg(long, value_delimiter = ',')]
    preloads: Vec<f64>,
}

#[derive(Args)]
struct MoveArgs {
    #[command(flatten)]
    common: Common,
    /// Simulated time (s).
    #[arg(long, default_value_t = 0.5)]
    time: f64,
    /// Constant table force (N), e.g. a cutting force.
    #[arg(long, default_value_t = 0.0)]
    force: f64,
}

#[derive(Args)]
struct StiffnessArgs {
    #[command(flatten)]
    common: Common,
    /// Largest table force (N).
    #[arg(long, default_value_t = 8000.0)]
    f_max: f64,
    /// Number of forces from 0 to f_max.
    #[arg(long, default_value_t = 161)]
    points: usize,
}

/// Runs `ballscrew drive …`.
pub fn run(a: DriveArgs) -> CliResult {
    match a.what {
        DriveCommand::Modes(c) => modes(&c),
        DriveCommand::Frf(f) => frf(&f),
        DriveCommand::Move(m) => do_move(&m),
        DriveCommand::Stiffness(s) => stiffness(&s),
    }
}

fn assign<E: std::fmt::Display>(
    what: &str,
    list: &[String],
    mut set: impl FnMut(&str, f64) -> Result<(), E>,
) -> CliResult {
    for a in list {
        let Some((name, value)) = a.split_once('=') else {
            return param(format!("{what} `{a}`: expected NAME=VALUE"));
        };
        let v: f64 = match value.trim() {
            "true" => 1.0,
            "false" => 0.0,
            t => match t.parse() {
                Ok(v) => v,
                Err(_) => return param(format!("{what} `{a}`: `{value}` is not a number")),
            },
        };
        if let Err(e) = set(name.trim(), v) {
            return param(format!("{what} `{a}`: {e}"));
        }
    }
    Ok(())
}

fn parts(c: &Common) -> CliResult<(DriveParams, ServoMotorParams, AxisParams)> {
    let mut d = DriveParams::default();
    assign("--set", &c.set, |n, v| d.set(n, v))?;
    let mut m = ServoMotorParams::default();
    assign("--motor", &c.motor, |n, v| m.set(n, v))?;
    let mut x = AxisParams {
        lead: d.lead,
        ..AxisParams::default()
    };
    assign("--axis", &c.axis, |n, v| x.set(n, v))?;
    d.validate().or_else(param)?;
    m.validate().or_else(param)?;
    x.validate().or_else(param)?;
    Ok((d, m, x))
}

fn drive_model(d: &DriveParams) -> CliResult<DriveModel> {
    DriveModel::new(d.clone()).map_err(|e| super::CliError::Param(e.to_string()))
}

fn out_file(c: &Common, name: &str) -> CliResult<Option<String>> {
    let Some(dir) = &c.out else { return Ok(None) };
    std::fs::create_dir_all(dir).map_err(|e| run_err(format!("{}: {e}", dir.display())))?;
    Ok(Some(dir.join(name).to_string_lossy().into_owned()))
}

fn write(path: &str, text: &str) -> CliResult {
    std::fs::write(path, text).map_err(|e| run_err(format!("{path}: {e}")))
}

fn plotted(r: Result<(), Box<dyn std::error::Error>>, path: &str) -> CliResult {
    r.map_err(|e| run_err(format!("{path}: {e}")))?;
    println!("wrote {path}");
    Ok(())
}

fn modes(c: &Common) -> CliResult {
    let (d, _, _) = parts(c)?;
    let model = drive_model(&d)?;
    let der = model.derived();
    let (table, f_table, share) = table_mode(&model);
    println!(
        "natural frequencies with the motor held (Hz), kinetic energy share of each coordinate:"
    );
    let names: Vec<&str> = HELD_COORDS.iter().map(|&i| DRIVE_STATE_NAMES[i]).collect();
    println!(
        "  mode        f (Hz)  {}",
        names.iter().map(|n| format!("{n:>7}")).collect::<String>()
    );
    let m = ballscrew::analysis::feed_drive::mass_diagonal(&model);
    for (i, shape) in der.mode_shapes.iter().enumerate() {
        let mut line = format!("  f_nat_{}  {:>10.2}  ", i + 1, der.f_nat[i]);
        for (k, &c) in HELD_COORDS.iter().enumerate() {
            let _ = write!(line, "{:>7.3}", m[c] * shape[k] * shape[k]);
        }
        println!("{line}");
    }
    println!(
        "table axial mode: f_nat_{} = {:.2} Hz ({:.1} % of its kinetic energy in z_t)",
        table + 1,
        f_table,
        100.0 * share
    );
    println!(
        "k_axial = {:.4e} N/m (contact {:.4e} condensed, bearing {:.4e}, coupling/p^2 {:.4e})",
        der.k_axial,
        der.k_contact,
        d.k_b,
        d.k_c / (der.p * der.p)
    );
    Ok(())
}

fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
        .collect()
}

fn db(h: f64) -> f64 {
    20.0 * (h / 1e-9).log10()
}

fn frf(a: &FrfArgs) -> CliResult {
    let (d, m, _) = parts(&a.common)?;
    if !(a.f_min > 0.0 && a.f_max > a.f_min && a.points >= 3) {
        return param("need 0 < --f-min < --f-max and --points >= 3");
    }
    let f = log_grid(a.f_min, a.f_max, a.points);
    let preloads = if a.preloads.is_empty() {
        vec![d.F_preload]
    } else {
        a.preloads.clone()
    };
    let mut csv = String::from("f_Hz");
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut series = Vec::new();
    for (k, &fp) in preloads.iter().enumerate() {
        let dp = DriveParams {
            F_preload: fp,
            ..d.clone()
        };
        let model = drive_model(&dp)?;
        let h = held_compliance(&model, &f);
        let (f_peak, h_peak) = peak(&f, &h);
        let (table, f_table, share) = table_mode(&model);
        println!(
            "F_preload {fp} N: held compliance peak {f_peak:.2} Hz ({:.4e} m/N); table axial mode f_nat_{} = {f_table:.2} Hz ({:.1} % in z_t), difference {:+.3} %; static compliance 1/k_axial = {:.4e} m/N",
            h_peak,
            table + 1,
            100.0 * share,
            100.0 * (f_peak / f_table - 1.0),
            1.0 / model.derived().k_axial
        );
        let _ = write!(csv, ",held_zt_over_Ft_m_per_N_Fp{fp}");
        columns.push(h.iter().map(|c| c.norm()).collect());
        let pts: Vec<(f64, f64)> = f.iter().zip(&h).map(|(&x, c)| (x, db(c.norm()))).collect();
        series.push(Series::line(
            format!("motor held, F_preload {fp} N"),
            pts,
            k,
        ));
        series.push(Series::markers(
            format!("axial mode {f_table:.0} Hz"),
            vec![(f_table, db(h_peak))],
            k,
        ));
    }
    let model = drive_model(&d)?;
    let g = torque_to_table(&model, &f);
    csv.push_str(",zt_over_Tm_m_per_Nm");
    columns.push(g.iter().map(|c| c.norm()).collect());
    // The motor free: what the closed loop tends to above the velocity loop's bandwidth,
    // with the drive train's own anti-resonance (the rotor swinging against the held table)
    // and resonance (table against rotor).
    let free = free_compliance(&model, &f);
    let (f_res, _) = peak(&f, &free);
    let anti = f
        .iter()
        .zip(&free)
        .filter(|(&x, _)| x < f_res)
        .min_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
        .map(|(&x, _)| x);
    if let Some(f_anti) = anti {
        println!("motor free (no control): anti-resonance {f_anti:.1} Hz, resonance {f_res:.1} Hz");
    }
    csv.push_str(",free_zt_over_Ft_m_per_N");
    columns.push(free.iter().map(|c| c.norm()).collect());
    series.push(Series::line(
        "motor free (no control)",
        f.iter()
            .zip(&free)
            .map(|(&x, c)| (x, db(c.norm())))
            .collect(),
        preloads.len() + 1,
    ));
    let mut closed: Vec<(f64, f64)> = Vec::new();
    if a.closed_loop_points > 0 {
        for fc in log_grid(a.f_min, a.f_max, a.closed_loop_points) {
            let settle = 0.15;
            let periods = ((0.05 * fc).ceil() as u32).max(4);
            let c =
                closed_loop_compliance(&d, &m, Feedback::FullClosed, fc, 200.0, settle, periods)
                    .map_err(|e| run_err(e.to_string()))?;
            closed.push((fc, c));
        }
        let &(fp, cp) = closed.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        println!("closed loop (full-closed): largest compliance {cp:.4e} m/N at {fp:.1} Hz; towards 0 Hz the velocity loop's integrator holds the table on its scale");
        series.push(Series::dots(
            "closed loop (full-closed)",
            closed.iter().map(|&(x, c)| (x, db(c))).collect(),
            preloads.len(),
        ));
    }
    if let Some(path) = out_file(&a.common, "compliance_frf.csv")? {
        for (k, &x) in f.iter().enumerate() {
            let _ = write!(csv, "\n{x}");
            for col in &columns {
                let _ = write!(csv, ",{:e}", col[k]);
            }
        }
        csv.push('\n');
        write(&path, &csv)?;
        if !closed.is_empty() {
            let mut t = String::from("f_Hz,closed_loop_zt_over_Ft_m_per_N\n");
            for (x, c) in &closed {
                let _ = writeln!(t, "{x},{c:e}");
            }
            write(
                &out_file(&a.common, "compliance_closed_loop.csv")?.unwrap(),
                &t,
            )?;
        }
        let png = out_file(&a.common, "compliance_frf.png")?.unwrap();
        plotted(
            plot::chart(
                &png,
                "Table compliance z_t/F_t",
                "frequency (Hz)",
                "|z_t/F_t| (dB re 1 nm/N)",
                &series,
            ),
            &png,
        )?;
    }
    Ok(())
}

fn do_move(a: &MoveArgs) -> CliResult {
    let (d, m, x) = parts(&a.common)?;
    if !(a.time > 0.0 && a.time <= 100.0) {
        return param("--time must be in (0, 100] s");
    }
    let target = x.z_0 + x.distance;
    let mut axis = FeedAxis::new(d, m, x.clone(), FeedAxisOptions::default())
        .map_err(|e| super::CliError::Param(e.to_string()))?;
    if a.force != 0.0 {
        axis.start_loaded(a.force)
            .map_err(|e| super::CliError::Param(e.to_string()))?;
    }
    let rec = axis.run(a.time, 4).map_err(|e| run_err(e.to_string()))?;
    let last = rec.last().unwrap();
    let e_max = rec.iter().map(|s| s.e_pos.abs()).fold(0.0, f64::max);
    let i_max = rec.iter().map(|s| s.i.abs()).fold(0.0, f64::max);
    let n_min = rec.iter().map(|s| s.n_contact).min().unwrap();
    let t_end = x.t_move + x.profile().duration();
    let settled = rec
        .iter()
        .rposition(|s| (s.z_t - target).abs() > 1e-6)
        .map(|k| rec[(k + 1).min(rec.len() - 1)].t)
        .unwrap_or(0.0);
    let feedback = match x.feedback {
        Feedback::FullClosed => "full-closed",
        Feedback::SemiClosed => "semi-closed",
    };
    println!(
        "move of {:.1} mm ({feedback} loop), profile ends at {t_end:.4} s; table at {:.6} mm at {:.3} s: {:+.3} um from the target",
        1e3 * x.distance,
        1e3 * last.z_t,
        last.t,
        1e6 * (last.z_t - target)
    );
    println!(
        "largest following error {:.2} um; within 1 um of the target from {settled:.4} s ({:.1} ms after the profile); largest current {i_max:.2} A; fewest balls in contact {n_min}",
        1e6 * e_max,
        1e3 * (settled - t_end)
    );
    if let Some(path) = out_file(&a.common, "move.csv")? {
        let mut csv = String::from("t,z_ref,z_t,e_pos,v_t,w_m,i_cmd,i,T_m,n_contact,F_a\n");
        for s in &rec {
            let _ = writeln!(
                csv,
                "{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e}",
                s.t, s.z_ref, s.z_t, s.e_pos, s.v_t, s.w_m, s.i_cmd, s.i, s.t_m, s.n_contact, s.f_a
            );
        }
        write(&path, &csv)?;
        let png = out_file(&a.common, "move.png")?.unwrap();
        let pts = |g: &dyn Fn(&ballscrew::companions::feed_axis::FeedAxisSample) -> f64| {
            rec.iter().map(|s| (s.t, g(s))).collect::<Vec<_>>()
        };
        let panels: Vec<plot::Panel> = vec![
            (
                "Table position".into(),
                "t (s)".into(),
                "mm".into(),
                vec![
                    Series::line("reference z_ref", pts(&|s| 1e3 * s.z_ref), 1),
                    Series::line("table z_t", pts(&|s| 1e3 * s.z_t), 0),
                ],
            ),
            (
                "Following error z_ref - z_fb".into(),
                "t (s)".into(),
                "um".into(),
                vec![Series::line("e_pos", pts(&|s| 1e6 * s.e_pos), 0)],
            ),
            (
                "Motor current".into(),
                "t (s)".into(),
                "A".into(),
                vec![
                    Series::line("command i_cmd", pts(&|s| s.i_cmd), 1),
                    Series::line("current i", pts(&|s| s.i), 0),
                ],
            ),
            (
                "Balls in contact".into(),
                "t (s)".into(),
                "n_contact".into(),
                vec![Series::line("n_contact", pts(&|s| s.n_contact as f64), 0)],
            ),
        ];
        plotted(plot::grid(&png, 2, (800, 500), &panels), &png)?;
    }
    Ok(())
}

fn stiffness(a: &StiffnessArgs) -> CliResult {
    let (d, _, _) = parts(&a.common)?;
    if !(a.f_max > 0.0 && a.points >= 2 && a.points <= 100_000) {
        return param("need --f-max > 0 and 2 <= --points <= 100000");
    }
    let model = drive_model(&d)?;
    let forces: Vec<f64> = (0..a.points)
        .map(|k| a.f_max * k as f64 / (a.points - 1) as f64)
        .collect();
    let curve = stiffness_curve(&model, &forces).map_err(|e| run_err(e.to_string()))?;
    let n0 = curve[0].n_contact;
    let first_loss = curve.iter().find(|p| p.n_contact < n0);
    println!(
        "k_axial at F_t = 0: {:.4e} N/m; Hertz 2^1.5 F_preload = {:.0} N",
        curve[0].k_tangent,
        2f64.powf(1.5) * d.F_preload
    );
    match first_loss {
        Some(p) => println!(
            "first ball unloads between {:.0} and {:.0} N (n_contact {} -> {}); tangent stiffness there {:.4e} N/m ({:.1} % of the unloaded)",
            p.f_t - a.f_max / (a.points - 1) as f64,
            p.f_t,
            n0,
            p.n_contact,
            p.k_tangent,
            100.0 * p.k_tangent / curve[0].k_tangent
        ),
        None => println!("every ball stays in contact up to {} N", a.f_max),
    }
    let last = curve.last().unwrap();
    println!(
        "at {:.0} N: deflection {:.3} um, tangent stiffness {:.4e} N/m, {} balls in contact",
        last.f_t,
        1e6 * last.deflection,
        last.k_tangent,
        last.n_contact
    );
    if let Some(path) = out_file(&a.common, "stiffness.csv")? {
        let mut csv = String::from("F_t,deflection,k_tangent,n_contact,Q_max\n");
        for p in &curve {
            let _ = writeln!(
                csv,
                "{},{:e},{:e},{},{:e}",
                p.f_t, p.deflection, p.k_tangent, p.n_contact, p.q_max
            );
        }
        write(&path, &csv)?;
        let png = out_file(&a.common, "stiffness.png")?.unwrap();
        let hertz = 2f64.powf(1.5) * d.F_preload;
        let kmax = curve[0].k_tangent * 1e-6;
        let panels: Vec<plot::Panel> = vec![
            (
                "Axial stiffness of the table (motor held)".into(),
                "F_t (N)".into(),
                "N/um".into(),
                vec![
                    Series::line(
                        "tangent stiffness",
                        curve.iter().map(|p| (p.f_t, 1e-6 * p.k_tangent)).collect(),
                        0,
                    ),
                    Series::line(
                        "2^1.5 F_preload (Hertz, symmetric pair)",
                        vec![(hertz, 0.0), (hertz, 1.05 * kmax)],
                        2,
                    ),
                ],
            ),
            (
                "Table deflection".into(),
                "F_t (N)".into(),
                "um".into(),
                vec![Series::line(
                    "z_t - z_t(0)",
                    curve.iter().map(|p| (p.f_t, 1e6 * p.deflection)).collect(),
                    0,
                )],
            ),
            (
                "Balls in contact".into(),
                "F_t (N)".into(),
                "n_contact".into(),
                vec![Series::line(
                    "n_contact",
                    curve.iter().map(|p| (p.f_t, p.n_contact as f64)).collect(),
                    0,
                )],
            ),
        ];
        plotted(plot::grid(&png, 3, (600, 450), &panels), &png)?;
    }
    Ok(())
}
