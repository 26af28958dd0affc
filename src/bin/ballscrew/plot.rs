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
            let $root = BitMapBackend::new(path, $size).into_drawing_area();
            $root.fill(&WHITE)?;
            $body?;
            $root.present()?;
        }
        Ok(())
    }};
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

/// The four panels of the paper's single-point figures, 2×2.
pub fn four_panels(path: &str, panels: [(&str, &str, &str, Vec<Series>); 4]) -> PlotResult {
    render!(path, (1400, 1000), |root| {
        let areas = root.split_evenly((2, 2));
        let mut r: PlotResult = Ok(());
        for (area, (title, xl, yl, series)) in areas.iter().zip(panels.iter()) {
            r = r.and(panel(area, title, xl, yl, series));
        }
        r
    })
}
