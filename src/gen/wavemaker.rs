//! Wavemakers (`wavemaker`): piston, piston-flap and piston with a
//! prescribed motion file.

use super::output::{FreqRec, WavemakerRec};
use super::state::{nint, r4, Consts, State};
use legacy_format::deck::{PaddleType, Wavemaker};
use std::path::{Path, PathBuf};

/// Where a paddle motion file named in the deck is looked for: the deck's folder, then the
/// current directory.
pub(crate) fn find_side_input(deck_dir: &Path, name: &str) -> Vec<PathBuf> {
    let mut v = vec![deck_dir.join(name)];
    let cur = PathBuf::from(name);
    if v[0] != cur {
        v.push(cur);
    }
    v
}

/// The x position (second value) of the first record of a paddle motion file
/// (`time, x, u`, read list-directed as REAL(4)).
pub(crate) fn paddle_start_x(deck_dir: &Path, name: &str) -> anyhow::Result<f32> {
    let candidates = find_side_input(deck_dir, name);
    let mut last_err = None;
    for path in &candidates {
        match legacy_format::read_text(path) {
            // a file that is there but not text is this file's error, not a missing file's
            Err(e) if e.kind() == std::io::ErrorKind::InvalidData => anyhow::bail!(
                "{}: the paddle motion file `{name}` named in the deck: {e}",
                path.display()
            ),
            Ok(text) => {
                let shown = path.display().to_string();
                let mut r = legacy_format::listread::ListReader::new(shown, &text);
                let v = r
                    .reals::<f32>(
                        3,
                        "paddle motion record `time, x-position, u-velocity` (3 reals)",
                    )
                    .map_err(anyhow::Error::from)?;
                return Ok(v[1]);
            }
            Err(e) => last_err = Some((path.clone(), e)),
        }
    }
    let (_, e) = last_err.expect("at least one candidate path");
    let also: Vec<String> = candidates[1..]
        .iter()
        .map(|c| c.display().to_string())
        .collect();
    let also = if also.is_empty() {
        String::new()
    } else {
        format!(" (also looked for {})", also.join(", "))
    };
    anyhow::bail!(
        "{}: cannot read the paddle motion file `{name}` named in the deck: {e}{also}",
        candidates[0].display()
    )
}

impl State {
    /// Paddle x of a piston-flap at height `z` (f64 arithmetic, the Fortran formula).
    pub fn flap_x(&self, z: f64) -> f64 {
        self.x_paddle_centre as f64
            + (0.5f64
                * (1.0
                    + (z - self.paddle_swl as f64) / (self.flap_length + self.paddle_swl) as f64))
                * self.stroke as f64
    }

    pub fn wavemaker(&mut self, c: &Consts, w: &Wavemaker, deck_dir: &Path) -> anyhow::Result<()> {
        let file_name;
        match &w.paddle {
            PaddleType::Piston => {
                self.i_paddle_type = 1;
                self.paddle_swl = 0.0;
                self.flap_length = 0.0;
                file_name = "noPaddleFileName".to_string();
            }
            PaddleType::PistonFlap {
                paddle_swl,
                flap_length,
            } => {
                self.i_paddle_type = 2;
                self.paddle_swl = *paddle_swl;
                self.flap_length = *flap_length;
                file_name = "noPaddleFileName".to_string();
            }
            PaddleType::File {
                file_name: f,
                paddle_swl,
            } => {
                self.i_paddle_type = 3;
                let name: String = f.chars().take(40).collect();
                self.x_paddle_start_3 = paddle_start_x(deck_dir, name.trim_end())?;
                self.paddle_swl = *paddle_swl;
                self.flap_length = 0.0;
                file_name = name;
            }
        }
        self.x_paddle_centre = w.x_paddle_centre;
        let nfreq = w.frequencies.len();
        if self.a_wavemaker.len() < nfreq {
            self.a_wavemaker.resize(nfreq, 0.0);
        }
        for (n, f) in w.frequencies.iter().enumerate() {
            if self.i_paddle_type == 1 {
                self.a_wavemaker[n] = f.amplitude_or_stroke;
                self.stroke = 2.0 * f.amplitude_or_stroke;
            } else {
                self.stroke = f.amplitude_or_stroke;
            }
        }
        let (zz_min, zz_max) = (w.zz_min, w.zz_max);
        let l_end = nint(zz_max / c.dz);
        let l_ini = nint(zz_min / c.dz);
        let nwavemaker_ini = self.nn() + 1;
        let x_paddle_start = 0.5 * self.stroke;
        let paddle_x = |s: &State, z: f64| -> f64 {
            match s.i_paddle_type {
                2 => s.flap_x(z),
                3 => s.x_paddle_start_3 as f64,
                _ => s.x_paddle_centre as f64,
            }
        };
        if c.ibc == 2 {
            // The Fortran computes the paddle x only when k*dz > ZZmin and reuses it for the
            // staggered point; on the first row (k*dz == ZZmin) that local is uninitialised.
            // gfortran -O3 builds hold 0 there (the staggered point lands at x = 0.5*dx; other
            // builds crash in position_check), so 0 is used until the first full point.
            let mut xx = 0.0f64;
            for k in l_ini..=l_end {
                let z = k as f64 * c.dz;
                if z > zz_min {
                    xx = paddle_x(self, z);
                    self.put(xx, z);
                }
                let zh = (r4(k) + 0.5) as f64 * c.dz;
                if zh <= zz_max {
                    self.put(xx + 0.5 * c.dx, zh);
                }
            }
        } else if c.ibc == 1 {
            for k in l_ini..=l_end {
                let z = k as f64 * c.dz;
                let xx = paddle_x(self, z);
                let nn = self.put(xx, z);
                self.ptr_backward(nn, k == l_ini, k == l_end);
            }
        }
        let nwavemaker_end = self.nn();
        self.logln(format!(
            "  wavemaker (paddle type {}): particles {nwavemaker_ini}..{nwavemaker_end}",
            self.i_paddle_type
        ));
        let freqs = w
            .frequencies
            .iter()
            .enumerate()
            .map(|(n, f)| FreqRec {
                a: self.a_wavemaker[n],
                period: f.period,
                phase: f.phase,
                tw_initial: f.tw_initial,
            })
            .collect();
        self.wavemaker_recs.push(WavemakerRec {
            i_paddle_type: self.i_paddle_type,
            nwavemaker_ini,
            nwavemaker_end,
            x_paddle_centre: self.x_paddle_centre,
            x_paddle_start,
            paddle_swl: self.paddle_swl,
            flap_length: self.flap_length,
            stroke: self.stroke,
            t_wavemaker: w.t_wavemaker,
            file_name,
            freqs,
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paddle_file_first_record_with_tabs() {
        let d = std::env::temp_dir().join(format!("sphysics-gen-paddle-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(
            d.join("p.dat"),
            "0.00\t0.1293650\t-0.030650\n0.05\t0.12\t0.0\n",
        )
        .unwrap();
        assert_eq!(paddle_start_x(&d, "p.dat").unwrap(), 0.129365f32);
        let e = paddle_start_x(&d, "missing.dat").unwrap_err().to_string();
        assert!(e.contains("missing.dat"), "{e}");
        std::fs::write(d.join("bad.dat"), "0.0 x 1\n").unwrap();
        let e = format!("{:#}", paddle_start_x(&d, "bad.dat").unwrap_err());
        assert!(e.contains("bad.dat") && e.contains(":1:"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
