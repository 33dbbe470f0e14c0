//! The case generator (SPHYSICSgen_2D): a deck in, INDAT / IPART / matlabin and the side files
//! out, byte for byte as the Fortran writes them.
//!
//! Everything is generated in memory first; files are written (atomically, one by one) only
//! when the whole case has been generated, so a deck or side-input error leaves no output.
//!
//! Behaviour where the Fortran reads uninitialised values (documented choices):
//! - geometry 3 (`INI_POS_VEL`): the uninitialised exponent and gravity of the original are 0,
//!   as in the gfortran build, so every particle starts at rest density (see `external`);
//! - the IBC=2 wavemaker's first staggered point uses paddle x = 0, as gfortran -O3 builds do;
//! - `fill_part`'s `ZZmin_BC1` is the first column's bed height when ZZmin <= that height
//!   (the same value it takes for any ZZmin above the bed);
//! - region bounds never set (a BEACH without fill regions) are 0, as in the gfortran build;
//! - the Fortran's fixed capacities (particles per position-check cell, array sizes, 40 floating
//!   bodies, 2 trapezoids) are not limits: a third trapezoid is handled correctly, where the
//!   Fortran overwrites the first one's corners;
//! - a particle off `position_check`'s grid (far left of or below the container, e.g. a
//!   trapezoid side continued below the bed) stops the Fortran before IPART; it is refused here.
//!
//! Where the Fortran stops only after writing INDAT/IPART (Verlet or Beeman, or SPS viscosity,
//! with the conservative Riemann solver: its SPHYSICS.mak writer refuses them), this port stops
//! before writing anything. Several wavemakers: the first record goes to `wavemaker`, the last
//! of the others to `fort.66`, as the Fortran's re-opened unit 66 leaves them.

mod check;
pub mod constants;
mod external;
pub mod fill;
pub mod floating;
pub mod normals;
pub mod obstacles;
pub mod output;
pub mod pressure;
mod state;
pub mod walls;
pub mod wavemaker;
pub mod wedge;

use anyhow::{bail, Context};
use constants::Derived;
use legacy_format::deck::{
    BeachGeometry, BoxFluid, BoxGeometry, Case, Geometry, Objects, Obstacle, Precision,
};
use legacy_format::indat::Indat;
use state::{nint, Consts, Region, State};
use std::io::Write;
use std::path::Path;

/// A generated case: every file's name and bytes, in the order they are written.
#[derive(Debug, Clone)]
pub struct Generated {
    pub files: Vec<(String, Vec<u8>)>,
    pub np: i32,
    pub nb: i32,
    pub nbf: i32,
    pub nbfm: i32,
}

/// Generates the particle files of `case` into `out_dir`. `deck_dir` is where side inputs
/// named by the deck (paddle motion files) are looked up. The log goes to `log`.
pub fn generate(
    case: &Case,
    deck_dir: &Path,
    out_dir: &Path,
    log: &mut dyn Write,
) -> anyhow::Result<()> {
    let mut text = String::new();
    let r = generate_in_memory(case, deck_dir, &mut text);
    log.write_all(text.as_bytes())?;
    write_generated(&r?, out_dir, log)
}

/// Writes every file of a case generated in memory into `out_dir` (each whole or not at all),
/// naming each in `log`, and ends the log with the particle counts.
pub fn write_generated(g: &Generated, out_dir: &Path, log: &mut dyn Write) -> anyhow::Result<()> {
    for (name, bytes) in &g.files {
        let path = out_dir.join(name);
        legacy_format::atomic::write_atomic(&path, bytes)
            .with_context(|| format!("{}: cannot write", path.display()))?;
        writeln!(log, "wrote {} ({} bytes)", path.display(), bytes.len())?;
    }
    writeln!(
        log,
        "Generated np = {} particles (nb = {}, nbf = {}, nbfm = {})",
        g.np, g.nb, g.nbf, g.nbfm
    )?;
    Ok(())
}

/// Generates every file of `case` in memory; returns them with the log text.
/// The log text is returned on success and appended to `log` in any case.
pub fn generate_in_memory(
    case: &Case,
    deck_dir: &Path,
    log: &mut String,
) -> anyhow::Result<Generated> {
    let mut st = State::default();
    let r = run(case, deck_dir, &mut st);
    log.push_str(&st.log);
    r
}

fn run(case: &Case, deck_dir: &Path, st: &mut State) -> anyhow::Result<Generated> {
    st.logln("SPHYSICSgen_2D (sphysics gen)");
    check_options(case)?;
    let d = Derived::new(case)?;
    log_options(st, &d);

    let mut ext_spacing = None;
    let (vlx, vlz, periodic, objects) = outline(&case.geometry);
    match &case.geometry {
        Geometry::Box(bx) => {
            st.logln(format!(
                "BOX {} x {}, dx = {}, dz = {}",
                bx.vlx, bx.vlz, bx.dx, bx.dz
            ));
            let size = (bx.vlx, bx.vlz, bx.dx, bx.dz);
            let c = tank_consts(&d, case, size, bx.periodic, None)?;
            gen_box(st, &c, bx, deck_dir)?;
        }
        Geometry::Beach(be) => {
            st.logln(format!(
                "BEACH {} x {}, flat bed {}, slope {} deg, dx = {}, dz = {}",
                be.vlx, be.vlz, be.vlx1, be.beta_deg, be.dx, be.dz
            ));
            let size = (be.vlx, be.vlz, be.dx, be.dz);
            let c = tank_consts(&d, case, size, be.periodic, Some(be.vlx1))?;
            gen_beach(st, &c, be, deck_dir)?;
        }
        Geometry::External => {
            let (ext, shown) = external::read_ini_pos_vel(st, deck_dir)?;
            st.logln(format!(
                "EXTERNAL geometry from {shown}: dx = {}, dz = {}, lattice {}",
                ext.dx, ext.dz, ext.lattice
            ));
            ext_spacing = Some((ext.dx, ext.dz, ext.lattice));
            let spacing = (ext.dx, ext.dz, ext.lattice);
            let c = consts(&d, case.h_swl, spacing, [0; 3], 3, 0.0);
            st.external_pressures(&c);
        }
    }
    let (dx, dz) = match ext_spacing {
        Some((dx, dz, _)) => (dx, dz),
        None => geometry_spacing(&case.geometry),
    };
    let lattice = ext_spacing.map(|e| e.2).unwrap_or(case.lattice);
    let h = constants::smoothing_length(case.coefficient, dx, dz);
    if let Some(k) = check::off_check_grid(st, h, vlx) {
        bail!(
            "particle {k} at (x, z) = ({}, {}) lies far left of or below the container: \
             SPHYSICSgen_2D stops on it in position_check (cell number < 1) and writes no IPART",
            st.xp[k - 1],
            st.zp[k - 1]
        );
    }
    st.position_check(dx, dz);
    st.logln(format!(
        "  lattice {}, h = {}",
        name(lattice, &[(1, "SC"), (2, "BCC")]),
        constants::smoothing_length(case.coefficient, dx, dz)
    ));

    let mut indat = constants::indat(case, &d, st, vlx, vlz, periodic, dx, dz);
    indat.lattice = lattice;
    indat.h = constants::smoothing_length(case.coefficient, dx, dz);
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    files.push(("INDAT".into(), indat.to_text().into_bytes()));
    if d.ibc == 1 {
        let recs = st.normals();
        files.push((
            "NORMALS.init".into(),
            output::normals_text(&recs).into_bytes(),
        ));
    }
    let recs: Vec<legacy_format::part::PartRecord<f64>> = (0..st.xp.len())
        .map(|i| legacy_format::part::PartRecord {
            x: st.xp[i],
            z: st.zp[i],
            u: st.up[i],
            w: st.wp[i],
            rho: st.rhop[i],
            p: st.p[i],
            m: st.pm[i],
        })
        .collect();
    files.push((
        "IPART".into(),
        legacy_format::part::to_text(&recs).into_bytes(),
    ));
    files.push((
        "matlabin".into(),
        output::matlabin_text(st.np, vlx, 0.0, vlz, case.times.out, st.nb, st.nbf).into_bytes(),
    ));
    if d.i_restart_run == 2 {
        files.push(("RESTART".into(), output::restart_text(case.dt).into_bytes()));
    }
    if let Some((objects, wedge_answer)) = objects {
        object_files(st, objects, wedge_answer, &mut files);
    }
    let kind = match case.precision {
        Precision::Single => 4,
        Precision::Double => 8,
    };
    files.push((
        "precision_kind.2D".into(),
        output::precision_kind_text(kind).into_bytes(),
    ));
    st.logln(format!(
        "particles: np = {}, nb = {}, nbf = {}, nbfm = {}; positions kind {}",
        st.np, st.nb, st.nbf, st.nbfm, kind
    ));
    let g = Generated {
        files,
        np: st.np,
        nb: st.nb,
        nbf: st.nbf,
        nbfm: st.nbfm,
    };
    Ok(g)
}

/// The tank of a geometry as INDAT and the side files give it: its size `vlx`, `vlz`, its
/// periodicity, and its moving objects with the sliding-wedge answer (`None` for a geometry
/// read from INI_POS_VEL, which has no tank and writes no side file of objects).
fn outline(g: &Geometry) -> (f32, f32, [i32; 3], Option<(&Objects, i32)>) {
    match g {
        Geometry::Box(bx) => (bx.vlx, bx.vlz, bx.periodic, Some((&bx.objects, 0))),
        Geometry::Beach(be) => {
            let objects = Some((&be.objects, be.wedge_answer));
            (be.vlx, be.vlz, be.periodic, objects)
        }
        Geometry::External => (0.0, 0.0, [0; 3], None),
    }
}

/// The options a run of `case` reads, known from the deck alone: [`options`].
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// INDAT as [`generate_in_memory`] writes it, but for what depends on the particles: np, nb
    /// and nbf are 0, and a geometry read from INI_POS_VEL keeps the deck's lattice and a
    /// spacing (and so h) of 0
    pub indat: Indat,
    /// whether Floating_Bodies.txt asks for floating bodies (its first answer is 1)
    pub floating_bodies: bool,
}

/// The options of `case` as the generator writes them into INDAT and Floating_Bodies.txt,
/// without generating a particle or reading a side input: what a check of a run's options
/// (such as [`crate::solver::fast::check`]) needs, at the cost of a few assignments. The
/// generator's own refusals of option combinations are not made here.
pub fn options(case: &Case) -> anyhow::Result<Options> {
    let d = Derived::new(case)?;
    let (vlx, vlz, periodic, objects) = outline(&case.geometry);
    let (dx, dz) = geometry_spacing(&case.geometry);
    let indat = constants::indat(case, &d, &State::default(), vlx, vlz, periodic, dx, dz);
    Ok(Options {
        indat,
        floating_bodies: objects.is_some_and(|(o, _)| o.floating_answer == 1),
    })
}

/// `v (its name)`, the name looked up in `names` (`?` when not there).
fn name(v: i32, names: &[(i32, &str)]) -> String {
    let n = names.iter().find(|x| x.0 == v).map(|x| x.1).unwrap_or("?");
    format!("{v} ({n})")
}

/// The log's lines naming the deck's options.
fn log_options(st: &mut State, d: &Derived) {
    st.logln(format!(
        "  kernel {}, algorithm {}, density filter {}, viscosity {}",
        name(
            d.i_kernel,
            &[
                (1, "Gaussian"),
                (2, "quadratic"),
                (3, "cubic spline"),
                (5, "Wendland"),
                (6, "quintic spline")
            ]
        ),
        name(
            d.i_algorithm,
            &[
                (1, "predictor-corrector"),
                (2, "Verlet"),
                (3, "symplectic"),
                (4, "Beeman")
            ]
        ),
        name(
            d.i_density_filter,
            &[(0, "none"), (1, "Shepard"), (2, "MLS")]
        ),
        name(
            d.i_viscos,
            &[(1, "artificial"), (2, "laminar"), (3, "laminar + SPS")]
        ),
    ));
    st.logln(format!(
        "  EoS {}, boundaries {}, Riemann solver {}",
        name(d.i_eos, &[(1, "Tait"), (2, "ideal gas"), (3, "Morris")]),
        name(d.ibc, &[(1, "repulsive"), (2, "dynamic")]),
        name(
            d.i_riemann_solver,
            &[(0, "none"), (1, "conservative"), (2, "non-conservative")]
        ),
    ));
    st.logln(format!(
        "  B = {}, gamma = {}, rho0 = {}",
        d.b, d.gamma, d.rho0
    ));
}

/// The generator's files of the moving objects and side inputs (obstacle, wavemaker, gate,
/// tsunami, wedge positions, floating bodies), added to `files`.
fn object_files(
    st: &State,
    objects: &Objects,
    wedge_answer: i32,
    files: &mut Vec<(String, Vec<u8>)>,
) {
    files.push((
        "obstacle".into(),
        output::obstacle_text(objects.obstacle_answer, &st.obstacle_recs).into_bytes(),
    ));
    // The Fortran closes unit 66 after each paddle record: the first goes to `wavemaker`, each
    // later one to a re-opened `fort.66`, which keeps only the last.
    let first_paddle = st
        .wavemaker_recs
        .first()
        .cloned()
        .into_iter()
        .collect::<Vec<_>>();
    files.push((
        "wavemaker".into(),
        output::wavemaker_text(objects.wavemaker_answer, &first_paddle).into_bytes(),
    ));
    if st.wavemaker_recs.len() > 1 {
        let last = st.wavemaker_recs.last().expect("two or more paddles");
        files.push((
            "fort.66".into(),
            legacy_format::sidefiles::wavemaker_record_text(last).into_bytes(),
        ));
    }
    files.push((
        "gate".into(),
        output::gate_text(objects.gate_answer, &st.gate_recs).into_bytes(),
    ));
    files.push((
        "Tsunami_Landslide.txt".into(),
        output::tsunami_text(wedge_answer, st.bslope).into_bytes(),
    ));
    if st.bslope.is_some() {
        files.push((
            "Benchmark_4_initialPositions.dat".into(),
            output::benchmark_positions_text(&st.wedge_positions).into_bytes(),
        ));
    }
    files.push((
        "Floating_Bodies.txt".into(),
        output::floating_text(objects.floating_answer, st.nbfm, &st.body_recs).into_bytes(),
    ));
}

fn geometry_spacing(g: &Geometry) -> (f64, f64) {
    match g {
        Geometry::Box(b) => (b.dx, b.dz),
        Geometry::Beach(b) => (b.dx, b.dz),
        Geometry::External => (0.0, 0.0),
    }
}

/// The option combinations the Fortran stops on (before or while writing its files).
fn check_options(case: &Case) -> anyhow::Result<()> {
    use legacy_format::deck::{Algorithm, BoundaryKind, RiemannSolver, Viscosity};
    if let (Algorithm::Verlet { .. }, BoundaryKind::Dynamic { ndt_dbc_perform }) =
        (case.algorithm, case.boundary)
    {
        if ndt_dbc_perform != 1 {
            bail!(
                "the Hughes & Graham correction (ndt_DBCPerform = {ndt_dbc_perform}) does not work with the Verlet algorithm; answer 1"
            );
        }
    }
    if case.riemann != RiemannSolver::None {
        if let Viscosity::Artificial { .. } = case.viscosity {
            bail!("a Riemann solver cannot be combined with artificial viscosity (i_viscos = 1)");
        }
    }
    if let RiemannSolver::Conservative { .. } = case.riemann {
        if let Viscosity::LaminarSps { .. } = case.viscosity {
            bail!("the SPS model (i_viscos = 3) is not available in the conservative formulation (Riemann solver 1)");
        }
        match case.algorithm {
            Algorithm::Verlet { .. } => {
                bail!("the Verlet algorithm is not available in the conservative formulation (Riemann solver 1)")
            }
            Algorithm::Beeman => {
                bail!("the Beeman algorithm is not available in the conservative formulation (Riemann solver 1)")
            }
            _ => {}
        }
    }
    Ok(())
}

fn check_spacing(vlx: f32, vlz: f32, dx: f64, dz: f64) -> anyhow::Result<()> {
    if !(dx > 0.0 && dz > 0.0 && dx.is_finite() && dz.is_finite()) {
        bail!("the spacing dx, dz must be positive (got {dx}, {dz})");
    }
    if !(vlx.is_finite() && vlz.is_finite() && vlx >= 0.0 && vlz >= 0.0) {
        bail!("the box dimensions must be non-negative (got {vlx}, {vlz})");
    }
    Ok(())
}

fn check_periodic(p: [i32; 3], beach: bool) -> anyhow::Result<()> {
    if beach && (p[0] == 1 || p[2] == 1) {
        bail!("periodic boundaries in x or z are not available for a BEACH (got {p:?})");
    }
    if p.iter().any(|&v| v != 0 && v != 1) {
        bail!("periodicity answers must be 0 or 1 (got {p:?})");
    }
    Ok(())
}

/// The generator's constants for a geometry: spacing `(dx, dz, lattice)`, periodicity, the
/// geometry's number (1 box, 2 beach, 3 external) and the beach's flat length.
fn consts(
    d: &Derived,
    h_swl: f32,
    (dx, dz, lattice): (f64, f64, i32),
    periodic: [i32; 3],
    geometry: i32,
    vlx1: f32,
) -> Consts {
    Consts {
        g: d.g,
        pi: d.pi,
        rho0: d.rho0,
        gamma: d.gamma,
        expont: d.expont,
        b: d.b,
        ibc: d.ibc,
        dx,
        dz,
        lattice,
        vnorm_mass: if lattice == 1 { 1.0 } else { 0.5 },
        h_swl,
        periodic,
        geometry,
        vlx1,
    }
}

fn obstacles(st: &mut State, c: &Consts, o: &Objects, beta: f32) -> anyhow::Result<()> {
    for ob in &o.obstacles {
        st.i_obstacle_shape = 0;
        match ob {
            Obstacle::Rectangle(r) => st.obstacle(c, r, beta)?,
            Obstacle::Trapezoid { corners } => st.trapezoid(c, corners),
        }
    }
    Ok(())
}

/// The checks of a BOX tank (`beach` None) or a BEACH one (`Some(vlx1)`, its flat length) of
/// `size` `(vlx, vlz, dx, dz)`, and the generator's constants for it.
fn tank_consts(
    d: &Derived,
    case: &Case,
    (vlx, vlz, dx, dz): (f32, f32, f64, f64),
    periodic: [i32; 3],
    beach: Option<f32>,
) -> anyhow::Result<Consts> {
    check_spacing(vlx, vlz, dx, dz)?;
    check_periodic(periodic, beach.is_some())?;
    let (geometry, vlx1) = match beach {
        None => (1, 0.0),
        Some(vlx1) => (2, vlx1),
    };
    let spacing = (dx, dz, case.lattice);
    Ok(consts(d, case.h_swl, spacing, periodic, geometry, vlx1))
}

/// The BOX geometry (`i_geometry` 1), with the constants of [`tank_consts`].
fn gen_box(st: &mut State, c: &Consts, bx: &BoxGeometry, deck_dir: &Path) -> anyhow::Result<()> {
    let beta = (bx.beta_deg * c.pi) / 180.0;
    let n = nint(bx.vlx as f64 / bx.dx);
    let l = nint(bx.vlz as f64 / bx.dz);
    st.logln(format!("  N = {n}, L = {l}"));
    if bx.periodic[0] != 1 {
        st.boundaries_left(c, 0, l, beta);
        st.boundaries_right(c, 0, n, l, beta);
    }
    if bx.periodic[2] != 1 {
        st.boundaries_bottom(c, 0, n, beta);
    }
    for w in &bx.walls {
        st.wall(c, w.x_wall, w.z_wall, beta);
    }
    obstacles(st, c, &bx.objects, beta)?;
    st.nbf = st.nn();
    for w in &bx.objects.wavemakers {
        st.wavemaker(c, w, deck_dir)?;
    }
    // the last "another wavemaker?" answer overwrites iopt_wavemaker in a BOX
    st.iopt_wavemaker = if bx.objects.wavemakers.is_empty() {
        bx.objects.wavemaker_answer
    } else {
        bx.objects.wavemaker_last_answer
    };
    for g in &bx.objects.gates {
        st.gate(c, g);
    }
    st.nbfm = st.nn();
    for fb in &bx.objects.floating_bodies {
        st.floating_body(c, fb);
    }
    st.nb = st.nn();
    let mut region = Region::default();
    let correct = match &bx.fluid {
        BoxFluid::Set(ps) => {
            st.set_particles(c, ps);
            false
        }
        BoxFluid::Fill {
            i_correct_pb,
            regions,
        } => {
            for r in regions {
                st.fill_part(c, r, beta, &mut region);
            }
            *i_correct_pb == 1
        }
        BoxFluid::Drop {
            x_cen,
            z_cen,
            radius,
            u,
            w,
        } => {
            st.drop_fluid(c, *x_cen, *z_cen, *radius, *u, *w);
            false
        }
    };
    st.np = st.nn();
    if correct {
        st.correct_p_boundaries(c, &region);
    } else {
        st.p_boundaries(c);
    }
    Ok(())
}

/// The BEACH geometry (`i_geometry` 2), with the constants of [`tank_consts`].
fn gen_beach(
    st: &mut State,
    c: &Consts,
    be: &BeachGeometry,
    deck_dir: &Path,
) -> anyhow::Result<()> {
    let beta = (be.beta_deg * c.pi) / 180.0;
    let vlx2 = be.vlx - be.vlx1;
    let n = nint(be.vlx as f64 / be.dx);
    let n1 = nint(be.vlx1 as f64 / be.dx);
    let _n2 = nint(vlx2 as f64 / be.dx);
    let l = nint(be.vlz as f64 / be.dz);
    st.logln(format!("  N = {n}, N1 = {n1}, L = {l}"));
    st.iopt_wavemaker = be.objects.wavemaker_answer;
    if be.wedge_answer == 1 && st.iopt_wavemaker == 1 {
        bail!("a sliding wedge and a wavemaker cannot be used together");
    }
    if be.periodic[0] != 1 {
        if st.iopt_wavemaker != 1 {
            st.boundaries_left(c, 0, l, 0.0);
        }
        st.boundaries_right(c, n1, n, l, beta);
    }
    if be.periodic[2] != 1 {
        st.boundaries_bottom(c, 0, n1, 0.0);
        if beta > 0.0 {
            st.boundaries_bottom(c, n1, n, beta);
        }
    }
    obstacles(st, c, &be.objects, beta)?;
    st.nbf = st.nn();
    if st.iopt_wavemaker == 1 {
        for w in &be.objects.wavemakers {
            st.wavemaker(c, w, deck_dir)?;
        }
    }
    for g in &be.objects.gates {
        st.gate(c, g);
    }
    if be.wedge_answer == 1 {
        if let Some(w) = &be.wedge {
            st.raichlen_wedge(c, w, beta);
        }
    }
    st.nbfm = st.nn();
    for fb in &be.objects.floating_bodies {
        st.floating_body(c, fb);
    }
    st.nb = st.nn();
    let mut region = Region::default();
    if let Some(f) = &be.water_flat {
        st.fill_part(c, f, 0.0, &mut region);
    }
    if let Some(f) = &be.water_slope {
        st.fill_part(c, f, beta, &mut region);
    }
    if let Some(w) = &be.wave {
        st.wave(c, w, &mut region);
    }
    st.np = st.nn();
    st.correct_p_boundaries(c, &region);
    Ok(())
}
