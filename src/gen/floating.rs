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

impl Emit {
    /// Points of body `fb` rotated by the angle of `(cos, sin)` about `(xc, zc)`, moving with
    /// the body's velocity about its centre of gravity `(gx, gz)`.
    fn new(
        fb: &FloatingBody,
        (xc, zc): (f32, f32),
        (cos, sin): (f32, f32),
        (gx, gz): (f32, f32),
    ) -> Self {
        Emit {
            xc,
            zc,
            cos,
            sin,
            gx,
            gz,
            u: fb.u,
            w: fb.w,
            omega: fb.omega,
        }
    }
}

/// `v + d` in double precision, rounded back to REAL (the generator's coordinate steps).
fn add(v: f32, d: f64) -> f32 {
    (v as f64 + d) as f32
}

impl BodyShape {
    /// A body's box: its angle, centre, sizes and lower corner (the kind and the Antifer's
    /// proportions left at 0).
    fn boxed(angle: f32, centre: [f32; 2], dims: [f32; 2], min: [f32; 2]) -> BodyShape {
        BodyShape {
            angle,
            box_xc: centre[0],
            box_zc: centre[1],
            x_dim: dims[0],
            z_dim: dims[1],
            x_cyl_min: min[0],
            z_cyl_min: min[1],
            ..Default::default()
        }
    }
}

impl State {
    /// One face of a body: for each `k` of `ks`, `advance` moves the point `at`, which is
    /// emitted if `keep(x)`; with Monaghan's boundary (`ibc1`) the face's particles are chained
    /// (`ends` are the indices of the face's two ends).
    #[allow(clippy::too_many_arguments)]
    fn face(
        &mut self,
        e: &Emit,
        ibc1: bool,
        ks: impl Iterator<Item = i32>,
        ends: (i32, i32),
        at: &mut (f32, f32),
        advance: impl Fn(&mut (f32, f32)),
        keep: impl Fn(f32) -> bool,
    ) {
        let ntemp = self.nn();
        for k in ks {
            advance(at);
            if keep(at.0) {
                let nn = self.emit(e, at.0, at.1);
                if ibc1 {
                    self.ptr_forward(nn, k == ends.0, k == ends.1);
                }
            }
        }
        if ibc1 {
            self.ptr_face_ends(ntemp);
        }
    }

    /// Records the body (its shape for the later fluid filling, and its line of the
    /// floating-body file), `nb_fb` being its last particle.
    fn finish_body(&mut self, fb: &FloatingBody, shape: BodyShape, mass_inertia_dens: [f32; 3]) {
        let [mass, inertia, dens] = mass_inertia_dens;
        let nb_fb = self.nn();
        self.body_recs.push(BodyRec {
            num_fb: self.bodies.len() as i32 + 1,
            big_mass: mass,
            big_inertia_yy: inertia,
            x_dim: shape.x_dim,
            z_dim: shape.z_dim,
            cylinder_density: dens,
            specific_weight: fb.specific_weight,
            friction_coeff: fb.friction_coeff,
            box_xc: shape.box_xc,
            box_zc: shape.box_zc,
            big_u: fb.u,
            big_w: fb.w,
            big_omega: fb.omega,
            nb_fb,
        });
        self.bodies.push(shape);
    }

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
        let e = Emit::new(fb, (xc, zc), (angle.cos(), angle.sin()), (xc, zc));
        let ibc1 = c.ibc == 1;
        let x = ((n_start - 1) as f64 * c.dx) as f32;
        let mut z = ((l_start - 1) as f64 * c.dz) as f32;
        if z < z_cyl_min {
            z = z_cyl_min;
        }
        let mut at = (x, add(z, -c.dz));
        let (dx, dz) = (c.dx, c.dz);
        let all = |_: f32| true;
        let up = |a: &mut (f32, f32)| a.1 = add(a.1, dz);
        let right = |a: &mut (f32, f32)| a.0 = add(a.0, dx);
        let down = |a: &mut (f32, f32)| a.1 = add(a.1, -dz);
        let left = |a: &mut (f32, f32)| a.0 = add(a.0, -dx);
        let (ls, lf, ns, nf) = (l_start, l_finish, n_start, n_finish);
        // side 1: x = x1, upwards
        self.face(&e, ibc1, ls..=lf, (ls, lf), &mut at, up, all);
        // side 2: top, rightwards
        at.0 = add(at.0, -dx);
        self.face(&e, ibc1, ns..=nf, (ns, nf), &mut at, right, all);
        // side 3: x = x2, downwards
        at.1 = add(at.1, dz);
        self.face(&e, ibc1, ls..=lf, (ls, lf), &mut at, down, all);
        // side 4: bottom, leftwards
        at.0 = add(at.0, dx);
        self.face(&e, ibc1, ns..=nf, (ns, nf), &mut at, left, all);
        let nb_fb = self.nn();
        self.logln(format!(
            "  floating body {num_fb} (square {xd} x {zd}): particles {start}..{nb_fb}"
        ));
        let shape = BodyShape {
            kind: 1,
            ..BodyShape::boxed(angle, [xc, zc], [xd, zd], [x_cyl_min, z_cyl_min])
        };
        self.finish_body(fb, shape, [mass, inertia, dens]);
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
        let e = Emit::new(fb, (x_cyl_min, z_cyl_min), (ca, sa), (xc, zc));
        let ibc1 = c.ibc == 1;
        let step = (x_ratio * bottom) / ((l_finish - l_start) as f32);
        let x = (n_start_bottom as f64 * c.dx - step as f64) as f32;
        let mut at = (x, ((l_start - 1) as f64 * c.dz) as f32);
        let (dx, dz) = (c.dx, c.dz);
        let all = |_: f32| true;
        let (ls, lf) = (l_start, l_finish);
        // side 1: slanted, upwards
        let up = |a: &mut (f32, f32)| {
            a.0 += step;
            a.1 = add(a.1, dz);
        };
        self.face(&e, ibc1, ls..=lf, (ls, lf), &mut at, up, all);
        // side 2: top
        at.0 = add(at.0, -dx);
        let (ns, nf) = (n_start_top, n_finish_top);
        let right = |a: &mut (f32, f32)| a.0 = add(a.0, dx);
        self.face(&e, ibc1, ns..=nf, (ns, nf), &mut at, right, all);
        // side 3: slanted, downwards
        at.0 -= step;
        at.1 = add(at.1, dz);
        let down = |a: &mut (f32, f32)| {
            a.0 += step;
            a.1 = add(a.1, -dz);
        };
        self.face(&e, ibc1, (ls..=lf).rev(), (ls, lf), &mut at, down, all);
        // side 4: bottom, leftwards, only right of the corner
        at.0 = add(at.0, dx);
        let (ns, nf) = (n_start_bottom, n_finish_bottom);
        let left = |a: &mut (f32, f32)| a.0 = add(a.0, -dx);
        let inside = |x: f32| x > x_cyl_min;
        self.face(&e, ibc1, (ns..=nf).rev(), (ns, nf), &mut at, left, inside);
        let nb_fb = self.nn();
        self.logln(format!(
            "  floating body {num_fb} (Antifer, bottom {bottom}, top {top}, height {height}): particles {start}..{nb_fb}"
        ));
        let shape = BodyShape {
            kind: 2,
            antifer_bottom: bottom,
            antifer_height: height,
            antifer_x_ratio: x_ratio,
            antifer_height_ratio: height_ratio,
            ..BodyShape::boxed(angle, [xc, zc], [xd, zd], [x_cyl_min, z_cyl_min])
        };
        self.finish_body(fb, shape, [mass, inertia, dens]);
    }
}
