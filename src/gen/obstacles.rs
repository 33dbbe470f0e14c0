//! Rectangular obstacles (`obstacle`).

use super::output::ObstacleRec;
use super::state::{nint, r4, Consts, State};
use legacy_format::deck::{ObstacleKind, RectObstacle};

impl State {
    pub fn obstacle(&mut self, c: &Consts, o: &RectObstacle, beta: f32) -> anyhow::Result<()> {
        if c.ibc == 1 && o.kind == ObstacleKind::Solid {
            anyhow::bail!(
                "a solid rectangular obstacle (kind 1) is not available with repulsive boundaries (IBC = 1); use kind 2"
            );
        }
        if o.ndens == 0 {
            anyhow::bail!("rectangular obstacle: the density of points (ndens) must not be 0");
        }
        let start = self.nn() + 1;
        self.i_obstacle_shape = 1;
        let dx1 = (c.dx / o.ndens as f64) as f32;
        let dz1 = (c.dz / o.ndens as f64) as f32;
        let dy1 = 0.0f32;
        let (xx_min, xx_max, zz_min, zz_max) = (o.xx_min, o.xx_max, o.zz_min, o.zz_max);
        let slope = (o.slope_deg * c.pi) / 180.0;
        let (valtan_inv, xtop): (f32, f32) = if slope == c.pi / 2.0 {
            (0.0, (1.01f32 as f64 * xx_max) as f32)
        } else {
            let v = 1.0 / slope.tan();
            let kmax = nint(zz_max / dz1 as f64);
            (
                v,
                (1.01f32 as f64 * (xx_max + ((r4(kmax) * dx1) * v) as f64)) as f32,
            )
        };
        let n_ini = nint(xx_min / dx1 as f64);
        let n_end = nint(xx_max / dx1 as f64);
        let i0 = nint((c.vlx1 / dx1) as f64);
        let tanb = beta.tan();
        let tant = 0.0f32.tan();
        let col = |i: i32, j: i32| -> (f32, i32, i32) {
            let hk = (r4(i - i0) * dx1) * tanb + (r4(j) * dy1) * tant;
            let zzinf = zz_min.max(hk as f64) as f32;
            (zzinf, nint((zzinf / dz1) as f64), nint(zz_max / dz1 as f64))
        };
        // x of column i, row k (k counted from l_ini)
        let xat = |i_off: f32, k_off: i32| -> f64 {
            (xx_min + (i_off * dx1) as f64) + ((r4(k_off) * valtan_inv) * dx1) as f64
        };
        let mut zzinf = 0.0f32;
        if c.ibc == 2 {
            for i in n_ini..=n_end {
                let (zi, l_ini, l_end) = col(i, 1);
                zzinf = zi;
                for k in l_ini..=l_end {
                    let edge = i == n_ini || i == n_end || k == l_ini || k == l_end;
                    if o.kind == ObstacleKind::Hollow && !edge {
                        continue;
                    }
                    let x1 = xat(r4(i - n_ini), k - l_ini);
                    let z1 = (zzinf + r4(k - l_ini) * dz1) as f64;
                    self.put(x1, z1);
                    let x1 = xat(r4(i - n_ini) - 0.5, k - l_ini);
                    let z1 = (zzinf + (r4(k - l_ini) - 0.5) * dz1) as f64;
                    if o.kind == ObstacleKind::Hollow
                        || (x1 <= xtop as f64 && z1 <= 1.01f32 as f64 * zz_max)
                    {
                        self.put(x1, z1);
                    }
                }
            }
        } else if c.ibc == 1 {
            // face 1: x = N_ini*dx1
            let i = n_ini;
            let (_, l_ini, l_end) = col(i, 0);
            for k in l_ini..=l_end {
                let nn = self.put(xat(r4(i - n_ini), k - l_ini), (r4(k) * dz1) as f64);
                self.ptr_forward(nn, k == l_ini, k == l_end);
            }
            // face 2: x = N_end*dx1
            let i = n_end;
            let (zi, l_ini, l_end) = col(i, 0);
            zzinf = zi;
            for k in l_ini..=l_end {
                let nn = self.put(xat(r4(i - n_ini), k - l_ini), (r4(k) * dz1) as f64);
                self.ptr_backward(nn, k == l_ini, k == l_end);
            }
            // face 3: z = ZZmin (x offsets use face 2's L_ini)
            let k = nint(zz_min / dz1 as f64);
            for i in n_ini..=n_end {
                let nn = self.put(xat(r4(i - n_ini), k - l_ini), (r4(k) * dz1) as f64);
                self.ptr_backward(nn, i == n_ini, i == n_end);
            }
            // face 4: z = ZZmax
            let k = nint(zz_max / dz1 as f64);
            for i in n_ini..=n_end {
                let nn = self.put(xat(r4(i - n_ini), k - l_ini), (r4(k) * dz1) as f64);
                self.ptr_forward(nn, i == n_ini, i == n_end);
            }
        }
        let end = self.nn();
        self.logln(format!(
            "  rectangular obstacle [{xx_min}, {xx_max}] x [{zz_min}, {zz_max}]: particles {start}..{end}"
        ));
        self.obstacle_recs.push(ObstacleRec {
            iopt_obst: 1,
            xx_min,
            xx_max,
            yy_min: 0.0,
            yy_max: 0.0,
            zz_inf: zzinf,
            zz_max,
            slope,
        });
        Ok(())
    }

    /// A trapezoid obstacle (`trapezoid`): up-slope, flat top and down-slope faces.
    pub fn trapezoid(&mut self, c: &Consts, corners: &[(f32, f32); 4]) {
        let start = self.nn() + 1;
        self.i_obstacle_shape = 2;
        self.trapezoids.push(*corners);
        let [(xt1, zt1), (xt2, zt2), (xt3, zt3), (xt4, zt4)] = *corners;
        let ibc1 = c.ibc == 1;
        // x1, z1 persist from face to face, as the Fortran locals do
        let mut last = (0.0f64, 0.0f64);
        // face 1: up-slope
        let s1 = (zt2 - zt1) / (xt2 - xt1);
        let up = |x1: f64| zt1 as f64 + (x1 - xt1 as f64) * s1 as f64;
        self.trap_face(c, (xt1, xt2), ibc1, &mut last, up);
        let z_last = last.1 as f32;
        // face 2: flat top
        self.trap_face(c, (xt2, xt3), ibc1, &mut last, |_| z_last as f64);
        let x_top_finish = last.0 as f32;
        // face 3: down-slope
        let s3 = (zt4 - zt3) / (xt4 - xt3);
        let down = |x1: f64| z_last as f64 + (x1 - x_top_finish as f64) * s3 as f64;
        self.trap_face(c, (xt3, xt4), ibc1, &mut last, down);
        let end = self.nn();
        self.logln(format!(
            "  trapezoid {} from x = {xt1} to {xt4}: particles {start}..{end}",
            self.trapezoids.len()
        ));
    }

    /// One face of a trapezoid: a point at `x1 = i dx` and `z1 = z(x1)` for `i` from
    /// `nint(xa/dx)` to `nint(xb/dx)`, then the face's end pointers (IBC 1). `last` is the
    /// Fortran's `(x1, z1)`, left at the face's last point (as it was when the face has none).
    fn trap_face(
        &mut self,
        c: &Consts,
        (xa, xb): (f32, f32),
        ibc1: bool,
        last: &mut (f64, f64),
        z: impl Fn(f64) -> f64,
    ) {
        let n_start = nint(xa as f64 / c.dx);
        let n_finish = nint(xb as f64 / c.dx);
        let ntemp = self.nn();
        for i in n_start..=n_finish {
            let x1 = i as f64 * c.dx;
            *last = (x1, z(x1));
            self.trap_point(c, x1, last.1, ibc1, i == n_start, i == n_finish);
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
        }
    }

    fn trap_point(&mut self, c: &Consts, x1: f64, z1: f64, ibc1: bool, first: bool, last: bool) {
        let nn = self.put(x1, z1);
        if ibc1 {
            self.ptr_forward(nn, first, last);
        } else {
            self.put(x1 + 0.5 * c.dx, z1 + 0.5 * c.dz);
        }
    }
}
