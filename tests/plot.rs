//! `sphysics plot`: the pictures are valid PNG files (signature, every chunk's CRC, IHDR first,
//! IDAT, IEND last) of the size asked for, written into DIR/plots (or --out), and bad requests
//! are one line with a non-zero exit status.

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::OnceLock;

mod common;
use common::{case_into, ok, tiny_deck_path, vorticity_deck};

fn sphysics(args: &[&str]) -> Output {
    common::sphysics(Path::new("."), args)
}

/// The tiny dam break with vorticity, run once for every test of this file.
fn run_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plot");
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(&root).unwrap();
        let p = vorticity_deck(&root);
        let run = root.join("run");
        case_into(&p, &run, &[]);
        run
    })
}

fn crc32(data: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// Checks the PNG structure of `path`; returns (width, height).
fn png_size(path: &Path) -> (u32, u32) {
    let b = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(
        &b[..8],
        b"\x89PNG\r\n\x1a\n",
        "{}: PNG signature",
        path.display()
    );
    let mut at = 8;
    let mut kinds = Vec::new();
    let mut size = (0, 0);
    while at + 12 <= b.len() {
        let len = u32::from_be_bytes(b[at..at + 4].try_into().unwrap()) as usize;
        let kind = &b[at + 4..at + 8];
        assert!(
            at + 12 + len <= b.len(),
            "{}: truncated chunk",
            path.display()
        );
        let data = &b[at + 8..at + 8 + len];
        let crc = u32::from_be_bytes(b[at + 8 + len..at + 12 + len].try_into().unwrap());
        assert_eq!(
            crc,
            crc32(&b[at + 4..at + 8 + len]),
            "{}: CRC",
            path.display()
        );
        if kind == b"IHDR" {
            size = (
                u32::from_be_bytes(data[0..4].try_into().unwrap()),
                u32::from_be_bytes(data[4..8].try_into().unwrap()),
            );
        }
        kinds.push(String::from_utf8_lossy(kind).into_owned());
        at += 12 + len;
    }
    assert_eq!(
        at,
        b.len(),
        "{}: bytes after the last chunk",
        path.display()
    );
    assert_eq!(kinds.first().map(String::as_str), Some("IHDR"));
    assert_eq!(kinds.last().map(String::as_str), Some("IEND"));
    assert!(
        kinds.iter().any(|k| k == "IDAT"),
        "{}: no IDAT",
        path.display()
    );
    size
}

#[test]
fn one_frame_at_the_size_asked() {
    let run = run_dir();
    let out = ok(
        &sphysics(&[
            "plot",
            run.to_str().unwrap(),
            "--frame",
            "2",
            "--field",
            "pressure",
            "--size",
            "900x500",
        ]),
        "plot --frame 2",
    );
    let png = run.join("plots/PART_0002_pressure.png");
    assert!(out.contains("PART_0002_pressure.png"), "{out}");
    assert_eq!(png_size(&png), (900, 500));
}

#[test]
fn every_frame_coloured_by_vorticity_and_speed() {
    let run = run_dir();
    let dest = run.parent().unwrap().join("pictures");
    let o = sphysics(&[
        "plot",
        run.to_str().unwrap(),
        "--all",
        "--field",
        "vorticity",
        "--out",
        dest.to_str().unwrap(),
    ]);
    ok(&o, "plot --all --field vorticity");
    // IPART has no vorticity: left out with a warning
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("sphysics: warning:") && err.contains("IPART"),
        "{err}"
    );
    let mut n = 0;
    for e in std::fs::read_dir(&dest).unwrap() {
        let p = e.unwrap().path();
        assert_eq!(png_size(&p), (1280, 720), "{}", p.display());
        n += 1;
    }
    // one picture per PART_nnnn the run wrote, and EPART
    let parts = std::fs::read_dir(run)
        .unwrap()
        .filter(|e| {
            let name = e.as_ref().unwrap().file_name();
            let name = name.to_string_lossy();
            name.starts_with("PART_") && name.len() == 9
        })
        .count();
    assert!(parts >= 3, "the run wrote {parts} PART files");
    assert_eq!(n, parts + 1);
    ok(
        &sphysics(&[
            "plot",
            run.to_str().unwrap(),
            "--frame",
            "0",
            "--field",
            "speed",
        ]),
        "plot --frame 0 --field speed",
    );
    assert_eq!(png_size(&run.join("plots/IPART_speed.png")), (1280, 720));
}

#[test]
fn the_series() {
    let run = run_dir();
    ok(
        &sphysics(&[
            "plot",
            run.to_str().unwrap(),
            "--series",
            "--size",
            "1000x800",
        ]),
        "plot --series",
    );
    for f in ["ENERGY.png", "DT.png"] {
        assert_eq!(png_size(&run.join("plots").join(f)), (1000, 800), "{f}");
    }
}

#[test]
fn bad_requests_are_one_line() {
    let run = run_dir();
    let d = run.to_str().unwrap();
    for (args, code, says) in [
        (vec!["plot", d, "--frame", "99"], 1, "PART_0099: not found"),
        (vec!["plot", d], 2, "--frame"),
        (vec!["plot", d, "--series", "--size", "10x10"], 2, "pixels"),
        // a leading minus reaches the value's own check (clap took it for an option)
        (
            vec!["plot", d, "--series", "--size", "-5x10"],
            2,
            "expected WIDTHxHEIGHT in pixels",
        ),
        (vec!["plot", d, "--frame", "-1"], 2, "-1 is not in 0..="),
        (
            vec!["plot", d, "--frame", "1", "--field", "colour"],
            2,
            "colour",
        ),
    ] {
        let o = sphysics(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    // a run without vorticity files
    let root = run.parent().unwrap().join("novort");
    let _ = std::fs::remove_dir_all(&root);
    case_into(&tiny_deck_path(), &root, &[]);
    let o = sphysics(&[
        "plot",
        root.to_str().unwrap(),
        "--frame",
        "1",
        "--field",
        "vorticity",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("i_vort = 1"), "{err}");
    assert!(!root.join("plots/PART_0001_vorticity.png").exists());
}

/// `--all` on a folder without any particle file is an error, as `--frame` is, not a success
/// that wrote nothing.
#[test]
fn all_without_particle_files_is_an_error() {
    let root = run_dir().parent().unwrap().join("only-indat");
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    std::fs::copy(run_dir().join("INDAT"), root.join("INDAT")).unwrap();
    let o = sphysics(&["plot", root.to_str().unwrap(), "--all"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(
        err.trim_end(),
        format!(
            "sphysics: {}: no particle file (IPART, PART_nnnn, EPART) to plot",
            root.display()
        )
    );
    assert!(!root.join("plots").exists(), "plot wrote its folder");
}

/// A PART file holding gfortran's `NaN` and `Infinity` (a run that went unstable) still makes
/// a picture: those particles are left out, with one warning naming the file, the count and
/// the first.
#[test]
fn particles_with_non_finite_fields_are_left_out_of_the_picture() {
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plot-non-finite");
    let _ = std::fs::remove_dir_all(&root);
    let run = root.join("run");
    case_into(&tiny_deck_path(), &run, &[]);
    let part = run.join("PART_0002");
    common::put_non_finite(
        &part,
        &[
            (250, 0, "Infinity"),
            (250, 1, "NaN"),
            (320, 5, "NaN"),
            (3, 1, "-Infinity"),
        ],
    );
    for field in ["pressure", "speed"] {
        let o = sphysics(&[
            "plot",
            run.to_str().unwrap(),
            "--frame",
            "2",
            "--field",
            field,
        ]);
        ok(&o, "sphysics plot");
        assert_eq!(
            common::warnings(&o),
            [format!(
                "sphysics: warning: {}: 3 particles with a non-finite field (the first: line 3, field 2 z = -Infinity): left out of the picture",
                part.display()
            )]
        );
        let png = run.join(format!("plots/PART_0002_{field}.png"));
        assert_eq!(png_size(&png), (1280, 720));
    }
    // the untouched frames give no warning
    let o = sphysics(&["plot", run.to_str().unwrap(), "--frame", "1"]);
    ok(&o, "sphysics plot");
    assert!(
        common::warnings(&o).is_empty(),
        "{:?}",
        common::warnings(&o)
    );
}

/// A VORT file holding `NaN` or `Infinity` for some particles: the fluid ones among them are
/// left out of the vorticity picture, with one warning naming the VORT file and counting only
/// those (a wall particle's vorticity colours nothing); the vorticity-free pictures say nothing.
#[test]
fn non_finite_vorticity_is_left_out_with_a_warning_on_the_vort_file() {
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plot-non-finite-vort");
    let _ = std::fs::remove_dir_all(&root);
    let run = root.join("run");
    common::copy_files(run_dir(), &run);
    let indat = std::fs::read_to_string(run.join("INDAT")).unwrap();
    let nb = legacy_format::indat::Indat::parse("INDAT", &indat)
        .unwrap()
        .nb as usize;
    let vort = run.join("VORT_0001");
    common::put_non_finite(
        &vort,
        &[(1, 0, "NaN"), (nb + 3, 0, "Infinity"), (nb + 7, 0, "NaN")],
    );
    let args = ["plot", run.to_str().unwrap(), "--frame", "1"];
    let o = sphysics(&[&args[..], &["--field", "vorticity"]].concat());
    ok(&o, "sphysics plot --field vorticity");
    assert_eq!(
        common::warnings(&o),
        [format!(
            "sphysics: warning: {}: 2 vorticity values not finite (the first: line {} = Infinity): left out of the picture",
            vort.display(),
            nb + 3
        )]
    );
    assert_eq!(
        png_size(&run.join("plots/PART_0001_vorticity.png")),
        (1280, 720)
    );
    let o = sphysics(&args);
    ok(&o, "sphysics plot");
    assert!(
        common::warnings(&o).is_empty(),
        "{:?}",
        common::warnings(&o)
    );
}

/// `--series` on a DT with a line of garbage in the middle, or a last line cut short, is
/// refused at that line, as ENERGY is (both were left out without a word); a line of NaN (a
/// run that went unstable) is left out with a warning naming it.
#[test]
fn series_refuses_a_dt_line_that_is_not_four_reals() {
    let root = run_dir().parent().unwrap().join("bad-dt");
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    for f in ["INDAT", "ENERGY"] {
        std::fs::copy(run_dir().join(f), root.join(f)).unwrap();
    }
    let dt = std::fs::read_to_string(run_dir().join("DT")).unwrap();
    let lines: Vec<&str> = dt.lines().collect();
    assert!(lines.len() >= 4, "{dt}");
    let out = root.join("plots");
    let series = || {
        sphysics(&[
            "plot",
            root.to_str().unwrap(),
            "--series",
            "--out",
            out.to_str().unwrap(),
        ])
    };
    let p = root.join("DT");
    // garbage in the middle
    let mut edited = lines.clone();
    edited[2] = "garbage here";
    std::fs::write(&p, edited.join("\n") + "\n").unwrap();
    let o = series();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(
        err.trim_end(),
        format!(
            "sphysics: {}:3: a DT line `time dt_1 dt_2 dt_new` (4 reals), found \"garbage here\"",
            p.display()
        )
    );
    assert!(!out.join("DT.png").exists());
    // the last line cut in its third number
    let last = lines[lines.len() - 1];
    let cut = &last[..last.len() - 30];
    let text = lines[..lines.len() - 1].join("\n") + "\n" + cut;
    std::fs::write(&p, text).unwrap();
    let o = series();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.trim_end().ends_with(&format!(
            "DT:{}: a DT line `time dt_1 dt_2 dt_new` (4 reals), found {:?}",
            lines.len(),
            cut.trim()
        )),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    // a line of NaN: left out, with one warning
    let mut edited = lines.clone();
    let nan = "   2.00000000E-02              NaN              NaN              NaN";
    edited[2] = nan;
    std::fs::write(&p, edited.join("\n") + "\n").unwrap();
    let o = series();
    ok(&o, "plot --series");
    assert_eq!(
        common::warnings(&o),
        [format!(
            "sphysics: warning: {}:3: 1 line(s) with a non-finite value (the first here): left out of the picture",
            p.display()
        )]
    );
    assert_eq!(png_size(&out.join("DT.png")), (1280, 720));
}

/// An ENERGY record holding gfortran's `NaN` (a run that went unstable) is left out of the
/// picture with a warning naming its line, as DT's and the PART files' are (it refused the
/// whole file).
#[test]
fn series_leaves_out_an_energy_record_of_nan_with_a_warning() {
    let root = run_dir().parent().unwrap().join("nan-energy");
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(&root).unwrap();
    for f in ["INDAT", "DT"] {
        std::fs::copy(run_dir().join(f), root.join(f)).unwrap();
    }
    let energy = std::fs::read_to_string(run_dir().join("ENERGY")).unwrap();
    let mut lines: Vec<String> = energy.lines().map(String::from).collect();
    assert!(lines.len() >= 3, "{energy}");
    lines[2].replace_range(16..32, &format!("{:>16}", "NaN"));
    let p = root.join("ENERGY");
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    let o = sphysics(&["plot", root.to_str().unwrap(), "--series"]);
    ok(&o, "plot --series");
    assert_eq!(
        common::warnings(&o),
        [format!(
            "sphysics: warning: {}:3: 1 record(s) with a non-finite value (the first here): left out of the picture",
            p.display()
        )]
    );
    assert_eq!(png_size(&root.join("plots/ENERGY.png")), (1280, 720));
}
