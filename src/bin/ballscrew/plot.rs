//! Plots (PNG or SVG by the file extension) with an embedded font, so no system fonts are needed.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;

type PlotResult = Result<(), Box<dyn Error>>;

static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded DejaVu Sans as "sans-serif" (once).
pub fn init_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

macro_rules! render {
    ($path:expr, $size:expr, |$root:ident| $body:expr) => {{
        init_font();
        let path: &str = $path;
        if path.to_ascii_lowercase().ends_with(".svg") {
            let $root = SVGBackend::new(path, $size).into_drawing_area();
            $root.fill(&WHITE)?;
            $body?;
            $root.present()?;
        } else {
            let size: (u32, u32) = $size;
            let mut rgb = vec![0u8; 3 * size.0 as usize * size.1 as usize];
            {
                let $root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
                $root.fill(&WHITE)?;
                $body?;
                $root.present()?;
            }
            write_indexed_png(path, size, &rgb)?;
        }
        Ok(())
    }};
}

/// Writes RGB pixels as an 8-bit indexed PNG: a 6×6×6 colour cube plus a 40-step grey ramp
/// for near-grey pixels (text, axes, antialiasing on white). Plots hold few colours, so this
/// looks the same and is several times smaller than the 24-bit PNG plotters writes.
pub fn write_indexed_png(path: &str, size: (u32, u32), rgb: &[u8]) -> PlotResult {
    let mut palette = Vec::with_capacity(3 * 256);
    for r in 0..6u8 {
        for g in 0..6u8 {
            for b in 0..6u8 {
                palette.extend([r * 51, g * 51, b * 51]);
            }
        }
    }
    for i in 0..40u32 {
        let v = (i * 255 / 39) as u8;
        palette.extend([v, v, v]);
    }
    let index: Vec<u8> = rgb
        .chunks_exact(3)
        .map(|p| {
            let (lo, hi) = (p.iter().min().unwrap_or(&0), p.iter().max().unwrap_or(&0));
            if hi - lo < 12 {
                let mean = (p[0] as u32 + p[1] as u32 + p[2] as u32) / 3;
                216 + ((mean * 39 + 127) / 255) as u8
            } else {
                let q = |c: u8| ((c as u32 + 25) / 51) as u8;
                q(p[0]) * 36 + q(p[1]) * 6 + q(p[2])
            }
        })
        .collect();
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut enc = png::Encoder::new(file, size.0, size.1);
    enc.set_color(png::ColorType::Indexed);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_palette(palette);
    enc.set_compression(png::Compression::Best);
    let mut w = enc.write_header()?;
    w.write_image_data(&index)?;
    Ok(())
}

/// The colours of series and motion classes (Tableau 10): distinct on white and for most colour
/// vision deficiencies, and kept recognisable by the indexed PNG palette.
const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),  // blue
    RGBColor(255, 127, 14),  // orange
    RGBColor(44, 160, 44),   // green
    RGBColor(214, 39, 40),   // red
    RGBColor(148, 103, 189), // purple
    RGBColor(140, 86, 75),   // brown
    RGBColor(227, 119, 194), // pink
    RGBColor(127, 127, 127), // grey
    RGBColor(188, 189, 34),  // olive
    RGBColor(23, 190, 207),  // cyan
];

/// Colour `i` of the series palette (cycles).
pub fn color(i: usize) -> RGBColor {
    if i == BLACK_INDEX {
        return RGBColor(0, 0, 0);
    }
    COLORS[i % COLORS.len()]
}

/// Index of the red of the palette: Poincaré markers on a blue phase curve.
pub const RED: usize = 3;

/// Index of the grey of the palette.
pub const GREY: usize = 7;

/// Colour index drawn black (outside the cycling palette): curves computed by another method
/// over coloured data, e.g. continued branches over brute-force points.
pub const BLACK_INDEX: usize = usize::MAX;

/// `20·log10(a / reference)` in dB, never below `floor_db` (also for a = 0).
pub fn to_db(a: f64, reference: f64, floor_db: f64) -> f64 {
    if a > 0.0 && reference > 0.0 {
        (20.0 * (a / reference).log10()).max(floor_db)
    } else {
        floor_db
    }
}

/// Display factor and unit of a state (SI value × factor): µm, deg, mm/s, deg/s.
pub fn state_unit(name: &str) -> (f64, &'static str) {
    match name {
        "x" | "y" | "z" => (1e6, "µm"),
        "phi_x" | "phi_y" => (180.0 / std::f64::consts::PI, "deg"),
        "v_x" | "v_y" | "v_z" => (1e3, "mm/s"),
        "w_x" | "w_y" => (180.0 / std::f64::consts::PI, "deg/s"),
        _ => (1.0, "SI"),
    }
}

/// Display factor and axis label of a swept parameter: ω in rad/s, angles in degrees, forces in
/// N, lengths in mm; other parameters in SI.
pub fn param_axis(name: &str) -> (f64, String) {
    match name {
        "exc_omega" => (1.0, "ω = exc_omega (rad/s)".into()),
        "deflection_angle" | "alpha_0" => (180.0 / std::f64::consts::PI, format!("{name} (deg)")),
        "exc_F0" | "F_preload" => (1.0, format!("{name} (N)")),
        "d_m" | "D_ball" | "lead" | "L_nut" | "exc_arm" => (1e3, format!("{name} (mm)")),
        _ => (1.0, format!("{name} (SI)")),
    }
}

/// Most lines a waterfall draws.
pub const MAX_WATERFALL: usize = 40;

/// A waterfall of spectra (every k-th when there are more than [`MAX_WATERFALL`]): spectrum i drawn as a line at height `y_i` plus its amplitude,
/// scaled so that the largest amplitude of all rises `rise` times the spacing of the y_i. With
/// `db_range` the height is the level in dB, from `db_range` dB below the largest amplitude (the
/// baseline) up to it, so that weak lines (sub-harmonics) show. Returns the series and a
/// description of the height for the title.
pub fn waterfall(
    spectra: &[(f64, Vec<(f64, f64)>)],
    rise: f64,
    db_range: Option<f64>,
    unit: &str,
) -> (Vec<Series>, String) {
    let amax = spectra
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .filter(|a| a.is_finite())
        .fold(0.0, f64::max)
        .max(1e-300);
    // At most MAX_WATERFALL lines (every k-th spectrum): more overlap into a solid block.
    let k = spectra.len().div_ceil(MAX_WATERFALL).max(1);
    let spacing = if spectra.len() > k {
        (spectra[k].0 - spectra[0].0).abs()
    } else {
        1.0
    };
    let height = |a: f64| match db_range {
        Some(r) => {
            let top = to_db(amax, 1.0, -300.0);
            let level = to_db(a, 1.0, top - r);
            rise * spacing * (level - (top - r)) / r
        }
        None => rise * spacing * a / amax,
    };
    let series = spectra
        .iter()
        .step_by(k)
        .map(|(y, pts)| {
            Series::line(
                "",
                pts.iter().map(|(f, a)| (*f, y + height(*a))).collect(),
                0,
            )
        })
        .collect();
    let text = match db_range {
        Some(r) => format!(
            "height: level in dB, {r:.0} dB range, top {} {unit}",
            sig3(amax)
        ),
        None => format!("height: amplitude, top {} {unit}", sig3(amax)),
    };
    (series, text)
}

/// A number to three significant digits, without an exponent between 1e-3 and 1e6.
pub fn sig3(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let e = v.abs().log10().floor() as i32;
    if (-3..6).contains(&e) {
        format!("{v:.*}", (2 - e).max(0) as usize)
    } else {
        format!("{v:.2e}")
    }
}

fn range_of(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-30) * 0.05 + 1e-30
    };
    (lo - pad, hi + pad)
}

/// Tick labels of one axis: as many decimals as the tick spacing needs (uniform along the
/// axis), exact 0 printed as `0`, and a power of ten (`2.5e-4`) only for values below 1e-3 or
/// from 1e6 up. The spacing is the one plotters chooses for the same range and label count.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ticks {
    /// Distance between labelled ticks.
    step: f64,
    /// Decimals of the plain form, or of the mantissa with `exponent`.
    decimals: usize,
    /// Power of ten factored out, for very small or very large values.
    exponent: Option<i32>,
}

/// The spacing plotters 0.3 gives at most `max_labels` labelled ticks on [lo, hi] (a 1, 2 or 5
/// times a power of ten), the same search as its `compute_f64_key_points`.
fn plotters_step(lo: f64, hi: f64, max_labels: usize) -> f64 {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let span = hi - lo;
    if span <= f64::EPSILON || !span.is_finite() || max_labels == 0 {
        return if lo != 0.0 && lo.is_finite() {
            10f64.powf(lo.abs().log10().floor())
        } else {
            1.0
        };
    }
    let rem = |a: f64, b: f64| {
        let r = a - (a / b).floor() * b;
        if (r - b).abs() < f64::EPSILON {
            0.0
        } else {
            r
        }
    };
    let mut scale = 10f64.powf(span.log10().floor());
    if 1 + (span / scale).floor() as usize > max_labels {
        scale *= 10.0;
    }
    // Each round divides the scale by 10; 700 rounds span every f64 magnitude.
    'outer: for _ in 0..700 {
        let old = scale;
        for nxt in [2.0, 5.0, 10.0] {
            let mut left = lo - rem(lo, old / nxt);
            if left < lo {
                left += old / nxt;
            }
            let right = hi - rem(hi, old / nxt);
            let points = 1.0 + (right - left) / old * nxt;
            if points.round() as usize > max_labels {
                break 'outer;
            }
            scale = old / nxt;
        }
        scale = old / 10.0;
    }
    scale
}

impl Ticks {
    /// The labels of an axis over [lo, hi] with at most `max_labels` labelled ticks.
    pub fn new(lo: f64, hi: f64, max_labels: usize) -> Ticks {
        let step = plotters_step(lo, hi, max_labels);
        let k = step.log10().floor() as i32;
        let mag = lo.abs().max(hi.abs());
        if mag > 0.0 && mag.is_finite() && !(1e-3..1e6).contains(&mag) {
            let e = mag.log10().floor() as i32;
            Ticks {
                step,
                decimals: (e - k).clamp(0, 12) as usize,
                exponent: Some(e),
            }
        } else {
            Ticks {
                step,
                decimals: (-k).clamp(0, 12) as usize,
                exponent: None,
            }
        }
    }

    /// The label of the tick at `v`.
    pub fn label(&self, v: f64) -> String {
        let tiny = 1e-6 * self.step;
        if !v.is_finite() {
            return format!("{v}");
        }
        if v.abs() <= tiny {
            return "0".into();
        }
        let (x, scale) = match self.exponent {
            Some(e) => (v / 10f64.powi(e), 10f64.powi(e)),
            None => (v, 1.0),
        };
        // More decimals only if a tick does not sit on the expected grid (never expected).
        let mut d = self.decimals;
        while d < 15
            && ((x * 10f64.powi(d as i32)).round() / 10f64.powi(d as i32) - x).abs() * scale > tiny
        {
            d += 1;
        }
        let s = format!("{x:.d$}");
        match self.exponent {
            Some(e) => format!("{s}e{e}"),
            None => s,
        }
    }
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A thin line through the points.
    Line,
    /// Small dots (bifurcation diagrams: many points).
    Dots,
    /// Visible markers with a dark outline, drawn above the lines (Poincaré points).
    Markers,
    /// A 2-pixel line, drawn above the thin lines and dots (a continued stable branch).
    Bold,
    /// A thin dashed line (a continued unstable branch).
    Dashed,
}

/// One line or point series.
pub struct Series {
    /// Legend label (empty: not in the legend).
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Line, dots or markers.
    pub style: Style,
    /// Colour index ([`color`]).
    pub color: usize,
}

impl Series {
    /// A line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Series {
        Series {
            label: label.into(),
            points,
            style: Style::Line,
            color,
        }
    }
    /// Small dots.
    pub fn dots(label: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Series {
        Series {
            label: label.into(),
            points,
            style: Style::Dots,
            color,
        }
    }
    /// Outlined markers.
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Series {
        Series {
            label: label.into(),
            points,
            style: Style::Markers,
            color,
        }
    }
}

const LEGEND_ROW: u32 = 16;

/// The legend as a strip of its own above the plot area (never on the data): entries left to
/// right, wrapped into rows, each row centred. Returns the area left for the chart.
fn legend_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    series: &[Series],
) -> Result<DrawingArea<DB, Shift>, Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    let entries: Vec<&Series> = series.iter().filter(|s| !s.label.is_empty()).collect();
    if entries.is_empty() {
        return Ok(area.clone());
    }
    let font = TextStyle::from(("sans-serif", 12).into_font());
    let width = area.dim_in_pixel().0.saturating_sub(16).max(1);
    let mut rows: Vec<Vec<(&Series, u32)>> = vec![Vec::new()];
    let mut used = 0;
    for s in entries {
        let w = area.estimate_text_size(&s.label, &font)?.0 + 40;
        let row_full = used + w > width;
        if row_full && rows.last().is_some_and(|r| !r.is_empty()) {
            rows.push(Vec::new());
            used = 0;
        }
        if let Some(r) = rows.last_mut() {
            r.push((s, w));
        }
        used += w;
    }
    let (strip, rest) = area.split_vertically(rows.len() as u32 * LEGEND_ROW + 4);
    let text = font
        .color(&BLACK)
        .pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Left,
            plotters::style::text_anchor::VPos::Center,
        ));
    for (r, row) in rows.iter().enumerate() {
        let total: u32 = row.iter().map(|e| e.1).sum();
        let mut x = (strip.dim_in_pixel().0.saturating_sub(total) / 2) as i32;
        let y = (r as u32 * LEGEND_ROW + LEGEND_ROW / 2 + 2) as i32;
        for (s, w) in row {
            let c = color(s.color);
            match s.style {
                Style::Line => {
                    strip.draw(&PathElement::new(
                        vec![(x, y), (x + 22, y)],
                        c.stroke_width(2),
                    ))?;
                }
                Style::Bold => {
                    strip.draw(&PathElement::new(
                        vec![(x, y), (x + 22, y)],
                        c.stroke_width(3),
                    ))?;
                }
                Style::Dashed => {
                    for k in 0..3 {
                        strip.draw(&PathElement::new(
                            vec![(x + 9 * k, y), (x + 9 * k + 5, y)],
                            c.stroke_width(1),
                        ))?;
                    }
                }
                Style::Dots => strip.draw(&Circle::new((x + 11, y), 3, c.filled()))?,
                Style::Markers => {
                    let rim = RGBColor(c.0 / 3, c.1 / 3, c.2 / 3);
                    strip.draw(&Circle::new((x + 11, y), 4, rim.filled()))?;
                    strip.draw(&Circle::new((x + 11, y), 3, c.filled()))?;
                }
            }
            strip.draw(&Text::new(s.label.clone(), (x + 28, y), text.clone()))?;
            x += *w as i32;
        }
    }
    Ok(rest)
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
) -> PlotResult
where
    DB::ErrorType: 'static,
{
    let area = area.margin(6, 4, 8, 8);
    let area = area.titled(title, ("sans-serif", 17))?;
    let area = legend_strip(&area, series)?;
    let (x0, x1) = range_of(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (y0, y1) = range_of(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let (xt, yt) = (Ticks::new(x0, x1, 6), Ticks::new(y0, y1, 6));
    let mut chart = ChartBuilder::on(&area)
        .margin_right(10)
        .x_label_area_size(38)
        .y_label_area_size(62)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 13))
        .light_line_style(BLACK.mix(0.04))
        .bold_line_style(BLACK.mix(0.14))
        .x_labels(6)
        .y_labels(6)
        .y_label_formatter(&|v| yt.label(*v))
        .x_label_formatter(&|v| xt.label(*v))
        .draw()?;
    // Dense clouds (bifurcation diagrams) in 1-pixel dots, sparse ones larger; one size per panel.
    let n_dots: usize = series
        .iter()
        .filter(|s| s.style == Style::Dots)
        .map(|s| s.points.len())
        .sum();
    let dot = if n_dots > 2000 { 1 } else { 2 };
    // Lines first, then dots, then the continued branches, then markers: markers stay visible
    // on top of a dense curve.
    for style in [
        Style::Line,
        Style::Dots,
        Style::Dashed,
        Style::Bold,
        Style::Markers,
    ] {
        for s in series.iter().filter(|s| s.style == style) {
            let c = color(s.color);
            match style {
                Style::Line => {
                    chart.draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        c.stroke_width(1),
                    ))?;
                }
                Style::Dots => {
                    chart.draw_series(s.points.iter().map(|&p| Circle::new(p, dot, c.filled())))?;
                }
                Style::Bold => {
                    chart.draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        c.stroke_width(2),
                    ))?;
                }
                Style::Dashed => {
                    chart.draw_series(DashedLineSeries::new(
                        s.points.iter().copied(),
                        5,
                        4,
                        c.stroke_width(1),
                    ))?;
                }
                Style::Markers => {
                    // All dark rims first, then all fills: a cluster of markers reads as one
                    // coloured patch with a rim, not as a black blob of overlapping outlines.
                    let rim = RGBColor(c.0 / 3, c.1 / 3, c.2 / 3);
                    chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 4, rim.filled())))?;
                    chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
                }
            }
        }
    }
    Ok(())
}

/// A single chart.
pub fn chart(path: &str, title: &str, xlabel: &str, ylabel: &str, series: &[Series]) -> PlotResult {
    render!(path, (1000, 700), |root| panel(
        &root, title, xlabel, ylabel, series
    ))
}

/// The four panels of the paper's single-point figures, 2×2, `size` pixels (width, height).
pub fn four_panels(
    path: &str,
    size: (u32, u32),
    panels: [(&str, &str, &str, Vec<Series>); 4],
) -> PlotResult {
    render!(path, size, |root| {
        let areas = root.split_evenly((2, 2));
        let mut r: PlotResult = Ok(());
        for (area, (title, xl, yl, series)) in areas.iter().zip(panels.iter()) {
            r = r.and(panel(area, title, xl, yl, series));
        }
        r
    })
}

/// One panel of a grid: title, x label, y label, series.
pub type Panel = (String, String, String, Vec<Series>);

/// A grid of `cols` columns, row after row, each panel `cell` pixels (width, height); empty
/// panels are skipped.
pub fn grid(path: &str, cols: usize, cell: (u32, u32), panels: &[Panel]) -> PlotResult {
    let cols = cols.max(1);
    let rows = panels.len().div_ceil(cols).max(1);
    let size = (cell.0 * cols as u32, cell.1 * rows as u32);
    render!(path, size, |root| {
        let areas = root.split_evenly((rows, cols));
        let mut r: PlotResult = Ok(());
        for (area, (title, xl, yl, series)) in areas.iter().zip(panels.iter()) {
            if series.iter().any(|s| !s.points.is_empty()) {
                r = r.and(panel(area, title, xl, yl, series));
            }
        }
        r
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(lo: f64, hi: f64, values: &[f64]) -> Vec<String> {
        let t = Ticks::new(lo, hi, 6);
        values.iter().map(|v| t.label(*v)).collect()
    }

    #[test]
    fn zero_is_zero() {
        // Ticks computed as lo + k·step land next to zero, not on it.
        assert_eq!(
            labels(-25.0, 25.0, &[-1.355e-20, -20.0, 20.0]),
            ["0", "-20", "20"]
        );
        assert_eq!(labels(-2.2e-5, 2.2e-5, &[-3.388e-21])[0], "0");
        assert_eq!(labels(-0.11, 0.11, &[1e-18, -0.05])[..], ["0", "-0.05"]);
    }

    #[test]
    fn decimals_follow_the_spacing() {
        // Spacing 0.05: two decimals on every label, not four.
        assert_eq!(labels(-0.11, 0.11, &[0.1, -0.1]), ["0.10", "-0.10"]);
        // Spacing 1000: integers.
        assert_eq!(labels(0.0, 4800.0, &[1000.0, 4000.0]), ["1000", "4000"]);
        // Spacing 0.05 on an axis around 1: t = 1.00, 1.05, …
        assert_eq!(labels(1.003, 1.13, &[1.05, 1.1]), ["1.05", "1.10"]);
        // Spacing 2.5 is not plotters' (1, 2, 5): spacing 2 → integers.
        assert_eq!(labels(0.0, 11.0, &[2.0, 10.0]), ["2", "10"]);
        // A value off the expected grid still prints exactly.
        assert_eq!(labels(0.0, 11.0, &[2.5]), ["2.5"]);
    }

    #[test]
    fn powers_of_ten_only_at_the_extremes() {
        assert_eq!(labels(-6e-4, 6e-4, &[-4e-4, 2e-4]), ["-4e-4", "2e-4"]);
        assert_eq!(labels(0.0, 3.3e-4, &[1.5e-4]), ["1.5e-4"]);
        // Spacing 5e6 under a common factor 1e7: one decimal on every label.
        assert_eq!(
            labels(0.0, 2.4e7, &[5e6, 1e7, 2e7]),
            ["0.5e7", "1.0e7", "2.0e7"]
        );
        assert_eq!(labels(0.0, 2.5e5, &[2e5]), ["200000"]);
        assert_eq!(labels(0.0, 0.004, &[0.002]), ["0.002"]);
    }

    #[test]
    fn step_matches_plotters() {
        for (lo, hi) in [
            (0.0, 1.0),
            (-3.3e-5, 2.1e-5),
            (100.0, 1800.0),
            (0.97, 1.13),
            (-120.0, 5.0),
        ] {
            let step = plotters_step(lo, hi, 6);
            // Plotters' own key points for the same range and count.
            let kp = plotters::coord::ranged1d::Ranged::key_points(
                &plotters::coord::types::RangedCoordf64::from(lo..hi),
                6usize,
            );
            assert!(kp.len() >= 2 && kp.len() <= 6, "{lo}..{hi}: {kp:?}");
            let d = kp[1] - kp[0];
            assert!((d - step).abs() < 1e-9 * step, "{lo}..{hi}: {d} vs {step}");
        }
    }

    #[test]
    fn waterfall_thins_dense_sweeps_and_scales_db_heights() {
        // 100 spectra at y = 0, 1, …: every 3rd is drawn (34 lines), rising 4 of their spacings.
        let spectra: Vec<(f64, Vec<(f64, f64)>)> = (0..100)
            .map(|i| (i as f64, vec![(1.0, 1.0), (2.0, 1e-3), (3.0, 0.0)]))
            .collect();
        let (series, text) = waterfall(&spectra, 4.0, Some(100.0), "µm");
        assert_eq!(series.len(), 34);
        let first = &series[0].points;
        // Top: 4 × 3 = 12 above the baseline; 60 dB down: 40 % of it; zero: on the baseline.
        assert!((first[0].1 - 12.0).abs() < 1e-12);
        assert!((first[1].1 - 4.8).abs() < 1e-12);
        assert_eq!(first[2].1, 0.0);
        assert_eq!(series[1].points[0].1 - 12.0, 3.0);
        assert!(
            text.contains("100 dB") && text.contains("1.00 µm"),
            "{text}"
        );
        let (lin, _) = waterfall(&spectra[..10], 3.0, None, "µm");
        assert_eq!(lin.len(), 10);
        assert!((lin[0].points[1].1 - 3e-3).abs() < 1e-15);
    }

    #[test]
    fn decibels() {
        assert_eq!(to_db(1e-5, 1e-6, -100.0), 20.0);
        assert_eq!(to_db(0.0, 1e-6, -100.0), -100.0);
        assert_eq!(to_db(1e-20, 1e-6, -100.0), -100.0);
    }
}
