//! `--plot`: the three angles against time as an SVG (plotters, SVG
//! backend only; text is left to the viewer's fonts, so nothing here needs a
//! font file), with frames whose markers are missing shaded and frames at
//! gimbal lock marked.

use plotters::prelude::*;

/// What to draw.
pub struct Series {
    /// The caption.
    pub title: String,
    /// Names of a1, a2, a3.
    pub names: [String; 3],
    /// `degrees` or `radians`.
    pub unit: &'static str,
    /// The x value of each row: time in seconds, or the frame number.
    pub x: Vec<f64>,
    /// Whether `x` is time (else frame numbers).
    pub x_is_time: bool,
    /// The angles of each row, `None` where a marker is missing.
    pub angles: Vec<Option<[f64; 3]>>,
    /// Whether each row is at gimbal lock.
    pub locked: Vec<bool>,
    /// Whether the angles are continuous (`--continuous`): at lock a3 then
    /// keeps the previous frame's value instead of 0, as the legend says.
    pub continuous: bool,
    /// Whether the three series are angular velocity components (no lock
    /// marks, the names as they are) rather than angles.
    pub velocity: bool,
}

const COLOURS: [RGBColor; 3] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x2c, 0xa0, 0x2c),
];
const MISSING: RGBColor = RGBColor(0xbb, 0xbb, 0xbb);
/// Tick labels per axis at most: plotters' default, set here so that the
/// mesh's size, however large the axis range, is bounded by us and a test
/// can rely on it.
const LABELS: usize = 11;
/// Light grid lines per tick label at most (plotters' default, likewise).
const LIGHT_LINES_PER_LABEL: usize = 10;
const LOCK: RGBColor = RGBColor(0xd6, 0x27, 0x28);

/// The plot as SVG text.
pub fn svg(s: &Series) -> Result<String, String> {
    let mut out = String::new();
    draw(s, &mut out).map_err(|e| e.to_string())?;
    Ok(out)
}

/// Runs of consecutive rows where `pred` holds, as index ranges.
fn runs(n: usize, pred: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for i in 0..=n {
        match (start, i < n && pred(i)) {
            (None, true) => start = Some(i),
            (Some(a), false) => {
                out.push((a, i - 1));
                start = None;
            }
            _ => {}
        }
    }
    out
}

/// The largest magnitude an axis end may have: a quarter of f64::MAX, so
/// that the difference of two ends (which the chart's scaling takes) is
/// finite for any data.
const AXIS_LIMIT: f64 = f64::MAX / 4.0;

/// The smallest and largest of `values` (finite ones only), or `None`.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((a, b)) => Some((a.min(v), b.max(v))),
        })
}

/// An axis range around `[lo, hi]`: `below` and `above` times the span
/// added on each side (`empty` on each side when the span is 0), computed
/// without overflow for any finite ends and clamped to +-AXIS_LIMIT, so
/// the result is finite with low < high.
fn axis_range(lo: f64, hi: f64, below: f64, above: f64, empty: f64) -> (f64, f64) {
    // Half the span, finite even for lo = -f64::MAX, hi = f64::MAX.
    let half = hi / 2.0 - lo / 2.0;
    let (lo, hi) = if half > 0.0 {
        (lo - 2.0 * below * half, hi + 2.0 * above * half)
    } else {
        let c = lo.clamp(-AXIS_LIMIT, AXIS_LIMIT);
        (c - empty * c.abs().max(1.0), c + empty * c.abs().max(1.0))
    };
    let (lo, hi) = (
        lo.clamp(-AXIS_LIMIT, AXIS_LIMIT),
        hi.clamp(-AXIS_LIMIT, AXIS_LIMIT),
    );
    if lo < hi {
        (lo, hi)
    } else {
        // Both ends clamped to the same limit: open it downwards or up.
        (lo.min(hi) - AXIS_LIMIT / 2.0, hi.max(lo) + AXIS_LIMIT / 2.0)
    }
}

fn draw(s: &Series, out: &mut String) -> Result<(), Box<dyn std::error::Error>> {
    let n = s.x.len();
    let (x0, x1) = extent(s.x.iter().copied()).unwrap_or((0.0, 0.0));
    // Half the typical spacing between rows: the width of a shaded frame,
    // as a fraction of the span.
    let frac = if n > 1 { 0.5 / (n - 1) as f64 } else { 0.5 };
    let (xlo, xhi) = axis_range(x0, x1, frac, frac, 0.5);
    let half = if n > 1 && x1 > x0 {
        (x1 / 2.0 - x0 / 2.0) / (n - 1) as f64
    } else {
        (xhi / 2.0 - xlo / 2.0) / 2.0
    };
    let (y0, y1) = extent(s.angles.iter().flatten().flatten().copied()).unwrap_or((0.0, 0.0));
    // Room at the top for the legend.
    let (y0, y1) = axis_range(y0, y1, 0.08, 0.28, 1.0);
    // Every coordinate drawn is clamped into the axes: never an infinite
    // pixel, whatever the data.
    let cx = |x: f64| x.clamp(xlo, xhi);
    let cy = |y: f64| y.clamp(y0, y1);

    let root = SVGBackend::with_string(out, (1000, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&s.title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(xlo..xhi, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(if s.x_is_time { "time (s)" } else { "frame" })
        .y_desc(if s.velocity {
            format!("angular velocity ({})", s.unit)
        } else {
            format!("angle ({})", s.unit)
        })
        .x_labels(LABELS)
        .y_labels(LABELS)
        .max_light_lines(LIGHT_LINES_PER_LABEL)
        .light_line_style(RGBColor(0xee, 0xee, 0xee))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;

    let missing = runs(n, |i| s.angles[i].is_none());
    let missing_frames = s.angles.iter().filter(|a| a.is_none()).count();
    chart
        .draw_series(missing.iter().map(|&(a, b)| {
            Rectangle::new(
                [(cx(s.x[a] - half), y0), (cx(s.x[b] + half), y1)],
                MISSING.mix(0.45).filled(),
            )
        }))?
        .label(if s.velocity {
            format!("no central difference: an end or a missing marker ({missing_frames} frames)")
        } else {
            format!("marker missing ({missing_frames} frames)")
        })
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 18, y + 6)], MISSING.mix(0.45).filled()));

    for k in 0..3 {
        let colour = COLOURS[k];
        let style = colour.stroke_width(2);
        let segments = runs(n, |i| s.angles[i].is_some());
        let mut first = true;
        // An empty series still gives the legend entry.
        let pieces: Vec<(usize, usize)> = if segments.is_empty() {
            vec![(1, 0)]
        } else {
            segments
        };
        for (a, b) in pieces {
            let points = (a..=b).filter_map(|i| s.angles[i].map(|v| (cx(s.x[i]), cy(v[k]))));
            let drawn = chart.draw_series(LineSeries::new(points, style))?;
            if first {
                drawn
                    .label(if s.velocity {
                        s.names[k].clone()
                    } else {
                        format!("a{}: {}", k + 1, s.names[k])
                    })
                    .legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 18, y)], colour.stroke_width(2))
                    });
                first = false;
            }
        }
    }

    let locked_frames = s.locked.iter().filter(|&&l| l).count();
    if !s.velocity {
        chart
            .draw_series(
                (0..n)
                    .filter(|&i| s.locked[i])
                    .flat_map(|i| s.angles[i].map(|v| (i, v)))
                    .flat_map(|(i, v)| {
                        v.map(|y| Cross::new((cx(s.x[i]), cy(y)), 4, LOCK.stroke_width(2)))
                    }),
            )?
            .label(if s.continuous {
                format!("gimbal lock, a3 kept from the frame before ({locked_frames} frames)")
            } else {
                format!("gimbal lock, a3 = 0 ({locked_frames} frames)")
            })
            .legend(|(x, y)| Cross::new((x + 9, y), 4, LOCK.stroke_width(2)));
    }

    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(0x88, 0x88, 0x88))
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}

/// `--compare-sequences --plot`: the summary figure, one bar per sequence
/// in rank order, its height the closest approach to gimbal lock over the
/// trial (degrees), with the 10 and 20 degree lines the table counts
/// frames against.
pub fn compare_svg(
    title: &str,
    reports: &[rotseq_mocap::compare::SequenceReport],
) -> Result<String, String> {
    let mut out = String::new();
    draw_compare(title, reports, &mut out).map_err(|e| e.to_string())?;
    Ok(out)
}

fn draw_compare(
    title: &str,
    reports: &[rotseq_mocap::compare::SequenceReport],
    out: &mut String,
) -> Result<(), Box<dyn std::error::Error>> {
    let n = reports.len();
    let root = SVGBackend::with_string(out, (1000, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let names: Vec<String> = reports.iter().map(|r| r.kind.to_string()).collect();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5..n as f64 - 0.5, 0.0..95.0)?;
    chart
        .configure_mesh()
        .x_labels(n.max(1))
        .x_label_formatter(&|x| {
            let i = x.round();
            if (x - i).abs() < 1e-9 && i >= 0.0 && (i as usize) < names.len() {
                names[i as usize].clone()
            } else {
                String::new()
            }
        })
        .x_desc("sequence, best first")
        .y_desc("closest approach to gimbal lock (degrees of the middle angle)")
        .light_line_style(RGBColor(0xee, 0xee, 0xee))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    chart
        .draw_series(reports.iter().enumerate().map(|(i, r)| {
            let colour = if r.kind.is_euler() {
                COLOURS[1]
            } else {
                COLOURS[0]
            };
            Rectangle::new(
                [
                    (i as f64 - 0.35, 0.0),
                    (i as f64 + 0.35, r.min_lock_distance),
                ],
                colour.filled(),
            )
        }))?
        .label("Cardan (blue) / Euler (orange)")
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 18, y + 6)], COLOURS[0].filled()));
    for (limit, label) in [(10.0, "10 degrees"), (20.0, "20 degrees")] {
        chart
            .draw_series(LineSeries::new(
                [(-0.5, limit), (n as f64 - 0.5, limit)],
                LOCK.stroke_width(1),
            ))?
            .label(label)
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], LOCK.stroke_width(1)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(0x88, 0x88, 0x88))
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}

/// `--model plug-in-gait --plot`: the whole trial on one page.
pub struct Report {
    /// The caption.
    pub title: String,
    /// `degrees` or `radians`.
    pub unit: &'static str,
    /// The x value of each row: time in seconds, or percent of the trial.
    pub x: Vec<f64>,
    /// Whether `x` is time (else percent of the trial).
    pub x_is_time: bool,
    /// One row of panels per joint, top to bottom.
    pub joints: Vec<ReportJoint>,
}

/// A joint's row of the report: its left and right outputs (x, y, z per
/// row of the trial, `None` where missing), either absent from the trial.
pub struct ReportJoint {
    /// `Hip`, `Knee`, ...
    pub name: String,
    /// Only the sagittal panel (an output with x only).
    pub x_only: bool,
    /// The left output.
    pub left: Option<Vec<Option<[f64; 3]>>>,
    /// The right output.
    pub right: Option<Vec<Option<[f64; 3]>>>,
}

/// The clinical colours of gait reports: left red, right green.
const LEFT: RGBColor = RGBColor(0xd6, 0x27, 0x28);
const RIGHT: RGBColor = RGBColor(0x2c, 0xa0, 0x2c);
/// The columns of the report: Vicon's x, y, z.
const PLANES: [&str; 3] = ["sagittal (x)", "frontal (y)", "transverse (z)"];

/// The report page as SVG text: a panel per joint and plane, left and
/// right overlaid.
pub fn report_svg(r: &Report) -> Result<String, String> {
    let mut out = String::new();
    draw_report(r, &mut out).map_err(|e| e.to_string())?;
    Ok(out)
}

fn draw_report(r: &Report, out: &mut String) -> Result<(), Box<dyn std::error::Error>> {
    const PANEL_W: u32 = 400;
    const PANEL_H: u32 = 190;
    const HEAD: u32 = 70;
    let rows = r.joints.len().max(1);
    let size = (3 * PANEL_W, HEAD + rows as u32 * PANEL_H);
    let root = SVGBackend::with_string(out, size).into_drawing_area();
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(HEAD);
    head.draw(&Text::new(
        r.title.clone(),
        (16, 12),
        ("sans-serif", 20).into_font(),
    ))?;
    for (i, (label, colour)) in [("left", LEFT), ("right", RIGHT)].iter().enumerate() {
        let x = 16 + 110 * i as i32;
        head.draw(&PathElement::new(
            [(x, 50), (x + 28, 50)],
            colour.stroke_width(3),
        ))?;
        head.draw(&Text::new(
            label.to_string(),
            (x + 34, 43),
            ("sans-serif", 15).into_font(),
        ))?;
    }
    let n = r.x.len();
    let (x0, x1) = extent(r.x.iter().copied()).unwrap_or((0.0, 0.0));
    let (xlo, xhi) = axis_range(x0, x1, 0.0, 0.0, 0.5);
    let panels = body.split_evenly((rows, 3));
    for (j, joint) in r.joints.iter().enumerate() {
        for k in 0..3 {
            let area = &panels[j * 3 + k];
            if joint.x_only && k > 0 {
                continue;
            }
            let series: Vec<(&Vec<Option<[f64; 3]>>, RGBColor)> =
                [(&joint.left, LEFT), (&joint.right, RIGHT)]
                    .into_iter()
                    .filter_map(|(s, c)| s.as_ref().map(|s| (s, c)))
                    .collect();
            let values = series
                .iter()
                .flat_map(|(s, _)| s.iter().flatten().map(move |v| v[k]));
            let (y0, y1) = extent(values).unwrap_or((-1.0, 1.0));
            // At least 2 degrees tall: a joint held still (a hinge's other
            // two angles) is a flat line, not its noise blown up.
            let least = if r.unit == "degrees" {
                2.0
            } else {
                2f64.to_radians()
            };
            let (y0, y1) = if y1 - y0 < least {
                let mid = y0 / 2.0 + y1 / 2.0;
                (mid - least / 2.0, mid + least / 2.0)
            } else {
                (y0, y1)
            };
            let (y0, y1) = axis_range(y0, y1, 0.08, 0.08, 1.0);
            let cx = |x: f64| x.clamp(xlo, xhi);
            let cy = |y: f64| y.clamp(y0, y1);
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{} {}", joint.name, PLANES[k]), ("sans-serif", 15))
                .margin(6)
                .x_label_area_size(30)
                .y_label_area_size(46)
                .build_cartesian_2d(xlo..xhi, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc(if r.x_is_time {
                    "time (s)"
                } else {
                    "% of trial"
                })
                .y_desc(if r.unit == "degrees" { "deg" } else { "rad" })
                .x_labels(6)
                .y_labels(5)
                .max_light_lines(0)
                .label_style(("sans-serif", 11))
                .axis_desc_style(("sans-serif", 11))
                .draw()?;
            for (s, colour) in &series {
                for (a, b) in runs(n.min(s.len()), |i| s[i].is_some()) {
                    let points = (a..=b).filter_map(|i| s[i].map(|v| (cx(r.x[i]), cy(v[k]))));
                    chart.draw_series(LineSeries::new(points, colour.stroke_width(2)))?;
                }
            }
        }
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_of_rows() {
        assert_eq!(runs(5, |i| i != 2), [(0, 1), (3, 4)]);
        assert_eq!(runs(3, |_| false), []);
        assert_eq!(runs(0, |_| true), []);
    }

    #[test]
    fn axis_ranges_are_finite_for_any_finite_values() {
        for (lo, hi) in [
            (0.0, 1.0),
            (5.0, 5.0),
            (-f64::MAX, f64::MAX),
            (f64::MAX, f64::MAX),
            (-f64::MAX, -f64::MAX),
            (0.0, f64::MAX),
            (1e-300, 2e-300),
        ] {
            let (a, b) = axis_range(lo, hi, 0.08, 0.28, 1.0);
            assert!(
                a.is_finite() && b.is_finite() && a < b,
                "{lo} {hi}: {a} {b}"
            );
            assert!((b - a).is_finite());
        }
    }

    #[test]
    fn huge_ranges_draw_a_bounded_mesh() {
        // x and y spanning +-f64::MAX: the mesh's key points are what a
        // huge range could multiply, so count what they draw.
        let svg = svg(&Series {
            title: "t".into(),
            names: ["p".into(), "q".into(), "r".into()],
            unit: "degrees",
            x: vec![0.0, 1.0, f64::MAX, -f64::MAX],
            x_is_time: true,
            angles: vec![Some([f64::MAX, -f64::MAX, 0.0]), None, Some([1.0; 3]), None],
            locked: vec![true, false, false, false],
            continuous: false,
            velocity: false,
        })
        .unwrap();
        assert!(svg.starts_with("<svg"));
        // Light grid lines (the light line colour in `draw`): at most
        // LIGHT_LINES_PER_LABEL per label on each of the two axes.
        let light = svg.matches(r##"stroke="#EEEEEE""##).count();
        assert!(
            light <= 2 * LABELS * LIGHT_LINES_PER_LABEL,
            "{light} light grid lines"
        );
        // Text: the caption, two axis descriptions, five legend entries
        // (missing, a1..a3, lock) and at most LABELS tick labels an axis.
        let text = svg.matches("<text").count();
        assert!(text <= 3 + 5 + 2 * LABELS, "{text} text elements");
        // Both axes do get ticks: the range is drawn, not dropped.
        assert!(text > 3 + 5 + 2, "{text} text elements");
    }

    #[test]
    fn draws_missing_and_locked() {
        let svg = svg(&Series {
            title: "t".into(),
            names: ["p".into(), "q".into(), "r".into()],
            unit: "degrees",
            x: vec![0.0, 0.1, 0.2, 0.3],
            x_is_time: true,
            angles: vec![Some([1.0, 2.0, 3.0]), None, Some([0.0, 0.0, 0.0]), None],
            locked: vec![false, false, true, false],
            continuous: false,
            velocity: false,
        })
        .unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("marker missing (2 frames)"));
        assert!(svg.contains("gimbal lock, a3 = 0 (1 frames)"));
        assert!(svg.contains("a2: q"));
        // Nothing to draw is not an error either.
        let empty = Series {
            title: "t".into(),
            names: ["p".into(), "q".into(), "r".into()],
            unit: "radians",
            x: vec![],
            x_is_time: false,
            angles: vec![],
            locked: vec![],
            continuous: true,
            velocity: true,
        };
        assert!(self::svg(&empty).is_ok());
    }
}
