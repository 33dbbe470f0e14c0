//! `sphysics surface`, `sphysics front`, `sphysics compare`: thin wrappers of
//! `sphysics::analysis` (the methods are described there and in docs/analysis.md).

use anyhow::{bail, Context, Result};
use sphysics::analysis::{compare, front, surface, table};
use std::path::{Path, PathBuf};

pub const SURFACE_ABOUT: &str =
    "Free-surface profile h(x) at every output time of a run (CSV time,x,h)";
pub const SURFACE_LONG: &str = "\
Free-surface profile h(x) at every output time of a run folder (IPART at time 0, then PART_k at
trec_ini + k*out, then EPART at tmax once the run has reached it; read with INDAT's np, nb, dx
and output times). CSV header `time,x,h`
(s, m, m), one line per bin and time, on stdout or into --out.

Method: bins of width --bin (default: the particle spacing dx) centred on the multiples of the
width, from the left-most to the right-most wall particle. A fluid particle counts as water
when at least --min-neighbours other fluid particles lie within --link (default 1.5 dx), so lone
droplets are ignored. h is the z of the highest water particle in the bin (its centre, in the
deck's coordinates: the depth in a tank whose floor is at z = 0); a bin without water has h = 0.";

pub const FRONT_ABOUT: &str =
    "Surge front and water height at the left wall at every output time (CSV time,front,height)";
pub const FRONT_LONG: &str = "\
Surge front and water height at the left wall at every output time of a run folder (IPART,
PART_k, then EPART at tmax once the run has reached it, as for `sphysics surface`). CSV header
`time,front,height` (s, m, m), on stdout or into --out.

front: the largest x of the body of water, the largest set of fluid particles connected by
links shorter than --link (default 1.5 dx); --any-particle takes the largest x of any fluid
particle instead. height: the highest particle of that body less than dx from its left-most
particle (the water at the left wall).

--scale a (the initial column width) makes every column non-dimensional and changes the header
to `T,Z,H`: T = t*sqrt(2g/a), Z = front/a, H = height/a (g = 9.81 m/s^2), as in the Martin &
Moyce (1952) and Koshizuka & Oka (1996) tables, which `sphysics compare` then reads directly.";

pub const COMPARE_ABOUT: &str =
    "Errors of a surface or front CSV against a reference (CSV time,n,rmse,error_norm)";
pub const COMPARE_LONG: &str = "\
Errors of RESULT against REFERENCE, both CSV files; lines starting with # are comments.

Two `surface` files (time,x,h): for every time both hold, the result is interpolated linearly at
the reference's x; CSV `time,n,rmse,error_norm` with dh = h_result - h_reference,
rmse = sqrt(sum dh^2 / n) and error_norm = sqrt(sum dh^2) / n.

Two `front` files (time,front or, non-dimensional, T,Z as in the validation tables): at every
reference time inside the result's times, the result front interpolated linearly in time; CSV
`time,result,reference,rel_error`, rel_error = (result - reference) / reference.

The CSV ends with `#` lines: the pooled errors (rmse over all points; rms of rel_error). With
--shift-time the result is also read at reference time + s, and the best shift s (within half the
reference's time span, or --max-shift, which implies --shift-time) is reported with its error; the
rows then use it.
With --out, the summary lines are also printed on stdout.";

/// Options of `sphysics surface`.
#[derive(clap::Args)]
pub struct SurfaceArgs {
    /// Run folder (INDAT, IPART, PART_nnnn)
    dir: PathBuf,
    /// Write the CSV here instead of stdout
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Bin width in m [default: the particle spacing dx]
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    bin: Option<f64>,
    /// Neighbour radius in m [default: 1.5 dx]
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    link: Option<f64>,
    /// Fewest fluid neighbours within --link for a particle to count as water
    #[arg(long, value_name = "N", default_value_t = 2)]
    min_neighbours: usize,
}

/// Options of `sphysics front`.
#[derive(clap::Args)]
pub struct FrontArgs {
    /// Run folder (INDAT, IPART, PART_nnnn)
    dir: PathBuf,
    /// Write the CSV here instead of stdout
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Non-dimensional output with the column width a in m (header T,Z,H)
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    scale: Option<f64>,
    /// The front is the largest x of any fluid particle, connected or not
    #[arg(long)]
    any_particle: bool,
    /// Link radius of the connected fluid in m [default: 1.5 dx]
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    link: Option<f64>,
}

/// Options of `sphysics compare`.
#[derive(clap::Args)]
pub struct CompareArgs {
    /// The result: a `surface` or `front` CSV
    result: PathBuf,
    /// The reference: a CSV of the same kind (front: time,front or T,Z)
    reference: PathBuf,
    /// Write the CSV here instead of stdout
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Also find the time shift that minimises the error
    #[arg(long)]
    shift_time: bool,
    /// Largest time shift tried (implies --shift-time) [default: half the reference's time span]
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    max_shift: Option<f64>,
}

/// `v`, refused unless it is left out or a positive length.
fn positive(name: &str, v: Option<f64>) -> Result<Option<f64>> {
    match v {
        Some(x) if !(x > 0.0 && x.is_finite()) => {
            bail!(
                "{name} expects a positive length, found {}",
                table::short(x)
            )
        }
        _ => Ok(v),
    }
}

/// `sphysics surface DIR`.
pub fn surface(a: &SurfaceArgs) -> Result<()> {
    if let Some(o) = &a.out {
        let inputs = sphysics::analysis::run::RunDir::input_files(&a.dir);
        table::ensure_not_input(o, inputs.iter().map(|p| p.as_path()))?;
    }
    let opts = surface::SurfaceOptions {
        bin: positive("--bin", a.bin)?,
        link: positive("--link", a.link)?,
        min_neighbours: a.min_neighbours,
    };
    let p = surface::profiles(&a.dir, &opts)?;
    table::emit(a.out.as_deref(), &surface::to_csv(&p))
}

/// `sphysics front DIR`.
pub fn front(a: &FrontArgs) -> Result<()> {
    if let Some(o) = &a.out {
        let inputs = sphysics::analysis::run::RunDir::input_files(&a.dir);
        table::ensure_not_input(o, inputs.iter().map(|p| p.as_path()))?;
    }
    let opts = front::FrontOptions {
        scale: positive("--scale", a.scale)?,
        any_particle: a.any_particle,
        link: positive("--link", a.link)?,
    };
    let rows = front::fronts(&a.dir, &opts)?;
    table::emit(a.out.as_deref(), &front::to_csv(&rows, a.scale.is_some()))
}

fn is_surface(t: &table::Table) -> bool {
    t.column(&["x"]).is_some() && t.column(&["h"]).is_some()
}

/// `sphysics compare RESULT REFERENCE`.
pub fn compare(a: &CompareArgs) -> Result<()> {
    if let Some(m) = a.max_shift {
        if !(m >= 0.0 && m.is_finite()) {
            bail!("--max-shift expects a time >= 0, found {}", table::short(m));
        }
    }
    if let Some(o) = &a.out {
        table::ensure_not_input(o, [a.result.as_path(), a.reference.as_path()])?;
    }
    let (res, reference) = (
        table::Table::read(&a.result)?,
        table::Table::read(&a.reference)?,
    );
    let opts = compare::CompareOptions {
        // a largest shift asks for the shift
        shift_time: a.shift_time || a.max_shift.is_some(),
        max_shift: a.max_shift,
        time_tol: None,
    };
    // a surface file against a front file: name the one that is not of the other's kind
    if is_surface(&res) != is_surface(&reference) {
        let (s, o) = if is_surface(&res) {
            (&res, &reference)
        } else {
            (&reference, &res)
        };
        bail!(
            "{}:{}: a surface file (columns time,x,h) to compare with the surface file {}, found header {:?} (compare takes two surface files or two front files)",
            o.file,
            o.header_line,
            s.file,
            o.columns.join(",")
        );
    }
    // what the two files hold together (no time in common, ...) is said of both files
    let both = || format!("{} against {}", a.result.display(), a.reference.display());
    let (csv, summary) = if is_surface(&res) || is_surface(&reference) {
        let (r, e) = (surface::from_table(&res)?, surface::from_table(&reference)?);
        let c = compare::compare_surfaces(&r, &e, &opts).with_context(both)?;
        (compare::surfaces_csv(&c), compare::surfaces_summary(&c))
    } else {
        let (r, e) = (front::from_table(&res)?, front::from_table(&reference)?);
        let c = compare::compare_fronts(&r, &e, &opts).with_context(both)?;
        (compare::fronts_csv(&c), compare::fronts_summary(&c))
    };
    table::emit(a.out.as_deref(), &csv)?;
    if a.out.is_some() {
        print_summary(&summary);
    }
    Ok(())
}

fn print_summary(s: &str) {
    let _ = table::emit(None::<&Path>, s);
}
