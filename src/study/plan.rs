//! A study plan: the TOML file `sphysics study PLAN` reads. It names a base deck, the deck
//! answers to vary (by the prompt's name), what to score against, and the limits that turn an
//! unhealthy run into a classified failure. Every combination's deck is derived and parsed by the
//! deck grammar (and, for a run on the fast engine, its options checked by that engine) before
//! any file is written, so a bad value is reported as `file:line:` at once.

use anyhow::{bail, Context};
use legacy_format::deck::{parse_deck_answers, parse_deck_lines, Answer, Case};
use legacy_format::listread::{count_values, parse_real_f64_text, split_repeat, split_values};
use legacy_format::FormatError;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The engines a run can use (`--engine` of `sphysics case`).
pub const ENGINES: [&str; 2] = ["parity", "fast"];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlanFile {
    deck: String,
    #[serde(default)]
    engine: Option<String>,
    #[serde(default)]
    vary: toml::Table,
    #[serde(default)]
    score: Option<ScoreFile>,
    #[serde(default)]
    limits: Limits,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScoreFile {
    front: Option<String>,
    surface: Option<String>,
    #[serde(default)]
    times: Vec<f64>,
    scale: Option<f64>,
}

impl ScoreFile {
    /// The `[score]` table checked: one reference (a file beside the plan, or "finest"),
    /// scored times >= 0, and a scale only for a non-dimensional front file.
    fn checked(self, dir: &Path, loc: &str, at: &dyn Fn(&str) -> String) -> anyhow::Result<Score> {
        let key_at = at(if self.front.is_some() {
            "front"
        } else {
            "surface"
        });
        let reference = match (self.front, self.surface) {
            (Some(f), None) if f == "finest" => Reference::Finest { front: true },
            (Some(f), None) => Reference::Front(dir.join(f)),
            (None, Some(f)) if f == "finest" => Reference::Finest { front: false },
            (None, Some(f)) => Reference::Surface(dir.join(f)),
            _ => bail!("{loc}: [score] expects one of front = \"FILE\" or surface = \"FILE\" (or \"finest\")"),
        };
        if self.times.is_empty() {
            bail!("{loc}: [score] expects times = [t1, t2, ...] (s), found none");
        }
        if let Some(t) = self.times.iter().find(|t| !t.is_finite() || **t < 0.0) {
            bail!("{loc}: [score] expects times >= 0 (s), found {t}");
        }
        // a time given twice would be two columns of one name in results.csv, counted twice
        // in the mean error
        for (k, t) in self.times.iter().enumerate() {
            if self.times[..k].contains(t) {
                bail!("{loc}: [score] expects distinct times, found {t} twice");
            }
        }
        match (self.scale, &reference) {
            (Some(a), _) if !(a.is_finite() && a > 0.0) => {
                bail!("{loc}: [score] expects scale = a > 0 (the column width, m), found {a}")
            }
            (Some(_), Reference::Surface(_) | Reference::Finest { .. }) => bail!(
                "{loc}: [score] scale is for a non-dimensional front file (T,Z), found it with {}",
                if matches!(reference, Reference::Surface(_)) {
                    "a surface file"
                } else {
                    "\"finest\""
                }
            ),
            _ => {}
        }
        Ok(Score {
            reference,
            times: self.times,
            scale: self.scale,
            at: key_at,
        })
    }
}

/// What turns a run into a failure or a flag (the `[limits]` table), with its defaults.
#[derive(Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Limits {
    /// wall seconds a run may take before it is cut (`--max-wall` overrides)
    pub max_wall: Option<f64>,
    /// the time step has collapsed when it falls below this fraction of its first value
    pub dt_fraction: f64,
    /// density band, as fractions of the reference density rho0 (1000 kg/m3)
    pub density_band: [f64; 2],
    /// a completed run crawls when it takes more than this many times the steps per simulated
    /// second of the baseline run with the same particle count
    pub crawl: f64,
    /// the baseline run (1-based); default: the first run with the same particle count
    pub baseline: Option<usize>,
    /// a run fails when more than this fraction of its fluid particles leave the tank
    pub max_lost: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_wall: None,
            dt_fraction: 0.01,
            density_band: [0.5, 1.5],
            crawl: 4.0,
            baseline: None,
            max_lost: 0.01,
        }
    }
}

impl Limits {
    /// Refuses a limit that cannot mean anything (`at(key)` names the plan's line).
    fn check(&self, at: &dyn Fn(&str) -> String) -> anyhow::Result<()> {
        let l = self;
        let bad = |key: &str, expected: &str, found: String| {
            Err(anyhow::anyhow!(
                "{}: [limits] {key} expects {expected}, found {found}",
                at(key)
            ))
        };
        if let Some(w) = l.max_wall.filter(|w| !(*w > 0.0 && w.is_finite())) {
            return bad("max_wall", "a positive number of seconds", w.to_string());
        }
        if !(l.dt_fraction > 0.0 && l.dt_fraction < 1.0) {
            let f = l.dt_fraction.to_string();
            return bad("dt_fraction", "a fraction between 0 and 1", f);
        }
        let [lo, hi] = l.density_band;
        if !(lo >= 0.0 && hi > lo && hi.is_finite()) {
            let b = format!("[{lo}, {hi}]");
            return bad("density_band", "[low, high] with 0 <= low < high", b);
        }
        if !(l.crawl > 0.0 && l.crawl.is_finite()) {
            return bad("crawl", "a positive factor", l.crawl.to_string());
        }
        if !(0.0..=1.0).contains(&l.max_lost) {
            let m = l.max_lost.to_string();
            return bad("max_lost", "a fraction between 0 and 1", m);
        }
        Ok(())
    }
}

/// What the runs are scored against.
#[derive(Debug, Clone, PartialEq)]
pub enum Reference {
    /// a `front`-style CSV (T,Z or time,front)
    Front(PathBuf),
    /// a `surface` CSV
    Surface(PathBuf),
    /// the completed run with the finest spacing among those with the same other settings:
    /// its fronts (`front = "finest"`) or its surface profiles (`surface = "finest"`)
    Finest { front: bool },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Score {
    pub reference: Reference,
    /// the scored times (s)
    pub times: Vec<f64>,
    /// the column width a (m) of a non-dimensional front reference: T = t·sqrt(2g/a), Z = x/a
    pub scale: Option<f64>,
    /// `plan.toml:LINE` of the reference's key (`front = ...` or `surface = ...`), for the
    /// errors of the file it names
    pub at: String,
}

/// Where a varied key goes.
#[derive(Debug, Clone, PartialEq)]
pub enum Target {
    /// a deck answer: its prompt, line and number of values
    Answer(Answer),
    /// several deck answers varied together (a key `"A + B"`): each value holds one answer
    /// per name, joined by [`JOINT`] in [`Varied::values`]
    Answers(Vec<Answer>),
    /// the `--engine` of the run
    Engine,
}

impl Target {
    /// Sets `val`, a value of a key with this target, on a run's deck `text` or its engine `eng`.
    fn apply(&self, val: &str, text: &mut String, eng: &mut String) {
        match self {
            Target::Engine => *eng = val.to_string(),
            Target::Answer(a) => *text = replace_answer(text, a, val),
            Target::Answers(all) => {
                for (a, part) in all.iter().zip(val.split(JOINT)) {
                    *text = replace_answer(text, a, part);
                }
            }
        }
    }
}

/// The fast engine's check of a run's options ([`crate::solver::fast::check`]) on the INDAT and
/// floating-body answer the generator would write for `case`, known without its particles.
fn fast_check(case: &Case) -> anyhow::Result<()> {
    let o = crate::gen::options(case)?;
    crate::solver::fast::check(&o.indat, o.floating_bodies)
}

/// Whether `t` (s) is an instant that `surface` and `front` give for a run of `times`: IPART's
/// 0, a PART file's trec_ini + k·out (k >= 1, up to tmax) or EPART's tmax, to the tolerance the
/// scores match times with (1e-6 relative).
fn is_output_instant(t: f64, times: &legacy_format::indat::OutputTimes) -> bool {
    use crate::analysis::run::decimal;
    let tol = 1e-6 * (1.0 + t.abs());
    let (t0, out, tmax) = (
        decimal(times.trec_ini),
        decimal(times.out),
        decimal(times.tmax),
    );
    if t.abs() <= tol || (t - tmax).abs() <= tol {
        return true;
    }
    // out <= 0 writes a PART file at every step, which surface and front refuse to time
    if out <= 0.0 {
        return false;
    }
    let k = ((t - t0) / out).round();
    k >= 1.0 && (t0 + k * out - t).abs() <= tol && t <= tmax + tol
}

/// The most runs a plan may make (each run's deck is parsed and checked when the plan is
/// read, so a plan of 1e12 combinations would never start).
pub const MAX_RUNS: usize = 100_000;

/// What joins the answers of one value of a joint key (`"dx, dz + XXmin, XXmax"`).
pub const JOINT: &str = " + ";

/// One `[vary]` key with its values, as text.
#[derive(Debug, Clone, PartialEq)]
pub struct Varied {
    pub key: String,
    pub target: Target,
    pub values: Vec<String>,
}

/// One run of the plan: its number (1-based), values (one per varied key), engine and deck.
#[derive(Debug, Clone)]
pub struct RunSpec {
    pub index: usize,
    pub values: Vec<String>,
    pub engine: String,
    pub deck_text: String,
    pub case: Case,
}

/// A checked plan.
#[derive(Debug, Clone)]
pub struct Plan {
    pub path: PathBuf,
    pub deck_path: PathBuf,
    pub deck_name: String,
    pub vary: Vec<Varied>,
    pub score: Option<Score>,
    pub limits: Limits,
    pub runs: Vec<RunSpec>,
}

/// Deck answers by the names `sphysics gen --help` gives them, where they differ from the
/// prompt's own name (the parser's labels, which also work).
const ALIASES: &[(&str, &[&str])] = &[
    ("restart", &["Restart option"]),
    ("time integration", &["Time-stepping algorithm"]),
    ("viscosity", &["Viscosity treatment"]),
    (
        "its value",
        &["Artificial viscosity alpha", "Kinematic viscosity nu"],
    ),
    ("vorticity", &["Vorticity output"]),
    ("coef", &["Sound speed coefficient"]),
    ("coefficient", &["Smoothing length coefficient"]),
    ("TE0", &["Initial thermal energy TE0"]),
    ("boundary", &["Boundary type"]),
    ("wall viscosity", &["Wall viscosity"]),
    (
        "ndt_DBCPerform",
        &["Dynamic boundary interval ndt_DBCPerform"],
    ),
    ("tmax, out", &["End time tmax, output interval out"]),
    (
        "dtrec_det, t_sta_det, t_end_det",
        &["Detailed recording step, start, end"],
    ),
    ("dt, ivar_dt", &["Time step dt, variable dt"]),
    ("floor slope", &["Floor slope beta (deg)"]),
    ("beach slope", &["Beach slope beta (deg)"]),
    ("periodic x, y, z", &["Periodicity x,y,z"]),
    (
        "XXmin, XXmax",
        &[
            "Fill region x range",
            "Obstacle x range",
            "Solitary wave x range",
        ],
    ),
    (
        "ZZmin, ZZmax",
        &[
            "Fill region z range",
            "Obstacle z range",
            "Paddle z range",
            "Gate z range",
        ],
    ),
    ("iTVD, beta_lim", &["TVD switch, limiter beta_lim"]),
];

/// Lower case, letters, digits and `_` only: `"dx, dz"` and `"Spacing dx,dz"` compare as
/// `dxdz` and `spacingdxdz`.
pub(super) fn norm(s: &str) -> String {
    s.chars()
        .filter(|c| c.is_alphanumeric() || *c == '_')
        .flat_map(char::to_lowercase)
        .collect()
}

/// Splits `NAME[N]` into the name and N (1-based); `NAME` alone gives `None`.
fn split_index(key: &str) -> anyhow::Result<(&str, Option<usize>)> {
    let k = key.trim();
    if let Some(open) = k.rfind('[') {
        if let Some(inner) = k[open + 1..].strip_suffix(']') {
            let n: usize = inner
                .trim()
                .parse()
                .ok()
                .filter(|n| *n >= 1)
                .with_context(|| {
                    format!("an occurrence number of 1 or more in [..], found {inner:?}")
                })?;
            return Ok((k[..open].trim(), Some(n)));
        }
    }
    Ok((k, None))
}

/// Finds the deck answer a `[vary]` key names (see the help for the rules).
pub fn resolve(key: &str, answers: &[Answer]) -> anyhow::Result<Answer> {
    let (name, nth) = split_index(key)?;
    let lower = name.to_ascii_lowercase();
    if let Some(n) = lower.strip_prefix("line ") {
        let line: usize = n
            .trim()
            .parse()
            .with_context(|| format!("a deck line number after \"line\", found {n:?}"))?;
        return answers
            .iter()
            .find(|a| a.line == line)
            .cloned()
            .with_context(|| format!("deck line {line} answers no prompt of this deck"));
    }
    let n = norm(name);
    if n.is_empty() {
        bail!("an answer's name, found {key:?}");
    }
    let alias: Vec<String> = ALIASES
        .iter()
        .filter(|(a, _)| norm(a) == n)
        .flat_map(|(_, labels)| labels.iter().map(|l| norm(l)))
        .collect();
    let exact: Vec<&Answer> = answers
        .iter()
        .filter(|a| norm(a.label) == n || alias.contains(&norm(a.label)))
        .collect();
    let found = if exact.is_empty() {
        answers
            .iter()
            .filter(|a| norm(a.label).ends_with(&n))
            .collect()
    } else {
        exact
    };
    if found.is_empty() {
        bail!(
            "{key:?} names no answer of this deck (names as in `sphysics gen --help` or the deck's error messages, e.g. \"kernel\", \"dx, dz\", \"CFL number\", or \"line N\")"
        );
    }
    let mut labels: Vec<&str> = found.iter().map(|a| a.label).collect();
    labels.dedup();
    labels.sort_unstable();
    labels.dedup();
    if labels.len() > 1 {
        let list: Vec<String> = found
            .iter()
            .map(|a| format!("{:?} (deck line {})", a.label, a.line))
            .collect();
        bail!(
            "{key:?} is ambiguous: it names {}; give one of these names",
            list.join(", ")
        );
    }
    match nth {
        Some(k) => found.get(k - 1).map(|a| (*a).clone()).with_context(|| {
            format!(
                "{key:?}: the deck answers {:?} {} time(s), not {k}",
                labels[0],
                found.len()
            )
        }),
        None if found.len() == 1 => Ok(found[0].clone()),
        None => {
            let lines: Vec<String> = found.iter().map(|a| a.line.to_string()).collect();
            bail!(
                "{key:?}: the deck answers {:?} {} times (lines {}); say which with \"{name}[N]\", N from 1",
                labels[0],
                found.len(),
                lines.join(", ")
            )
        }
    }
}

/// A TOML value as the text it stands for on a deck line.
fn value_text(v: &toml::Value) -> Option<String> {
    match v {
        toml::Value::Integer(i) => Some(i.to_string()),
        toml::Value::Float(f) => Some(format!("{f:?}")),
        toml::Value::String(s) => Some(s.clone()),
        _ => None,
    }
}

/// What a deck line's READ makes of the values `s` (answers joined by [`JOINT`]), answer `k`
/// taking the first `takes[k]` values of its part (the READ leaves the rest of the line
/// unread): its values in order, each run of equal ones as (how many, the value), a repeat
/// `r*c` as `r` values `c`, a number as the f64 it reads as, anything else as written:
/// `2*0.01`, `0.01, 0.01`, `1e-2 1E-2` and, for a line of two values, `0.01 0.01 comment`
/// are one.
fn read_as(s: &str, takes: &[usize]) -> Vec<Vec<(usize, String)>> {
    s.split(JOINT)
        .zip(takes.iter().copied().chain(std::iter::repeat(usize::MAX)))
        .map(|(part, take)| {
            let mut out: Vec<(usize, String)> = Vec::new();
            let mut left = take;
            for t in split_values(part).0 {
                if left == 0 {
                    break;
                }
                let (r, c) = split_repeat(t).unwrap_or((1, t));
                let r = r.min(left);
                left -= r;
                let v = parse_real_f64_text(c)
                    .and_then(|n| n.parse::<f64>().ok())
                    .map_or_else(|| c.to_string(), |x| format!("{x:?}"));
                match out.last_mut() {
                    Some((n, last)) if *last == v => *n = n.saturating_add(r),
                    _ => out.push((r, v)),
                }
            }
            out
        })
        .collect()
}

/// The key whose value starts at byte `at` of `text`: the name before the last `=` on that
/// line (after a `{` or `,` of an inline table), unquoted; None when there is none.
fn key_before(text: &str, at: usize) -> Option<String> {
    let head = &text[text[..at].rfind('\n').map_or(0, |i| i + 1)..at];
    let lhs = &head[..head.rfind('=')?];
    let k = lhs[lhs.rfind(['{', ',']).map_or(0, |i| i + 1)..].trim();
    let k = k.trim_matches(['"', '\'']);
    (!k.is_empty()).then(|| k.to_string())
}

/// The line of `plan_text` where `key` is written (1-based; 1 when it cannot be told): the
/// first line starting with it after the header `after` (`[vary]`), or the header of its own
/// sub-table (`[vary.key]`).
fn key_line(plan_text: &str, key: &str, after: &str) -> usize {
    let table = after.trim_matches(['[', ']']);
    let unquoted = |l: &str| l.replace(['"', '\'', ' ', '\t'], "");
    if !table.is_empty() {
        let header = unquoted(&format!("[{table}.{key}]"));
        let bare = |l: &str| unquoted(l.split('#').next().unwrap_or(""));
        if let Some(i) = plan_text.lines().position(|l| bare(l) == header) {
            return i + 1;
        }
    }
    let start = plan_text
        .lines()
        .position(|l| l.trim_start().starts_with(after))
        .unwrap_or(0);
    plan_text
        .lines()
        .enumerate()
        .skip(start)
        .find(|(_, l)| {
            let l = l.trim_start();
            l.starts_with(key)
                || l.starts_with(&format!("\"{key}\""))
                || l.starts_with(&format!("'{key}'"))
        })
        .map(|(i, _)| i + 1)
        .unwrap_or(1)
}

/// Replaces the values of answer `a` on its line of `text` with `value`, keeping the comment.
pub fn replace_answer(text: &str, a: &Answer, value: &str) -> String {
    let mut out = String::with_capacity(text.len() + value.len());
    for (i, line) in text.split_inclusive('\n').enumerate() {
        if i + 1 != a.line {
            out.push_str(line);
            continue;
        }
        let body = line.trim_end_matches(['\n', '\r']);
        let (toks, _) = split_values(body);
        // the token that completes the answer's values (a repeat `2*0.01` gives two)
        let mut given = 0usize;
        let last = toks.iter().find(|t| {
            given = given.saturating_add(count_values(&[**t]));
            given >= a.values
        });
        let rest = match last {
            Some(t) => {
                let end = t.as_ptr() as usize - body.as_ptr() as usize + t.len();
                &body[end..]
            }
            None => "",
        };
        // keep a separator between the new values and the comment
        let sep = if rest.starts_with([' ', '\t']) || rest.is_empty() {
            ""
        } else {
            " "
        };
        out.push_str(value);
        out.push_str(sep);
        out.push_str(rest);
        out.push_str(&line[body.len()..]);
    }
    out
}

/// A value `s` of `[vary]` key `key` gives answer `a` at least the values its deck line takes.
fn check_count(loc: &str, key: &str, a: &Answer, s: &str) -> anyhow::Result<()> {
    if count_values(&split_values(s).0) < a.values {
        bail!(
            "{loc}: [vary] {key:?} answers {:?} (deck line {}), which takes {} value(s), found {s:?}",
            a.label,
            a.line,
            a.values
        );
    }
    Ok(())
}

/// The shapes serde would let through: a list for the `[score]` or `[limits]` table (taken as
/// its fields in order) and a `density_band` of more than two values (toml drops the rest).
fn check_shapes(raw: &toml::Table, at: &dyn Fn(&str, &str) -> String) -> anyhow::Result<()> {
    for key in ["score", "limits"] {
        if let Some(v) = raw.get(key).filter(|v| !v.is_table()) {
            bail!(
                "{}: {key} expects a table ([{key}] with its keys), found {v}",
                at(key, "")
            );
        }
    }
    let band = raw.get("limits").and_then(|l| l.get("density_band"));
    if let Some(b) = band.and_then(|b| b.as_array()).filter(|b| b.len() != 2) {
        bail!(
            "{}: [limits] density_band expects [low, high], found {} values",
            at("density_band", "[limits]"),
            b.len()
        );
    }
    Ok(())
}

impl Plan {
    /// Reads and checks a plan: the base deck, every key and every combination's deck.
    pub fn load(path: &Path) -> anyhow::Result<Plan> {
        let name = path.display().to_string();
        let text = legacy_format::read_text(path)
            .with_context(|| format!("{name}: cannot read the study plan"))?;
        // the line of a span's start: a span at the start of line N follows N - 1 newlines
        let toml_error = |e: toml::de::Error| {
            let start = e.span().map(|s| s.start.min(text.len()));
            let line = start
                .map(|s| text[..s].matches('\n').count() + 1)
                .unwrap_or(1);
            // serde's "invalid type: ..., expected ..." names no key: the one the value is for
            match start.and_then(|s| key_before(&text, s)) {
                Some(k) if e.message().starts_with("invalid") => {
                    anyhow::anyhow!("{name}:{line}: {k}: {}", e.message())
                }
                _ => anyhow::anyhow!("{name}:{line}: {}", e.message()),
            }
        };
        let at = |key: &str, table: &str| format!("{name}:{}", key_line(&text, key, table));
        let raw: toml::Table = toml::from_str(&text).map_err(toml_error)?;
        check_shapes(&raw, &at)?;
        let pf: PlanFile = toml::from_str(&text).map_err(toml_error)?;
        let dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let deck_path = dir.join(&pf.deck);
        let deck_bytes = legacy_format::read_bytes(&deck_path).with_context(|| {
            format!(
                "{}: cannot read the base deck {}",
                at("deck", ""),
                deck_path.display()
            )
        })?;
        let deck_text = String::from_utf8_lossy(&deck_bytes).into_owned();
        let deck_label = deck_path.display().to_string();
        let (_, answers) = parse_deck_answers(&deck_label, &deck_text)?;
        let engine = pf.engine.unwrap_or_else(|| "parity".to_string());
        let check_engine = |e: &str, loc: String| -> anyhow::Result<()> {
            if ENGINES.contains(&e) {
                Ok(())
            } else {
                bail!("{loc}: engine expects \"parity\" or \"fast\", found {e:?}")
            }
        };
        check_engine(&engine, at("engine", ""))?;
        let mut vary = Vec::new();
        // the plan's line of each key, and the deck lines the keys vary (line, key, plan line)
        let mut locs: Vec<String> = Vec::new();
        let mut taken: Vec<(usize, String, String)> = Vec::new();
        for (key, v) in &pf.vary {
            let loc = at(key, "[vary]");
            let items = match v {
                toml::Value::Array(a) if !a.is_empty() => a,
                _ => bail!("{loc}: [vary] {key:?} expects a non-empty list of values, found {v}"),
            };
            let names: Vec<&str> = key.split(JOINT.trim()).map(str::trim).collect();
            let mut values = Vec::new();
            for it in items {
                let text = if names.len() > 1 {
                    // one list per value, an answer per name
                    match it {
                        toml::Value::Array(a) if a.len() == names.len() => {
                            a.iter().map(value_text).collect::<Option<Vec<_>>>()
                        }
                        _ => None,
                    }
                    .map(|v| v.join(JOINT))
                } else {
                    value_text(it)
                };
                match text {
                    Some(s) if s.contains(['\n', '\r']) => bail!(
                        "{loc}: [vary] {key:?} expects values of one deck line each, found {s:?}"
                    ),
                    Some(s) if names.len() > 1 && s.split(JOINT).count() != names.len() => bail!(
                        "{loc}: [vary] {key:?} expects {} answers without {JOINT:?} in them (it joins the answers), found {it}",
                        names.len()
                    ),
                    Some(s) if values.contains(&s) => bail!(
                        "{loc}: [vary] {key:?} expects different values, found {s:?} twice"
                    ),
                    Some(s) => values.push(s),
                    None if names.len() > 1 => bail!(
                        "{loc}: [vary] {key:?} varies {} answers together and expects lists of {} numbers or strings, found {it}",
                        names.len(),
                        names.len()
                    ),
                    None => bail!(
                        "{loc}: [vary] {key:?} expects numbers or strings as on the deck line, found {it}"
                    ),
                }
            }
            // the engine is no deck answer: it is varied by a key of its own
            if names.len() > 1 && names.contains(&"engine") {
                bail!(
                    "{loc}: [vary] {key:?} joins deck answers, and engine is not one: vary it by a key of its own (engine = [\"parity\", \"fast\"])"
                );
            }
            let target = if names.len() > 1 {
                let mut all = Vec::new();
                for (k, name) in names.iter().enumerate() {
                    let a = resolve(name, &answers).with_context(|| format!("{loc}: [vary]"))?;
                    for s in &values {
                        let part = s.split(JOINT).nth(k).unwrap_or("");
                        check_count(&loc, name, &a, part)?;
                    }
                    all.push(a);
                }
                Target::Answers(all)
            } else if key == "engine" {
                for e in &values {
                    check_engine(e, loc.clone())?;
                }
                Target::Engine
            } else {
                let a = resolve(key, &answers).with_context(|| format!("{loc}: [vary]"))?;
                for s in &values {
                    check_count(&loc, key, &a, s)?;
                }
                Target::Answer(a)
            };
            // the deck answers the key varies (none for the engine), their lines and counts
            let answered: &[Answer] = match &target {
                Target::Answer(a) => std::slice::from_ref(a),
                Target::Answers(all) => all,
                Target::Engine => &[],
            };
            let lines: Vec<usize> = answered.iter().map(|a| a.line).collect();
            // what the deck's READ makes of each value (`read_as`, each answer's values only),
            // to tell two spellings of one
            let takes: Vec<usize> = answered.iter().map(|a| a.values).collect();
            let meanings: Vec<_> = values.iter().map(|s| read_as(s, &takes)).collect();
            for (k, m) in meanings.iter().enumerate() {
                if let Some(j) = meanings[..k].iter().position(|x| x == m) {
                    bail!(
                        "{loc}: [vary] {key:?} expects different values, found {:?}, which the deck reads as {:?}",
                        values[k],
                        values[j]
                    );
                }
            }
            for (k, line) in lines.iter().enumerate() {
                let earlier = taken.iter().find(|(l, _, _)| l == line);
                if lines[..k].contains(line) || earlier.is_some() {
                    let other = earlier.map_or_else(
                        || "this key already".to_string(),
                        |(_, other, at)| format!("{other:?} ({at}) already"),
                    );
                    bail!(
                        "{loc}: [vary] {key:?} expects a deck line no other key varies, found deck line {line}, which {other} varies"
                    );
                }
            }
            taken.extend(lines.into_iter().map(|l| (l, key.clone(), loc.clone())));
            locs.push(loc);
            vary.push(Varied {
                key: key.clone(),
                target,
                values,
            });
        }
        let score = match pf.score {
            None => None,
            Some(sf) => Some(sf.checked(dir, &at("[score]", ""), &|k| at(k, "[score]"))?),
        };
        let deck_name = deck_path
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_else(|| "deck.txt".to_string());
        let mut plan = Plan {
            path: path.to_path_buf(),
            deck_path,
            deck_name,
            vary,
            score,
            limits: pf.limits,
            runs: Vec::new(),
        };
        let engine_at = at("engine", "");
        plan.runs = plan.combinations(&deck_text, &engine, &name, &locs, &engine_at)?;
        plan.limits.check(&|key| at(key, "[limits]"))?;
        // a scored time after every run's end scores nothing: said once, here
        if let Some(score) = &plan.score {
            let end = plan
                .runs
                .iter()
                .map(|r| r.case.times.tmax)
                .fold(0.0, f32::max);
            for t in score
                .times
                .iter()
                .filter(|&&t| t > end as f64 * (1.0 + 1e-6))
            {
                eprintln!(
                    "sphysics: warning: {}: [score] time {t} s lies after the end of every run (tmax {end} s at most): not scored",
                    at("times", "[score]")
                );
            }
            // nor does one between the output instants of every run
            for t in score.times.iter().filter(|&&t| {
                t <= end as f64 * (1.0 + 1e-6)
                    && !plan
                        .runs
                        .iter()
                        .any(|r| is_output_instant(t, &r.case.times))
            }) {
                eprintln!(
                    "sphysics: warning: {}: [score] time {t} s is no output instant of any run (IPART at 0, PART_k at trec_ini + k*out, EPART at tmax): not scored",
                    at("times", "[score]")
                );
            }
            // one that some runs write and others do not (another out, tmax or trec_ini)
            for &t in &score.times {
                let missing: Vec<usize> = plan
                    .runs
                    .iter()
                    .filter(|r| !is_output_instant(t, &r.case.times))
                    .map(|r| r.index)
                    .collect();
                if missing.is_empty() || missing.len() == plan.runs.len() {
                    continue;
                }
                let shown: Vec<String> = missing.iter().take(8).map(usize::to_string).collect();
                let more = if missing.len() > 8 { ", ..." } else { "" };
                eprintln!(
                    "sphysics: warning: {}: [score] time {t} s is no output instant of {} of the {} runs (run {}{more}), whose score at it stays empty",
                    at("times", "[score]"),
                    missing.len(),
                    plan.runs.len(),
                    shown.join(", ")
                );
            }
        }
        if let Some(b) = plan.limits.baseline {
            if b < 1 || b > plan.runs.len() {
                bail!(
                    "{}: [limits] baseline expects a run number from 1 to {}, found {b}",
                    at("baseline", "[limits]"),
                    plan.runs.len()
                );
            }
        }
        Ok(plan)
    }

    /// Every combination of the varied values (the last key varies fastest), each deck parsed
    /// and checked as `sphysics case` checks it (the validation, the particle estimate and, for
    /// a run on the fast engine, that engine's options), so that a value no run could start
    /// from is refused before any run starts. `locs` holds the plan's `file:line` of each
    /// varied key, `engine_at` that of the plan's `engine`.
    fn combinations(
        &self,
        deck_text: &str,
        engine: &str,
        plan_name: &str,
        locs: &[String],
        engine_at: &str,
    ) -> anyhow::Result<Vec<RunSpec>> {
        let counts: Vec<usize> = self.vary.iter().map(|v| v.values.len()).collect();
        let total = counts
            .iter()
            .try_fold(1usize, |n, &c| n.checked_mul(c))
            .filter(|&n| n <= MAX_RUNS);
        let Some(total) = total else {
            let product: f64 = counts.iter().map(|&c| c as f64).product();
            let sizes: Vec<String> = counts.iter().map(usize::to_string).collect();
            bail!(
                "{plan_name}: [vary] expects at most {MAX_RUNS} runs, found {product:.3e} ({} values)",
                sizes.join(" x ")
            );
        };
        let mut runs = Vec::with_capacity(total);
        for k in 0..total {
            let mut rest = k;
            let mut pick = vec![0; self.vary.len()];
            for (j, v) in self.vary.iter().enumerate().rev() {
                pick[j] = rest % v.values.len();
                rest /= v.values.len();
            }
            let mut text = deck_text.to_string();
            let mut eng = engine.to_string();
            let mut values = Vec::new();
            for (v, &i) in self.vary.iter().zip(&pick) {
                let val = &v.values[i];
                values.push(val.clone());
                v.target.apply(val, &mut text, &mut eng);
            }
            let case = self
                .checked_deck(&text)
                .map_err(|e| self.run_error(k + 1, &values, locs, plan_name, e))?;
            if eng == "fast" {
                if let Err(e) = fast_check(&case) {
                    let at = (locs, engine_at);
                    return Err(self.fast_error(k + 1, &values, at, deck_text, &format!("{e:#}")));
                }
            }
            runs.push(RunSpec {
                index: k + 1,
                values,
                engine: eng,
                deck_text: text,
                case,
            });
        }
        Ok(runs)
    }

    /// A run's deck parsed, validated and estimated as `sphysics case` does it. An error is the
    /// base deck's line it concerns and the message, which names that file and line.
    fn checked_deck(&self, text: &str) -> Result<Case, (usize, String)> {
        let name = self.deck_path.display().to_string();
        let refused = |e: FormatError| (e.line, e.to_string());
        let (case, lines) = parse_deck_lines(&name, text).map_err(refused)?;
        crate::validate::deck(&case, &lines).map_err(refused)?;
        if let Some(n) = crate::estimate::particles(&case) {
            let line = lines.line("Spacing dx,dz").unwrap_or(0);
            let what = format!("{name}:{line}: \"Spacing dx,dz\"");
            let per =
                crate::estimate::GEN_BYTES_PER_PARTICLE + crate::estimate::RUN_BYTES_PER_PARTICLE;
            crate::estimate::check_fits(&what, n, per, None).map_err(|m| (line, m))?;
        }
        Ok(case)
    }

    /// The error of run `run`'s deck (`line`, `msg` as [`Plan::checked_deck`] gives them): at
    /// the plan's line of the key that varies that deck line (`plan.toml:4: [vary] "CFL
    /// number" = "0" (run 3): deck.txt:34: ...`), or, when no key varies it, at the plan with
    /// all the run's values.
    fn run_error(
        &self,
        run: usize,
        values: &[String],
        locs: &[String],
        plan_name: &str,
        (line, msg): (usize, String),
    ) -> anyhow::Error {
        let varies = |t: &Target| match t {
            Target::Answer(a) => a.line == line,
            Target::Answers(all) => all.iter().any(|a| a.line == line),
            Target::Engine => false,
        };
        match self.vary.iter().position(|v| line > 0 && varies(&v.target)) {
            Some(k) => anyhow::anyhow!(
                "{}: [vary] {:?} = {:?} (run {run}): {msg}",
                locs[k],
                self.vary[k].key,
                values[k]
            ),
            None => anyhow::anyhow!("{plan_name}: run {run} ({}): {msg}", self.describe(values)),
        }
    }

    /// The fast engine's refusal `msg` of run `run`, at the plan's line of what asks for it: the
    /// varied answer whose value alone, on the base deck `deck_text`, is refused (`plan.toml:4:
    /// [vary] "viscosity" = "3" (run 2): INDAT line 4: ...`), else the varied `engine` key, else
    /// the plan's `engine` line with the run's values. `at` holds the plan's `file:line` of each
    /// varied key and of `engine`.
    fn fast_error(
        &self,
        run: usize,
        values: &[String],
        (locs, engine_at): (&[String], &str),
        deck_text: &str,
        msg: &str,
    ) -> anyhow::Error {
        let name = self.deck_path.display().to_string();
        let refused = |text: &str| {
            parse_deck_lines(&name, text).is_ok_and(|(case, _)| fast_check(&case).is_err())
        };
        let alone = |k: usize| {
            let (mut text, mut eng) = (deck_text.to_string(), String::new());
            self.vary[k].target.apply(&values[k], &mut text, &mut eng);
            refused(&text)
        };
        let answer = (0..self.vary.len())
            .filter(|&k| self.vary[k].target != Target::Engine)
            .find(|&k| alone(k))
            .filter(|_| !refused(deck_text));
        let engine = self.vary.iter().position(|v| v.target == Target::Engine);
        match answer.or(engine) {
            Some(k) => anyhow::anyhow!(
                "{}: [vary] {:?} = {:?} (run {run}): {msg}",
                locs[k],
                self.vary[k].key,
                values[k]
            ),
            None if values.is_empty() => {
                anyhow::anyhow!("{engine_at}: engine = \"fast\" (run {run}): {msg}")
            }
            None => anyhow::anyhow!(
                "{engine_at}: engine = \"fast\" (run {run}: {}): {msg}",
                self.describe(values)
            ),
        }
    }

    /// `kernel=3, CFL number=0.2`.
    pub fn describe(&self, values: &[String]) -> String {
        self.vary
            .iter()
            .zip(values)
            .map(|(v, x)| format!("{}={}", v.key, x))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn answers() -> Vec<Answer> {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/inputs/dambreak_tiny.txt"
        ))
        .unwrap();
        parse_deck_answers("tiny", &text).unwrap().1
    }

    #[test]
    fn names_resolve_to_deck_lines() {
        let a = answers();
        assert_eq!(resolve("kernel", &a).unwrap().line, 2);
        assert_eq!(resolve("dx, dz", &a).unwrap().line, 17);
        assert_eq!(resolve("Spacing dx,dz", &a).unwrap().values, 2);
        assert_eq!(resolve("CFL number", &a).unwrap().line, 34);
        assert_eq!(resolve("coefficient", &a).unwrap().line, 35);
        assert_eq!(resolve("alpha", &a).unwrap().line, 7);
        assert_eq!(resolve("line 34", &a).unwrap().label, "CFL number");
        assert_eq!(resolve("line 35", &a).unwrap().line, 35);
        assert_eq!(resolve("XXmin, XXmax[1]", &a).unwrap().line, 27);
        assert!(resolve("XXmin, XXmax[2]", &a).is_err());
        assert!(resolve("no such answer", &a).is_err());
    }

    #[test]
    fn replacing_keeps_the_comment() {
        let a = answers();
        let text = "0.01,0.01           particle spacing\n";
        let sp = Answer {
            line: 1,
            ..resolve("dx, dz", &a).unwrap()
        };
        assert_eq!(
            replace_answer(text, &sp, "0.005,0.005"),
            "0.005,0.005           particle spacing\n"
        );
        assert_eq!(
            replace_answer("0.2\n", &Answer { values: 1, ..sp }, "2.5"),
            "2.5\n"
        );
        // a repeat on the base deck's line gives both values: the comment stays whole (its
        // first word was taken for dz)
        assert_eq!(
            replace_answer("2*0.01  particle spacing\n", &sp, "0.005,0.005"),
            "0.005,0.005  particle spacing\n"
        );
    }

    #[test]
    fn a_repeat_in_a_varied_value_counts_its_values() {
        let a = answers();
        let sp = resolve("dx, dz", &a).unwrap();
        // the deck reads 2*0.01 as dx = dz = 0.01; the plan refused it as one value
        check_count("plan.toml:3", "dx, dz", &sp, "2*0.01").unwrap();
        assert!(check_count("plan.toml:3", "dx, dz", &sp, "0.01").is_err());
    }

    #[test]
    fn read_as_takes_the_values_each_answer_reads() {
        // a line of two values: the READ leaves the rest of the line unread
        let two = |s: &str| read_as(s, &[2]);
        assert_eq!(two("0.01 0.01 (1 cm)"), two("2*0.01"));
        assert_eq!(two("3*0.01"), two("0.01,1e-2"));
        assert_ne!(two("0.01 0.02"), two("0.01 0.01"));
        assert_ne!(two("0.01"), two("0.01 0.01"));
        // answers joined by JOINT, each with its own count
        assert_eq!(
            read_as("5 cubic + 0.1 0.2", &[1, 1]),
            read_as("5 + 0.1", &[1, 1])
        );
        assert_ne!(read_as("5 + 0.1 0.2", &[1, 2]), read_as("5 + 0.1", &[1, 2]));
        // no count (the engine): every value
        assert_ne!(read_as("fast x", &[]), read_as("fast", &[]));
    }

    #[test]
    fn answers_joined_by_plus_vary_together() {
        let inputs = concat!(env!("CARGO_MANIFEST_DIR"), "/inputs");
        let d = std::env::temp_dir().join(format!("sphysics-plan-joint-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        std::fs::copy(format!("{inputs}/dambreak_tiny.txt"), d.join("tiny.txt")).unwrap();
        let plan = d.join("plan.toml");
        let head = "deck = \"tiny.txt\"\n[vary]\nkernel = [3, 6]\n";
        std::fs::write(
            &plan,
            format!(
                "{head}\"dx, dz + CFL number\" = [[\"0.02,0.02\", 0.1], [\"0.01,0.01\", 0.3]]\n"
            ),
        )
        .unwrap();
        let p = Plan::load(&plan).unwrap();
        // 2 kernels x 2 joint values, not 2 x 2 x 2
        assert_eq!(p.runs.len(), 4);
        let r = &p.runs[1];
        assert_eq!(r.values, ["3", "0.01,0.01 + 0.3"]);
        let line = |k: usize, n: usize| p.runs[k].deck_text.lines().nth(n - 1).unwrap().to_string();
        assert!(line(1, 17).starts_with("0.01,0.01 "), "{}", line(1, 17));
        assert_eq!(r.case.cfl_number, 0.3);
        assert!(line(2, 17).starts_with("0.02,0.02 "), "{}", line(2, 17));
        assert_eq!(p.runs[2].case.cfl_number, 0.1);
        // a value that is not a list of one answer per name
        std::fs::write(
            &plan,
            format!("{head}\"dx, dz + CFL number\" = [\"0.02,0.02\"]\n"),
        )
        .unwrap();
        let e = format!("{:#}", Plan::load(&plan).unwrap_err());
        assert!(
            e.contains("plan.toml:4:") && e.contains("lists of 2"),
            "{e}"
        );
        std::fs::remove_dir_all(&d).unwrap();
    }
}
