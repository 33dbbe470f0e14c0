//! Decks derived from the demo ones with other option values: each kernel, algorithm, boundary
//! type, paddle type, obstacles, walls, gates, drop, set, wave, wedge and floating bodies. Each
//! must generate without error, with the particle counts (np, nb, nbf) that the Fortran
//! SPHYSICSgen_2D (gfortran 12 -O3) gives for the same deck, and files byte-identical to the
//! Fortran's (compared through a fingerprint) wherever the Fortran gives a defined answer.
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
    (
        "v_two_wm",
        1,
        &[(
            23,
            &[
                "1", "1", "0.1", "0.0,1.0", "0.0", "1", "0.05", "1.0", "0", "0", "1", "1", "0.5",
                "0.0,1.0", "0.0", "1", "0.03", "1.0", "0", "0", "0",
            ],
        )],
        Some((5255, 933, 801)),
    ),
    (
        "u_ideal_beach",
        3,
        &[(10, &["2"]), (12, &["300.0"])],
        Some((4063, 418, 387)),
    ),
    ("u_c8_corr", 8, &[(52, &["1"])], Some((5583, 1128, 1054))),
    ("u_morris_beach", 3, &[(10, &["3"])], Some((4063, 418, 387))),
    (
        "u_ideal_corr",
        1,
        &[(10, &["2"]), (12, &["300.0"]), (27, &["1"])],
        Some((5123, 801, 801)),
    ),
    ("u_lattice3", 1, &[(16, &["3"])], Some((2979, 801, 801))),
    (
        "u_pery_beach",
        3,
        &[(21, &["0,1,0"])],
        Some((4063, 418, 387)),
    ),
    (
        "u_drop_bcc_ibc1",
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
        "u_gate_beach_ibc2",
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
            (36, &["1", "2.0", "0.0,0.25", "0.5,0.0", "0.1", "0"]),
        ],
        Some((4938, 883, 832)),
    ),
    ("u_negbeta_box", 1, &[(19, &["-3"])], Some((5189, 815, 815))),
    (
        "t_wall_ibc1",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (19, &["2"]),
            (21, &["1", "1.5", "1.0", "1", "2.5", "0.5", "0"]),
            (
                24,
                &[
                    "1", "1.0", "0.0,1.0", "0.,1.5", "0.1", "1", "3.0", "0.5,1.5", "0.2,0.", "0.3",
                    "0",
                ],
            ),
        ],
        Some((4909, 623, 489)),
    ),
    (
        "t_two_gates",
        1,
        &[(
            24,
            &[
                "1", "1.0", "0.0,1.0", "0.,1.5", "0.1", "1", "3.0", "0.5,1.5", "0.2,0.", "0.3", "0",
            ],
        )],
        Some((5257, 935, 801)),
    ),
    (
        "s_obst_ibc1_60",
        1,
        &[
            (13, &["1"]),
            (14, &["1.0e-5"]),
            (19, &["4"]),
            (
                22,
                &[
                    "1", "1", "2", "3", "1.0,1.5", "0.03,0.6", "60", "1", "1", "2", "1", "2.5,2.7",
                    "0.3,0.9", "120", "0",
                ],
            ),
        ],
        Some((4909, 658, 658)),
    ),
    (
        "s_obst_ibc2_hollow_slope",
        1,
        &[
            (19, &["4"]),
            (
                22,
                &[
                    "1", "1", "2", "1", "1.0,1.5", "0.03,0.6", "60", "1", "1", "1", "1", "2.5,2.7",
                    "0.3,0.9", "120", "0",
                ],
            ),
        ],
        Some((5389, 1096, 1096)),
    ),
];

/// FNV-1a 64 fingerprints of the files the Fortran SPHYSICSgen_2D (gfortran 12 -O3) wrote for
/// the derived decks (see [`fingerprint`]); decks it stops on or answers with garbage are absent.
const FORTRAN_FINGERPRINTS: &[(&str, u64)] = &[
    ("beeman", 0x7fd6e57c5b676897),
    ("beta5", 0xa250208d5e96279c),
    ("box_piston", 0x77cbe5967775090b),
    ("box_piston_ibc1", 0xce1f154957bc9c10),
    ("c3_bcc", 0xe77a284552fd6763),
    ("c3_file", 0xf3ce57aa9cd12ed0),
    ("c3_gate", 0xf057540071286958),
    ("c3_ibc2", 0x7ec5f98486c62063),
    ("c3_ibc2_bcc", 0x7eaa216e5147cc28),
    ("c3_nowm", 0x04f074fbe7c1bf3c),
    ("c3_piston", 0x2c5514425467001d),
    ("c3_rect", 0x873bf035e73f6d9f),
    ("c3_rect_ibc2", 0xd34ef59b36fc80bc),
    ("c3_wave", 0x1991c6659fdf7731),
    ("c3_zz0", 0x261c0ca714633743),
    ("c4_ibc2", 0xcd88ef94389552bb),
    ("c6_antifer", 0x7ebe597aee115739),
    ("c6_antifer_rot", 0x09fe2ab400543fcf),
    ("c6_ibc2", 0x6b113c719cb570df),
    ("c6_ibc2_antifer", 0x45306729d37aa6c8),
    ("c6_rot", 0xfeff6c9c8c0d631d),
    ("c7_ibc2", 0x64a0811101075363),
    ("c7_ibc2_bcc", 0x25787b8df6ffda2a),
    ("c8_ibc1", 0x70b70c8cf1cf6753),
    ("c8_rot", 0x1afe2733d3c1cb7f),
    ("corr", 0x230701ed0371e234),
    ("drop", 0xa73f2deb7a91614f),
    ("drop_sc", 0xc71578f6fbd03239),
    ("hollow_ibc1", 0xa83c6e88e0da2bff),
    ("ibc1", 0x29e4ac2bd5a4a94b),
    ("ideal", 0x5560f38e70894616),
    ("k1", 0xec111164cffe8860),
    ("k2", 0x8387d844c24635c7),
    ("k3", 0x09499cb5a05cac6a),
    ("morris", 0xaaac07da61741912),
    ("perx_ibc1", 0x81a130121ce46dac),
    ("perz", 0x82e0985d97c056d4),
    ("restart2", 0x5e15f4e990c1c738),
    ("riemann2", 0xe11aee50fd9f4216),
    ("sc", 0xd759002a51b437dd),
    ("set", 0x341ff5c2e95d108f),
    ("solid60", 0x92950c1278dc057d),
    ("sympl", 0xbcfadbf462a1163a),
    ("verlet", 0x5e80a7fdf0875c5c),
    ("wall", 0x1e43b39960fa0f03),
    ("w_c8_ibc1_bcc", 0x70b70c8cf1cf6753),
    ("w_c8_ndens1", 0xb9ed26b2eb04c463),
    ("w_c8_perz", 0xfd474bfd86cd3a83),
    ("x_beta_fill_corr", 0x71ddc031123b02fd),
    ("x_dp", 0x230701ed0371e234),
    ("x_drop_ibc1", 0xd41f40f13eb53901),
    ("x_fb_box", 0x9982fcb307570260),
    ("x_fb_box_ibc1", 0xb1d4f89fac9919f0),
    ("x_gate_ibc1", 0x9c4f62985428dd9c),
    ("x_kc1", 0xe0c47f34f506863b),
    ("x_kc2", 0x6210527c0288fb06),
    ("x_restart1", 0x21fec2915e0799b1),
    ("x_restart3", 0x1a78d90e1da97c37),
    ("x_set_ibc1", 0xad71cc5896600a89),
    ("x_trap_ibc1", 0xf763b4b87fa7f1be),
    ("x_two_fill_corr", 0x14b2ca013f0540e9),
    ("x_two_trap", 0xce3634cda542f7a3),
    ("x_two_trap_rect", 0x09079a0b40a9fb1a),
    ("x_wall_beta", 0x77eb489fd8475a1a),
    ("y_beta0", 0x739cc2a53ab0686a),
    ("y_dry", 0xcebcd59df7826b1e),
    ("y_fb_ibc1", 0xb476fc999062eecb),
    ("y_flat_only", 0xe3afe416d3b97469),
    ("y_trap_rect", 0xb274e10fb7b4e27d),
    ("y_two_freq", 0x8271fe5644bca56c),
    ("y_two_freq_piston", 0x5410282963e6bedd),
    ("y_wave_bcc", 0xb67c5b2fd58783e5),
    ("y_wave_ibc2", 0x1640c58b9a2b5d96),
    ("y_wave_only", 0xe976bb165bb8a994),
    ("z_wedge_bcc_ibc2", 0xfa5803536a5a142b),
    ("z_wedge_dxw", 0xf0b78f229d8142d5),
    ("u_c8_corr", 0x495052cd0a75f7a0),
    ("u_drop_bcc_ibc1", 0xd41f40f13eb53901),
    ("u_gate_beach_ibc2", 0xa1f6403ba6a42686),
    ("u_ideal_beach", 0x719dc61789ab4c45),
    ("u_ideal_corr", 0x5560f38e70894616),
    ("u_lattice3", 0xcfc1f174090a08a4),
    ("u_morris_beach", 0xd2b940bbce1d7f0a),
    ("u_negbeta_box", 0x84401bf71f00908c),
    ("u_pery_beach", 0x10aaee26c0c5c0ef),
    ("v_two_wm", 0xb675f22760ef4bbe),
    ("t_wall_ibc1", 0x4614c18f2daed671),
    ("t_two_gates", 0x6e382205d0290b0d),
    ("s_obst_ibc1_60", 0x33a97e895383fae4),
    ("s_obst_ibc2_hollow_slope", 0x603b155608589dad),
];

/// The generator files compared, in fingerprint order.
const FILES: [&str; 12] = [
    "INDAT",
    "IPART",
    "matlabin",
    "gate",
    "obstacle",
    "wavemaker",
    "fort.66",
    "Floating_Bodies.txt",
    "Tsunami_Landslide.txt",
    "NORMALS.init",
    "Benchmark_4_initialPositions.dat",
    "RESTART",
];

/// FNV-1a 64 over, for each file of [`FILES`] present in `dir`: its name, a 0 byte, its length
/// (8 bytes little-endian) and its bytes.
fn fingerprint(dir: &Path) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for f in FILES {
        let Ok(data) = std::fs::read(dir.join(f)) else {
            continue;
        };
        let mut bytes = f.as_bytes().to_vec();
        bytes.push(0);
        bytes.extend_from_slice(&(data.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&data);
        for b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x100000001b3);
        }
    }
    h
}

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
        if let Some((_, fp)) = FORTRAN_FINGERPRINTS.iter().find(|f| f.0 == *name) {
            let ours = fingerprint(&dir);
            if ours != *fp {
                errs.push(format!(
                    "{name}: files differ from the Fortran's (fingerprint {ours:016x}, want {fp:016x})"
                ));
            }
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

#[test]
fn project_decks_generate_with_the_fortran_counts() {
    let inputs = Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs");
    for (name, want) in [
        ("dambreak.txt", (1943, 443, 443)),
        ("dambreak_tiny.txt", (368, 143, 143)),
    ] {
        let text = std::fs::read_to_string(inputs.join(name)).unwrap();
        let dir = fresh_dir(name);
        generate(name, &text, &dir).unwrap_or_else(|e| panic!("{name}: {e:#}"));
        assert_eq!(indat_counts(&dir), want, "{name}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn second_and_later_paddles_go_to_fort_66() {
    let Some(g) = golden() else { return };
    let pist: &[&str] = &[
        "1", "1", "0.1", "0.0,1.0", "0.0", "1", "0.05", "1.0", "0", "0", "1", "1", "0.5",
        "0.0,1.0", "0.0", "1", "0.03", "1.0", "0", "0", "1", "1", "0.9", "0.0,0.5", "0.0", "1",
        "0.02", "1.0", "0", "0", "0",
    ];
    let text = deck(&g, 1, &[(23, pist)]);
    let dir = fresh_dir("three-paddles");
    generate("three paddles", &text, &dir).unwrap();
    // the Fortran build: np 5289; `wavemaker` holds the answer and the first paddle (16
    // lines), `fort.66` only the last paddle (15 lines, particles 934..967)
    assert_eq!(indat_counts(&dir).0, 5289);
    assert_eq!(count_lines(&dir.join("wavemaker")), 16);
    let f66 = std::fs::read_to_string(dir.join("fort.66")).unwrap();
    assert_eq!(f66.lines().count(), 15);
    assert_eq!(f66.lines().nth(1).unwrap().trim(), "934");
    assert_eq!(f66.lines().nth(2).unwrap().trim(), "967");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Geometry 3 deck: Case1 with the geometry answer 3 and its BOX prompts removed.
fn external_deck(g: &Path, ibc1: bool) -> String {
    let mut edits: Vec<Edit> = vec![(15, &["3"])];
    edits.extend((16..=30).map(|k| (k, &[][..])));
    if ibc1 {
        edits.push((13, &["1"]));
        edits.push((14, &["1.0e-5"]));
    }
    deck(g, 1, &edits)
}

/// INI_POS_VEL: np=900, nb=nbf=801, Case1's dx, dz and lattice, and x z u w of Case1's first
/// 900 IPART records (as the fields are written there).
fn ini_pos_vel(g: &Path) -> String {
    let ipart = std::fs::read_to_string(g.join("Case1/short/IPART")).unwrap();
    let mut s = String::from("900 801 801\n0.03 0.03\n2\n");
    for l in ipart.lines().take(900) {
        let f: Vec<&str> = l.split_whitespace().collect();
        s.push_str(&format!("{} {} {} {}\n", f[0], f[1], f[2], f[3]));
    }
    s
}

#[test]
fn external_geometry_matches_the_fortran_build() {
    let Some(g) = golden() else { return };
    // fingerprints of what the gfortran build writes for these two decks
    for (ibc1, want) in [(false, 0xc2ecafcf51f2b13bu64), (true, 0x51349f99b90cfdcb)] {
        let dir = fresh_dir(if ibc1 { "ext1" } else { "ext2" });
        std::fs::write(dir.join("INI_POS_VEL"), ini_pos_vel(&g)).unwrap();
        generate("external", &external_deck(&g, ibc1), &dir).unwrap();
        assert_eq!(indat_counts(&dir), (900, 801, 801));
        assert_eq!(fingerprint(&dir), want, "ibc1 = {ibc1}");
        for f in ["obstacle", "gate", "wavemaker", "Floating_Bodies.txt"] {
            assert!(
                !dir.join(f).exists(),
                "{f} written for an external geometry"
            );
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
    // without the file: an error naming it, nothing written
    let dir = fresh_dir("ext-missing");
    let e = generate("external", &external_deck(&g, false), &dir).unwrap_err();
    assert!(format!("{e:#}").contains("INI_POS_VEL"), "{e:#}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
    // a short particle list: an error with the file and line
    std::fs::write(
        dir.join("INI_POS_VEL"),
        "3 1 1\n0.03 0.03\n1\n0 0 0 0\n0.1 0.1 0 0\n",
    )
    .unwrap();
    let e = format!(
        "{:#}",
        generate("external", &external_deck(&g, false), &dir).unwrap_err()
    );
    assert!(
        e.contains("INI_POS_VEL") && e.contains("end of file"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
