//! `position_check`: warns about particles closer than 0.1·dx and 0.1·dz to each other.
//! Warnings only; the Fortran's cell-capacity stops are not limits here.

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
