//! The Raichlen sliding wedge (`RaichlenWedge_Particles`, BEACH only).

use super::state::{int, r4, Consts, State};
use legacy_format::deck::Wedge;

impl State {
    pub fn raichlen_wedge(&mut self, c: &Consts, w: &Wedge, beta: f32) {
        let bslope = beta.tan();
        let x_beach_start = (((int(c.vlx1 as f64 / c.dx) + 1) as f64) * c.dx) as f32;
        let shoreline = x_beach_start + c.h_swl / bslope;
        let block_top = c.h_swl + w.big_delta;
        let xs = shoreline - ((w.block_height - w.big_delta) / bslope);
        let xf = xs + w.block_length;
        let zs = (xs - x_beach_start) * bslope;
        self.iopt_wedge = 1;
        self.block_xstart = xs;
        self.block_xfinish = xf;
        self.block_top = block_top;
        let (dxw, dzw) = if c.ibc == 1 {
            w.dxw_dzw.unwrap_or((c.dx, c.dz))
        } else {
            (c.dx, c.dz)
        };
        let ibc1 = c.ibc == 1;
        let nn_initial = self.nn();

        // face 3: vertical face at x = block_xstart_point
        let x1 = r4(int(xs as f64 / dxw) + 1) as f64 * dxw;
        let l_start = int(zs as f64 / dzw) + 1;
        let l_finish = int(block_top as f64 / dzw) + 1;
        let at = |k| (x1, k as f64 * dzw);
        let ends = |k| (k == l_start, k == l_finish);
        self.wedge_face(ibc1, (dxw, dzw), l_start..=l_finish, at, ends);
        // the Fortran DO variable after the loop
        let k_after = l_start.max(l_finish + 1);

        // face 4: top at z = SWL + bigDelta
        let z1 = ((int(block_top as f64 / dzw) + 1) as f64) * dzw;
        let n_start = int(xs as f64 / dxw) + 1;
        let n_finish = int(xf as f64 / dxw) + 1;
        // the source compares the stale face-3 index k, not i
        let at = |i| (i as f64 * dxw, z1);
        let ends = |_| (k_after == n_start, k_after == n_finish);
        self.wedge_face(ibc1, (dxw, dzw), n_start..=n_finish, at, ends);
        let nn = self.nn();
        self.logln(format!(
            "  sliding wedge: particles {}..{nn} (block from x = {xs} to {xf}, top {block_top})",
            nn_initial + 1
        ));
        self.bslope = Some(bslope);
        for i in nn_initial..nn {
            self.wedge_positions
                .push((self.xp[i as usize], self.zp[i as usize]));
        }
    }

    /// One face of the wedge: a particle at `at(m)` for each `m` of `ms`, then with IBC = 1
    /// its wall pointers (`ends(m)`: whether it counts as the face's first or last particle),
    /// otherwise the second particle of its cell, half a spacing up and right.
    fn wedge_face(
        &mut self,
        ibc1: bool,
        (dxw, dzw): (f64, f64),
        ms: std::ops::RangeInclusive<i32>,
        at: impl Fn(i32) -> (f64, f64),
        ends: impl Fn(i32) -> (bool, bool),
    ) {
        for m in ms {
            let (x1, z1) = at(m);
            let nn = self.put(x1, z1);
            if ibc1 {
                let (first, last) = ends(m);
                self.ptr_forward(nn, first, last);
            } else {
                self.put(x1 + 0.5 * dxw, z1 + 0.5 * dzw);
            }
        }
    }
}
