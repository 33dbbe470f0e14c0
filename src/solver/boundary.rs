//! Boundary treatments: the pair interaction of `celij_BC_*`/`self_BC_*` (the two are
//! identical per pair). Dalrymple's dynamic boundary (IBC = 2) and Monaghan's repulsive
//! boundary (IBC = 1, `monaghanBC_2D.f`, with the normals of `updateNormals_2D.f`).

use super::ac::{AcCtx, Pair, Periodic};
use super::conservative::monaghan_conservative_pair;
use super::floating::monaghan_floating_pair;
use super::kernels::Kernel;
use super::pair::{csph_gradients, wall_visc, xsph_vorticity};
use super::particles::{pair_mut, Acc, Particle};
use super::real::Real;
use super::riemann::nc_fluid_pair;
use super::viscosity::{PairTerms, Viscosity};

/// A boundary treatment: how a pair that passed the neighbour test interacts.
pub trait BoundaryTreatment: Copy + Send + Sync + 'static {
    /// `iBC`
    const IBC: i32;
    /// boundary–boundary pairs are evaluated (floating-body variants)
    const BOUNDARY_PAIRS: bool = false;
    fn pair<K: Real, Kern: Kernel, V: Viscosity>(ctx: &mut AcCtx, p: &[Particle<K>], q: Pair<K>);
    /// A pair from `self` (within one cell); [`BoundaryTreatment::pair`] unless the variant's
    /// `self` and `celij` routines differ.
    #[inline(always)]
    fn pair_self<K: Real, Kern: Kernel, V: Viscosity>(
        ctx: &mut AcCtx,
        p: &[Particle<K>],
        q: Pair<K>,
    ) {
        Self::pair::<K, Kern, V>(ctx, p, q)
    }
}

/// The start of every pair interaction: kernel, averages, `visc_dt`, `p_v` (with the tensile
/// correction for the kernels that use it).
pub(crate) struct Prelude<K> {
    pub t: PairTerms<K>,
    pub wab: f32,
    pub p_v: f32,
}

#[inline(always)]
pub(crate) fn prelude<K: Real, Kern: Kernel>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
) -> Prelude<K> {
    let (i, j, drx, drz, rr2) = q.parts();
    let (pi, pj) = (&p[i], &p[j]);
    let c = ctx.c;
    let corr = &mut *ctx.corr;
    let (pre, vd) = prelude_of::<K, Kern>(c, pi, pj, drx, drz, rr2, |wab, frx, frz| {
        super::kernel_correction::kernel_correction(
            c.kcorr, corr, i, j, c.nb, wab, frx, frz, pi.pvol, pj.pvol,
        )
    });
    if vd > ctx.visc_dt {
        ctx.visc_dt = vd;
    }
    pre
}

/// [`prelude`] as a pure function of the pair: `corr` turns `(Wab, frx, frz)` into the
/// (corrected) gradients of i and j; returns the prelude and the pair's `visc_dt` candidate.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn prelude_of<K: Real, Kern: Kernel>(
    c: &super::ac::PairConsts,
    pi: &Particle<K>,
    pj: &Particle<K>,
    drx: K,
    drz: K,
    rr2: f32,
    corr: impl FnOnce(f32, f32, f32) -> (f32, f32, f32, f32),
) -> (Prelude<K>, f32) {
    let dux = pi.u - pj.u;
    let duz = pi.w - pj.w;
    let (wab, frx, frz) = Kern::eval(&c.kc, rr2, drx, drz);
    let (frxi, frzi, frxj, frzj) = corr(wab, frx, frz);
    let robar = 0.5 * (pi.rho + pj.rho);
    let one_over_rhobar = 2.0 / (pi.rho + pj.rho);
    let cbar = 0.5 * (pi.cs + pj.cs);
    let dot = (drx * K::from_f32(dux) + drz * K::from_f32(duz)).to_f32();
    let vd = dot / (rr2 + c.eta2);
    let mut p_v = pi.pr + pj.pr;
    if Kern::TENSILE {
        let mut fab = wab * c.kc.od_wdeltap;
        fab = fab * fab;
        fab = fab * fab;
        let ra = if pi.p > 0.0 {
            0.01 * pi.pr
        } else {
            0.2 * pi.pr.abs()
        };
        let rb = if pj.p > 0.0 {
            0.01 * pj.pr
        } else {
            0.2 * pj.pr.abs()
        };
        p_v += (ra + rb) * fab;
    }
    let pre = Prelude {
        t: PairTerms {
            dot,
            drx,
            drz,
            dux,
            duz,
            rr2,
            cbar,
            robar,
            one_over_rhobar,
            frxi,
            frzi,
            frxj,
            frzj,
            pmi: pi.pm,
            pmj: pj.pm,
        },
        wab,
        p_v,
    };
    (pre, vd)
}

/// Which fluid pair of [`pair_sums`]: every build's but one, or one of the two that the
/// Monaghan floating-body build's routines (`celij`/`self_BC_Monaghan_FloatingBodies_2D.f`)
/// differ in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FluidPair {
    /// the Dalrymple builds' and every other Monaghan build's
    Plain,
    /// the Monaghan floating-body `celij`: j's XSPH term weighed with `pm(j)`
    FloatingCelij,
    /// the Monaghan floating-body `self`: i's energy with j's viscous term (`term2j`)
    FloatingSelf,
}

/// Pressure, CSPH gradients, viscosity, energy, continuity, XSPH and vorticity of a pair
/// (the whole Dalrymple interaction, and Monaghan's fluid–fluid one, `variant` of it).
#[inline(always)]
pub(crate) fn full_pair<K: Real, V: Viscosity, const FB: bool>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    i: usize,
    j: usize,
    pre: &Prelude<K>,
    variant: FluidPair,
) {
    let (pi, pj) = (&p[i], &p[j]);
    let (ai, aj): (&mut Acc, &mut Acc) = pair_mut(ctx.acc, i, j);
    let (tau_i, tau_j) = (&ctx.tau[i], &ctx.tau[j]);
    let grads = if V::SPS {
        let (ci, cj) = pair_mut(ctx.corr, i, j);
        Some((&mut ci.grad, &mut cj.grad))
    } else {
        None
    };
    pair_sums::<K, V, FB>(
        ctx.c, ctx.vort, pi, pj, i, j, pre, ai, aj, grads, tau_i, tau_j, variant,
    );
}

/// [`full_pair`] as a pure function of the pair: the sums of i go into `ai`, those of j into
/// `aj` (the fast engine's gather passes a scratch `aj`); `grads`, the CSPH gradients of i and
/// j, are written by the SPS viscosity only (`None` otherwise).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn pair_sums<K: Real, V: Viscosity, const FB: bool>(
    c: &super::ac::PairConsts,
    vort: bool,
    pi: &Particle<K>,
    pj: &Particle<K>,
    i: usize,
    j: usize,
    pre: &Prelude<K>,
    ai: &mut Acc,
    aj: &mut Acc,
    grads: Option<(&mut [f32; 8], &mut [f32; 8])>,
    tau_i: &[f32; 3],
    tau_j: &[f32; 3],
    variant: FluidPair,
) {
    let t = &pre.t;
    let p_v = pre.p_v;
    let (pmi, pmj) = (t.pmi, t.pmj);
    let (frxi, frzi, frxj, frzj) = (t.frxi, t.frzi, t.frxj, t.frzj);
    let (dux, duz) = (t.dux, t.duz);
    if !FB {
        ai.ax -= (pmj * p_v) * frxi;
        ai.az -= (pmj * p_v) * frzi;
        aj.ax += (pmi * p_v) * frxj;
        aj.az += (pmi * p_v) * frzj;
    } else {
        // floating bodies: a body particle collects the force (times its own mass); the
        // fixed boundary none
        if i >= c.nb {
            ai.ax -= (pmj * p_v) * frxi;
            ai.az -= (pmj * p_v) * frzi;
        } else if i >= c.nbfm {
            ai.ax -= ((pmj * p_v) * frxi) * pmi;
            ai.az -= ((pmj * p_v) * frzi) * pmi;
        }
        if j >= c.nb {
            aj.ax += (pmi * p_v) * frxj;
            aj.az += (pmi * p_v) * frzj;
        } else if j >= c.nbfm {
            aj.ax += ((pmi * p_v) * frxj) * pmj;
            aj.az += ((pmi * p_v) * frzj) * pmj;
        }
    }
    if let (true, Some((gi, gj))) = (V::SPS, grads) {
        // gradients_calc (basic): the CSPH velocity gradients feed correct_SPS; the
        // density and energy gradients are only read by the Riemann variants.
        let d = [dux, duz, pi.rho - pj.rho, pi.te - pj.te];
        csph_gradients(gi, gj, t, pi.pvol, pj.pvol, d);
    }
    let (term2i, term2j) = V::pair(c, t, ai, aj, tau_i, tau_j);
    let (term2_ate_i, pm_xsph_j) = match variant {
        FluidPair::Plain => (term2i, pmi),
        FluidPair::FloatingCelij => (term2i, pmj),
        FluidPair::FloatingSelf => (term2j, pmi),
    };
    let term1i = (0.5 * p_v) * (frxi * dux + frzi * duz);
    let term1j = (0.5 * p_v) * (frxj * dux + frzj * duz);
    ai.ate += pmj * (term1i + term2_ate_i);
    aj.ate += pmi * (term1j + term2j);
    ai.ar += pmj * (dux * frxi + duz * frzi);
    aj.ar += pmi * (dux * frxj + duz * frzj);
    let vort = vort && i >= c.nb && j >= c.nb;
    xsph_vorticity(ai, aj, t, pre.wab, pm_xsph_j, pi.rho, pj.rho, vort);
}

/// 2: Dalrymple (dynamic boundary particles); with floating bodies (`FB`,
/// `celij/self_BC_Dalrymple_FloatingBodies_2D.f`) boundary–boundary pairs interact too, and
/// the pressure force on a body particle is a force.
#[derive(Debug, Clone, Copy)]
pub struct DalrympleBc<const FB: bool>;

/// 2, non-floating version.
pub type Dalrymple = DalrympleBc<false>;
/// 2 with floating bodies.
pub type DalrympleFloating = DalrympleBc<true>;

impl<const FB: bool> BoundaryTreatment for DalrympleBc<FB> {
    const IBC: i32 = 2;
    const BOUNDARY_PAIRS: bool = FB;
    #[inline(always)]
    fn pair<K: Real, Kern: Kernel, V: Viscosity>(ctx: &mut AcCtx, p: &[Particle<K>], q: Pair<K>) {
        let pre = prelude::<K, Kern>(ctx, p, q);
        full_pair::<K, V, FB>(ctx, p, q.i, q.j, &pre, FluidPair::Plain);
    }
}

/// Boundary-particle normals and tangents (common `/BP_Normals/`), 0-based, one per boundary
/// particle, with the neighbour pointers of NORMALS.init.
#[derive(Debug, Clone, Default)]
pub struct Normals {
    pub xnb: Vec<f32>,
    pub znb: Vec<f32>,
    pub xtb: Vec<f32>,
    pub ztb: Vec<f32>,
    /// `deltaptb(i,1..2)`: distance to the previous and the next boundary particle
    pub delta: Vec<[f32; 2]>,
    /// 0-based indices of the i-1 and i+1 neighbours
    pub minus: Vec<usize>,
    pub plus: Vec<usize>,
}

/// `updateNormals_2D(i_start, i_stop)` over the 0-based `range`. Positions are taken in f32
/// (the routine's locals are implicitly REAL).
pub fn update_normals<K: Real>(
    n: &mut Normals,
    p: &[Particle<K>],
    range: std::ops::Range<usize>,
    per: &Periodic,
    nbfm: usize,
    h: f32,
) {
    for i in range {
        let xp_i = p[i].x.to_f32();
        let zp_i = p[i].z.to_f32();
        let im = n.minus[i];
        let ip = n.plus[i];
        let (xm, zm) = (p[im].x.to_f32(), p[im].z.to_f32());
        let (xq, zq) = (p[ip].x.to_f32(), p[ip].z.to_f32());
        let (xprev, zprev, xnext, znext) = if i == im {
            (xp_i - (xq - xp_i), zp_i - (zq - zp_i), xq, zq)
        } else if i == ip {
            (xm, zm, xp_i + (xp_i - xm), zp_i + (zp_i - zm))
        } else {
            (xm, zm, xq, zq)
        };
        let mut dxn_forward = xnext - xp_i;
        let dzn_forward = znext - zp_i;
        let mut dxn_back = xp_i - xprev;
        let dzn_back = zp_i - zprev;
        if per.on && i >= nbfm {
            let wrap = |mut d: f32, xi: f32, xj: f32| {
                if d > per.seam {
                    let d1 = (per.xmax_d - xi as f64) as f32;
                    let d2 = (xj as f64 - per.xmin_d) as f32;
                    d = -(d1 + d2);
                }
                if -d > per.seam {
                    let d1 = (xi as f64 - per.xmin_d) as f32;
                    let d2 = (per.xmax_d - xj as f64) as f32;
                    d = d1 + d2;
                }
                d
            };
            dxn_forward = wrap(dxn_forward, xnext, xp_i);
            dxn_back = wrap(dxn_back, xp_i, xprev);
        }
        let rbn_back = (dxn_back * dxn_back + dzn_back * dzn_back).sqrt();
        let rbn_forward = (dxn_forward * dxn_forward + dzn_forward * dzn_forward).sqrt();
        let dzn = dzn_forward + dzn_back;
        let dxn = dxn_forward + dxn_back;
        let rb = dxn * dxn + dzn * dzn;
        n.xnb[i] = -dzn / rb.sqrt();
        n.znb[i] = dxn / rb.sqrt();
        n.xtb[i] = n.znb[i];
        n.ztb[i] = -n.xnb[i];
        n.delta[i][0] = if rbn_back.abs() > 0.0 {
            rbn_back
        } else {
            h * 1.0e-3
        };
        n.delta[i][1] = if rbn_forward.abs() > 0.0 {
            rbn_forward
        } else {
            h * 1.0e-3
        };
    }
}

/// Where fluid (or body) particle P stands against boundary particle W: W's normal, P's
/// normal distance `pdot3` and tangential offset `xpp`, the spacing `deltappt` on that side,
/// and `q`, the normal distance over 2h (a fraction of it behind the wall, h/1000 on it).
struct WallGeometry {
    xnb: f32,
    znb: f32,
    pdot3: f32,
    xpp: f32,
    deltappt: f32,
    q: f32,
}

/// [`WallGeometry`] of the pair `drx = x_W - x_P` against boundary particle `bp`.
#[inline(always)]
fn wall_geometry<K: Real>(
    c: &super::ac::PairConsts,
    n: &Normals,
    bp: usize,
    drx: K,
    drz: K,
) -> WallGeometry {
    let (xnb, znb) = (n.xnb[bp], n.znb[bp]);
    let pdot3 = (drx * K::from_f32(xnb) + drz * K::from_f32(znb)).to_f32();
    let drx_proj = (drx - K::from_f32(pdot3 * xnb)).to_f32();
    let drz_proj = (drz - K::from_f32(pdot3 * znb)).to_f32();
    let xpp = drx_proj * n.xtb[bp] + drz_proj * n.ztb[bp];
    let deltappt = if xpp > 0.0 {
        n.delta[bp][1]
    } else {
        n.delta[bp][0]
    };
    let q = if pdot3 > 0.0 {
        pdot3 * c.one_over_2h
    } else if pdot3 < 0.0 {
        (0.2 * pdot3.abs()) * c.one_over_2h
    } else {
        (c.h * 1.0e-3) * c.one_over_2h
    };
    WallGeometry {
        xnb,
        znb,
        pdot3,
        xpp,
        deltappt,
        q,
    }
}

/// The repulsion's strength for a fluid particle of sound speed `cs` moving at `u_normal`
/// towards the wall (`App`).
#[inline(always)]
fn fluid_app(c: &super::ac::PairConsts, cs: f32, u_normal: f32) -> f32 {
    if u_normal > 0.0 {
        (((0.01 * cs) * cs) * c.obc2 - (cs * u_normal) * c.obc) * c.one_over_h
    } else {
        (0.01 * ((cs * cs) * c.obc2)) * c.one_over_h
    }
}

/// The wall's dynamic head `(u² + w²)/(2|g| h_SWL)` of boundary particle `bw`.
#[inline(always)]
fn dyn_head<K>(c: &super::ac::PairConsts, bw: &Particle<K>) -> f32 {
    let (ub, wb) = (bw.u, bw.w);
    (ub * ub + wb * wb) / ((2.0 * c.grz.abs()) * c.h_swl)
}

/// `eps_z` for a fluid particle at height `zf` against wall particle `bw`.
#[inline(always)]
fn fluid_eps_z<K: Real>(c: &super::ac::PairConsts, bw: &Particle<K>, zf: K, dyn_head: f32) -> f32 {
    let eps_min: f32 = 0.02;
    let eps_z = (K::from_f32(1.0) - bw.z / K::from_f32(c.h_swl))
        .abs()
        .to_f32();
    if eps_z > 1.0 - eps_min {
        1.0
    } else if zf > K::from_f32(c.h_swl) {
        eps_min + dyn_head
    } else {
        (eps_min + eps_z) + dyn_head
    }
}

/// `eps_dyn`: the repulsion grows with the approach speed, up to twice its static value.
#[inline(always)]
fn eps_dyn(c: &super::ac::PairConsts, u_normal: f32) -> f32 {
    let e = if u_normal > 0.0 {
        0.0
    } else {
        (40.0 * u_normal.abs()) / c.cs0
    };
    if e > 1.0 {
        1.0
    } else {
        e
    }
}

/// The taper `(1 + cos(pi |xpp|/deltappt))/2` along the wall.
#[inline(always)]
fn taper(c: &super::ac::PairConsts, g: &WallGeometry) -> f32 {
    0.5 * (1.0 + ((c.pi * g.xpp.abs()) / g.deltappt).cos())
}

/// A particle `on` against boundary particle `wall`: the arguments of `monaghanBC(W, P, drx,
/// drz, dux, duz)`, with `drx, drz` and `dux, duz` the pair's differences as `on` sees them
/// (`x_on - x_wall`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Contact<K> {
    pub on: usize,
    pub wall: usize,
    pub drx: K,
    pub drz: K,
    pub dux: f32,
    pub duz: f32,
}

impl<K: Real> Contact<K> {
    /// Particle `i` of the pair against particle `j`.
    #[inline(always)]
    pub fn of(q: Pair<K>, t: &PairTerms<K>) -> Self {
        Contact {
            on: q.i,
            wall: q.j,
            drx: q.drx,
            drz: q.drz,
            dux: t.dux,
            duz: t.duz,
        }
    }

    /// The same pair the other way round: `wall` against `on`, the differences negated.
    #[inline(always)]
    pub fn reversed(self) -> Self {
        Contact {
            on: self.wall,
            wall: self.on,
            drx: -self.drx,
            drz: -self.drz,
            dux: -self.dux,
            duz: -self.duz,
        }
    }
}

/// `monaghanBC`: the repulsive force of boundary particle `k.wall` on fluid particle `k.on`.
#[inline(always)]
pub(crate) fn monaghan_bc<K: Real>(ctx: &AcCtx, p: &[Particle<K>], k: Contact<K>) -> (f32, f32) {
    let (fp, bp) = (k.on, k.wall);
    let c = ctx.c;
    let g = wall_geometry(c, ctx.normals, bp, k.drx, k.drz);
    let (q, pdot3) = (g.q, g.pdot3);
    if q < 1.0 && pdot3 > 0.0 && g.xpp.abs() < g.deltappt {
        let u_normal = k.dux * g.xnb + k.duz * g.znb;
        let app = fluid_app(c, p[fp].cs, u_normal);
        let eps_z = fluid_eps_z(c, &p[bp], p[fp].z, dyn_head(c, &p[bp]));
        let appc = app * (eps_z + eps_dyn(c, u_normal));
        let facp = taper(c, &g) * ((appc * (1.0 - q)) / q.sqrt());
        (g.xnb * facp, g.znb * facp)
    } else {
        (0.0, 0.0)
    }
}

/// 1: Monaghan's repulsive boundary, every build of it: `I_RIEMANN` is `iRiemannSolver`
/// between fluid particles (0 none, 1 the conservative solver of [`super::conservative`], 2
/// the non-conservative one of [`super::riemann`]); with floating bodies (`FB`,
/// [`super::floating`]) boundary–boundary pairs push bodies off walls and off each other.
#[derive(Debug, Clone, Copy)]
pub struct MonaghanBc<const I_RIEMANN: i32, const FB: bool>;

/// 1: Monaghan's repulsive boundary, non-floating version.
pub type Monaghan = MonaghanBc<0, false>;

impl<const I_RIEMANN: i32, const FB: bool> BoundaryTreatment for MonaghanBc<I_RIEMANN, FB> {
    const IBC: i32 = 1;
    const BOUNDARY_PAIRS: bool = FB;
    #[inline(always)]
    fn pair<K: Real, Kern: Kernel, V: Viscosity>(ctx: &mut AcCtx, p: &[Particle<K>], q: Pair<K>) {
        monaghan_pair::<K, Kern, V, I_RIEMANN, FB, false>(ctx, p, q);
    }
    #[inline(always)]
    fn pair_self<K: Real, Kern: Kernel, V: Viscosity>(
        ctx: &mut AcCtx,
        p: &[Particle<K>],
        q: Pair<K>,
    ) {
        monaghan_pair::<K, Kern, V, I_RIEMANN, FB, true>(ctx, p, q);
    }
}

/// One pair of a build with Monaghan's boundary (`celij/self_BC_Monaghan_*_2D.f`); `SELF` is
/// the `self` routine, which differs from `celij` only with floating bodies. Without them and
/// without the conservative solver: two fluid particles through SPH ([`full_pair`]) or the
/// non-conservative Riemann solver ([`nc_fluid_pair`]), a fluid particle pushed off a
/// boundary one (`monaghanBC`) and slowed by the wall viscosity.
#[inline(always)]
fn monaghan_pair<
    K: Real,
    Kern: Kernel,
    V: Viscosity,
    const I_RIEMANN: i32,
    const FB: bool,
    const SELF: bool,
>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    q: Pair<K>,
) {
    if I_RIEMANN == 1 {
        monaghan_conservative_pair::<K, Kern, V, FB>(ctx, p, q);
    } else if FB {
        monaghan_floating_pair::<K, Kern, V, I_RIEMANN, SELF>(ctx, p, q);
    } else {
        let pre = prelude::<K, Kern>(ctx, p, q);
        let (i, j, drx, drz, rr2) = q.parts();
        let (pi, pj) = (&p[i], &p[j]);
        let nb = ctx.c.nb;
        let t = &pre.t;
        let k = Contact::of(q, t);
        if i >= nb && j >= nb {
            if I_RIEMANN == 2 {
                nc_fluid_pair::<K, V>(ctx, p, q, &pre);
            } else {
                full_pair::<K, V, false>(ctx, p, i, j, &pre, FluidPair::Plain);
            }
        } else if i >= nb {
            let (fx, fz) = monaghan_bc(ctx, p, k);
            let temp = wall_visc(ctx.c, pi.pvol, drx, drz, t.frxi, t.frzi, rr2);
            let a = &mut ctx.acc[i];
            a.ax += fx;
            a.az += fz;
            a.ax += temp * t.dux;
            a.az += temp * t.duz;
        } else if j >= nb {
            let (fx, fz) = monaghan_bc(ctx, p, k.reversed());
            let temp = wall_visc(ctx.c, pj.pvol, drx, drz, t.frxj, t.frzj, rr2);
            let a = &mut ctx.acc[j];
            a.ax += fx;
            a.az += fz;
            a.ax -= temp * t.dux;
            a.az -= temp * t.duz;
        }
    }
}

/// What `monaghanBC_FloatingBodies` reads and accumulates during a sweep: the friction sums
/// per body (zeroed by every ac) and the bodies' state it reads.
pub struct FbSweep<'a> {
    pub x_friction: &'a mut [f32],
    pub z_friction: &'a mut [f32],
    pub nb_in_friction: &'a mut [i32],
    pub bodies: FbBodies<'a>,
    /// a parallel sweep defers the friction sums (their order matters): each term is logged
    /// with its place in the sweep and added in that order afterwards (`None`: added at once)
    pub log: Option<Vec<FrictionTerm>>,
}

/// What `monaghanBC_FloatingBodies` reads of the bodies during a sweep (shared by the threads
/// of a parallel one): the previous rigid-body update's non-friction forces, the friction
/// coefficients, and each boundary particle's body (1-based, 0 for none).
#[derive(Debug, Clone, Copy, Default)]
pub struct FbBodies<'a> {
    pub x_nonfriction: &'a [f32],
    pub z_nonfriction: &'a [f32],
    pub friction_coeff: &'a [f32],
    pub body_of: &'a [u32],
    pub one_over_u_parallel_max: f32,
    pub vnorm_mass: f32,
}

/// One friction term of a deferred sweep: at sweep position `at`, body `body` (0-based) gets
/// `fx, fz` added and `dn` more particles in friction.
#[derive(Debug, Clone, Copy)]
pub struct FrictionTerm {
    pub at: u32,
    pub body: u32,
    pub fx: f32,
    pub fz: f32,
    pub dn: i32,
}

impl FbSweep<'_> {
    /// `x_friction(body) += fx` (and z, and the count), now or deferred; a deferred term is
    /// only logged by the thread that owns the pair's home cell (`primary`).
    #[inline(always)]
    fn add_friction(&mut self, at: u32, primary: bool, body: usize, fx: f32, fz: f32, dn: i32) {
        match &mut self.log {
            None => {
                self.x_friction[body] += fx;
                self.z_friction[body] += fz;
                self.nb_in_friction[body] += dn;
            }
            Some(log) => {
                if primary {
                    log.push(FrictionTerm {
                        at,
                        body: body as u32,
                        fx,
                        fz,
                        dn,
                    });
                }
            }
        }
    }

    /// Adds the logged terms of several threads in sweep order; every position was logged by
    /// one thread only, so a stable sort by position restores the sequential order.
    pub fn apply_logs(&mut self, mut terms: Vec<FrictionTerm>) {
        terms.sort_by_key(|t| t.at);
        for t in terms {
            let b = t.body as usize;
            self.x_friction[b] += t.fx;
            self.z_friction[b] += t.fz;
            self.nb_in_friction[b] += t.dn;
        }
    }

    /// No bodies.
    pub fn empty() -> Self {
        FbSweep {
            x_friction: &mut [],
            z_friction: &mut [],
            nb_in_friction: &mut [],
            bodies: FbBodies::default(),
            log: None,
        }
    }
}

/// `monaghanBC` of `monaghanBC_FloatingBodies_2D.f`: the repulsive force on `k.on` (a fluid
/// particle, or a body particle) from boundary particle `k.wall`, with the friction between
/// sliding body faces.
#[inline(always)]
pub(crate) fn monaghan_bc_fb<K: Real>(
    ctx: &mut AcCtx,
    p: &[Particle<K>],
    k: Contact<K>,
) -> (f32, f32) {
    let (iip, jjp) = (k.on, k.wall);
    let c = ctx.c;
    let n = ctx.normals;
    let nb = c.nb;
    let g = wall_geometry(c, n, jjp, k.drx, k.drz);
    let (xnb, znb, xpp, deltappt) = (g.xnb, g.znb, g.xpp, g.deltappt);
    let prx = xpp.abs() / deltappt;
    let mut q = g.q;
    // a fluid particle must be inside (pdot3 > 0); NaN compares false, as in the Fortran
    let active = q < 1.0 && xpp.abs() < deltappt && (iip < nb || g.pdot3 > 0.0);
    if !active {
        return (0.0, 0.0);
    }
    let u_normal = k.dux * xnb + k.duz * znb;
    let app;
    if iip >= nb {
        app = fluid_app(c, p[iip].cs, u_normal);
    } else {
        let cs_i = c.cs0;
        app = if u_normal > 0.0 {
            let cs2_diff = 0.5 * (cs_i * cs_i).abs();
            ((0.01 * cs2_diff) * c.obc2 - (cs_i * u_normal) * c.obc) * c.one_over_h
        } else {
            let cs2_diff: f32 = 0.0;
            let repulsion_factor: f32 = 10.0;
            ((0.01 * cs2_diff) * c.obc2 - ((repulsion_factor * cs_i) * u_normal) * c.obc)
                * c.one_over_h
        };
        if q < 0.2 && jjp != n.minus[jjp] && jjp != n.plus[jjp] {
            q = (c.h * 1.0e-3) * c.one_over_2h;
            q *= q;
        }
    }
    let dyn_head = dyn_head(c, &p[jjp]);
    let eps_z = if iip >= nb {
        fluid_eps_z(c, &p[jjp], p[iip].z, dyn_head)
    } else {
        1.0 + dyn_head
    };
    let eps_dyn = eps_dyn(c, u_normal);
    let (at, primary) = (ctx.at, ctx.primary);
    let fb = &mut ctx.fb;
    let appc = app * (eps_z + eps_dyn);
    let q_fn = (1.0 - q) / q.sqrt();
    let facp = (taper(c, &g) * (appc * q_fn)) * fb.bodies.vnorm_mass;
    let mut fxbp = xnb * facp;
    let mut fzbp = znb * facp;
    if iip < nb {
        let fmax = (appc * q_fn) * fb.bodies.vnorm_mass;
        let chi_x = 1.0 - prx;
        let (xtb_r, ztb_r) = (n.xtb[jjp], n.ztb[jjp]);
        let abs_t_dot_t = (n.xtb[iip] * xtb_r + n.ztb[iip] * ztb_r).abs();
        let id_i = fb.bodies.body_of[iip] as usize;
        let mut pmu = if id_i > 0 {
            fb.bodies.friction_coeff[id_i - 1]
        } else {
            0.0
        };
        let facp_f;
        if abs_t_dot_t < 0.6 {
            pmu = 0.0;
            fxbp = 0.0;
            fzbp = 0.0;
            facp_f = 0.0;
        } else {
            facp_f = fmax;
        }
        let u_parallel = k.dux * xtb_r + k.duz * ztb_r;
        let sign_u = if u_parallel > 0.0 {
            1.0
        } else if u_parallel < 0.0 {
            -1.0
        } else {
            0.0
        };
        let (xnf, znf) = if id_i > 0 {
            (
                fb.bodies.x_nonfriction[id_i - 1],
                fb.bodies.z_nonfriction[id_i - 1],
            )
        } else {
            (0.0, 0.0)
        };
        let f_static_abs = (xnf * xtb_r + znf * ztb_r).abs();
        if iip >= c.nbfm && id_i > 0 {
            let f_dynamic = (pmu * facp_f) * p[iip].pm;
            let ratio = u_parallel.abs() * fb.bodies.one_over_u_parallel_max;
            let mn = |a: f32, b: f32| if b < a { b } else { a };
            let f_temp = if ratio < 1.0 {
                -((sign_u * chi_x) * mn(f_dynamic, f_static_abs))
            } else if ratio < 2.0 {
                let f_sd = f_static_abs + (f_dynamic - f_static_abs) * (ratio - 1.0);
                -((sign_u * chi_x) * mn(f_dynamic, f_sd))
            } else {
                -((sign_u * chi_x) * f_dynamic)
            };
            let fx = f_temp * xtb_r;
            let fz = f_temp * ztb_r;
            let sliding = chi_x > 0.5 && abs_t_dot_t > 0.6;
            // x - y is x + (-y) exactly, so the body of jjp may take -fx as a term
            fb.add_friction(at, primary, id_i - 1, fx, fz, sliding as i32);
            fxbp += fx / p[iip].pm;
            fzbp += fz / p[iip].pm;
            if jjp >= c.nbfm {
                let id_j = fb.bodies.body_of[jjp] as usize;
                if id_j > 0 {
                    fb.add_friction(at, primary, id_j - 1, -fx, -fz, sliding as i32);
                }
            }
        }
    }
    (fxbp, fzbp)
}
