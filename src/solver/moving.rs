//! `movingObjects_2D.f`: the prescribed movers (gate now; paddle, wedge and the rigid bodies
//! hook in here), called after the predictor (`i_mid_point = 0`) and the corrector (1).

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

/// The movers that run after the corrector (`movingObjects(1)`), in the Fortran's order.
pub fn moving_objects_1<K: Real>(
    p: &mut [Particle<K>],
    gate: Option<&GateRecord>,
    time: f32,
    dt: f32,
    zmax_ini: f32,
) {
    if let Some(g) = gate {
        moving_gate(p, g, time, dt, zmax_ini);
    }
}
