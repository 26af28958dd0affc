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

fn tick(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() < 1e-2 || v.abs() >= 1e5 {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}

/// One line or point series.
pub struct Series {
    /// Legend label.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Drawn as points instead of a line.
    pub dots: bool,
    /// Colour index.
    pub color: usize,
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
    let (x0, x1) = range_of(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (y0, y1) = range_of(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style(("sans-serif", 12))
        .x_labels(6)
        .y_labels(6)
        .y_label_formatter(&|v| tick(*v))
        .x_label_formatter(&|v| tick(*v))
        .draw()?;
    let mut legend = false;
    for s in series {
        let color = Palette99::pick(s.color).to_rgba();
        if s.dots {
            let c =
                chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 1, color.filled())))?;
            if !s.label.is_empty() {
                legend = true;
                c.label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
            }
        } else {
            let c = chart.draw_series(LineSeries::new(
                s.points.iter().copied(),
                color.stroke_width(1),
            ))?;
            if !s.label.is_empty() {
                legend = true;
                c.label(s.label.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            }
        }
    }
    if legend {
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 12))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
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
