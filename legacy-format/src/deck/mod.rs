//! The SPHYSICSgen_2D deck (`CaseN.txt`): its prompt tree as a typed [`Case`].
//!
//! Values keep the Fortran variable's type (f32 for implicit REAL, f64 where the generator
//! declares DOUBLE PRECISION). Where the original writes the raw answer to a file (the first
//! "add obstacle?" answer goes to `obstacle`, and so on), the raw integer is kept beside the
//! typed list.

pub mod parse;

pub use crate::indat::OutputTimes;
pub use parse::{parse_deck, parse_deck_answers, parse_deck_file, parse_deck_lines, Answer};

/// Where each prompt of a deck was answered, in reading order (from [`parse_deck_lines`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DeckLines {
    /// the deck's name as given to the parser
    pub file: String,
    pub answers: Vec<Answer>,
}

impl DeckLines {
    /// The line of the `nth` (0-based) answer to the prompt `label`.
    pub fn nth(&self, label: &str, nth: usize) -> Option<usize> {
        self.answers
            .iter()
            .filter(|a| a.label == label)
            .nth(nth)
            .map(|a| a.line)
    }
    /// The line of the first answer to `label`.
    pub fn line(&self, label: &str) -> Option<usize> {
        self.nth(label, 0)
    }
}

/// Prompt 1: `i_restartRun`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RestartMode {
    /// 0: new run
    New = 0,
    /// 1: restart from RESTART
    Restart = 1,
    /// 2: new run with checkpointing
    NewCheckpointing = 2,
    /// 3: restart with checkpointing
    RestartCheckpointing = 3,
}

/// Prompt 2: `i_kernel`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kernel {
    Gaussian = 1,
    Quadratic = 2,
    CubicSpline = 3,
    Wendland = 5,
    /// 6: quintic spline (M6), reaching 3h (not in the Fortran)
    QuinticSpline = 6,
}

/// Prompt 3 (and 3a): `i_algorithm`, `ndt_VerletPerform`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    PredictorCorrector,
    Verlet { ndt_verlet_perform: i32 },
    Symplectic,
    Beeman,
}

/// Prompt 4: `i_densityFilter` (`ndt_FilterPerform` is kept in [`Case::ndt_filter_perform`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DensityFilter {
    None = 0,
    Shepard = 1,
    Mls = 2,
}

/// Prompt 5: `i_kernelcorrection`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KernelCorrection {
    None = 0,
    /// 1: kernel correction (KC)
    Kernel = 1,
    /// 2: gradient kernel correction (KGC)
    Gradient = 2,
}

/// Prompts 6–7: `i_viscos`, `viscos_val`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viscosity {
    /// 1: artificial, `alpha`
    Artificial { alpha: f32 },
    /// 2: laminar, kinematic `nu`
    Laminar { nu: f32 },
    /// 3: laminar + SPS turbulence, kinematic `nu`
    LaminarSps { nu: f32 },
}

/// Prompts 9, 11a/11b: `i_EoS` with `coef` or `TE0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EquationOfState {
    /// 1: Tait, sound-speed coefficient `coef`
    Tait { coef: f32 },
    /// 2: ideal gas, initial thermal energy `te0`
    IdealGas { te0: f32 },
    /// 3: Morris, sound-speed coefficient `coef`
    Morris { coef: f32 },
}

/// Prompt 12 (and 12a/12b): `IBC`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BoundaryKind {
    /// 1: Monaghan–Kos repulsive forces with wall viscosity `visc_wall`
    Repulsive { visc_wall: f32 },
    /// 2: Dalrymple dynamic boundaries, density updated every `ndt_dbc_perform` steps
    /// (an answer of 0 is stored as 1, as the generator does)
    Dynamic { ndt_dbc_perform: i32 },
}

/// Prompt 21: `iRiemannSolver` (and 21a `iTVD, beta_lim`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RiemannSolver {
    None,
    /// 1: conservative (Vila)
    Conservative {
        i_tvd: i32,
        beta_lim: f32,
    },
    /// 2: non-conservative (Parshikov)
    NonConservative {
        i_tvd: i32,
        beta_lim: f32,
    },
}

/// Prompt 22: `i_compile_opt`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compiler {
    Gfortran,
    Ifort,
    WindowsIfort,
    /// anything else: Silverfrost FTN95 (the raw answer is kept)
    Ftn95(i32),
}

/// Prompt 23: `i_Precision` of positions in the solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Precision {
    Single,
    Double,
}

/// An inner wall (`wall`, BOX only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wall {
    pub x_wall: f64,
    pub z_wall: f64,
}

/// Rectangular obstacle kind (`iopt_kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObstacleKind {
    Solid = 1,
    Hollow = 2,
}

/// The answers of one rectangular obstacle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectObstacle {
    pub kind: ObstacleKind,
    pub ndens: i32,
    pub xx_min: f64,
    pub xx_max: f64,
    pub zz_min: f64,
    pub zz_max: f64,
    /// degrees, as read
    pub slope_deg: f32,
}

/// An obstacle, in deck order.
#[derive(Debug, Clone, PartialEq)]
pub enum Obstacle {
    Rectangle(RectObstacle),
    /// four (x, z) corners: start, start of top, end of top, end
    Trapezoid {
        corners: [(f32, f32); 4],
    },
}

/// Wavemaker paddle type and its type-specific answers.
#[derive(Debug, Clone, PartialEq)]
pub enum PaddleType {
    /// 1: piston
    Piston,
    /// 2: piston-flap
    PistonFlap { paddle_swl: f32, flap_length: f32 },
    /// 3: piston with prescribed motion read from a file; `x_paddle_start` is the x of the
    /// file's first line (read by the generator)
    File { file_name: String, paddle_swl: f32 },
}

/// One frequency component of a wavemaker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddleFrequency {
    /// type 1: amplitude `A_wavemaker`; types 2/3: the `stroke` answer
    pub amplitude_or_stroke: f32,
    pub period: f32,
    pub phase: f32,
    pub tw_initial: f32,
}

/// A wavemaker (`wavemaker`).
#[derive(Debug, Clone, PartialEq)]
pub struct Wavemaker {
    pub paddle: PaddleType,
    pub x_paddle_centre: f32,
    pub zz_min: f64,
    pub zz_max: f64,
    pub t_wavemaker: f32,
    pub frequencies: Vec<PaddleFrequency>,
}

/// A moving gate (`gate`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gate {
    pub x_wall: f64,
    pub zz_min: f64,
    pub zz_max: f64,
    pub vx_gate: f32,
    pub vz_gate: f32,
    pub t_gate: f32,
}

/// The Raichlen sliding wedge (BEACH only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wedge {
    pub big_delta: f32,
    pub specific_weight: f32,
    pub block_length: f32,
    pub block_height: f32,
    pub block_width: f32,
    /// `dxW, dzW`: only read when IBC = 1 (otherwise the wedge uses dx, dz)
    pub dxw_dzw: Option<(f64, f64)>,
}

/// Shape of a floating body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FloatingShape {
    /// 1: rectangle `x_dim × z_dim`
    Square { x_dim: f32, z_dim: f32 },
    /// 2: Antifer block: `bottom, top, height` on one line. The generator does not ask for
    /// the outline: it sets `x_dim = bottom` and `z_dim = height`, and so does the parser.
    Antifer {
        bottom: f32,
        top: f32,
        height: f32,
        x_dim: f32,
        z_dim: f32,
    },
}

/// A floating body (`FloatingBodies_Particles`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloatingBody {
    pub shape: FloatingShape,
    pub specific_weight: f32,
    pub x_bottom_left: f32,
    pub z_bottom_left: f32,
    pub x_diff: f32,
    pub z_diff: f32,
    pub u: f32,
    pub w: f32,
    /// degrees, as read
    pub angle_deg: f32,
    pub omega: f32,
    pub friction_coeff: f32,
}

/// A rectangular fill region (`fill_part`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FillRegion {
    pub xx_min: f64,
    pub xx_max: f64,
    pub zz_min: f64,
    pub zz_max: f64,
}

/// One particle of `set` (initial = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetParticle {
    pub x: f64,
    pub z: f64,
    pub u: f32,
    pub w: f32,
}

/// BOX fluid initial condition (`initial`).
#[derive(Debug, Clone, PartialEq)]
pub enum BoxFluid {
    /// 1: particles given one by one
    Set(Vec<SetParticle>),
    /// 2: fill regions (`i_correct_pb`, then the regions in order)
    Fill {
        i_correct_pb: i32,
        regions: Vec<FillRegion>,
    },
    /// 3: a circular drop
    Drop {
        x_cen: f64,
        z_cen: f64,
        radius: f64,
        u: f32,
        w: f32,
    },
}

/// Solitary wave (BEACH only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolitaryWave {
    pub xx_min: f64,
    pub xx_max: f64,
    pub yy_min: f32,
    pub yy_max: f32,
    pub zz_min: f64,
    pub depth: f32,
    pub amplitude: f32,
    pub x0: f32,
}

/// The objects common to BOX and BEACH, in generation order, with the raw first answers that
/// the generator writes to the side files.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Objects {
    /// first "add obstacle?" answer (line 1 of `obstacle`)
    pub obstacle_answer: i32,
    pub obstacles: Vec<Obstacle>,
    /// first "add wavemaker?" answer (BOX) or the BEACH announcement (line 1 of `wavemaker`)
    pub wavemaker_answer: i32,
    pub wavemakers: Vec<Wavemaker>,
    /// the final value of the wavemaker loop variable: the last "another wavemaker?" answer, or
    /// the first answer when no wavemaker was added. In BOX this overwrites `iopt_wavemaker`
    /// (the value fill_part sees); in BEACH fill_part sees `wavemaker_answer` instead.
    pub wavemaker_last_answer: i32,
    /// first "add gate?" answer (line 1 of `gate`)
    pub gate_answer: i32,
    pub gates: Vec<Gate>,
    /// first "add floating body?" answer (line 1 of `Floating_Bodies.txt`)
    pub floating_answer: i32,
    pub floating_bodies: Vec<FloatingBody>,
}

/// BOX geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGeometry {
    pub vlx: f32,
    pub vlz: f32,
    pub dx: f64,
    pub dz: f64,
    pub beta_deg: f32,
    pub periodic: [i32; 3],
    pub walls: Vec<Wall>,
    pub objects: Objects,
    pub fluid: BoxFluid,
}

/// BEACH geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct BeachGeometry {
    pub vlx: f32,
    pub vlz: f32,
    pub dx: f64,
    pub dz: f64,
    pub vlx1: f32,
    pub beta_deg: f32,
    pub periodic: [i32; 3],
    pub objects: Objects,
    /// raw `iopt_RaichlenWedge` answer (line 1 of `Tsunami_Landslide.txt`)
    pub wedge_answer: i32,
    pub wedge: Option<Wedge>,
    /// `i_water`: fill over the flat part (beta = 0)
    pub water_flat: Option<FillRegion>,
    /// `i_water2`: fill over the beach slope
    pub water_slope: Option<FillRegion>,
    pub wave: Option<SolitaryWave>,
}

/// Prompt 13: `i_geometry`.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    Box(BoxGeometry),
    Beach(BeachGeometry),
    /// 3: particles from `INI_POS_VEL` (no prompts)
    External,
}

/// A whole deck.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub restart: RestartMode,
    pub kernel: Kernel,
    pub algorithm: Algorithm,
    /// as it goes to INDAT: forced to None when a Riemann solver is chosen
    pub density_filter: DensityFilter,
    /// the answer as read (0 when no filter was asked for); INDAT line 46
    pub ndt_filter_perform: i32,
    pub kernel_correction: KernelCorrection,
    pub viscosity: Viscosity,
    pub i_vort: i32,
    pub eos: EquationOfState,
    pub h_swl: f32,
    pub boundary: BoundaryKind,
    pub geometry: Geometry,
    /// raw lattice answer (1 SC; anything else BCC); absent for external geometry
    pub lattice: i32,
    pub times: OutputTimes,
    pub dt: f32,
    pub ivar_dt: i32,
    pub cfl_number: f32,
    /// h = coefficient * sqrt(dx² + dz²)
    pub coefficient: f32,
    pub riemann: RiemannSolver,
    pub compiler: Compiler,
    pub precision: Precision,
}

/// The sliding wedge's measured motion, read by the solver from the run folder.
pub const WEDGE_DATA: &str = "Benchmark_4_run30.txt";

impl Case {
    /// The data files the deck names that the solver reads from its run folder: the motion
    /// files of the file-driven paddles and the wedge's [`WEDGE_DATA`].
    pub fn data_files(&self) -> Vec<String> {
        let (objects, wedge) = match &self.geometry {
            Geometry::Box(b) => (&b.objects, false),
            Geometry::Beach(b) => (&b.objects, b.wedge.is_some()),
            Geometry::External => return Vec::new(),
        };
        let mut v: Vec<String> = objects
            .wavemakers
            .iter()
            .filter_map(|w| match &w.paddle {
                PaddleType::File { file_name, .. } => Some(file_name.clone()),
                _ => None,
            })
            .collect();
        if wedge {
            v.push(WEDGE_DATA.to_string());
        }
        v
    }
}
