//! Kernel 6, the quintic spline (M6), end to end: `sphysics case` on the tiny dam break with
//! kernel answer 6 runs to its end, every PART file holds finite numbers, and the particle
//! masses (the last PART column) are those of the start, particle by particle.

use std::path::{Path, PathBuf};

mod common;
use common::{sphysics_ok, tiny_deck, TempDir};

/// The 7 fixed-width (16-character) columns of each line of a PART file.
fn part_rows(p: &Path) -> Vec<[f64; 7]> {
    let t = std::fs::read_to_string(p).unwrap();
    t.lines()
        .enumerate()
        .map(|(k, l)| {
            let mut v = [0.0; 7];
            for (c, x) in v.iter_mut().enumerate() {
                *x = l
                    .get(c * 16..c * 16 + 16)
                    .and_then(|s| s.trim().parse().ok())
                    .unwrap_or_else(|| panic!("{}:{}: column {c}: {l}", p.display(), k + 1));
            }
            v
        })
        .collect()
}

#[test]
fn quintic_dambreak_tiny_runs_to_its_end() {
    let mut lines: Vec<String> = tiny_deck().lines().map(String::from).collect();
    assert!(lines[1].starts_with('5'), "line 2 is no longer the kernel");
    lines[1] = "6                   smoothing kernel: 6 selects the quintic spline".into();
    let dir = TempDir::new("quintic");
    std::fs::write(dir.join("tiny6.txt"), lines.join("\n") + "\n").unwrap();

    sphysics_ok(&dir, ["case", "tiny6.txt"]);

    // the kernel's constants are in sph.out
    let sph = std::fs::read_to_string(dir.join("sph.out")).unwrap();
    assert!(
        sph.contains("quintic spline"),
        "no quintic constants in sph.out"
    );

    // 0.02 s written every 0.005 s: PART_0001 .. PART_0003, then EPART at tmax (README: tmax/out - 1)
    let parts: Vec<PathBuf> = (1..=9)
        .map(|n| dir.join(format!("PART_{n:04}")))
        .filter(|p| p.is_file())
        .collect();
    assert!(parts.len() >= 3, "only {} PART files", parts.len());
    assert!(dir.join("EPART").is_file(), "no EPART");
    let first = part_rows(&parts[0]);
    assert!(first.len() > 100, "{} particles", first.len());
    for p in &parts {
        let rows = part_rows(p);
        assert_eq!(rows.len(), first.len(), "{}: particle count", p.display());
        for (k, (r, r0)) in rows.iter().zip(&first).enumerate() {
            let at = format!("{}:{}", p.display(), k + 1);
            assert!(r.iter().all(|x| x.is_finite()), "{at}: {r:?}");
            // WCSPH keeps the density within a few per cent of rho0 = 1000 on this deck
            assert!((900.0..1100.0).contains(&r[4]), "{at}: density {}", r[4]);
            // mass is carried unchanged by every particle
            assert_eq!(r[6], r0[6], "{at}: mass");
        }
    }
}
