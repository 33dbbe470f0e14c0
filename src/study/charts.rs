//! The study's charts, as PNG and SVG (plotters, with the font built into the binary):
//! - `accuracy_cost`: error against cost (wall seconds, and particle-steps), log axes, one
//!   labelled marker per scored run and the Pareto front;
//! - `stability`: for the first two varied answers, a grid of the runs, completed ones in green,
//!   failed ones coloured by the fraction of tmax they reached, each with its failure class.

use super::plan::Plan;
use super::results::Row;
use crate::chart::{self, FONT};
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
    wall: f64,
    psteps: f64,
    error: f64,
}

/// One panel: error against one cost, log-log, markers labelled with the run number and the
/// Pareto front.
fn cost_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[Point],
    cost: fn(&Point) -> f64,
    xlabel: &str,
    ylabel: &str,
) -> Result<(), String> {
    let xr = log_range(pts.iter().map(cost));
    let yr = log_range(pts.iter().map(|p| p.error));
    let mut ch = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(xr.log_scale(), yr.log_scale())
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .x_label_formatter(&|v| format!("{v:.3e}"))
        .y_label_formatter(&|v| format!("{v:.2e}"))
        .draw()
        .map_err(e)?;
    let xy: Vec<(f64, f64)> = pts.iter().map(|p| (cost(p), p.error)).collect();
    let front: Vec<(f64, f64)> = pareto(&xy).into_iter().map(|i| xy[i]).collect();
    ch.draw_series(LineSeries::new(front.clone(), RED.stroke_width(2)))
        .map_err(e)?
        .label("Pareto front")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
    ch.draw_series(
        pts.iter()
            .map(|p| Circle::new((cost(p), p.error), 6, BLUE.filled())),
    )
    .map_err(e)?
    .label("completed run (number = run)")
    .legend(|(x, y)| Circle::new((x + 10, y), 6, BLUE.filled()));
    ch.draw_series(pts.iter().map(|p| {
        Text::new(
            format!("{}", p.run),
            (cost(p), p.error),
            (FONT, 15).into_font().color(&BLACK),
        )
    }))
    .map_err(e)?;
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 15))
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
    let pts: Vec<Point> = rows
        .iter()
        .filter(|r| !r.rec.failed())
        .filter_map(|r| {
            Some(Point {
                run: r.rec.run,
                wall: r.rec.wall_s.max(1e-3),
                psteps: r.particle_steps().max(1.0),
                error: r.scores.error.filter(|x| *x > 0.0)?,
            })
        })
        .collect();
    let title = format!(
        "Accuracy against cost: {} ({} scored runs of {})",
        plan_name(plan),
        pts.len(),
        rows.len()
    );
    png_and_svg!(dir, "accuracy_cost", (1400, 620), |root| {
        root.fill(&WHITE).map_err(e)?;
        let (top, rest) = root.split_vertically(44);
        top.draw(&Text::new(title.clone(), (20, 12), (FONT, 22).into_font()))
            .map_err(e)?;
        if pts.is_empty() {
            rest.draw(&Text::new(
                "no scored run: add a [score] table to the plan (see sphysics study --help)",
                (40, 200),
                (FONT, 20).into_font(),
            ))
            .map_err(e)?;
            return Ok(());
        }
        let panels = rest.split_evenly((1, 2));
        cost_panel(&panels[0], &pts, |p| p.wall, "wall time (s)", error_label)?;
        cost_panel(
            &panels[1],
            &pts,
            |p| p.psteps,
            "cost (particles x steps)",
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
    let xs: Vec<String> = plan
        .vary
        .first()
        .map(|v| v.values.clone())
        .unwrap_or_default();
    let ys: Vec<String> = plan
        .vary
        .get(1)
        .map(|v| v.values.clone())
        .unwrap_or_else(|| vec![String::new()]);
    let xname = plan.vary.first().map(|v| v.key.clone()).unwrap_or_default();
    let yname = plan.vary.get(1).map(|v| v.key.clone()).unwrap_or_default();
    let nx = xs.len().max(1);
    let ny = ys.len().max(1);
    // cell -> runs in it
    let mut cells: Vec<Vec<&Row>> = vec![Vec::new(); nx * ny];
    for r in rows {
        let xi = xs
            .iter()
            .position(|x| r.rec.values.first() == Some(x))
            .unwrap_or(0);
        let yi = if plan.vary.len() > 1 {
            ys.iter()
                .position(|y| r.rec.values.get(1) == Some(y))
                .unwrap_or(0)
        } else {
            0
        };
        cells[yi * nx + xi].push(r);
    }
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
        let mut ch = ChartBuilder::on(&grid)
            .margin(12)
            .x_label_area_size(50)
            .y_label_area_size(110)
            .build_cartesian_2d(0f64..nx as f64, 0f64..ny as f64)
            .map_err(e)?;
        let xl = xs.clone();
        let yl = ys.clone();
        ch.configure_mesh()
            .disable_mesh()
            .x_labels(nx * 2 + 1)
            .y_labels(ny * 2 + 1)
            .x_label_formatter(&|v| {
                let k = v.floor() as usize;
                if (v - k as f64 - 0.5).abs() < 1e-6 {
                    xl.get(k).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .y_label_formatter(&|v| {
                let k = v.floor() as usize;
                if (v - k as f64 - 0.5).abs() < 1e-6 {
                    yl.get(k).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .x_desc(xname.clone())
            .y_desc(yname.clone())
            .label_style((FONT, 15))
            .axis_desc_style((FONT, 17))
            .draw()
            .map_err(e)?;
        for yi in 0..ny {
            for xi in 0..nx {
                let runs = &cells[yi * nx + xi];
                let n = runs.len().max(1) as f64;
                for (k, r) in runs.iter().enumerate() {
                    let x0 = xi as f64 + 0.05 + 0.9 * k as f64 / n;
                    let x1 = xi as f64 + 0.05 + 0.9 * (k + 1) as f64 / n;
                    let (y0, y1) = (yi as f64 + 0.08, yi as f64 + 0.92);
                    let (colour, text) = if r.rec.failed() {
                        let reached = r.rec.fail_time.unwrap_or(r.rec.time_reached);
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
                    };
                    ch.draw_series(std::iter::once(Rectangle::new(
                        [(x0, y0), (x1, y1)],
                        colour.filled(),
                    )))
                    .map_err(e)?;
                    ch.draw_series(std::iter::once(Text::new(
                        format!("run {}", r.rec.run),
                        (x0 + 0.02, y1 - 0.12),
                        (FONT, 14).into_font(),
                    )))
                    .map_err(e)?;
                    ch.draw_series(std::iter::once(Text::new(
                        text,
                        (x0 + 0.02, (y0 + y1) / 2.0),
                        (FONT, 13).into_font(),
                    )))
                    .map_err(e)?;
                }
            }
        }
        // legend: completed, flagged, and the failure colour scale
        let f = (FONT, 15).into_font();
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
            x += 30
                + legend
                    .estimate_text_size(t, &TextStyle::from(f.clone()))
                    .map_err(e)?
                    .0 as i32
                + 30;
        }
        let failed_text = "failed, at fraction of tmax:";
        legend
            .draw(&Text::new(failed_text, (x, 22), f.clone()))
            .map_err(e)?;
        x += legend
            .estimate_text_size(failed_text, &TextStyle::from(f.clone()))
            .map_err(e)?
            .0 as i32
            + 12;
        for k in 0..=4 {
            let frac = k as f64 / 4.0;
            legend
                .draw(&Rectangle::new(
                    [(x, 20), (x + 40, 40)],
                    fail_colour(frac).filled(),
                ))
                .map_err(e)?;
            legend
                .draw(&Text::new(
                    format!("{frac:.2}"),
                    (x + 4, 44),
                    (FONT, 13).into_font(),
                ))
                .map_err(e)?;
            x += 44;
        }
        Ok(())
    })
}

/// The points of a Pareto front (lower error at higher cost), by cost ascending.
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
