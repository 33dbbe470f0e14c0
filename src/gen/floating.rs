//! Floating bodies (`FloatingSquare_Particles`, `Antifer_Particles`).

use super::output::BodyRec;
use super::state::{nint, BodyShape, Consts, State};
use legacy_format::deck::{FloatingBody, FloatingShape};

/// Rotation of a body point about (xc, zc), with the rigid-body velocity.
struct Emit {
    xc: f32,
    zc: f32,
    cos: f32,
    sin: f32,
    /// centre of gravity for the velocity
    gx: f32,
    gz: f32,
    u: f32,
    w: f32,
    omega: f32,
}

impl State {
    fn emit(&mut self, e: &Emit, x: f32, z: f32) -> i32 {
        let dxb = x - e.xc;
        let dzb = z - e.zc;
        let xr = dxb * e.cos - dzb * e.sin;
        let zr = dxb * e.sin + dzb * e.cos;
        let x1 = (e.xc + xr) as f64;
        let z1 = (e.zc + zr) as f64;
        let u1 = (e.u as f64 - e.omega as f64 * (z1 - e.gz as f64)) as f32;
        let w1 = (e.w as f64 + e.omega as f64 * (x1 - e.gx as f64)) as f32;
        self.push(x1, z1, u1, w1)
    }

    pub fn floating_body(&mut self, c: &Consts, fb: &FloatingBody) {
        match fb.shape {
            FloatingShape::Square { x_dim, z_dim } => self.floating_square(c, fb, x_dim, z_dim),
            FloatingShape::Antifer {
                bottom,
                top,
                height,
                ..
            } => self.antifer(c, fb, bottom, top, height),
        }
    }

    fn angle(c: &Consts, deg: f32) -> f32 {
        let a = if deg > 180.0 { deg - 360.0 } else { deg };
        (a * c.pi) / 180.0
    }

    fn floating_square(&mut self, c: &Consts, fb: &FloatingBody, xd: f32, zd: f32) {
        let num_fb = self.bodies.len() as i32 + 1;
        let angle = Self::angle(c, fb.angle_deg);
        let dens = c.rho0 * fb.specific_weight;
        let mass = dens * (xd * zd);
        let mut inertia = (mass * (xd * xd + zd * zd)) / 12.0;
        let mut xc = fb.x_bottom_left + 0.5 * xd;
        let mut zc = fb.z_bottom_left + 0.5 * zd;
        xc += fb.x_diff;
        zc += fb.z_diff;
        inertia += mass * (fb.x_diff * fb.x_diff + fb.z_diff * fb.z_diff);
        let x_cyl_min = fb.x_bottom_left;
        let z_cyl_min = fb.z_bottom_left;
        let n_start = nint(x_cyl_min as f64 / c.dx) + 1;
        let n_finish = nint((x_cyl_min + xd) as f64 / c.dx) + 1;
        let l_start = nint(z_cyl_min as f64 / c.dz) + 1;
        let l_finish = nint((z_cyl_min + zd) as f64 / c.dz) + 1;
        let start = self.nn() + 1;
        let e = Emit {
            xc,
            zc,
            cos: angle.cos(),
            sin: angle.sin(),
            gx: xc,
            gz: zc,
            u: fb.u,
            w: fb.w,
            omega: fb.omega,
        };
        let ibc1 = c.ibc == 1;
        let mut x = ((n_start - 1) as f64 * c.dx) as f32;
        let mut z = ((l_start - 1) as f64 * c.dz) as f32;
        if z < z_cyl_min {
            z = z_cyl_min;
        }
        z = (z as f64 - c.dz) as f32;
        // side 1: x = x1, upwards
        let mut ntemp = self.nn();
        for k in l_start..=l_finish {
            z = (z as f64 + c.dz) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, k == l_start, k == l_finish);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
            ntemp = self.nn();
        }
        // side 2: top, rightwards
        x = (x as f64 - c.dx) as f32;
        for i in n_start..=n_finish {
            x = (x as f64 + c.dx) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, i == n_start, i == n_finish);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
            ntemp = self.nn();
        }
        // side 3: x = x2, downwards
        z = (z as f64 + c.dz) as f32;
        for k in l_start..=l_finish {
            z = (z as f64 - c.dz) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, k == l_start, k == l_finish);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
            ntemp = self.nn();
        }
        // side 4: bottom, leftwards
        x = (x as f64 + c.dx) as f32;
        for i in n_start..=n_finish {
            x = (x as f64 - c.dx) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, i == n_start, i == n_finish);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
        }
        let nb_fb = self.nn();
        self.logln(format!(
            "  floating body {num_fb} (square {xd} x {zd}): particles {start}..{nb_fb}"
        ));
        self.bodies.push(BodyShape {
            kind: 1,
            angle,
            box_xc: xc,
            box_zc: zc,
            x_dim: xd,
            z_dim: zd,
            x_cyl_min,
            z_cyl_min,
            ..Default::default()
        });
        self.body_recs.push(BodyRec {
            num_fb,
            big_mass: mass,
            big_inertia_yy: inertia,
            x_dim: xd,
            z_dim: zd,
            cylinder_density: dens,
            specific_weight: fb.specific_weight,
            friction_coeff: fb.friction_coeff,
            box_xc: xc,
            box_zc: zc,
            big_u: fb.u,
            big_w: fb.w,
            big_omega: fb.omega,
            nb_fb,
        });
    }

    fn antifer(&mut self, c: &Consts, fb: &FloatingBody, bottom0: f32, top0: f32, height0: f32) {
        let num_fb = self.bodies.len() as i32 + 1;
        let angle = Self::angle(c, fb.angle_deg);
        let height_ratio = height0 / bottom0;
        let x_ratio = 0.5 * (1.0 - top0 / bottom0);
        let xd = bottom0;
        let zd = height0;
        let x_cyl_min0 = fb.x_bottom_left;
        let z_cyl_min0 = fb.z_bottom_left;
        let n_start_top = nint(((x_cyl_min0 + x_ratio * bottom0) as f64) / c.dx);
        let n_finish_top = nint(((x_cyl_min0 + xd - x_ratio * bottom0) as f64) / c.dx);
        let n_start_bottom = nint(x_cyl_min0 as f64 / c.dx);
        let n_finish_bottom = nint((x_cyl_min0 + bottom0) as f64 / c.dx);
        let l_start = nint(z_cyl_min0 as f64 / c.dz);
        let l_finish = nint((z_cyl_min0 + height0) as f64 / c.dz);
        // sizes snapped to whole dx, dz
        let bottom = ((n_finish_bottom - n_start_bottom) as f64 * c.dx) as f32;
        let top = ((n_finish_top - n_start_top) as f64 * c.dx) as f32;
        let height = ((l_finish - l_start) as f64 * c.dz) as f32;
        let x_cyl_min = (n_start_bottom as f64 * c.dx) as f32;
        let z_cyl_min = (l_start as f64 * c.dz) as f32;

        let dens = c.rho0 * fb.specific_weight;
        let mass = ((dens * 0.5) * height) * (bottom + top);
        let (a, b, h) = (top, bottom, height);
        let a2 = a * a;
        let b2 = b * b;
        let h2 = h * h;
        let ab = a * b;
        let sum = 16.0 * h2 * ab
            + 4.0 * h2 * b2
            + 4.0 * h2 * a2
            + 3.0 * a2 * a2
            + 6.0 * a2 * b2
            + 6.0 * ab * a
            + 6.0 * ab * b
            + 3.0 * b2 * b2;
        let mut inertia = (dens * sum) / (144.0 * (a + b));
        let cog_z_ratio = (2.0 * top + bottom) / (3.0 * (bottom + top));
        let x_cog = 0.5 * bottom;
        let z_cog = height * cog_z_ratio;
        let (ca, sa) = (angle.cos(), angle.sin());
        let mut xc = x_cyl_min + x_cog * ca - z_cog * sa;
        let mut zc = z_cyl_min + x_cog * sa + z_cog * ca;
        xc += fb.x_diff;
        zc += fb.z_diff;
        inertia += mass * (fb.x_diff * fb.x_diff + fb.z_diff * fb.z_diff);

        let start = self.nn() + 1;
        let e = Emit {
            xc: x_cyl_min,
            zc: z_cyl_min,
            cos: ca,
            sin: sa,
            gx: xc,
            gz: zc,
            u: fb.u,
            w: fb.w,
            omega: fb.omega,
        };
        let ibc1 = c.ibc == 1;
        let step = (x_ratio * bottom) / ((l_finish - l_start) as f32);
        let mut x = (n_start_bottom as f64 * c.dx - step as f64) as f32;
        let mut z = ((l_start - 1) as f64 * c.dz) as f32;
        // side 1: slanted, upwards
        let mut ntemp = self.nn();
        for k in l_start..=l_finish {
            x += step;
            z = (z as f64 + c.dz) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, k == l_start, k == l_finish);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
            ntemp = self.nn();
        }
        // side 2: top
        x = (x as f64 - c.dx) as f32;
        for i in n_start_top..=n_finish_top {
            x = (x as f64 + c.dx) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, i == n_start_top, i == n_finish_top);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
            ntemp = self.nn();
        }
        // side 3: slanted, downwards
        x -= step;
        z = (z as f64 + c.dz) as f32;
        for k in (l_start..=l_finish).rev() {
            x += step;
            z = (z as f64 - c.dz) as f32;
            let nn = self.emit(&e, x, z);
            if ibc1 {
                self.ptr_forward(nn, k == l_start, k == l_finish);
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
            ntemp = self.nn();
        }
        // side 4: bottom, leftwards, only right of the corner
        x = (x as f64 + c.dx) as f32;
        for i in (n_start_bottom..=n_finish_bottom).rev() {
            x = (x as f64 - c.dx) as f32;
            if x > x_cyl_min {
                let nn = self.emit(&e, x, z);
                if ibc1 {
                    self.ptr_forward(nn, i == n_start_bottom, i == n_finish_bottom);
                }
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
        }
        let nb_fb = self.nn();
        self.logln(format!(
            "  floating body {num_fb} (Antifer, bottom {bottom}, top {top}, height {height}): particles {start}..{nb_fb}"
        ));
        self.bodies.push(BodyShape {
            kind: 2,
            angle,
            box_xc: xc,
            box_zc: zc,
            x_dim: xd,
            z_dim: zd,
            x_cyl_min,
            z_cyl_min,
            antifer_bottom: bottom,
            antifer_height: height,
            antifer_x_ratio: x_ratio,
            antifer_height_ratio: height_ratio,
        });
        self.body_recs.push(BodyRec {
            num_fb,
            big_mass: mass,
            big_inertia_yy: inertia,
            x_dim: xd,
            z_dim: zd,
            cylinder_density: dens,
            specific_weight: fb.specific_weight,
            friction_coeff: fb.friction_coeff,
            box_xc: xc,
            box_zc: zc,
            big_u: fb.u,
            big_w: fb.w,
            big_omega: fb.omega,
            nb_fb,
        });
    }
}
