//! `movingObjects_2D.f`: the prescribed movers (gate now; paddle, wedge and the rigid bodies
//! hook in here), called after the predictor (`i_mid_point = 0`) and the corrector (1).

#![allow(clippy::needless_range_loop)] // index loops over several arrays, as the Fortran's

use super::particles::Particle;
use super::real::Real;
use legacy_format::sidefiles::GateRecord;

/// `movingGate`: particles ngate_ini..ngate_end move with (VXgate, VZgate) once `time >= tgate`;
/// z is capped at `zmax_ini`. `time` is the start-of-step time, `dt` the new step.
pub fn moving_gate<K: Real>(
    p: &mut [Particle<K>],
    g: &GateRecord,
    time: f32,
    dt: f32,
    zmax_ini: f32,
) {
    if g.ngate_ini < 1 || g.ngate_end < g.ngate_ini {
        return;
    }
    let hi = (g.ngate_end as usize).min(p.len());
    for q in &mut p[(g.ngate_ini as usize - 1)..hi] {
        if time >= g.t_gate {
            q.x = q.x + K::from_f32(g.vx_gate * dt);
            let z = q.z + K::from_f32(g.vz_gate * dt);
            let zm = K::from_f32(zmax_ini);
            q.z = if zm < z { zm } else { z };
            q.u = g.vx_gate;
            q.w = g.vz_gate;
        }
    }
}

/// The wavemaker of `wavemaker` (`movingPaddle_2D.f`), with the arrays getdata prepares.
#[derive(Debug, Clone, Default)]
pub struct Paddle {
    pub i_paddle_type: i32,
    /// 0-based particles nwavemaker_ini-1..nwavemaker_end
    pub range: std::ops::Range<usize>,
    pub x_paddle_centre: f32,
    pub paddle_swl: f32,
    pub flap_length: f32,
    pub stroke: f32,
    pub nfreq: usize,
    /// 0-based arrays 0..=Nfreq+1, as the Fortran's `(0:1000)` ones (index 0 is 0)
    pub a: Vec<f32>,
    pub period: Vec<f32>,
    pub phase: Vec<f32>,
    pub tw: Vec<f32>,
    pub ind_wm: usize,
    pub ind1_wm: usize,
    /// `xp_ini` of every boundary particle (f32)
    pub xp_ini: Vec<f32>,
    /// type 3: `time, x, u` rows
    pub data: Vec<(f32, f32, f32)>,
}

impl Paddle {
    /// `movingPaddle`: moves the paddle particles (the caller then updates the normals).
    pub fn apply<K: Real>(&mut self, p: &mut [Particle<K>], time: f32, pi: f32) {
        if self.range.is_empty() || self.range.end > p.len() {
            return;
        }
        match self.i_paddle_type {
            1 => {
                let iw = self.ind_wm;
                if time > (self.tw[iw] + self.tw[iw + 1]) * 0.5 {
                    self.ind_wm += 1;
                    self.ind1_wm = self.ind_wm + 1;
                }
                let (iw, i1) = (
                    self.ind_wm.min(self.a.len() - 1),
                    self.ind1_wm.min(self.a.len() - 1),
                );
                if self.nfreq > 1 {
                    let th = (time - self.tw[iw]).tanh();
                    let two_pi = 2.0 * pi;
                    for i in self.range.clone() {
                        let x = self.xp_ini[i]
                            + 0.5
                                * ((self.a[iw] * (1.0 - th))
                                    * ((two_pi * (time - self.tw[iw])) / self.period[iw]).sin()
                                    + (self.a[i1] * (1.0 + th))
                                        * ((two_pi * (time - self.tw[i1])) / self.period[i1])
                                            .sin());
                        p[i].x = K::from_f32(x);
                        p[i].u = ((0.5 * 2.0) * pi)
                            * (((self.a[iw] / self.period[iw]) * (1.0 - th))
                                * ((two_pi * (time - self.tw[iw])) / self.period[iw]).cos()
                                + ((self.a[i1] / self.period[i1]) * (1.0 + th))
                                    * ((two_pi * (time - self.tw[i1])) / self.period[i1]).cos());
                    }
                } else {
                    let wave_freq = (2.0 * pi) / self.period[1];
                    for i in self.range.clone() {
                        p[i].x = K::from_f32(self.xp_ini[i] + self.a[1] * (wave_freq * time).sin());
                        p[i].u = (wave_freq * self.a[1]) * (wave_freq * time).cos();
                    }
                }
            }
            2 => {
                let t = time;
                let t_factor: f32 = 1.0;
                let wave_freq = (2.0 * pi) / self.period[1];
                let den = K::from_f32(self.paddle_swl + self.flap_length);
                for i in self.range.clone() {
                    let z_factor =
                        (K::from_f32(1.0) + (p[i].z - K::from_f32(self.paddle_swl)) / den).to_f32();
                    let x = self.x_paddle_centre
                        + (((z_factor * t_factor) * 0.5) * self.stroke) * (wave_freq * t).cos();
                    p[i].x = K::from_f32(x);
                    p[i].u = -(((((wave_freq * z_factor) * t_factor) * 0.5) * self.stroke)
                        * (wave_freq * t).sin());
                }
            }
            3 => {
                let t = time;
                for k in 1..self.data.len() {
                    let (t0, x0, u0) = self.data[k - 1];
                    let (t1, x1, u1) = self.data[k];
                    if t > t0 && t <= t1 {
                        let f = (t - t0) / (t1 - t0);
                        for i in self.range.clone() {
                            p[i].x = K::from_f32(x0 + f * (x1 - x0));
                            p[i].u = u0 + f * (u1 - u0);
                        }
                    }
                }
            }
            _ => {}
        }
    }
}

/// The sliding wedge of `Tsunami_Landslide.txt` (`movingWedge_2D.f`).
#[derive(Debug, Clone, Default)]
pub struct Wedge {
    pub bslope: f32,
    pub rbtime: Vec<f32>,
    /// metres (the file's centimetres times 0.01)
    pub rbxpos: Vec<f32>,
    /// initial f32 positions of particles nbf..nb
    pub x0: Vec<f32>,
    pub z0: Vec<f32>,
}

impl Wedge {
    /// `movingWedge`: the moving boundary particles nbf..nb follow the measured positions.
    pub fn apply<K: Real>(&self, p: &mut [Particle<K>], nbf: usize, nb: usize, time: f32, dt: f32) {
        let t = time;
        for i in 1..self.rbtime.len() {
            if t > self.rbtime[i - 1] && t <= self.rbtime[i] {
                let f = (t - self.rbtime[i - 1]) / (self.rbtime[i] - self.rbtime[i - 1]);
                for iip in nbf..nb {
                    let k = iip - nbf;
                    let xp_old = p[iip].x.to_f32();
                    let zp_old = p[iip].z.to_f32();
                    let x = (self.x0[k] - self.rbxpos[i - 1])
                        - f * (self.rbxpos[i] - self.rbxpos[i - 1]);
                    p[iip].x = K::from_f32(x);
                    p[iip].z = K::from_f32(self.z0[k])
                        - (K::from_f32(self.x0[k]) - p[iip].x) * K::from_f32(self.bslope);
                    p[iip].u = ((p[iip].x - K::from_f32(xp_old)) / K::from_f32(dt)).to_f32();
                    p[iip].w = ((p[iip].z - K::from_f32(zp_old)) / K::from_f32(dt)).to_f32();
                }
            }
        }
    }
}

/// Floating bodies (`rigid_body_motion_2D.f`): the `Floating_Bodies.txt` records (kept current,
/// so `Floating_Bodies.RESTART` is their text) and each body particle's offset from its centre.
#[derive(Debug, Clone, Default)]
pub struct RigidBodies<K> {
    pub file: legacy_format::sidefiles::FloatingBodiesFile<K>,
    /// 0-based first particle of the bodies (`nbfm`)
    pub nbfm: usize,
    /// `xp_minus_R0`, `zp_minus_R0` of boundary particles (0 outside the bodies)
    pub xr: Vec<K>,
    pub zr: Vec<K>,
    /// per body: friction sums of the latest sweep, the bodies' non-friction forces, the
    /// friction coefficients
    pub x_friction: Vec<f32>,
    pub z_friction: Vec<f32>,
    pub nb_in_friction: Vec<i32>,
    pub x_nonfriction: Vec<f32>,
    pub z_nonfriction: Vec<f32>,
    pub friction_coeff: Vec<f32>,
    /// per boundary particle: its body (1-based), 0 for none (`i_FB_Pointer_Info`)
    pub body_of: Vec<u32>,
    pub one_over_u_parallel_max: f32,
}

/// What the rigid-body update needs besides the bodies.
pub struct RigidParams {
    pub dt2: f32,
    pub grx: f32,
    pub grz: f32,
    pub periodic_x: bool,
    pub xmax_c: f32,
    pub xmin_c: f32,
    pub xmax_d: f64,
    pub xmin_d: f64,
    pub vlx: f32,
}

impl<K: Real> RigidBodies<K> {
    /// The particle range of body `k` (0-based).
    pub fn range(&self, k: usize) -> std::ops::Range<usize> {
        let start = if k == 0 {
            self.nbfm
        } else {
            self.file.bodies[k - 1].nb_fb.max(0) as usize
        };
        let end = self.file.bodies[k].nb_fb.max(0) as usize;
        start..end.max(start)
    }

    /// `xp_minus_R0 = xp - Box_XC` and the per-body arrays (getdata).
    pub fn init_offsets(&mut self, p: &[Particle<K>], nb: usize, cs0: f32) {
        self.xr = vec![K::default(); nb];
        self.zr = vec![K::default(); nb];
        let nf = self.file.bodies.len();
        self.x_friction = vec![0.0; nf];
        self.z_friction = vec![0.0; nf];
        self.nb_in_friction = vec![0; nf];
        self.x_nonfriction = vec![0.0; nf];
        self.z_nonfriction = vec![0.0; nf];
        self.friction_coeff = self.file.bodies.iter().map(|b| b.friction_coeff).collect();
        self.body_of = vec![0; nb];
        let u_parallel_max = cs0 * 1.0e-4;
        self.one_over_u_parallel_max = 1.0 / u_parallel_max;
        for k in 0..nf {
            for i in self.range(k) {
                self.body_of[i] = k as u32 + 1;
            }
        }
        for k in 0..nf {
            let (xc, zc) = (self.file.bodies[k].box_xc, self.file.bodies[k].box_zc);
            for i in self.range(k) {
                self.xr[i] = p[i].x - xc;
                self.zr[i] = p[i].z - zc;
            }
        }
    }

    /// `rigid_body_motion(i_midPoint)`: forces and torque from the body particles' `ax, az`
    /// (forces, not accelerations), the centre and the velocities advanced by dt2, then the
    /// particles moved rigidly.
    pub fn apply(
        &mut self,
        p: &mut [Particle<K>],
        acc: &[super::particles::Acc],
        rp: &RigidParams,
    ) {
        for k in 0..self.file.bodies.len() {
            let r = self.range(k);
            let b = self.file.bodies[k];
            let (u_old, w_old, om_old) = (b.big_u, b.big_w, b.big_omega);
            let (xc_old, zc_old) = (b.box_xc, b.box_zc);
            let mut udot: f32 = 0.0;
            let mut wdot: f32 = 0.0;
            let mut omdot: f32 = 0.0;
            for i in r.clone() {
                udot += acc[i].ax;
                wdot += acc[i].az;
                omdot = (K::from_f32(omdot)
                    + (self.zr[i] * K::from_f32(acc[i].ax) - self.xr[i] * K::from_f32(acc[i].az)))
                .to_f32();
            }
            udot += b.big_mass * rp.grx;
            wdot += b.big_mass * rp.grz;
            if let Some(&nf) = self.nb_in_friction.get(k) {
                let (xf, zf) = (self.x_friction[k], self.z_friction[k]);
                if nf > 0 {
                    self.x_nonfriction[k] = (udot - xf) / nf as f32;
                    self.z_nonfriction[k] = (wdot - zf) / nf as f32;
                } else {
                    self.x_nonfriction[k] = (udot + b.big_mass * rp.grx) - xf;
                    self.z_nonfriction[k] = (wdot + b.big_mass * rp.grz) - zf;
                }
            }
            udot /= b.big_mass;
            wdot /= b.big_mass;
            omdot /= b.big_inertia_yy;
            let mut xc = xc_old + K::from_f32(rp.dt2 * b.big_u);
            let zc = zc_old + K::from_f32(rp.dt2 * b.big_w);
            let bu = u_old + rp.dt2 * udot;
            let bw = w_old + rp.dt2 * wdot;
            let bom = om_old + rp.dt2 * omdot;
            if rp.periodic_x {
                if xc > K::from_f32(rp.xmax_c) {
                    let d = xc.to_f64() - rp.xmax_d;
                    xc = K::from_f32((d + rp.xmin_d) as f32);
                } else if xc < K::from_f32(rp.xmin_c) {
                    let d = rp.xmin_d - xc.to_f64();
                    xc = K::from_f32((rp.xmax_d - d) as f32);
                }
            }
            for i in r {
                let q = &mut p[i];
                q.x = q.x + K::from_f32(rp.dt2 * q.u);
                q.z = q.z + K::from_f32(rp.dt2 * q.w);
                self.xr[i] = q.x - xc;
                self.zr[i] = q.z - zc;
                if rp.periodic_x {
                    let half = K::from_f32(0.5 * rp.vlx);
                    if self.xr[i] > half {
                        let d1 = rp.xmax_d - q.x.to_f64();
                        let d2 = xc.to_f64() - rp.xmin_d;
                        self.xr[i] = K::from_f32(-((d1 + d2) as f32));
                    }
                    if -self.xr[i] > half {
                        let d1 = q.x.to_f64() - rp.xmin_d;
                        let d2 = rp.xmax_d - xc.to_f64();
                        self.xr[i] = K::from_f32((d1 + d2) as f32);
                    }
                }
                q.u = (K::from_f32(bu) + K::from_f32(bom) * self.zr[i]).to_f32();
                q.w = (K::from_f32(bw) - K::from_f32(bom) * self.xr[i]).to_f32();
            }
            let bm = &mut self.file.bodies[k];
            bm.box_xc = xc;
            bm.box_zc = zc;
            bm.big_u = bu;
            bm.big_w = bw;
            bm.big_omega = bom;
        }
    }
}
