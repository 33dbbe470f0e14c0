//! The generator's working state: the particle arrays and the values the Fortran keeps in its
//! COMMON blocks (paddle, wedge, trapezoids, floating bodies), plus the records of the side files.
//!
//! Particle indices are 1-based in every routine, as in SPHYSICSgen_2D (`nn` is the index of the
//! particle just created).

use super::output::{BodyRec, GateRec, ObstacleRec, WavemakerRec};

/// Values fixed before the geometry is generated (program body and geometry header).
#[derive(Debug, Clone)]
pub(crate) struct Consts {
    pub g: f32,
    pub pi: f32,
    pub rho0: f32,
    pub gamma: f32,
    pub expont: f32,
    pub b: f32,
    pub ibc: i32,
    pub dx: f64,
    pub dz: f64,
    pub lattice: i32,
    pub vnorm_mass: f32,
    pub h_swl: f32,
    pub periodic: [i32; 3],
    /// 1 BOX, 2 BEACH
    pub geometry: i32,
    /// length of the flat bed (BEACH); 0 in a BOX
    pub vlx1: f32,
}

/// What `fill_part` needs to know of a floating body (COMMON /rigidbody/).
#[derive(Debug, Clone, Default)]
pub(crate) struct BodyShape {
    /// 1 square, 2 Antifer
    pub kind: i32,
    pub angle: f32,
    pub box_xc: f32,
    pub box_zc: f32,
    pub x_dim: f32,
    pub z_dim: f32,
    pub x_cyl_min: f32,
    pub z_cyl_min: f32,
    pub antifer_bottom: f32,
    pub antifer_height: f32,
    pub antifer_x_ratio: f32,
    pub antifer_height_ratio: f32,
}

/// The bounds a fill routine leaves in the caller's `XXmin, XXmax, ZZmin, ZZmax` (used by
/// `correct_p_boundaries`). Bounds never assigned are 0, as the Fortran's untouched locals are
/// in practice (a BEACH solitary wave without fill regions then matches the gfortran build).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Region {
    pub xx_min: f64,
    pub xx_max: f64,
    pub zz_min: f64,
    pub zz_max: f64,
}

impl Default for Region {
    fn default() -> Self {
        Region {
            xx_min: 0.0,
            xx_max: 0.0,
            zz_min: 0.0,
            zz_max: 0.0,
        }
    }
}

#[derive(Debug, Default)]
pub(crate) struct State {
    pub xp: Vec<f64>,
    pub zp: Vec<f64>,
    pub up: Vec<f32>,
    pub wp: Vec<f32>,
    pub rhop: Vec<f32>,
    pub p: Vec<f32>,
    pub pm: Vec<f32>,
    /// `iBP_Pointer_Info(:,3:4)`: (i-1, i+1) neighbours for IBC=1 normals; (0,0) = unassigned.
    /// May run ahead of the particle arrays (the Fortran sometimes sets the next index).
    pub ptr: Vec<[i32; 2]>,

    pub i_obstacle_shape: i32,
    pub trapezoids: Vec<[(f32, f32); 4]>,

    // COMMON /Wavemaker_var/
    pub iopt_wavemaker: i32,
    pub i_paddle_type: i32,
    pub x_paddle_centre: f32,
    pub paddle_swl: f32,
    pub flap_length: f32,
    pub stroke: f32,
    pub x_paddle_start_3: f32,
    pub a_wavemaker: Vec<f32>,

    // COMMON /RaichlenWedge_Vars/
    pub iopt_wedge: i32,
    pub block_xstart: f32,
    pub block_xfinish: f32,
    pub block_top: f32,

    pub bodies: Vec<BodyShape>,

    pub nbf: i32,
    pub nbfm: i32,
    pub nb: i32,
    pub np: i32,

    // side-file records
    pub obstacle_recs: Vec<ObstacleRec>,
    pub gate_recs: Vec<GateRec>,
    pub wavemaker_recs: Vec<WavemakerRec>,
    pub body_recs: Vec<BodyRec>,
    pub bslope: Option<f32>,
    pub wedge_positions: Vec<(f64, f64)>,

    /// the readable log
    pub log: String,
}

impl State {
    /// Number of particles created so far (`nn`).
    pub fn nn(&self) -> i32 {
        self.xp.len() as i32
    }

    /// `pos_veloc` for the next particle; returns its 1-based index.
    pub fn push(&mut self, x: f64, z: f64, u: f32, w: f32) -> i32 {
        self.xp.push(x);
        self.zp.push(z);
        self.up.push(u);
        self.wp.push(w);
        self.rhop.push(0.0);
        self.p.push(0.0);
        self.pm.push(0.0);
        if self.ptr.len() < self.xp.len() {
            self.ptr.push([0, 0]);
        }
        self.nn()
    }

    /// `pos_veloc` with zero velocity.
    pub fn put(&mut self, x: f64, z: f64) -> i32 {
        self.push(x, z, 0.0, 0.0)
    }

    /// `iBP_Pointer_Info(n,3) = minus; iBP_Pointer_Info(n,4) = plus`.
    pub fn set_ptr(&mut self, n: i32, minus: i32, plus: i32) {
        if n < 1 {
            return;
        }
        let i = (n - 1) as usize;
        if self.ptr.len() <= i {
            self.ptr.resize(i + 1, [0, 0]);
        }
        self.ptr[i] = [minus, plus];
    }

    /// The usual (i-1, i+1) pointers of a one-layer face: first (nn, nn+1), last (nn-1, nn),
    /// otherwise (nn-1, nn+1).
    pub fn ptr_forward(&mut self, nn: i32, first: bool, last: bool) {
        if first {
            self.set_ptr(nn, nn, nn + 1);
        } else if last {
            self.set_ptr(nn, nn - 1, nn);
        } else {
            self.set_ptr(nn, nn - 1, nn + 1);
        }
    }

    /// The reversed pointers: first (nn+1, nn), last (nn, nn-1), otherwise (nn+1, nn-1).
    pub fn ptr_backward(&mut self, nn: i32, first: bool, last: bool) {
        if first {
            self.set_ptr(nn, nn + 1, nn);
        } else if last {
            self.set_ptr(nn, nn, nn - 1);
        } else {
            self.set_ptr(nn, nn + 1, nn - 1);
        }
    }

    /// The corner fix-up some IBC=1 routines apply after a face: first particle of the face
    /// (ntemp+1) gets (ntemp+1, ntemp+2), the last (nn) gets (nn-1, nn).
    pub fn ptr_face_ends(&mut self, ntemp: i32) {
        let nn = self.nn();
        self.set_ptr(ntemp + 1, ntemp + 1, ntemp + 2);
        self.set_ptr(nn, nn - 1, nn);
    }

    pub fn logln(&mut self, s: impl AsRef<str>) {
        self.log.push_str(s.as_ref());
        self.log.push('\n');
    }
}

/// Fortran `NINT` (round half away from zero).
pub(crate) fn nint(x: f64) -> i32 {
    x.round() as i32
}

/// Fortran `INT` (truncation toward zero).
pub(crate) fn int(x: f64) -> i32 {
    x.trunc() as i32
}

/// `REAL(i)` of an integer: the f32 nearest to it.
pub(crate) fn r4(i: i32) -> f32 {
    i as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_rounding() {
        assert_eq!(nint(2.5), 3);
        assert_eq!(nint(-2.5), -3);
        assert_eq!(nint(133.33), 133);
        assert_eq!(int(-0.5), 0);
        assert_eq!(int(1.99), 1);
    }

    #[test]
    fn pointers_may_run_ahead_of_particles() {
        let mut st = State::default();
        st.put(0.0, 0.0);
        st.ptr_face_ends(1);
        assert_eq!(st.ptr, vec![[0, 1], [2, 3]]);
        // the next particle keeps the pointer set in advance
        st.put(1.0, 0.0);
        assert_eq!(st.ptr[1], [2, 3]);
    }
}
