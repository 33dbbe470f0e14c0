//! `variable_time_step_2D.f`: the CFL step from the largest acceleration (raw `ac` value, no
//! gravity; ties go to the later particle), the largest sound speed and `visc_dt`.

use super::par::PAR_MIN;
use super::particles::{Acc, Particle};
use super::real::Real;
use rayon::prelude::*;

/// `(dt_1, dt_2, dt_new)`.
pub struct StepSizes {
    pub dt_1: f32,
    pub dt_2: f32,
    pub dt_new: f32,
}

/// Inputs besides the particles.
pub struct VtsParams {
    pub nb: usize,
    /// start of the fluid loop, 0-based (nb+1 in Fortran for both boundary kinds)
    pub nstart_vts: usize,
    /// floating bodies present (num_FB > 0): their particles nbfm..nb take part
    pub nbfm_bodies: Option<usize>,
    pub grx: f32,
    pub grz: f32,
    pub h: f32,
    pub cfl: f32,
    pub visc_dt: f32,
}

pub fn variable_time_step<K: Real>(p: &[Particle<K>], acc: &[Acc], v: &VtsParams) -> StepSizes {
    // The fluid's largest acceleration (the last particle that has it) and sound speed, on all
    // threads: blocks in particle order, joined so that the later block wins a tie, give the
    // serial loop's values (a NaN never wins; the two maxima start at -1000).
    let none = (-1000.0f32, -1000i64, -1000.0f32);
    let n0 = v.nstart_vts.min(p.len());
    let (mut fa_max, mut i_fa, mut cs_max) = p[n0..]
        .par_iter()
        .zip(&acc[n0..])
        .enumerate()
        .with_min_len(PAR_MIN)
        .fold(
            || none,
            |(fa_max, i_fa, cs_max), (k, (q, a))| {
                let fa = (a.ax * a.ax + a.az * a.az).sqrt();
                let (fa_max, i_fa) = if fa >= fa_max {
                    (fa, (n0 + k) as i64)
                } else {
                    (fa_max, i_fa)
                };
                (fa_max, i_fa, if q.cs >= cs_max { q.cs } else { cs_max })
            },
        )
        .reduce(
            || none,
            |a, b| {
                let (fa_max, i_fa) = if b.0 >= a.0 { (b.0, b.1) } else { (a.0, a.1) };
                (fa_max, i_fa, if b.2 >= a.2 { b.2 } else { a.2 })
            },
        );
    if let Some(nbfm) = v.nbfm_bodies {
        for i in nbfm..v.nb {
            let a = &acc[i];
            let fa = (a.ax * a.ax + a.az * a.az).sqrt() / p[i].pm;
            if fa >= fa_max {
                i_fa = i as i64;
                fa_max = fa;
            }
            if p[i].cs >= cs_max {
                cs_max = p[i].cs;
            }
            let vel = (p[i].u * p[i].u + p[i].w * p[i].w).sqrt();
            if vel >= cs_max {
                cs_max = vel;
            }
        }
        // the Fortran's i_fa is 1-based: "not > 0" means no particle
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN counts as "not > 0"
        if !(fa_max.abs() > 0.0) {
            i_fa = -1;
        }
    }
    let fs = if i_fa >= 0 {
        let a = &acc[i_fa as usize];
        let x = a.ax + v.grx;
        let z = a.az + v.grz;
        (x * x + z * z).powf(0.25)
    } else {
        (v.grx * v.grx + v.grz * v.grz).powf(0.25)
    };
    let dt_1 = v.h.sqrt() / fs;
    let dt_2 = if cs_max > 0.0 {
        v.h / (cs_max + v.h * v.visc_dt)
    } else {
        dt_1
    };
    let m = if dt_2 < dt_1 { dt_2 } else { dt_1 };
    StepSizes {
        dt_1,
        dt_2,
        dt_new: v.cfl * m,
    }
}
