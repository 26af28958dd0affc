//! `ballscrew map`: motion type and amplitude on a grid of two parameters (CSV and a colour
//! chart). The grid, the runs and the classification are `analysis::map`; this file parses the
//! axes, writes the CSV and draws the chart.

use super::plot;
use super::{
    param, params_from, parse_shard, plot_result, progress_bar, run_err, run_spec, write_file,
    CliResult, ModelArgs, RunArgs,
};
use ballscrew::analysis::map::{Axis, ClassifyOptions, MapPoint, MapSpec};
use ballscrew::analysis::setter;
use clap::Args;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Largest number of points one command runs (its results and CSV are held in memory).
const MAX_POINTS: usize = 1_000_000;
/// Largest grid (a larger one runs in shards of at most `MAX_POINTS`).
const MAX_GRID: usize = 1_000_000_000;

#[derive(Args)]
pub struct MapArgs {
    /// Fast axis NAME:FROM:TO:POINTS (SI values, both ends included), e.g. exc_omega:500:12000:100.
    #[arg(long, value_name = "NAME:FROM:TO:POINTS")]
    x: Option<String>,
    /// Slow axis NAME:FROM:TO:POINTS, e.g. exc_F0:1000:15000:50.
    #[arg(long, value_name = "NAME:FROM:TO:POINTS")]
    y: Option<String>,
    /// Run only shard K of N (contiguous blocks of grid points); join with `ballscrew merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    model: ModelArgs,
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
    /// CSV: point,ix,iy,<x>,<y>,motion,period,lyapunov_per_s,amplitude_m,drift.
    #[arg(long)]
    out: Option<String>,
    /// Colour chart of motion type and amplitude (PNG or SVG).
    #[arg(long)]
    plot: Option<String>,
    /// Draw --plot from this map CSV (e.g. merged shards) instead of computing.
    #[arg(long, value_name = "CSV")]
    from_csv: Option<String>,
}

/// The CSV header for axes `x` and `y` (the contract of `--out`).
pub fn header(x: &str, y: &str) -> String {
    format!("point,ix,iy,{x},{y},motion,period,lyapunov_per_s,amplitude_m,drift")
}

/// One CSV row (with its newline).
pub fn row(p: &MapPoint) -> String {
    format!(
        "{},{},{},{},{},{},{},{},{:e},{:e}\n",
        p.index,
        p.ix,
        p.iy,
        p.x,
        p.y,
        p.motion.label(),
        p.period.map_or(String::new(), |n| n.to_string()),
        p.lyapunov.map_or(String::new(), |l| format!("{l:e}")),
        p.amplitude,
        p.drift
    )
}

fn parse_axis(flag: &str, text: &str) -> CliResult<(String, f64, f64, usize)> {
    let parts: Vec<&str> = text.split(':').collect();
    let [name, from, to, points] = parts[..] else {
        return param(format!(
            "{flag} `{text}` must be NAME:FROM:TO:POINTS, e.g. exc_omega:500:12000:100"
        ));
    };
    let name = name.trim();
    match setter::kind(name) {
        None => {
            return param(format!(
                "{flag}: unknown parameter `{name}` (see docs/model.md for the names)"
            ))
        }
        Some(setter::Kind::Boolean) => {
            return param(format!(
                "{flag}: parameter `{name}` is a boolean and cannot be mapped"
            ))
        }
        _ => {}
    }
    let num = |s: &str, what: &str| -> CliResult<f64> {
        match s.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => param(format!(
                "{flag} `{text}`: {what} `{s}` is not a finite number"
            )),
        }
    };
    let (from, to) = (num(from, "FROM")?, num(to, "TO")?);
    let points = match points.trim().parse::<usize>() {
        Ok(n) if n >= 1 => n,
        _ => {
            return param(format!(
                "{flag} `{text}`: POINTS `{points}` must be an integer >= 1"
            ))
        }
    };
    Ok((name.to_string(), from, to, points))
}

fn spec_from(a: &MapArgs) -> CliResult<MapSpec> {
    let (Some(xs), Some(ys)) = (&a.x, &a.y) else {
        return param("map needs --x and --y (NAME:FROM:TO:POINTS), or --from-csv with --plot");
    };
    let (xn, x0, x1, nx) = parse_axis("--x", xs)?;
    let (yn, y0, y1, ny) = parse_axis("--y", ys)?;
    if xn == yn {
        return param(format!(
            "--x and --y are both `{xn}`: map two different parameters"
        ));
    }
    if !matches!(nx.checked_mul(ny), Some(n) if n <= MAX_GRID) {
        return param(format!(
            "--x and --y: {nx} × {ny} points is more than {MAX_GRID}"
        ));
    }
    if a.tol.is_nan() || a.tol <= 0.0 {
        return param(format!("--tol {} must be > 0", a.tol));
    }
    if !a.lyapunov_threshold.is_finite() {
        return param("--lyapunov-threshold must be finite");
    }
    let spec = MapSpec {
        base: params_from(&a.model)?,
        x: Axis::linspace(&xn, x0, x1, nx),
        y: Axis::linspace(&yn, y0, y1, ny),
        run: run_spec(&a.run, 0)?,
        classify: ClassifyOptions {
            tol: a.tol,
            max_period: a.max_period,
            lyapunov_periods: a.lyapunov_periods,
            lyapunov_threshold: a.lyapunov_threshold,
        },
    };
    // Models at the corners are built first, so a bad range fails before any work.
    for k in spec.corners() {
        if let Err(e) = spec.point_model(k) {
            return param(e);
        }
    }
    Ok(spec)
}

pub fn run(a: MapArgs) -> CliResult {
    if let Some(csv) = &a.from_csv {
        let Some(path) = &a.plot else {
            return param("--from-csv needs --plot");
        };
        if a.x.is_some() || a.y.is_some() || a.out.is_some() || a.shard.is_some() {
            return param("--from-csv only draws --plot: drop --x, --y, --out and --shard");
        }
        let text =
            std::fs::read_to_string(csv).map_err(|e| run_err(format!("reading {csv}: {e}")))?;
        let (xn, yn, cells) = parse_csv(&text).or_else(|e| param(format!("{csv}: {e}")))?;
        return plot_result(chart(path, &xn, &yn, &cells), path);
    }
    let spec = spec_from(&a)?;
    let range = match &a.shard {
        Some(s) => parse_shard(s, spec.len())?,
        None => 0..spec.len(),
    };
    if range.len() > MAX_POINTS {
        return param(format!(
            "--x and --y: {} points in one run is more than {MAX_POINTS}; run the map in shards (--shard K/N)",
            range.len()
        ));
    }
    let bar = progress_bar(range.len() as u64);
    let points = spec.run(range, &|| bar.inc(1)).map_err(run_err)?;
    bar.finish_and_clear();
    let mut csv = header(&spec.x.param, &spec.y.param);
    csv.push('\n');
    for p in &points {
        csv.push_str(&row(p));
    }
    let unconverged: Vec<&MapPoint> = points
        .iter()
        .filter(|p| p.period.is_some() && p.drift > 1e-3)
        .collect();
    if let Some(p) = unconverged.first() {
        eprintln!(
            "warning: {} periodic points have not converged (transient drift > 1e-3 of the amplitude; \
             first at {} = {}, {} = {}); lengthen --transient-time",
            unconverged.len(),
            spec.x.param,
            p.x,
            spec.y.param,
            p.y
        );
    }
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if a.plot.is_none() => print!("{csv}"),
        None => {}
    }
    if let Some(path) = &a.plot {
        let cells: Vec<Cell> = points
            .iter()
            .map(|p| Cell {
                ix: p.ix,
                iy: p.iy,
                x: p.x,
                y: p.y,
                motion: p.motion.label(),
                amplitude: p.amplitude,
            })
            .collect();
        plot_result(chart(path, &spec.x.param, &spec.y.param, &cells), path)?;
    }
    Ok(())
}

/// What the chart needs of a point.
struct Cell {
    ix: usize,
    iy: usize,
    x: f64,
    y: f64,
    motion: String,
    amplitude: f64,
}

fn parse_csv(text: &str) -> Result<(String, String, Vec<Cell>), String> {
    let mut lines = text.lines();
    let h: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    if h.len() != 10 || h[..3] != ["point", "ix", "iy"] || h[5] != "motion" {
        return Err("not a `ballscrew map` CSV (header point,ix,iy,<x>,<y>,motion,…)".into());
    }
    let mut cells = Vec::new();
    for (n, line) in lines.enumerate().filter(|(_, l)| !l.is_empty()) {
        let f: Vec<&str> = line.split(',').collect();
        let bad = || format!("line {}: `{line}` is not a map row", n + 2);
        if f.len() != 10 {
            return Err(bad());
        }
        let int = |s: &str| s.parse::<usize>().map_err(|_| bad());
        let real = |s: &str| s.parse::<f64>().map_err(|_| bad());
        cells.push(Cell {
            ix: int(f[1])?,
            iy: int(f[2])?,
            x: real(f[3])?,
            y: real(f[4])?,
            motion: f[5].to_string(),
            amplitude: real(f[8])?,
        });
    }
    if cells.is_empty() {
        return Err("no points".into());
    }
    if cells.iter().any(|c| c.ix > MAX_GRID || c.iy > MAX_GRID) {
        return Err("grid index out of range".into());
    }
    Ok((h[3].to_string(), h[4].to_string(), cells))
}

/// Axis label and the factor from SI to the display unit.
fn display(param: &str, max_abs: f64) -> (String, f64) {
    match param {
        "exc_omega" => ("ω = exc_omega (rad/s)".into(), 1.0),
        "exc_F0" if max_abs >= 1e3 => ("F0 = exc_F0 (kN)".into(), 1e-3),
        "exc_F0" => ("F0 = exc_F0 (N)".into(), 1.0),
        "F_preload" if max_abs >= 1e3 => ("F_preload (kN)".into(), 1e-3),
        "F_preload" => ("F_preload (N)".into(), 1.0),
        p => (format!("{p} (SI)"), 1.0),
    }
}

/// Legend category of a motion label and its colour (all on the 6×6×6 cube of the indexed
/// PNG, so they survive quantisation exactly). Order = legend order.
fn category(motion: &str) -> (usize, &'static str, RGBColor) {
    const PERIODS: [RGBColor; 6] = [
        RGBColor(51, 102, 204),
        RGBColor(51, 153, 51),
        RGBColor(255, 153, 0),
        RGBColor(153, 51, 204),
        RGBColor(0, 204, 204),
        RGBColor(153, 102, 51),
    ];
    const NAMES: [&str; 6] = [
        "period-1", "period-2", "period-3", "period-4", "period-5", "period-6",
    ];
    if let Some(n) = motion
        .strip_prefix("period-")
        .and_then(|n| n.parse::<usize>().ok())
    {
        return match n {
            1..=6 => (n - 1, NAMES[n - 1], PERIODS[n - 1]),
            _ => (6, "period ≥ 7", RGBColor(255, 153, 204)),
        };
    }
    match motion {
        "quasi-periodic" => (7, "quasi-periodic", RGBColor(255, 204, 0)),
        "chaotic" => (8, "chaotic", RGBColor(204, 0, 0)),
        "aperiodic" => (9, "aperiodic (no Lyapunov)", RGBColor(102, 102, 102)),
        _ => (10, "other", BLACK),
    }
}

/// Sequential colour of bin ⌊6t⌋ for t in [0, 1] (dark blue → green → yellow), on the
/// colour cube.
fn ramp(t: f64) -> RGBColor {
    const STOPS: [(u8, u8, u8); 6] = [
        (51, 0, 102),
        (51, 51, 153),
        (0, 102, 153),
        (0, 153, 102),
        (102, 204, 51),
        (255, 255, 0),
    ];
    let i = ((t.clamp(0.0, 1.0) * 6.0).floor() as usize).min(5);
    let (r, g, b) = STOPS[i];
    RGBColor(r, g, b)
}

/// Cell edges along one axis from the distinct values (by index): midpoints between
/// neighbours, half a spacing beyond the ends.
fn edges(values: &[(usize, f64)], scale: f64) -> Vec<(f64, f64)> {
    let v: Vec<f64> = values.iter().map(|p| p.1 * scale).collect();
    let n = v.len();
    (0..n)
        .map(|i| {
            let half_left = if i > 0 {
                0.5 * (v[i] - v[i - 1])
            } else if n > 1 {
                0.5 * (v[1] - v[0])
            } else {
                0.5 * v[0].abs().max(1e-12)
            };
            let half_right = if i + 1 < n {
                0.5 * (v[i + 1] - v[i])
            } else {
                half_left
            };
            (v[i] - half_left, v[i] + half_right)
        })
        .collect()
}

fn axis_values(cells: &[Cell], x: bool) -> Vec<(usize, f64)> {
    let mut v: Vec<(usize, f64)> = cells
        .iter()
        .map(|c| if x { (c.ix, c.x) } else { (c.iy, c.y) })
        .collect();
    v.sort_by_key(|p| p.0);
    v.dedup_by_key(|p| p.0);
    v
}

fn tick(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() < 1e-2 || v.abs() >= 1e5 {
        format!("{v:.2e}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn chart(
    path: &str,
    xname: &str,
    yname: &str,
    cells: &[Cell],
) -> Result<(), Box<dyn std::error::Error>> {
    if cells.is_empty() {
        return Err("no points to draw (an empty shard?)".into());
    }
    plot::init_font();
    let size = (1580u32, 720u32);
    if path.to_ascii_lowercase().ends_with(".svg") {
        let root = SVGBackend::new(path, size).into_drawing_area();
        draw(&root, xname, yname, cells)?;
        root.present()?;
    } else {
        let mut rgb = vec![0u8; 3 * size.0 as usize * size.1 as usize];
        {
            let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
            draw(&root, xname, yname, cells)?;
            root.present()?;
        }
        plot::write_indexed_png(path, size, &rgb)?;
    }
    Ok(())
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    xname: &str,
    yname: &str,
    cells: &[Cell],
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let xs = axis_values(cells, true);
    let ys = axis_values(cells, false);
    let max_abs = |v: &[(usize, f64)]| v.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let (xlabel, xscale) = display(xname, max_abs(&xs));
    let (ylabel, yscale) = display(yname, max_abs(&ys));
    let xe = edges(&xs, xscale);
    let ye = edges(&ys, yscale);
    let pos = |v: &[(usize, f64)], i: usize| v.binary_search_by_key(&i, |p| p.0).unwrap_or(0);
    let rect = |c: &Cell| {
        let (x0, x1) = xe[pos(&xs, c.ix)];
        let (y0, y1) = ye[pos(&ys, c.iy)];
        ((x0, y0), (x1, y1))
    };
    let xr = (
        xe[0].0.min(xe[xe.len() - 1].1),
        xe[0].0.max(xe[xe.len() - 1].1),
    );
    let yr = (
        ye[0].0.min(ye[ye.len() - 1].1),
        ye[0].0.max(ye[ye.len() - 1].1),
    );

    let (left, right) = root.split_horizontally(820);
    let (left, legend_area) = left.split_horizontally(620);
    // Motion type.
    let mut chart = ChartBuilder::on(&left)
        .caption(
            format!("Motion type ({} points)", cells.len()),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(xlabel.as_str())
        .y_desc(ylabel.as_str())
        .label_style(("sans-serif", 14))
        .x_labels(7)
        .y_labels(7)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()?;
    let mut present: Vec<(usize, &'static str, RGBColor)> =
        cells.iter().map(|c| category(&c.motion)).collect();
    present.sort_by_key(|c| c.0);
    present.dedup_by_key(|c| c.0);
    chart.draw_series(cells.iter().map(|c| {
        let (a, b) = rect(c);
        Rectangle::new([a, b], category(&c.motion).2.filled())
    }))?;
    // Legend of the motion types present, in its own column beside the chart.
    legend_area.draw(&Text::new(
        "motion type",
        (8, 52),
        ("sans-serif", 16).into_font(),
    ))?;
    for (i, (_, name, color)) in present.iter().enumerate() {
        let y = 84 + 28 * i as i32;
        legend_area.draw(&Rectangle::new([(8, y - 9), (26, y + 9)], color.filled()))?;
        legend_area.draw(&Rectangle::new([(8, y - 9), (26, y + 9)], BLACK))?;
        legend_area.draw(&Text::new(
            *name,
            (34, y - 8),
            ("sans-serif", 15).into_font(),
        ))?;
    }

    // Amplitude, log scale, with a colour bar.
    let (amp_area, bar_area) = right.split_horizontally(620);
    let logs: Vec<f64> = cells
        .iter()
        .map(|c| {
            if c.amplitude > 0.0 {
                c.amplitude.log10()
            } else {
                f64::NAN
            }
        })
        .collect();
    let (mut lo, mut hi) = logs
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        (lo, hi) = (-9.0, -3.0);
    }
    if hi - lo < 1e-6 {
        (lo, hi) = (lo - 0.5, hi + 0.5);
    }
    let t = |l: f64| {
        if l.is_finite() {
            (l - lo) / (hi - lo)
        } else {
            0.0
        }
    };
    let mut chart = ChartBuilder::on(&amp_area)
        .caption("Amplitude A (m), log scale", ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(xlabel.as_str())
        .y_desc(ylabel.as_str())
        .label_style(("sans-serif", 14))
        .x_labels(7)
        .y_labels(7)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()?;
    chart.draw_series(cells.iter().zip(&logs).map(|(c, l)| {
        let (a, b) = rect(c);
        Rectangle::new([a, b], ramp(t(*l)).filled())
    }))?;
    let mut bar = ChartBuilder::on(&bar_area)
        .margin_top(44)
        .margin_bottom(60)
        .margin_left(16)
        .margin_right(4)
        .right_y_label_area_size(72)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(6)
        .label_style(("sans-serif", 13))
        .y_label_formatter(&|v| format!("{:.1e}", 10f64.powf(*v)))
        .draw()?;
    let steps = 6;
    bar.draw_series((0..steps).map(|i| {
        let (a, b) = (
            lo + (hi - lo) * i as f64 / steps as f64,
            lo + (hi - lo) * (i + 1) as f64 / steps as f64,
        );
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            ramp((i as f64 + 0.5) / steps as f64).filled(),
        )
    }))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_are_distinct_and_ordered() {
        let labels = [
            "period-1",
            "period-2",
            "period-3",
            "period-4",
            "period-5",
            "period-6",
            "period-9",
            "quasi-periodic",
            "chaotic",
            "aperiodic",
        ];
        let cats: Vec<_> = labels.iter().map(|l| category(l)).collect();
        for (i, c) in cats.iter().enumerate() {
            assert_eq!(c.0, i);
        }
        let mut colors: Vec<_> = cats.iter().map(|c| (c.2 .0, c.2 .1, c.2 .2)).collect();
        colors.sort_unstable();
        colors.dedup();
        assert_eq!(colors.len(), labels.len());
    }
}
