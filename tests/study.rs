//! `sphysics study` on a small plan (the tiny dam break, seconds): the CSV rows, valid PNG and
//! SVG charts, a deliberately unstable combination recorded as failed with its cause while the
//! others complete, resume without redoing finished runs, and `--emit-jobs`/`--only`/`--collect`
//! giving the same table as a local run (the columns that do not depend on timing).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;

fn scratch(name: &str) -> PathBuf {
    common::target_scratch("study", name)
}

/// A plan on the tiny dam break: a fixed time step of 2 ms (forty times what the Courant
/// condition allows) goes unstable within the 0.02 s simulated; 50 us adaptive completes. The
/// completed runs are scored against the finest of the three spacings.
const PLAN: &str = r#"
deck = "dambreak_tiny.txt"
[vary]
"dt, ivar_dt" = ["5.0e-5,1", "2.0e-3,0"]
"dx, dz" = ["0.01,0.01", "0.0085,0.0085", "0.0075,0.0075"]
[score]
surface = "finest"
times = [0.01, 0.02]
"#;

fn setup(name: &str) -> PathBuf {
    let d = scratch(name);
    std::fs::copy(common::tiny_deck_path(), d.join("dambreak_tiny.txt")).unwrap();
    std::fs::write(d.join("plan.toml"), PLAN).unwrap();
    d
}

fn sphysics(cwd: &Path, args: &[&str]) -> Output {
    common::sphysics_ok(cwd, args)
}

/// The CSV as header + rows.
fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let head: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (head, rows)
}

fn col(head: &[String], name: &str) -> usize {
    head.iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {head:?}"))
}

/// The columns that depend on the machine's timing (and on how the cores were shared).
const TIMING: [&str; 5] = [
    "wall_s",
    "cpu_s",
    "interactions_per_s",
    "peak_mem_mb",
    "threads",
];

fn without_timing(head: &[String], rows: &[Vec<String>]) -> Vec<Vec<String>> {
    let keep: Vec<usize> = (0..head.len())
        .filter(|&i| !TIMING.contains(&head[i].as_str()))
        .collect();
    rows.iter()
        .map(|r| keep.iter().map(|&i| r[i].clone()).collect())
        .collect()
}

fn check_images(dir: &Path) {
    for stem in ["accuracy_cost", "stability"] {
        let png = dir.join(format!("{stem}.png"));
        let img = image::open(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
        assert!(
            img.width() >= 600 && img.height() >= 300,
            "{}",
            png.display()
        );
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{stem}.svg"
        );
        assert!(svg.contains("<text"), "{stem}.svg has no text");
    }
}

#[test]
fn a_small_study_runs_fails_well_resumes_and_collects() {
    let d = setup("local");
    let o = sphysics(&d, &["study", "plan.toml", "--out", "out", "--target", "1"]);
    let out = d.join("out");
    let (head, rows) = read_csv(&out.join("results.csv"));
    assert_eq!(rows.len(), 6, "{rows:?}");
    let (outcome, failure, cause, varied) = (
        col(&head, "outcome"),
        col(&head, "failure"),
        col(&head, "cause"),
        col(&head, "dt, ivar_dt"),
    );
    for r in &rows {
        let particles: u64 = r[col(&head, "particles")].parse().unwrap();
        let dx = &r[col(&head, "dx, dz")];
        assert!(
            (dx == "0.01,0.01") == (particles == 368) && particles >= 368,
            "{r:?}"
        );
        let errors: Vec<&String> = ["surface_rmse_t0.01", "surface_rmse_t0.02", "error"]
            .iter()
            .map(|c| &r[col(&head, c)])
            .collect();
        if r[varied] == "2.0e-3,0" {
            assert!(
                errors.iter().all(|e| e.is_empty()),
                "a failed run scored: {r:?}"
            );
            assert_eq!(r[outcome], "failed", "{r:?}");
            assert!(!r[failure].is_empty() && !r[cause].is_empty(), "{r:?}");
            assert!(!r[col(&head, "fail_time_s")].is_empty(), "{r:?}");
        } else {
            assert_eq!(r[outcome], "completed", "{r:?}");
            assert!(r[col(&head, "steps")].parse::<u64>().unwrap() > 10, "{r:?}");
            assert!(r[col(&head, "time_reached_s")].parse::<f64>().unwrap() >= 0.02);
            if dx == "0.0075,0.0075" {
                assert!(
                    errors.iter().all(|e| e.is_empty()),
                    "the reference scored: {r:?}"
                );
            } else {
                // against a finer run the surface differs, by less than a few spacings
                // a scored time that is not an output instant of both runs stays empty
                let scored: Vec<f64> = errors.iter().filter_map(|e| e.parse().ok()).collect();
                assert!(!scored.is_empty(), "no score: {r:?}");
                for e in scored {
                    assert!(e > 0.0 && e < 0.03, "{r:?}");
                }
            }
        }
    }
    check_images(&out);
    // the two scored runs are markers on both panels of the accuracy chart
    let svg = std::fs::read_to_string(out.join("accuracy_cost.svg")).unwrap();
    // (the legend draws its own marker beside the runs')
    assert!(svg.matches("<circle").count() >= 4, "{svg}");
    assert!(!svg.contains("no scored run"));
    let summary = std::fs::read_to_string(out.join("summary.txt")).unwrap();
    assert!(summary.contains("failed"), "{summary}");
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("run 3/6"), "{stdout}");

    // resume: a run without its record is redone, the others are kept as they were
    let kept = std::fs::read(out.join("run_1/study_run.toml")).unwrap();
    std::fs::remove_file(out.join("run_2/study_run.toml")).unwrap();
    let o = sphysics(&d, &["study", "plan.toml", "--out", "out"]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("5 run(s) finished earlier, kept"),
        "{stdout}"
    );
    assert!(
        stdout.contains("run 2/6") && !stdout.contains("run 1/6"),
        "{stdout}"
    );
    assert_eq!(
        std::fs::read(out.join("run_1/study_run.toml")).unwrap(),
        kept
    );
    let (_, again) = read_csv(&out.join("results.csv"));
    assert_eq!(without_timing(&head, &again), without_timing(&head, &rows));

    // the same plan through --emit-jobs, each line run by a shell, then --collect
    let o = sphysics(&d, &["study", "plan.toml", "--out", "jobs", "--emit-jobs"]);
    let lines = String::from_utf8(o.stdout).unwrap();
    assert_eq!(lines.lines().count(), 6, "{lines}");
    for l in lines.lines() {
        assert!(l.ends_with(&format!("--only {}", l.rsplit(' ').next().unwrap())));
        let s = Command::new("sh")
            .arg("-c")
            .arg(l)
            .current_dir(&d)
            .env("SPHYSICS_NO_PROGRESS", "1")
            .output()
            .unwrap();
        assert!(
            s.status.success(),
            "{l}: {}",
            String::from_utf8_lossy(&s.stderr)
        );
    }
    sphysics(&d, &["study", "plan.toml", "--out", "jobs", "--collect"]);
    let (h2, collected) = read_csv(&d.join("jobs/results.csv"));
    assert_eq!(h2, head);
    assert_eq!(
        without_timing(&h2, &collected),
        without_timing(&head, &rows)
    );
}

#[test]
fn a_bad_plan_is_one_line_with_its_file_and_line() {
    let d = setup("bad");
    std::fs::write(
        d.join("plan.toml"),
        "deck = \"dambreak_tiny.txt\"\n[vary]\n\"dx, dz\" = [\"0.01\"]\n",
    )
    .unwrap();
    let o = common::sphysics(&d, ["study", "plan.toml", "--out", "out"]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.starts_with("sphysics: plan.toml:3:"), "{e}");
    assert!(e.contains("Spacing dx,dz"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!d.join("out").exists(), "a bad plan wrote its folder");
    let o = common::sphysics(&d, ["study", "plan.toml"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn a_limit_that_means_nothing_is_refused_at_its_line() {
    let d = setup("limits");
    let base = "deck = \"dambreak_tiny.txt\"\n[vary]\nalpha = [0.1]\n[limits]\n";
    for (limit, key) in [
        ("dt_fraction = 2.0", "dt_fraction"),
        ("density_band = [1.5, 0.5]", "density_band"),
        ("max_wall = -3.0", "max_wall"),
        ("crawl = 0.0", "crawl"),
        ("max_lost = 1.5", "max_lost"),
    ] {
        std::fs::write(d.join("plan.toml"), format!("{base}{limit}\n")).unwrap();
        let o = common::sphysics(&d, ["study", "plan.toml", "--out", "out", "--emit-jobs"]);
        assert_eq!(o.status.code(), Some(1), "{limit}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.starts_with("sphysics: plan.toml:5:"), "{limit}: {e}");
        assert!(
            e.contains(&format!("[limits] {key} expects")),
            "{limit}: {e}"
        );
        assert_eq!(e.lines().count(), 1, "{e}");
    }
    std::fs::write(d.join("plan.toml"), base).unwrap();
    for (flag, v) in [
        ("--max-wall", "-5"),
        ("--target", "-0.1"),
        ("--max-wall", "nan"),
    ] {
        let o = common::sphysics(&d, ["study", "plan.toml", "--out", "out", flag, v]);
        assert_eq!(o.status.code(), Some(1), "{flag} {v}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(&format!("{flag} expects")), "{flag} {v}: {e}");
    }
    assert!(!d.join("out").exists(), "a refused study wrote its folder");
}

#[test]
fn a_plan_that_varies_nothing_runs_the_deck_once_and_says_so_on_its_chart() {
    let d = setup("novary");
    std::fs::write(
        d.join("plan.toml"),
        "deck = \"dambreak_tiny.txt\"\nengine = \"fast\"\n[vary]\n",
    )
    .unwrap();
    sphysics(&d, &["study", "plan.toml", "--out", "out"]);
    let out = d.join("out");
    let (head, rows) = read_csv(&out.join("results.csv"));
    assert_eq!(rows.len(), 1, "{rows:?}");
    assert_eq!(rows[0][col(&head, "outcome")], "completed");
    check_images(&out);
    // the stability chart's axis, which no varied answer names
    let svg = std::fs::read_to_string(out.join("stability.svg")).unwrap();
    assert!(svg.contains("no answer varied"), "stability.svg");
}

/// Plans no run could start from are refused before anything is written, on one line naming
/// the plan's line (and the deck's line where a run's deck is refused).
#[test]
fn a_plan_no_run_could_start_from_is_refused_at_its_line() {
    let d = setup("refused");
    let head = "deck = \"dambreak_tiny.txt\"\n[vary]\n";
    // the base deck as the plan names it, beside the plan
    let deck = "./dambreak_tiny.txt";
    for (vary, says) in [
        // the deck's own checks, as `sphysics case` makes them
        (
            "kernel = [5]\n\"CFL number\" = [0.2, 0]\n".to_string(),
            format!("plan.toml:4: [vary] \"CFL number\" = \"0\" (run 2): {deck}:34: \"CFL number\" expects a Courant number > 0"),
        ),
        (
            "\"dx, dz\" = [\"1e-9,1e-9\"]\n".to_string(),
            format!("plan.toml:3: [vary] \"dx, dz\" = \"1e-9,1e-9\" (run 1): {deck}:17: \"Spacing dx,dz\" asks for about"),
        ),
        (
            "kernel = [4]\n".to_string(),
            format!("plan.toml:3: [vary] \"kernel\" = \"4\" (run 1): {deck}:2: \"Kernel\" expects 1 (Gaussian)"),
        ),
        // values that cannot stand for one answer
        (
            "kernel = [3, 3]\n".to_string(),
            "plan.toml:3: [vary] \"kernel\" expects different values, found \"3\" twice".to_string(),
        ),
        (
            "\"dx, dz\" = [\"2*0.01\", \"0.01, 1e-2\"]\n".to_string(),
            "plan.toml:3: [vary] \"dx, dz\" expects different values, found \"0.01, 1e-2\", which the deck reads as \"2*0.01\"".to_string(),
        ),
        // the READ takes the line's two values and leaves the rest unread
        (
            "\"dx, dz\" = [\"0.01 0.01\", \"0.01,0.01 (both 1 cm)\"]\n".to_string(),
            "plan.toml:3: [vary] \"dx, dz\" expects different values, found \"0.01,0.01 (both 1 cm)\", which the deck reads as \"0.01 0.01\"".to_string(),
        ),
        (
            "kernel = [\"3\\n5\"]\n".to_string(),
            "plan.toml:3: [vary] \"kernel\" expects values of one deck line each, found \"3\\n5\"".to_string(),
        ),
        (
            "\"kernel + alpha\" = [[\"5 + 3\", 0.1]]\n".to_string(),
            "plan.toml:3: [vary] \"kernel + alpha\" expects 2 answers without \" + \" in them".to_string(),
        ),
        // two keys on one deck line: the later one would silently win
        (
            "kernel = [3]\n\"line 2\" = [5]\n".to_string(),
            "plan.toml:4: [vary] \"line 2\" expects a deck line no other key varies, found deck line 2, which \"kernel\" (plan.toml:3) already varies".to_string(),
        ),
        (
            "\"kernel + kernel\" = [[3, 5]]\n".to_string(),
            "plan.toml:3: [vary] \"kernel + kernel\" expects a deck line no other key varies, found deck line 2, which this key already varies".to_string(),
        ),
        // a reference file that cannot be read, named with its line in the plan
        (
            "kernel = [5]\n[score]\nfront = \"missing.csv\"\ntimes = [0.01]\n".to_string(),
            "plan.toml:5: the [score] reference: ./missing.csv: cannot read".to_string(),
        ),
        // more runs than could ever be checked
        (
            format!("alpha = [{}]\n\"CFL number\" = [{}]\n", (1..=400).map(|k| format!("{}.0e-3", k)).collect::<Vec<_>>().join(", "), (1..=400).map(|k| format!("{}.0e-3", k)).collect::<Vec<_>>().join(", ")),
            "plan.toml: [vary] expects at most 100000 runs, found 1.600e5 (400 x 400 values)".to_string(),
        ),
    ] {
        std::fs::write(d.join("plan.toml"), format!("{head}{vary}")).unwrap();
        let o = common::sphysics(&d, ["study", "plan.toml", "--out", "out"]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{vary}: {e}");
        assert_eq!(e.lines().count(), 1, "{vary}: {e}");
        assert!(e.starts_with(&format!("sphysics: {says}")), "{vary}:\n{e}\nexpected: {says}");
        assert!(!d.join("out").exists(), "{vary}: a refused plan wrote its folder");
    }
    std::fs::write(d.join("plan.toml"), format!("{head}kernel = [3]\n")).unwrap();
    let o = common::sphysics(&d, ["study", "plan.toml", "--out", "out", "--jobs", "0"]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(
        e.trim_end(),
        "sphysics: --jobs expects 1 or more runs at once, found 0"
    );
    assert!(!d.join("out").exists());
}

/// A scored time after the end of every run would leave every error empty without a word: it
/// is a warning with the plan's line.
#[test]
fn a_scored_time_after_every_run_is_a_warning() {
    let d = setup("late-score");
    std::fs::write(
        d.join("plan.toml"),
        "deck = \"dambreak_tiny.txt\"\n[vary]\nkernel = [5]\n[score]\nsurface = \"finest\"\ntimes = [0.01, 100]\n",
    )
    .unwrap();
    let o = sphysics(&d, &["study", "plan.toml", "--out", "out", "--emit-jobs"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(
        e.trim_end(),
        "sphysics: warning: plan.toml:6: [score] time 100 s lies after the end of every run (tmax 0.02 s at most): not scored"
    );
}

/// A scored time between the output instants of every run would leave its error empty without
/// a word: it is a warning with the plan's line; a time that one run writes is not.
#[test]
fn a_scored_time_no_run_writes_is_a_warning() {
    let d = setup("between-score");
    let plan = |vary: &str| {
        format!("deck = \"dambreak_tiny.txt\"\n[vary]\n{vary}\n[score]\nsurface = \"finest\"\ntimes = [0, 0.01, 0.0125, 0.02, 100]\n")
    };
    for (vary, between) in [
        ("kernel = [5]", true),
        ("\"tmax, out\" = [\"0.02,0.005\", \"0.02,0.0025\"]", false),
    ] {
        std::fs::write(d.join("plan.toml"), plan(vary)).unwrap();
        let o = sphysics(&d, &["study", "plan.toml", "--out", "out", "--emit-jobs"]);
        let mut want = vec!["sphysics: warning: plan.toml:6: [score] time 100 s lies after the end of every run (tmax 0.02 s at most): not scored".to_string()];
        if between {
            want.push("sphysics: warning: plan.toml:6: [score] time 0.0125 s is no output instant of any run (IPART at 0, PART_k at trec_ini + k*out, EPART at tmax): not scored".to_string());
        } else {
            // written by the run with out = 0.0025 only: the other's score at it stays empty
            want.push("sphysics: warning: plan.toml:6: [score] time 0.0125 s is no output instant of 1 of the 2 runs (run 1), whose score at it stays empty".to_string());
        }
        assert_eq!(common::warnings(&o), want, "{vary}");
    }
}

/// A `[vary]` key written as a sub-table, a value of the wrong type and a reference file with
/// the wrong columns are refused at the plan's line, naming the key (serde named the line only;
/// the sub-table was reported at line 1, the reference's columns at the CSV's line only).
#[test]
fn a_sub_table_a_wrong_type_and_a_bad_reference_name_the_plan_line() {
    let d = setup("plan-lines");
    let deck = "deck = \"dambreak_tiny.txt\"\n";
    plan_refused(
        &d,
        &format!("{deck}\n[vary]\nalpha = [0.1]\n\n[vary.kernel]\na = 1\n"),
        "sphysics: plan.toml:6: [vary] \"kernel\" expects a non-empty list of values",
        "found { a = 1 }",
    );
    plan_refused(
        &d,
        "deck = 3\n",
        "sphysics: plan.toml:1: deck: invalid type: integer `3`",
        "expected a string",
    );
    plan_refused(
        &d,
        &format!("{deck}[limits]\ncrawl = 2.0\nmax_wall = \"x\"\n"),
        "sphysics: plan.toml:4: max_wall: invalid type: string \"x\"",
        "expected f64",
    );
    plan_refused(
        &d,
        &format!("{deck}[score]\nfront = {{ reference = \"r.csv\" }}\n"),
        "sphysics: plan.toml:3: front: invalid type: map",
        "expected a string",
    );
    plan_refused(
        &d,
        &format!("{deck}[vary]\n\"engine + kernel\" = [[\"fast\", 5]]\n"),
        "sphysics: plan.toml:3: [vary] \"engine + kernel\" joins deck answers, and engine is not one",
        "vary it by a key of its own",
    );
    std::fs::write(d.join("r.csv"), "a,b\n1,2\n").unwrap();
    plan_refused(
        &d,
        &format!("{deck}[score]\nfront = \"r.csv\"\ntimes = [0.01]\n"),
        "sphysics: plan.toml:3: the [score] reference: ",
        "r.csv:1: a column time or t (time), found header \"a,b\"",
    );
}

/// `sphysics study plan.toml` on `plan` refused with one line starting with `start` and holding
/// `says`, before any folder is written.
fn plan_refused(d: &Path, plan: &str, start: &str, says: &str) {
    std::fs::write(d.join("plan.toml"), plan).unwrap();
    let o = common::sphysics(d, ["study", "plan.toml", "--out", "out"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{plan}: {e}");
    assert_eq!(e.lines().count(), 1, "{plan}: {e}");
    assert!(e.starts_with(start), "{plan}: {e}");
    assert!(e.contains(says), "{plan}: {says:?} not in {e}");
    assert!(
        !d.join("out").exists(),
        "{plan}: a refused study wrote its folder"
    );
}

/// A list where the [limits] or [score] table belongs was taken as the table's fields in
/// order (`limits = [10, 0.5]`: max_wall 10, dt_fraction 0.5), and a density band of three
/// values lost its third: both ran.
#[test]
fn a_list_for_a_table_or_a_long_density_band_is_refused() {
    let d = setup("shapes");
    let deck = "deck = \"dambreak_tiny.txt\"\n";
    plan_refused(
        &d,
        &format!("{deck}limits = [10, 0.5]\n"),
        "sphysics: plan.toml:2: limits expects a table",
        "found [10, 0.5]",
    );
    plan_refused(
        &d,
        &format!("{deck}\nscore = [\"finest\", \"x\", [0.01], 1.0]\n"),
        "sphysics: plan.toml:3: score expects a table",
        "found [",
    );
    plan_refused(
        &d,
        &format!("{deck}[limits]\ncrawl = 2.0\ndensity_band = [0.5, 1.5, 2.0]\n"),
        "sphysics: plan.toml:4: [limits] density_band expects [low, high]",
        "found 3 values",
    );
}

/// A TOML error whose place is the start of a line (an unknown key, a duplicate key or table)
/// was reported one line early.
#[test]
fn a_toml_error_at_the_start_of_a_line_names_that_line() {
    let d = setup("toml-lines");
    let deck = "deck = \"dambreak_tiny.txt\"\n";
    plan_refused(
        &d,
        &format!("{deck}\n\nbar = 1\n"),
        "sphysics: plan.toml:4:",
        "`bar`",
    );
    plan_refused(
        &d,
        &format!("{deck}{deck}"),
        "sphysics: plan.toml:2:",
        "duplicate key",
    );
    plan_refused(
        &d,
        &format!("{deck}[score]\nsurface = \"finest\"\ntimes = [0.01]\nfoo = 1\n"),
        "sphysics: plan.toml:5:",
        "unknown field `foo`",
    );
}

/// A front reference of the other kind than `scale` says was refused without the plan's line.
#[test]
fn a_front_reference_at_odds_with_scale_names_the_plan_line() {
    let d = setup("scale-kind");
    std::fs::write(d.join("tz.csv"), "T,Z\n0.5,1.2\n1.0,1.5\n").unwrap();
    std::fs::write(d.join("tf.csv"), "time,front\n0.01,0.16\n0.02,0.17\n").unwrap();
    let head = "deck = \"dambreak_tiny.txt\"\n[score]\ntimes = [0.01]\n";
    plan_refused(
        &d,
        &format!("{head}front = \"tz.csv\"\n"),
        "sphysics: plan.toml:4: [score] front = ",
        "expects scale = a",
    );
    plan_refused(
        &d,
        &format!("{head}front = \"tf.csv\"\nscale = 0.05\n"),
        "sphysics: plan.toml:4: [score] scale is for a non-dimensional front file",
        "tf.csv",
    );
}

/// The warning that "finest" scores nothing names the plan's line of the reference key.
#[test]
fn finest_with_nothing_finer_warns_at_its_plan_line() {
    let d = setup("finest-alone");
    std::fs::write(
        d.join("plan.toml"),
        "deck = \"dambreak_tiny.txt\"\n[vary]\nkernel = [5]\n[score]\nsurface = \"finest\"\ntimes = [0.01]\n",
    )
    .unwrap();
    let o = sphysics(&d, &["study", "plan.toml", "--out", "out"]);
    let w = common::warnings(&o);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].starts_with(
            "sphysics: warning: plan.toml:5: [score] \"finest\": no run has a finer spacing"
        ),
        "{w:?}"
    );
}

/// The tiny deck with its deck line `line` (1-based) replaced by `by` (several lines for one).
fn tiny_with(line: usize, by: &[&str]) -> String {
    let mut lines: Vec<String> = common::tiny_deck().lines().map(String::from).collect();
    assert!(
        line >= 1 && line <= lines.len(),
        "the tiny deck has no line {line}"
    );
    lines.splice(line - 1..line, by.iter().map(|s| s.to_string()));
    lines.join("\n") + "\n"
}

/// The tiny deck with the laminar + SPS viscosity (i_viscos = 3), which the fast engine lacks.
fn sps_deck() -> String {
    assert!(common::tiny_deck()
        .lines()
        .nth(5)
        .unwrap()
        .contains("viscosity model"));
    tiny_with(
        6,
        &["3                   viscosity model: 3 = laminar + SPS"],
    )
}

/// The tiny deck with one floating body, which the fast engine lacks.
fn floating_deck() -> String {
    assert!(common::tiny_deck()
        .lines()
        .nth(23)
        .unwrap()
        .contains("floating bodies"));
    tiny_with(
        24,
        &[
            "1                   floating bodies: one",
            "1                   its shape: 1 = rectangle",
            "0.04,0.04           its size x, z (m)",
            "1.0                 its specific weight",
            "0.2,0.01            its lower left corner x, z (m)",
            "0.0,0.0             shift of its centre of gravity (m)",
            "0.0,0.0             its initial velocity u, w (m/s)",
            "0.0,0.0             its initial angle and rotation rate",
            "0.2                 its friction coefficient",
            "0                   another floating body: no",
        ],
    )
}

/// A run on the fast engine whose deck has an option that engine lacks is refused with the
/// plan, before any run and before any file is written: one line at the plan's line of what
/// asks for it (the varied answer, else the varied engine, else the plan's `engine`), the run,
/// and the fast engine's own message naming the option.
#[test]
fn a_fast_engine_plan_on_an_option_it_lacks_is_refused_before_any_run() {
    let d = setup("fast-refused");
    std::fs::write(d.join("sps.txt"), sps_deck()).unwrap();
    std::fs::write(d.join("floating.txt"), floating_deck()).unwrap();
    let sps = "INDAT line 4: viscosity i_viscos = 3 (laminar + SPS) is not in the fast engine; use the default engine";
    let fast = "deck = \"dambreak_tiny.txt\"\nengine = \"fast\"\n[vary]\n";
    for (plan, says) in [
        // the plan's engine, a deck the fast engine lacks an option of
        (
            "deck = \"sps.txt\"\nengine = \"fast\"\n[vary]\nkernel = [3, 5]\n".to_string(),
            format!("plan.toml:2: engine = \"fast\" (run 1: kernel=3): {sps}"),
        ),
        // the engine varied: only its fast runs are refused
        (
            "deck = \"sps.txt\"\n[vary]\nkernel = [3, 5]\nengine = [\"parity\", \"fast\"]\n"
                .to_string(),
            format!("plan.toml:4: [vary] \"engine\" = \"fast\" (run 2): {sps}"),
        ),
        // a varied answer asks for what the fast engine lacks
        (
            format!("{fast}kernel = [3, 5]\nviscosity = [1, 3]\n"),
            format!("plan.toml:5: [vary] \"viscosity\" = \"3\" (run 2): {sps}"),
        ),
        (
            format!("{fast}\"time integration\" = [1, 4]\n"),
            "plan.toml:4: [vary] \"time integration\" = \"4\" (run 2): INDAT line 2: time stepping i_algorithm = 4 (Beeman) is not in the fast engine".to_string(),
        ),
        (
            format!("{fast}\"periodic x, y, z\" = [\"0,0,0\", \"1,0,0\"]\n"),
            "plan.toml:4: [vary] \"periodic x, y, z\" = \"1,0,0\" (run 2): INDAT line 6: x-periodic boundaries (i_periodicOBs(1) = 1) is not in the fast engine".to_string(),
        ),
        (
            format!("{fast}\"line 5\" = [0, 1]\n"),
            "plan.toml:4: [vary] \"line 5\" = \"1\" (run 2): INDAT line 40: kernel correction i_kernelcorrection = 1 is not in the fast engine".to_string(),
        ),
        // floating bodies, from the deck's Floating_Bodies.txt answer
        (
            "deck = \"floating.txt\"\nengine = \"fast\"\n[vary]\n".to_string(),
            "plan.toml:2: engine = \"fast\" (run 1): Floating_Bodies.txt: floating bodies is not in the fast engine; use the default engine".to_string(),
        ),
    ] {
        std::fs::write(d.join("plan.toml"), &plan).unwrap();
        for args in [&["--out", "out"][..], &["--out", "out", "--only", "1"]] {
            let o = common::sphysics(&d, [&["study", "plan.toml"][..], args].concat());
            let e = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{plan}: {e}");
            assert_eq!(e.lines().count(), 1, "{plan}: {e}");
            assert!(
                e.starts_with(&format!("sphysics: {says}")),
                "{plan}:\n{e}\nexpected: {says}"
            );
            assert!(!d.join("out").exists(), "{plan}: a refused plan wrote its folder");
        }
    }
    // the same decks on the default engine, or a plan's engine varied to the default only, are
    // not the fast engine's to refuse
    for plan in [
        "deck = \"sps.txt\"\n[vary]\nkernel = [3, 5]\n",
        "deck = \"sps.txt\"\nengine = \"fast\"\n[vary]\nengine = [\"parity\"]\n",
        "deck = \"floating.txt\"\nengine = \"parity\"\n[vary]\n",
    ] {
        std::fs::write(d.join("plan.toml"), plan).unwrap();
        let o = sphysics(&d, &["study", "plan.toml", "--out", "out", "--emit-jobs"]);
        let runs = if plan.contains("kernel") { 2 } else { 1 };
        assert_eq!(
            String::from_utf8_lossy(&o.stdout).lines().count(),
            runs,
            "{plan}"
        );
    }
}

/// With the engine varied, results.csv has one `engine` column (the varied value's), not a
/// second of the same name; without, the plan's engine has its own column.
#[test]
fn a_varied_engine_is_one_column_of_results() {
    let d = setup("engine-column");
    for (plan, want) in [
        (
            "deck = \"dambreak_tiny.txt\"\n[vary]\nengine = [\"parity\", \"fast\"]\n",
            ["parity", "fast"].as_slice(),
        ),
        (
            "deck = \"dambreak_tiny.txt\"\nengine = \"fast\"\n[vary]\nkernel = [5]\n",
            ["fast"].as_slice(),
        ),
    ] {
        std::fs::write(d.join("plan.toml"), plan).unwrap();
        let _ = std::fs::remove_dir_all(d.join("out"));
        sphysics(&d, &["study", "plan.toml", "--out", "out"]);
        let (head, rows) = read_csv(&d.join("out/results.csv"));
        let engines = head.iter().filter(|h| *h == "engine").count();
        assert_eq!(engines, 1, "{plan}: {head:?}");
        let e = col(&head, "engine");
        let got: Vec<&str> = rows.iter().map(|r| r[e].as_str()).collect();
        assert_eq!(got, want, "{plan}");
        assert!(rows.iter().all(|r| r.len() == head.len()), "{plan}");
    }
}

/// `--collect` with a plan none of whose runs has a result in the folder (a folder of another
/// plan, or a cluster study before any run finished) is refused on one line and leaves the
/// folder's results.csv and summary as they were (it wrote an empty table over them); runs of
/// other values among results of the plan's are a warning that says so.
#[test]
fn collect_with_another_plan_keeps_the_folder_results() {
    let d = setup("collect-other");
    std::fs::write(
        d.join("a.toml"),
        "deck = \"dambreak_tiny.txt\"\n[vary]\nalpha = [0.1, 0.2]\n",
    )
    .unwrap();
    std::fs::write(
        d.join("b.toml"),
        "deck = \"dambreak_tiny.txt\"\n[vary]\nalpha = [0.3, 0.4]\n",
    )
    .unwrap();
    sphysics(&d, &["study", "a.toml", "--out", "out"]);
    let results = std::fs::read(d.join("out/results.csv")).unwrap();
    let summary = std::fs::read(d.join("out/summary.txt")).unwrap();
    let o = common::sphysics(&d, ["study", "b.toml", "--out", "out", "--collect"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(
        err.trim_end(),
        "sphysics: out: a result of a run of b.toml to collect, found none (run(s) 1, 2 hold results of other values than the plan's: a folder of another plan?); nothing written"
    );
    assert_eq!(std::fs::read(d.join("out/results.csv")).unwrap(), results);
    assert_eq!(std::fs::read(d.join("out/summary.txt")).unwrap(), summary);
    // a plan with one run in common: collected, with a warning on the other
    std::fs::write(
        d.join("c.toml"),
        "deck = \"dambreak_tiny.txt\"\n[vary]\nalpha = [0.1, 0.3]\n",
    )
    .unwrap();
    let o = common::sphysics(&d, ["study", "c.toml", "--out", "out", "--collect"]);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(
        common::warnings(&o),
        ["sphysics: warning: out: run(s) 2 hold results of other values than the plan's (the plan changed since they ran?): left out"]
    );
    let (_, rows) = read_csv(&d.join("out/results.csv"));
    assert_eq!(rows.len(), 1, "{rows:?}");
    // a fresh folder of a cluster study before any run finished
    std::fs::create_dir_all(d.join("empty")).unwrap();
    let o = common::sphysics(&d, ["study", "a.toml", "--out", "empty", "--collect"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("found none (no run has finished yet)"),
        "{err}"
    );
    assert_eq!(std::fs::read_dir(d.join("empty")).unwrap().count(), 0);
}

/// A [score] time given twice (`[0.01, 1e-2]`) made two columns of one name in results.csv and
/// counted twice in the mean error: refused at the plan's [score] line.
#[test]
fn a_scored_time_given_twice_is_refused() {
    let d = setup("twice");
    plan_refused(
        &d,
        "deck = \"dambreak_tiny.txt\"\n[vary]\nkernel = [5]\n[score]\nsurface = \"finest\"\ntimes = [0.01, 0.02, 1e-2]\n",
        "sphysics: plan.toml:4: [score] expects distinct times",
        "found 0.01 twice",
    );
}
