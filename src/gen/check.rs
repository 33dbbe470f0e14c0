//! `position_check`: warns about particles closer than 0.1·dx and 0.1·dz to each other.
//! Warnings only; the Fortran's cell-capacity stops are not limits here. Its stop on a
//! particle outside its checking grid is kept ([`off_check_grid`]): the Fortran writes no
//! IPART for such a deck.

use super::state::State;
use std::collections::HashMap;

/// Pairs (i, j), i < j, 1-based, with |xi-xj| < 0.1·dx and |zi-zj| < 0.1·dz.
pub(crate) fn close_pairs(st: &State, dx: f64, dz: f64) -> Vec<(i32, i32)> {
    let tx = (0.10f32 as f64 * dx) as f32;
    let tz = (0.10f32 as f64 * dz) as f32;
    let (cx, cz) = (dx.max(1e-300), dz.max(1e-300));
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for i in 0..st.xp.len() {
        let key = (
            (st.xp[i] / cx).floor() as i64,
            (st.zp[i] / cz).floor() as i64,
        );
        grid.entry(key).or_default().push(i);
    }
    let mut out = Vec::new();
    for i in 0..st.xp.len() {
        let (kx, kz) = (
            (st.xp[i] / cx).floor() as i64,
            (st.zp[i] / cz).floor() as i64,
        );
        for ox in -1..=1 {
            for oz in -1..=1 {
                if let Some(v) = grid.get(&(kx + ox, kz + oz)) {
                    for &j in v {
                        if j <= i {
                            continue;
                        }
                        let ddx = ((st.xp[i] - st.xp[j]) as f32).abs();
                        let ddz = ((st.zp[i] - st.zp[j]) as f32).abs();
                        if ddx < tx && ddz < tz {
                            out.push((i as i32 + 1, j as i32 + 1));
                        }
                    }
                }
            }
        }
    }
    out.sort_unstable();
    out
}

/// `divide_dr_check` (called by `position_check`) puts each particle, in index order, in a
/// cell of the checking grid: cells 2h wide from x = z = -4h, `ncx` columns up to `vlx`, the
/// linear cell number `icell + (kcell - 1)·ncx` (single precision, `int` truncating toward
/// 0). A number below 1, a particle far below (z <= -6h) or left of the container, stops the
/// Fortran ("ii.lt.1") before IPART is written. Returns the first such particle (1-based).
pub(crate) fn off_check_grid(st: &State, h: f32, vlx: f32) -> Option<usize> {
    let one_over_2h = 1.0f32 / (2.0 * h);
    let xgc_min = 0.0f32 - 4.0 * h;
    let zgc_min = xgc_min;
    let ncx = ((vlx - xgc_min) * one_over_2h) as i64 + 1;
    (0..st.xp.len()).find_map(|k| {
        let dxp = (st.xp[k] - xgc_min as f64) as f32;
        let dzp = (st.zp[k] - zgc_min as f64) as f32;
        let icell = (dxp * one_over_2h) as i64 + 1;
        let kcell = (dzp * one_over_2h) as i64 + 1;
        (icell + (kcell - 1) * ncx < 1).then_some(k + 1)
    })
}

impl State {
    pub fn position_check(&mut self, dx: f64, dz: f64) {
        let pairs = close_pairs(self, dx, dz);
        if pairs.is_empty() {
            self.logln("position check: no two particles closer than 0.1 dx");
            return;
        }
        self.logln(format!(
            "position check: WARNING: {} pairs of particles closer than 0.1 dx, 0.1 dz",
            pairs.len()
        ));
        for &(i, j) in pairs.iter().take(10) {
            let (a, b) = ((i - 1) as usize, (j - 1) as usize);
            self.logln(format!(
                "  particles {i} ({}, {}) and {j} ({}, {})",
                self.xp[a], self.zp[a], self.xp[b], self.zp[b]
            ));
        }
        if pairs.len() > 10 {
            self.logln(format!("  ... and {} more", pairs.len() - 10));
        }
    }
}
