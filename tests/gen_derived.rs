//! Decks derived from the demo ones with other option values: each kernel, algorithm, boundary
//! type, paddle type, obstacles, walls, gates, drop, set, wave, wedge and floating bodies. Each
//! must generate without error, with the particle counts (np, nb, nbf) that the Fortran
//! SPHYSICSgen_2D (gfortran 12 -O3) gives for the same deck, and files byte-identical to the
//! Fortran's (compared through a fingerprint) wherever the Fortran gives a defined answer.
//! Also: the errors (unreadable paddle file, refused options) and that an error writes nothing.

use std::path::Path;

mod common;
use common::{data_file, fnv1a64, golden, hash_table, TempDir};

/// A line edit of a demo deck: the 1-based line and the lines that replace it (none: deleted).
type Edit<'a> = (usize, &'a [&'a str]);

/// A derived deck of `tests/data/gen_derived/decks.txt`.
struct Derived {
    name: String,
    case: u32,
    edits: Vec<(usize, Vec<String>)>,
    /// the Fortran's (np, nb, nbf); None where it answers with garbage
    counts: Option<(i32, i32, i32)>,
}

/// Reads `tests/data/gen_derived/decks.txt`: a deck is a header `[name] CaseN np nb nbf` (`-`
/// for no counts) and one line per edit, `line: replacement | replacement ...` (nothing after
/// the colon deletes the line). The first edit of a line number wins.
fn derived_decks() -> Vec<Derived> {
    let p = data_file("gen_derived/decks.txt");
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let mut decks: Vec<Derived> = Vec::new();
    for (k, l) in text.lines().enumerate() {
        let bad = || -> ! { panic!("{}:{}: unexpected {l:?}", p.display(), k + 1) };
        if let Some(head) = l.strip_prefix('[') {
            let (name, rest) = head.split_once("] ").unwrap_or_else(|| bad());
            let f: Vec<&str> = rest.split_whitespace().collect();
            let case = f.first().and_then(|c| c.strip_prefix("Case")?.parse().ok());
            let n: Vec<i32> = f.iter().skip(1).filter_map(|s| s.parse().ok()).collect();
            let counts = match (&f[1..], n.len()) {
                (["-"], 0) => None,
                ([_, _, _], 3) => Some((n[0], n[1], n[2])),
                _ => bad(),
            };
            decks.push(Derived {
                name: name.to_string(),
                case: case.unwrap_or_else(|| bad()),
                edits: Vec::new(),
                counts,
            });
        } else {
            let (line, rep) = l.split_once(':').unwrap_or_else(|| bad());
            let rep = match rep.trim() {
                "" => Vec::new(),
                r => r.split(" | ").map(str::to_string).collect(),
            };
            let line = line.parse().unwrap_or_else(|_| bad());
            let Some(deck) = decks.last_mut() else { bad() };
            deck.edits.push((line, rep));
        }
    }
    decks
}

/// The Fortran's fingerprints (see [`fingerprint`]) by deck name, from
/// `tests/data/gen_derived/fingerprints.fnv1a64`; decks it stops on or answers with garbage
/// for are absent.
fn fortran_fingerprints() -> Vec<(String, u64)> {
    hash_table("gen_derived/fingerprints.fnv1a64")
        .into_iter()
        .map(|(n, h)| {
            let v = u64::from_str_radix(&h, 16).unwrap_or_else(|e| panic!("{n}: {h}: {e}"));
            (n, v)
        })
        .collect()
}

/// The Fortran's fingerprint of deck `name`.
fn fortran_fingerprint(name: &str) -> u64 {
    let t = fortran_fingerprints();
    t.iter()
        .find(|f| f.0 == name)
        .unwrap_or_else(|| panic!("gen_derived/fingerprints.fnv1a64 has no {name}"))
        .1
}

/// The generator files compared, in fingerprint order.
const FILES: &str = "INDAT IPART matlabin gate obstacle wavemaker fort.66 Floating_Bodies.txt \
                     Tsunami_Landslide.txt NORMALS.init Benchmark_4_initialPositions.dat RESTART";

/// FNV-1a 64 over, for each file of [`FILES`] present in `dir`: its name, a 0 byte, its length
/// (8 bytes little-endian) and its bytes.
fn fingerprint(dir: &Path) -> u64 {
    let mut bytes = Vec::new();
    for f in FILES.split_whitespace() {
        let Ok(data) = std::fs::read(dir.join(f)) else {
            continue;
        };
        bytes.extend_from_slice(f.as_bytes());
        bytes.push(0);
        bytes.extend_from_slice(&(data.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&data);
    }
    fnv1a64(&bytes)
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

/// Golden CaseN's deck with `edits`.
fn deck(g: &Path, n: u32, edits: &[Edit]) -> String {
    let t = std::fs::read_to_string(g.join(format!("Case{n}/short/Case{n}.txt"))).unwrap();
    edit(&t, edits)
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
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn derived_decks_generate_with_the_fortran_counts() {
    let g = golden();
    let paddle = g.join("Case7/short/FocusWavePaddle.dat");
    let decks = derived_decks();
    let fingerprints = fortran_fingerprints();
    for (name, _) in &fingerprints {
        assert!(
            decks.iter().any(|d| d.name == *name) || name.starts_with("external"),
            "gen_derived/fingerprints.fnv1a64: {name} is no deck of gen_derived/decks.txt"
        );
    }
    let mut errs = Vec::new();
    for Derived {
        name,
        case,
        edits,
        counts: want,
    } in &decks
    {
        let lines: Vec<Vec<&str>> = edits
            .iter()
            .map(|e| e.1.iter().map(String::as_str).collect())
            .collect();
        let edits: Vec<Edit> = edits
            .iter()
            .zip(&lines)
            .map(|(e, l)| (e.0, &l[..]))
            .collect();
        let text = deck(&g, *case, &edits);
        let dir = TempDir::new(&format!("gen-derived-{name}"));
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
        if let Some((_, fp)) = fingerprints.iter().find(|f| f.0 == *name) {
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
        // the options known from the deck alone are the INDAT and Floating_Bodies.txt written
        let case = legacy_format::deck::parse_deck(name, &text).unwrap();
        let opts = sphysics::gen::options(&case).unwrap();
        let mut indat = opts.indat.clone();
        (indat.np, indat.nb, indat.nbf) = (np, nb, nbf);
        if indat.to_text() != std::fs::read_to_string(dir.join("INDAT")).unwrap() {
            errs.push(format!(
                "{name}: gen::options gives another INDAT than the one written"
            ));
        }
        let bodies = std::fs::read_to_string(dir.join("Floating_Bodies.txt")).unwrap();
        let first = legacy_format::sidefiles::FloatingBodiesFile::<f64>::parse("FB", &bodies)
            .unwrap()
            .first_answer;
        if opts.floating_bodies != (first == 1) {
            errs.push(format!(
                "{name}: gen::options says floating bodies {}, Floating_Bodies.txt answers {first}",
                opts.floating_bodies
            ));
        }
        let restart = text.lines().next().unwrap().trim_start().starts_with('2');
        if restart != dir.join("RESTART").exists() {
            errs.push(format!(
                "{name}: RESTART presence does not follow i_restartRun"
            ));
        }
    }
    assert!(errs.is_empty(), "\n{}", errs.join("\n"));
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn unreadable_paddle_file_is_an_error_naming_it_and_writes_nothing() {
    let g = golden();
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
    let dir = TempDir::new("gen-derived-nopaddle");
    let e = generate("nopaddle", &text, &dir).expect_err("a missing paddle file must fail");
    let msg = format!("{e:#}");
    assert!(msg.contains("NoSuchPaddle.dat"), "{msg}");
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "files were written"
    );
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn refused_options_are_errors() {
    let g = golden();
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
            // the trapezoid's last side, (2.4, 4.0) to (2.6, 0.0), is continued to z = -0.4:
            // SPHYSICSgen_2D stops in position_check (particle 846, cell number < 1)
            "trapezoid side continued below the bed",
            1,
            &[(
                22,
                &["1", "2", "2.0,0.0", "2.2,4.0", "2.4,4.0", "2.6,0.0", "0"],
            )],
            "position_check",
        ),
    ];
    for (what, n, edits, needle) in cases {
        let text = deck(&g, *n, edits);
        let dir = TempDir::new("gen-derived-refused");
        let e = generate(what, &text, &dir).expect_err(what);
        let msg = format!("{e:#}");
        assert!(msg.contains(needle), "{what}: {msg}");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "{what}: files were written"
        );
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
        let dir = TempDir::new(&format!("gen-derived-{name}"));
        generate(name, &text, &dir).unwrap_or_else(|e| panic!("{name}: {e:#}"));
        assert_eq!(indat_counts(&dir), want, "{name}");
    }
}

#[test]
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn second_and_later_paddles_go_to_fort_66() {
    let g = golden();
    let pist: &[&str] = &[
        "1", "1", "0.1", "0.0,1.0", "0.0", "1", "0.05", "1.0", "0", "0", "1", "1", "0.5",
        "0.0,1.0", "0.0", "1", "0.03", "1.0", "0", "0", "1", "1", "0.9", "0.0,0.5", "0.0", "1",
        "0.02", "1.0", "0", "0", "0",
    ];
    let text = deck(&g, 1, &[(23, pist)]);
    let dir = TempDir::new("gen-derived-three-paddles");
    generate("three paddles", &text, &dir).unwrap();
    // the Fortran build: np 5289; `wavemaker` holds the answer and the first paddle (16
    // lines), `fort.66` only the last paddle (15 lines, particles 934..967)
    assert_eq!(indat_counts(&dir).0, 5289);
    assert_eq!(count_lines(&dir.join("wavemaker")), 16);
    let f66 = std::fs::read_to_string(dir.join("fort.66")).unwrap();
    assert_eq!(f66.lines().count(), 15);
    assert_eq!(f66.lines().nth(1).unwrap().trim(), "934");
    assert_eq!(f66.lines().nth(2).unwrap().trim(), "967");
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
#[cfg_attr(skip_golden, ignore = "SPHYSICS_SKIP_GOLDEN=1")]
fn external_geometry_matches_the_fortran_build() {
    let g = golden();
    // the fingerprints of what the gfortran build writes for these two decks
    for (ibc1, want) in [
        (false, fortran_fingerprint("external")),
        (true, fortran_fingerprint("external_ibc1")),
    ] {
        let dir = TempDir::new(if ibc1 {
            "gen-derived-ext1"
        } else {
            "gen-derived-ext2"
        });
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
    }
    // without the file: an error naming it, nothing written
    let dir = TempDir::new("gen-derived-ext-missing");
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
}
