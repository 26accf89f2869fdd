//! The README's chart, `speedup.svg`: how many times faster the generated code is than
//! Pinocchio and than the runtime. A panel per robot, two a row (robots with Pinocchio
//! times first), a row per function, a horizontal bar per comparison labelled `7.5×`,
//! on a log ratio axis shared by the panels with a line at 1×. Drawn 900 px wide, text
//! 14 px and up, so that it reads at GitHub's README width.

use std::fmt::Write;
use std::path::Path;

use crate::error::ReportError;
use crate::speedup::Speedup;

/// One comparison: its legend text, colour, and ratio.
struct Series {
    legend: &'static str,
    colour: &'static str,
    ratio: fn(&Speedup) -> Option<f64>,
}

/// The comparisons, in the order of the bars of a row.
const SERIES: [Series; 2] = [
    Series { legend: "than Pinocchio (Pinocchio ÷ generated)", colour: "#e07b39", ratio: |s| s.pinocchio },
    Series { legend: "than denavit's runtime (runtime ÷ generated)", colour: "#3b75af", ratio: |s| s.runtime },
];

const WIDTH: f64 = 900.0;
const MARGIN: f64 = 16.0;
const COLUMN_GAP: f64 = 28.0;
const FONT: f64 = 14.0;
const BAR: f64 = 17.0;
const BAR_GAP: f64 = 3.0;
const ROW_GAP: f64 = 9.0;
const PANEL_TITLE: f64 = 30.0;
const AXIS: f64 = 28.0;
const PANEL_GAP: f64 = 22.0;
const HEADER: f64 = 104.0;
const FAMILY: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";

/// Writes the chart of `speedups` to the SVG file `path`.
///
/// # Errors
/// [`ReportError::Io`] when the file cannot be written.
pub(crate) fn write_svg(speedups: &[Speedup], path: &Path) -> Result<(), ReportError> {
    std::fs::write(path, svg(speedups)).map_err(|e| ReportError::io(path, e))
}

/// A robot's panel: its rows, and the comparisons it has bars for.
struct Panel<'a> {
    robot: &'a str,
    rows: Vec<&'a Speedup>,
    series: Vec<&'a Series>,
}

impl Panel<'_> {
    fn row_height(&self) -> f64 {
        let n = self.series.len() as f64;
        n * BAR + (n - 1.0) * BAR_GAP + ROW_GAP
    }

    fn height(&self) -> f64 {
        PANEL_TITLE + self.rows.len() as f64 * self.row_height() + AXIS
    }
}

/// The log axis: ratios `lo..hi` onto `x0..x0 + width`.
#[derive(Clone, Copy)]
struct Axis {
    lo: f64,
    hi: f64,
    x0: f64,
    width: f64,
}

impl Axis {
    fn x(self, ratio: f64) -> f64 {
        self.x0 + (ratio.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln()) * self.width
    }

    /// The ratios 1, 2, 5 × 10ᵏ in range (only 10ᵏ beyond two decades), each far enough
    /// from the last for their labels not to touch.
    fn ticks(self) -> Vec<f64> {
        let decades = (self.hi / self.lo).log10();
        let steps: &[f64] = if decades > 2.2 { &[1.0] } else { &[1.0, 2.0, 5.0] };
        let mut ticks: Vec<f64> = Vec::new();
        for k in self.lo.log10().floor() as i32..=self.hi.log10().ceil() as i32 {
            for step in steps {
                let t = step * 10f64.powi(k);
                let clear = ticks.last().map_or(true, |&last| {
                    self.x(t) - self.x(last) >= (text_width(&tick_label(last)) + text_width(&tick_label(t))) / 2.0 + 8.0
                });
                if (self.lo..=self.hi).contains(&t) && clear {
                    ticks.push(t);
                }
            }
        }
        ticks
    }
}

/// The chart's SVG text.
#[must_use]
pub(crate) fn svg(speedups: &[Speedup]) -> String {
    let series: Vec<&Series> = SERIES.iter().filter(|s| speedups.iter().any(|x| (s.ratio)(x).is_some())).collect();
    let panels = panels(speedups, &series);
    let ratios = || speedups.iter().flat_map(|s| series.iter().filter_map(|c| (c.ratio)(s)));
    let lo = ratios().fold(1.0, f64::min);
    let hi = ratios().fold(1.0, f64::max);
    let (lo, hi) = (if lo < 1.0 { lo / 1.25 } else { 1.0 }, hi * 1.06);
    let column = (WIDTH - 2.0 * MARGIN - COLUMN_GAP) / 2.0;
    let labels = speedups.iter().map(|s| text_width(&s.function)).fold(0.0, f64::max) + 10.0;
    let values = ratios().map(|r| text_width(&times(r))).fold(text_width("—"), f64::max) + 10.0;
    let grid_rows: Vec<&[Panel<'_>]> = panels.chunks(2).collect();
    let heights: Vec<f64> =
        grid_rows.iter().map(|row| row.iter().map(Panel::height).fold(0.0, f64::max) + PANEL_GAP).collect();
    let height = HEADER + heights.iter().sum::<f64>() + MARGIN - PANEL_GAP;

    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}" font-family="{FAMILY}" font-size="{FONT}">"#
    );
    let title = if series.len() == 2 {
        "How much faster denavit's generated code is than Pinocchio and than its runtime"
    } else {
        "How much faster denavit's generated code is"
    };
    let _ = writeln!(out, "<title>{}</title>", escape(title));
    let _ = writeln!(out, r#"<rect width="{WIDTH}" height="{height}" fill="white"/>"#);
    text(&mut out, (MARGIN, 32.0), 22.0, "start", "bold", "#111", "How much faster denavit's generated code is");
    let sub = "time per call of the other ÷ that of the generated code; log scale, 1× = as fast";
    text(&mut out, (MARGIN, 56.0), FONT, "start", "normal", "#444", sub);
    let mut x = MARGIN;
    for s in &series {
        let _ = writeln!(out, r#"<rect x="{x}" y="{}" width="14" height="14" fill="{}"/>"#, 78.0, s.colour);
        text(&mut out, (x + 20.0, 90.0), FONT, "start", "normal", "#111", s.legend);
        x += 20.0 + text_width(s.legend) + 28.0;
    }
    let mut top = HEADER;
    for (row, h) in grid_rows.iter().zip(&heights) {
        for (i, panel) in row.iter().enumerate() {
            let left = MARGIN + i as f64 * (column + COLUMN_GAP);
            let axis = Axis { lo, hi, x0: left + labels, width: column - labels - values };
            draw_panel(&mut out, panel, (left, top), column, axis);
        }
        top += h;
    }
    out.push_str("</svg>\n");
    out
}

/// The panels of the robots in `speedups`: those with Pinocchio times first, each in the
/// order they come; a panel's comparisons the ones of `series` it has a ratio of.
fn panels<'a>(speedups: &'a [Speedup], series: &[&'a Series]) -> Vec<Panel<'a>> {
    let mut robots: Vec<&str> = speedups.iter().map(|s| s.robot.as_str()).collect();
    robots.dedup();
    let mut panels: Vec<Panel<'a>> = robots
        .into_iter()
        .map(|robot| {
            let rows: Vec<&Speedup> = speedups.iter().filter(|s| s.robot == robot).collect();
            let series = series.iter().copied().filter(|c| rows.iter().any(|s| (c.ratio)(s).is_some())).collect();
            Panel { robot, rows, series }
        })
        .collect();
    panels.sort_by_key(|p| !p.rows.iter().any(|s| s.pinocchio.is_some()));
    panels
}

fn draw_panel(out: &mut String, panel: &Panel<'_>, (left, top): (f64, f64), column: f64, axis: Axis) {
    text(out, (left, top + 18.0), 17.0, "start", "bold", "#111", panel.robot);
    let rows_top = top + PANEL_TITLE;
    let rows_bottom = rows_top + panel.rows.len() as f64 * panel.row_height() - ROW_GAP / 2.0;
    for (i, _) in panel.rows.iter().enumerate().filter(|(i, _)| i % 2 == 1) {
        let y = rows_top + i as f64 * panel.row_height() - ROW_GAP / 2.0;
        let _ = writeln!(
            out,
            r##"<rect x="{left}" y="{y}" width="{column}" height="{}" fill="#f3f3f3"/>"##,
            panel.row_height()
        );
    }
    let ticks = axis.ticks();
    for &t in &ticks {
        let (x, colour, width) = if t == 1.0 { (axis.x(t), "#222", 1.5) } else { (axis.x(t), "#d0d0d0", 1.0) };
        let _ = writeln!(
            out,
            r#"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="{colour}" stroke-width="{width}"/>"#,
            rows_top - ROW_GAP / 2.0,
            rows_bottom + 4.0
        );
        text(out, (x, rows_bottom + 20.0), FONT, "middle", "normal", "#444", &tick_label(t));
    }
    let one = axis.x(1.0);
    if !ticks.contains(&1.0) {
        let _ = writeln!(
            out,
            r##"<line x1="{one:.1}" y1="{:.1}" x2="{one:.1}" y2="{:.1}" stroke="#222" stroke-width="1.5"/>"##,
            rows_top - ROW_GAP / 2.0,
            rows_bottom + 4.0
        );
    }
    for (i, s) in panel.rows.iter().enumerate() {
        let y = rows_top + i as f64 * panel.row_height();
        let middle = y + (panel.row_height() - ROW_GAP) / 2.0;
        text(out, (axis.x0 - 10.0, middle + 5.0), FONT, "end", "normal", "#111", &s.function);
        for (k, series) in panel.series.iter().enumerate() {
            let bar_top = y + k as f64 * (BAR + BAR_GAP);
            let baseline = bar_top + BAR / 2.0 + 5.0;
            let Some(r) = (series.ratio)(s) else {
                text(out, (one + 6.0, baseline), FONT, "start", "normal", "#888", "—");
                continue;
            };
            let (a, b) = if r >= 1.0 { (one, axis.x(r)) } else { (axis.x(r), one) };
            let _ = writeln!(
                out,
                r#"<rect x="{a:.1}" y="{bar_top:.1}" width="{:.1}" height="{BAR}" fill="{}"/>"#,
                (b - a).max(1.0),
                series.colour
            );
            let at = if r >= 1.0 { b + 5.0 } else { one + 5.0 };
            text(out, (at, baseline), FONT, "start", "normal", "#111", &times(r));
        }
    }
}

/// `7.5×`, `12×`: one decimal below 10.
fn times(ratio: f64) -> String {
    if ratio < 10.0 {
        format!("{ratio:.1}×")
    } else {
        format!("{ratio:.0}×")
    }
}

/// `1×`, `20×`, `0.5×`.
fn tick_label(ratio: f64) -> String {
    let s = format!("{ratio:.3}");
    format!("{}×", s.trim_end_matches('0').trim_end_matches('.'))
}

/// A generous estimate of the width of `s` at [`FONT`] px.
fn text_width(s: &str) -> f64 {
    s.chars().count() as f64 * FONT * 0.62
}

fn text(out: &mut String, (x, y): (f64, f64), size: f64, anchor: &str, weight: &str, fill: &str, s: &str) {
    let _ = writeln!(
        out,
        r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}" font-weight="{weight}" fill="{fill}">{}</text>"#,
        escape(s)
    );
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(robot: &str, function: &str, runtime: Option<f64>, pinocchio: Option<f64>) -> Speedup {
        Speedup { robot: robot.into(), function: function.into(), generated: 10.0, runtime, pinocchio }
    }

    fn texts(svg: &str) -> Vec<&str> {
        svg.lines().filter_map(|l| l.strip_suffix("</text>")?.rsplit_once('>').map(|(_, t)| t)).collect()
    }

    #[test]
    fn the_chart_has_the_robots_functions_and_labelled_bars() {
        let data = [
            s("ur5", "fk", Some(3.0), None),
            s("ur5", "jacobian", Some(0.5), None),
            s("puma560", "fk", Some(7.5), Some(12.3)),
            s("puma560", "coriolis", Some(24.0), None),
        ];
        let svg = svg(&data);
        let t = texts(&svg);
        for want in
            ["puma560", "ur5", "fk", "jacobian", "coriolis", "7.5×", "12×", "24×", "3.0×", "0.5×", "1×", "10×", "—"]
        {
            assert!(t.contains(&want), "no text {want} in {t:?}");
        }
        assert!(t.contains(&SERIES[0].legend) && t.contains(&SERIES[1].legend));
        // The panel of puma560, which has Pinocchio times, comes first.
        let at = |w: &str| t.iter().position(|x| *x == w).unwrap();
        assert!(at("puma560") < at("ur5"));
        // A bar per ratio, in the colour of its comparison.
        assert_eq!(svg.matches(SERIES[0].colour).count(), 2);
        assert_eq!(svg.matches(SERIES[1].colour).count(), 5);
    }

    #[test]
    fn without_pinocchio_only_the_runtime_is_drawn() {
        let svg = svg(&[s("a&b", "fk", Some(2.0), None)]);
        assert!(!svg.contains(SERIES[0].legend) && !svg.contains(SERIES[0].colour));
        assert!(texts(&svg).contains(&"a&amp;b"));
    }

    #[test]
    fn ticks_are_1_2_5_within_two_decades_and_powers_of_ten_beyond() {
        let axis = |lo, hi| Axis { lo, hi, x0: 0.0, width: 240.0 };
        assert_eq!(axis(1.0, 30.0).ticks(), [1.0, 2.0, 5.0, 10.0, 20.0]);
        assert_eq!(axis(0.4, 1000.0).ticks(), [1.0, 10.0, 100.0, 1000.0]);
        assert_eq!(axis(1.0, 1.5).ticks(), [1.0]);
    }
}
