//! Decks derived from the demo ones with other option values: each kernel, algorithm, boundary
//! type, paddle type, obstacles, walls, gates, drop, set, wave, wedge and floating bodies. Each
//! must generate without error, with the particle counts (np, nb, nbf) that the Fortran
//! SPHYSICSgen_2D (gfortran 12 -O3) gives for the same deck, where it gives a defined answer.
//! Also: the errors (unreadable paddle file, refused options) and that an error writes nothing.

use std::path::{Path, PathBuf};

type Edit<'a> = (usize, &'a [&'a str]);

/// (name, demo case, line edits (1-based line → replacement lines), Fortran's (np, nb, nbf)).
#[allow(clippy::type_complexity)]
const DERIVED: &[(&str, u32, &[Edit], Option<(i32, i32, i32)>)] = &[
    ("k1", 1, &[(2, &["1"])], Some((5123, 801, 801))),
    ("k2", 1, &[(2, &["2"])], Some((5123, 801, 801))),
    ("k3", 1, &[(2, &["3"])], Some((5123, 801, 801))),
    (
        "verlet",
        1,
        &[(3, &["2", "40"]), (14, &["1"])],
        Some((5123, 801, 801)),
    ),
    ("sympl", 1, &[(3, &["3"])], Some((5123, 801, 801))),
    ("beeman", 1, &[(3, &["4"])], Some((5123, 801, 801))),
    (
        "ibc1",
        1,
        &[(13, &["1"]), (14, &["1.0e-5"])],
        Some((4724, 402, 402)),
    ),
    ("sc", 1, &[(16, &["1"])], Some((2979, 801, 801))),
    ("corr", 1, &[(27, &["1"])], Some((5123, 801, 801))),
    ("beta5", 1, &[(19, &["5"])], Some((5061, 777, 777))),
    (
        "wall",
        1,
        &[(21, &["1", "1.5", "1.0", "1", "2.5", "0.5", "0"])],
        Some((5225, 903, 903)),
    ),
    (
        "solid60",
        1,
        &[(
            22,
            &[
                "1", "1", "1", "1", "1.0,1.5", "0.03,0.6", "60", "1", "2", "2.2,0.3", "2.6,0.6",
                "2.9,0.6", "3.3,0.3", "0",
            ],
        )],
        Some((5923, 1601, 1601)),
    ),
    (
        "hollow_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (22, &["1", "1", "2", "1", "1.0,1.5", "0.03,0.6", "90", "0"]),
        ],
        Some((4800, 478, 478)),
    ),
    (
        "drop",
        1,
        &[
            (26, &["3", "2.0,2.0", "0.5", "0.1,-0.2"]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
        ],
        Some((2547, 801, 801)),
    ),
    (
        "drop_sc",
        1,
        &[
            (16, &["1"]),
            (26, &["3", "2.0,2.0", "0.5", "0.1,-0.2"]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
        ],
        Some((1674, 801, 801)),
    ),
    (
        "set",
        1,
        &[
            (
                26,
                &[
                    "1", "3", "1.0,1.0", "0.1,0.2", "1.5,1.25", "0.,0.", "2.0,0.3", "-1.,0.5",
                ],
            ),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
        ],
        Some((804, 801, 801)),
    ),
    (
        "box_piston",
        1,
        &[(
            23,
            &[
                "1", "1", "0.1", "0.0,1.0", "0.0", "2", "0.05", "1.0", "0", "0", "0.02", "0.5",
                "0", "0", "0",
            ],
        )],
        Some((5189, 867, 801)),
    ),
    (
        "box_piston_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (
                23,
                &[
                    "1", "1", "0.1", "0.0,1.0", "0.0", "1", "0.05", "1.0", "0", "0", "0",
                ],
            ),
        ],
        Some((4758, 436, 402)),
    ),
    ("perz", 1, &[(20, &["0,0,1"])], Some((4858, 536, 536))),
    (
        "perx_ibc1",
        1,
        &[(13, &["1"]), (14, &["1.0e-5"]), (20, &["1,0,0"])],
        Some((4456, 134, 134)),
    ),
    (
        "ideal",
        1,
        &[(10, &["2"]), (12, &["300.0"])],
        Some((5123, 801, 801)),
    ),
    ("morris", 1, &[(10, &["3"])], Some((5123, 801, 801))),
    ("restart2", 1, &[(1, &["2"])], Some((5123, 801, 801))),
    (
        "riemann2",
        1,
        &[(7, &["2"]), (8, &["1.0e-6"]), (37, &["2", "1,1.3"])],
        Some((5123, 801, 801)),
    ),
    (
        "c3_piston",
        3,
        &[(24, &["1"]), (26, &[]), (27, &[]), (31, &["0.1"])],
        Some((4239, 418, 387)),
    ),
    (
        "c3_file",
        3,
        &[
            (24, &["3"]),
            (26, &["FocusWavePaddle.dat", "0.15"]),
            (27, &[]),
            (31, &["0.0"]),
        ],
        Some((4239, 418, 387)),
    ),
    (
        "c3_ibc2",
        3,
        &[(13, &["2"]), (14, &["1"])],
        Some((4475, 830, 770)),
    ),
    (
        "c3_ibc2_bcc",
        3,
        &[(13, &["2"]), (14, &["1"]), (16, &["2"])],
        Some((10786, 830, 770)),
    ),
    (
        "c3_zz0",
        3,
        &[(41, &["0.0, 0.18"]), (44, &["0.0, 0.18"])],
        None,
    ),
    ("c3_bcc", 3, &[(16, &["2"])], Some((7566, 418, 387))),
    (
        "c3_nowm",
        3,
        &[
            (22, &["0"]),
            (24, &[]),
            (25, &[]),
            (26, &[]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
            (31, &[]),
            (32, &[]),
            (33, &[]),
            (34, &[]),
            (35, &[]),
        ],
        Some((4473, 418, 418)),
    ),
    (
        "c3_wave",
        3,
        &[
            (22, &["0"]),
            (24, &[]),
            (25, &[]),
            (26, &[]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
            (31, &[]),
            (32, &[]),
            (33, &[]),
            (34, &[]),
            (35, &[]),
            (45, &["1", "0.5,1.5", "0,0", "-0.05", "0.18", "0.02", "1.0"]),
        ],
        Some((5685, 418, 418)),
    ),
    (
        "c3_gate",
        3,
        &[(36, &["1", "2.0", "0.0,0.25", "0.5,0.0", "0.1", "0"])],
        Some((4114, 469, 387)),
    ),
    (
        "c3_rect",
        3,
        &[(23, &["1", "1", "2", "2", "2.0,2.2", "0.0,0.15", "75", "0"])],
        Some((4174, 529, 498)),
    ),
    (
        "c3_rect_ibc2",
        3,
        &[
            (13, &["2"]),
            (14, &["1"]),
            (23, &["1", "1", "1", "1", "2.0,2.2", "0.0,0.15", "75", "0"]),
        ],
        Some((4803, 1158, 1098)),
    ),
    (
        "c4_ibc2",
        4,
        &[(13, &["2"]), (14, &["1"]), (29, &[])],
        Some((6909, 618, 558)),
    ),
    (
        "c6_antifer",
        6,
        &[
            (38, &["2"]),
            (39, &["0.08, 0.04, 0.05"]),
            (47, &["2"]),
            (48, &["0.08, 0.04, 0.05"]),
        ],
        Some((5838, 596, 487)),
    ),
    (
        "c6_antifer_rot",
        6,
        &[
            (38, &["2"]),
            (39, &["0.08, 0.04, 0.05"]),
            (44, &["20.0, 0.3"]),
        ],
        Some((5852, 599, 487)),
    ),
    (
        "c6_rot",
        6,
        &[
            (42, &["0.01,0.005"]),
            (43, &["0.1, -0.1"]),
            (44, &["30.0, 0.5"]),
        ],
        Some((5854, 602, 487)),
    ),
    (
        "c6_ibc2_antifer",
        6,
        &[
            (12, &["2"]),
            (13, &["1"]),
            (38, &["2"]),
            (39, &["0.08, 0.04, 0.05"]),
        ],
        Some((6359, 1111, 970)),
    ),
    (
        "c6_ibc2",
        6,
        &[(12, &["2"]), (13, &["1"])],
        Some((6368, 1114, 970)),
    ),
    (
        "c7_ibc2",
        7,
        &[(12, &["2"]), (13, &["1"])],
        Some((9351, 1500, 1430)),
    ),
    (
        "c7_ibc2_bcc",
        7,
        &[(12, &["2"]), (13, &["1"]), (15, &["2"])],
        Some((21188, 1500, 1430)),
    ),
    (
        "c8_ibc1",
        8,
        &[(13, &["1"]), (14, &["1.0e-5"])],
        Some((5061, 606, 532)),
    ),
    (
        "c8_rot",
        8,
        &[(39, &["20.0, 0.3"])],
        Some((5583, 1128, 1054)),
    ),
    (
        "x_two_trap_rect",
        1,
        &[(
            22,
            &[
                "1", "2", "0.5,0.03", "0.8,0.4", "1.0,0.4", "1.3,0.03", "1", "2", "2.0,0.03",
                "2.3,0.5", "2.5,0.5", "2.9,0.03", "1", "1", "1", "1", "3.2,3.5", "0.03,0.3", "90",
                "0",
            ],
        )],
        Some((5467, 1145, 1145)),
    ),
    (
        "x_two_trap",
        1,
        &[(
            22,
            &[
                "1", "2", "0.5,0.03", "0.8,0.4", "1.0,0.4", "1.3,0.03", "1", "2", "2.0,0.03",
                "2.3,0.5", "2.5,0.5", "2.9,0.03", "0",
            ],
        )],
        Some((4903, 925, 925)),
    ),
    (
        "x_trap_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (
                22,
                &["1", "2", "0.5,0.0", "0.8,0.4", "1.0,0.4", "1.3,0.0", "0"],
            ),
        ],
        Some((4421, 431, 431)),
    ),
    (
        "x_wall_beta",
        1,
        &[(19, &["3"]), (21, &["1", "1.5", "1.0", "0"])],
        Some((5152, 848, 848)),
    ),
    (
        "x_gate_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (24, &["1", "1.0", "0.0,1.0", "0.,1.5", "0.1", "0"]),
        ],
        Some((4791, 469, 402)),
    ),
    (
        "x_drop_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (26, &["3", "2.0,2.0", "0.5", "0.1,-0.2"]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
        ],
        Some((2148, 402, 402)),
    ),
    (
        "x_set_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (26, &["1", "2", "1.0,1.0", "0.1,0.2", "1.5,1.25", "0.,0."]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
        ],
        Some((404, 402, 402)),
    ),
    (
        "x_fb_box_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (
                25,
                &[
                    "1",
                    "1",
                    "0.25, 0.25",
                    "0.5",
                    "2.5, 1.0",
                    "0.0, 0.0",
                    "0.0, 0.0",
                    "30.0, 0.1",
                    "0.2",
                    "1",
                    "2",
                    "0.3, 0.15, 0.2",
                    "0.8",
                    "1.0, 0.5",
                    "0.01, 0.0",
                    "0.1, 0.0",
                    "200.0, 0.0",
                    "0.1",
                    "0",
                ],
            ),
        ],
        Some((4640, 473, 402)),
    ),
    (
        "x_fb_box",
        1,
        &[(
            25,
            &[
                "1",
                "1",
                "0.25, 0.25",
                "0.5",
                "2.5, 1.0",
                "0.0, 0.0",
                "0.0, 0.0",
                "30.0, 0.1",
                "0.2",
                "1",
                "2",
                "0.3, 0.15, 0.2",
                "0.8",
                "1.0, 0.5",
                "0.01, 0.0",
                "0.1, 0.0",
                "200.0, 0.0",
                "0.1",
                "0",
            ],
        )],
        Some((5039, 872, 801)),
    ),
    (
        "x_per_obst",
        1,
        &[
            (20, &["1,0,0"]),
            (22, &["1", "1", "1", "2", "1.0,1.3", "0.03,0.6", "45", "0"]),
        ],
        Some((6226, 1904, 1904)),
    ),
    ("x_kc1", 1, &[(6, &["1"])], Some((5123, 801, 801))),
    ("x_kc2", 1, &[(6, &["2"])], Some((5123, 801, 801))),
    ("x_restart1", 1, &[(1, &["1"])], Some((5123, 801, 801))),
    ("x_restart3", 1, &[(1, &["3"])], Some((5123, 801, 801))),
    (
        "x_two_fill_corr",
        1,
        &[(27, &["1"]), (30, &["1", "2.0,3.0", "0.03,0.5", "0"])],
        Some((6262, 801, 801)),
    ),
    (
        "x_beta_fill_corr",
        1,
        &[(19, &["10"]), (27, &["1"])],
        Some((4992, 755, 755)),
    ),
    ("x_dp", 1, &[(39, &["2"])], Some((5123, 801, 801))),
    (
        "y_wave_bcc",
        3,
        &[
            (16, &["2"]),
            (22, &["0"]),
            (24, &[]),
            (25, &[]),
            (26, &[]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
            (31, &[]),
            (32, &[]),
            (33, &[]),
            (34, &[]),
            (35, &[]),
            (45, &["1", "0.5,1.5", "0,0", "-0.05", "0.18", "0.02", "1.0"]),
        ],
        Some((9609, 418, 418)),
    ),
    (
        "y_wave_ibc2",
        3,
        &[
            (13, &["2"]),
            (14, &["1"]),
            (22, &["0"]),
            (24, &[]),
            (25, &[]),
            (26, &[]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
            (31, &[]),
            (32, &[]),
            (33, &[]),
            (34, &[]),
            (35, &[]),
            (45, &["1", "0.5,1.5", "0,0", "-0.05", "0.18", "0.02", "1.0"]),
        ],
        Some((6099, 832, 832)),
    ),
    (
        "y_wave_only",
        3,
        &[
            (22, &["0"]),
            (24, &[]),
            (25, &[]),
            (26, &[]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
            (31, &[]),
            (32, &[]),
            (33, &[]),
            (34, &[]),
            (35, &[]),
            (39, &["0"]),
            (40, &[]),
            (41, &[]),
            (42, &["0"]),
            (43, &[]),
            (44, &[]),
            (45, &["1", "0.5,1.5", "0,0", "-0.05", "0.18", "0.02", "1.0"]),
        ],
        Some((1529, 418, 418)),
    ),
    (
        "y_dry",
        3,
        &[
            (22, &["0"]),
            (24, &[]),
            (25, &[]),
            (26, &[]),
            (27, &[]),
            (28, &[]),
            (29, &[]),
            (30, &[]),
            (31, &[]),
            (32, &[]),
            (33, &[]),
            (34, &[]),
            (35, &[]),
            (39, &["0"]),
            (40, &[]),
            (41, &[]),
            (42, &["0"]),
            (43, &[]),
            (44, &[]),
        ],
        Some((418, 418, 418)),
    ),
    (
        "y_flat_only",
        3,
        &[(42, &["0"]), (43, &[]), (44, &[])],
        Some((1808, 418, 387)),
    ),
    (
        "y_two_freq",
        3,
        &[(30, &["2"]), (34, &["0", "0.1", "2.0", "0.5", "0.2"])],
        Some((4166, 418, 387)),
    ),
    (
        "y_two_freq_piston",
        3,
        &[
            (24, &["1"]),
            (26, &[]),
            (27, &[]),
            (30, &["2"]),
            (31, &["0.05"]),
            (34, &["0", "0.03", "2.0", "0.5", "0.2"]),
        ],
        Some((4239, 418, 387)),
    ),
    ("y_beta0", 3, &[(20, &["0"])], Some((6503, 163, 132))),
    (
        "y_fb_ibc1",
        3,
        &[(
            38,
            &[
                "1",
                "1",
                "0.06, 0.06",
                "1.0",
                "2.5, 0.16",
                "0.0, 0.0",
                "0.0, 0.0",
                "15.0, 0.0",
                "0.2",
                "0",
            ],
        )],
        Some((4063, 446, 387)),
    ),
    (
        "y_trap_rect",
        3,
        &[(
            23,
            &[
                "1", "2", "2.0,0.07", "2.1,0.12", "2.2,0.12", "2.3,0.08", "1", "1", "2", "1",
                "3.0,3.1", "0.2,0.25", "90", "0",
            ],
        )],
        Some((4130, 485, 454)),
    ),
    (
        "z_wedge_bcc_ibc2",
        4,
        &[(13, &["2"]), (14, &["1"]), (16, &["2"]), (29, &[])],
        Some((17049, 618, 558)),
    ),
    (
        "z_wedge_dxw",
        4,
        &[(29, &["0.05, 0.05"])],
        Some((6602, 311, 281)),
    ),
    (
        "w_c8_ibc1_bcc",
        8,
        &[(13, &["1"]), (14, &["1.0e-5"])],
        Some((5061, 606, 532)),
    ),
    (
        "w_c8_solid",
        8,
        &[(24, &["1"])],
        Some((22483, 18028, 17954)),
    ),
    ("w_c8_ndens1", 8, &[(25, &["1"])], Some((5195, 740, 666))),
    ("w_c8_perz", 8, &[(20, &["1,0,1"])], Some((5317, 862, 788))),
];

fn golden() -> Option<PathBuf> {
    let (dir, from_env) = match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(d) => (PathBuf::from(d), true),
        None => (
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"),
            false,
        ),
    };
    if dir.is_dir() {
        Some(dir)
    } else if from_env {
        panic!("SPHYSICS_GOLDEN={} is not a folder", dir.display());
    } else {
        eprintln!("golden files not found at {}, skipped", dir.display());
        None
    }
}

fn edit(text: &str, edits: &[Edit]) -> String {
    let mut out = Vec::new();
    for (k, l) in text.split('\n').enumerate() {
        match edits.iter().find(|e| e.0 == k + 1) {
            Some(e) => out.extend(e.1.iter().map(|s| s.to_string())),
            None => out.push(l.to_string()),
        }
    }
    out.join("\n")
}

fn deck(g: &Path, n: u32, edits: &[Edit]) -> String {
    let t = std::fs::read_to_string(g.join(format!("Case{n}/short/Case{n}.txt"))).unwrap();
    edit(&t, edits)
}

fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics-gen-derived-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn generate(name: &str, text: &str, dir: &Path) -> anyhow::Result<()> {
    let case = legacy_format::deck::parse_deck(name, text)?;
    let mut log = Vec::new();
    sphysics::gen::generate(&case, dir, dir, &mut log)
}

fn count_lines(p: &Path) -> usize {
    std::fs::read_to_string(p)
        .map(|s| s.lines().count())
        .unwrap_or(0)
}

fn indat_counts(dir: &Path) -> (i32, i32, i32) {
    let t = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    let l: Vec<i32> = t
        .lines()
        .skip(25)
        .take(3)
        .map(|s| s.trim().parse().unwrap())
        .collect();
    (l[0], l[1], l[2])
}

#[test]
fn derived_decks_generate_with_the_fortran_counts() {
    let Some(g) = golden() else { return };
    let paddle = g.join("Case7/short/FocusWavePaddle.dat");
    let mut errs = Vec::new();
    for (name, n, edits, want) in DERIVED {
        let text = deck(&g, *n, edits);
        let dir = fresh_dir(name);
        std::fs::copy(&paddle, dir.join("FocusWavePaddle.dat")).unwrap();
        if let Err(e) = generate(name, &text, &dir) {
            errs.push(format!("{name}: {e:#}"));
            continue;
        }
        let (np, nb, nbf) = indat_counts(&dir);
        match want {
            Some(w) if *w != (np, nb, nbf) => errs.push(format!(
                "{name}: (np, nb, nbf) = {:?}, the Fortran gives {w:?}",
                (np, nb, nbf)
            )),
            _ => {}
        }
        if !(np >= nb && nb >= nbf && nbf > 0) {
            errs.push(format!("{name}: implausible counts {:?}", (np, nb, nbf)));
        }
        if count_lines(&dir.join("IPART")) != np as usize {
            errs.push(format!("{name}: IPART does not hold np records"));
        }
        let ibc1 = std::fs::read_to_string(dir.join("INDAT"))
            .unwrap()
            .lines()
            .nth(4)
            .unwrap()
            .trim()
            == "1";
        if ibc1 != dir.join("NORMALS.init").exists() {
            errs.push(format!("{name}: NORMALS.init presence does not follow IBC"));
        }
        if ibc1 && count_lines(&dir.join("NORMALS.init")) != nb as usize {
            errs.push(format!("{name}: NORMALS.init does not hold nb records"));
        }
        let restart = text.lines().next().unwrap().trim_start().starts_with('2');
        if restart != dir.join("RESTART").exists() {
            errs.push(format!(
                "{name}: RESTART presence does not follow i_restartRun"
            ));
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
}

#[test]
fn unreadable_paddle_file_is_an_error_naming_it_and_writes_nothing() {
    let Some(g) = golden() else { return };
    let text = deck(
        &g,
        3,
        &[
            (24, &["3"]),
            (26, &["NoSuchPaddle.dat", "0.15"]),
            (27, &[]),
            (31, &["0.0"]),
        ],
    );
    let dir = fresh_dir("nopaddle");
    let e = generate("nopaddle", &text, &dir).expect_err("a missing paddle file must fail");
    let msg = format!("{e:#}");
    assert!(msg.contains("NoSuchPaddle.dat"), "{msg}");
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "files were written"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn refused_options_are_errors() {
    let Some(g) = golden() else { return };
    let cases: &[(&str, u32, &[Edit], &str)] = &[
        (
            "verlet with ndt_DBCPerform 15",
            1,
            &[(3, &["2", "40"])],
            "Verlet",
        ),
        (
            "solid obstacle with IBC 1",
            1,
            &[
                (13, &["1"]),
                (14, &["1.0e-5"]),
                (22, &["1", "1", "1", "1", "1.0,1.5", "0.03,0.6", "90", "0"]),
            ],
            "obstacle",
        ),
        (
            "external geometry",
            1,
            &[
                (15, &["3"]),
                (16, &[]),
                (17, &[]),
                (18, &[]),
                (19, &[]),
                (20, &[]),
                (21, &[]),
                (22, &[]),
                (23, &[]),
                (24, &[]),
                (25, &[]),
                (26, &[]),
                (27, &[]),
                (28, &[]),
                (29, &[]),
                (30, &[]),
            ],
            "INI_POS_VEL",
        ),
    ];
    for (what, n, edits, needle) in cases {
        let text = deck(&g, *n, edits);
        let dir = fresh_dir("refused");
        let e = generate(what, &text, &dir).expect_err(what);
        let msg = format!("{e:#}");
        assert!(msg.contains(needle), "{what}: {msg}");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "{what}: files were written"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
