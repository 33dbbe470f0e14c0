//! One validation of a case, run before any file is written: by `gen` and `case` on the deck
//! (with the deck's line numbers), and by `run` on INDAT's values (with INDAT's line numbers).
//!
//! The rules are plain functions over values ([`cfl_number`], [`filter_interval`],
//! [`time_step`], [`smoothing`], [`spacing`], [`output_times`], [`sound_speed`],
//! [`output_interval`], [`placement`]), so that any
//! typed configuration can call them. Each says what it expected when the value is refused;
//! [`deck`] and [`indat`] put the file, the line and the prompt in front.
//!
//! What SPHysics does with the refused values: a CFL number of 0 makes every variable time
//! step 0, a filter interval of 0 or less divides by zero (`mod(itime, ndt_FilterPerform)`), a
//! fixed time step of 0 never advances time, an `h` of 0 divides by zero in every kernel, a
//! spacing of 0 or less fills no lattice (or an endless one), a still water depth or sound
//! speed coefficient of 0 leaves no speed of sound, the ideal-gas equation of state leaves
//! B = 0 and infinite densities in IPART ([`ideal_gas`]), and fluid placed wholly outside the
//! container falls out of it at the first steps.

use legacy_format::deck::{
    BoundaryKind, BoxFluid, Case, DeckLines, DensityFilter, EquationOfState, FillRegion, Geometry,
    RiemannSolver,
};
use legacy_format::indat::Indat;
use legacy_format::FormatError;

/// A refused value: what was expected (the prompt's name is added by the caller).
pub type Refusal = String;

/// `CFL_number`: must be a number > 0.
pub fn cfl_number(v: f32) -> Result<(), Refusal> {
    positive(
        v as f64,
        "a Courant number > 0 (0 makes every variable time step 0)",
    )
}

/// `ndt_FilterPerform`: with a density filter, a step interval of 1 or more.
pub fn filter_interval(filter_on: bool, n: i32) -> Result<(), Refusal> {
    if filter_on && n < 1 {
        return Err("an interval of 1 or more steps with a density filter".into());
    }
    Ok(())
}

/// `dt` with `i_var_dt`: a fixed step must be > 0 (time would never advance); a variable
/// step's first value must not be negative.
pub fn time_step(dt: f32, ivar_dt: i32) -> Result<(), Refusal> {
    if ivar_dt == 0 {
        return positive(
            dt as f64,
            "a fixed time step > 0 (time would never advance)",
        );
    }
    if !(dt.is_finite() && dt >= 0.0) {
        return Err("a first time step of 0 or more".into());
    }
    Ok(())
}

/// The smoothing length `h` (or its coefficient in the deck): > 0.
pub fn smoothing(v: f32) -> Result<(), Refusal> {
    positive(
        v as f64,
        "a value > 0 (h = 0 divides by zero in every kernel)",
    )
}

/// The particle spacing `dx`, `dz`: both > 0.
pub fn spacing(dx: f64, dz: f64) -> Result<(), Refusal> {
    positive(dx, "a spacing dx > 0")?;
    positive(dz, "a spacing dz > 0")
}

/// The container size `vlx`, `vlz`: both 0 or more.
pub fn container_size(vlx: f32, vlz: f32) -> Result<(), Refusal> {
    if !(vlx.is_finite() && vlz.is_finite() && vlx >= 0.0 && vlz >= 0.0) {
        return Err("2 sizes of 0 or more".into());
    }
    Ok(())
}

/// The beach slope `beta` in degrees: 0 or more and below 90. SPHysics takes its tangent, so
/// any other angle (1000000 degrees is 280) tilts the bed down or upright and fills the
/// tank below the bed, hundreds of thousands of particles that fall through the floor.
pub fn beach_slope(beta_deg: f32) -> Result<(), Refusal> {
    if !(beta_deg.is_finite() && (0.0..90.0).contains(&beta_deg)) {
        return Err("a slope of 0 or more and below 90 degrees".into());
    }
    Ok(())
}

/// `tmax` and `out`: finite numbers (INDAT edited by hand can hold NaN; a deck's reals are
/// finite by its grammar). Any finite pair runs as SPHysics runs it: an end time below the
/// interval writes no PART file, an interval of 0 or less one at every step, both warned about
/// by [`output_interval`].
pub fn output_times(tmax: f32, out: f32) -> Result<(), Refusal> {
    if !tmax.is_finite() {
        return Err("a finite end time tmax".into());
    }
    if !out.is_finite() {
        return Err("a finite output interval out".into());
    }
    Ok(())
}

/// `h_SWL` and `coef` of the Tait and Morris equations of state: both > 0. The speed of sound
/// is coef·sqrt(g·h_SWL): a depth of 0 makes it 0 (no pressure at all), a negative one NaN, and
/// a coefficient of 0 divides by zero in the generator's densities (infinite in IPART).
pub fn sound_speed(h_swl: f32, coef: f32) -> Result<(), (bool, Refusal)> {
    let why = "(the speed of sound coef*sqrt(g*h_SWL) must be > 0)";
    positive(h_swl as f64, &format!("a still water depth > 0 {why}")).map_err(|w| (true, w))?;
    positive(coef as f64, &format!("a coefficient > 0 {why}")).map_err(|w| (false, w))
}

/// The ideal-gas equation of state (`i_EoS` = 2) in a deck: SPHYSICSgen_2D reads TE0 in place
/// of the sound speed coefficient and never sets B, so B stays 0 and the hydrostatic density it
/// gives every fluid particle, rho0·(1 + rho0·g·(Zref − z)/B)^(1/γ), divides by zero: IPART
/// holds infinite and NaN densities, pressures and masses, and SPHYSICS_2D, given them, stops
/// at its first step with NaN positions. No deck avoids it (every fill region goes through that
/// density), so the deck is refused. `run` still runs the ideal gas on an INDAT and IPART made
/// otherwise with finite values, as SPHYSICS_2D does.
pub fn ideal_gas() -> Refusal {
    "1 (Tait) or 3 (Morris): with 2, the ideal gas, SPHysics' generator leaves B = 0 and writes the infinite hydrostatic densities that divide by it into IPART (SPHYSICS_2D then stops at its first step with NaN positions)".to_string()
}

/// `tmax`, `out`: a warning when every step writes a PART file (out <= 0: SPHysics writes one at
/// the first step at or after each multiple of `out`), or when none is written (tmax < out).
pub fn output_interval(tmax: f32, out: f32) -> Option<String> {
    if out <= 0.0 {
        return Some(format!(
            "the output interval out = {out} is not above 0: the run writes a PART file at every step, as SPHysics does"
        ));
    }
    (tmax < out).then(|| {
        format!(
            "tmax = {tmax} is less than the output interval out = {out}: the run writes no PART file, only EPART"
        )
    })
}

/// `iRiemannSolver` with `IBC`: the non-conservative solver (2) with Dalrymple's boundaries (2)
/// has no effect. SPHYSICSgen_2D's makefile then links celij_BC_Dalrymple_2D and
/// self_BC_Dalrymple_2D (or their floating-body versions), which never call the Riemann solver,
/// and the non-conservative formulation changes nothing else: the run is the plain run.
pub fn inert_riemann(i_riemann_solver: i32, ibc: i32) -> Option<String> {
    (i_riemann_solver == 2 && ibc == 2).then(|| {
        "the non-conservative Riemann solver (iRiemannSolver = 2) has no effect with Dalrymple's boundaries (IBC = 2): SPHysics links the plain Dalrymple routines, and so does this run".to_string()
    })
}

fn positive(v: f64, what: &str) -> Result<(), Refusal> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(what.to_string())
    }
}

/// Where a block of fluid lies in the container `[0, vlx] × [0, vlz]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    Inside,
    /// partly beyond the walls (SPHysics decks do this on purpose: a wall cuts the fluid)
    Cut,
    /// wholly left or right of the container, or below its floor
    Outside,
}

/// The placement of the fluid block `x0..x1 × z0..z1` in `[0, vlx] × [0, vlz]`. Above the
/// walls' top is not outside (a drop may start there).
pub fn placement(x0: f64, x1: f64, z0: f64, z1: f64, vlx: f64, vlz: f64) -> Placement {
    // finiteness first: f64::min would drop a NaN corner
    if !(x0.is_finite() && x1.is_finite() && z0.is_finite() && z1.is_finite()) {
        return Placement::Outside;
    }
    let (x0, x1) = (x0.min(x1), x0.max(x1));
    let (z0, z1) = (z0.min(z1), z0.max(z1));
    if x1 < 0.0 || x0 > vlx || z1 < 0.0 {
        Placement::Outside
    } else if x0 < 0.0 || x1 > vlx || z0 < 0.0 || z1 > vlz {
        Placement::Cut
    } else {
        Placement::Inside
    }
}

/// The warnings of a case that passed.
pub type Warnings = Vec<String>;

/// `file:line: "<prompt>" expects <what>, found <value>`.
fn at(lines: &DeckLines, label: &str, nth: usize, what: Refusal, found: String) -> FormatError {
    FormatError::new(
        &lines.file,
        lines.nth(label, nth).unwrap_or(0),
        format!("{label:?} expects {what}"),
        found,
    )
}

/// [`at`] the first line of `label`, as the `map_err` of an answer shown as `found`.
fn refused<'a>(
    lines: &'a DeckLines,
    label: &'a str,
    found: String,
) -> impl FnOnce(Refusal) -> FormatError + 'a {
    move |w| at(lines, label, 0, w, found)
}

fn warn_at(lines: &DeckLines, label: &str, nth: usize, msg: String) -> String {
    match lines.nth(label, nth) {
        Some(n) => format!("{}:{n}: {msg}", lines.file),
        None => format!("{}: {msg}", lines.file),
    }
}

/// Checks a whole deck; `Err` is the first refused answer, `Ok` the warnings.
pub fn deck(case: &Case, lines: &DeckLines) -> Result<Warnings, FormatError> {
    let mut warnings = Vec::new();
    // ndt_FilterPerform is read only when a filter was asked for; a Riemann solver switches
    // the filter off (and the interval is then never used)
    if lines.line("Filter interval ndt_FilterPerform").is_some() {
        filter_interval(
            case.density_filter != DensityFilter::None,
            case.ndt_filter_perform,
        )
        .map_err(refused(
            lines,
            "Filter interval ndt_FilterPerform",
            case.ndt_filter_perform.to_string(),
        ))?;
    }
    let (vlx, vlz, dx, dz, size_label) = match &case.geometry {
        Geometry::Box(b) => (b.vlx, b.vlz, b.dx, b.dz, "Box size vlx,vlz"),
        Geometry::Beach(b) => (b.vlx, b.vlz, b.dx, b.dz, "Tank size vlx,vlz"),
        Geometry::External => (0.0, 0.0, 1.0, 1.0, ""),
    };
    if !size_label.is_empty() {
        container_size(vlx, vlz).map_err(refused(lines, size_label, format!("{vlx}, {vlz}")))?;
        spacing(dx, dz).map_err(refused(lines, "Spacing dx,dz", format!("{dx}, {dz}")))?;
        if let Geometry::Beach(b) = &case.geometry {
            beach_slope(b.beta_deg).map_err(refused(
                lines,
                "Beach slope beta (deg)",
                b.beta_deg.to_string(),
            ))?;
        }
        fluid(case, lines, vlx as f64, vlz as f64, &mut warnings)?;
    }
    let (tmax, out) = (case.times.tmax, case.times.out);
    output_times(tmax, out).map_err(refused(
        lines,
        "End time tmax, output interval out",
        format!("{tmax}, {out}"),
    ))?;
    if let Some(w) = output_interval(tmax, out) {
        warnings.push(warn_at(lines, "End time tmax, output interval out", 0, w));
    }
    if let EquationOfState::IdealGas { .. } = case.eos {
        return Err(at(
            lines,
            "Equation of state",
            0,
            ideal_gas(),
            "2 (the ideal gas)".to_string(),
        ));
    }
    if let EquationOfState::Tait { coef } | EquationOfState::Morris { coef } = case.eos {
        sound_speed(case.h_swl, coef).map_err(|(depth, w)| {
            if depth {
                at(
                    lines,
                    "Still water depth h_SWL",
                    0,
                    w,
                    case.h_swl.to_string(),
                )
            } else {
                at(lines, "Sound speed coefficient", 0, w, coef.to_string())
            }
        })?;
    }
    time_step(case.dt, case.ivar_dt).map_err(refused(
        lines,
        "Time step dt, variable dt",
        format!("{}, {}", case.dt, case.ivar_dt),
    ))?;
    cfl_number(case.cfl_number).map_err(refused(
        lines,
        "CFL number",
        case.cfl_number.to_string(),
    ))?;
    smoothing(case.coefficient).map_err(refused(
        lines,
        "Smoothing length coefficient",
        case.coefficient.to_string(),
    ))?;
    let i_riemann = match case.riemann {
        RiemannSolver::None => 0,
        RiemannSolver::Conservative { .. } => 1,
        RiemannSolver::NonConservative { .. } => 2,
    };
    let ibc = match case.boundary {
        BoundaryKind::Repulsive { .. } => 1,
        BoundaryKind::Dynamic { .. } => 2,
    };
    if let Some(w) = inert_riemann(i_riemann, ibc) {
        warnings.push(warn_at(lines, "Riemann solver", 0, w));
    }
    Ok(warnings)
}

/// The fluid blocks of the deck against the container.
fn fluid(
    case: &Case,
    lines: &DeckLines,
    vlx: f64,
    vlz: f64,
    warnings: &mut Warnings,
) -> Result<(), FormatError> {
    let container = format!("the container x 0 to {vlx}, z 0 to {vlz}");
    let mut blocks: Vec<(&'static str, usize, [f64; 4])> = Vec::new();
    let region = |r: &FillRegion| [r.xx_min, r.xx_max, r.zz_min, r.zz_max];
    match &case.geometry {
        Geometry::Box(b) => match &b.fluid {
            BoxFluid::Fill { regions, .. } => {
                for (k, r) in regions.iter().enumerate() {
                    blocks.push(("Fill region x range", k, region(r)));
                }
            }
            BoxFluid::Drop {
                x_cen,
                z_cen,
                radius,
                ..
            } => blocks.push((
                "Drop centre x,z",
                0,
                [
                    x_cen - radius,
                    x_cen + radius,
                    z_cen - radius,
                    z_cen + radius,
                ],
            )),
            BoxFluid::Set(ps) => {
                for (k, p) in ps.iter().enumerate() {
                    blocks.push(("Set particle position x,z", k, [p.x, p.x, p.z, p.z]));
                }
            }
        },
        Geometry::Beach(b) => {
            for (k, r) in [&b.water_flat, &b.water_slope]
                .into_iter()
                .flatten()
                .enumerate()
            {
                blocks.push(("Fill region x range", k, region(r)));
            }
            if let Some(w) = &b.wave {
                let top = w.zz_min + (w.depth + w.amplitude) as f64;
                blocks.push((
                    "Solitary wave x range",
                    0,
                    [w.xx_min, w.xx_max, w.zz_min, top],
                ));
            }
        }
        Geometry::External => {}
    }
    for (label, nth, [x0, x1, z0, z1]) in blocks {
        match placement(x0, x1, z0, z1, vlx, vlz) {
            Placement::Inside => {}
            Placement::Cut => warnings.push(warn_at(
                lines,
                label,
                nth,
                format!(
                    "the fluid x {x0} to {x1}, z {z0} to {z1} reaches beyond {container}: the walls cut it"
                ),
            )),
            Placement::Outside => {
                return Err(at(
                    lines,
                    label,
                    nth,
                    format!("fluid inside {container}"),
                    format!("x {x0} to {x1}, z {z0} to {z1}"),
                ))
            }
        }
    }
    Ok(())
}

/// INDAT's line of each value the checks read (INDAT holds one value a line).
pub mod indat_line {
    pub const I_DENSITY_FILTER: usize = 3;
    pub const DX: usize = 22;
    pub const DZ: usize = 24;
    pub const H: usize = 25;
    pub const NP: usize = 26;
    pub const NB: usize = 27;
    pub const NBF: usize = 28;
    pub const IVAR_DT: usize = 29;
    pub const DT: usize = 30;
    pub const TMAX: usize = 31;
    pub const OUT: usize = 32;
    pub const CFL_NUMBER: usize = 38;
    pub const I_RIEMANN_SOLVER: usize = 41;
    pub const NDT_FILTER_PERFORM: usize = 46;
}

/// INDAT's particle counts: np >= 1 and 0 <= nbf <= nb <= np, or an error at the line of the
/// first count out of place; `file` names INDAT.
pub fn indat_counts(file: &str, ind: &Indat) -> Result<(), FormatError> {
    use crate::validate::indat_line as l;
    let (np, nb, nbf) = (ind.np, ind.nb, ind.nbf);
    let at = |line: usize, expected: &str| {
        let found = format!("np = {np}, nb = {nb}, nbf = {nbf}");
        Err(FormatError::new(file, line, expected, found))
    };
    if np < 1 {
        return at(
            l::NP,
            "np expects 1 or more particles (0 <= nbf <= nb <= np)",
        );
    }
    if !(0..=np).contains(&nb) {
        return at(l::NB, "nb expects 0 <= nb <= np (the boundary particles)");
    }
    if !(0..=nb).contains(&nbf) {
        return at(
            l::NBF,
            "nbf expects 0 <= nbf <= nb (the fixed boundary particles)",
        );
    }
    Ok(())
}

/// Checks INDAT's values as [`deck`] checks the deck's; `file` names INDAT in messages.
pub fn indat(file: &str, ind: &Indat) -> Result<Warnings, FormatError> {
    use crate::validate::indat_line as l;
    let bad = |line: usize, name: &str, w: Refusal, found: String| {
        FormatError::new(file, line, format!("{name} expects {w}"), found)
    };
    filter_interval(ind.i_density_filter != 0, ind.ndt_filter_perform).map_err(|w| {
        bad(
            l::NDT_FILTER_PERFORM,
            &format!(
                "ndt_FilterPerform (i_densityFilter = {} on line {})",
                ind.i_density_filter,
                l::I_DENSITY_FILTER
            ),
            w,
            ind.ndt_filter_perform.to_string(),
        )
    })?;
    let (dx, dz) = (ind.dx0_f32() as f64, ind.dz0_f32() as f64);
    spacing(dx, 1.0).map_err(|w| bad(l::DX, "dx", w, dx.to_string()))?;
    spacing(1.0, dz).map_err(|w| bad(l::DZ, "dz", w, dz.to_string()))?;
    smoothing(ind.h).map_err(|w| bad(l::H, "h", w, ind.h.to_string()))?;
    time_step(ind.dt, ind.ivar_dt).map_err(|w| {
        bad(
            l::DT,
            &format!("dt (i_var_dt = {} on line {})", ind.ivar_dt, l::IVAR_DT),
            w,
            ind.dt.to_string(),
        )
    })?;
    cfl_number(ind.cfl_number)
        .map_err(|w| bad(l::CFL_NUMBER, "CFL_number", w, ind.cfl_number.to_string()))?;
    let (tmax, out) = (ind.times.tmax, ind.times.out);
    output_times(tmax, 1.0).map_err(|w| bad(l::TMAX, "tmax", w, tmax.to_string()))?;
    output_times(0.0, out).map_err(|w| bad(l::OUT, "out", w, out.to_string()))?;
    let warned_line = if out <= 0.0 { l::OUT } else { l::TMAX };
    Ok(output_interval(tmax, out)
        .map(|w| format!("{file}:{warned_line}: {w}"))
        .into_iter()
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules() {
        assert!(cfl_number(0.0).is_err());
        assert!(cfl_number(f32::NAN).is_err());
        assert!(cfl_number(0.2).is_ok());
        assert!(filter_interval(true, 0).is_err());
        assert!(filter_interval(false, 0).is_ok());
        assert!(time_step(0.0, 0).is_err());
        assert!(time_step(0.0, 1).is_ok());
        assert!(time_step(-1e-4, 1).is_err());
        assert!(smoothing(0.0).is_err());
        assert!(spacing(0.01, -0.01).is_err());
        assert!(output_interval(0.1, 0.2).is_some());
        assert!(output_times(-1.0, 0.1).is_ok());
        assert!(output_times(0.1, 0.0).is_ok());
        assert!(output_times(f32::NAN, 0.1).is_err());
        assert!(output_times(0.1, f32::NAN).is_err());
        assert!(output_interval(0.1, 0.0).is_some_and(|w| w.contains("every step")));
        assert!(output_interval(-1.0, 0.1).is_some_and(|w| w.contains("no PART file")));
        assert!(sound_speed(0.0, 20.0).is_err_and(|(depth, _)| depth));
        assert!(sound_speed(0.1, 0.0).is_err_and(|(depth, _)| !depth));
        assert!(sound_speed(0.1, 20.0).is_ok());
        assert!(output_interval(0.2, 0.2).is_none());
    }

    #[test]
    fn placements() {
        use Placement::*;
        assert_eq!(placement(0.1, 1.0, 0.1, 2.0, 4.0, 4.0), Inside);
        assert_eq!(placement(-0.1, 1.0, 0.1, 2.0, 4.0, 4.0), Cut);
        assert_eq!(placement(0.1, 1.0, 0.1, 5.0, 4.0, 4.0), Cut);
        assert_eq!(placement(5.0, 6.0, 0.1, 2.0, 4.0, 4.0), Outside);
        assert_eq!(placement(0.1, 1.0, -2.0, -1.0, 4.0, 4.0), Outside);
        assert_eq!(placement(0.1, 1.0, 5.0, 6.0, 4.0, 4.0), Cut);
        assert_eq!(placement(f64::NAN, 1.0, 0.0, 1.0, 4.0, 4.0), Outside);
    }
}
