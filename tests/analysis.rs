//! `sphysics surface`, `front` and `compare` on small runs: still water (the surface stays at
//! its depth), the initial column (a step), a front against the Martin & Moyce table, and
//! one-line errors naming file and line.

use sphysics::analysis::{compare, front, surface, table::Table};
use std::path::{Path, PathBuf};
use std::process::Output;

mod common;

fn scratch(name: &str) -> PathBuf {
    common::target_scratch("analysis", name)
}

fn sphysics(args: &[&str]) -> Output {
    common::sphysics(Path::new("."), args)
}

fn ok(o: Output) -> String {
    assert!(
        o.status.success(),
        "sphysics failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// The tiny dam-break deck with some answers replaced (by their note's first words).
fn tiny_with(changes: &[(&str, &str)]) -> String {
    common::tiny_deck()
        .lines()
        .map(|l| {
            for (note, answer) in changes {
                if l.contains(note) {
                    return format!("{answer:<20}{note}");
                }
            }
            l.to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

/// `sphysics compare` of `csv` (written as `dir/name`) with `reference` (else with itself):
/// its output, as text and parsed.
fn compare_with(dir: &Path, name: &str, csv: &str, reference: Option<&Path>) -> (String, Table) {
    let f = dir.join(name);
    std::fs::write(&f, csv).unwrap();
    let reference = reference.unwrap_or(&f);
    let out = ok(sphysics(&[
        "compare",
        f.to_str().unwrap(),
        reference.to_str().unwrap(),
    ]));
    let table = Table::parse("compare", &out).unwrap();
    (out, table)
}

/// Generates and runs `deck` in a scratch folder.
fn case(name: &str, deck: &str) -> PathBuf {
    let d = scratch(name);
    std::fs::write(d.join("deck.txt"), deck).unwrap();
    let deck = d.join("deck.txt");
    ok(sphysics(&["case", deck.to_str().unwrap()]));
    d
}

#[test]
fn still_water_stays_at_its_depth_in_every_interior_bin() {
    // the 0.3 m tank filled wall to wall to z = 0.1 m, 0.1 s
    let dir = case(
        "still",
        &tiny_with(&[
            ("deepest water", "0.1"),
            ("water column, x", "0.01,0.29"),
            ("water column, z", "0.01,0.1"),
            ("simulated time", "0.1,0.02"),
        ]),
    );
    let p = surface::profiles(&dir, &surface::SurfaceOptions::default()).unwrap();
    assert_eq!(
        p.len(),
        6,
        "IPART, 4 PART files (the solver stops before t = tmax) and EPART"
    );
    assert_eq!(p[5].time, 0.1, "EPART stands for tmax");
    let dx = 0.01;
    for prof in &p {
        let mut interior = 0;
        for (x, h) in prof.x.iter().zip(&prof.h) {
            if *x > 0.005 && *x < 0.295 {
                interior += 1;
                assert!(
                    (h - 0.1).abs() <= dx / 2.0,
                    "t = {}, x = {x}: h = {h}",
                    prof.time
                );
            } else {
                assert_eq!(
                    *h, 0.0,
                    "t = {}, x = {x}: no water at or beyond the walls",
                    prof.time
                );
            }
        }
        assert_eq!(interior, 29, "bins centred on 0.01, 0.02, ..., 0.29");
    }
    // the CLI writes the same numbers
    let csv = ok(sphysics(&["surface", dir.to_str().unwrap()]));
    let t = Table::parse("surface", &csv).unwrap();
    assert_eq!(t.columns, ["time", "x", "h"]);
    assert_eq!(surface::from_table(&t).unwrap().len(), 6);
    // a run compared with itself has no error
    let (_, c) = compare_with(&dir, "s.csv", &csv, None);
    assert_eq!(c.columns, ["time", "n", "rmse", "error_norm"]);
    assert_eq!(c.rows.len(), 6);
    assert!(c
        .rows
        .iter()
        .all(|r| r.values[1] >= 31.0 && r.values[2] == 0.0));
    // an EPART whose run has not reached tmax (DT ends earlier: a fresh run under way, the
    // EPART left by an earlier one) is not a frame
    let dt = std::fs::read_to_string(dir.join("DT")).unwrap();
    let head: String = dt.lines().take(2).map(|l| format!("{l}\n")).collect();
    std::fs::write(dir.join("DT"), head).unwrap();
    let p = surface::profiles(&dir, &surface::SurfaceOptions::default()).unwrap();
    assert_eq!(p.len(), 5, "EPART taken before its run reached tmax");
}

#[test]
fn the_initial_column_is_a_step_and_the_front_moves_out() {
    let dir = case("column", &tiny_with(&[("simulated time", "0.1,0.01")]));
    let p = surface::profiles(&dir, &surface::SurfaceOptions::default()).unwrap();
    let ipart = &p[0];
    assert_eq!(ipart.time, 0.0);
    for (x, h) in ipart.x.iter().zip(&ipart.h) {
        let want = if *x > 0.005 && *x < 0.155 { 0.15 } else { 0.0 };
        assert!((h - want).abs() < 1e-6, "x = {x}: h = {h}, expected {want}");
    }
    // the front: 0.15 m at t = 0, then moving right; the height at the wall falls
    let f = front::fronts(&dir, &front::FrontOptions::default()).unwrap();
    assert_eq!(
        f.len(),
        11,
        "IPART, PART_0001..0009 (0.01 s apart), EPART at tmax"
    );
    assert_eq!(f[10].time, 0.1, "EPART stands for tmax");
    assert!(f[10].front >= f[9].front - 1e-3, "{:?}", f[10]);
    assert!((f[0].front - 0.15).abs() < 1e-6 && (f[0].height - 0.15).abs() < 1e-6);
    assert!(f[9].front > 0.2 && f[9].height < 0.14, "{:?}", f[9]);
    assert!(f.windows(2).all(|w| w[1].front >= w[0].front - 1e-3));
    // non-dimensional with a = 0.15 m (the column width from the wall at x = 0)
    let csv = ok(sphysics(&[
        "front",
        dir.to_str().unwrap(),
        "--scale",
        "0.15",
    ]));
    let t = Table::parse("front", &csv).unwrap();
    assert_eq!(t.columns, ["T", "Z", "H"]);
    assert!((t.rows[0].values[1] - 1.0).abs() < 1e-6);
    let t10 = 0.09 * (2.0 * 9.81 / 0.15f64).sqrt();
    assert!((t.rows[9].values[0] - t10).abs() < 1e-8);

    // against Martin & Moyce (1952): the rows inside the run, T <= 1.14 (EPART at 0.1 s), are
    // compared
    let t_end = 0.1 * (2.0 * 9.81 / 0.15f64).sqrt();
    assert!((t.rows[10].values[0] - t_end).abs() < 1e-8);
    let Some(mm) = validation("martin_moyce_1952_front_n2_2.csv") else {
        return;
    };
    let (out, c) = compare_with(&dir, "front.csv", &csv, Some(&mm));
    assert_eq!(c.columns, ["time", "result", "reference", "rel_error"]);
    let reference = front::from_table(&Table::read(&mm).unwrap()).unwrap();
    let inside: Vec<_> = reference.rows.iter().filter(|r| r.time <= t_end).collect();
    assert_eq!(c.rows.len(), inside.len());
    for (row, r) in c.rows.iter().zip(inside) {
        assert_eq!((row.values[0], row.values[2]), (r.time, r.front));
        let rel = (row.values[1] - r.front) / r.front;
        assert!((row.values[3] - rel).abs() < 1e-8);
        // a 15-column run is coarse: only a sanity bound here (the benchmark measures accuracy)
        assert!(rel.abs() < 0.3, "T = {}: {rel}", r.time);
    }
    assert!(out.contains("# without time shift: rms relative error = "));
    // the same through the library
    let res = front::from_table(&Table::parse("f", &csv).unwrap()).unwrap();
    let lib = compare::compare_fronts(&res, &reference, &Default::default()).unwrap();
    assert_eq!(lib.rows.len(), c.rows.len());
}

/// A validation table, or `None` (and a note) when the folder is absent.
fn validation(name: &str) -> Option<PathBuf> {
    let root = std::env::var_os("SPHYSICS_VALIDATION")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/validation"));
    let p = root.join(name);
    if p.is_file() {
        Some(p)
    } else {
        eprintln!("{}: not found, comparison skipped", p.display());
        None
    }
}

#[test]
fn errors_are_one_line_with_file_and_line() {
    let d = scratch("errors");
    let (a, b) = (d.join("a.csv"), d.join("b.csv"));
    std::fs::write(&a, "time,x,h\n0,0,0.1\n0,0.01,x\n").unwrap();
    std::fs::write(&b, "time,x,h\n0,0,0.1\n").unwrap();
    let o = sphysics(&["compare", a.to_str().unwrap(), b.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(
        e.trim_end(),
        format!(
            "sphysics: {}:3: a finite number in column h, found \"x\"",
            a.display()
        )
    );
    let o = sphysics(&["surface", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("INDAT") && e.lines().count() == 1, "{e}");
}

/// `sphysics ARGS` refused with exit status 1 and one stderr line holding every one of `says`;
/// the line.
fn refused(args: &[&str], says: &[&str]) -> String {
    let o = sphysics(args);
    let e = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
    assert_eq!(e.lines().count(), 1, "{args:?}: {e}");
    for s in says {
        assert!(e.contains(s), "{args:?}: {s:?} not in {e}");
    }
    e
}

/// A bin width that would cut the tank into billions of bins (from `--bin`, or from INDAT's dx
/// when no `--bin` is given) is refused with the numbers, instead of allocating terabytes.
#[test]
fn a_bin_width_too_fine_is_refused() {
    let dir = case("fine-bins", &tiny_with(&[]));
    let d = dir.to_str().unwrap();
    refused(
        &["surface", d, "--bin", "1e-12"],
        &[
            "--bin 1e-12: at most 1000000 bins across the tank, found",
            d,
        ],
    );
    let indat = dir.join("INDAT");
    let text = std::fs::read_to_string(&indat).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[21].trim(), "1.0000000E-02", "INDAT line 22 is dx");
    let mut cut: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    cut[21] = "1.0000000E-12".into();
    std::fs::write(&indat, cut.join("\n") + "\n").unwrap();
    refused(
        &["surface", d],
        &[
            "INDAT:22: dx = 1e-12 as the bin width (no --bin given)",
            "at most 1000000 bins",
        ],
    );
    // a --bin fits again
    ok(sphysics(&["surface", d, "--bin", "0.01"]));
}

/// A `--scale` so small that the non-dimensional columns overflow is refused, not written as
/// `inf` and `NaN`.
#[test]
fn a_scale_that_overflows_is_refused() {
    let dir = case("tiny-scale", &tiny_with(&[]));
    refused(
        &["front", dir.to_str().unwrap(), "--scale", "1e-310"],
        &["--scale expects a length that leaves T, Z and H finite, found 1e-310"],
    );
}

/// CSV files for `compare`: a byte-order mark is read past; a header alone, a surface file
/// against a front file, surface times that go back, and files without a time in common are
/// refused naming the files.
#[test]
fn compare_reads_a_bom_and_names_the_files_it_refuses() {
    let d = scratch("compare-odd");
    let path = |n: &str| d.join(n).display().to_string();
    let write = |n: &str, t: &str| std::fs::write(d.join(n), t).unwrap();
    write("f.csv", "time,front\n0,0.15\n0.01,0.16\n");
    write("bom.csv", "\u{feff}time,front\r\n0,0.15\r\n0.01,0.17\r\n");
    let out = ok(sphysics(&["compare", &path("bom.csv"), &path("f.csv")]));
    assert!(
        out.starts_with("time,result,reference,rel_error\n"),
        "{out}"
    );
    write("head.csv", "time,front\n");
    refused(
        &["compare", &path("head.csv"), &path("f.csv")],
        &[&format!(
            "{}:1: rows of fronts after the header, found the header alone",
            path("head.csv")
        )],
    );
    write("far.csv", "time,front\n100,0.15\n200,0.16\n");
    refused(
        &["compare", &path("f.csv"), &path("far.csv")],
        &[
            &format!(
                "{} against {}: a reference time within the result's times (0 to 0.01)",
                path("f.csv"),
                path("far.csv")
            ),
            "found none among the reference's 2 times (100 to 200)",
        ],
    );
    write("s1.csv", "time,x,h\n0,0,0.1\n0,0.01,0.1\n");
    for (a, b) in [("s1.csv", "f.csv"), ("f.csv", "s1.csv")] {
        refused(
            &["compare", &path(a), &path(b)],
            &[&format!(
                "{}:1: a surface file (columns time,x,h) to compare with the surface file {}, found header \"time,front\" (compare takes two surface files or two front files)",
                path("f.csv"),
                path("s1.csv")
            )],
        );
    }
    write("s.csv", "time,x,h\n0,0,0.1\n0.01,0,0.1\n0,0.01,0.1\n");
    refused(
        &["compare", &path("s.csv"), &path("s.csv")],
        &[&format!(
            "{}:4: ascending times (the rows of one time together), found 0 after 0.01",
            path("s.csv")
        )],
    );
}

/// A particle file that is not text (a binary file in its place) is refused with its line and
/// the byte found, by every tool that reads it.
#[test]
fn a_binary_particle_file_names_its_line() {
    let dir = case("binary", &tiny_with(&[]));
    let mut bytes = b"  0.0\n  0.1\n".to_vec();
    bytes.extend([0x8f, 0xff, 0x00, 0x41]);
    std::fs::write(dir.join("PART_0002"), &bytes).unwrap();
    let d = dir.to_str().unwrap();
    for tool in ["surface", "front"] {
        refused(
            &[tool, d],
            &["PART_0002: cannot read: line 3: expected text (UTF-8), found byte 0x8f"],
        );
    }
}

/// A folder named PART_0002 is refused by name, not passed over: surface and front read it
/// (they stopped at it and left the later instants out), vtu and plot list it (they skipped its
/// instant in PART.pvd and --all).
#[test]
fn a_folder_named_as_a_particle_file_is_refused() {
    let dir = case("part_folder", &tiny_with(&[]));
    std::fs::remove_file(dir.join("PART_0002")).unwrap();
    std::fs::create_dir(dir.join("PART_0002")).unwrap();
    let d = dir.to_str().unwrap();
    let out = dir.join("x.csv");
    let o = out.to_str().unwrap();
    for tool in ["surface", "front"] {
        refused(&[tool, d, "--out", o], &["PART_0002: cannot read"]);
        assert!(!out.exists(), "{tool} wrote its CSV");
    }
    let plots = dir.join("plots");
    let p = plots.to_str().unwrap();
    refused(
        &["vtu", d],
        &["PART_0002: expected a particle file, found a folder"],
    );
    refused(
        &["plot", d, "--all", "--out", p],
        &["PART_0002: expected a particle file, found a folder"],
    );
}

/// A run with out = 0 (a PART file every step) had every PART file timed 0 by surface and front,
/// a CSV compare then refused; now INDAT's out is refused at its line, and so is a spacing of 0
/// (which named INDAT without a line).
#[test]
fn an_output_interval_of_0_or_a_spacing_of_0_is_refused_at_its_indat_line() {
    let dir = case("out0", &tiny_with(&[("simulated time", "0.004,0")]));
    let d = dir.to_str().unwrap();
    for tool in ["surface", "front"] {
        refused(
            &[tool, d],
            &["INDAT:32: out expects an output interval > 0", "found 0"],
        );
    }
    let p = dir.join("INDAT");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    lines[31] = "   5.0E-03";
    lines[21] = "   0.0";
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    for tool in ["surface", "front"] {
        refused(
            &[tool, d],
            &["INDAT:22: dx expects a positive spacing, found 0"],
        );
    }
}

/// A CSV header naming a column twice (`time,front,TIME`) was read by its first column, the
/// other ignored; it is refused at the header's line.
#[test]
fn a_column_named_twice_is_refused_at_the_header() {
    let d = scratch("twice");
    let (a, b) = (d.join("a.csv"), d.join("b.csv"));
    std::fs::write(&a, "time,front\n0,0.1\n0.1,0.2\n").unwrap();
    std::fs::write(&b, "# reference\ntime,front,TIME\n0.05,0.15,7\n").unwrap();
    let e = refused(
        &["compare", a.to_str().unwrap(), b.to_str().unwrap()],
        &["b.csv:2: a header line of different column names, found \"TIME\" twice"],
    );
    assert!(e.contains("time,front,TIME"), "{e}");
}

/// `--max-shift` alone asks for the shift: the summary then has its best-shift line, as with
/// `--shift-time`.
#[test]
fn max_shift_implies_shift_time() {
    let d = scratch("max-shift");
    let path = |n: &str| d.join(n).display().to_string();
    let write = |n: &str, t: &str| std::fs::write(d.join(n), t).unwrap();
    write("r.csv", "time,front\n0,1\n1,2\n2,3\n3,4\n");
    write("e.csv", "time,front\n0.5,1.6\n1.5,2.6\n2.5,3.6\n");
    let plain = ok(sphysics(&["compare", &path("r.csv"), &path("e.csv")]));
    assert!(!plain.contains("best time shift"), "{plain}");
    let out = ok(sphysics(&[
        "compare",
        &path("r.csv"),
        &path("e.csv"),
        "--max-shift",
        "0.2",
    ]));
    assert!(out.contains("# best time shift = 0.1"), "{out}");
}

/// A run that went unstable writes `NaN`, `Infinity` and `-Infinity` into its PART files (as
/// gfortran writes them). `surface` and `front` leave out the particles with a non-finite
/// position, with one warning naming the file, how many and the first, and give what they give
/// on that file without those particles; a non-finite density alone leaves a particle in.
#[test]
fn particles_with_a_non_finite_position_are_left_out() {
    use sphysics::analysis::run::RunDir;
    let dir = case("non-finite", &tiny_with(&[]));
    let run = RunDir::open(&dir).unwrap();
    let frames = run.frames();
    let k = frames.iter().position(|f| f.index == 2).unwrap();
    let part = dir.join("PART_0002");
    let (np, nb) = (run.indat.np as usize, run.indat.nb as usize);
    let recs = legacy_format::part::parse::<f64>(
        "PART_0002",
        &std::fs::read_to_string(&part).unwrap(),
        np,
    )
    .unwrap();
    // the fluid particle furthest right (the front) and the highest one (the column's height)
    let by = |f: fn(&legacy_format::part::PartRecord<f64>) -> f64| {
        (nb..np)
            .max_by(|&a, &b| f(&recs[a]).total_cmp(&f(&recs[b])))
            .unwrap()
    };
    let (right, top) = (by(|r| r.x), by(|r| r.z));
    let other = (nb..np).find(|&i| i != right && i != top).unwrap();
    assert_ne!(right, top);
    let before = run.read(&frames[k]).unwrap();
    let mut without = before.clone();
    let gone = [[recs[right].x, recs[right].z], [recs[top].x, recs[top].z]];
    without.fluid.retain(|p| !gone.contains(p));
    assert_eq!(without.fluid.len() + 2, before.fluid.len());

    common::put_non_finite(
        &part,
        &[
            (right + 1, 0, "Infinity"),
            (right + 1, 4, "-Infinity"),
            (top + 1, 1, "NaN"),
            (other + 1, 4, "NaN"),
            (other + 1, 5, "Infinity"),
        ],
    );
    let (dx, sopts, fopts) = (
        run.dx(),
        surface::SurfaceOptions::default(),
        front::FrontOptions::default(),
    );
    let profiles = surface::profiles(&dir, &sopts).unwrap();
    assert_eq!(profiles[k], surface::profile(&without, dx, &sopts));
    assert_ne!(
        profiles[k],
        surface::profile(&before, dx, &sopts),
        "the highest particle sets its bin's height"
    );
    let fronts = front::fronts(&dir, &fopts).unwrap();
    assert_eq!(fronts[k], front::front_of(&without, dx, &fopts));
    assert_ne!(
        fronts[k].front,
        front::front_of(&before, dx, &fopts).front,
        "the rightmost particle is the front"
    );

    let first = right.min(top) + 1;
    let field = if first == right + 1 {
        "field 1 x = Infinity"
    } else {
        "field 2 z = NaN"
    };
    let want = format!(
        "sphysics: warning: {}: 2 particles with a non-finite position (the first: line {first}, {field}): left out",
        part.display()
    );
    for cmd in ["surface", "front"] {
        let o = sphysics(&[cmd, dir.to_str().unwrap()]);
        assert!(
            o.status.success(),
            "{cmd}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert_eq!(common::warnings(&o), std::slice::from_ref(&want), "{cmd}");
    }
    // the CLI's numbers are those of the library
    let csv = ok(sphysics(&["front", dir.to_str().unwrap()]));
    let t = Table::parse("front", &csv).unwrap();
    let rows = front::from_table(&t).unwrap().rows;
    assert!((rows[k].front - fronts[k].front).abs() < 1e-6, "{csv}");
}

/// A PART file missing from the middle of the numbering (deleted or moved): surface and front
/// stop before it, as they did, but now say which later files that leaves out.
#[test]
fn a_gap_in_the_part_files_is_a_warning() {
    let dir = case("part_gap", &tiny_with(&[]));
    let d = dir.to_str().unwrap();
    let full = ok(sphysics(&["front", d]));
    assert!(
        dir.join("PART_0003").is_file(),
        "the tiny run writes PART_0003"
    );
    std::fs::remove_file(dir.join("PART_0002")).unwrap();
    for tool in ["surface", "front"] {
        let o = sphysics(&[tool, d]);
        assert!(o.status.success(), "{tool}");
        assert_eq!(
            common::warnings(&o),
            [format!(
                "sphysics: warning: {}: not found, so the particle file after it, PART_0003, is left out",
                dir.join("PART_0002").display()
            )],
            "{tool}"
        );
    }
    // the front file keeps IPART and PART_0001 (and EPART, the state at tmax)
    let gap = ok(sphysics(&["front", d]));
    let rows = |t: &str| t.lines().filter(|l| !l.starts_with('#')).count();
    assert!(rows(&gap) < rows(&full), "{gap}\n{full}");
    std::fs::copy(dir.join("PART_0001"), dir.join("PART_0002")).unwrap();
    let o = sphysics(&["front", d]);
    assert!(
        common::warnings(&o).is_empty(),
        "{:?}",
        common::warnings(&o)
    );
}

/// An `--out` naming a file the command reads (the compared CSVs, the run folder's INDAT or a
/// PART file, or a symbolic or hard link to one) is refused before anything is written, and the
/// file is kept.
#[test]
fn an_out_file_that_is_an_input_is_refused() {
    let dir = case("out_is_input", &tiny_with(&[]));
    let d = dir.to_str().unwrap();
    let front = dir.join("front.csv");
    let f = front.to_str().unwrap();
    ok(sphysics(&["front", d, "--out", f]));
    let kept = std::fs::read(&front).unwrap();
    refused(
        &["compare", f, f, "--out", f],
        &[&format!("{f}: --out names {f}, which this command reads")],
    );
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink(&front, &link).unwrap();
    refused(
        &["compare", f, f, "--out", link.to_str().unwrap()],
        &["link.csv: --out names", "which this command reads"],
    );
    // a hard link has no path of its own that leads back to front.csv
    let hard = dir.join("hard.csv");
    std::fs::hard_link(&front, &hard).unwrap();
    refused(
        &["compare", f, f, "--out", hard.to_str().unwrap()],
        &["hard.csv: --out names", "which this command reads"],
    );
    assert_eq!(std::fs::read(&front).unwrap(), kept, "front.csv kept");
    for (tool, name) in [
        ("front", "INDAT"),
        ("surface", "PART_0002"),
        ("front", "EPART"),
    ] {
        let p = dir.join(name);
        let before = std::fs::read(&p).unwrap();
        let o = p.to_str().unwrap();
        refused(
            &[tool, d, "--out", o],
            &[&format!("{o}: --out names {o}, which this command reads")],
        );
        assert_eq!(std::fs::read(&p).unwrap(), before, "{name} kept");
    }
    // another file of the folder is written
    ok(sphysics(&[
        "surface",
        d,
        "--out",
        dir.join("s.csv").to_str().unwrap(),
    ]));
}

/// A negative value in exponent form reaches the value check (clap took `-1e-300` for an
/// option).
#[test]
fn a_negative_length_in_exponent_form_is_refused_by_its_check() {
    let dir = case("negative_exponent", &tiny_with(&[]));
    let d = dir.to_str().unwrap();
    refused(
        &["surface", d, "--bin", "-1e-300"],
        &["--bin expects a positive length, found -1e-300"],
    );
    refused(
        &["front", d, "--scale", "-2E-3"],
        &["--scale expects a positive length, found -0.002"],
    );
}
