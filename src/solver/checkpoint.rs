//! The project's own full-precision checkpoint (`sphysics.ckpt`), written atomically at the end
//! of every iteration that wrote a PART file. `sphysics run --resume` continues from it bit for
//! bit: every particle array (with the conserved variables and gradients of the Riemann
//! formulation), the loop's counters, the floating bodies, the boundary normals, the paddle's
//! frequency index, and the texts of DT, ENERGY, sph.out and MovingBodyHistory.out are stored
//! exactly (raw IEEE bits, little endian; the body records as their list-directed text, which
//! round-trips: 9 digits for REAL(4), 17 for REAL(8)).
//!
//! Not stored, because start-up rebuilds them identically: the configuration (INDAT and the
//! side files are read again), the fixed boundary cell lists, and the grid, which each step's
//! check_limits recomputes. INDAT's values are stored too, to tell a checkpoint of another
//! deck: `--resume` refuses one whose INDAT differs from the run's in anything but tmax and the
//! output times (which a resumed run may change, to run on or to write more often).

use super::particles::{Acc, Corr, Particle};
use super::real::Real;
use super::simulate::Sim;
use anyhow::{bail, Context};
use legacy_format::indat::Indat;
use legacy_format::runfiles::{CkptReader, CkptWriter};

/// The checkpoint's file name.
pub const CKPT_NAME: &str = "sphysics.ckpt";
const VERSION: i32 = 4;

fn w_k<K: Real>(w: &mut CkptWriter, x: K) {
    w.u64(x.to_bits64());
}
fn r_k<K: Real>(r: &mut CkptReader) -> std::io::Result<K> {
    Ok(K::from_bits64(r.u64()?))
}

impl<K: Real> Sim<K> {
    /// The checkpoint bytes.
    pub fn checkpoint_bytes(&self) -> Vec<u8> {
        let mut w = CkptWriter::new();
        w.i32(VERSION);
        w.u8(K::KIND);
        w.u64(self.cfg.np as u64);
        w.str(&self.cfg.ind.to_text());
        w.f32s(&[
            self.time,
            self.dt,
            self.grab_p,
            self.grab_e,
            self.tdetail,
            self.visc_dt,
            self.dt_1,
            self.dt_2,
            self.dt_new,
        ]);
        for v in [self.itime, self.ngrab, self.ngrabdet, self.nstep_dbc] {
            w.i32(v);
        }
        w.u64(self.lost_total as u64);
        w.u64(self.kernel_calls);
        for q in &self.st.p {
            w_k(&mut w, q.x);
            w_k(&mut w, q.z);
            w.f32s(&[
                q.u,
                q.w,
                q.rho,
                q.p,
                q.pm,
                q.cs,
                q.te,
                q.pr,
                q.pvol,
                q.one_over_rho,
            ]);
            w.i32(q.iflag);
        }
        for o in &self.st.old {
            w_k(&mut w, o.x);
            w_k(&mut w, o.z);
            w.f32s(&[o.u, o.w, o.p, o.rho, o.te]);
        }
        for r in &self.st.rates {
            w.f32s(&[
                r.udot, r.wdot, r.rdot, r.tedot, r.xcor, r.zcor, r.xdot, r.zdot,
            ]);
        }
        // the corrections' sums and the SPS stresses are zero where the engine holds none
        // (the fast engine), so that both engines write the same layout
        let corr = |i: usize| self.st.corr.get(i).copied().unwrap_or_default();
        for (i, a) in self.st.acc.iter().enumerate() {
            w.f32s(&[a.ax, a.az, a.ar, a.ux, a.wx, a.ate, a.curl_a, a.curl_b]);
            w.f32s(&corr(i).grad);
        }
        for i in 0..self.st.acc.len() {
            w.f32s(self.st.tau.get(i).unwrap_or(&[0.0; 3]));
        }
        for i in 0..self.st.acc.len() {
            w.f32(corr(i).avol);
        }
        for c in &self.st.cons {
            w.f32s(&[
                c.vol_rho,
                c.vol_rhou,
                c.vol_rhow,
                c.vol_total_e,
                c.total_e,
                c.vol_o,
                c.vol_rho_o,
                c.vol_rhou_o,
                c.vol_rhow_o,
                c.vol_total_e_o,
            ]);
        }
        for g in self.st.cgrad.iter().chain(&self.st.cgrad_o) {
            w.f32s(g);
        }
        w.str(&self.rigid.file.to_text());
        for (x, z) in self.rigid.xr.iter().zip(&self.rigid.zr) {
            w_k(&mut w, *x);
            w_k(&mut w, *z);
        }
        for (x, z) in self
            .rigid
            .x_nonfriction
            .iter()
            .zip(&self.rigid.z_nonfriction)
        {
            w.f32(*x);
            w.f32(*z);
        }
        // boundary normals (moved by paddles and bodies) and the paddle's frequency index
        let n = &self.normals;
        w.u64(n.xnb.len() as u64);
        for k in 0..n.xnb.len() {
            for v in [
                n.xnb[k],
                n.znb[k],
                n.xtb[k],
                n.ztb[k],
                n.delta[k][0],
                n.delta[k][1],
            ] {
                w.f32(v);
            }
        }
        let (iw, i1) = self
            .movers
            .paddle
            .as_ref()
            .map_or((0, 0), |p| (p.ind_wm as u64, p.ind1_wm as u64));
        w.u64(iw);
        w.u64(i1);
        w.str(&self.out.dt_text);
        w.str(&self.out.energy_text);
        w.str(&self.out.log.sph);
        w.str(&self.mbh_text);
        // the multistep schemes' memory (Verlet's counter, Beeman's rates and step sizes)
        w.i32(self.nstep_verlet);
        w.f32(self.beeman.ddt_p);
        w.f32(self.beeman.ddt_c);
        for a in self.beeman.arrays() {
            w.u64(a.len() as u64);
            w.f32s(a);
        }
        w.buf
    }

    pub fn write_checkpoint(&self) -> anyhow::Result<()> {
        self.out.write(CKPT_NAME, &self.checkpoint_bytes())
    }

    /// Restores the state saved by [`Sim::checkpoint_bytes`] into a freshly started run. A
    /// checkpoint that ends before its last record (a file cut short or copied in part) is
    /// refused as such, naming its length.
    pub fn restore_checkpoint(&mut self, data: &[u8]) -> anyhow::Result<()> {
        self.restore_checkpoint_records(data).map_err(|e| {
            let cut = e
                .downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::UnexpectedEof);
            if cut {
                anyhow::anyhow!(
                    "{CKPT_NAME}: a complete checkpoint of this run, found one that ends after {} bytes, in the middle of a record (cut short?); run again without --resume",
                    data.len()
                )
            } else {
                e
            }
        })
    }

    fn restore_checkpoint_records(&mut self, data: &[u8]) -> anyhow::Result<()> {
        let f = || format!("{CKPT_NAME}: a checkpoint of this run");
        let mut r = CkptReader::new(data).with_context(f)?;
        let v = r.i32()?;
        if v != VERSION {
            bail!("{CKPT_NAME}: version {v}, expected {VERSION}");
        }
        let kind = r.u8()?;
        if kind != K::KIND {
            bail!(
                "{CKPT_NAME}: positions of kind {kind}, but this run uses kind {}",
                K::KIND
            );
        }
        let np = r.u64()? as usize;
        if np != self.cfg.np {
            bail!(
                "{CKPT_NAME}: {np} particles, but INDAT has np = {}",
                self.cfg.np
            );
        }
        self.check_same_deck(&r.string()?)?;
        r.f32s_into([
            &mut self.time,
            &mut self.dt,
            &mut self.grab_p,
            &mut self.grab_e,
            &mut self.tdetail,
            &mut self.visc_dt,
            &mut self.dt_1,
            &mut self.dt_2,
            &mut self.dt_new,
        ])?;
        self.itime = r.i32()?;
        self.ngrab = r.i32()?;
        self.ngrabdet = r.i32()?;
        self.nstep_dbc = r.i32()?;
        self.lost_total = r.u64()? as usize;
        self.kernel_calls = r.u64()?;
        self.restore_particle_arrays(&mut r)?;
        let bodies = r.string()?;
        self.rigid.file = legacy_format::sidefiles::FloatingBodiesFile::parse(CKPT_NAME, &bodies)?;
        for k in 0..self.rigid.xr.len() {
            self.rigid.xr[k] = r_k(&mut r)?;
            self.rigid.zr[k] = r_k(&mut r)?;
        }
        for k in 0..self.rigid.x_nonfriction.len() {
            self.rigid.x_nonfriction[k] = r.f32()?;
            self.rigid.z_nonfriction[k] = r.f32()?;
        }
        let nn = r.u64()? as usize;
        if nn != self.normals.xnb.len() {
            bail!(
                "{CKPT_NAME}: {nn} boundary normals, but this run has {}",
                self.normals.xnb.len()
            );
        }
        let n = &mut self.normals;
        for k in 0..nn {
            n.xnb[k] = r.f32()?;
            n.znb[k] = r.f32()?;
            n.xtb[k] = r.f32()?;
            n.ztb[k] = r.f32()?;
            n.delta[k][0] = r.f32()?;
            n.delta[k][1] = r.f32()?;
        }
        let iw = r.u64()? as usize;
        let i1 = r.u64()? as usize;
        if let Some(p) = &mut self.movers.paddle {
            p.ind_wm = iw;
            p.ind1_wm = i1;
        }
        self.out.dt_text = r.string()?;
        self.out.energy_text = r.string()?;
        self.out.log.sph = r.string()?;
        self.mbh_text = r.string()?;
        self.nstep_verlet = r.i32()?;
        self.beeman.ddt_p = r.f32()?;
        self.beeman.ddt_c = r.f32()?;
        for a in self.beeman.arrays_mut() {
            let n = r.u64()? as usize;
            a.clear();
            for _ in 0..n {
                a.push(r.f32()?);
            }
        }
        if !r.at_end() {
            bail!("{CKPT_NAME}: unexpected data after the end of the checkpoint");
        }
        Ok(())
    }

    /// Refuses a checkpoint whose run read another INDAT than `then`, the text stored in it:
    /// one that differs in anything but tmax and the output times (`OutputTimes`), which a
    /// resumed run may change. Names the first line that differs, with both values.
    fn check_same_deck(&self, then: &str) -> anyhow::Result<()> {
        let mut was = Indat::parse(CKPT_NAME, then)
            .with_context(|| format!("{CKPT_NAME}: the INDAT of the run that wrote it"))?;
        was.times = self.cfg.ind.times;
        let (was, now) = (was.to_text(), self.cfg.ind.to_text());
        // both texts have INDAT's fixed number of lines
        let differs = was
            .lines()
            .zip(now.lines())
            .enumerate()
            .find(|(_, (a, b))| a != b);
        let Some((k, (a, b))) = differs else {
            return Ok(());
        };
        bail!(
            "INDAT line {}: expected {} as in the run that wrote {CKPT_NAME}, found {} (--resume continues that run: only tmax and the output times may change); run again without --resume",
            k + 1,
            a.trim(),
            b.trim()
        )
    }

    /// The per-particle arrays of a checkpoint, in the order [`Sim::checkpoint_bytes`] writes
    /// them: particles, old state, rates, accumulators, SPS stresses, volume rates,
    /// conserved variables and their gradients.
    fn restore_particle_arrays(&mut self, r: &mut CkptReader) -> anyhow::Result<()> {
        for q in &mut self.st.p {
            let x = r_k(r)?;
            let z = r_k(r)?;
            let v: [f32; 10] = r.f32_array()?;
            *q = Particle {
                x,
                z,
                u: v[0],
                w: v[1],
                rho: v[2],
                p: v[3],
                pm: v[4],
                cs: v[5],
                te: v[6],
                pr: v[7],
                pvol: v[8],
                one_over_rho: v[9],
                iflag: r.i32()?,
            };
        }
        for o in &mut self.st.old {
            o.x = r_k(r)?;
            o.z = r_k(r)?;
            r.f32s_into([&mut o.u, &mut o.w, &mut o.p, &mut o.rho, &mut o.te])?;
        }
        for q in &mut self.st.rates {
            r.f32s_into([
                &mut q.udot,
                &mut q.wdot,
                &mut q.rdot,
                &mut q.tedot,
                &mut q.xcor,
                &mut q.zcor,
                &mut q.xdot,
                &mut q.zdot,
            ])?;
        }
        for (i, a) in self.st.acc.iter_mut().enumerate() {
            let v: [f32; 8] = r.f32_array()?;
            let grad = r.f32_array()?;
            if let Some(k) = self.st.corr.get_mut(i) {
                *k = Corr {
                    grad,
                    // overwritten from `grad` by the next sweep before anything reads it
                    ..Corr::default()
                };
            }
            *a = Acc {
                ax: v[0],
                az: v[1],
                ar: v[2],
                ux: v[3],
                wx: v[4],
                ate: v[5],
                curl_a: v[6],
                curl_b: v[7],
            };
        }
        for i in 0..self.st.acc.len() {
            let mut t = [0.0; 3];
            r.fill_f32(&mut t)?;
            if let Some(s) = self.st.tau.get_mut(i) {
                *s = t;
            }
        }
        for i in 0..self.st.acc.len() {
            let avol = r.f32()?;
            if let Some(k) = self.st.corr.get_mut(i) {
                k.avol = avol;
            }
        }
        for c in &mut self.st.cons {
            let v: [f32; 10] = r.f32_array()?;
            *c = super::particles::Cons {
                vol_rho: v[0],
                vol_rhou: v[1],
                vol_rhow: v[2],
                vol_total_e: v[3],
                total_e: v[4],
                vol_o: v[5],
                vol_rho_o: v[6],
                vol_rhou_o: v[7],
                vol_rhow_o: v[8],
                vol_total_e_o: v[9],
            };
        }
        for g in self.st.cgrad.iter_mut().chain(self.st.cgrad_o.iter_mut()) {
            r.fill_f32(g)?;
        }
        Ok(())
    }
}
