//! Tank walls (`boundaries_left`, `boundaries_right`, `boundaries_bottom`) and inner walls
//! (`wall`).

use super::state::{int, nint, r4, Consts, State};

impl State {
    /// Left wall at x = N0·dx (N0 = 0 in both geometries).
    pub fn boundaries_left(&mut self, c: &Consts, n0: i32, l: i32, beta: f32) {
        let start = self.nn() + 1;
        let tanb = beta.tan() as f64;
        if c.ibc == 2 {
            let i = n0;
            // hk = (i-N0)*dx*tan(beta) + j*dy*tan(theta), stored in REAL(4)
            let hk = ((((i - n0) as f64) * c.dx) * tanb + 0.0) as f32;
            let lini = nint(hk as f64 / c.dz);
            for k in lini..=l {
                self.put(i as f64 * c.dx, k as f64 * c.dz);
            }
            for k in lini..=l {
                self.put((r4(i) - 0.5) as f64 * c.dx, (r4(k) - 0.5) as f64 * c.dz);
            }
        } else if c.ibc == 1 {
            let i = 0;
            let hk = (((i as f64) * c.dx) * tanb + 0.0) as f32;
            let l_start = nint(hk as f64 / c.dz);
            for k in l_start..=l {
                let nn = self.put(i as f64 * c.dx, k as f64 * c.dz);
                self.ptr_backward(nn, k == l_start, k == l);
            }
        }
        let end = self.nn();
        self.logln(format!("  left wall:    particles {start}..{end}"));
    }

    /// Right wall at x = N·dx, starting on the bed at height (N-N0)·dx·tan(beta).
    pub fn boundaries_right(&mut self, c: &Consts, n0: i32, n: i32, l: i32, beta: f32) {
        let start = self.nn() + 1;
        let tanb = beta.tan() as f64;
        let i = n;
        let hk = ((((i - n0) as f64) * c.dx) * tanb + 0.0) as f32;
        let lini = nint(hk as f64 / c.dz);
        if c.ibc == 2 {
            for k in lini..=l {
                self.put(i as f64 * c.dx, k as f64 * c.dz);
            }
            for k in lini..=l {
                self.put((r4(i) + 0.5) as f64 * c.dx, (r4(k) - 0.5) as f64 * c.dz);
            }
        } else if c.ibc == 1 {
            for k in lini..=l {
                let nn = self.put(i as f64 * c.dx, k as f64 * c.dz);
                self.ptr_forward(nn, k == lini, k == l);
            }
        }
        let end = self.nn();
        self.logln(format!("  right wall:   particles {start}..{end}"));
    }

    /// Bottom from x = N0·dx to N·dx with inclination `beta` (the height is DOUBLE PRECISION).
    pub fn boundaries_bottom(&mut self, c: &Consts, n0: i32, n: i32, beta: f32) {
        let start = self.nn() + 1;
        let tanb = beta.tan() as f64;
        if c.ibc == 2 {
            let n_start = n0;
            let mut n_finish = n - 1;
            if c.periodic[0] == 1 {
                n_finish += 1;
            }
            for i in (n_start + 1)..=n_finish {
                let hk = (((i - n0) as f64) * c.dx) * tanb + 0.0;
                self.put(i as f64 * c.dx, hk);
            }
            if c.periodic[0] == 1 {
                n_finish -= 1;
            }
            for i in n_start..=n_finish {
                let hk = (((i - n0) as f64) * c.dx) * tanb + 0.0;
                self.put((r4(i) + 0.5) as f64 * c.dx, hk - 0.5 * c.dz);
            }
        } else if c.ibc == 1 {
            let (n_start, n_finish) = if c.geometry == 2 {
                if beta > 0.0 {
                    (int(c.vlx1 as f64 / c.dx) + 1, n)
                } else {
                    (0, int(c.vlx1 as f64 / c.dx))
                }
            } else {
                (0, n)
            };
            for i in n_start..=n_finish {
                let hk = (((i - n_start) as f64) * c.dx) * tanb + 0.0;
                let nn = self.put(i as f64 * c.dx, hk);
                self.ptr_forward(nn, i == n_start, i == n_finish);
            }
        }
        let end = self.nn();
        let what = if beta > 0.0 { "inclined bed" } else { "bottom" };
        self.logln(format!("  {what}: particles {start}..{end}"));
    }

    /// An inner wall (`wall`, BOX only): two interleaved columns at `x_wall`, up to `z_wall`.
    pub fn wall(&mut self, c: &Consts, x_wall: f64, z_wall: f64, beta: f32) {
        let start = self.nn() + 1;
        let l_end = nint(z_wall / c.dz);
        let hk = (x_wall * beta.tan() as f64 + 0.0) as f32;
        let l_ini = nint(hk as f64 / c.dz);
        for k in l_ini..=l_end {
            self.put(x_wall, k as f64 * c.dz);
            let zh = (r4(k) + 0.5) as f64 * c.dz;
            if zh <= z_wall {
                self.put(x_wall + 0.5 * c.dx, zh);
            }
        }
        let end = self.nn();
        self.logln(format!(
            "  inner wall at x = {x_wall}: particles {start}..{end}"
        ));
    }

    /// A moving gate (`gate`): like a wall between `zz_min` and `zz_max`.
    pub fn gate(&mut self, c: &Consts, g: &legacy_format::deck::Gate) {
        let l_end = nint(g.zz_max / c.dz);
        let l_ini = nint(g.zz_min / c.dz);
        let ngate_ini = self.nn() + 1;
        for k in l_ini..=l_end {
            self.put(g.x_wall, k as f64 * c.dz);
            let zh = (r4(k) + 0.5) as f64 * c.dz;
            if zh <= g.zz_max {
                self.put(g.x_wall + 0.5 * c.dx, zh);
            }
        }
        let ngate_end = self.nn();
        self.logln(format!(
            "  gate at x = {}: particles {ngate_ini}..{ngate_end}",
            g.x_wall
        ));
        self.gate_recs.push(super::output::GateRec {
            ngate_ini,
            ngate_end,
            vx_gate: g.vx_gate,
            vz_gate: g.vz_gate,
            t_gate: g.t_gate,
        });
    }
}
