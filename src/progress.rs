//! The progress line on stderr: simulated time / tmax, steps per second, ETA. A bar when stderr
//! is a terminal, plain periodic lines when it is not. It never touches an output file, and
//! stdout keeps SPHYSICS_2D's own log lines.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Reports the progress of a run on stderr.
pub struct Progress {
    tmax: f64,
    t0: f64,
    start: Instant,
    last: Option<Instant>,
    steps0: u64,
    tty: bool,
    every: Duration,
    enabled: bool,
}

impl Progress {
    /// `t0` is the simulated time the run starts from (0, or a restart time).
    pub fn new(t0: f64, tmax: f64) -> Self {
        let tty = std::io::stderr().is_terminal();
        let quiet = std::env::var_os("SPHYSICS_NO_PROGRESS").is_some();
        Progress {
            tmax,
            t0,
            start: Instant::now(),
            last: None,
            steps0: 0,
            tty,
            every: if tty {
                Duration::from_millis(200)
            } else {
                Duration::from_secs(10)
            },
            enabled: !quiet,
        }
    }

    /// A progress that prints nothing (tests, benchmarks).
    pub fn silent() -> Self {
        let mut p = Progress::new(0.0, 1.0);
        p.enabled = false;
        p
    }

    /// Called after each step with the step count and simulated time reached.
    pub fn update(&mut self, itime: u64, time: f64) {
        if !self.enabled {
            return;
        }
        let now = Instant::now();
        if self.last.is_none() {
            self.steps0 = itime.saturating_sub(1);
            self.last = Some(now);
            return;
        }
        if now.duration_since(self.last.unwrap()) < self.every {
            return;
        }
        self.last = Some(now);
        show_line(self.tty, &self.line(itime, time, now));
    }

    /// Ends the line (terminal) after the last step.
    pub fn finish(&mut self, itime: u64, time: f64) {
        if !self.enabled {
            return;
        }
        let line = self.line(itime, time, Instant::now());
        let mut e = std::io::stderr().lock();
        if self.tty {
            let _ = writeln!(e, "\r{line}\x1b[K");
        } else {
            let _ = writeln!(e, "{line}");
        }
    }

    fn line(&self, itime: u64, time: f64, now: Instant) -> String {
        let el = now.duration_since(self.start).as_secs_f64().max(1e-9);
        // no step run yet (a resume or restart at or past tmax runs none): no rate, and the
        // run is as far as it goes
        let steps = if self.last.is_some() {
            itime.saturating_sub(self.steps0)
        } else {
            0
        };
        let sps = steps as f64 / el;
        let frac = if self.tmax > self.t0 {
            ((time - self.t0) / (self.tmax - self.t0)).clamp(0.0, 1.0)
        } else {
            1.0
        };
        let eta = if frac > 0.0 {
            el * (1.0 - frac) / frac
        } else {
            f64::NAN
        };
        let eta = if eta.is_finite() {
            format_secs(eta)
        } else {
            "--".to_string()
        };
        let head = format!(
            "t = {:.4} / {:.4} s  step {}  {:.0} steps/s  ETA {}",
            time, self.tmax, itime, sps, eta
        );
        if self.tty {
            let w = 24;
            let n = (frac * w as f64).round() as usize;
            format!(
                "[{}{}] {:5.1}%  {}",
                "#".repeat(n),
                " ".repeat(w - n),
                frac * 100.0,
                head
            )
        } else {
            format!("sphysics: {:5.1}%  {}", frac * 100.0, head)
        }
    }
}

/// Writes a progress line on stderr: on a terminal over the current one (`\r`, the line, then
/// erase to the end of the line), else as a line of its own.
pub fn show_line(tty: bool, line: &str) {
    let mut e = std::io::stderr().lock();
    if tty {
        let _ = write!(e, "\r{line}\x1b[K");
    } else {
        let _ = writeln!(e, "{line}");
    }
    let _ = e.flush();
}

/// `5s`, `2m05s`, `2h02m`.
pub fn format_secs(s: f64) -> String {
    let s = s.round() as u64;
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn secs() {
        assert_eq!(format_secs(5.2), "5s");
        assert_eq!(format_secs(125.0), "2m05s");
        assert_eq!(format_secs(7322.0), "2h02m");
    }

    #[test]
    fn plain_line_has_time_rate_and_eta() {
        let mut p = Progress::new(0.0, 2.0);
        p.tty = false;
        let l = p.line(10, 1.0, p.start + Duration::from_secs(10));
        assert!(l.contains("50.0%"), "{l}");
        assert!(l.contains("t = 1.0000 / 2.0000 s"), "{l}");
        assert!(l.contains("ETA 10s"), "{l}");
    }

    #[test]
    fn a_run_that_starts_past_tmax_is_done_at_no_rate() {
        // --resume from a checkpoint at step 473, t = 0.0803, with tmax lowered to 0.05: it said
        // 0.0% and 1351428571 steps/s
        let mut p = Progress::new(0.0803, 0.05);
        p.tty = false;
        let l = p.line(473, 0.0803, p.start + Duration::from_nanos(350));
        assert!(l.starts_with("sphysics: 100.0%"), "{l}");
        assert!(l.contains("step 473  0 steps/s"), "{l}");
    }
}
