//! The prompt-tree parser: one list-directed READ per prompt, in the order SPHYSICSgen_2D asks
//! them.
//!
//! Every prompt is one record (line). The line must hold every value the prompt needs; what
//! follows them is a comment. A short line, a value of the wrong kind or an option the generator
//! refuses is reported as `file:line: "<prompt>" expects <what>, found "<text>"`.

use super::*;
use crate::error::{FormatError, Result};
use crate::fortran::FortranReal;
use crate::listread::{found_value, parse_int, ListReader};

/// Parses a deck's text. `file` names it in errors.
pub fn parse_deck(file: &str, text: &str) -> Result<Case> {
    parse_deck_answers(file, text).map(|(case, _)| case)
}

/// One answer of a deck as the prompt tree read it: the prompt's name (as in the error
/// messages), the deck line that answered it and how many values the prompt takes from it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Answer {
    pub label: &'static str,
    pub line: usize,
    pub values: usize,
}

/// Parses a deck's text and lists the answers it read, in deck order (`sphysics study` finds
/// the line of a named answer this way).
pub fn parse_deck_answers(file: &str, text: &str) -> Result<(Case, Vec<Answer>)> {
    let mut d = Deck {
        r: ListReader::new(file, text),
        answers: Vec::new(),
    };
    let case = d.case()?;
    Ok((case, d.answers))
}

/// Parses a deck's text and says on which line each prompt was answered.
pub fn parse_deck_lines(file: &str, text: &str) -> Result<(Case, super::DeckLines)> {
    let (case, answers) = parse_deck_answers(file, text)?;
    Ok((
        case,
        super::DeckLines {
            file: file.to_string(),
            answers,
        },
    ))
}

/// Reads and parses a deck file.
pub fn parse_deck_file(path: &std::path::Path) -> Result<Case> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| FormatError::new(&name, 0, "a readable deck", e.to_string()))?;
    parse_deck(&name, &text)
}

/// The most floating bodies the generator holds (`num_FB_max`).
const MAX_FLOATING_BODIES: usize = 40;
/// The most trapezoids the generator holds (`n_trapezoid_max`).
const MAX_TRAPEZOIDS: usize = 2;
/// The most wavemaker frequencies the generator holds (`Period(100)`).
const MAX_FREQUENCIES: i32 = 100;
/// Length of the paddle file name variable (CHARACTER*40).
const PADDLE_NAME_LEN: usize = 40;

/// The kind of one value of a record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ty {
    Int,
    Real,
    Name,
}

impl Ty {
    fn one(self) -> &'static str {
        match self {
            Ty::Int => "an integer",
            Ty::Real => "a real",
            Ty::Name => "a file name",
        }
    }
    fn many(self) -> &'static str {
        match self {
            Ty::Int => "integers",
            Ty::Real => "reals",
            Ty::Name => "file names",
        }
    }
}

/// "an integer", "2 reals", "a real and an integer".
fn describe(tys: &[Ty]) -> String {
    if tys.len() == 1 {
        tys[0].one().to_string()
    } else if tys.iter().all(|t| *t == tys[0]) {
        format!("{} {}", tys.len(), tys[0].many())
    } else {
        let parts: Vec<&str> = tys.iter().map(|t| t.one()).collect();
        let (last, head) = parts.split_last().expect("non-empty");
        format!("{} and {}", head.join(", "), last)
    }
}

/// "1 (Gaussian), 2 (quadratic) or 5 (Wendland)".
fn describe_options(valid: &[(i32, &str)]) -> String {
    let parts: Vec<String> = valid.iter().map(|(v, n)| format!("{v} ({n})")).collect();
    match parts.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, head)) => format!("{} or {}", head.join(", "), last),
    }
}

/// One record that holds (at least) the values its prompt needs, each of the right kind.
struct Rec<'a> {
    label: &'static str,
    line: usize,
    toks: Vec<&'a str>,
}

impl Rec<'_> {
    fn int(&self, k: usize) -> i32 {
        parse_int(self.toks[k]).expect("checked when read")
    }
    fn real<T: FortranReal>(&self, k: usize) -> T {
        T::parse_field(self.toks[k]).expect("checked when read")
    }
}

struct Deck<'a> {
    r: ListReader<'a>,
    /// every record read so far
    answers: Vec<Answer>,
}

impl<'a> Deck<'a> {
    /// Reads the next record for prompt `label`, which needs values of kinds `tys`.
    fn rec(&mut self, label: &'static str, tys: &[Ty]) -> Result<Rec<'a>> {
        let expects = format!("{label:?} expects {}", describe(tys));
        let (line, toks) = self.r.record(tys.len(), &expects)?;
        self.answers.push(Answer {
            label,
            line,
            values: tys.len(),
        });
        if toks.len() < tys.len() {
            let text = self.r.line_text(line);
            let text: Vec<&str> = text.split_whitespace().collect();
            let found = if text.is_empty() {
                "an empty line".to_string()
            } else {
                format!("{:?}", text.join(" "))
            };
            return Err(FormatError::new(self.r.file(), line, expects, found));
        }
        for (tok, ty) in toks.iter().zip(tys) {
            let ok = match ty {
                Ty::Int => parse_int(tok).is_some(),
                Ty::Real => f64::parse_field(tok).is_some(),
                Ty::Name => !tok.is_empty(),
            };
            if !ok {
                // a null value (`0.03,,0.03`) would leave the variable as it was: refused, with
                // the line, since an empty item alone does not say where it is
                let found = if tok.is_empty() {
                    let text: Vec<&str> = self.r.line_text(line).split_whitespace().collect();
                    format!("{} in {:?}", found_value(tok), text.join(" "))
                } else {
                    found_value(tok)
                };
                return Err(FormatError::new(self.r.file(), line, expects, found));
            }
            // a real beyond single precision (1e300) would become infinite in the REAL
            // variables and in INDAT, which no run can read back
            if *ty == Ty::Real && f64::parse_field(tok).is_some_and(|v| v.abs() > f32::MAX as f64) {
                return Err(FormatError::new(
                    self.r.file(),
                    line,
                    format!("{label:?} expects reals of magnitude up to 3.4e38 (single precision)"),
                    format!("{tok:?}"),
                ));
            }
        }
        Ok(Rec { label, line, toks })
    }

    /// The error for value `k` of `rec`, which should have been `expects`.
    fn refuse(&self, rec: &Rec, k: usize, expects: impl std::fmt::Display) -> FormatError {
        FormatError::new(
            self.r.file(),
            rec.line,
            format!("{:?} expects {expects}", rec.label),
            format!("{:?}", rec.toks[k]),
        )
    }

    fn int(&mut self, label: &'static str) -> Result<i32> {
        Ok(self.rec(label, &[Ty::Int])?.int(0))
    }

    fn int_rec(&mut self, label: &'static str) -> Result<(i32, Rec<'a>)> {
        let rec = self.rec(label, &[Ty::Int])?;
        Ok((rec.int(0), rec))
    }

    fn real<T: FortranReal>(&mut self, label: &'static str) -> Result<T> {
        Ok(self.rec(label, &[Ty::Real])?.real(0))
    }

    fn real2<T: FortranReal>(&mut self, label: &'static str) -> Result<(T, T)> {
        let rec = self.rec(label, &[Ty::Real, Ty::Real])?;
        Ok((rec.real(0), rec.real(1)))
    }

    /// An integer that must be one of `valid`.
    fn option(&mut self, label: &'static str, valid: &[(i32, &str)]) -> Result<i32> {
        let (v, rec) = self.int_rec(label)?;
        if valid.iter().any(|(o, _)| *o == v) {
            Ok(v)
        } else {
            Err(self.refuse(&rec, 0, describe_options(valid)))
        }
    }

    /// An [`option`](Self::option) whose answers each stand for a value: `valid` pairs every
    /// accepted number with its description and that value.
    fn choice<T: Copy>(&mut self, label: &'static str, valid: &[(i32, &str, T)]) -> Result<T> {
        let options: Vec<(i32, &str)> = valid.iter().map(|&(o, d, _)| (o, d)).collect();
        let v = self.option(label, &options)?;
        Ok(valid
            .iter()
            .find(|(o, _, _)| *o == v)
            .expect("an accepted option")
            .2)
    }

    /// A count of repeated items, `0..=max`.
    fn count(&mut self, label: &'static str, max: i32) -> Result<usize> {
        let (v, rec) = self.int_rec(label)?;
        if (0..=max).contains(&v) {
            Ok(v as usize)
        } else {
            let range = if max == i32::MAX {
                "a count of 0 or more".to_string()
            } else {
                format!("a count from 0 to {max}")
            };
            Err(self.refuse(&rec, 0, range))
        }
    }

    fn case(&mut self) -> Result<Case> {
        let restart = self.restart_mode()?;
        let kernel = self.kernel()?;
        let algorithm = self.algorithm()?;
        let mut density_filter = self.choice(
            "Density filter",
            &[
                (0, "none", DensityFilter::None),
                (1, "Shepard", DensityFilter::Shepard),
                (2, "MLS", DensityFilter::Mls),
            ],
        )?;
        let ndt_filter_perform = if density_filter != DensityFilter::None {
            self.int("Filter interval ndt_FilterPerform")?
        } else {
            0
        };
        let kernel_correction = self.choice(
            "Kernel correction",
            &[
                (0, "none", KernelCorrection::None),
                (1, "kernel correction", KernelCorrection::Kernel),
                (2, "gradient kernel correction", KernelCorrection::Gradient),
            ],
        )?;
        let (i_viscos, viscosity) = self.viscosity()?;
        let i_vort = self.int("Vorticity output")?;
        let i_eos = self.option(
            "Equation of state",
            &[(1, "Tait"), (2, "ideal gas"), (3, "Morris")],
        )?;
        let h_swl = self.real("Still water depth h_SWL")?;
        let coef = self.real(if i_eos == 2 {
            "Initial thermal energy TE0"
        } else {
            "Sound speed coefficient"
        })?;
        let eos = match i_eos {
            1 => EquationOfState::Tait { coef },
            2 => EquationOfState::IdealGas { te0: coef },
            _ => EquationOfState::Morris { coef },
        };
        let (ibc, boundary) = self.boundary(&algorithm)?;
        let i_geometry = self.option(
            "Geometry",
            &[(1, "box"), (2, "beach"), (3, "external file")],
        )?;
        let lattice = if i_geometry != 3 {
            self.int("Lattice")?
        } else {
            0
        };
        let geometry = match i_geometry {
            1 => Geometry::Box(self.box_geometry(ibc)?),
            2 => Geometry::Beach(self.beach_geometry(ibc)?),
            _ => Geometry::External,
        };
        let rec = self.rec("End time tmax, output interval out", &[Ty::Real, Ty::Real])?;
        let (tmax, out) = (rec.real(0), rec.real(1));
        let trec_ini = self.real("First output time trec_ini")?;
        let rec = self.rec(
            "Detailed recording step, start, end",
            &[Ty::Real, Ty::Real, Ty::Real],
        )?;
        let times = OutputTimes {
            tmax,
            out,
            trec_ini,
            dtrec_det: rec.real(0),
            t_sta_det: rec.real(1),
            t_end_det: rec.real(2),
        };
        let rec = self.rec("Time step dt, variable dt", &[Ty::Real, Ty::Int])?;
        let (dt, ivar_dt) = (rec.real(0), rec.int(1));
        let cfl_number = self.real("CFL number")?;
        let coefficient = self.real("Smoothing length coefficient")?;
        let riemann = self.riemann(i_viscos, &mut density_filter)?;
        let compiler = match self.int("Compiler")? {
            1 => Compiler::Gfortran,
            2 => Compiler::Ifort,
            3 => Compiler::WindowsIfort,
            n => Compiler::Ftn95(n),
        };
        let precision = self.choice(
            "Precision",
            &[
                (1, "single", Precision::Single),
                (2, "double", Precision::Double),
            ],
        )?;
        Ok(Case {
            restart,
            kernel,
            algorithm,
            density_filter,
            ndt_filter_perform,
            kernel_correction,
            viscosity,
            i_vort,
            eos,
            h_swl,
            boundary,
            geometry,
            lattice,
            times,
            dt,
            ivar_dt,
            cfl_number,
            coefficient,
            riemann,
            compiler,
            precision,
        })
    }

    /// The restart option.
    fn restart_mode(&mut self) -> Result<RestartMode> {
        self.choice(
            "Restart option",
            &[
                (0, "new run", RestartMode::New),
                (1, "restart", RestartMode::Restart),
                (
                    2,
                    "new run with checkpointing",
                    RestartMode::NewCheckpointing,
                ),
                (
                    3,
                    "restart with checkpointing",
                    RestartMode::RestartCheckpointing,
                ),
            ],
        )
    }

    /// The kernel.
    fn kernel(&mut self) -> Result<Kernel> {
        self.choice(
            "Kernel",
            &[
                (1, "Gaussian", Kernel::Gaussian),
                (2, "quadratic", Kernel::Quadratic),
                (3, "cubic spline", Kernel::CubicSpline),
                (5, "Wendland", Kernel::Wendland),
                (6, "quintic spline", Kernel::QuinticSpline),
            ],
        )
    }

    /// The time-stepping algorithm (with the Verlet interval).
    fn algorithm(&mut self) -> Result<Algorithm> {
        let algorithm = match self.option(
            "Time-stepping algorithm",
            &[
                (1, "predictor-corrector"),
                (2, "Verlet"),
                (3, "symplectic"),
                (4, "Beeman"),
            ],
        )? {
            1 => Algorithm::PredictorCorrector,
            2 => Algorithm::Verlet {
                ndt_verlet_perform: self
                    .int("Verlet corrective step interval ndt_VerletPerform")?,
            },
            3 => Algorithm::Symplectic,
            _ => Algorithm::Beeman,
        };
        Ok(algorithm)
    }

    /// The viscosity treatment (its number and its coefficient).
    fn viscosity(&mut self) -> Result<(i32, Viscosity)> {
        let i_viscos = self.option(
            "Viscosity treatment",
            &[(1, "artificial"), (2, "laminar"), (3, "laminar + SPS")],
        )?;
        let nu = self.real(if i_viscos == 1 {
            "Artificial viscosity alpha"
        } else {
            "Kinematic viscosity nu"
        })?;
        let viscosity = match i_viscos {
            1 => Viscosity::Artificial { alpha: nu },
            2 => Viscosity::Laminar { nu },
            _ => Viscosity::LaminarSps { nu },
        };
        Ok((i_viscos, viscosity))
    }

    /// The boundary type (its number and its parameter).
    fn boundary(&mut self, algorithm: &Algorithm) -> Result<(i32, BoundaryKind)> {
        let ibc = self.option(
            "Boundary type",
            &[(1, "repulsive force"), (2, "Dalrymple dynamic")],
        )?;
        let boundary = if ibc == 1 {
            BoundaryKind::Repulsive {
                visc_wall: self.real("Wall viscosity")?,
            }
        } else {
            let (mut n, rec) = self.int_rec("Dynamic boundary interval ndt_DBCPerform")?;
            if n == 0 {
                n = 1;
            }
            if matches!(algorithm, Algorithm::Verlet { .. }) && n != 1 {
                return Err(self.refuse(&rec, 0, "0 or 1 with the Verlet algorithm"));
            }
            BoundaryKind::Dynamic { ndt_dbc_perform: n }
        };
        Ok((ibc, boundary))
    }

    /// The Riemann solver (refused with artificial viscosity; it switches the density filter off).
    fn riemann(
        &mut self,
        i_viscos: i32,
        density_filter: &mut DensityFilter,
    ) -> Result<RiemannSolver> {
        let (i_riemann, rec) = self.int_rec("Riemann solver")?;
        let valid = [(0, "none"), (1, "conservative"), (2, "non-conservative")];
        if !valid.iter().any(|(o, _)| *o == i_riemann) {
            return Err(self.refuse(&rec, 0, describe_options(&valid)));
        }
        let riemann = if i_riemann > 0 {
            if i_viscos == 1 {
                return Err(self.refuse(&rec, 0, "0 (none) with artificial viscosity"));
            }
            // The generator switches the filter off here (and INDAT records that), but keeps
            // ndt_FilterPerform as it was answered.
            *density_filter = DensityFilter::None;
            let rec = self.rec("TVD switch, limiter beta_lim", &[Ty::Int, Ty::Real])?;
            let (i_tvd, beta_lim) = (rec.int(0), rec.real(1));
            if i_riemann == 1 {
                RiemannSolver::Conservative { i_tvd, beta_lim }
            } else {
                RiemannSolver::NonConservative { i_tvd, beta_lim }
            }
        } else {
            RiemannSolver::None
        };
        Ok(riemann)
    }

    fn periodicity(&mut self, beach: bool) -> Result<[i32; 3]> {
        let rec = self.rec("Periodicity x,y,z", &[Ty::Int, Ty::Int, Ty::Int])?;
        let p = [rec.int(0), rec.int(1), rec.int(2)];
        if beach {
            for k in [0, 2] {
                if p[k] == 1 {
                    return Err(self.refuse(&rec, k, "0 in x and z on a beach"));
                }
            }
        }
        for (k, v) in p.iter().enumerate() {
            if *v != 0 && *v != 1 {
                return Err(self.refuse(&rec, k, "0 (closed) or 1 (periodic) in each direction"));
            }
        }
        Ok(p)
    }

    fn box_geometry(&mut self, ibc: i32) -> Result<BoxGeometry> {
        let (vlx, vlz) = self.real2("Box size vlx,vlz")?;
        let (dx, dz) = self.real2("Spacing dx,dz")?;
        let beta_deg = self.real("Floor slope beta (deg)")?;
        let periodic = self.periodicity(false)?;
        let mut walls = Vec::new();
        let mut more = self.int("Add inner wall")?;
        while more == 1 {
            let x_wall = self.real("Inner wall x")?;
            let z_wall = self.real("Inner wall height")?;
            walls.push(Wall { x_wall, z_wall });
            more = self.int("Add another inner wall")?;
        }
        let mut objects = Objects::default();
        self.obstacles(ibc, &mut objects)?;
        objects.wavemaker_answer = self.int("Add wavemaker")?;
        self.wavemakers(&mut objects)?;
        self.gates(&mut objects)?;
        self.floating_bodies(&mut objects)?;
        let fluid = self.box_fluid()?;
        Ok(BoxGeometry {
            vlx,
            vlz,
            dx,
            dz,
            beta_deg,
            periodic,
            walls,
            objects,
            fluid,
        })
    }

    /// The wavemakers after the first answer (`objects.wavemaker_answer`): one more for every
    /// answer of 1, the last answer kept in `objects.wavemaker_last_answer`.
    fn wavemakers(&mut self, objects: &mut Objects) -> Result<()> {
        let mut more = objects.wavemaker_answer;
        while more == 1 {
            let w = self.wavemaker()?;
            objects.wavemakers.push(w);
            more = self.int("Add another wavemaker")?;
        }
        objects.wavemaker_last_answer = more;
        Ok(())
    }

    fn beach_geometry(&mut self, ibc: i32) -> Result<BeachGeometry> {
        let (vlx, vlz) = self.real2("Tank size vlx,vlz")?;
        let (dx, dz) = self.real2("Spacing dx,dz")?;
        let vlx1 = self.real("Flat bed length vlx1")?;
        let beta_deg = self.real("Beach slope beta (deg)")?;
        let periodic = self.periodicity(true)?;
        let mut objects = Objects {
            wavemaker_answer: self.int("Wavemaker instead of left wall")?,
            ..Objects::default()
        };
        self.obstacles(ibc, &mut objects)?;
        self.wavemakers(&mut objects)?;
        self.gates(&mut objects)?;
        let (wedge_answer, rec) = self.int_rec("Add sliding wedge")?;
        let wedge = if wedge_answer == 1 {
            if objects.wavemaker_answer == 1 {
                return Err(self.refuse(&rec, 0, "0 when the beach has a wavemaker"));
            }
            let big_delta = self.real("Wedge top above still water")?;
            let specific_weight = self.real("Wedge specific weight")?;
            let rec = self.rec(
                "Wedge length, height, width",
                &[Ty::Real, Ty::Real, Ty::Real],
            )?;
            let dxw_dzw = if ibc == 1 {
                Some(self.real2("Wedge spacing dxW,dzW")?)
            } else {
                None
            };
            Some(Wedge {
                big_delta,
                specific_weight,
                block_length: rec.real(0),
                block_height: rec.real(1),
                block_width: rec.real(2),
                dxw_dzw,
            })
        } else {
            None
        };
        self.floating_bodies(&mut objects)?;
        let water_flat = if self.int("Water over the flat bed")? == 1 {
            Some(self.fill_region()?)
        } else {
            None
        };
        let water_slope = if self.int("Water over the slope")? == 1 {
            Some(self.fill_region()?)
        } else {
            None
        };
        let wave = if self.int("Solitary wave")? == 1 {
            let (xx_min, xx_max) = self.real2("Solitary wave x range")?;
            let (yy_min, yy_max) = self.real2("Solitary wave y range (unprompted)")?;
            let zz_min = self.real("Solitary wave bottom z")?;
            let depth = self.real("Solitary wave depth")?;
            let amplitude = self.real("Solitary wave amplitude")?;
            let x0 = self.real("Solitary wave crest x0")?;
            Some(SolitaryWave {
                xx_min,
                xx_max,
                yy_min,
                yy_max,
                zz_min,
                depth,
                amplitude,
                x0,
            })
        } else {
            None
        };
        Ok(BeachGeometry {
            vlx,
            vlz,
            dx,
            dz,
            vlx1,
            beta_deg,
            periodic,
            objects,
            wedge_answer,
            wedge,
            water_flat,
            water_slope,
            wave,
        })
    }

    fn obstacles(&mut self, ibc: i32, objects: &mut Objects) -> Result<()> {
        objects.obstacle_answer = self.int("Add obstacle")?;
        let mut more = objects.obstacle_answer;
        let mut trapezoids = 0;
        while more == 1 {
            let (shape, rec) = self.int_rec("Obstacle shape")?;
            match shape {
                1 => {
                    let (kind, rec) = self.int_rec("Obstacle kind")?;
                    let kind = match kind {
                        1 if ibc == 1 => {
                            return Err(self.refuse(
                                &rec,
                                0,
                                "2 (hollow with solid walls) with repulsive boundaries",
                            ))
                        }
                        1 => ObstacleKind::Solid,
                        2 => ObstacleKind::Hollow,
                        _ => {
                            return Err(self.refuse(
                                &rec,
                                0,
                                describe_options(&[(1, "solid"), (2, "hollow with solid walls")]),
                            ))
                        }
                    };
                    let ndens = self.int("Obstacle point density ndens")?;
                    let (xx_min, xx_max) = self.real2("Obstacle x range")?;
                    let (zz_min, zz_max) = self.real2("Obstacle z range")?;
                    let slope_deg = self.real("Obstacle slope (deg)")?;
                    objects.obstacles.push(Obstacle::Rectangle(RectObstacle {
                        kind,
                        ndens,
                        xx_min,
                        xx_max,
                        zz_min,
                        zz_max,
                        slope_deg,
                    }));
                }
                2 if trapezoids >= MAX_TRAPEZOIDS => {
                    return Err(self.refuse(
                        &rec,
                        0,
                        format!("1 (rectangular) after {MAX_TRAPEZOIDS} trapezoids, the most the generator holds"),
                    ))
                }
                2 => {
                    trapezoids += 1;
                    let a = self.real2("Trapezoid start x,z")?;
                    let b = self.real2("Trapezoid top start x,z")?;
                    let c = self.real2("Trapezoid top end x,z")?;
                    let d = self.real2("Trapezoid end x,z")?;
                    objects.obstacles.push(Obstacle::Trapezoid {
                        corners: [a, b, c, d],
                    });
                }
                _ => {
                    return Err(self.refuse(
                        &rec,
                        0,
                        describe_options(&[(1, "rectangular"), (2, "trapezoid")]),
                    ))
                }
            }
            more = self.int("Add another obstacle")?;
        }
        Ok(())
    }

    fn wavemaker(&mut self) -> Result<Wavemaker> {
        let i_paddle = self.option(
            "Paddle type",
            &[
                (1, "piston"),
                (2, "piston-flap"),
                (3, "piston with motion file"),
            ],
        )?;
        let x_paddle_centre = self.real("Paddle centre x")?;
        let paddle = match i_paddle {
            1 => PaddleType::Piston,
            2 => {
                let paddle_swl = self.real("Paddle still water level")?;
                let flap_length = self.real("Flap pivot depth flap_length")?;
                PaddleType::PistonFlap {
                    paddle_swl,
                    flap_length,
                }
            }
            _ => {
                let rec = self.rec("Paddle motion file", &[Ty::Name])?;
                let file_name = paddle_name(rec.toks[0]);
                let paddle_swl = self.real("Paddle still water level")?;
                PaddleType::File {
                    file_name,
                    paddle_swl,
                }
            }
        };
        let (zz_min, zz_max) = self.real2("Paddle z range")?;
        let t_wavemaker = self.real("Wavemaker start time")?;
        let nfreq = self.count("Number of frequencies", MAX_FREQUENCIES)?;
        let mut frequencies = Vec::with_capacity(nfreq);
        for _ in 0..nfreq {
            let amplitude_or_stroke = match i_paddle {
                1 => self.real("Paddle amplitude")?,
                2 => self.real("Paddle stroke")?,
                _ => self.real("Paddle stroke (zero for a motion file)")?,
            };
            let period = self.real("Wave period")?;
            let phase = self.real("Wave phase")?;
            let tw_initial = self.real("Frequency start time")?;
            frequencies.push(PaddleFrequency {
                amplitude_or_stroke,
                period,
                phase,
                tw_initial,
            });
        }
        Ok(Wavemaker {
            paddle,
            x_paddle_centre,
            zz_min,
            zz_max,
            t_wavemaker,
            frequencies,
        })
    }

    fn gates(&mut self, objects: &mut Objects) -> Result<()> {
        objects.gate_answer = self.int("Add gate")?;
        let mut more = objects.gate_answer;
        while more == 1 {
            let x_wall = self.real("Gate x")?;
            let (zz_min, zz_max) = self.real2("Gate z range")?;
            let (vx_gate, vz_gate) = self.real2("Gate velocity vx,vz")?;
            let t_gate = self.real("Gate start time")?;
            objects.gates.push(Gate {
                x_wall,
                zz_min,
                zz_max,
                vx_gate,
                vz_gate,
                t_gate,
            });
            more = self.int("Add another gate")?;
        }
        Ok(())
    }

    fn floating_bodies(&mut self, objects: &mut Objects) -> Result<()> {
        let (first, mut rec) = self.int_rec("Add floating body")?;
        objects.floating_answer = first;
        let mut more = first;
        while more == 1 {
            if objects.floating_bodies.len() >= MAX_FLOATING_BODIES {
                return Err(self.refuse(
                    &rec,
                    0,
                    format!("0 after {MAX_FLOATING_BODIES} bodies, the most the generator holds"),
                ));
            }
            let kind = self.option("Floating body type", &[(1, "square"), (2, "Antifer")])?;
            let shape = if kind == 1 {
                let (x_dim, z_dim) = self.real2("Body size x,z")?;
                FloatingShape::Square { x_dim, z_dim }
            } else {
                let r = self.rec(
                    "Antifer bottom, top, height",
                    &[Ty::Real, Ty::Real, Ty::Real],
                )?;
                let (bottom, top, height) = (r.real(0), r.real(1), r.real(2));
                FloatingShape::Antifer {
                    bottom,
                    top,
                    height,
                    x_dim: bottom,
                    z_dim: height,
                }
            };
            let specific_weight = self.real("Body specific weight")?;
            let (x_bottom_left, z_bottom_left) = self.real2("Body bottom-left corner x,z")?;
            let (x_diff, z_diff) = self.real2("Body centre-of-gravity shift x,z")?;
            let (u, w) = self.real2("Body velocity u,w")?;
            let (angle_deg, omega) = self.real2("Body angle (deg), rotation rate")?;
            let friction_coeff = self.real("Body friction coefficient")?;
            objects.floating_bodies.push(FloatingBody {
                shape,
                specific_weight,
                x_bottom_left,
                z_bottom_left,
                x_diff,
                z_diff,
                u,
                w,
                angle_deg,
                omega,
                friction_coeff,
            });
            (more, rec) = self.int_rec("Add another floating body")?;
        }
        Ok(())
    }

    fn fill_region(&mut self) -> Result<FillRegion> {
        let (xx_min, xx_max) = self.real2("Fill region x range")?;
        let (zz_min, zz_max) = self.real2("Fill region z range")?;
        Ok(FillRegion {
            xx_min,
            xx_max,
            zz_min,
            zz_max,
        })
    }

    fn box_fluid(&mut self) -> Result<BoxFluid> {
        let initial = self.option(
            "Initial fluid",
            &[(1, "set of particles"), (2, "fill regions"), (3, "drop")],
        )?;
        Ok(match initial {
            1 => {
                let number = self.count("Number of set particles", i32::MAX)?;
                let mut set = Vec::new();
                for _ in 0..number {
                    let (x, z) = self.real2("Set particle position x,z")?;
                    let (u, w) = self.real2("Set particle velocity u,w")?;
                    set.push(SetParticle { x, z, u, w });
                }
                BoxFluid::Set(set)
            }
            2 => {
                let i_correct_pb = self.int("Correct boundary pressure")?;
                let mut regions = vec![self.fill_region()?];
                while self.int("Fill another region")? == 1 {
                    regions.push(self.fill_region()?);
                }
                BoxFluid::Fill {
                    i_correct_pb,
                    regions,
                }
            }
            _ => {
                let (x_cen, z_cen) = self.real2("Drop centre x,z")?;
                let radius = self.real("Drop radius")?;
                let (u, w) = self.real2("Drop velocity u,w")?;
                BoxFluid::Drop {
                    x_cen,
                    z_cen,
                    radius,
                    u,
                    w,
                }
            }
        })
    }
}

/// A list-directed character item: quotes removed (a doubled quote inside stands for one),
/// then cut to the variable's 40 characters.
fn paddle_name(tok: &str) -> String {
    let s = match tok.chars().next() {
        Some(q @ ('\'' | '"')) if tok.len() >= 2 && tok.ends_with(q) => {
            let inner = &tok[1..tok.len() - 1];
            let double: String = [q, q].iter().collect();
            inner.replace(&double, &q.to_string())
        }
        _ => tok.to_string(),
    };
    s.chars().take(PADDLE_NAME_LEN).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn descriptions() {
        assert_eq!(describe(&[Ty::Int]), "an integer");
        assert_eq!(describe(&[Ty::Real, Ty::Real]), "2 reals");
        assert_eq!(describe(&[Ty::Real, Ty::Int]), "a real and an integer");
        assert_eq!(
            describe_options(&[(1, "a"), (2, "b"), (5, "c")]),
            "1 (a), 2 (b) or 5 (c)"
        );
        assert_eq!(describe_options(&[(1, "a")]), "1 (a)");
    }

    #[test]
    fn names() {
        assert_eq!(paddle_name("Paddle.dat"), "Paddle.dat");
        assert_eq!(paddle_name("'it''s.dat'"), "it's.dat");
        assert_eq!(paddle_name(&"x".repeat(50)).len(), 40);
    }
}
