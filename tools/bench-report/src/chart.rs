//! The SVG bar chart: one panel per function, [`COLUMNS`] panels a row, a group of bars
//! per robot, a bar per implementation (one colour per implementation throughout)
//! labelled with its time, ns per call on a log scale shared by the panels (so equal
//! ratios look equal).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::ReportError;
use crate::table::{column_name, functions, implementations, Row, IK_KNOWN, KNOWN};

const PANEL: (u32, u32) = (640, 440);
/// Panels per row.
const COLUMNS: usize = 4;

/// Draws `rows` to the SVG file `path`.
///
/// # Errors
/// [`ReportError::Chart`] when the file cannot be written.
pub(crate) fn write_svg(rows: &[Row], path: &Path) -> Result<(), ReportError> {
    let functions = functions(rows);
    let known: Vec<&str> = KNOWN.iter().chain(&IK_KNOWN).copied().collect();
    let impls = implementations(rows, &known);
    let columns = functions.len().clamp(1, COLUMNS);
    let grid = (functions.len().max(1).div_ceil(columns), columns);
    let size = (PANEL.0 * grid.1 as u32, PANEL.1 * grid.0 as u32);
    let times = || rows.iter().flat_map(|r| r.ns.values().copied());
    // Headroom above the tallest bar for the legend.
    let range = (times().fold(f64::INFINITY, f64::min) / 2.0, times().fold(0.0, f64::max) * 40.0);
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(chart_error)?;
    for (area, function) in root.split_evenly(grid).iter().zip(&functions) {
        let of_function: Vec<&Row> = rows.iter().filter(|r| r.function == *function).collect();
        panel(area, function, &of_function, &impls, range).map_err(chart_error)?;
    }
    root.present().map_err(chart_error)
}

fn chart_error(e: impl std::fmt::Display) -> ReportError {
    ReportError::Chart(e.to_string())
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// One function's panel, ns in `lo..hi`: robots along x, bars of width 0.8 / m for the m
/// implementations measured, centred on the robot's index; implementation k of `all`
/// in colour k.
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    function: &str,
    rows: &[&Row],
    all: &[String],
    (lo, hi): (f64, f64),
) -> DrawResult<DB> {
    let impls: Vec<(usize, &String)> =
        all.iter().enumerate().filter(|(_, i)| rows.iter().any(|r| r.ns.contains_key(*i))).collect();
    let n = rows.len();
    let mut chart = ChartBuilder::on(area)
        .caption(format!("{function}: ns per call (log scale, lower is faster)"), ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(-0.5..n as f64 - 0.5, (lo..hi).log_scale())?;
    let label = |x: &f64| robot_at(rows, *x).unwrap_or_default();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .light_line_style(TRANSPARENT)
        .x_labels(n)
        .x_label_formatter(&label)
        .y_label_formatter(&|y| format!("{y:.0}"))
        .y_desc("ns per call")
        .draw()?;
    // Written upwards from the top of the bar, so that narrow bars keep legible labels.
    let value_style =
        TextStyle::from(("sans-serif", 10)).transform(FontTransform::Rotate270).pos(Pos::new(HPos::Left, VPos::Center));
    let width = 0.8 / impls.len().max(1) as f64;
    for (k, &(colour, imp)) in impls.iter().enumerate() {
        let color = Palette99::pick(colour).to_rgba();
        let x0 = |i: usize| i as f64 - 0.4 + k as f64 * width;
        let bars = rows.iter().enumerate().filter_map(|(i, r)| {
            let ns = *r.ns.get(imp)?;
            Some(Rectangle::new([(x0(i), lo), (x0(i) + width, ns)], color.filled()))
        });
        let values = rows.iter().enumerate().filter_map(|(i, r)| {
            let ns = *r.ns.get(imp)?;
            Some(Text::new(format!("{ns:.0}"), (x0(i) + width / 2.0, ns), value_style.clone()))
        });
        chart.draw_series(values)?;
        chart
            .draw_series(bars)?
            .label(column_name(imp))
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()
}

/// The robot whose bars are centred on `x`, when `x` is (close to) an index.
fn robot_at(rows: &[&Row], x: f64) -> Option<String> {
    let i = x.round();
    ((x - i).abs() < 1e-6 && i >= 0.0).then_some(())?;
    rows.get(i as usize).map(|r| r.robot.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimates::Measurement;
    use crate::table::rows;

    #[test]
    fn the_svg_has_a_bar_per_measurement_and_the_labels_as_text() {
        let m = |robot: &str, function: &str, implementation: &str, ns: f64| Measurement {
            robot: robot.into(),
            function: function.into(),
            implementation: implementation.into(),
            ns,
        };
        let rows = rows(&[m("scara", "fk", "runtime", 50.0), m("scara", "fk", "k", 700.0), m("ur5", "fk", "k", 900.0)]);
        let path = std::env::temp_dir().join(format!("bench-report-chart-{}.svg", std::process::id()));
        write_svg(&rows, &path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        for text in ["scara", "ur5", "runtime", "k", "50", "700", "900", "fk: ns per call (log scale, lower is faster)"]
        {
            assert!(svg.lines().any(|l| l == text), "no text {text} in the chart");
        }
        // The colours of runtime and k (implementations 4 and 5) on the three bars, each also
        // in its legend swatch.
        let bars = |rgb: RGBColor| svg.matches(&format!("fill=\"#{:02X}{:02X}{:02X}\"", rgb.0, rgb.1, rgb.2)).count();
        let (c0, c1) = (Palette99::pick(4).to_rgba(), Palette99::pick(5).to_rgba());
        assert_eq!(bars(RGBColor(c0.0, c0.1, c0.2)), 2);
        assert_eq!(bars(RGBColor(c1.0, c1.1, c1.2)), 3);
    }
}
