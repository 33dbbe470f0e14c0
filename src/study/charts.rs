//! The study's charts, as PNG and SVG (plotters, with the font built into the binary):
//! - `accuracy_cost`: error against cost (wall seconds, and particle-steps), log axes, one
//!   labelled marker per scored run and the Pareto front;
//! - `stability`: for the first two varied answers, a grid of the runs, completed ones in green,
//!   failed ones coloured by the fraction of tmax they reached, each with its failure class.

use super::plan::{norm, Plan, Reference, JOINT};
use super::results::Row;
use crate::chart::{self, ticks, FONT};
use anyhow::Context;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Draws `draw` into `dir/stem.png` and `dir/stem.svg`, each through temp + rename.
macro_rules! png_and_svg {
    ($dir:expr, $stem:expr, $size:expr, |$root:ident| $body:block) => {{
        let dir: &Path = $dir;
        let size: (u32, u32) = $size;
        chart::init();
        let png = dir.join(format!("{}.png", $stem));
        // the temporary name keeps the .png ending: the encoder picks the format by it
        let tmp = dir.join(format!(".{}.tmp{}.png", $stem, std::process::id()));
        {
            let $root = BitMapBackend::new(&tmp, size).into_drawing_area();
            let r = attempt(|| $body);
            r.map_err(|e| anyhow::anyhow!("{}: cannot draw the chart: {e}", png.display()))?;
            $root
                .present()
                .map_err(|e| anyhow::anyhow!("{}: cannot write the chart: {e:?}", png.display()))?;
        }
        std::fs::rename(&tmp, &png).with_context(|| format!("{}: cannot write", png.display()))?;
        let svg_path = dir.join(format!("{}.svg", $stem));
        let mut svg = String::new();
        {
            let $root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            let r = attempt(|| $body);
            r.map_err(|e| anyhow::anyhow!("{}: cannot draw the chart: {e}", svg_path.display()))?;
            $root.present().map_err(|e| {
                anyhow::anyhow!("{}: cannot write the chart: {e:?}", svg_path.display())
            })?;
        }
        legacy_format::atomic::write_atomic(&svg_path, svg.as_bytes())
            .with_context(|| format!("{}: cannot write", svg_path.display()))?;
        Ok(())
    }};
}

/// The file name of a reference, as the chart names it.
fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// Runs a drawing body whose `?` stops at its first plotters error.
fn attempt(body: impl FnOnce() -> Result<(), String>) -> Result<(), String> {
    body()
}

fn e<E: std::fmt::Debug>(x: E) -> String {
    format!("{x:?}")
}

/// One scored run on the accuracy/cost chart.
struct Point {
    run: usize,
    /// index into the chart's groups (the values of the first varied answer)
    group: usize,
    wall: f64,
    psteps: f64,
    error: f64,
}

/// Marker colours of the groups, in order (then all the same when there are more groups).
const GROUP_COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

fn group_colour(g: usize) -> RGBColor {
    GROUP_COLOURS[g.min(GROUP_COLOURS.len() - 1)]
}

const TICK_FONT: u32 = 15;
const DESC_FONT: u32 = 17;

/// The width in pixels of the widest of `labels` in the tick font.
fn widest<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, labels: &[String]) -> u32 {
    let f = TextStyle::from((FONT, TICK_FONT).into_font());
    labels
        .iter()
        .filter_map(|l| area.estimate_text_size(l, &f).ok())
        .map(|(w, _)| w)
        .max()
        .unwrap_or(0)
}

/// The size of a y label area holding tick labels `width` pixels wide and a rotated axis title:
/// plotters puts the labels 10 px from the axis and the title at the outer edge, so the title
/// keeps a 14 px gap from the widest label.
fn y_area_for(width: u32) -> u32 {
    width + 10 + DESC_FONT + 4 + 14
}

/// The size of an x label area: tick labels 10 px below the axis, a gap, the axis title.
const X_AREA: u32 = 10 + TICK_FONT + 12 + DESC_FONT + 6;

/// One panel: error against one cost, log-log, with ticks of [`crate::chart::ticks`] (labelled
/// even when an axis spans less than a decade), one marker per run coloured by its group and
/// labelled with its run number beside the marker (on the side where the label meets no other
/// marker or label), and the Pareto front as a line through ringed markers.
fn cost_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[Point],
    groups: &[String],
    cost: fn(&Point) -> f64,
    xlabel: &str,
    ylabel: &str,
) -> Result<(), String> {
    let xr = log_range(pts.iter().map(cost));
    let yr = log_range(pts.iter().map(|p| p.error));
    let (xt, yt) = (
        ticks::log_ticks(xr.start, xr.end),
        ticks::log_ticks(yr.start, yr.end),
    );
    let (xl, yl) = (ticks::labels(&xt), ticks::labels(&yt));
    let mut ch = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(X_AREA)
        .y_label_area_size(y_area_for(widest(area, &yl)))
        .build_cartesian_2d(
            xr.clone()
                .log_scale()
                .with_key_points(xt.clone())
                .with_light_points(ticks::log_minor(xr.start, xr.end)),
            yr.clone()
                .log_scale()
                .with_key_points(yt.clone())
                .with_light_points(ticks::log_minor(yr.start, yr.end)),
        )
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style((FONT, TICK_FONT))
        .axis_desc_style((FONT, DESC_FONT))
        .x_label_formatter(&|v| ticks::label_of(&xt, &xl, *v))
        .y_label_formatter(&|v| ticks::label_of(&yt, &yl, *v))
        .draw()
        .map_err(e)?;
    let xy: Vec<(f64, f64)> = pts.iter().map(|p| (cost(p), p.error)).collect();
    let front: Vec<(f64, f64)> = pareto(&xy).into_iter().map(|i| xy[i]).collect();
    let front_style = RED.stroke_width(2);
    ch.draw_series(LineSeries::new(front.clone(), front_style))
        .map_err(e)?
        .label("Pareto front (no run cheaper and more accurate)")
        .legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (20, 0)], front_style)
                + Circle::new((10, 0), 9, front_style)
        });
    ch.draw_series(front.iter().map(|p| Circle::new(*p, 10, front_style)))
        .map_err(e)?;
    for (g, name) in groups.iter().enumerate() {
        let c = group_colour(g);
        ch.draw_series(
            pts.iter()
                .filter(|p| p.group == g)
                .map(|p| Circle::new((cost(p), p.error), 6, c.filled())),
        )
        .map_err(e)?
        .label(name.clone())
        .legend(move |(x, y)| Circle::new((x + 10, y), 6, c.filled()));
    }
    // run numbers beside their markers: the first of a few placements that overlaps no marker
    // and no label already placed, and stays inside the plot
    let font = (FONT, TICK_FONT).into_font().color(&BLACK);
    let at: Vec<(i32, i32)> = xy.iter().map(|p| ch.backend_coord(p)).collect();
    let (px, py) = ch.plotting_area().get_pixel_range();
    let mut taken: Vec<[i32; 4]> = at
        .iter()
        .map(|&(x, y)| [x - 7, y - 7, x + 7, y + 7])
        .collect();
    for (p, &(x, y)) in pts.iter().zip(&at) {
        let text = format!("{}", p.run);
        let (w, h) = area.estimate_text_size(&text, &font.clone()).map_err(e)?;
        let (w, h) = (w as i32, h as i32);
        let candidates = [
            (10, -h - 4),
            (10, 4),
            (-10 - w, -h - 4),
            (-10 - w, 4),
            (-w / 2, -h - 12),
            (-w / 2, 12),
        ];
        let fits = |&(dx, dy): &(i32, i32)| {
            let b = [x + dx, y + dy, x + dx + w, y + dy + h];
            let inside = b[0] >= px.start && b[2] <= px.end && b[1] >= py.start && b[3] <= py.end;
            inside
                && !taken
                    .iter()
                    .any(|t| b[0] < t[2] && t[0] < b[2] && b[1] < t[3] && t[1] < b[3])
        };
        let (dx, dy) = candidates
            .iter()
            .copied()
            .find(fits)
            .unwrap_or(candidates[0]);
        taken.push([x + dx, y + dy, x + dx + w, y + dy + h]);
        ch.draw_series(std::iter::once(
            EmptyElement::at((cost(p), p.error)) + Text::new(text, (dx, dy), font.clone()),
        ))
        .map_err(e)?;
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, TICK_FONT))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    Ok(())
}

/// `accuracy_cost.png` / `.svg`.
pub fn accuracy_cost(
    plan: &Plan,
    rows: &[Row],
    dir: &Path,
    error_label: &str,
) -> anyhow::Result<()> {
    // markers are grouped (coloured) by the value of the first varied answer
    let key = plan.vary.first().map(|v| v.key.clone()).unwrap_or_default();
    let mut groups: Vec<String> = Vec::new();
    let pts: Vec<Point> = rows
        .iter()
        .filter(|r| !r.rec.failed())
        .filter_map(|r| {
            let error = r.scores.error.filter(|x| *x > 0.0)?;
            let value = r.rec.values.first().cloned().unwrap_or_default();
            let group = match groups.iter().position(|g| *g == value) {
                Some(g) => g,
                None => {
                    groups.push(value);
                    groups.len() - 1
                }
            };
            Some(Point {
                run: r.rec.run,
                group,
                wall: r.rec.wall_s.max(1e-3),
                psteps: r.particle_steps().max(1.0),
                error,
            })
        })
        .collect();
    // more values than colours (or nothing varied): one group
    let (groups, pts): (Vec<String>, Vec<Point>) =
        if groups.len() > GROUP_COLOURS.len() || key.is_empty() {
            let one = pts.into_iter().map(|p| Point { group: 0, ..p }).collect();
            (vec!["scored run".to_string()], one)
        } else {
            let named = groups
                .iter()
                .map(|g| format!("{key} = {}", value_name(&key, g)));
            (named.collect(), pts)
        };
    let title = format!(
        "Accuracy against cost: {} ({} scored runs of {})",
        plan_name(plan),
        pts.len(),
        rows.len()
    );
    let subtitle = match &plan.score {
        Some(sc) => {
            let times: Vec<String> = sc.times.iter().map(|t| format!("{t}")).collect();
            let against = match &sc.reference {
                Reference::Front(f) => format!("the front of {}", file_name(f)),
                Reference::Surface(f) => format!("the surface of {}", file_name(f)),
                Reference::Finest { front: true } => "the finest run's front".to_string(),
                Reference::Finest { front: false } => "the finest run's surface".to_string(),
            };
            format!(
                "error: mean over t = {} s against {against}; numbers beside the markers: run (results.csv); failed and unscored runs not shown",
                times.join(", ")
            )
        }
        None => "the plan has no [score] table, so no run has an error".to_string(),
    };
    let no_score = if plan.score.is_some() {
        "no run was scored (see the study's warnings): \"finest\" needs a finer run with the same other settings"
    } else {
        "no scored run: add a [score] table to the plan (see sphysics study --help)"
    };
    png_and_svg!(dir, "accuracy_cost", (1400, 660), |root| {
        root.fill(&WHITE).map_err(e)?;
        let (top, rest) = root.split_vertically(70);
        top.draw(&Text::new(title.clone(), (20, 12), (FONT, 22).into_font()))
            .map_err(e)?;
        top.draw(&Text::new(
            subtitle.clone(),
            (20, 42),
            (FONT, 15).into_font(),
        ))
        .map_err(e)?;
        if pts.is_empty() {
            rest.draw(&Text::new(no_score, (40, 200), (FONT, 20).into_font()))
                .map_err(e)?;
            return Ok(());
        }
        let panels = rest.split_evenly((1, 2));
        cost_panel(
            &panels[0],
            &pts,
            &groups,
            |p| p.wall,
            "wall time (s)",
            error_label,
        )?;
        cost_panel(
            &panels[1],
            &pts,
            &groups,
            |p| p.psteps,
            "cost: particles x time steps (-)",
            error_label,
        )?;
        Ok(())
    })
}

fn plan_name(plan: &Plan) -> String {
    plan.path
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The title of an axis of varied values: the plan's key, with the unit of the answers whose
/// unit is known (names compared as the plan compares them).
fn axis_title(key: &str) -> String {
    // answers varied together: the first names the axis, the others are counted
    let names: Vec<&str> = key.split(JOINT).collect();
    if names.len() > 1 {
        let more = names.len() - 1;
        let s = if more == 1 { "" } else { "s" };
        return format!("{} + {more} answer{s} varied with it", axis_title(names[0]));
    }
    let base = key.split('[').next().unwrap_or(key);
    let unit = match norm(base).as_str() {
        "dxdz" | "spacingdxdz" | "vlxvlz" | "h_swl" | "xxminxxmax" | "zzminzzmax" => "m",
        "fillregionxrange" | "fillregionzrange" => "m",
        "tmaxout" | "trec_ini" | "dtrec_dett_sta_dett_end_det" => "s",
        "dtivar_dt" => "s, 0/1",
        "cflnumber" | "alpha" | "artificialviscosityalpha" | "coef" | "coefficient" => "-",
        "smoothinglengthcoefficient" => "-",
        _ => return key.to_string(),
    };
    format!("{key} ({unit})")
}

/// A varied value as a tick or legend label: a kernel number with its name; of answers varied
/// together, the first.
fn value_name(key: &str, value: &str) -> String {
    // answers varied together: the first answer's value stands for the set
    if let (Some((k, _)), Some((v, _))) = (key.split_once(JOINT), value.split_once(JOINT)) {
        return value_name(k, v);
    }
    if !matches!(norm(key).as_str(), "kernel" | "smoothingkernel") {
        return value.to_string();
    }
    let name = match value.trim() {
        "1" => "Gaussian",
        "2" => "quadratic",
        "3" => "cubic spline",
        "5" => "Wendland quintic",
        "6" => "quintic spline",
        _ => return value.to_string(),
    };
    format!("{value} ({name})")
}

/// The colour of a failed run that reached `frac` of tmax: dark red early, yellow late.
fn fail_colour(frac: f64) -> RGBColor {
    let f = frac.clamp(0.0, 1.0);
    RGBColor(
        (150.0 + 105.0 * f) as u8,
        (20.0 + 190.0 * f) as u8,
        (20.0 + 20.0 * f) as u8,
    )
}

/// Short text of a failure class for a grid cell.
fn short(kind: &str) -> &str {
    match kind {
        "non_finite" => "non-finite",
        "dt_collapsed" => "dt collapsed",
        "left_domain" => "left tank",
        "density_band" => "density",
        "cut_max_wall" => "cut (wall)",
        "refused" => "refused",
        _ => "error",
    }
}

/// `stability.png` / `.svg`: the first varied answer across, the second up (one row when the
/// plan varies one answer). Several runs in one cell (more answers varied) share it side by side.
pub fn stability(plan: &Plan, rows: &[Row], dir: &Path) -> anyhow::Result<()> {
    let ax = GridAxes::of(plan);
    let (nx, ny) = (ax.xs.len().max(1), ax.ys.len().max(1));
    let cells = ax.cells(plan, rows);
    let failed = rows.iter().filter(|r| r.rec.failed()).count();
    let title = format!(
        "Stability: {} ({} of {} runs failed)",
        plan_name(plan),
        failed,
        rows.len()
    );
    let w = (260 + 170 * nx as u32).max(900);
    let h = 260 + 110 * ny as u32;
    png_and_svg!(dir, "stability", (w, h), |root| {
        root.fill(&WHITE).map_err(e)?;
        let (top, rest) = root.split_vertically(44);
        top.draw(&Text::new(title.clone(), (20, 12), (FONT, 22).into_font()))
            .map_err(e)?;
        let (grid, legend) = rest.split_vertically(h - 44 - 70);
        stability_grid(&grid, &ax, &cells)?;
        stability_legend(&legend)
    })
}

/// The stability chart's axes: the first two varied answers, their values as written and as
/// labelled (kernels with their names), and the axis titles.
struct GridAxes {
    xs: Vec<String>,
    ys: Vec<String>,
    xs_named: Vec<String>,
    ys_named: Vec<String>,
    xname: String,
    yname: String,
}

impl GridAxes {
    fn of(plan: &Plan) -> Self {
        let axis = |k: usize, empty: Vec<String>| match plan.vary.get(k) {
            Some(v) => (
                v.values.clone(),
                v.values.iter().map(|x| value_name(&v.key, x)).collect(),
                axis_title(&v.key),
            ),
            None => (empty.clone(), empty, String::new()),
        };
        let (xs, xs_named, mut xname) = axis(0, Vec::new());
        if plan.vary.is_empty() {
            // one run, the deck as written: say so instead of leaving the axis untitled
            xname = "no answer varied: the deck as written".to_string();
        }
        let (ys, ys_named, yname) = axis(1, vec![String::new()]);
        GridAxes {
            xs,
            ys,
            xs_named,
            ys_named,
            xname,
            yname,
        }
    }

    /// The runs of every grid cell (row-major, x fastest).
    fn cells<'a>(&self, plan: &Plan, rows: &'a [Row]) -> Vec<Vec<&'a Row>> {
        let nx = self.xs.len().max(1);
        let mut cells: Vec<Vec<&Row>> = vec![Vec::new(); nx * self.ys.len().max(1)];
        for r in rows {
            let at = |vals: &[String], k: usize| {
                vals.iter()
                    .position(|v| r.rec.values.get(k) == Some(v))
                    .unwrap_or(0)
            };
            let xi = at(&self.xs, 0);
            let yi = if plan.vary.len() > 1 {
                at(&self.ys, 1)
            } else {
                0
            };
            cells[yi * nx + xi].push(r);
        }
        cells
    }
}

/// The colour of a run's box and its text: green when completed, blue when completed but
/// flagged, failed runs by the fraction of tmax they reached, with their failure class.
fn run_box(r: &Row) -> (RGBColor, String) {
    if r.rec.failed() {
        let reached = r.rec.at.time.unwrap_or(r.rec.time_reached);
        let frac = if r.rec.tmax > 0.0 {
            reached / r.rec.tmax
        } else {
            0.0
        };
        (
            fail_colour(frac),
            format!("{} t={:.3}s", short(&r.rec.failure), reached),
        )
    } else if !r.flag.is_empty() {
        (RGBColor(120, 170, 230), "completed, flagged".to_string())
    } else {
        (RGBColor(90, 180, 90), "completed".to_string())
    }
}

/// The grid of runs: one box per run in its cell, labelled with its run number and outcome;
/// the varied values label the cell centres (the ticks halfway between are left blank).
fn stability_grid<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ax: &GridAxes,
    cells: &[Vec<&Row>],
) -> Result<(), String> {
    let (nx, ny) = (ax.xs.len().max(1), ax.ys.len().max(1));
    // the y label area is as wide as the widest value plus the rotated title and a gap
    let mut ch = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(X_AREA)
        .y_label_area_size(y_area_for(widest(area, &ax.ys_named)))
        .build_cartesian_2d(0f64..nx as f64, 0f64..ny as f64)
        .map_err(e)?;
    let centre = |l: &[String], v: f64| {
        let k = v.floor() as usize;
        if (v - k as f64 - 0.5).abs() < 1e-6 {
            l.get(k).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    };
    ch.configure_mesh()
        .disable_mesh()
        .x_labels(nx * 2 + 1)
        .y_labels(ny * 2 + 1)
        .x_label_formatter(&|v| centre(&ax.xs_named, *v))
        .y_label_formatter(&|v| centre(&ax.ys_named, *v))
        .x_desc(ax.xname.clone())
        .y_desc(ax.yname.clone())
        .label_style((FONT, TICK_FONT))
        .axis_desc_style((FONT, DESC_FONT))
        .draw()
        .map_err(e)?;
    for (c, runs) in cells.iter().enumerate() {
        let (xi, yi) = (c % nx, c / nx);
        let n = runs.len().max(1) as f64;
        for (k, r) in runs.iter().enumerate() {
            let x0 = xi as f64 + 0.05 + 0.9 * k as f64 / n;
            let x1 = xi as f64 + 0.05 + 0.9 * (k + 1) as f64 / n;
            let (y0, y1) = (yi as f64 + 0.08, yi as f64 + 0.92);
            let (colour, text) = run_box(r);
            let boxed = Rectangle::new([(x0, y0), (x1, y1)], colour.filled());
            ch.draw_series(std::iter::once(boxed)).map_err(e)?;
            let label = format!("run {}", r.rec.run);
            let f14 = (FONT, 14).into_font();
            ch.draw_series(std::iter::once(Text::new(
                label,
                (x0 + 0.02, y1 - 0.12),
                f14,
            )))
            .map_err(e)?;
            let f13 = (FONT, 13).into_font();
            ch.draw_series(std::iter::once(Text::new(
                text,
                (x0 + 0.02, (y0 + y1) / 2.0),
                f13,
            )))
            .map_err(e)?;
        }
    }
    Ok(())
}

/// The legend strip: completed, flagged, and the colour scale of the failed runs.
fn stability_legend<DB: DrawingBackend>(legend: &DrawingArea<DB, Shift>) -> Result<(), String> {
    let f = (FONT, 15).into_font();
    let width = |t: &str| -> Result<i32, String> {
        Ok(legend
            .estimate_text_size(t, &TextStyle::from(f.clone()))
            .map_err(e)?
            .0 as i32)
    };
    let mut x = 20;
    for (c, t) in [
        (RGBColor(90, 180, 90), "completed"),
        (RGBColor(120, 170, 230), "completed, flagged (crawling)"),
    ] {
        legend
            .draw(&Rectangle::new([(x, 20), (x + 24, 40)], c.filled()))
            .map_err(e)?;
        legend
            .draw(&Text::new(t, (x + 30, 22), f.clone()))
            .map_err(e)?;
        x += 30 + width(t)? + 30;
    }
    let failed_text = "failed, at fraction of tmax:";
    legend
        .draw(&Text::new(failed_text, (x, 22), f.clone()))
        .map_err(e)?;
    x += width(failed_text)? + 12;
    for k in 0..=4 {
        let frac = k as f64 / 4.0;
        legend
            .draw(&Rectangle::new(
                [(x, 20), (x + 40, 40)],
                fail_colour(frac).filled(),
            ))
            .map_err(e)?;
        let label = Text::new(format!("{frac:.2}"), (x + 4, 44), (FONT, 13).into_font());
        legend.draw(&label).map_err(e)?;
        x += 44;
    }
    Ok(())
}

pub fn pareto(points: &[(f64, f64)]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len()).collect();
    idx.sort_by(|&a, &b| {
        points[a]
            .0
            .total_cmp(&points[b].0)
            .then(points[a].1.total_cmp(&points[b].1))
    });
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for i in idx {
        if points[i].1 < best {
            best = points[i].1;
            front.push(i);
        }
    }
    front
}

fn log_range(v: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for x in v.filter(|x| *x > 0.0 && x.is_finite()) {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return 0.1..10.0;
    }
    if hi <= lo * 1.0001 {
        return lo / 2.0..hi * 2.0;
    }
    lo / 1.5..hi * 1.5
}
