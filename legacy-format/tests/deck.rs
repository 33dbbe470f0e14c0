//! The deck grammar against the 14 golden decks, decks derived from them line by line, and bad
//! input.

use legacy_format::deck::*;
use std::path::PathBuf;

mod common;
use common::golden;

fn deck_text(g: &std::path::Path, n: u32, run: &str) -> String {
    std::fs::read_to_string(g.join(format!("Case{n}/{run}/Case{n}.txt"))).unwrap()
}

fn parse(name: &str, text: &str) -> Case {
    parse_deck(name, text).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn golden_decks_parse() {
    let Some(g) = golden() else { return };
    for n in [1, 2, 3, 4, 6, 7, 8] {
        for run in ["short", "full"] {
            let p = g.join(format!("Case{n}/{run}/Case{n}.txt"));
            let c = parse_deck_file(&p).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(c.compiler, Compiler::Gfortran, "{}", p.display());
        }
    }
}

/// The objects of a BOX or BEACH deck.
fn objects(c: &Case) -> &Objects {
    match &c.geometry {
        Geometry::Box(b) => &b.objects,
        Geometry::Beach(b) => &b.objects,
        Geometry::External => panic!("external geometry has no objects"),
    }
}

#[test]
fn golden_spot_checks() {
    let Some(g) = golden() else { return };
    // Case1: BOX dam break, one fill region, no objects
    let c = parse("Case1.txt", &deck_text(&g, 1, "short"));
    let Geometry::Box(b) = &c.geometry else {
        panic!("Case1 is a box")
    };
    assert_eq!(objects(&c).obstacles.len(), 0);
    assert!(matches!(&b.fluid, BoxFluid::Fill { regions, .. } if regions.len() == 1));
    // Case2: one gate, two fill regions
    let c = parse("Case2.txt", &deck_text(&g, 2, "short"));
    let Geometry::Box(b) = &c.geometry else {
        panic!("Case2 is a box")
    };
    assert_eq!(objects(&c).gates.len(), 1);
    assert_eq!(objects(&c).gate_answer, 1);
    assert!(matches!(&b.fluid, BoxFluid::Fill { regions, .. } if regions.len() == 2));
    // Case4: beach with a wedge (IBC=1, so dxW,dzW is read)
    let c = parse("Case4.txt", &deck_text(&g, 4, "short"));
    assert_eq!(c.kernel, Kernel::Quadratic);
    assert_eq!(c.algorithm, Algorithm::PredictorCorrector);
    assert_eq!(c.density_filter, DensityFilter::Shepard);
    assert_eq!(c.ndt_filter_perform, 30);
    assert_eq!(c.viscosity, Viscosity::LaminarSps { nu: 1.0e-6 });
    assert_eq!(c.boundary, BoundaryKind::Repulsive { visc_wall: 2.0e-4 });
    let Geometry::Beach(b) = &c.geometry else {
        panic!("Case4 is a beach")
    };
    assert_eq!(b.dx, 0.05);
    assert_eq!(b.beta_deg, "26.565051".parse::<f32>().unwrap());
    assert_eq!(b.wedge_answer, 1);
    let w = b.wedge.unwrap();
    assert_eq!(w.dxw_dzw, Some((0.04, 0.04)));
    assert_eq!(
        (w.block_length, w.block_height, w.block_width),
        (0.91, 0.455, 0.61)
    );
    assert!(b.water_flat.is_some() && b.water_slope.is_some() && b.wave.is_none());
    assert_eq!(c.times.tmax, 0.075);
    assert_eq!(c.riemann, RiemannSolver::None);
    assert_eq!(c.precision, Precision::Double);
    // Case6: piston-flap beach, three floating squares, Riemann solver
    let c = parse("Case6.txt", &deck_text(&g, 6, "short"));
    let o = objects(&c);
    assert_eq!(o.wavemaker_answer, 1);
    assert_eq!(o.wavemakers.len(), 1);
    assert!(matches!(
        o.wavemakers[0].paddle,
        PaddleType::PistonFlap { .. }
    ));
    assert_eq!(o.floating_bodies.len(), 3);
    assert_eq!(o.floating_bodies[2].omega, 10.0);
    assert!(matches!(
        c.riemann,
        RiemannSolver::Conservative { i_tvd: 1, .. }
    ));
    // Case7: trapezoid and a paddle driven by a motion file
    let c = parse("Case7.txt", &deck_text(&g, 7, "full"));
    let o = objects(&c);
    assert_eq!(o.obstacles.len(), 1);
    assert!(matches!(o.obstacles[0], Obstacle::Trapezoid { .. }));
    assert_eq!(
        o.wavemakers[0].paddle,
        PaddleType::File {
            file_name: "FocusWavePaddle.dat".into(),
            paddle_swl: 0.5
        }
    );
    assert_eq!(c.kernel, Kernel::CubicSpline);
    assert_eq!(c.algorithm, Algorithm::Symplectic);
    // Case8: periodic BOX, hollow obstacle, two floating squares
    let c = parse("Case8.txt", &deck_text(&g, 8, "short"));
    assert_eq!(c.kernel, Kernel::Wendland);
    assert_eq!(
        c.boundary,
        BoundaryKind::Dynamic {
            ndt_dbc_perform: 15
        }
    );
    assert_eq!(c.lattice, 2);
    let Geometry::Box(b) = &c.geometry else {
        panic!("Case8 is a box")
    };
    assert_eq!(b.periodic, [1, 0, 0]);
    assert_eq!((b.vlx, b.dx), (4.0, 0.03));
    assert_eq!(
        b.objects.obstacles,
        vec![Obstacle::Rectangle(RectObstacle {
            kind: ObstacleKind::Hollow,
            ndens: 2,
            xx_min: 1.0,
            xx_max: 2.0,
            zz_min: 0.03,
            zz_max: 2.0,
            slope_deg: 90.0
        })]
    );
    assert_eq!(b.objects.floating_bodies.len(), 2);
    assert_eq!(c.precision, Precision::Single);
}

// ---------------------------------------------------------------------------------------------
// Decks derived from the demo decks by replacing lines.

/// Replaces 1-based line `n` of `text` by `with` (any number of lines; none deletes it). Edits
/// are given in any order and refer to the original numbering.
fn edit(text: &str, edits: &[(usize, &[&str])]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut edits = edits.to_vec();
    edits.sort_by_key(|e| std::cmp::Reverse(e.0));
    for (n, with) in edits {
        assert!(n >= 1 && n <= lines.len(), "line {n} out of range");
        lines.splice(n - 1..n, with.iter().map(|s| s.to_string()));
    }
    lines.join("\n") + "\n"
}

/// The BOX demo (Case1): Wendland, predictor–corrector, MLS every 30 steps, artificial
/// viscosity, Dalrymple boundaries every 15 steps, one fill region.
fn box_deck() -> Option<String> {
    golden().map(|g| deck_text(&g, 1, "short"))
}

/// The BEACH demo (Case3): a piston-flap wavemaker, repulsive boundaries, two water fills.
fn beach_deck() -> Option<String> {
    golden().map(|g| deck_text(&g, 3, "short"))
}

fn box_of(c: &Case) -> &BoxGeometry {
    match &c.geometry {
        Geometry::Box(b) => b,
        g => panic!("not a box: {g:?}"),
    }
}

fn beach_of(c: &Case) -> &BeachGeometry {
    match &c.geometry {
        Geometry::Beach(b) => b,
        g => panic!("not a beach: {g:?}"),
    }
}

/// Case1's deck with line `line` answered by each answer of `cases`: `get` of the parsed deck is
/// the value beside it (skipped without the golden decks).
fn each_answer<T: PartialEq + std::fmt::Debug>(
    line: usize,
    cases: &[(&str, T)],
    get: impl Fn(&Case) -> T,
) {
    let Some(d) = box_deck() else { return };
    for (answer, want) in cases {
        let c = parse("a.txt", &edit(&d, &[(line, &[answer])]));
        assert_eq!(&get(&c), want, "line {line} answered {answer:?}");
    }
}

#[test]
fn each_kernel() {
    let kernels = [
        ("1", Kernel::Gaussian),
        ("2", Kernel::Quadratic),
        ("3", Kernel::CubicSpline),
        ("5", Kernel::Wendland),
        ("6", Kernel::QuinticSpline),
    ];
    each_answer(2, &kernels, |c| c.kernel);
}

#[test]
fn each_algorithm() {
    let algorithms = [
        ("1", Algorithm::PredictorCorrector),
        ("3", Algorithm::Symplectic),
        ("4", Algorithm::Beeman),
    ];
    each_answer(3, &algorithms, |c| c.algorithm);
    let Some(d) = box_deck() else { return };
    // Verlet asks for its interval on the next line; with dynamic boundaries it needs
    // ndt_DBCPerform 1 (or 0, which becomes 1).
    let c = parse(
        "a.txt",
        &edit(&d, &[(3, &["2 verlet", "40 every 40 steps"]), (14, &["0"])]),
    );
    assert_eq!(
        c.algorithm,
        Algorithm::Verlet {
            ndt_verlet_perform: 40
        }
    );
    assert_eq!(c.boundary, BoundaryKind::Dynamic { ndt_dbc_perform: 1 });
    assert_eq!(c.density_filter, DensityFilter::Mls);
}

#[test]
fn each_filter() {
    let Some(d) = box_deck() else { return };
    let c = parse("f.txt", &edit(&d, &[(4, &["0 no filter"]), (5, &[])]));
    assert_eq!(
        (c.density_filter, c.ndt_filter_perform),
        (DensityFilter::None, 0)
    );
    let c = parse("f.txt", &edit(&d, &[(4, &["1"]), (5, &["20"])]));
    assert_eq!(
        (c.density_filter, c.ndt_filter_perform),
        (DensityFilter::Shepard, 20)
    );
    let c = parse("f.txt", &d);
    assert_eq!(
        (c.density_filter, c.ndt_filter_perform),
        (DensityFilter::Mls, 30)
    );
    // kernel corrections
    let corrections = [
        ("1", KernelCorrection::Kernel),
        ("2", KernelCorrection::Gradient),
    ];
    each_answer(6, &corrections, |c| c.kernel_correction);
}

#[test]
fn each_viscosity_and_eos() {
    let Some(d) = box_deck() else { return };
    assert_eq!(
        parse("v.txt", &d).viscosity,
        Viscosity::Artificial { alpha: 0.3 }
    );
    let c = parse("v.txt", &edit(&d, &[(7, &["2"]), (8, &["1.0e-6"])]));
    assert_eq!(c.viscosity, Viscosity::Laminar { nu: 1.0e-6 });
    let c = parse("v.txt", &edit(&d, &[(7, &["3"]), (8, &["1.0d-6"])]));
    assert_eq!(c.viscosity, Viscosity::LaminarSps { nu: 1.0e-6 });
    // equations of state: 2 asks for TE0 instead of coef
    assert_eq!(parse("e.txt", &d).eos, EquationOfState::Tait { coef: 10.0 });
    let c = parse("e.txt", &edit(&d, &[(10, &["2"]), (12, &["250. TE0"])]));
    assert_eq!(c.eos, EquationOfState::IdealGas { te0: 250.0 });
    assert_eq!(c.h_swl, 2.0);
    let c = parse("e.txt", &edit(&d, &[(10, &["3"])]));
    assert_eq!(c.eos, EquationOfState::Morris { coef: 10.0 });
}

#[test]
fn each_boundary_type() {
    let Some(d) = box_deck() else { return };
    let c = parse(
        "b.txt",
        &edit(&d, &[(13, &["1"]), (14, &[".5e-4 wall visc"])]),
    );
    assert_eq!(c.boundary, BoundaryKind::Repulsive { visc_wall: 0.5e-4 });
    let c = parse("b.txt", &edit(&d, &[(14, &["0"])]));
    assert_eq!(c.boundary, BoundaryKind::Dynamic { ndt_dbc_perform: 1 });
    assert_eq!(
        parse("b.txt", &d).boundary,
        BoundaryKind::Dynamic {
            ndt_dbc_perform: 15
        }
    );
}

#[test]
fn box_walls_obstacles_gates() {
    let Some(d) = box_deck() else { return };
    let text = edit(
        &d,
        &[
            (
                21,
                &[
                    "1 wall",
                    "2.0 x",
                    "1.0 height",
                    "1 another",
                    "3 x",
                    "0.5",
                    "0 no more",
                ],
            ),
            (
                22,
                &[
                    "1 obstacle",
                    "1 rectangle",
                    "2 hollow",
                    "1 ndens",
                    "1.0,1.5",
                    "0.03,0.5",
                    "60",
                    "1 another",
                    "2 trapezoid",
                    "2.0,0.0",
                    "2.2,0.3",
                    "2.4,0.3",
                    "2.6,0.0",
                    "1 another",
                    "1 rectangle",
                    "1 solid",
                    "3",
                    "3.0 3.2",
                    "0.0 0.2",
                    "90.",
                    "0 done",
                ],
            ),
            (
                24,
                &[
                    "1 gate",
                    "0.5",
                    "0.,0.2",
                    "0.1,0",
                    "0.2",
                    "1 another",
                    "1.5",
                    "0.,1.",
                    "0,0.5",
                    "1.",
                    "0",
                ],
            ),
        ],
    );
    let c = parse("o.txt", &text);
    let b = box_of(&c);
    assert_eq!(
        b.walls,
        vec![
            Wall {
                x_wall: 2.0,
                z_wall: 1.0
            },
            Wall {
                x_wall: 3.0,
                z_wall: 0.5
            }
        ]
    );
    let o = &b.objects;
    assert_eq!(o.obstacle_answer, 1);
    assert_eq!(o.obstacles.len(), 3);
    assert_eq!(
        o.obstacles[1],
        Obstacle::Trapezoid {
            corners: [(2.0, 0.0), (2.2, 0.3), (2.4, 0.3), (2.6, 0.0)]
        }
    );
    assert!(matches!(
        o.obstacles[2],
        Obstacle::Rectangle(RectObstacle {
            kind: ObstacleKind::Solid,
            ndens: 3,
            ..
        })
    ));
    assert_eq!(o.gates.len(), 2);
    assert_eq!(
        o.gates[1],
        Gate {
            x_wall: 1.5,
            zz_min: 0.0,
            zz_max: 1.0,
            vx_gate: 0.0,
            vz_gate: 0.5,
            t_gate: 1.0
        }
    );
    // the rest of the deck is still in step
    assert_eq!(c.times.tmax, 0.1);
    assert_eq!(c.precision, Precision::Single);
}

/// The lines of a BOX wavemaker of each paddle type, ending with "another? 0".
fn paddle_lines(kind: u32) -> Vec<&'static str> {
    let mut v = vec!["1 add wavemaker"];
    match kind {
        1 => v.extend(["1 piston", "0.1 centre"]),
        2 => v.extend(["2 flap", "0.1", "0.15 swl", "0.13 flap"]),
        _ => v.extend(["3 file", "0.", "'motion.dat' name", "0.4 swl"]),
    }
    v.extend(["0.0,1.2 z range", "0.5 start", "2 frequencies"]);
    v.extend(["0.05", "1.2", "0", "0", "0.02", "0.6", "0.5", "1.0"]);
    v.push("0 no other");
    v
}

#[test]
fn each_paddle_type() {
    let Some(d) = box_deck() else { return };
    for kind in 1..=3 {
        let lines = paddle_lines(kind);
        let c = parse("p.txt", &edit(&d, &[(23, &lines)]));
        let o = &box_of(&c).objects;
        assert_eq!((o.wavemaker_answer, o.wavemaker_last_answer), (1, 0));
        let w = &o.wavemakers[0];
        let expected = match kind {
            1 => PaddleType::Piston,
            2 => PaddleType::PistonFlap {
                paddle_swl: 0.15,
                flap_length: 0.13,
            },
            _ => PaddleType::File {
                file_name: "motion.dat".into(),
                paddle_swl: 0.4,
            },
        };
        assert_eq!(w.paddle, expected);
        assert_eq!(w.x_paddle_centre, if kind == 3 { 0.0 } else { 0.1 });
        assert_eq!((w.zz_min, w.zz_max, w.t_wavemaker), (0.0, 1.2, 0.5));
        assert_eq!(
            w.frequencies,
            vec![
                PaddleFrequency {
                    amplitude_or_stroke: 0.05,
                    period: 1.2,
                    phase: 0.0,
                    tw_initial: 0.0
                },
                PaddleFrequency {
                    amplitude_or_stroke: 0.02,
                    period: 0.6,
                    phase: 0.5,
                    tw_initial: 1.0
                }
            ]
        );
        assert_eq!(c.times.tmax, 0.1);
    }
}

#[test]
fn box_fluid_set_and_drop() {
    let Some(d) = box_deck() else { return };
    // line 26 answered by `fluid`, Case1's fill-region lines 27-30 dropped
    let with_fluid = |name: &str, fluid: &[&str]| {
        let drop: &[&str] = &[];
        let edits = [(26, fluid), (27, drop), (28, drop), (29, drop), (30, drop)];
        parse(name, &edit(&d, &edits))
    };
    let c = with_fluid(
        "s.txt",
        &[
            "1 set",
            "2 particles",
            "1.0,1.0",
            "0,0",
            "1.5 1.25",
            "0.5 -1",
        ],
    );
    assert_eq!(
        box_of(&c).fluid,
        BoxFluid::Set(vec![
            SetParticle {
                x: 1.0,
                z: 1.0,
                u: 0.0,
                w: 0.0
            },
            SetParticle {
                x: 1.5,
                z: 1.25,
                u: 0.5,
                w: -1.0
            }
        ])
    );
    let c = with_fluid(
        "d.txt",
        &["3 drop", "2.0,2.5 centre", "0.4 radius", "0.,-1. velocity"],
    );
    assert_eq!(
        box_of(&c).fluid,
        BoxFluid::Drop {
            x_cen: 2.0,
            z_cen: 2.5,
            radius: 0.4,
            u: 0.0,
            w: -1.0
        }
    );
    // two fill regions
    let c = parse(
        "f.txt",
        &edit(
            &d,
            &[(27, &["1 correct"]), (30, &["1", "2,3", "0.03,1", "0"])],
        ),
    );
    assert_eq!(
        box_of(&c).fluid,
        BoxFluid::Fill {
            i_correct_pb: 1,
            regions: vec![
                FillRegion {
                    xx_min: 0.03,
                    xx_max: 1.0,
                    zz_min: 0.03,
                    zz_max: 2.0
                },
                FillRegion {
                    xx_min: 2.0,
                    xx_max: 3.0,
                    zz_min: 0.03,
                    zz_max: 1.0
                }
            ]
        }
    );
}

#[test]
fn box_floating_antifer() {
    let Some(d) = box_deck() else { return };
    let body = [
        "1 body",
        "2 antifer",
        "0.2,0.1,0.15",
        "1.1",
        "1.0,0.5",
        "0,0",
        "0,0",
        "350,0",
        "0.1",
        "0",
    ];
    let c = parse("fb.txt", &edit(&d, &[(25, &body)]));
    let o = &box_of(&c).objects;
    assert_eq!(o.floating_answer, 1);
    let b = o.floating_bodies[0];
    assert_eq!(
        b.shape,
        FloatingShape::Antifer {
            bottom: 0.2,
            top: 0.1,
            height: 0.15,
            x_dim: 0.2,
            z_dim: 0.15
        }
    );
    assert_eq!((b.specific_weight, b.angle_deg), (1.1, 350.0));
}

#[test]
fn riemann_switches_the_filter_off() {
    let Some(d) = box_deck() else { return };
    let c = parse(
        "r.txt",
        &edit(&d, &[(7, &["2"]), (8, &["1e-6"]), (37, &["2", "1, 1.5"])]),
    );
    assert_eq!(c.density_filter, DensityFilter::None);
    assert_eq!(c.ndt_filter_perform, 30);
    assert_eq!(
        c.riemann,
        RiemannSolver::NonConservative {
            i_tvd: 1,
            beta_lim: 1.5
        }
    );
}

#[test]
fn external_geometry_has_no_prompts() {
    let Some(d) = box_deck() else { return };
    let mut edits: Vec<(usize, &[&str])> = vec![(15, &["3 external"])];
    for n in 16..=30 {
        edits.push((n, &[]));
    }
    let c = parse("x.txt", &edit(&d, &edits));
    assert_eq!(c.geometry, Geometry::External);
    assert_eq!(c.lattice, 0);
    assert_eq!((c.times.tmax, c.times.out), (0.1, 0.02));
}

#[test]
fn beach_wave_and_wedge() {
    let Some(d) = beach_deck() else { return };
    let c = parse("w.txt", &d);
    let b = beach_of(&c);
    assert_eq!(b.objects.wavemaker_answer, 1);
    assert_eq!(b.objects.wavemakers.len(), 1);
    assert_eq!(b.vlx1, 1.0);
    // solitary wave, with its unprompted YYmin,YYmax line
    let c = parse(
        "w.txt",
        &edit(
            &d,
            &[(
                45,
                &["1 wave", "1.0,2.0", "0,0", "0.02", "0.18", "0.05", "1.5"],
            )],
        ),
    );
    assert_eq!(
        beach_of(&c).wave,
        Some(SolitaryWave {
            xx_min: 1.0,
            xx_max: 2.0,
            yy_min: 0.0,
            yy_max: 0.0,
            zz_min: 0.02,
            depth: 0.18,
            amplitude: 0.05,
            x0: 1.5
        })
    );
    // a wedge on a dynamic-boundary beach without wavemaker: no dxW,dzW line
    let mut edits: Vec<(usize, &[&str])> = vec![
        (13, &["2"]),
        (14, &["1"]),
        (22, &["0 left wall"]),
        (37, &["1 wedge", "0.1", "2.1", "0.5,0.2,0.3"]),
    ];
    for n in 24..=35 {
        edits.push((n, &[]));
    }
    let c = parse("w.txt", &edit(&d, &edits));
    let b = beach_of(&c);
    assert!(b.objects.wavemakers.is_empty());
    assert_eq!(b.wedge_answer, 1);
    assert_eq!(
        b.wedge,
        Some(Wedge {
            big_delta: 0.1,
            specific_weight: 2.1,
            block_length: 0.5,
            block_height: 0.2,
            block_width: 0.3,
            dxw_dzw: None
        })
    );
    assert_eq!(c.times.tmax, 0.25);
}

#[test]
fn reals_keep_their_fortran_kind() {
    let Some(d) = box_deck() else { return };
    // halfway between two f32 and a hair above: direct f32 rounding goes up, going through f64
    // first would tie and round to even (down)
    let t = "1.00000005960464477550";
    let c = parse(
        "r.txt",
        &edit(
            &d,
            &[(17, &[&format!("{t},4.0")]), (18, &[&format!("{t} {t}")])],
        ),
    );
    let b = box_of(&c);
    assert_eq!(b.vlx, 1.000_000_1_f32);
    assert_ne!(b.vlx, t.parse::<f64>().unwrap() as f32);
    assert_eq!(b.dx, t.parse::<f64>().unwrap());
}

#[test]
fn separators_repeats_and_comments() {
    let Some(d) = box_deck() else { return };
    let c = parse(
        "s.txt",
        &edit(
            &d,
            &[
                (17, &["4.0\t4.0\tbox"]),
                (18, &["2*0.03 dx, dz"]),
                (20, &["3*0"]),
                (33, &[" 5.e-4 , 1 ,-1 step,start,end"]),
            ],
        ),
    );
    let b = box_of(&c);
    assert_eq!((b.vlx, b.vlz, b.dx, b.dz), (4.0, 4.0, 0.03, 0.03));
    assert_eq!(b.periodic, [0, 0, 0]);
    assert_eq!(
        (c.times.dtrec_det, c.times.t_sta_det, c.times.t_end_det),
        (5.0e-4, 1.0, -1.0)
    );
    // CRLF line ends and extra lines at the end
    let crlf = d.replace('\n', "\r\n") + "\r\n\r\nleft over\n";
    assert_eq!(parse("crlf.txt", &crlf), parse("lf.txt", &d));
}

// ---------------------------------------------------------------------------------------------
// Bad input: the message names the file, the line, what the prompt expected and what was found.

fn err(name: &str, text: &str) -> String {
    match parse_deck(name, text) {
        Ok(c) => panic!("{name} parsed: {c:?}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn truncated_deck() {
    let Some(d) = box_deck() else { return };
    let short: String = d.lines().take(19).map(|l| format!("{l}\n")).collect();
    assert_eq!(
        err("Case1.txt", &short),
        "Case1.txt:20: \"Periodicity x,y,z\" expects 3 integers, found end of file"
    );
    assert_eq!(
        err("empty.txt", ""),
        "empty.txt:1: \"Restart option\" expects an integer, found end of file"
    );
    // the last line missing
    let short: String = d.lines().take(38).map(|l| format!("{l}\n")).collect();
    assert_eq!(
        err("Case1.txt", &short),
        "Case1.txt:39: \"Precision\" expects an integer, found end of file"
    );
}

/// Runs the cases of `test` in `tests/data/deck_errors.tsv`: each edits one line of a golden
/// deck and must be refused with its message.
fn refused_as(test: &str) {
    let Some(d) = box_deck() else { return };
    let Some(beach) = beach_deck() else { return };
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/deck_errors.tsv");
    let table = std::fs::read_to_string(&path).expect("tests/data/deck_errors.tsv");
    let mut n = 0;
    for row in table.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = row.split('\t').collect();
        assert_eq!(f.len(), 5, "deck_errors.tsv: {row:?}");
        if f[0] != test {
            continue;
        }
        let deck = if f[1] == "beach" { &beach } else { &d };
        let line: usize = f[2].parse().expect("a line number");
        let with: Vec<String> = f[3]
            .split('|')
            .map(|a| a.replace("\\t", "\t").replace("\\\\", "\\"))
            .collect();
        let with: Vec<&str> = with.iter().map(String::as_str).collect();
        assert_eq!(
            err("Case1.txt", &edit(deck, &[(line, &with)])),
            f[4],
            "{row:?}"
        );
        n += 1;
    }
    assert!(n > 0, "no cases for {test} in deck_errors.tsv");
}

#[test]
fn non_numeric_values() {
    // an integer prompt refuses a real literal (line 2)
    refused_as("non_numeric_values");
}

#[test]
fn too_few_values_on_a_line() {
    // the READ would run on into the next line in Fortran; here it is an error on this line
    refused_as("too_few_values_on_a_line");
}

#[test]
fn unknown_options() {
    refused_as("unknown_options");
}

#[test]
fn null_values() {
    // `0.03,,0.03` gives dz a null value (Fortran keeps the variable as it was): it was read
    // as dz = 0.03, and `,0.03,0.03` as dx = 0.03
    refused_as("null_values");
}

#[test]
fn a_huge_repeat_count_is_read_as_the_values_the_line_needs() {
    let Some(d) = box_deck() else { return };
    // 99999999999*0.03 once expanded into 10^11 values and aborted on the allocation
    let (a, _) = parse_deck_answers("Case1.txt", &edit(&d, &[(18, &["99999999999*0.03 dx,dz"])]))
        .expect("the repeat gives dx and dz");
    let (b, _) = parse_deck_answers("Case1.txt", &d).unwrap();
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}

#[test]
fn limits_of_the_generator() {
    let Some(d) = box_deck() else { return };
    // at most two trapezoids
    let trap = ["2", "1,0", "1.1,0.1", "1.2,0.1", "1.3,0"];
    let mut lines = vec!["1"];
    for _ in 0..2 {
        lines.extend(trap);
        lines.push("1");
    }
    lines.push("2");
    let m = err("Case1.txt", &edit(&d, &[(22, &lines)]));
    assert_eq!(
        m,
        "Case1.txt:35: \"Obstacle shape\" expects 1 (rectangular) after 2 trapezoids, the most the generator holds, found \"2\""
    );
    // at most 100 frequencies
    let mut p = paddle_lines(1);
    p[5] = "101";
    let m = err("Case1.txt", &edit(&d, &[(23, &p)]));
    assert_eq!(
        m,
        "Case1.txt:28: \"Number of frequencies\" expects a count from 0 to 100, found \"101\""
    );
    // at most 40 floating bodies
    let body = ["1", "1,1", "1", "1,1", "0,0", "0,0", "0,0", "0"];
    let mut lines = vec!["1"];
    for _ in 0..41 {
        lines.extend(body);
        lines.push("1");
    }
    let m = err("Case1.txt", &edit(&d, &[(25, &lines)]));
    assert_eq!(
        m,
        "Case1.txt:385: \"Add another floating body\" expects 0 after 40 bodies, the most the generator holds, found \"1\""
    );
    // a negative particle count
    let m = err("Case1.txt", &edit(&d, &[(26, &["1", "-2"])]));
    assert_eq!(
        m,
        "Case1.txt:27: \"Number of set particles\" expects a count of 0 or more, found \"-2\""
    );
}

#[test]
fn project_decks_parse() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../inputs");
    for (name, tmax, out, dx) in [
        ("dambreak.txt", 0.3, 0.05, 0.01),
        ("dambreak_tiny.txt", 0.02, 0.005, 0.01),
    ] {
        let c = parse_deck_file(&dir.join(name)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((c.times.tmax, c.times.out), (tmax, out), "{name}");
        assert_eq!(c.kernel, Kernel::Wendland);
        assert_eq!(c.algorithm, Algorithm::PredictorCorrector);
        assert_eq!(c.density_filter, DensityFilter::None);
        assert_eq!(c.kernel_correction, KernelCorrection::None);
        assert_eq!(c.viscosity, Viscosity::Artificial { alpha: 0.1 });
        assert_eq!(c.boundary, BoundaryKind::Dynamic { ndt_dbc_perform: 1 });
        assert_eq!(c.riemann, RiemannSolver::None);
        assert_eq!(c.compiler, Compiler::Gfortran);
        assert_eq!(c.precision, Precision::Single);
        let b = box_of(&c);
        assert_eq!(b.dx, dx);
        assert!(matches!(&b.fluid, BoxFluid::Fill { regions, .. } if regions.len() == 1));
    }
}

/// Every INDAT line that copies a deck answer must equal the parsed value bit for bit (list
/// output of an f32 has 9 digits, so it round-trips exactly; dx and dz are compared through their
/// ES13.7 text).
#[test]
fn golden_indat_agrees_with_the_parsed_deck() {
    use legacy_format::fortran::es13_7;
    use legacy_format::indat::Indat;
    let Some(g) = golden() else { return };
    for n in [1, 2, 3, 4, 6, 7, 8] {
        for run in ["short", "full"] {
            let name = format!("Case{n}/{run}");
            let c = parse(&name, &deck_text(&g, n, run));
            let text = std::fs::read_to_string(g.join(format!("{name}/INDAT"))).unwrap();
            let i = Indat::parse("INDAT", &text).unwrap_or_else(|e| panic!("{e}"));
            let indat_lines: Vec<&str> = text.lines().collect();
            assert_eq!(i.i_kernel, c.kernel as i32, "{name}");
            let (alg, ndt_verlet) = match c.algorithm {
                Algorithm::PredictorCorrector => (1, 0),
                Algorithm::Verlet { ndt_verlet_perform } => (2, ndt_verlet_perform),
                Algorithm::Symplectic => (3, 0),
                Algorithm::Beeman => (4, 0),
            };
            assert_eq!(
                (i.i_algorithm, i.ndt_verlet_perform),
                (alg, ndt_verlet),
                "{name}"
            );
            assert_eq!(i.i_density_filter, c.density_filter as i32, "{name}");
            assert_eq!(i.ndt_filter_perform, c.ndt_filter_perform, "{name}");
            assert_eq!(i.i_kernel_correction, c.kernel_correction as i32, "{name}");
            let (iv, vv) = match c.viscosity {
                Viscosity::Artificial { alpha } => (1, alpha),
                Viscosity::Laminar { nu } => (2, nu),
                Viscosity::LaminarSps { nu } => (3, nu),
            };
            assert_eq!((i.i_viscos, i.viscos_val.to_bits()), (iv, vv.to_bits()));
            assert_eq!(i.i_vort, c.i_vort);
            let (ie, coef, te0) = match c.eos {
                EquationOfState::Tait { coef } => (1, coef, 0.0),
                EquationOfState::IdealGas { te0 } => (2, 0.0, te0),
                EquationOfState::Morris { coef } => (3, coef, 0.0),
            };
            assert_eq!((i.i_eos, i.coef, i.te0), (ie, coef, te0), "{name}");
            assert_eq!(i.h_swl.to_bits(), c.h_swl.to_bits(), "{name}");
            let (ibc, vw, ndbc) = match c.boundary {
                BoundaryKind::Repulsive { visc_wall } => (1, visc_wall, 0),
                BoundaryKind::Dynamic { ndt_dbc_perform } => (2, 0.0, ndt_dbc_perform),
            };
            assert_eq!(
                (i.ibc, i.visc_wall.to_bits(), i.ndt_dbc_perform),
                (ibc, vw.to_bits(), ndbc),
                "{name}"
            );
            assert_eq!(i.lattice, c.lattice, "{name}");
            let (vlx, vlz, dx, dz, periodic) = match &c.geometry {
                Geometry::Box(b) => (b.vlx, b.vlz, b.dx, b.dz, b.periodic),
                Geometry::Beach(b) => (b.vlx, b.vlz, b.dx, b.dz, b.periodic),
                Geometry::External => unreachable!(),
            };
            assert_eq!(
                (i.vlx.to_bits(), i.vlz.to_bits()),
                (vlx.to_bits(), vlz.to_bits())
            );
            assert_eq!(indat_lines[21], es13_7(dx), "{name} dx");
            assert_eq!(indat_lines[23], es13_7(dz), "{name} dz");
            assert_eq!(i.i_periodic_obs, periodic, "{name}");
            let times = i.times.values().into_iter().zip(c.times.values());
            for (a, b) in times.chain([(i.dt, c.dt), (i.cfl_number, c.cfl_number)]) {
                assert_eq!(a.to_bits(), b.to_bits(), "{name}");
            }
            assert_eq!(i.ivar_dt, c.ivar_dt);
            assert_eq!(i.i_restart_run, c.restart as i32);
            let (ir, tvd, beta) = match c.riemann {
                RiemannSolver::None => (0, 0, 0.0),
                RiemannSolver::Conservative { i_tvd, beta_lim } => (1, i_tvd, beta_lim),
                RiemannSolver::NonConservative { i_tvd, beta_lim } => (2, i_tvd, beta_lim),
            };
            assert_eq!(
                (i.i_riemann_solver, i.i_tvd, i.beta_lim.to_bits()),
                (ir, tvd, beta.to_bits()),
                "{name}"
            );
        }
    }
}
