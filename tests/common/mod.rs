//! Helpers shared by the integration tests: where the reference files are, fresh folders, the
//! `sphysics` binary, SHA-256 (the `sha2` crate) and the hash tables of `tests/data/`.
//!
//! The reference files are the Fortran's outputs (`$SPHYSICS_GOLDEN`, else `../shared/golden`)
//! and, beside them, the distribution's MATLAB routines (`sphysics-matlab/`). A test that needs
//! them fails when they are missing, saying why; `SPHYSICS_SKIP_GOLDEN=1` compiles such tests as
//! ignored instead (see `build.rs`: each carries `#[cfg_attr(skip_golden, ignore = ...)]`).

#![allow(dead_code)]

use sha2::{Digest, Sha256};
use std::ffi::OsStr;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The files the generator writes for every deck (the solver reads them).
pub const GENERATED: [&str; 8] = [
    "INDAT",
    "IPART",
    "matlabin",
    "gate",
    "obstacle",
    "wavemaker",
    "Floating_Bodies.txt",
    "Tsunami_Landslide.txt",
];

/// The side files some decks name (read by the solver besides [`GENERATED`]).
pub const SIDE_FILES: [&str; 3] = [
    "NORMALS.init",
    "FocusWavePaddle.dat",
    "Benchmark_4_run30.txt",
];

/// The run outputs of a golden short folder (4 PART files).
pub const SHORT_OUTPUTS: [&str; 10] = [
    "PART_0001",
    "PART_0002",
    "PART_0003",
    "PART_0004",
    "DT",
    "ENERGY",
    "EPART",
    "RESTART",
    "Floating_Bodies.RESTART",
    "MovingBodyHistory.out",
];

/// The folder of the reference outputs: `$SPHYSICS_GOLDEN`, else `<crate>/../shared/golden`.
/// Panics, naming the folder and the opt-out, when it is missing.
pub fn golden() -> PathBuf {
    let (dir, from) = match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => (PathBuf::from(p), "SPHYSICS_GOLDEN="),
        None => (
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"),
            "the default ",
        ),
    };
    assert!(
        dir.is_dir(),
        "golden files not found: {from}{} is not a folder. Point SPHYSICS_GOLDEN at the \
         Fortran's reference outputs (shared/golden), or build the tests with \
         SPHYSICS_SKIP_GOLDEN=1 to report the tests that need them as ignored",
        dir.display()
    );
    dir
}

/// `golden()/CaseN/short`, the demo deck's short run.
pub fn golden_short(case: &str) -> PathBuf {
    golden().join(case).join("short")
}

/// The SPHysics 2D distribution's MATLAB routines (`Post-Processing/matlabRoutines`, unchanged),
/// beside the golden folder: `golden()/../sphysics-matlab`. Panics when it is missing.
pub fn matlab_routines() -> PathBuf {
    let dir = golden().join("../sphysics-matlab");
    let dir = dir.canonicalize().unwrap_or(dir);
    assert!(
        dir.join("SPHYSICS2D_Plot.m").is_file(),
        "the original MATLAB routines are not in {} (beside the golden folder): copy the \
         distribution's Post-Processing/matlabRoutines there, or build the tests with \
         SPHYSICS_SKIP_GOLDEN=1",
        dir.display()
    );
    dir
}

/// `inputs/dambreak_tiny.txt`, the small dam break most tests run (seconds).
pub fn tiny_deck_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("inputs/dambreak_tiny.txt")
}

/// The text of [`tiny_deck_path`].
pub fn tiny_deck() -> String {
    let p = tiny_deck_path();
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The tiny deck with its "write vorticity files" answer set to 1, written as
/// `dir/dambreak_vort.txt`; its path.
pub fn vorticity_deck(dir: &Path) -> PathBuf {
    let mut n = 0;
    let edited: String = tiny_deck()
        .lines()
        .map(|l| {
            if l.contains("write vorticity files") {
                n += 1;
                format!("1{}\n", &l[1..])
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    assert_eq!(
        n,
        1,
        "the vorticity answer of {}",
        tiny_deck_path().display()
    );
    let p = dir.join("dambreak_vort.txt");
    std::fs::write(&p, edited).unwrap();
    p
}

/// A fresh, empty folder `<target tmp>/<suite>/<name>` (kept after the run for a look).
pub fn target_scratch(suite: &str, name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(suite)
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A fresh folder under the system temp dir, removed on drop unless the test failed or
/// `SPHYSICS_KEEP_TMP` is set (then its path is printed).
pub struct TempDir(PathBuf);

impl TempDir {
    pub fn new(tag: &str) -> TempDir {
        let p = std::env::temp_dir().join(format!("sphysics-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        TempDir(p)
    }
}

impl std::ops::Deref for TempDir {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for TempDir {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if std::thread::panicking() || std::env::var_os("SPHYSICS_KEEP_TMP").is_some() {
            eprintln!("kept {}", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// Copies the named files of `from` that exist into `to` (made writable: the shared folder may
/// be read-only).
pub fn copy_present<S: AsRef<str>>(from: &Path, to: &Path, names: &[S]) {
    for n in names {
        let src = from.join(n.as_ref());
        if src.is_file() {
            let dst = to.join(n.as_ref());
            std::fs::copy(&src, &dst).unwrap_or_else(|e| panic!("{}: {e}", src.display()));
            let mut perm = std::fs::metadata(&dst).unwrap().permissions();
            #[allow(clippy::permissions_set_readonly_false)]
            perm.set_readonly(false);
            std::fs::set_permissions(&dst, perm).unwrap();
        }
    }
}

/// Copies the files (not sub-folders) of `src` into `dst` (created), made writable.
pub fn copy_files(src: &Path, dst: &Path) {
    std::fs::create_dir_all(dst).unwrap();
    copy_present(src, dst, &names(src));
}

/// Copies the run inputs of `from` ([`GENERATED`], [`SIDE_FILES`] and the deck `{case}.txt`)
/// that exist into `to`.
pub fn copy_run_inputs(from: &Path, to: &Path, case: &str) {
    copy_present(from, to, &GENERATED);
    copy_present(from, to, &SIDE_FILES);
    copy_present(from, to, &[format!("{case}.txt")]);
}

/// The command `sphysics ARGS` in `cwd`, stdin empty, no progress lines.
pub fn sphysics_command<I, S>(cwd: &Path, args: I) -> Command
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let mut c = Command::new(env!("CARGO_BIN_EXE_sphysics"));
    c.args(args)
        .current_dir(cwd)
        .env("SPHYSICS_NO_PROGRESS", "1")
        .stdin(Stdio::null());
    c
}

/// `sphysics ARGS` in `cwd` (stdin empty, no progress lines), its output collected.
pub fn sphysics<I, S>(cwd: &Path, args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    sphysics_command(cwd, args)
        .output()
        .expect("cannot start sphysics")
}

/// `sphysics ARGS` in `cwd` with `input` on its stdin, its output collected.
pub fn sphysics_input<S: AsRef<OsStr>>(cwd: &Path, args: &[S], input: &str) -> Output {
    let mut child = sphysics_command(cwd, args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("cannot start sphysics");
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_string();
    // fed from a thread: sphysics may stop reading (a bad deck) or fill its stdout first
    let feeder = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    out
}

/// [`sphysics`], asserting success (the message holds the command, its stdout and stderr).
pub fn sphysics_ok<I, S>(cwd: &Path, args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let args: Vec<S> = args.into_iter().collect();
    let o = sphysics(cwd, &args);
    let shown: Vec<String> = args
        .iter()
        .map(|a| a.as_ref().to_string_lossy().into_owned())
        .collect();
    assert!(
        o.status.success(),
        "sphysics {} ({}): {}\n{}\n{}",
        shown.join(" "),
        cwd.display(),
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// Asserts that `o` succeeded (the message names `what` and holds its stderr); its stdout.
pub fn ok(o: &Output, what: &str) -> String {
    assert!(
        o.status.success(),
        "{what} failed ({}): {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// `sphysics case DECK --dir DIR` and the `extra` arguments, asserting success; its output.
pub fn case_into(deck: &Path, dir: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        OsStr::new("case"),
        deck.as_os_str(),
        OsStr::new("--dir"),
        dir.as_os_str(),
    ];
    args.extend(extra.iter().map(OsStr::new));
    sphysics_ok(Path::new("."), args)
}

/// SHA-256 of `data`, lower-case hex.
pub fn sha256_hex(data: &[u8]) -> String {
    Sha256::digest(data)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// FNV-1a 64 of `data` (the fingerprints some older tables were recorded with).
pub fn fnv1a64(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for &b in data {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

/// The path of a data file beside the tests, `tests/data/<rel>`.
pub fn data_file(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel)
}

/// A hash table of `tests/data/` in `sha256sum` format (`<hex>  <name>` a line, nothing else):
/// its (name, hex) pairs, in file order. Panics on a missing file, an empty one or a bad line.
pub fn hash_table(rel: &str) -> Vec<(String, String)> {
    let p = data_file(rel);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let rows: Vec<(String, String)> = text
        .lines()
        .enumerate()
        .map(|(k, l)| {
            let (hex, name) = l.split_once("  ").unwrap_or_else(|| {
                panic!(
                    "{}:{}: `<hex>  <name>` expected, found {l:?}",
                    p.display(),
                    k + 1
                )
            });
            assert!(
                !name.is_empty() && !hex.is_empty() && hex.bytes().all(|b| b.is_ascii_hexdigit()),
                "{}:{}: `<hex>  <name>` expected, found {l:?}",
                p.display(),
                k + 1
            );
            (name.to_string(), hex.to_string())
        })
        .collect();
    assert!(!rows.is_empty(), "{}: no hashes", p.display());
    rows
}

/// Compares the SHA-256 of each file of `table` (name, hex) in `dir`; the failures, one a line
/// prefixed by `tag` (a missing file is one).
pub fn sha256_mismatches(tag: &str, dir: &Path, table: &[(String, String)]) -> Vec<String> {
    let mut errs = Vec::new();
    for (name, want) in table {
        match std::fs::read(dir.join(name)) {
            Ok(data) => {
                let got = sha256_hex(&data);
                if got != *want {
                    errs.push(format!("{tag}: {name}: sha256 {got}, expected {want}"));
                }
            }
            Err(e) => errs.push(format!("{tag}: {name}: {e} (expected sha256 {want})")),
        }
    }
    errs
}

/// Byte comparison of two files; on a mismatch, the first differing line of each.
pub fn same_file(ours: &Path, theirs: &Path) -> Result<(), String> {
    let a = std::fs::read(ours).map_err(|e| format!("{}: {e}", ours.display()))?;
    let b = std::fs::read(theirs).map_err(|e| format!("{}: {e}", theirs.display()))?;
    if a == b {
        return Ok(());
    }
    let (ta, tb) = (String::from_utf8_lossy(&a), String::from_utf8_lossy(&b));
    let (la, lb): (Vec<&str>, Vec<&str>) = (ta.split('\n').collect(), tb.split('\n').collect());
    for k in 0..la.len().max(lb.len()) {
        let (x, y) = (la.get(k), lb.get(k));
        if x != y {
            return Err(format!(
                "{} differs from {} at line {} ({} vs {} lines):\n  ours:      {:?}\n  reference: {:?}",
                ours.display(),
                theirs.display(),
                k + 1,
                la.len(),
                lb.len(),
                x.copied().unwrap_or("<end of file>"),
                y.copied().unwrap_or("<end of file>")
            ));
        }
    }
    Err(format!(
        "{} differs from {} (bytes)",
        ours.display(),
        theirs.display()
    ))
}

/// The text of sph.out without its closing CPU-time lines, which cannot agree between runs.
pub fn sph_out_without_times(text: &[u8]) -> String {
    String::from_utf8_lossy(text)
        .lines()
        .filter(|l| {
            !(l.starts_with(" time_begin")
                || l.starts_with(" time_end")
                || l.starts_with(" Time of operation"))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The names in a folder, sorted ([] when it does not exist).
pub fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = match std::fs::read_dir(dir) {
        Ok(r) => r
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect(),
        Err(_) => Vec::new(),
    };
    v.sort();
    v
}

/// Every file of `dir` with its bytes, by name (an unreadable one as empty).
pub fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    names(dir)
        .into_iter()
        .map(|n| {
            let b = std::fs::read(dir.join(&n)).unwrap_or_default();
            (n, b)
        })
        .collect()
}

/// Panics with every failure, one a line, when there is any.
pub fn assert_none(what: &str, errs: &[String]) {
    assert!(
        errs.is_empty(),
        "{what}: {} failure(s)\n{}",
        errs.len(),
        errs.join("\n")
    );
}

/// Rewrites fields of the particle file `path` (`7E16.8` records) with text as gfortran writes
/// a non-finite value: each `(particle, field, text)` (particle 1-based, field 0-based in
/// x, z, u, w, rho, p, m order) puts `text` right-justified into that field's 16 columns.
pub fn put_non_finite(path: &Path, edits: &[(usize, usize, &str)]) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    for &(particle, field, value) in edits {
        let a = 16 * field;
        lines[particle - 1].replace_range(a..a + 16, &format!("{value:>16}"));
    }
    std::fs::write(path, lines.join("\n") + "\n").unwrap();
}

/// The `sphysics: warning:` lines of a command's stderr.
pub fn warnings(o: &Output) -> Vec<String> {
    String::from_utf8_lossy(&o.stderr)
        .lines()
        .filter(|l| l.starts_with("sphysics: warning:"))
        .map(str::to_string)
        .collect()
}
