//! The generator's files, as text: side-file records and their legacy layout (SPEC §2.5–2.9).

use legacy_format::fortran::{char_n, e16_8_f32, e18_10_f64, i_w, push_list_line, Item};

/// One rectangular obstacle's 8 lines in `obstacle`.
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleRec {
    pub iopt_obst: i32,
    pub xx_min: f64,
    pub xx_max: f64,
    pub yy_min: f32,
    pub yy_max: f32,
    pub zz_inf: f32,
    pub zz_max: f64,
    pub slope: f32,
}

/// One gate's record in `gate`.
#[derive(Debug, Clone, PartialEq)]
pub struct GateRec {
    pub ngate_ini: i32,
    pub ngate_end: i32,
    pub vx_gate: f32,
    pub vz_gate: f32,
    pub t_gate: f32,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FreqRec {
    pub a: f32,
    pub period: f32,
    pub phase: f32,
    pub tw_initial: f32,
}

/// One paddle's record in `wavemaker`.
#[derive(Debug, Clone, PartialEq)]
pub struct WavemakerRec {
    pub i_paddle_type: i32,
    pub nwavemaker_ini: i32,
    pub nwavemaker_end: i32,
    pub x_paddle_centre: f32,
    pub x_paddle_start: f32,
    pub paddle_swl: f32,
    pub flap_length: f32,
    pub stroke: f32,
    pub t_wavemaker: f32,
    pub file_name: String,
    pub freqs: Vec<FreqRec>,
}

/// One body's 10 lines in `Floating_Bodies.txt`.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyRec {
    pub num_fb: i32,
    pub big_mass: f32,
    pub big_inertia_yy: f32,
    pub x_dim: f32,
    pub z_dim: f32,
    pub cylinder_density: f32,
    pub specific_weight: f32,
    pub friction_coeff: f32,
    pub box_xc: f32,
    pub box_zc: f32,
    pub big_u: f32,
    pub big_w: f32,
    pub big_omega: f32,
    pub nb_fb: i32,
}

/// One NORMALS.init record.
#[derive(Debug, Clone, PartialEq)]
pub struct NormalRec {
    pub xnb: f32,
    pub znb: f32,
    pub i: i32,
    pub zero: i32,
    pub minus: i32,
    pub plus: i32,
    pub bx: f32,
    pub bz: f32,
}

pub fn matlabin_text(np: i32, vlx: f32, vly: f32, vlz: f32, out: f32, nb: i32, nbf: i32) -> String {
    let mut s = String::new();
    push_list_line(&mut s, &[Item::I(np)]);
    push_list_line(&mut s, &[Item::R4(vlx)]);
    push_list_line(&mut s, &[Item::R4(vly)]);
    push_list_line(&mut s, &[Item::R4(vlz)]);
    push_list_line(&mut s, &[Item::R4(out)]);
    push_list_line(&mut s, &[Item::I(nb)]);
    push_list_line(&mut s, &[Item::I(nbf)]);
    s
}

pub fn obstacle_text(first: i32, recs: &[ObstacleRec]) -> String {
    let mut s = String::new();
    push_list_line(&mut s, &[Item::I(first)]);
    for r in recs {
        push_list_line(&mut s, &[Item::I(r.iopt_obst)]);
        push_list_line(&mut s, &[Item::R8(r.xx_min)]);
        push_list_line(&mut s, &[Item::R8(r.xx_max)]);
        push_list_line(&mut s, &[Item::R4(r.yy_min)]);
        push_list_line(&mut s, &[Item::R4(r.yy_max)]);
        push_list_line(&mut s, &[Item::R4(r.zz_inf)]);
        push_list_line(&mut s, &[Item::R8(r.zz_max)]);
        push_list_line(&mut s, &[Item::R4(r.slope)]);
    }
    s
}

pub fn gate_text(first: i32, recs: &[GateRec]) -> String {
    let mut s = String::new();
    push_list_line(&mut s, &[Item::I(first)]);
    for r in recs {
        push_list_line(&mut s, &[Item::I(r.ngate_ini)]);
        push_list_line(&mut s, &[Item::I(r.ngate_end)]);
        push_list_line(&mut s, &[Item::R4(r.vx_gate), Item::R4(r.vz_gate)]);
        push_list_line(&mut s, &[Item::R4(r.t_gate)]);
    }
    s
}

pub fn wavemaker_text(first: i32, recs: &[WavemakerRec]) -> String {
    let mut s = String::new();
    push_list_line(&mut s, &[Item::I(first)]);
    for r in recs {
        push_list_line(&mut s, &[Item::I(r.i_paddle_type)]);
        push_list_line(&mut s, &[Item::I(r.nwavemaker_ini)]);
        push_list_line(&mut s, &[Item::I(r.nwavemaker_end)]);
        for v in [
            r.x_paddle_centre,
            r.x_paddle_start,
            r.paddle_swl,
            r.flap_length,
            r.stroke,
            r.t_wavemaker,
        ] {
            push_list_line(&mut s, &[Item::R4(v)]);
        }
        let name = char_n(&r.file_name, 40);
        push_list_line(&mut s, &[Item::S(&name)]);
        push_list_line(&mut s, &[Item::I(r.freqs.len() as i32)]);
        for f in &r.freqs {
            for v in [f.a, f.period, f.phase, f.tw_initial] {
                push_list_line(&mut s, &[Item::R4(v)]);
            }
        }
    }
    s
}

pub fn floating_text(first: i32, nbfm: i32, recs: &[BodyRec]) -> String {
    let mut s = String::new();
    push_list_line(&mut s, &[Item::I(first)]);
    push_list_line(&mut s, &[Item::I(nbfm)]);
    for r in recs {
        push_list_line(&mut s, &[Item::I(r.num_fb)]);
        push_list_line(&mut s, &[Item::R4(r.big_mass)]);
        push_list_line(&mut s, &[Item::R4(r.big_inertia_yy)]);
        push_list_line(&mut s, &[Item::R4(r.x_dim), Item::R4(r.z_dim)]);
        push_list_line(&mut s, &[Item::R4(r.cylinder_density)]);
        push_list_line(&mut s, &[Item::R4(r.specific_weight)]);
        push_list_line(&mut s, &[Item::R4(r.friction_coeff)]);
        push_list_line(&mut s, &[Item::R4(r.box_xc), Item::R4(r.box_zc)]);
        push_list_line(
            &mut s,
            &[Item::R4(r.big_u), Item::R4(r.big_w), Item::R4(r.big_omega)],
        );
        push_list_line(&mut s, &[Item::I(r.nb_fb)]);
    }
    s
}

pub fn tsunami_text(iopt_wedge: i32, bslope: Option<f32>) -> String {
    let mut s = String::new();
    push_list_line(&mut s, &[Item::I(iopt_wedge)]);
    if let Some(b) = bslope {
        push_list_line(&mut s, &[Item::R4(b)]);
    }
    s
}

pub fn normals_text(recs: &[NormalRec]) -> String {
    let mut s = String::with_capacity(recs.len() * 97);
    for r in recs {
        for v in [r.xnb, r.znb] {
            s.push_str(&e16_8_f32(v));
            s.push(' ');
        }
        for n in [r.i, r.zero, r.minus, r.plus] {
            s.push_str(&i_w(n as i64, 6));
            s.push(' ');
        }
        for v in [r.bx, r.bz] {
            s.push_str(&e16_8_f32(v));
            s.push(' ');
        }
        s.push('\n');
    }
    s
}

pub fn benchmark_positions_text(pos: &[(f64, f64)]) -> String {
    let mut s = String::with_capacity(pos.len() * 37);
    for &(x, z) in pos {
        s.push_str(&e18_10_f64(x));
        s.push_str(&e18_10_f64(z));
        s.push('\n');
    }
    s
}

/// RESTART for a new run with checkpointing: `(I8,E16.8,I8,E16.8)` of 0, 0.0, 0, dt.
pub fn restart_text(dt: f32) -> String {
    format!(
        "{}{}{}{}\n",
        i_w(0, 8),
        e16_8_f32(0.0),
        i_w(0, 8),
        e16_8_f32(dt)
    )
}

/// precision_kind.2D: `(A24,I2,A1)`.
pub fn precision_kind_text(kind: i32) -> String {
    format!("      parameter(kind_XZ={})\n", i_w(kind as i64, 2))
}
