//! Boundary normals for repulsive boundaries (IBC = 1): `normals_Calc_2D`.

use super::output::NormalRec;
use super::state::State;

impl State {
    fn x_at(&self, n: i32) -> (f64, f64) {
        // indices outside 1..np read zero, as the zero-initialised COMMON arrays would
        if n >= 1 && (n as usize) <= self.xp.len() {
            (self.xp[(n - 1) as usize], self.zp[(n - 1) as usize])
        } else {
            (0.0, 0.0)
        }
    }

    /// The NORMALS.init records of boundary particles 1..nb.
    pub fn normals(&self) -> Vec<NormalRec> {
        let (nb, nbf) = (self.nb, self.nbf);
        let mut out = Vec::with_capacity(nb.max(0) as usize);
        for i in 1..=nb {
            let (xpi, zpi) = self.x_at(i);
            let xp_i = xpi as f32;
            let zp_i = zpi as f32;
            let assigned = self.ptr.get((i - 1) as usize).copied().unwrap_or([0, 0]);
            let (minus, plus) = if assigned == [0, 0] {
                if i == 1 {
                    (i, i + 1)
                } else if i == nbf {
                    (i - 1, i)
                } else if i == nbf + 1 {
                    (i, i + 1)
                } else if i == nb {
                    (i - 1, i)
                } else {
                    (i - 1, i + 1)
                }
            } else {
                (assigned[0], assigned[1])
            };
            let (xm, zm) = self.x_at(minus);
            let (xq, zq) = self.x_at(plus);
            let (xprev, zprev, xnext, znext): (f32, f32, f32, f32) = if i == minus {
                (
                    (xpi - (xq - xpi)) as f32,
                    (zpi - (zq - zpi)) as f32,
                    xq as f32,
                    zq as f32,
                )
            } else if i == plus {
                (
                    xm as f32,
                    zm as f32,
                    (xpi + (xpi - xm)) as f32,
                    (zpi + (zpi - zm)) as f32,
                )
            } else {
                (xm as f32, zm as f32, xq as f32, zq as f32)
            };
            let dxf = xnext - xp_i;
            let dzf = znext - zp_i;
            let dxb = xp_i - xprev;
            let dzb = zp_i - zprev;
            let dzn = dzf + dzb;
            let dxn = dxf + dxb;
            let rb = dxn * dxn + dzn * dzn;
            out.push(NormalRec {
                xnb: -dzn / rb.sqrt(),
                znb: dxn / rb.sqrt(),
                i,
                zero: 0,
                minus,
                plus,
                bx: xpi as f32,
                bz: zpi as f32,
            });
        }
        out
    }
}
