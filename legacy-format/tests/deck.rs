//! The deck grammar against the 14 golden decks, decks derived from them line by line, and bad
//! input.

use legacy_format::deck::*;
use std::path::PathBuf;

/// The golden folder, or None (test skipped) when it is absent and SPHYSICS_GOLDEN is unset.
fn golden() -> Option<PathBuf> {
    match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => {
            let p = PathBuf::from(p);
            assert!(
                p.is_dir(),
                "SPHYSICS_GOLDEN={} is not a folder",
                p.display()
            );
            Some(p)
        }
        None => {
            let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/golden");
            if p.is_dir() {
                Some(p)
            } else {
                eprintln!("golden files not found at {}, skipped", p.display());
                None
            }
        }
    }
}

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
    assert_eq!(b.beta_deg, 26.565051f32);
    assert_eq!(b.wedge_answer, 1);
    let w = b.wedge.unwrap();
    assert_eq!(w.dxw_dzw, Some((0.04, 0.04)));
    assert_eq!(
        (w.block_length, w.block_height, w.block_width),
        (0.91, 0.455, 0.61)
    );
    assert!(b.water_flat.is_some() && b.water_slope.is_some() && b.wave.is_none());
    assert_eq!(c.tmax, 0.075);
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
        vec![Obstacle::Rectangle {
            kind: ObstacleKind::Hollow,
            ndens: 2,
            xx_min: 1.0,
            xx_max: 2.0,
            zz_min: 0.03,
            zz_max: 2.0,
            slope_deg: 90.0
        }]
    );
    assert_eq!(b.objects.floating_bodies.len(), 2);
    assert_eq!(c.precision, Precision::Single);
}
