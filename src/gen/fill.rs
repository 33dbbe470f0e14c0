//! Fluid particles: `fill_part`, `drop`, `set` and the solitary `wave`.

use super::state::{int, nint, r4, Consts, Region, State};
use legacy_format::deck::{FillRegion, SetParticle, SolitaryWave};

impl State {
    /// `fill_part`: a rectangular region of fluid on an SC or BCC lattice, over a bed of
    /// inclination `beta`. Updates `region` in place as the Fortran updates its caller's bounds.
    pub fn fill_part(&mut self, c: &Consts, f: &FillRegion, beta: f32, region: &mut Region) {
        let start = self.nn() + 1;
        let (dx, dz) = (c.dx, c.dz);
        let mut xx_min = f.xx_min;
        let mut xx_max = f.xx_max;
        let mut zz_min = f.zz_min;
        let mut zz_max = f.zz_max;
        let n_end = nint(xx_max / dx);
        let n_ini = nint(xx_min / dx);
        let xx_min_initial = xx_min;
        let xx_max_initial = xx_max as f32;
        let zz_max_initial = zz_max as f32;

        xx_min = n_ini as f64 * dx;
        xx_max = n_end as f64 * dx;
        if xx_min > xx_min_initial + (c.vnorm_mass * 0.5) as f64 * dx
            || xx_min < xx_min_initial + ((0.99f32 * c.vnorm_mass) * 0.5) as f64 * dx
        {
            xx_min = xx_min_initial;
        }
        let l_end0 = nint(zz_max / dz);
        zz_max = l_end0 as f64 * dz;
        let mut l_ini0 = nint(zz_min / dz);
        zz_min = l_ini0 as f64 * dz;
        if zz_max > c.h_swl as f64 {
            zz_max = c.h_swl as f64;
        }
        if c.ibc == 1 {
            l_ini0 -= 1;
            zz_min = (r4(l_ini0) + 0.5) as f64 * dz;
        }
        let _ = l_ini0;
        *region = Region {
            xx_min,
            xx_max,
            zz_min,
            zz_max,
        };

        let tanb = beta.tan();
        let tant = 0.0f32.tan();
        let dy = 0.0f32;
        let j = 1;
        // ZZmin_BC1 is only assigned when the first column's bed is below ZZmin; otherwise the
        // Fortran reads an uninitialised local. Here the first column's bed height is used then.
        let mut zzmin_bc1 = 0.0f32;
        for i in n_ini..=n_end {
            let hk =
                (((i - n_ini) as f64 * dx) * tanb as f64 + ((r4(j) * dy) * tant) as f64) as f32;
            if i == n_ini {
                zzmin_bc1 = hk;
            }
            let zzinf = zzmin_bc1.min(hk);
            let l_ini = int(zzinf as f64 / dz);
            let mut l_end = int(zz_max / dz);
            if (l_end as f64 * dz) < zz_max_initial as f64 {
                l_end += 1;
            }
            for k in l_ini..=l_end {
                let x1 = xx_min + (i - n_ini) as f64 * dx;
                let z1 = zzinf as f64 + (k - l_ini) as f64 * dz;
                let create = self.may_create(c, x1, z1);
                if !create {
                    continue;
                }
                let hk2 =
                    ((x1 - n_ini as f64 * dx) * tanb as f64 + ((r4(j) * dy) * tant) as f64) as f32;
                let sc_ok = |x1: f64, z1: f64, hk2: f32| -> bool {
                    z1 > (1.001f32 * hk2) as f64 + 0.25 * dz
                        && z1 < 1.001f32 as f64 * zz_max
                        && x1 > 0.999f32 as f64 * xx_min_initial
                        && x1 < (0.999f32 * xx_max_initial) as f64 + 0.5 * dx
                };
                if sc_ok(x1, z1, hk2) {
                    let nn = self.put(x1, z1);
                    self.pressure(c, nn, zz_max);
                }
                if c.lattice == 2 {
                    let x1 = xx_min + (r4(i - n_ini) + 0.5) as f64 * dx;
                    let z1 = zzinf as f64 + (r4(k - l_ini) + 0.5) as f64 * dz;
                    let hk2 = ((x1 - n_ini as f64 * dx) * tanb as f64
                        + ((r4(j) * dy) * tant) as f64) as f32;
                    if x1 <= 1.001f32 as f64 * xx_max
                        && z1 <= 1.001f32 as f64 * zz_max
                        && (c.ibc == 2 || (c.ibc == 1 && sc_ok(x1, z1, hk2)))
                    {
                        let nn = self.put(x1, z1);
                        self.pressure(c, nn, zz_max);
                    }
                }
            }
        }
        let end = self.nn();
        self.logln(format!(
            "  fill region x [{}, {}], z [{}, {}]: particles {start}..{end} ({} particles)",
            f.xx_min,
            f.xx_max,
            f.zz_min,
            f.zz_max,
            end - start + 1
        ));
    }

    /// The object tests of `fill_part`: paddle / wedge clearance, trapezoids, floating bodies.
    fn may_create(&self, c: &Consts, x1: f64, z1: f64) -> bool {
        let dx = c.dx;
        let dz = c.dz;
        let mut create = if self.iopt_wavemaker == 1 {
            let xx_extra: f32 = match self.i_paddle_type {
                2 => self.flap_x(z1) as f32,
                3 => self.x_paddle_start_3,
                _ => self.x_paddle_centre,
            };
            x1 > xx_extra as f64 + 0.5 * dx
        } else if self.iopt_wedge == 1 {
            !(x1 >= self.block_xstart as f64 - 0.25 * dx
                && x1 <= self.block_xfinish as f64 + 0.25 * dx
                && z1 <= self.block_top as f64 + 0.5 * dz)
        } else {
            true
        };
        let z_clearance = 0.75f32;
        if self.i_obstacle_shape > 1 && create {
            for t in &self.trapezoids {
                let [(x1t, z1t), (x2t, z2t), (x3t, z3t), (x4t, z4t)] = *t;
                if x1 >= x4t as f64 {
                    create = true;
                } else if x1 >= x3t as f64 {
                    let s = (z4t - z3t) / (x4t - x3t);
                    let zt = (z3t as f64 + (x1 - x3t as f64) * s as f64) as f32;
                    if z1 < zt as f64 + (z_clearance + 0.5) as f64 * dz {
                        return false;
                    }
                    create = true;
                } else if x1 >= x2t as f64 {
                    let zt = (((int(z2t as f64 / dz) + 1) as f64) * dz) as f32;
                    if z1 < zt as f64 + z_clearance as f64 * dz {
                        return false;
                    }
                    create = true;
                } else if x1 >= x1t as f64 {
                    let s = (z2t - z1t) / (x2t - x1t);
                    let zt = (z1t as f64 + (x1 - x1t as f64) * s as f64) as f32;
                    if z1 < zt as f64 + z_clearance as f64 * dz {
                        return false;
                    }
                    create = true;
                } else {
                    create = true;
                }
            }
        }
        if !self.bodies.is_empty() && create {
            let clearance = 0.99f32;
            for b in &self.bodies {
                let (ox, oz) = if b.kind == 1 {
                    (b.box_xc, b.box_zc)
                } else {
                    (b.x_cyl_min, b.z_cyl_min)
                };
                let dxn = (x1 - ox as f64) as f32;
                let dzn = (z1 - oz as f64) as f32;
                let (ca, sa) = (b.angle.cos(), b.angle.sin());
                let x1t = dxn * ca + dzn * sa;
                let z1t = -(dxn * sa) + dzn * ca;
                let inside = if b.kind == 1 {
                    let xtmin = (-(0.5 * b.x_dim) as f64 - clearance as f64 * dx) as f32;
                    let xtmax = ((0.5 * b.x_dim) as f64 + clearance as f64 * dx) as f32;
                    let ztmin = (-(0.5 * b.z_dim) as f64 - clearance as f64 * dz) as f32;
                    let ztmax = ((0.5 * b.z_dim) as f64 + clearance as f64 * dz) as f32;
                    x1t > xtmin && x1t < xtmax && z1t > ztmin && z1t < ztmax
                } else {
                    let xtmin = (-(clearance as f64 * dx)) as f32;
                    let xtmax = (b.antifer_bottom as f64 + clearance as f64 * dx) as f32;
                    let ratio = b.antifer_height_ratio / b.antifer_x_ratio;
                    let bt = b.antifer_bottom;
                    let (mut ztmaxo, xtmin2, xtmax2);
                    if x1t < 0.5 * bt {
                        ztmaxo = (ratio * x1t).min(b.antifer_height);
                        xtmin2 = x1t - (z1t - ztmaxo) / ratio;
                        xtmax2 = xtmax;
                    } else {
                        ztmaxo = (-(ratio * (x1t - bt))).min(b.antifer_height);
                        xtmin2 = xtmin;
                        xtmax2 = x1t + (z1t - ztmaxo) / ratio;
                        if ztmaxo < 0.0 {
                            ztmaxo = 0.0;
                        }
                    }
                    let ztmin = (-(clearance as f64 * dz)) as f32;
                    let ztmax = (ztmaxo as f64 + clearance as f64 * dz) as f32;
                    if x1t > xtmin && x1t < xtmax {
                        if z1t > ztmin && z1t < ztmax {
                            true
                        } else {
                            (z1t as f64) < b.antifer_height as f64 + 0.5 * dz
                                && x1t > xtmin2
                                && x1t < xtmax2
                        }
                    } else {
                        false
                    }
                };
                if inside {
                    return false;
                }
            }
        }
        create
    }

    /// `drop` (initial = 3): a circular drop of radius `radius` centred on (x_cen, z_cen).
    pub fn drop_fluid(&mut self, c: &Consts, x_cen: f64, z_cen: f64, radius: f64, u: f32, w: f32) {
        let start = self.nn() + 1;
        let (dx, dz) = (c.dx, c.dz);
        let xx_min = x_cen - radius;
        let xx_max = x_cen + radius;
        let zz_min = z_cen - radius;
        let zz_max = z_cen + radius;
        let n_end = nint(xx_max / dx);
        let n_ini = nint(xx_min / dx);
        let l_end = nint(zz_max / dz);
        let zz_max = l_end as f64 * dz;
        let l_ini = nint(zz_min / dz);
        for i in n_ini..=n_end {
            for k in l_ini..=l_end {
                let mut xdif = ((r4(i) + 0.5) as f64 * dx - x_cen) as f32;
                xdif *= xdif;
                let ydif = 0.0f32;
                let mut zdif = ((r4(k) + 0.5) as f64 * dz - z_cen) as f32;
                zdif *= zdif;
                if ((xdif + ydif + zdif).sqrt().abs() as f64) <= radius {
                    let nn = self.push((r4(i) + 0.5) as f64 * dx, (r4(k) + 0.5) as f64 * dz, u, w);
                    self.pressure(c, nn, zz_max);
                    if c.lattice == 2 {
                        let nn = self.push((i + 1) as f64 * dx, (k + 1) as f64 * dz, u, w);
                        self.pressure(c, nn, zz_max);
                    }
                }
            }
        }
        let end = self.nn();
        self.logln(format!(
            "  drop at ({x_cen}, {z_cen}), radius {radius}: particles {start}..{end}"
        ));
    }

    /// `set` (initial = 1): particles given one by one, at rest density.
    pub fn set_particles(&mut self, c: &Consts, ps: &[SetParticle]) {
        let start = self.nn() + 1;
        for q in ps {
            let nn = self.push(q.x, q.z, q.u, q.w);
            let z = self.zp[(nn - 1) as usize];
            self.pressure(c, nn, z);
        }
        let end = self.nn();
        self.logln(format!("  set of particles: {start}..{end}"));
    }

    /// `wave`: the solitary wave. Its depth loop runs to `nint(h/dz)` with the smoothing length
    /// h still 0, as in the source, so it normally creates particles only for ZZmin <= 0.
    /// Updates XXmin, XXmax, ZZmin of `region` (ZZmax is left alone, as in the Fortran).
    pub fn wave(&mut self, c: &Consts, wv: &SolitaryWave, region: &mut Region) {
        let start = self.nn() + 1;
        let (dx, dz) = (c.dx, c.dz);
        region.xx_min = wv.xx_min;
        region.xx_max = wv.xx_max;
        region.zz_min = wv.zz_min;
        let (d, a, x0) = (wv.depth, wv.amplitude, wv.x0);
        let vlong = ((0.75 * (d * d * d)) / a).sqrt();
        let n_end = nint(wv.xx_max / dx);
        let n_ini = nint(wv.xx_min / dx);
        let h = 0.0f32;
        for i in n_ini..=n_end {
            let x = (i as f64 * dx) as f32;
            let alt = a / (((x - x0) / vlong).cosh() * ((x - x0) / vlong).cosh());
            let vx = alt * (9.81f32 / d).sqrt();
            let hh = (d + alt) as f64;
            let l_ini = nint(wv.zz_min / dz);
            let l_end = nint(h as f64 / dz);
            for k in l_ini..=l_end {
                let x1 = wv.xx_min + (i - n_ini) as f64 * dx;
                let z1 = wv.zz_min + (k - l_ini) as f64 * dz;
                let nn = self.push(x1, z1, vx, 0.0);
                self.pressure(c, nn, hh);
                let x1 = wv.xx_min + (r4(i - n_ini) + 0.5) as f64 * dx;
                let z1 = wv.zz_min + (r4(k - l_ini) + 0.5) as f64 * dz;
                if x1 <= 1.01f32 as f64 * wv.xx_max && z1 <= 1.01f32 as f64 * region.zz_max {
                    let nn = self.push(x1, z1, vx, 0.0);
                    self.pressure(c, nn, hh);
                }
            }
        }
        let end = self.nn();
        self.logln(format!("  solitary wave: particles {start}..{end}"));
    }
}
