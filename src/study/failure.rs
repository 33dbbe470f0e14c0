//! How a run failed: the solver's one-line stop message read back into a typed failure, and
//! the checks the study makes on a run's own files afterwards (time step, density, particles
//! that left the tank). Each failure carries the simulated time, step and particle where known.

use super::plan::Limits;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The class of a failure, as written in `results.csv` (`failure` column).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// a position, velocity or density became NaN or infinite
    NonFinite,
    /// the time step fell below `dt_fraction` of its first value, or stopped advancing time
    DtCollapsed,
    /// particles left the tank (more than `max_lost` of the fluid particles)
    LeftDomain,
    /// a density left the band `density_band` × rho0
    DensityBand,
    /// cut by the wall-time limit
    CutMaxWall,
    /// the binary refused the run's options (an engine it does not have)
    Refused,
    /// any other error (generator, MLS filter, I/O)
    Error,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::NonFinite => "non_finite",
            Kind::DtCollapsed => "dt_collapsed",
            Kind::LeftDomain => "left_domain",
            Kind::DensityBand => "density_band",
            Kind::CutMaxWall => "cut_max_wall",
            Kind::Refused => "refused",
            Kind::Error => "error",
        }
    }

    pub fn from_name(s: &str) -> Option<Kind> {
        [
            Kind::NonFinite,
            Kind::DtCollapsed,
            Kind::LeftDomain,
            Kind::DensityBand,
            Kind::CutMaxWall,
            Kind::Refused,
            Kind::Error,
        ]
        .into_iter()
        .find(|k| k.name() == s)
    }
}

/// Where a run failed, as far as it is known; a run's record keeps it as `fail_time`,
/// `fail_step` and `fail_particle` (an unknown one left out).
#[derive(Serialize, Deserialize, Debug, Clone, Copy, Default, PartialEq)]
pub struct Place {
    /// simulated time (s)
    #[serde(rename = "fail_time")]
    pub time: Option<f64>,
    #[serde(rename = "fail_step")]
    pub step: Option<u64>,
    /// 1-based, as in the solver's messages
    #[serde(rename = "fail_particle")]
    pub particle: Option<u64>,
}

impl Place {
    /// `at t = T s, step N, particle P` (what is unknown is left out; the time is always
    /// named, `?` when unknown).
    pub fn describe(&self) -> String {
        let mut s = match self.time {
            Some(t) => format!("at t = {} s", t as f32),
            None => "at t = ? s".to_string(),
        };
        if let Some(n) = self.step {
            s.push_str(&format!(", step {n}"));
        }
        if let Some(p) = self.particle {
            s.push_str(&format!(", particle {p}"));
        }
        s
    }
}

/// A classified failure.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub kind: Kind,
    pub at: Place,
    pub cause: String,
}

/// The number after `word` in `s` (`"itime 322690"` → 322690).
fn number_after(s: &str, word: &str) -> Option<f64> {
    let at = s.find(word)? + word.len();
    let t: String = s[at..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'))
        .collect();
    t.trim_end_matches(['.', '-', '+', 'e', 'E']).parse().ok()
}

/// Reads a failed run's message (`sphysics: run stopped at time T (itime N): cause`).
pub fn classify(message: &str) -> Failure {
    let msg = message.trim();
    let msg = msg.strip_prefix("sphysics:").unwrap_or(msg).trim();
    let (time, step, cause) = match msg.strip_prefix("run stopped at time ") {
        Some(rest) => {
            let time = number_after(rest, "");
            let step = number_after(rest, "(itime").map(|n| n as u64);
            let cause = rest.split_once("): ").map(|(_, c)| c).unwrap_or(rest);
            (time, step, cause.to_string())
        }
        None => (None, None, msg.to_string()),
    };
    let particle = number_after(&cause, "particle ").map(|n| n as u64);
    let lower = cause.to_ascii_lowercase();
    let kind = if lower.contains("non-finite") || lower.contains("runaway position") {
        Kind::NonFinite
    } else if lower.starts_with("divide:") {
        if lower.contains("nan") || lower.contains("inf") {
            Kind::NonFinite
        } else {
            Kind::LeftDomain
        }
    } else if lower.contains("no longer advances time") {
        Kind::DtCollapsed
    } else if lower.contains("left the container") {
        Kind::LeftDomain
    } else if lower.contains("unexpected argument") && lower.contains("engine") {
        Kind::Refused
    } else {
        Kind::Error
    };
    Failure {
        kind,
        at: Place {
            time,
            step,
            particle,
        },
        cause,
    }
}

/// The first DT line whose new time step is below `fraction` of `dt0`. The line is read in
/// f64 (not with `legacy_format::runfiles::dt_rows`, which gives the f32 values) so that the
/// time recorded in `results.csv` is the decimal DT shows (0.04, not 0.03999999910593033).
pub fn dt_collapse(dir: &Path, dt0: f64, fraction: f64) -> Option<Failure> {
    let text = std::fs::read_to_string(dir.join("DT")).ok()?;
    let steps = output_steps(dir);
    for (k, l) in text.lines().skip(1).enumerate() {
        let v: Vec<f64> = l
            .split_whitespace()
            .filter_map(|t| t.parse().ok())
            .collect();
        if v.len() == 4 && v[3] < fraction * dt0 {
            return Some(Failure {
                kind: Kind::DtCollapsed,
                at: Place {
                    time: Some(v[0]),
                    step: steps.get(k).copied(),
                    particle: None,
                },
                cause: format!(
                    "the time step fell to {:e} s, below {fraction} of its first value {dt0:e} s",
                    v[3]
                ),
            });
        }
    }
    None
}

/// The step of each output record, from the solver's log: `poute` writes one DT line per
/// output and logs `In poute_2D, itime = N` with it, so the k-th DT line is step `steps[k]`.
fn output_steps(dir: &Path) -> Vec<u64> {
    let Ok(text) = std::fs::read_to_string(dir.join("sph.out")) else {
        return Vec::new();
    };
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("In poute_2D, itime ="))
        .filter_map(|n| n.trim().parse().ok())
        .collect()
}

/// Particles that left the tank, from the solver's log (`Particle out of limits: ...`).
pub fn lost_particles(dir: &Path, fluid: u64, max_lost: f64) -> Option<Failure> {
    let text = std::fs::read_to_string(dir.join("sph.out")).ok()?;
    let mut count = 0u64;
    let mut first: Option<(u64, String)> = None;
    let mut first_time = None;
    for l in text.lines() {
        if let Some(rest) = l.trim().strip_prefix("Particle out of limits:") {
            count += 1;
            if first.is_none() {
                let n = number_after(rest, "").map(|n| n as u64).unwrap_or(0);
                let x = number_after(rest, "X position:");
                let z = number_after(rest, "Z-position:");
                let at = match (x, z) {
                    (Some(x), Some(z)) => format!(" at x {x} m, z {z} m"),
                    _ => String::new(),
                };
                first = Some((n, at));
            }
        } else if first.is_some() && first_time.is_none() && l.trim().starts_with("Number") {
            first_time = number_after(l, "time");
        }
    }
    let (n, at) = first?;
    if (count as f64) <= max_lost * fluid as f64 {
        return None;
    }
    Some(Failure {
        kind: Kind::LeftDomain,
        at: Place {
            time: first_time,
            step: None,
            particle: Some(n),
        },
        cause: format!(
            "{count} particles left the tank (more than {max_lost} of the {fluid} fluid particles); the first, particle {n}, left{at}"
        ),
    })
}

/// The first PART file (in order) with a density outside the band (a NaN or infinite density,
/// as gfortran writes them, is outside it); `out`, `trec_ini` give the times of the PART files.
pub fn density_out_of_band(
    dir: &Path,
    np: usize,
    limits: &Limits,
    out: f64,
    trec_ini: f64,
) -> Option<Failure> {
    const RHO0: f64 = 1000.0;
    let (lo, hi) = (limits.density_band[0] * RHO0, limits.density_band[1] * RHO0);
    // poute logs PART_n's step as the n-th `In poute_2D, itime = N` line
    let steps = output_steps(dir);
    for n in 1.. {
        let name = format!("PART_{n:04}");
        let Ok(text) = std::fs::read_to_string(dir.join(&name)) else {
            break;
        };
        let Ok(recs) = legacy_format::part::parse_output::<f64>(&name, &text, np) else {
            break;
        };
        if let Some((i, r)) = recs
            .iter()
            .enumerate()
            .find(|(_, r)| !((r.rho as f64) >= lo && (r.rho as f64) <= hi))
        {
            return Some(Failure {
                kind: Kind::DensityBand,
                at: Place {
                    time: Some(trec_ini + n as f64 * out),
                    step: steps.get(n - 1).copied(),
                    particle: Some(i as u64 + 1),
                },
                cause: format!(
                    "particle {} has density {} kg/m3 in {name}, outside {lo}..{hi}",
                    i + 1,
                    r.rho
                ),
            });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solver_messages_are_classified() {
        let f = classify("sphysics: run stopped at time 1.2e-1 (itime 322690): particle 12 has a non-finite position (x 0.1, z inf): check_limits cannot grow the cell grid to it (ncz = -2147483647 at itime 322690); the run went unstable");
        assert_eq!(f.kind, Kind::NonFinite);
        assert_eq!(f.at.time, Some(0.12));
        assert_eq!(f.at.step, Some(322690));
        assert_eq!(f.at.particle, Some(12));
        let f = classify("run stopped at time 3e-2 (itime 40): particle 7 became non-finite (x NaN, z 0.1, u 0, w 0, rho NaN): the run went unstable");
        assert_eq!((f.kind, f.at.particle), (Kind::NonFinite, Some(7)));
        let f = classify("run stopped at time 1e0 (itime 4): the time step dt = 0e0 no longer advances time (1e0 -> 1e0)");
        assert_eq!(f.kind, Kind::DtCollapsed);
        let f = classify("run stopped at time 1e0 (itime 4): 120 particles left the container in one step (100 or more stop the run)");
        assert_eq!(f.kind, Kind::LeftDomain);
        let f = classify("sphysics: unexpected argument '--engine' found; usage: sphysics case");
        assert_eq!(f.kind, Kind::Refused);
        assert_eq!(classify("x.txt:3: bad").kind, Kind::Error);
        for k in [Kind::NonFinite, Kind::CutMaxWall, Kind::Error] {
            assert_eq!(Kind::from_name(k.name()), Some(k));
        }
    }

    #[test]
    fn a_collapsed_time_step_names_its_step() {
        let d = std::env::temp_dir().join(format!("sphysics-dt-collapse-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let dt = " time dt1 dt2 dt_new\n   2.0E-02   3.2E-02   8.4E-04   1.7E-04\n   4.0E-02   4.6E-02   8.5E-06   1.7E-09\n";
        std::fs::write(d.join("DT"), dt).unwrap();
        let log = " In step:   time =    0.00000000      itime =            0\n In poute_2D, itime =          121\n\n In poute_2D, itime =          239\n";
        std::fs::write(d.join("sph.out"), log).unwrap();
        let f = dt_collapse(&d, 1e-4, 1e-3).expect("dt fell below 1e-7 s");
        assert_eq!(
            (f.kind, f.at.time, f.at.step),
            (Kind::DtCollapsed, Some(0.04), Some(239))
        );
        std::fs::remove_file(d.join("sph.out")).unwrap();
        assert_eq!(dt_collapse(&d, 1e-4, 1e-3).unwrap().at.step, None);
        assert!(dt_collapse(&d, 1e-4, 1e-6).is_none());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_density_out_of_band_names_its_part_file_and_step() {
        use legacy_format::part::{to_text, PartRecord};
        let d = std::env::temp_dir().join(format!("sphysics-density-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let rec = |rho: f32| PartRecord::<f64> {
            x: 0.1,
            z: 0.1,
            u: 0.0,
            w: 0.0,
            rho,
            p: 0.0,
            m: 0.01,
        };
        std::fs::write(d.join("PART_0001"), to_text(&[rec(1000.0), rec(1010.0)])).unwrap();
        std::fs::write(d.join("PART_0002"), to_text(&[rec(1000.0), rec(420.0)])).unwrap();
        let log = " PART_0001\n In poute_2D, itime =          231\n PART_0002\n In poute_2D, itime =          580\n In poute_2D, itime =          600\n";
        std::fs::write(d.join("sph.out"), log).unwrap();
        let f = density_out_of_band(&d, 2, &Limits::default(), 0.05, 0.0).expect("420 < 500");
        assert_eq!(
            (f.kind, f.at.time, f.at.step, f.at.particle),
            (Kind::DensityBand, Some(0.1), Some(580), Some(2))
        );
        std::fs::remove_dir_all(&d).unwrap();
    }
}
