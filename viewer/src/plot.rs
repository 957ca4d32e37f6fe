//! Static plots of results written as SVG with plotters: curves, log-log spectra, radar plots
//! of the metric sets and box plots of a sweep.

use plotters::prelude::*;
use std::path::Path;

/// A plot that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {path}: {message}")]
pub struct PlotError {
    /// The SVG file.
    pub path: String,
    /// What the drawing backend said.
    pub message: String,
}

type Result<T> = std::result::Result<T, PlotError>;

fn plot_error(path: &Path, e: &dyn std::fmt::Display) -> PlotError {
    PlotError { path: path.display().to_string(), message: e.to_string() }
}

/// One named curve of (x, y) points.
pub struct Series<'a> {
    /// Legend label.
    pub label: &'a str,
    /// The points in drawing order.
    pub points: Vec<(f64, f64)>,
}

/// Draws `series` on one pair of axes into the SVG file `path`.
pub fn xy(
    path: &Path,
    caption: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| plot_error(path, e);
    let all = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) =
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in all {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let pad = |lo: f64, hi: f64| {
        let m = 0.05 * (hi - lo).abs().max(1e-9);
        (lo - m)..(hi + m)
    };
    let root = SVGBackend::new(path, (900, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(pad(x0, x1), pad(y0, y1))
        .map_err(|e| err(&e))?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).draw().map_err(|e| err(&e))?;
    let lines = series.iter().map(|s| (s.label, s.points.clone()));
    lines_with_legend(&mut chart, lines).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Draws each (label, points) as a coloured line with a legend entry.
fn lines_with_legend<'a, X, Y>(
    chart: &mut ChartContext<'a, SVGBackend<'a>, Cartesian2d<X, Y>>,
    lines: impl Iterator<Item = (&'a str, Vec<(f64, f64)>)>,
) -> std::result::Result<(), String>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    for (i, (label, points)) in lines.enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()
        .map_err(|e| e.to_string())
}

/// Draws `series` on log–log axes into the SVG file `path` (non-positive points are skipped).
pub fn log_log(
    path: &Path,
    caption: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| plot_error(path, e);
    let pts = || series.iter().flat_map(|s| s.points.iter()).filter(|(x, y)| *x > 0.0 && *y > 0.0);
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64);
    for &(x, y) in pts() {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if !(x1 > x0 && y1 > y0) {
        return Err(plot_error(path, &"nothing positive to plot on log axes"));
    }
    // Six decades below the largest value are enough; leakage far below would flatten the rest.
    let y0 = y0.max(y1 * 1e-6);
    let root = SVGBackend::new(path, (900, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d((x0..x1).log_scale(), (y0 * 0.8..y1 * 1.25).log_scale())
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(|e| err(&e))?;
    let lines = series.iter().map(|s| {
        (s.label, s.points.iter().copied().filter(|(x, y)| *x > 0.0 && *y >= y0).collect())
    });
    lines_with_legend(&mut chart, lines).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// A radar (spider) plot of metric sets as in figs. 5.34 and 6.6: one spoke per metric, each
/// spoke scaled to the largest value of any set on it, the value written at the spoke's end.
pub fn radar(path: &Path, caption: &str, labels: &[&str], sets: &[(&str, Vec<f64>)]) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| plot_error(path, e);
    let n = labels.len();
    let max: Vec<f64> = (0..n)
        .map(|k| sets.iter().map(|(_, v)| v[k].abs()).fold(0.0, f64::max).max(1e-300))
        .collect();
    let root = SVGBackend::new(path, (800, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(caption, ("sans-serif", 22))
        .margin(30)
        .build_cartesian_2d(-1.35f64..1.35, -1.35f64..1.35)
        .map_err(|e| err(&e))?;
    let angle =
        |k: usize| std::f64::consts::FRAC_PI_2 - 2.0 * std::f64::consts::PI * k as f64 / n as f64;
    for ring in [0.25, 0.5, 0.75, 1.0] {
        let pts: Vec<(f64, f64)> =
            (0..=n).map(|k| (ring * angle(k % n).cos(), ring * angle(k % n).sin())).collect();
        chart.draw_series(LineSeries::new(pts, RGBColor(200, 200, 200))).map_err(|e| err(&e))?;
    }
    for (k, label) in labels.iter().enumerate() {
        let (c, s) = (angle(k).cos(), angle(k).sin());
        chart
            .draw_series(LineSeries::new([(0.0, 0.0), (c, s)], RGBColor(160, 160, 160)))
            .map_err(|e| err(&e))?;
        let text = format!("{label} ({:.3})", max[k]);
        chart
            .draw_series(std::iter::once(Text::new(
                text,
                (1.12 * c - 0.12, 1.12 * s),
                ("sans-serif", 14),
            )))
            .map_err(|e| err(&e))?;
    }
    let lines = sets.iter().map(|(name, values)| {
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let r = values[k % n].abs() / max[k % n];
                (r * angle(k % n).cos(), r * angle(k % n).sin())
            })
            .collect();
        (*name, pts)
    });
    lines_with_legend(&mut chart, lines).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// One panel of box plots: its caption and one set of values per label (an empty set draws
/// no box).
pub struct BoxPanel<'a> {
    /// The panel's caption, with its unit.
    pub caption: &'a str,
    /// The values of each label, in label order.
    pub sets: Vec<Vec<f64>>,
}

/// Box plots (quartiles, whiskers at 1.5 IQR) of `panels` stacked one above the other, one box
/// per label in each: a sweep's m8 and m10 per control law and configuration.
pub fn boxplots(path: &Path, labels: &[String], panels: &[BoxPanel]) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| plot_error(path, e);
    let root = SVGBackend::new(path, (180 + 140 * labels.len() as u32, 380 * panels.len() as u32))
        .into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let areas = root.split_evenly((panels.len(), 1));
    for (area, panel) in areas.iter().zip(panels) {
        let top = panel.sets.iter().flatten().fold(0.0f64, |m, v| m.max(*v)).max(1e-9) as f32;
        let mut chart = ChartBuilder::on(area)
            .caption(panel.caption, ("sans-serif", 20))
            .margin(14)
            .x_label_area_size(36)
            .y_label_area_size(64)
            .build_cartesian_2d(labels.into_segmented(), 0.0f32..1.1 * top)
            .map_err(|e| err(&e))?;
        chart.configure_mesh().disable_x_mesh().draw().map_err(|e| err(&e))?;
        let boxes =
            labels.iter().zip(&panel.sets).filter(|(_, v)| !v.is_empty()).map(|(label, v)| {
                Boxplot::new_vertical(SegmentValue::CenterOf(label), &Quartiles::new(v)).width(30)
            });
        chart.draw_series(boxes).map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
