//! Pictures of a run (`sphysics plot`), what `SPHYSICS2D_Plot.m` and its helpers
//! (`NoMovingObjects2D.m`, `MovingObjects2D.m`) showed, as PNG files made without MATLAB:
//!
//! - a frame: the particles of one particle file, the fluid coloured by a field with a colour
//!   bar, the boundary particles drawn apart in fixed colours, axes in metres at equal aspect,
//!   the file and its time in the title;
//! - the series: ENERGY (kinetic, potential and total energy of the fluid, and their change
//!   since the first record) and DT (the time step the run chose and its two bounds).
//!
//! Every chart goes through [`crate::chart`] (embedded font) and is written under a temporary
//! name, then renamed into place.

use super::run_folder::{
    warn_non_finite, warn_non_finite_values, Frame, RunFolder, KIND_FIXED, KIND_FLOATING,
    KIND_FLUID, KIND_MOVING,
};
use crate::analysis::run::WallBox;
use crate::chart::{self, FONT};
use anyhow::{anyhow, bail, Context};
use legacy_format::fortran::FortranReal;
use legacy_format::part::{NonFinite, PartRecord};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::{DerivedColorMap, ViridisRGB};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::{Path, PathBuf};

/// The field that colours the fluid particles of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Pressure,
    Speed,
    Density,
    Vorticity,
}

impl Field {
    /// The name used on the command line and in file names.
    pub fn key(self) -> &'static str {
        match self {
            Field::Pressure => "pressure",
            Field::Speed => "speed",
            Field::Density => "density",
            Field::Vorticity => "vorticity",
        }
    }

    /// The colour bar's label, with the unit.
    pub fn label(self) -> &'static str {
        match self {
            Field::Pressure => "pressure (Pa)",
            Field::Speed => "speed |u| (m/s)",
            Field::Density => "density (kg/m³)",
            Field::Vorticity => "vorticity (1/s)",
        }
    }
}

/// Picture size in pixels.
pub type Size = (u32, u32);

/// Errors of plotters, as text.
fn plot_err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("drawing the chart: {e}")
}

/// Renders `draw` into a PNG of `size` at `out` under the bold `title`, through a temporary
/// name and a rename; `draw` is given the area below the title.
fn write_png(
    out: &Path,
    size: Size,
    title: &str,
    draw: impl FnOnce(&DrawingArea<BitMapBackend, Shift>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    chart::init();
    if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).with_context(|| format!("{}: cannot create", d.display()))?;
    }
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    // the temporary name keeps the .png ending: the encoder picks the format from it
    let tmp = out.with_file_name(format!(".{}.tmp{}.png", name, std::process::id()));
    let r = (|| {
        let root = BitMapBackend::new(&tmp, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let body = root
            .titled(title, (FONT, 26).into_font().style(FontStyle::Bold))
            .map_err(plot_err)?;
        draw(&body)?;
        root.present().map_err(plot_err)
    })();
    match r.and_then(|_| {
        std::fs::rename(&tmp, out).with_context(|| format!("{}: cannot write", out.display()))
    }) {
        Ok(()) => Ok(()),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// The smallest and largest finite value (None when there is none).
fn finite_range(v: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    v.filter(|x| x.is_finite()).fold(None, |r, x| match r {
        None => Some((x, x)),
        Some((a, b)) => Some((a.min(x), b.max(x))),
    })
}

/// A range that is never empty: a single value becomes a small interval around it.
fn widen(r: (f64, f64)) -> (f64, f64) {
    if r.1 > r.0 {
        r
    } else {
        let d = if r.0 == 0.0 { 1.0 } else { r.0.abs() * 0.01 };
        (r.0 - d, r.1 + d)
    }
}

/// The colour bar's range for `field` from the fluid's finite values (`None`: there are none).
fn colour_range(field: Field, range: Option<(f64, f64)>) -> (f64, f64) {
    match (field, range) {
        (_, None) => (0.0, 1.0),
        // vorticity turns both ways: a range symmetric about 0
        (Field::Vorticity, Some((a, b))) => {
            let m = a.abs().max(b.abs());
            widen((-m, m))
        }
        // a speed is never negative: a fluid at rest gets 0 to 1 m/s, not -1 to 1
        (Field::Speed, Some(r)) => {
            let (lo, hi) = widen(r);
            (lo.max(0.0), hi)
        }
        (_, Some(r)) => widen(r),
    }
}

/// Tick labels with as many decimals as the tick step needs.
fn tick_label(v: f64, span: f64) -> String {
    let step = span / 8.0;
    if span.abs() >= 1.0e5 || (span > 0.0 && span < 1.0e-3) {
        return format!("{v:.2e}");
    }
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil().max(0.0) as usize + 1
    };
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if s == "-0" {
        s = "0".to_string();
    }
    s
}

/// Colours of the boundary particles (drawn apart from the coloured fluid).
const FIXED_COLOUR: RGBColor = RGBColor(110, 110, 110);
const MOVING_COLOUR: RGBColor = RGBColor(190, 90, 20);
const FLOATING_COLOUR: RGBColor = RGBColor(200, 30, 30);

/// The field's values per particle (fluid and boundary alike).
fn field_values(
    run: &RunFolder,
    frame: &Frame,
    p: &[PartRecord<f64>],
    field: Field,
) -> anyhow::Result<Vec<f64>> {
    Ok(match field {
        Field::Pressure => p.iter().map(|r| r.p as f64).collect(),
        Field::Density => p.iter().map(|r| r.rho as f64).collect(),
        Field::Speed => p
            .iter()
            .map(|r| ((r.u as f64).powi(2) + (r.w as f64).powi(2)).sqrt())
            .collect(),
        Field::Vorticity => match run.vorticity(&frame.name)? {
            Some(v) => v.iter().map(|&x| x as f64).collect(),
            None => bail!(
                "{}: no vorticity for it (the run writes VORT_nnnn files with i_vort = 1 in INDAT{})",
                run.path(&frame.name).display(),
                if frame.name == "IPART" {
                    "; IPART has none"
                } else {
                    ""
                }
            ),
        },
    })
}

/// The PNG of one frame: particles coloured by `field`, boundaries apart, colour bar.
pub fn frame_png(
    run: &RunFolder,
    frame: &Frame,
    field: Field,
    size: Size,
    out: &Path,
) -> anyhow::Result<()> {
    let parts = run.particles(&frame.name)?;
    let values = field_values(run, frame, &parts, field)?;
    // a particle with a non-finite field (a run that went unstable) is left out of the
    // picture, wall or fluid; so is a fluid particle whose colouring value is not finite
    let clean: Vec<bool> = parts
        .iter()
        .map(|r| r.first_non_finite().is_none())
        .collect();
    warn_non_finite(
        &run.path(&frame.name),
        NonFinite::any_field(&parts),
        "left out of the picture",
    );
    // the fluid particles' vorticity the VORT file gives as NaN or Infinity are left out too
    // (the others are finite: pressure and density are fields, the speed is computed in f64)
    if let (Field::Vorticity, Some(vort)) = (field, run.vorticity_file(&frame.name)) {
        let coloured = (0..run.np).filter(|&i| run.kinds[i] == KIND_FLUID && clean[i]);
        let values = coloured.map(|i| (i + 1, values[i]));
        warn_non_finite_values(&vort, "vorticity", values, "left out of the picture");
    }
    let dx = run.indat.dx.abs().max(run.indat.dz.abs());
    let wall = |i: usize| run.kinds[i] != KIND_FLUID && clean[i];
    // lost particles (parked outside the tank by the solver) are neither drawn nor framed
    let walls = WallBox::of(
        (0..run.np)
            .filter(|&i| wall(i))
            .map(|i| [parts[i].x, parts[i].z]),
    );
    let shown = |i: usize| walls.is_none_or(|b| b.holds([parts[i].x, parts[i].z], dx));
    let fluid =
        |i: usize| run.kinds[i] == KIND_FLUID && clean[i] && values[i].is_finite() && shown(i);
    let framed = |i: usize| wall(i) || fluid(i);
    let Some(xr) = finite_range((0..run.np).filter(|&i| framed(i)).map(|i| parts[i].x)) else {
        bail!("{}: no finite position", run.path(&frame.name).display());
    };
    let zr = finite_range((0..run.np).filter(|&i| framed(i)).map(|i| parts[i].z)).unwrap_or(xr);
    let range = finite_range((0..run.np).filter(|&i| fluid(i)).map(|i| values[i]));
    let (vmin, vmax) = colour_range(field, range);
    let diverging = DerivedColorMap::new(&[
        RGBColor(59, 76, 192),
        RGBColor(221, 221, 221),
        RGBColor(180, 4, 38),
    ]);
    let colour = |v: f64| -> RGBColor {
        if !v.is_finite() {
            return RGBColor(0, 0, 0);
        }
        let v = v.clamp(vmin, vmax);
        match field {
            Field::Vorticity => diverging.get_color_normalized(v, vmin, vmax),
            _ => ViridisRGB::get_color_normalized(v, vmin, vmax),
        }
    };
    let title = format!(
        "{}   t = {} s   fluid coloured by {}",
        frame.name,
        time_text(frame.time),
        field.key()
    );
    write_png(out, size, &title, |body| {
        let (w, _) = body.dim_in_pixel();
        let (main, bar) = body.split_horizontally(w.saturating_sub(150));
        let (key, main) = main.split_vertically(LEGEND_H);
        let pad = 0.02 * (xr.1 - xr.0).max(zr.1 - zr.0) + dx;
        let (xr, zr) = ((xr.0 - pad, xr.1 + pad), (zr.0 - pad, zr.1 + pad));
        let build = |xr: (f64, f64), zr: (f64, f64)| {
            ChartBuilder::on(&main)
                .margin(15)
                .x_label_area_size(55)
                .y_label_area_size(80)
                .build_cartesian_2d(xr.0..xr.1, zr.0..zr.1)
                .map_err(plot_err)
        };
        // equal aspect: one metre is as many pixels across as up
        let (pw, ph) = build(xr, zr)?.plotting_area().dim_in_pixel();
        let scale = ((xr.1 - xr.0) / pw.max(1) as f64).max((zr.1 - zr.0) / ph.max(1) as f64);
        let grow = |r: (f64, f64), px: u32| {
            let c = 0.5 * (r.0 + r.1);
            let half = 0.5 * scale * px as f64;
            (c - half, c + half)
        };
        let (xr, zr) = (grow(xr, pw), grow(zr, ph));
        let mut chart = build(xr, zr)?;
        let (xspan, zspan) = (xr.1 - xr.0, zr.1 - zr.0);
        let xfmt = move |v: &f64| tick_label(*v, xspan);
        let zfmt = move |v: &f64| tick_label(*v, zspan);
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("z (m)")
            .x_label_formatter(&xfmt)
            .y_label_formatter(&zfmt)
            .label_style((FONT, 17))
            .axis_desc_style((FONT, 20))
            .light_line_style(RGBColor(240, 240, 240))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(plot_err)?;
        let radius = ((0.5 * dx / scale).round() as i32).clamp(1, 10);
        let at = |i: usize| (parts[i].x, parts[i].z);
        chart
            .draw_series(
                (0..run.np)
                    .filter(|&i| fluid(i))
                    .map(|i| Circle::new(at(i), radius, colour(values[i]).filled())),
            )
            .map_err(plot_err)?;
        let fluid_label = format!("fluid (coloured by {})", field.key());
        let mut keys = vec![(colour(0.5 * (vmin + vmax)), fluid_label.as_str())];
        for (kind, c, label) in [
            (KIND_FIXED, FIXED_COLOUR, "fixed boundary"),
            (KIND_MOVING, MOVING_COLOUR, "moving boundary"),
            (KIND_FLOATING, FLOATING_COLOUR, "floating body"),
        ] {
            if !run.kinds.contains(&kind) {
                continue;
            }
            chart
                .draw_series(
                    (0..run.np)
                        .filter(|&i| run.kinds[i] == kind && clean[i])
                        .map(|i| Circle::new(at(i), radius, c.filled())),
                )
                .map_err(plot_err)?;
            keys.push((c, label));
        }
        legend_strip(&key, 15 + 80, &keys)?;
        colour_bar(&bar, field, (vmin, vmax), &colour)
    })
}

/// Height of the legend strip above a frame's plot.
const LEGEND_H: u32 = 34;

/// The legend of a frame, one row above the plot (never over a particle): a dot and a label
/// per kind of particle drawn, from `x0` pixels.
fn legend_strip(
    area: &DrawingArea<BitMapBackend, Shift>,
    x0: i32,
    keys: &[(RGBColor, &str)],
) -> anyhow::Result<()> {
    let style = TextStyle::from((FONT, 17).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    let y = LEGEND_H as i32 / 2;
    let mut x = x0;
    for (c, label) in keys {
        area.draw(&Circle::new((x + 7, y), 7, c.filled()))
            .map_err(plot_err)?;
        area.draw(&Text::new(label.to_string(), (x + 20, y), style.clone()))
            .map_err(plot_err)?;
        let (w, _) = area.estimate_text_size(label, &style).map_err(plot_err)?;
        x += 20 + w as i32 + 30;
    }
    Ok(())
}

/// The colour bar at the right of a frame, over the same height as the plot.
fn colour_bar(
    area: &DrawingArea<BitMapBackend, Shift>,
    field: Field,
    (vmin, vmax): (f64, f64),
    colour: &dyn Fn(f64) -> RGBColor,
) -> anyhow::Result<()> {
    let mut bar = ChartBuilder::on(area)
        .margin_top(15 + LEGEND_H)
        .margin_bottom(15 + 55)
        .margin_left(10)
        .margin_right(5)
        .set_label_area_size(LabelAreaPosition::Right, 85)
        .build_cartesian_2d(0.0..1.0, vmin..vmax)
        .map_err(plot_err)?;
    let span = vmax - vmin;
    let fmt = move |v: &f64| tick_label(*v, span);
    bar.configure_mesh()
        .disable_x_mesh()
        .disable_y_mesh()
        .disable_x_axis()
        .y_desc(field.label())
        .y_label_formatter(&fmt)
        .y_labels(8)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 19))
        .draw()
        .map_err(plot_err)?;
    const STEPS: usize = 256;
    bar.draw_series((0..STEPS).map(|k| {
        let a = vmin + span * k as f64 / STEPS as f64;
        let b = vmin + span * (k + 1) as f64 / STEPS as f64;
        Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b)).filled())
    }))
    .map_err(plot_err)?;
    bar.draw_series(std::iter::once(Rectangle::new(
        [(0.0, vmin), (1.0, vmax)],
        BLACK.stroke_width(1),
    )))
    .map_err(plot_err)?;
    Ok(())
}

/// A time for a title: enough digits to tell successive outputs apart.
fn time_text(t: f32) -> String {
    if t == 0.0 {
        "0".to_string()
    } else if t.abs() >= 1.0e-3 {
        format!("{:.4}", t)
    } else {
        format!("{:.3e}", t)
    }
}

/// One line of a series chart.
struct Line {
    label: String,
    colour: RGBColor,
    points: Vec<(f64, f64)>,
}

/// A line chart of `lines` against time in `area`.
fn line_chart(
    area: &DrawingArea<BitMapBackend, Shift>,
    caption: &str,
    y_desc: &str,
    lines: &[Line],
    log_y: bool,
) -> anyhow::Result<()> {
    let pts = || lines.iter().flat_map(|l| l.points.iter());
    let tr = widen(finite_range(pts().map(|p| p.0)).unwrap_or((0.0, 1.0)));
    let yr = finite_range(pts().map(|p| p.1).filter(|&y| !log_y || y > 0.0)).unwrap_or((0.1, 1.0));
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(caption, (FONT, 22))
        .margin(15)
        .margin_right(35)
        .x_label_area_size(55)
        .y_label_area_size(105);
    let tspan = tr.1 - tr.0;
    let tfmt = move |v: &f64| tick_label(*v, tspan);
    // the plot's size inside the margins, the caption and the label areas set above
    let (aw, ah) = area.dim_in_pixel();
    let plot = ((aw as f64 - 155.0).max(1.0), (ah as f64 - 115.0).max(1.0));
    if log_y {
        let (a, b) = if yr.1 > yr.0 {
            yr
        } else {
            (yr.0 / 2.0, yr.1 * 2.0)
        };
        let (a, b) = (a.ln() - 0.4, b.ln() + 0.4);
        let b = headroom(lines, tr, (a, b), plot, |y| (y > 0.0).then(|| y.ln()));
        let yr = (a.exp(), b.exp());
        let mut c = builder
            .build_cartesian_2d(tr.0..tr.1, (yr.0..yr.1).log_scale())
            .map_err(plot_err)?;
        let yfmt = |v: &f64| format!("{v:.0e}");
        draw_time_series(&mut c, lines, y_desc, (&tfmt, &yfmt), |p| p.1 > 0.0)?;
    } else {
        let yr = widen(yr);
        let pad = 0.05 * (yr.1 - yr.0);
        let yr = (yr.0 - pad, yr.1 + pad);
        let yr = (yr.0, headroom(lines, tr, yr, plot, Some));
        let mut c = builder
            .build_cartesian_2d(tr.0..tr.1, yr.0..yr.1)
            .map_err(plot_err)?;
        let yspan = yr.1 - yr.0;
        let yfmt = move |v: &f64| tick_label(*v, yspan);
        draw_time_series(&mut c, lines, y_desc, (&tfmt, &yfmt), |_| true)?;
    }
    Ok(())
}

/// The legend's box at 16 px (a 24 px key, about 9 px a character, padding), in pixels.
fn legend_box(lines: &[Line]) -> (f64, f64) {
    let chars = lines
        .iter()
        .map(|l| l.label.chars().count())
        .max()
        .unwrap_or(0);
    (60.0 + 9.0 * chars as f64, 12.0 + 21.0 * lines.len() as f64)
}

/// Points along a line for the legend's tests: 16 on every segment and the last point (a
/// line of one point is that point).
fn along(pts: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + '_ {
    let segments = pts.windows(2).flat_map(|s| {
        (0..16).map(move |k| {
            let f = k as f64 / 16.0;
            (
                s[0].0 + f * (s[1].0 - s[0].0),
                s[0].1 + f * (s[1].1 - s[0].1),
            )
        })
    });
    segments.chain(pts.last().copied())
}

/// How many points of the lines (sampled by [`along`], placed by `at`, `None` for one the
/// plot leaves out) fall in each of four boxes of size `size` at the corners `boxes` (upper
/// right, upper left, lower right, lower left), in the coordinates of `at`.
fn corner_hits(
    lines: &[Line],
    at: impl Fn(&(f64, f64)) -> Option<(f64, f64)>,
    boxes: [(f64, f64); 4],
    (w, h): (f64, f64),
) -> [usize; 4] {
    let mut hits = [0usize; 4];
    for l in lines {
        let pts: Vec<(f64, f64)> = l.points.iter().filter_map(&at).collect();
        for (x, y) in along(&pts) {
            for (n, &(x0, y0)) in boxes.iter().enumerate() {
                hits[n] += (x >= x0 && x <= x0 + w && y >= y0 && y <= y0 + h) as usize;
            }
        }
    }
    hits
}

/// The top of the value axis (`yr` in the axis's own scale, `scale` mapping a value into it,
/// `None` for a value it cannot show): `yr.1` when a corner of the plot (`plot`, pixels) is
/// free of the lines for the legend's box (and 10 px more), else raised until the upper
/// corners are.
fn headroom(
    lines: &[Line],
    tr: (f64, f64),
    yr: (f64, f64),
    plot: (f64, f64),
    scale: impl Fn(f64) -> Option<f64>,
) -> f64 {
    let (w, h) = legend_box(lines);
    let (fw, fh) = ((w / plot.0).min(1.0), ((h + 10.0) / plot.1).min(1.0));
    let boxes = [
        (1.0 - fw, 1.0 - fh),
        (0.0, 1.0 - fh),
        (1.0 - fw, 0.0),
        (0.0, 0.0),
    ];
    // in fractions of the plot, the value axis upwards
    let at = |&(t, y): &(f64, f64)| {
        Some((
            (t - tr.0) / (tr.1 - tr.0),
            (scale(y)? - yr.0) / (yr.1 - yr.0),
        ))
    };
    if corner_hits(lines, at, boxes, (fw, fh)).contains(&0) {
        return yr.1;
    }
    // the lines below 1 - fh of the raised axis: the upper corners hold only the legend (a
    // plot less than twice as high as the box raised by 2.5 at the most, the box then over
    // the lines' top)
    yr.0 + (yr.1 - yr.0) / (1.0 - fh.min(0.6))
}

/// A tick-label formatter of a chart axis.
type TickFormat<'f> = &'f dyn Fn(&f64) -> String;

/// The mesh, the series (each with dots when it has 60 points or fewer) and the legend of a
/// chart over time; `keep` filters the points (a log axis drops those not above 0).
fn draw_time_series<'a, X, Y>(
    c: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>,
    lines: &[Line],
    y_desc: &str,
    fmt: (TickFormat, TickFormat),
    keep: fn(&(f64, f64)) -> bool,
) -> anyhow::Result<()>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    c.configure_mesh()
        .x_desc("time (s)")
        .y_desc(y_desc)
        .x_label_formatter(fmt.0)
        .y_label_formatter(fmt.1)
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 19))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(plot_err)?;
    for l in lines {
        let pts: Vec<(f64, f64)> = l.points.iter().copied().filter(keep).collect();
        let colour = l.colour;
        c.draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
            .map_err(plot_err)?
            .label(&l.label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2))
            });
        if pts.len() <= 60 {
            c.draw_series(pts.iter().map(|&p| Circle::new(p, 3, colour.filled())))
                .map_err(plot_err)?;
        }
    }
    let corner = legend_corner(c, lines, keep);
    legend(c, corner)
}

/// The corner of the plot where the legend box covers the fewest points of the lines (sampled
/// by [`along`], in pixels), upper right first when several are as good.
fn legend_corner<'a, X, Y>(
    c: &ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>,
    lines: &[Line],
    keep: fn(&(f64, f64)) -> bool,
) -> SeriesLabelPosition
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (xs, ys) = c.plotting_area().get_pixel_range();
    let (w, h) = legend_box(lines);
    let (x0, x1, y0, y1) = (
        f64::from(xs.start),
        f64::from(xs.end) - w,
        f64::from(ys.start),
        f64::from(ys.end) - h,
    );
    // in pixels, downwards
    let at = |p: &(f64, f64)| {
        keep(p).then(|| {
            let (px, py) = c.backend_coord(p);
            (f64::from(px), f64::from(py))
        })
    };
    let hits = corner_hits(lines, at, [(x1, y0), (x0, y0), (x1, y1), (x0, y1)], (w, h));
    let best = (0..4).min_by_key(|&n| (hits[n], n)).unwrap_or(0);
    [
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::LowerLeft,
    ]
    .into_iter()
    .nth(best)
    .unwrap_or(SeriesLabelPosition::UpperRight)
}

fn legend<'a, X, Y>(
    c: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>,
    corner: SeriesLabelPosition,
) -> anyhow::Result<()>
where
    X: plotters::coord::ranged1d::Ranged,
    Y: plotters::coord::ranged1d::Ranged,
{
    c.configure_series_labels()
        .position(corner)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FONT, 16))
        .draw()
        .map_err(plot_err)
}

/// The ENERGY records (`time, Ek, Ep, TE` of the fluid, then of the boundary).
fn energy_rows(path: &Path) -> anyhow::Result<Vec<[f64; 7]>> {
    let text = legacy_format::read_text(path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let mut rows = Vec::new();
    for (n, l) in text.lines().enumerate() {
        if l.trim().is_empty() {
            continue;
        }
        let mut r = [0.0f64; 7];
        for (k, v) in r.iter_mut().enumerate() {
            let f = l.get(16 * k..(16 * k + 16).min(l.len())).unwrap_or("");
            // gfortran's NaN and Infinity (a run that went unstable) are read as such
            *v = f64::parse_field_or_non_finite(f.trim()).ok_or_else(|| {
                anyhow!(
                    "{}:{}: 7 reals (7E16.8), field {} is {:?}",
                    path.display(),
                    n + 1,
                    k + 1,
                    f
                )
            })?;
        }
        rows.push((n + 1, r));
    }
    if rows.is_empty() {
        bail!("{}: no ENERGY record", path.display());
    }
    // the records with a non-finite value are left out, with a word (as DT's lines are)
    let rows = finite_rows(path, rows, "record");
    if rows.is_empty() {
        bail!(
            "{}: a record without NaN or Infinity, found none",
            path.display()
        );
    }
    Ok(rows)
}

/// The rows (line number, values) of a series file without those holding NaN or Infinity (a
/// run that went unstable writes them), with one warning naming the first such line and how
/// many `what`s were left out.
fn finite_rows<T: Copy + Into<f64>, const N: usize>(
    file: &Path,
    rows: Vec<(usize, [T; N])>,
    what: &str,
) -> Vec<[T; N]> {
    let finite = |r: &[T; N]| r.iter().all(|&v| v.into().is_finite());
    let bad: Vec<usize> = rows
        .iter()
        .filter(|(_, r)| !finite(r))
        .map(|(n, _)| *n)
        .collect();
    if let Some(n) = bad.first() {
        eprintln!(
            "sphysics: warning: {}:{n}: {} {what}(s) with a non-finite value (the first here): left out of the picture",
            file.display(),
            bad.len()
        );
    }
    rows.into_iter()
        .map(|(_, r)| r)
        .filter(|r| finite(r))
        .collect()
}

/// ENERGY as a PNG: above, the kinetic, potential and total energy of the fluid; below, their
/// change since the first record.
pub fn energy_png(dir: &Path, size: Size, out: &Path) -> anyhow::Result<()> {
    let rows = energy_rows(&dir.join("ENERGY"))?;
    let thermal = rows.iter().any(|r| r[3] != 0.0);
    let total_label = if thermal {
        "total (kinetic + potential + thermal)"
    } else {
        "total (kinetic + potential)"
    };
    let series = |f: &dyn Fn(&[f64; 7]) -> f64| -> Vec<(f64, f64)> {
        rows.iter().map(|r| (r[0], f(r))).collect()
    };
    let total = |r: &[f64; 7]| r[1] + r[2] + r[3];
    let first = rows[0];
    let mut absolute = vec![
        Line {
            label: "kinetic".into(),
            colour: RGBColor(200, 40, 40),
            points: series(&|r| r[1]),
        },
        Line {
            label: "potential (z = 0 datum)".into(),
            colour: RGBColor(30, 90, 200),
            points: series(&|r| r[2]),
        },
        Line {
            label: total_label.into(),
            colour: BLACK,
            points: series(&total),
        },
    ];
    let mut change = vec![
        Line {
            label: "kinetic".into(),
            colour: RGBColor(200, 40, 40),
            points: series(&|r| r[1] - first[1]),
        },
        Line {
            label: "potential".into(),
            colour: RGBColor(30, 90, 200),
            points: series(&|r| r[2] - first[2]),
        },
        Line {
            label: "total".into(),
            colour: BLACK,
            points: series(&|r| total(r) - total(&first)),
        },
    ];
    if thermal {
        let th = Line {
            label: "thermal".into(),
            colour: RGBColor(230, 140, 0),
            points: series(&|r| r[3]),
        };
        absolute.insert(2, th);
        change.insert(
            2,
            Line {
                label: "thermal".into(),
                colour: RGBColor(230, 140, 0),
                points: series(&|r| r[3] - first[3]),
            },
        );
    }
    let title = "ENERGY: the fluid particles, per metre of width";
    write_png(out, size, title, |body| {
        let panels = body.split_evenly((2, 1));
        line_chart(&panels[0], "energy", "energy (J/m)", &absolute, false)?;
        line_chart(
            &panels[1],
            "change since the first record",
            "energy change (J/m)",
            &change,
            false,
        )
    })
}

/// DT as a PNG: the time step the run chose and the two bounds it came from, log scale.
pub fn dt_png(dir: &Path, size: Size, out: &Path) -> anyhow::Result<()> {
    let p = dir.join("DT");
    let text =
        legacy_format::read_text(&p).with_context(|| format!("{}: cannot read", p.display()))?;
    let rows = legacy_format::runfiles::dt_rows_checked(&p.display().to_string(), &text)?;
    // a run that went unstable writes NaN: those lines are left out, with a word
    let rows = finite_rows(&p, rows, "line");
    if rows.is_empty() {
        bail!(
            "{}: no line `time dt_1 dt_2 dt_new` (the run writes one per output)",
            p.display()
        );
    }
    let series =
        |k: usize| -> Vec<(f64, f64)> { rows.iter().map(|r| (r[0] as f64, r[k] as f64)).collect() };
    let lines = [
        Line {
            label: "dt_new: the next step (CFL number × the smaller bound)".into(),
            colour: BLACK,
            points: series(3),
        },
        Line {
            label: "dt_1: force bound, sqrt(h / |a|)".into(),
            colour: RGBColor(200, 40, 40),
            points: series(1),
        },
        Line {
            label: "dt_2: sound-speed and viscous bound".into(),
            colour: RGBColor(30, 90, 200),
            points: series(2),
        },
    ];
    if !lines.iter().any(|l| l.points.iter().any(|p| p.1 > 0.0)) {
        bail!("{}: no positive time step to plot", p.display());
    }
    let title = "DT: the variable time step, at each output";
    write_png(out, size, title, |body| {
        line_chart(body, "", "time step (s)", &lines, true)
    })
}

/// The file name of a frame's picture.
pub fn frame_file_name(frame: &Frame, field: Field) -> String {
    format!("{}_{}.png", frame.name, field.key())
}

/// The default folder of the pictures: `plots/` in the run's folder.
pub fn default_folder(dir: &Path) -> PathBuf {
    dir.join("plots")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axis_is_raised_only_when_every_corner_holds_a_line() {
        let line = |label: &str, points: Vec<(f64, f64)>| Line {
            label: label.into(),
            colour: BLACK,
            points,
        };
        let (tr, yr, plot) = ((0.0, 1.0), (0.0, 1.0), (1000.0, 500.0));
        // a line from the lower left to the upper right leaves two corners free
        let diag = [line("a", vec![(0.0, 0.0), (1.0, 1.0)])];
        assert_eq!(headroom(&diag, tr, yr, plot, Some), 1.0);
        // near the top and near the bottom, all the way across: raised, the lines now below
        // the legend's box at the top
        let both = [
            line("top", vec![(0.0, 0.98), (1.0, 0.98)]),
            line("bottom", vec![(0.0, 0.02), (1.0, 0.02)]),
        ];
        let top = headroom(&both, tr, yr, plot, Some);
        let (_, h) = legend_box(&both);
        assert!(
            top > 1.0 && 0.98 / top <= 1.0 - (h + 10.0) / plot.1 + 1e-12,
            "{top}"
        );
        // a log axis: the scale maps the values first, and non-positive ones are left out
        let ln = |y: f64| (y > 0.0).then(|| y.ln());
        let flat = [line("a", vec![(0.0, -1.0), (0.5, 1.0), (1.0, 1.0)])];
        assert_eq!(headroom(&flat, tr, (-1.0, 1.0), plot, ln), 1.0);
        // lines of one point each, one in every corner: raised
        let dots: Vec<Line> = [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0)]
            .into_iter()
            .map(|p| line("dot", vec![p]))
            .collect();
        assert!(headroom(&dots, tr, yr, plot, Some) > 1.0);
    }

    #[test]
    fn ticks() {
        assert_eq!(tick_label(0.25, 1.0), "0.25");
        assert_eq!(tick_label(0.5, 1.0), "0.5");
        assert_eq!(tick_label(1200.0, 3000.0), "1200");
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(2.0e-4, 1.0e-4), "2.00e-4");
    }

    #[test]
    fn ranges() {
        assert_eq!(
            finite_range([1.0, f64::NAN, -2.0].into_iter()),
            Some((-2.0, 1.0))
        );
        assert_eq!(widen((0.0, 0.0)), (-1.0, 1.0));
        assert_eq!(colour_range(Field::Speed, Some((0.0, 0.0))), (0.0, 1.0));
        assert_eq!(colour_range(Field::Speed, Some((0.5, 2.0))), (0.5, 2.0));
        assert_eq!(
            colour_range(Field::Vorticity, Some((-1.0, 3.0))),
            (-3.0, 3.0)
        );
        assert_eq!(colour_range(Field::Pressure, Some((0.0, 0.0))), (-1.0, 1.0));
        assert_eq!(colour_range(Field::Density, None), (0.0, 1.0));
    }
}
