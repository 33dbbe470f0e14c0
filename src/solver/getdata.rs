//! `getdata_2D.f`: INDAT, the initial particles (IPART, or PART_ngrab on a restart), the side
//! files, and the derived constants, with the sph.out/stdout lines in the Fortran's order.

use super::ac::Periodic;
use super::boundary::{update_normals, Normals};
use super::cells::{setup_grid, Container, Grid};
use super::config::Options;
use super::correct::SpsConsts;
use super::eos::Eos;
use super::kernels::{Cubic, Gaussian, Kernel, KernelConsts, Quadratic, Quintic, Wendland};
use super::moving::{Paddle, Wedge};
use super::particles::Particle;
use super::poute::Log;
use super::real::Real;
use anyhow::{bail, Context};
use legacy_format::deck::{BoundaryKind, EquationOfState};
use legacy_format::fortran::{char_n, list_record, Item};
use legacy_format::indat::Indat;
use legacy_format::sidefiles::{
    FloatingBodiesFile, GateFile, GateRecord, RestartRecord, TsunamiFile, WavemakerFile,
};
use std::path::Path;

/// Everything getdata leaves in the commons, apart from the particles.
#[derive(Debug, Clone)]
pub struct Config {
    pub ind: Indat,
    /// the options of INDAT, typed and checked
    pub options: Options,
    pub dx0: f32,
    pub dy0: f32,
    pub dz0: f32,
    pub np: usize,
    pub nb: usize,
    pub nbf: usize,
    pub nbfm: usize,
    /// 0-based first particle of the "all" loops: 0 for IBC=2, nb for IBC=1
    pub nstart: usize,
    pub eos: Eos,
    pub cs0: f32,
    pub vnorm_mass: f32,
    pub one_over_beta_coef2: f32,
    pub one_over_beta_coef: f32,
    pub pi: f32,
    pub kc: KernelConsts,
    pub eta2: f32,
    pub sps: SpsConsts,
    pub gate: Option<GateRecord>,
    pub wavemaker: WavemakerFile,
    pub tsunami: TsunamiFile,
    pub iopt_moving_object: bool,
    pub periodic_x: bool,
}

/// The moving objects getdata prepared.
#[derive(Debug, Clone, Default)]
pub struct Movers {
    pub paddle: Option<Paddle>,
    pub wedge: Option<Wedge>,
}

/// What a restart read from RESTART.
#[derive(Debug, Clone, Copy, Default)]
pub struct StartPoint {
    pub itime: i32,
    pub time: f32,
    pub ngrab: i32,
    pub dt: f32,
    /// true for a restart from PART_ngrab (i_restartRun 1/3 with itime > 0)
    pub restarted: bool,
}

/// The result of getdata.
pub struct Loaded<K> {
    pub cfg: Config,
    pub start: StartPoint,
    pub particles: Vec<Particle<K>>,
    pub bodies: FloatingBodiesFile<K>,
    pub grid: Grid,
    pub container: Container,
    pub normals: Normals,
    pub movers: Movers,
}

fn read(dir: &Path, name: &str) -> anyhow::Result<String> {
    let p = dir.join(name);
    legacy_format::read_text(&p).with_context(|| format!("{}: cannot read", p.display()))
}

/// Kernel constants for `i_kernel`, and the sph.out lines.
pub fn kernel_consts(i_kernel: i32, h: f32, pi: f32) -> Option<(KernelConsts, Vec<String>)> {
    Some(match i_kernel {
        Gaussian::ID => Gaussian::consts(h, pi),
        Quadratic::ID => Quadratic::consts(h, pi),
        Cubic::ID => Cubic::consts(h, pi),
        Wendland::ID => Wendland::consts(h, pi),
        Quintic::ID => Quintic::consts(h, pi),
        _ => return None,
    })
}

/// Reads INDAT and everything it points to; INDAT's warnings go to stderr when `warn`.
pub fn getdata<K: Real>(dir: &Path, log: &mut Log, warn: bool) -> anyhow::Result<Loaded<K>> {
    let (ind, options) = read_indat(dir, log, warn)?;
    let dx0 = ind.dx0_f32();
    let dy0 = ind.dy0_f32();
    let dz0 = ind.dz0_f32();
    let h = ind.h;
    log_parameters(log, &ind, [dx0, dy0, dz0]);
    let np = ind.np as usize;
    let nb = ind.nb as usize;
    let nbf = ind.nbf as usize;
    let (eos, cs0) = eos_of(log, &ind, &options);
    let (vnorm_mass, one_over_beta_coef2, one_over_beta_coef) = wall_constants(log, &ind);
    let start = start_point(dir, &ind)?;
    let (name_ini, bodies_file) = if start.restarted {
        (
            format!(
                "PART_{}",
                legacy_format::fortran::i_w_zero(start.ngrab as i64, 4)
            ),
            "Floating_Bodies.RESTART",
        )
    } else {
        ("IPART".to_string(), "Floating_Bodies.txt")
    };
    log_reading(log, &ind, &name_ini, start.dt);

    let particles = read_particles::<K>(dir, &name_ini, np, &eos)?;
    let mut normals = Normals::default();
    let nstart = match options.boundary {
        BoundaryKind::Dynamic { .. } => 0,
        BoundaryKind::Repulsive { .. } => {
            normals = read_normals(dir, &ind, &particles, nb)?;
            nb
        }
    };
    // gate
    let gf = GateFile::parse("gate", &read(dir, "gate")?)?;
    let gate = if gf.first_answer == 1 {
        Some(*gf.gates.first().ok_or_else(|| {
            anyhow::anyhow!(
                "gate:2: the gate record (ngate_ini, ngate_end, VXgate VZgate, tgate) is missing"
            )
        })?)
    } else {
        None
    };
    let wavemaker = WavemakerFile::parse("wavemaker", &read(dir, "wavemaker")?)?;
    let tsunami = TsunamiFile::parse(
        "Tsunami_Landslide.txt",
        &read(dir, "Tsunami_Landslide.txt")?,
    )?;
    let bodies = FloatingBodiesFile::<K>::parse(bodies_file, &read(dir, bodies_file)?)?;
    let iopt_wavemaker = wavemaker.first_answer == 1;
    let iopt_wedge = tsunami.iopt_wedge == 1;
    let iopt_fb = bodies.first_answer == 1;
    let options = Options::from_indat(&ind, iopt_fb)?;
    let mut movers = Movers::default();
    if iopt_wavemaker {
        let Some(w) = wavemaker.paddles.first() else {
            bail!("wavemaker:2: iopt_wavemaker is 1 but the paddle record is missing");
        };
        movers.paddle = Some(read_paddle(dir, w, &particles[..nb], ind.times.tmax, log)?);
    }
    if iopt_wedge {
        movers.wedge = Some(read_wedge(dir, &tsunami, &particles[nbf..nb], log)?);
    }
    let nbfm = if iopt_fb {
        body_range(&bodies, bodies_file, nb, log)?
    } else {
        0
    };
    let iopt_moving_object = gate.is_some() || iopt_wavemaker || iopt_wedge || iopt_fb;
    log.blank_both();
    log.both(&list_record(&[
        Item::S("Moving Objects:iopt_movingObject "),
        Item::I(iopt_moving_object as i32),
    ]));
    log.blank_both();
    let dp = (dx0 * dx0 + dz0 * dz0).sqrt() / 2.0;
    let t = 0.12 * dp;
    let two_thirds = 2.0f32 / 3.0;
    let sps = SpsConsts {
        smag: t * t,
        two_thirds,
        blin_const: ((two_thirds * 0.0066) * dp) * dp,
    };
    log.both(&list_record(&[
        Item::S(" All "),
        Item::I(ind.np),
        Item::S(" initial points read successfully"),
    ]));
    let pi = (4.0f64 * 1.0f64.atan()) as f32;
    let kc = kernel_of(log, ind.i_kernel, h, pi)?;
    let eta = 0.1 * h;
    let eta2 = eta * eta;
    let periodic_x = ind.i_periodic_obs[0] == 1;
    let paddle_xmin = movers
        .paddle
        .as_ref()
        .filter(|p| p.i_paddle_type == 2)
        .map(|p| p.x_paddle_centre - 1.5 * p.stroke);
    let gs = setup_grid(
        &particles,
        nb,
        h,
        kc.support,
        periodic_x,
        vnorm_mass,
        dx0,
        paddle_xmin,
        log,
    )
    .map_err(|e| anyhow::anyhow!("{}", e.0))?;
    let cfg = Config {
        dx0,
        dy0,
        dz0,
        np,
        nb,
        nbf,
        nbfm,
        nstart,
        eos,
        cs0,
        vnorm_mass,
        one_over_beta_coef2,
        one_over_beta_coef,
        pi,
        kc,
        eta2,
        sps,
        gate,
        wavemaker,
        tsunami,
        iopt_moving_object,
        periodic_x,
        options,
        ind,
    };
    Ok(Loaded {
        cfg,
        start,
        particles,
        bodies,
        grid: gs.grid,
        container: gs.container,
        normals,
        movers,
    })
}

/// The run's parameters as getdata writes them to sph.out and the screen.
fn log_parameters(log: &mut Log, ind: &Indat, [dx0, dy0, dz0]: [f32; 3]) {
    log.both(&list_record(&[
        Item::S("np, nb, nbf, ivar_dt, dt "),
        Item::I(ind.np),
        Item::I(ind.nb),
        Item::I(ind.nbf),
        Item::I(ind.ivar_dt),
        Item::R4(ind.dt),
    ]));
    log.both(&list_record(&[Item::S("h = "), Item::R4(ind.h)]));
    log.both(&list_record(&[
        Item::S("(dx0,dy0,dz0)="),
        Item::R4(dx0),
        Item::R4(dy0),
        Item::R4(dz0),
    ]));
    log.both(&list_record(&[
        Item::R4(ind.b),
        Item::R4(ind.viscos_val),
        Item::R4(ind.gamma),
        Item::R4(ind.rho0),
    ]));
    log.both(&list_record(&[
        Item::S("Still Water Depth h_SWL = "),
        Item::R4(ind.h_swl),
    ]));
    log.both(&list_record(&[
        Item::S("CFL_number = "),
        Item::R4(ind.cfl_number),
    ]));
    if ind.i_tvd == 1 {
        log.both(&list_record(&[
            Item::S("Using TVD, beta_lim =  "),
            Item::R4(ind.beta_lim),
        ]));
    }
}

/// The equation of state and cs0 (0 but for Tait), with their sph.out lines.
fn eos_of(log: &mut Log, ind: &Indat, options: &Options) -> (Eos, f32) {
    let mut cs0 = 0.0f32;
    let eos = match options.eos {
        EquationOfState::Tait { .. } => {
            cs0 = ((ind.gamma * ind.b) / ind.rho0).sqrt();
            log.both(&list_record(&[
                Item::S("cs0=sqrt(gamma*B/rho0)= "),
                Item::R4(cs0),
            ]));
            let i_gamma = (ind.gamma as f64).round() as i32;
            log.both(&list_record(&[
                Item::S("Integer gamma, i_gamma = nint(gamma) = "),
                Item::I(i_gamma),
            ]));
            Eos::Tait {
                b: ind.b,
                rho0: ind.rho0,
                i_gamma,
                cs0,
            }
        }
        EquationOfState::IdealGas { .. } => Eos::IdealGas { gamma: ind.gamma },
        EquationOfState::Morris { .. } => Eos::Morris {
            cs0: 0.0,
            rho0: ind.rho0,
        },
    };
    (eos, cs0)
}

/// Where the run starts: at time 0 from IPART, or (`i_restartRun`) from the RESTART record
/// of an earlier run.
fn start_point(dir: &Path, ind: &Indat) -> anyhow::Result<StartPoint> {
    let mut start = StartPoint {
        dt: ind.dt,
        ..Default::default()
    };
    if ind.i_restart_run >= 1 {
        let path = dir.join("RESTART");
        let text = legacy_format::read_text(&path).with_context(|| {
            format!(
                "{}: i_restartRun = {} needs the RESTART record of an earlier run",
                path.display(),
                ind.i_restart_run
            )
        })?;
        let r = RestartRecord::parse("RESTART", &text)?;
        // the restart reads PART_<ngrab>, written with I4: a number no PART file can have
        // (PART_**** for -3) is the record's error, not a missing file's
        if r.itime > 0 && !(1..=9999).contains(&r.ngrab) {
            bail!(
                "{}:1: ngrab (columns 25-32) expects the number of the last PART file, 1 to 9999, found {}",
                path.display(),
                r.ngrab
            );
        }
        if r.itime > 0 {
            start = StartPoint {
                itime: r.itime,
                time: r.time,
                ngrab: r.ngrab,
                dt: r.dt,
                restarted: true,
            };
        }
    }
    Ok(start)
}

/// The particles of `name_ini` (IPART or a PART file); the pressure column is recomputed by
/// the EoS.
fn read_particles<K: Real>(
    dir: &Path,
    name_ini: &str,
    np: usize,
    eos: &Eos,
) -> anyhow::Result<Vec<Particle<K>>> {
    // particles; the pressure column is recomputed by the EoS
    let text = read(dir, name_ini)?;
    let held = text.lines().count();
    if held < np {
        bail!(
            "INDAT:{}: np = {np} particles, but {name_ini} holds {held} records",
            crate::validate::indat_line::NP
        );
    }
    let recs = legacy_format::part::parse::<K>(name_ini, &text, np)?;
    let particles = recs
        .iter()
        .map(|r| {
            let (p, cs) = eos.eval(r.rho, 0.0);
            Particle {
                x: r.x,
                z: r.z,
                u: r.u,
                w: r.w,
                rho: r.rho,
                p,
                pm: r.m,
                cs,
                te: 0.0,
                pr: 0.0,
                pvol: r.m / r.rho,
                one_over_rho: 0.0,
                iflag: 1,
            }
        })
        .collect();
    Ok(particles)
}

/// NORMALS.init (Monaghan's boundary): the boundary particles' normals and neighbours, with
/// their tangents and spacings from `updateNormals`.
fn read_normals<K: Real>(
    dir: &Path,
    ind: &Indat,
    particles: &[Particle<K>],
    nb: usize,
) -> anyhow::Result<Normals> {
    let (np, h) = (ind.np as usize, ind.h);
    let recs =
        legacy_format::sidefiles::parse_normals("NORMALS.init", &read(dir, "NORMALS.init")?, nb)?;
    let idx = |v: i32, k: usize, what: &str| -> anyhow::Result<usize> {
        if v < 1 || v as usize > np {
            bail!(
                "NORMALS.init:{}: the {what} neighbour {v} is not a particle index 1..{np}",
                k + 1
            );
        }
        Ok(v as usize - 1)
    };
    let mut normals = Normals {
        xnb: recs.iter().map(|r| r.xnb).collect(),
        znb: recs.iter().map(|r| r.znb).collect(),
        xtb: vec![0.0; nb],
        ztb: vec![0.0; nb],
        delta: vec![[0.0; 2]; nb],
        minus: recs
            .iter()
            .enumerate()
            .map(|(k, r)| idx(r.minus, k, "i-1"))
            .collect::<anyhow::Result<_>>()?,
        plus: recs
            .iter()
            .enumerate()
            .map(|(k, r)| idx(r.plus, k, "i+1"))
            .collect::<anyhow::Result<_>>()?,
    };
    // getdata calls updateNormals before the containers and the seam distance are set: the
    // periodic wrap then sees zeros (reproduced).
    let per0 = Periodic {
        on: ind.i_periodic_obs[0] == 1,
        ..Default::default()
    };
    update_normals(&mut normals, particles, 0..nb, &per0, 0, h);
    Ok(normals)
}

/// The wavemaker's paddle: its record of `wavemaker`, the frequency table padded at both
/// ends, and for a prescribed motion (type 3) its time series.
fn read_paddle<K: Real>(
    dir: &Path,
    w: &legacy_format::sidefiles::WavemakerRecord,
    boundary: &[Particle<K>],
    tmax: f32,
    log: &mut Log,
) -> anyhow::Result<Paddle> {
    let nb = boundary.len();
    let nf = w.freqs.len();
    let mut pd = Paddle {
        i_paddle_type: w.i_paddle_type,
        range: if w.nwavemaker_end >= w.nwavemaker_ini && w.nwavemaker_ini >= 1 {
            (w.nwavemaker_ini - 1) as usize..w.nwavemaker_end as usize
        } else {
            0..0
        },
        x_paddle_centre: w.x_paddle_centre,
        paddle_swl: w.paddle_swl,
        flap_length: w.flap_length,
        stroke: w.stroke,
        nfreq: nf,
        a: vec![0.0; nf + 2],
        period: vec![0.0; nf + 2],
        phase: vec![0.0; nf + 2],
        tw: vec![0.0; nf + 2],
        ind_wm: 0,
        ind1_wm: 1,
        xp_ini: boundary.iter().map(|q| q.x.to_f32()).collect(),
        data: Vec::new(),
    };
    if pd.range.end > nb {
        bail!(
            "wavemaker: paddle particles {}..{} are not boundary particles (nb = {nb})",
            w.nwavemaker_ini,
            w.nwavemaker_end
        );
    }
    for (k, f) in w.freqs.iter().enumerate() {
        pd.a[k + 1] = f.a;
        pd.period[k + 1] = f.period;
        pd.phase[k + 1] = f.phase;
        pd.tw[k + 1] = f.tw_initial;
    }
    pd.a[nf + 1] = pd.a[nf];
    pd.period[nf + 1] = pd.period[nf];
    pd.phase[nf + 1] = 0.0;
    pd.tw[nf + 1] = 100.0 * tmax;
    if w.i_paddle_type == 3 {
        log.out("");
        log.out(&list_record(&[
            Item::S("Opening prescribed paddle file = "),
            Item::S(&char_n(&w.file_name, 40)),
        ]));
        let text = read(dir, &w.file_name)?;
        let mut r = legacy_format::listread::ListReader::new(w.file_name.clone(), &text);
        while !r.at_end() {
            if r.rest_is_blank() {
                break;
            }
            let v = r.reals::<f32>(3, "a paddle record expects time, x, u")?;
            pd.data.push((v[0], v[1], v[2]));
            if pd.data.len() > 20000 {
                bail!(
                    "{}: too many timesteps in prescribed paddle motion (at most 20000)",
                    w.file_name
                );
            }
        }
    }
    Ok(pd)
}

/// The Raichlen wedge (`Benchmark_4_run30.txt`): its measured positions over time, and the
/// start positions of the moving boundary particles `moving`.
fn read_wedge<K: Real>(
    dir: &Path,
    tsunami: &TsunamiFile,
    moving: &[Particle<K>],
    log: &mut Log,
) -> anyhow::Result<Wedge> {
    let bslope = tsunami
        .bslope
        .ok_or_else(|| anyhow::anyhow!("Tsunami_Landslide.txt:2: bslope is missing"))?;
    log.blank_both();
    log.both(&list_record(&[Item::S(
        "-- Opening Raichlen Wedge Input Files --",
    )]));
    log.blank_both();
    let name = legacy_format::deck::WEDGE_DATA;
    let text = read(dir, name)?;
    let mut r = legacy_format::listread::ListReader::new(name, &text);
    let n = r.int("the number of time measurements expects an integer")?;
    log.both(&list_record(&[
        Item::S("Number of time measurements, i_RBend "),
        Item::I(n),
    ]));
    let mut wd = Wedge {
        bslope,
        ..Default::default()
    };
    for _ in 0..n.max(0) {
        let v = r.reals::<f32>(2, "a wedge record expects time, x (cm)")?;
        wd.rbtime.push(v[0]);
        wd.rbxpos.push(v[1] * 0.01);
    }
    wd.x0 = moving.iter().map(|q| q.x.to_f32()).collect();
    wd.z0 = moving.iter().map(|q| q.z.to_f32()).collect();
    log.both(&list_record(&[Item::S("Wedge info loaded")]));
    log.blank_both();
    Ok(wd)
}

/// Checks the floating bodies' particle ranges (each body ends at or after the previous one,
/// within the boundary particles) and returns `nbfm`, the first body particle (0-based).
fn body_range<K>(
    bodies: &FloatingBodiesFile<K>,
    bodies_file: &str,
    nb: usize,
    log: &mut Log,
) -> anyhow::Result<usize> {
    let nbfm = bodies.nbfm;
    if nbfm < 0 || nbfm as usize > nb {
        bail!("{bodies_file}:2: nbfm = {nbfm} must lie in 0..=nb ({nb})");
    }
    let mut last = nbfm;
    for (k, b) in bodies.bodies.iter().enumerate() {
        if b.num_fb != k as i32 + 1 {
            bail!(
                "{bodies_file}: body {} is numbered {}; the bodies must be numbered 1, 2, ... in order",
                k + 1,
                b.num_fb
            );
        }
        if b.nb_fb < last || b.nb_fb as usize > nb {
            bail!(
                "{bodies_file}: body {} ends at particle {}, expected {}..={nb}",
                k + 1,
                b.nb_fb,
                last
            );
        }
        last = b.nb_fb;
    }
    log.out("");
    log.out(&list_record(&[Item::S(
        "-- Opening Floating Body Input Files --",
    )]));
    log.out(&list_record(&[
        Item::S("Number of Floating Bodies, num_FB "),
        Item::I(bodies.bodies.len() as i32),
    ]));
    Ok(nbfm as usize)
}

/// The lines naming the particle file the run starts from.
fn log_reading(log: &mut Log, ind: &Indat, name_ini: &str, dt: f32) {
    log.out(&list_record(&[Item::S(&char_n(name_ini, 40))]));
    log.sph(&list_record(&[
        Item::S("i_restartRun "),
        Item::I(ind.i_restart_run),
    ]));
    let reading = [
        Item::S("Reading in "),
        Item::S(&char_n(name_ini, 40)),
        Item::S(&char_n("NORMALS.init", 40)),
    ];
    log.sph(&list_record(&reading));
    log.sph(&list_record(&[Item::S("Using dt "), Item::R4(dt)]));
    log.out(&list_record(&[Item::S(" ")]));
    log.out(&list_record(&[
        Item::S("i_restartRun "),
        Item::I(ind.i_restart_run),
    ]));
    log.out(&list_record(&reading));
    log.out(&list_record(&[Item::S("Using dt "), Item::R4(dt)]));
}

/// The kernel's constants, with their sph.out lines; an unknown `i_kernel` is refused.
fn kernel_of(log: &mut Log, i_kernel: i32, h: f32, pi: f32) -> anyhow::Result<KernelConsts> {
    log.sph("  ");
    log.sph(&list_record(&[Item::S(" -- Kernel Information --")]));
    log.sph(&list_record(&[
        Item::S("Kernel Choice = "),
        Item::I(i_kernel),
    ]));
    log.sph("  ");
    let Some((kc, klines)) = kernel_consts(i_kernel, h, pi) else {
        bail!(
            "INDAT line 1: i_kernel={} is not a valid option (1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland, 6 quintic spline)",
            i_kernel
        );
    };
    for l in &klines {
        log.sph(l);
    }
    Ok(kc)
}

/// `vnorm_mass` (of the lattice) and Monaghan's `1/beta_coef²`, `1/beta_coef` (0 for the
/// other walls), with the sph.out lines of the wall and filter options.
fn wall_constants(log: &mut Log, ind: &Indat) -> (f32, f32, f32) {
    if ind.ibc == 2 {
        log.both(&list_record(&[
            Item::S("ndt_DBCPerform "),
            Item::I(ind.ndt_dbc_perform),
        ]));
    }
    let vnorm_mass = match ind.lattice {
        1 => 1.0,
        2 => 0.5,
        _ => 0.0,
    };
    log.both(&list_record(&[
        Item::S("lattice    "),
        Item::I(ind.lattice),
    ]));
    log.both(&list_record(&[
        Item::S("vnorm_mass "),
        Item::R4(vnorm_mass),
    ]));
    let (one_over_beta_coef2, one_over_beta_coef) = if ind.ibc == 1 {
        let bc = ind.coef / 10.0;
        let bc2 = bc * bc;
        (1.0 / bc2, 1.0 / bc)
    } else {
        (0.0, 0.0)
    };
    if ind.i_density_filter > 0 {
        log.both(&list_record(&[
            Item::S("Initialising ndt_FilterPerform "),
            Item::I(ind.ndt_filter_perform),
        ]));
    }
    (vnorm_mass, one_over_beta_coef2, one_over_beta_coef)
}

/// INDAT, validated (its warnings on stderr when `warn`), with the options it selects and the
/// periodicity lines of sph.out.
fn read_indat(dir: &Path, log: &mut Log, warn: bool) -> anyhow::Result<(Indat, Options)> {
    let mut ind = Indat::parse("INDAT", &read(dir, "INDAT")?)?;
    let warnings = crate::validate::indat("INDAT", &ind)?;
    for w in warnings.iter().filter(|_| warn) {
        eprintln!("sphysics: warning: {w}");
    }
    if let Some(w) = crate::validate::inert_riemann(ind.i_riemann_solver, ind.ibc) {
        // SPHysics links the plain boundary routines: the run is the run without it
        eprintln!(
            "sphysics: warning: INDAT:{}: {w}",
            crate::validate::indat_line::I_RIEMANN_SOLVER
        );
        ind.i_riemann_solver = 0;
    }
    let options = Options::from_indat(&ind, false)?;
    log.blank_print();
    log.both(&list_record(&[Item::S("Periodicity ")]));
    log.both(&list_record(&[Item::S("i_periodicOBs")]));
    for (n, v) in ["X-Direction: ", "Y-Direction: ", "Z-Direction: "]
        .iter()
        .zip(ind.i_periodic_obs)
    {
        log.both(&list_record(&[Item::S(n), Item::I(v)]));
    }
    log.blank_print();
    crate::validate::indat_counts("INDAT", &ind)?;
    Ok((ind, options))
}
