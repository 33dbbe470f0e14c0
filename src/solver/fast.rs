//! The fast engine (`--engine fast`): the same physics as the parity engine, evaluated in
//! another layout and order, so its files are no longer byte-identical to the Fortran's.
//!
//! Only the particle layout and the pair evaluation differ; everything else (time steppers,
//! EoS, density filters, moving boundaries, outputs, checkpoint) is the parity engine's code.
//! At every force evaluation (`ac`):
//! - the active particles are sorted by cell (a counting sort over a grid of cells as wide as
//!   the kernel's support, stable, so the order depends only on the positions) into f32
//!   columns of x, z and the boundary flag, and one aligned 32-byte record per particle of
//!   the rest (u, w, rho, p, pm, cs, pr, pvol);
//! - every pair is evaluated once, with a half stencil (the later particles of its own cell,
//!   the cell East of it, the three cells above it: two contiguous runs of the sorted arrays),
//!   and its sums are added into both particles: the candidates of a particle that lie
//!   inside the reach are listed first (their indices and coordinate differences, without a
//!   branch), then evaluated eight at a time in vector lanes (AVX2 where the CPU has it: the
//!   differences loaded from the listing, the flag gathered when the vorticity needs it, the
//!   records loaded and transposed), the particle's own sums kept in the lanes until its
//!   last neighbour, the neighbours' sums transposed back and added one vector each; where
//!   the CPU has AVX-512, the candidates are listed sixteen at a time and the pairs evaluated
//!   sixteen at a time while more than eight neighbours are left, every sum receiving the
//!   same additions in the same order as in chunks of eight ([`Simd`]);
//! - the rows of cells are swept in two phases, the even rows on all threads at once, then the
//!   odd ones: a home row writes only into itself and the row above, so rows swept together
//!   never touch the same particle (no atomics, no locks), and every particle receives its
//!   sums in an order fixed by the sorted layout, so the files are the same bytes on any
//!   number of threads;
//! - a pair term is the parity engine's own formula (`boundary::prelude_of`,
//!   `boundary::pair_sums`, the kernel's `eval`, the viscosity's `pair`).
//!
//! Options: Dalrymple's boundary (IBC = 2) without floating bodies, kernels 1, 2, 3, 5 and 6,
//! artificial and laminar viscosity, predictor–corrector and symplectic steps, any EoS, the
//! Shepard and MLS filters, the gate, paddles and wedge. Anything else is refused by
//! [`check`] before a file is written.

use super::ac::{ac_begin, rates_of_sums, ArrayOp, FluidPairs, Pair, PairConsts};
use super::boundary::{pair_sums, prelude_of, FluidPair};
use super::config::line;
use super::correct::correct_particle;
use super::kernel_correction::KernelCorrection;
use super::kernels::{Kernel, KernelConsts};
use super::par::{cut, cut_mut, on_threads, shares, thread_block_len, PAR_MIN};
use super::particles::{Acc, Particle, Rates};
use super::real::Real;
use super::viscosity::Viscosity;
use anyhow::bail;
use legacy_format::indat::Indat;
use rayon::prelude::*;

/// The engine `run`, `case` and `study` use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Engine {
    /// byte-identical to SPHysics at any thread count
    #[default]
    Parity,
    /// cell-sorted f32 arrays, each pair once, rows swept in two phases (see [`super::fast`])
    Fast,
}

/// The vector code the fast engine's sweep may use. Every choice evaluates the same `f32`
/// operations in the same order for every particle, so all give the same bytes; the choice
/// is for tests and for measuring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Simd {
    /// the widest the CPU has: AVX-512 (the pairs sixteen at a time), else AVX2, else scalar
    #[default]
    Best,
    /// AVX2 at most (the pairs eight at a time)
    Avx2,
    /// scalar code on any CPU
    Scalar,
}

/// The code the sweep runs: [`Simd`] as far as the CPU has it (found once, at the start).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Code {
    #[default]
    Scalar,
    /// AVX2 and POPCNT
    Avx2,
    /// AVX-512F besides AVX2 and POPCNT
    Avx512,
}

impl Code {
    /// The widest code both `simd` allows and the CPU has.
    fn of(simd: Simd) -> Code {
        #[cfg(target_arch = "x86_64")]
        {
            let avx2 = simd != Simd::Scalar
                && std::is_x86_feature_detected!("avx2")
                && std::is_x86_feature_detected!("popcnt");
            if avx2 && simd == Simd::Best && std::is_x86_feature_detected!("avx512f") {
                return Code::Avx512;
            }
            if avx2 {
                return Code::Avx2;
            }
        }
        let _ = simd;
        Code::Scalar
    }
}

/// The lanes of a chunk of pairs (and of the listing's tests) in AVX2.
const LANES: usize = 8;
/// The lanes of a chunk of pairs (and of the listing's tests) in AVX-512, two chunks of
/// [`LANES`]; and the padding particles after the sorted ones.
const WIDE: usize = 2 * LANES;
/// More cells than this (a run blowing up) and the outermost particles share edge cells.
const MAX_CELLS: usize = 1 << 22;

/// What a double-precision run (`kind_XZ = 8`) keeps and gives up in the fast engine: the run's
/// positions, velocities and the time integration stay in f64, but the sweep takes each pair's
/// distance from the sorted f32 copies of the positions, where the parity engine subtracts the
/// f64 positions first. Printed as a warning at the start of such a run.
pub const DOUBLE_POSITIONS: &str = "double-precision positions (kind_XZ = 8): the fast engine \
    integrates them in f64 but takes pair distances from f32 copies; for f64 pair distances use \
    the default engine (leave out --engine fast)";

/// Refuses, before any file is written, the options the fast engine does not evaluate: INDAT's
/// options and the first answer of Floating_Bodies.txt (1: floating bodies). `run` checks the
/// INDAT it read; `sphysics case --engine fast` the one it generated in memory, before it writes
/// the case's files.
pub fn check(ind: &Indat, floating_bodies: bool) -> anyhow::Result<()> {
    let refuse = |what: String| -> anyhow::Result<()> {
        bail!("{what} is not in the fast engine; use the default engine (leave out --engine fast)")
    };
    // an INDAT option the engine does not evaluate: its line, name and value (and `note`)
    let option = |line: usize, name: &str, value: i32, note: &str| {
        refuse(format!("INDAT line {line}: {name} = {value}{note}"))
    };
    if !matches!(ind.i_kernel, 1 | 2 | 3 | 5 | 6) {
        return option(line::I_KERNEL, "kernel i_kernel", ind.i_kernel, "");
    }
    if !matches!(ind.i_algorithm, 1 | 3) {
        let name = match ind.i_algorithm {
            2 => "Verlet",
            4 => "Beeman",
            _ => "unknown",
        };
        let note = format!(" ({name})");
        let a = ind.i_algorithm;
        return option(line::I_ALGORITHM, "time stepping i_algorithm", a, &note);
    }
    if !matches!(ind.i_viscos, 1 | 2) {
        let note = " (laminar + SPS)";
        return option(line::I_VISCOS, "viscosity i_viscos", ind.i_viscos, note);
    }
    if ind.ibc != 2 {
        let note = " (Monaghan's repulsive boundary)";
        return option(line::IBC, "boundary IBC", ind.ibc, note);
    }
    // the x flag of i_periodicOBs, as `getdata` reads it into the run's `periodic_x`
    if ind.i_periodic_obs[0] == 1 {
        let l = line::I_PERIODIC_OBS;
        return refuse(format!(
            "INDAT line {l}: x-periodic boundaries (i_periodicOBs(1) = 1)"
        ));
    }
    if ind.i_kernel_correction != 0 {
        let (l, k) = (line::I_KERNEL_CORRECTION, ind.i_kernel_correction);
        return option(l, "kernel correction i_kernelcorrection", k, "");
    }
    if ind.i_riemann_solver != 0 {
        let (l, r) = (line::I_RIEMANN_SOLVER, ind.i_riemann_solver);
        return option(l, "Riemann solver iRiemannSolver", r, "");
    }
    if floating_bodies {
        return refuse("Floating_Bodies.txt: floating bodies".into());
    }
    Ok(())
}

/// The cell-sorted particles (f32 structure of arrays) and the per-particle sums.
#[derive(Debug, Default)]
pub struct FastEngine {
    x: Vec<f32>,
    z: Vec<f32>,
    /// the rest of every sorted particle, one record each (see [`Rec`])
    rec: Vec<Rec>,
    /// 1 for a boundary particle
    bnd: Vec<u32>,
    /// the particle's index in the run's arrays
    idx: Vec<u32>,
    /// cell of every run particle while sorting, then its sorted position (`u32::MAX`:
    /// inactive)
    cell: Vec<u32>,
    /// first sorted particle of every cell, and one past the last
    start: Vec<u32>,
    /// the sort's counts of every block of run particles in every cell, block by block
    counts: Vec<u32>,
    /// each block's next sorted position in every cell, laid out as `counts`
    slots: Vec<u32>,
    /// the grid of the last sort (none before the first: a cell width of 0)
    grid: Grid,
    /// the sums of every sorted particle: ax, az, ar, ux, wx, ate, curl_a, curl_b
    out: Vec<[f32; 8]>,
    /// the code the sweep runs, resolved once from `RunOptions::fast_simd` and the CPU
    code: Code,
}

/// `row(r, off, sums)` for every task of one phase of [`FastEngine::by_rows`], the tasks with
/// the most particles first, each taken by the next idle thread from one queue. A dam break's
/// rows differ in cost by ten times and more (deep water at the bottom, spray above), so the
/// fork-join split of rayon's iterators, which halves the list by position, leaves a thread
/// idle behind the last heavy row; largest first, each thread's share is within one task of
/// the others'.
fn largest_first<T, R, F, J>(
    mut tasks: Vec<(usize, usize, &mut [T])>,
    id: R,
    row: &F,
    join: &J,
) -> R
where
    T: Send,
    R: Copy + Send + Sync,
    F: Fn(usize, usize, &mut [T]) -> R + Sync,
    J: Fn(R, R) -> R + Sync,
{
    tasks.sort_by_key(|t| std::cmp::Reverse(t.2.len()));
    let queue = std::sync::Mutex::new(tasks.into_iter());
    let next = || queue.lock().map_or(None, |mut q| q.next());
    let workers = rayon::current_num_threads().min(queue.lock().map_or(0, |q| q.len()));
    let work = || {
        let mut acc = id;
        while let Some((r, off, slice)) = next() {
            acc = join(acc, row(r, off, slice));
        }
        acc
    };
    if workers <= 1 {
        return work();
    }
    let done = std::sync::Mutex::new(id);
    rayon::scope(|s| {
        for _ in 0..workers {
            s.spawn(|_| {
                let mine = work();
                if let Ok(mut d) = done.lock() {
                    *d = join(*d, mine);
                }
            });
        }
    });
    done.into_inner().unwrap_or(id)
}

/// The sorted arrays while the placement fills them from all threads: every sorted position
/// is written once, by the one particle placed there, so no two threads write the same slot.
struct SortedSlots {
    idx: *mut u32,
    x: *mut f32,
    z: *mut f32,
    rec: *mut Rec,
    bnd: *mut u32,
    /// the sorted particles (each array holds at least this many)
    n: usize,
}

// SAFETY: `put` writes distinct slots from distinct threads (see above); the vectors outlive
// the parallel loop that writes through it and are not resized during it.
unsafe impl Sync for SortedSlots {}

impl SortedSlots {
    /// Run particle `i` (`q`) at sorted position `s`.
    #[inline]
    fn put<K: Real>(&self, s: usize, i: usize, q: &Particle<K>, nb: usize) {
        assert!(s < self.n, "a sorted position past the end");
        // SAFETY: in bounds (checked) and written by this particle only
        unsafe {
            *self.idx.add(s) = i as u32;
            *self.x.add(s) = q.x.to_f32();
            *self.z.add(s) = q.z.to_f32();
            *self.rec.add(s) = Rec([q.u, q.w, q.rho, q.p, q.pm, q.cs, q.pr, q.pvol]);
            *self.bnd.add(s) = (i < nb) as u32;
        }
    }
}

/// The bounds of the active particles (x0, z0, x1, z1).
#[derive(Debug, Clone, Copy)]
struct Bounds(f32, f32, f32, f32);

/// No particle yet.
const NO_BOUNDS: Bounds = Bounds(f32::MAX, f32::MAX, f32::MIN, f32::MIN);

impl Bounds {
    /// With particle `q`, if it is active and its position finite. Plain comparisons (one
    /// instruction each, no NaN to handle: a value is taken only where x and z are finite).
    #[inline(always)]
    fn with<K: Real>(self, q: &Particle<K>) -> Bounds {
        let Bounds(x0, z0, x1, z1) = self;
        let (x, z) = (q.x.to_f32(), q.z.to_f32());
        if q.iflag == 0 || !x.is_finite() || !z.is_finite() {
            return self;
        }
        Bounds(
            if x < x0 { x } else { x0 },
            if z < z0 { z } else { z0 },
            if x > x1 { x } else { x1 },
            if z > z1 { z } else { z1 },
        )
    }

    /// Both bounds together (the same whatever the order: minima and maxima).
    fn join(a: Bounds, b: Bounds) -> Bounds {
        Bounds(a.0.min(b.0), a.1.min(b.1), a.2.max(b.2), a.3.max(b.3))
    }
}

/// The grid of a sort: its origin (the bounds' lower corner), the inverse of the cell width
/// and the cells across and up.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Grid {
    cell_w: f32,
    x0: f64,
    z0: f64,
    inv: f64,
    ncx: usize,
    ncz: usize,
}

impl Grid {
    /// Cells of width `cell_w` over `b` (one cell without particles); more than
    /// [`MAX_CELLS`] (a run blowing up) and the cells are widened alike in x and z.
    fn new(b: Bounds, cell_w: f32) -> Grid {
        let Bounds(mut x0, mut z0, mut x1, mut z1) = b;
        if x0 > x1 {
            (x0, x1, z0, z1) = (0.0, 0.0, 0.0, 0.0);
        }
        let inv = 1.0 / cell_w as f64;
        let span = |a: f32, b: f32| ((b as f64 - a as f64) * inv).floor().max(0.0) + 1.0;
        let (mut sx, mut sz) = (span(x0, x1), span(z0, z1));
        if sx * sz > MAX_CELLS as f64 {
            let f = (sx * sz / MAX_CELLS as f64).sqrt();
            sx = (sx / f).max(1.0);
            sz = (sz / f).max(1.0);
        }
        Grid {
            cell_w,
            x0: x0 as f64,
            z0: z0 as f64,
            inv,
            ncx: sx as usize,
            ncz: sz as usize,
        }
    }

    /// The cell of `q` (`u32::MAX`: inactive). The edge cells take any particle beyond them
    /// (a NaN the first); clamped in f64, the conversion is a plain truncation, without the
    /// branches of a saturating one.
    #[inline(always)]
    fn cell_of<K: Real>(&self, q: &Particle<K>) -> u32 {
        let (last_x, last_z) = ((self.ncx - 1) as f64, (self.ncz - 1) as f64);
        let cx = ((q.x.to_f64() - self.x0) * self.inv).max(0.0).min(last_x) as u32;
        let cz = ((q.z.to_f64() - self.z0) * self.inv).max(0.0).min(last_z) as u32;
        if q.iflag == 0 {
            u32::MAX
        } else {
            cz * self.ncx as u32 + cx
        }
    }
}

/// What the sweep reads: the sorted particles and the pair constants.
struct View<'a> {
    e: &'a FastEngine,
    c: &'a PairConsts,
    vort: bool,
}

impl FastEngine {
    /// An empty layout whose sweep uses at most the vector code `simd`.
    pub fn new(simd: Simd) -> Self {
        FastEngine {
            code: Code::of(simd),
            ..Default::default()
        }
    }

    /// The half stencil of home cell `k` in the sorted arrays: the end of the run that holds
    /// the rest of the cell and the cell East of it, and the run of the three cells above it
    /// (empty on the top row).
    #[inline(always)]
    fn stencil(&self, k: usize) -> (usize, (usize, usize)) {
        let (ncx, st) = (self.grid.ncx, &self.start);
        let (r, cx) = (k / ncx, k % ncx);
        let east = st[(k + 2).min(r * ncx + ncx)] as usize;
        let above = if r + 1 < self.grid.ncz {
            let up = (r + 1) * ncx;
            let (a, b) = (up + cx.saturating_sub(1), up + (cx + 2).min(ncx));
            (st[a] as usize, st[b] as usize)
        } else {
            (0, 0)
        };
        (east, above)
    }

    /// `row(r, off, sums)` for every cell row `r`, in two phases: the even rows on all threads
    /// at once, then the odd rows. `sums` is the part of `buf` (one entry per sorted particle)
    /// that home row `r` may write, its own particles and those of row `r + 1`, starting at
    /// sorted position `off`: the rows of one phase never write the same entry, and each
    /// entry receives its sums in an order set by the sorted layout alone (its own row's
    /// sweep and the sweep of the row below, in a fixed phase order), so the sums are the
    /// same bytes on any number of threads. The rows' results are joined with `join`, which
    /// must not depend on the order of its operands (the rows finish in any order).
    fn by_rows<T, R, F, J>(&self, buf: &mut [T], id: R, row: F, join: J) -> R
    where
        T: Send,
        R: Copy + Send + Sync,
        F: Fn(usize, usize, &mut [T]) -> R + Sync,
        J: Fn(R, R) -> R + Sync,
    {
        let (ncx, ncz) = (self.grid.ncx, self.grid.ncz);
        let row_start = |r: usize| self.start[(r * ncx).min(ncx * ncz)] as usize;
        let mut acc = id;
        for phase in 0..2 {
            let mut tasks: Vec<(usize, usize, &mut [T])> = Vec::new();
            let mut rest: &mut [T] = &mut *buf;
            let mut taken = 0usize;
            for r in (phase..ncz).step_by(2) {
                let (a, b) = (row_start(r), row_start(r + 2));
                let (_, tail) = std::mem::take(&mut rest).split_at_mut(a - taken);
                let (mine, tail) = tail.split_at_mut(b - a);
                tasks.push((r, a, mine));
                rest = tail;
                taken = b;
            }
            acc = join(acc, largest_first(tasks, id, &row, &join));
        }
        acc
    }

    /// Bytes held per particle (capacities of the arrays).
    pub fn bytes(&self) -> usize {
        let f = |v: &Vec<f32>| v.capacity() * 4;
        f(&self.x)
            + f(&self.z)
            + self.rec.capacity() * std::mem::size_of::<Rec>()
            + self.bnd.capacity() * 4
            + self.idx.capacity() * 4
            + self.cell.capacity() * 4
            + self.start.capacity() * 4
            + self.counts.capacity() * 4
            + self.slots.capacity() * 4
            + self.out.capacity() * 32
    }

    /// Counting sort of the active particles by cell, into the arrays (padded by `WIDE`
    /// far-away particles so that a lane group never reads past the end), in two passes over
    /// the particles on all threads with a serial prefix over the cells between them:
    /// - the bounds of the active particles and, in the last sort's grid, every particle's
    ///   cell and each block's count per cell ([`FastEngine::count`]); only when the bounds
    ///   give another grid (the first sort, a wall that moved the bounds, a particle beyond
    ///   them) are the cells counted again in the new one;
    /// - the placement ([`FastEngine::place`]): each particle's sorted position, and its
    ///   values copied there.
    ///
    /// Afterwards `cell` holds every run particle's sorted position (`u32::MAX` for an
    /// inactive one).
    pub(crate) fn sort<K: Real>(&mut self, p: &[Particle<K>], nb: usize, cell_w: f32) {
        let np = p.len();
        let len = thread_block_len(np);
        // the blocks of `len` particles, each on its own thread (`on_threads`) with its own
        // block of counts (none without particles)
        let blocks = np.div_ceil(len);
        // every entry of `cell`, `slots`, `start` and `idx` is written below, and each block
        // zeroes its own counts: resized only, none filled serially
        self.cell.resize(np, u32::MAX);
        let last = (self.grid.cell_w == cell_w).then_some(self.grid);
        let bounds = match &last {
            Some(g) => self.count(p, len, blocks, g, true),
            None => p
                .par_iter()
                .with_min_len(PAR_MIN)
                .fold(|| NO_BOUNDS, |b, q| b.with(q))
                .reduce(|| NO_BOUNDS, Bounds::join),
        };
        let grid = Grid::new(bounds, cell_w);
        if last != Some(grid) {
            self.count(p, len, blocks, &grid, false);
        }
        self.grid = grid;
        let ncell = grid.ncx * grid.ncz;
        // every cell's first position, and each block's first position in it (after the
        // cell's earlier blocks): one serial pass over the cells, the blocks' counts in order
        self.start.resize(ncell + 1, 0);
        self.slots.resize(blocks * ncell, 0);
        let mut next = 0u32;
        for k in 0..ncell {
            self.start[k] = next;
            for b in 0..blocks {
                self.slots[b * ncell + k] = next;
                next += self.counts[b * ncell + k];
            }
        }
        self.start[ncell] = next;
        let n = next as usize;
        let m = n + WIDE;
        // every sorted entry is written by the placement: the arrays are only resized (no
        // serial fill of what it overwrites), the padding set
        self.idx.resize(n, 0);
        self.x.resize(m, 0.0);
        self.z.resize(m, 0.0);
        self.rec.resize(m, Rec::default());
        self.bnd.resize(m, 0);
        // the sweep's sums, set to zero by the sweep itself (`View::sweep`)
        self.out.resize(n, [0.0; 8]);
        // far away from everything, so that padding lanes never pass the distance test
        self.x[n..].fill(f32::MAX);
        self.z[n..].fill(f32::MAX);
        self.bnd[n..].fill(0);
        for r in &mut self.rec[n..] {
            *r = Rec::default();
            r.0[REC_RHO] = 1.0;
        }
        self.place(p, nb, len, ncell);
    }

    /// The cell of every particle of `p` in `grid` (`u32::MAX`: inactive) into `cell`, and
    /// each block of `len` particles' count per cell into its block of `counts`; with
    /// `bounds`, also the bounds of the active particles (else none).
    fn count<K: Real>(
        &mut self,
        p: &[Particle<K>],
        len: usize,
        blocks: usize,
        grid: &Grid,
        bounds: bool,
    ) -> Bounds {
        let ncell = grid.ncx * grid.ncz;
        self.counts.resize(blocks * ncell, 0);
        let parts = self
            .cell
            .chunks_mut(len)
            .zip(p.chunks(len))
            .zip(self.counts.chunks_mut(ncell));
        on_threads(parts, |_, ((cells, ps), c)| {
            c.fill(0);
            let mut b = NO_BOUNDS;
            for (k, q) in cells.iter_mut().zip(ps) {
                if bounds {
                    b = b.with(q);
                }
                *k = grid.cell_of(q);
                if *k != u32::MAX {
                    c[*k as usize] += 1;
                }
            }
            b
        })
        .into_iter()
        .fold(NO_BOUNDS, Bounds::join)
    }

    /// The placement of the stable counting sort: each block takes, for every particle in
    /// particle order, the next position of its cell from the block's `slots` (the prefix
    /// gave every block its first position in every cell, after the cell's earlier blocks),
    /// so a particle's position is the one a single pass in particle order gives it, whatever
    /// the number of blocks. The position goes into `cell`; the particle's run index, f32
    /// values and boundary flag go to that position of the sorted arrays.
    fn place<K: Real>(&mut self, p: &[Particle<K>], nb: usize, len: usize, ncell: usize) {
        let n = self.idx.len();
        let dst = SortedSlots {
            idx: self.idx.as_mut_ptr(),
            x: self.x.as_mut_ptr(),
            z: self.z.as_mut_ptr(),
            rec: self.rec.as_mut_ptr(),
            bnd: self.bnd.as_mut_ptr(),
            n,
        };
        let parts = self.cell.chunks_mut(len).zip(self.slots.chunks_mut(ncell));
        on_threads(parts, |b, (cells, next)| {
            let first = b * len;
            for (i, k) in (first..).zip(cells.iter_mut()) {
                if *k == u32::MAX {
                    continue;
                }
                let s = next[*k as usize];
                next[*k as usize] += 1;
                *k = s;
                dst.put(s as usize, i, &p[i], nb);
            }
        });
    }

    /// `ac_main` in the fast layout: the same start and end, the pair sums of the two-phase
    /// sweep, then `correct` (gravity `grav`, the XSPH velocities) in the same pass as the
    /// sums put back. Returns the new `visc_dt` and the number of interacting pairs (each
    /// counted once).
    #[allow(clippy::too_many_arguments)]
    pub fn ac<K: Real, Kern: Kernel, Visc: Viscosity>(
        &mut self,
        p: &mut [Particle<K>],
        acc: &mut [Acc],
        rates: &mut [Rates],
        c: &PairConsts,
        nstart: usize,
        eps: f32,
        visc_dt: f32,
        vort: bool,
        grav: (f32, f32),
    ) -> (f32, u64) {
        // no corrections' sums: `check` refuses every option that reads them
        ac_begin(p, acc, &mut [], c.nb, 0, nstart, vort);
        self.sort(p, c.nb, c.kc.reach2.sqrt());
        // one entry per sorted particle, zeroed by the sweep
        let mut out = std::mem::take(&mut self.out);
        let view = View { e: self, c, vort };
        let (vd, evals) = view.sweep::<Kern, Visc>(&mut out);
        debug_assert!(acc.len() == p.len() && rates.len() == p.len());
        // back into the run's order, `ac_end`'s rates from them and `correct`, in one pass on
        // all threads, each on its own share of the walls and of the fluid (`shares`,
        // `on_threads`; `cell` now holds the sorted positions; an inactive particle keeps the
        // sums `ac_begin` cleared). Per particle, the order of `ac_end` then `correct`: the
        // end of `ac_end` (`ac_end_correction`) does nothing here, since `check` refuses the
        // kernel correction.
        debug_assert!(c.kcorr != KernelCorrection::Kc);
        let (nb, (grx, grz)) = (c.nb, grav);
        let p: &[Particle<K>] = p;
        let sh = shares(acc.len(), nb);
        let blocks = (cut_mut(acc, &sh).into_iter().zip(cut_mut(rates, &sh)))
            .zip(cut(&self.cell, &sh).into_iter().zip(cut(p, &sh)))
            .zip(&sh);
        on_threads(blocks, |_, (((acc, rates), (cell, p)), sh)| {
            let pieces = (acc.into_iter().zip(rates)).zip(cell.into_iter().zip(p));
            for (((acc, rates), (cell, p)), range) in pieces.zip(sh) {
                let each = acc.iter_mut().zip(rates.iter_mut()).zip(cell.iter().zip(p));
                for (i, ((a, r), (&s, q))) in range.clone().zip(each) {
                    if s != u32::MAX {
                        let o = &out[s as usize];
                        a.ax = o[0];
                        a.az = o[1];
                        a.ar = o[2];
                        a.ux = o[3];
                        a.wx = o[4];
                        a.ate = o[5];
                        if vort {
                            a.curl_a = o[6];
                            a.curl_b = o[7];
                        }
                    }
                    if i >= nstart {
                        rates_of_sums(r, a, eps);
                    }
                    if i >= nb {
                        correct_particle(q, r, grx, grz);
                    }
                }
            }
        });
        self.out = out;
        (if vd > visc_dt { vd } else { visc_dt }, evals)
    }
}

impl<K: Real> FluidPairs<K> for FastEngine {
    /// The fluid–fluid pairs of the layout as last sorted, with the half stencil of `ac` (the
    /// later particles of the home cell and the cell East of it, then the three cells above),
    /// the distances from the run's own positions, in their precision, as the parity engine's
    /// sweep computes them. The sums are kept in sorted order while the rows are swept in the
    /// two phases of `FastEngine::by_rows`, on all threads, then put back in the run's order.
    fn sweep_into<Kern, O>(&self, p: &[Particle<K>], kc: &KernelConsts, data: &mut [O::S], op: &O)
    where
        Kern: Kernel,
        O: ArrayOp<K>,
    {
        let mut sorted: Vec<O::S> = self.idx.par_iter().map(|&i| data[i as usize]).collect();
        let row = |r: usize, off: usize, s: &mut [O::S]| {
            for k in r * self.grid.ncx..(r + 1) * self.grid.ncx {
                let (east, above) = self.stencil(k);
                for a in self.start[k] as usize..self.start[k + 1] as usize {
                    if self.bnd[a] != 0 {
                        continue;
                    }
                    let i = self.idx[a] as usize;
                    let (xi, zi) = (p[i].x, p[i].z);
                    for b in (a + 1..east).chain(above.0..above.1) {
                        if self.bnd[b] != 0 {
                            continue;
                        }
                        let j = self.idx[b] as usize;
                        let (drx, drz) = (xi - p[j].x, zi - p[j].z);
                        let rr2 = (drx * drx + drz * drz).to_f32();
                        if rr2 < kc.reach2 && rr2 > 1.0e-18 {
                            let w = Kern::eval(kc, rr2, drx, drz);
                            // b > a: the later particle of the stencil
                            let (lo, hi) = s.split_at_mut(b - off);
                            let both = (&mut lo[a - off], &mut hi[0]);
                            op.pair(both, p, Pair::new(i, j, drx, drz, rr2), w);
                        }
                    }
                }
            }
        };
        self.by_rows(&mut sorted, (), |r, off, s| row(r, off, s), |_, _| ());
        data.par_iter_mut()
            .zip(&self.cell)
            .with_min_len(PAR_MIN)
            .filter(|(_, &s)| s != u32::MAX)
            .for_each(|(d, &s)| *d = sorted[s as usize]);
    }
}

impl View<'_> {
    /// Every pair once, scattered into both particles, the rows in the two phases of
    /// [`FastEngine::by_rows`] (the same bytes on any number of threads). Returns the largest
    /// `visc_dt` candidate and the number of interacting pairs.
    ///
    /// `out` may hold anything on entry: each row of the first phase (the even rows) first
    /// zeroes the entries it may write, its own row's and the row above's. Those slices of
    /// the even rows cover every sorted particle once, and the first phase ends before the
    /// second begins, so every entry is zeroed once, before any sum reaches it, by the thread
    /// that goes on to add to it. (The placement zeroed them before, from the thread of the
    /// particle's block in the run's order: on two threads, that wrote half the entries from
    /// the other core, the one the sweep would not run them on.)
    fn sweep<Kern: Kernel, Visc: Viscosity>(&self, out: &mut [[f32; 8]]) -> (f32, u64) {
        let code = self.e.code;
        self.e.by_rows(
            out,
            (f32::MIN, 0),
            |r, off, slice| {
                if r % 2 == 0 {
                    slice.fill([0.0; 8]);
                }
                self.row_in::<Kern, Visc>(code, r, off, slice)
            },
            |a, b| (a.0.max(b.0), a.1 + b.1),
        )
    }

    /// The row sweep of `code` on home row `r` (see [`View::sweep`]).
    #[inline(always)]
    fn row_in<Kern: Kernel, Visc: Viscosity>(
        &self,
        code: Code,
        r: usize,
        off: usize,
        slice: &mut [[f32; 8]],
    ) -> (f32, u64) {
        match code {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the CPU has AVX-512F, AVX2 and POPCNT (`Code::of`)
            Code::Avx512 => unsafe { self.row_avx512::<Kern, Visc>(r, off, slice) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the CPU has AVX2 and POPCNT (`Code::of`)
            Code::Avx2 => unsafe { self.row_avx2::<Kern, Visc>(r, off, slice) },
            _ => self.row::<Kern, Visc>(r, off, slice, false, false),
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,popcnt")]
    unsafe fn row_avx2<Kern: Kernel, Visc: Viscosity>(
        &self,
        r: usize,
        off: usize,
        out: &mut [[f32; 8]],
    ) -> (f32, u64) {
        self.row::<Kern, Visc>(r, off, out, true, false)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,popcnt,avx512f")]
    unsafe fn row_avx512<Kern: Kernel, Visc: Viscosity>(
        &self,
        r: usize,
        off: usize,
        out: &mut [[f32; 8]],
    ) -> (f32, u64) {
        self.row::<Kern, Visc>(r, off, out, true, true)
    }

    /// The pairs of home row `r`: for every particle, the later particles of its own cell and
    /// those of the cell East of it (one run of the sorted arrays), then the three cells
    /// above it (another run). The candidates inside the reach are listed first (their
    /// indices only), then evaluated eight at a time in vector lanes (`wide`, AVX-512:
    /// sixteen at a time while more than eight are left, as two chunks of eight whose sums
    /// are added in the same order); the home particle's sums stay in the lanes until its
    /// last neighbour, the neighbours' are added one by one. `out[k]` holds sorted particle
    /// `off + k`. `avx2` and `wide` may be set only where the CPU has them.
    #[inline(always)]
    fn row<Kern: Kernel, Visc: Viscosity>(
        &self,
        r: usize,
        off: usize,
        out: &mut [[f32; 8]],
        avx2: bool,
        wide: bool,
    ) -> (f32, u64) {
        // the wide chunks exist on x86-64 only
        debug_assert!(!wide || cfg!(target_arch = "x86_64"));
        let e = self.e;
        let reach2 = self.c.kc.reach2;
        let ncx = e.grid.ncx;
        // the padding particle, far from everything: it fills the lanes after the last neighbour
        let pad = e.idx.len() as u32;
        let mut nbr = Listed::default();
        let (xs, zs, bs) = (&e.x[..], &e.z[..], &e.bnd[..]);
        let cols = e.columns();
        let mut evals = 0u64;
        // the chunks' neighbour sums (each chunk writes all of them) and the largest `visc_dt`
        // candidates of the whole row, lane by lane (a maximum, so in any order)
        let mut sums = LaneSums {
            nbr: [[0.0; LANES]; 8],
            vd: [f32::MIN; LANES],
            home: [[0.0; LANES]; 8],
        };
        let mut wide_sums = LaneSums {
            nbr: [[0.0; WIDE]; 8],
            vd: [f32::MIN; WIDE],
            home: [[0.0; WIDE]; 8],
        };
        for cx in 0..ncx {
            let k = r * ncx + cx;
            let (ha, hb) = (e.start[k] as usize, e.start[k + 1] as usize);
            let (east, above) = e.stencil(k);
            for i in ha..hb {
                let (xi, zi, bi) = (e.x[i], e.z[i], e.bnd[i]);
                let runs = [(i + 1, east), above];
                // the neighbours of i: every candidate is written, the count moves on only for
                // those inside the reach (no branch to mispredict)
                let cand: usize = runs.iter().map(|&(a, b)| b.saturating_sub(a)).sum();
                if nbr.len() < cand + 2 * LANES {
                    nbr.resize(cand + 2 * LANES, pad);
                }
                let mut n = 0usize;
                for &(a, b) in &runs {
                    if a >= b {
                        continue;
                    }
                    #[cfg(target_arch = "x86_64")]
                    if wide {
                        // SAFETY: AVX-512F is checked by `Code::of`; the columns are padded by
                        // WIDE and `nbr` has room for WIDE past the last candidate
                        n = unsafe {
                            list_avx512(xs, zs, bs, a, b, (xi, zi, bi), reach2, &mut nbr, n)
                        };
                        continue;
                    }
                    #[cfg(target_arch = "x86_64")]
                    if avx2 {
                        // SAFETY: AVX2 and POPCNT are checked by `Code::of`; the columns are
                        // padded by WIDE and `nbr` has room for WIDE past the last candidate
                        n = unsafe {
                            list_avx2(xs, zs, bs, a, b, (xi, zi, bi), reach2, &mut nbr, n)
                        };
                        continue;
                    }
                    let cols = xs[a..b].iter().zip(&zs[a..b]).zip(&bs[a..b]);
                    for (j, ((&xj, &zj), &bj)) in (a as u32..).zip(cols) {
                        let drx = xi - xj;
                        let drz = zi - zj;
                        let rr2 = drx * drx + drz * drz;
                        (nbr.idx[n], nbr.dx[n], nbr.dz[n]) = (j, drx, drz);
                        n += ((rr2 < reach2) & (rr2 > 1.0e-18) & ((bi & bj) == 0)) as usize;
                    }
                }
                nbr.pad(n, pad);
                if n == 0 {
                    continue;
                }
                let hm = Home {
                    c: self.c,
                    vort: self.vort,
                    pi: sorted_particle(cols.particle(i)),
                    bi,
                };
                let mut home = [[0.0f32; LANES]; 8];
                let mut s0 = 0;
                while s0 < n {
                    #[cfg(target_arch = "x86_64")]
                    if wide && n - s0 > LANES {
                        let idx: &[u32; WIDE] = nbr.idx[s0..s0 + WIDE].try_into().expect("padded");
                        // SAFETY: the CPU has AVX-512F and AVX2 (`wide` is set only then); the
                        // indices are sorted particles or the padding particle, all inside
                        // every padded column, and the live ones are in this row's write range
                        unsafe {
                            let mut lanes = Lanes::<WIDE>::zero();
                            for half in 0..2 {
                                let at = half * LANES;
                                let part: &[u32; LANES] =
                                    idx[at..at + LANES].try_into().expect("a half");
                                fill_lanes_avx2(&cols, part, self.vort, &mut lanes, at);
                            }
                            lanes.c[0].copy_from_slice(&nbr.dx[s0..s0 + WIDE]);
                            lanes.c[1].copy_from_slice(&nbr.dz[s0..s0 + WIDE]);
                            pairs_avx512::<Kern, Visc>(&hm, &lanes, &mut home, &mut wide_sums);
                            for half in 0..2 {
                                let at = half * LANES;
                                let part: &[u32; LANES] =
                                    idx[at..at + LANES].try_into().expect("a half");
                                let live = (n - s0 - at).min(LANES);
                                scatter_avx2(&wide_sums.nbr, at, part, live, off, out);
                            }
                        }
                        s0 += WIDE;
                        continue;
                    }
                    let idx: &[u32; LANES] = nbr.idx[s0..s0 + LANES].try_into().expect("padded");
                    #[cfg(target_arch = "x86_64")]
                    // SAFETY: AVX2 is checked by `Code::of`; the indices are sorted particles or
                    // the padding particle, all inside every padded column
                    let mut lanes = if avx2 {
                        unsafe { lanes_of_avx2(&cols, idx, self.vort) }
                    } else {
                        lanes_of(&cols, idx)
                    };
                    #[cfg(not(target_arch = "x86_64"))]
                    let mut lanes = lanes_of(&cols, idx);
                    lanes.c[0].copy_from_slice(&nbr.dx[s0..s0 + LANES]);
                    lanes.c[1].copy_from_slice(&nbr.dz[s0..s0 + LANES]);
                    if avx2 {
                        #[cfg(target_arch = "x86_64")]
                        // SAFETY: the CPU has AVX2 (checked by `Code::of`)
                        unsafe {
                            pairs_avx2::<Kern, Visc>(&hm, &lanes, &mut home, &mut sums)
                        };
                    } else {
                        pairs::<Kern, Visc, LANES>(&hm, &lanes, &mut home, &mut sums);
                    }
                    let live = &idx[..(n - s0).min(LANES)];
                    s0 += LANES;
                    #[cfg(target_arch = "x86_64")]
                    if avx2 {
                        // SAFETY: AVX2 is checked by `Code::of`; every live index is a sorted
                        // particle of this row's write range
                        unsafe { scatter_avx2(&sums.nbr, 0, idx, live.len(), off, out) };
                        continue;
                    }
                    for (l, &j) in live.iter().enumerate() {
                        for (o, s) in out[j as usize - off].iter_mut().zip(&sums.nbr) {
                            *o += s[l];
                        }
                    }
                }
                for (o, s) in out[i - off].iter_mut().zip(&home) {
                    *o += lane_sum(s);
                }
                evals += n as u64;
            }
        }
        let vd = sums
            .vd
            .iter()
            .chain(&wide_sums.vd)
            .fold(f32::MIN, |a, &b| a.max(b));
        (vd, evals)
    }
}

/// The eight lanes of a vector summed in a fixed order (pairwise).
#[inline(always)]
fn lane_sum(s: &[f32; LANES]) -> f32 {
    ((s[0] + s[4]) + (s[2] + s[6])) + ((s[1] + s[5]) + (s[3] + s[7]))
}

/// `N` neighbours of one home particle, copied into lanes.
#[derive(Clone, Copy)]
struct Lanes<const N: usize> {
    /// the columns of [`Columns`], lane by lane, but for the first two: the differences
    /// `xi - xj` and `zi - zj` the listing computed ([`Listed`])
    c: [[f32; N]; NCOL],
    bnd: [u32; N],
}

impl<const N: usize> Lanes<N> {
    fn zero() -> Self {
        Lanes {
            c: [[0.0; N]; NCOL],
            bnd: [0; N],
        }
    }
}

/// The home particle of [`pairs`], with what its pairs read besides the lanes.
struct Home<'a> {
    c: &'a PairConsts,
    vort: bool,
    pi: Particle<f32>,
    /// 1 for a boundary particle
    bi: u32,
}

/// The neighbours of one home particle as the listing of [`View::row`] writes them: their
/// sorted indices and the differences of their coordinates from the home particle's, the
/// same `f32` values as the distance test's, so that the lanes need not gather x and z.
#[derive(Default)]
struct Listed {
    idx: Vec<u32>,
    dx: Vec<f32>,
    dz: Vec<f32>,
}

impl Listed {
    fn len(&self) -> usize {
        self.idx.len()
    }

    fn resize(&mut self, m: usize, pad: u32) {
        self.idx.resize(m, pad);
        self.dx.resize(m, f32::MAX);
        self.dz.resize(m, f32::MAX);
    }

    /// The `LANES` entries after the last neighbour: the padding particle, far away (its
    /// squared distance infinite, never inside the reach).
    fn pad(&mut self, n: usize, pad: u32) {
        self.idx[n..n + LANES].fill(pad);
        self.dx[n..n + LANES].fill(f32::MAX);
        self.dz[n..n + LANES].fill(f32::MAX);
    }
}

/// What [`pairs`] writes for a chunk of `N` lanes: the neighbours' sums (ax, az, ar, ux, wx,
/// ate, curl_a, curl_b, sum by sum, so the lanes vectorise), and the largest `visc_dt`
/// candidate per lane so far.
struct LaneSums<const N: usize> {
    nbr: [[f32; N]; 8],
    vd: [f32; N],
    /// the home particle's sums of the chunk, where it is wider than eight lanes
    home: [[f32; N]; 8],
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn pairs_avx2<Kern: Kernel, Visc: Viscosity>(
    h: &Home<'_>,
    ln: &Lanes<LANES>,
    home: &mut [[f32; LANES]; 8],
    sums: &mut LaneSums<LANES>,
) {
    pairs::<Kern, Visc, LANES>(h, ln, home, sums)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn pairs_avx512<Kern: Kernel, Visc: Viscosity>(
    h: &Home<'_>,
    ln: &Lanes<WIDE>,
    home: &mut [[f32; LANES]; 8],
    sums: &mut LaneSums<WIDE>,
) {
    pairs::<Kern, Visc, WIDE>(h, ln, home, sums);
    add_halves_avx512(&sums.home, home);
}

/// The pairs of the home particle with the `N` particles of `ln`, one per lane (the compiler
/// turns the loop into N-wide instructions). In a chunk of eight the home particle's sums are
/// added into `home`; in a wider one they are written into `sums.home`, which
/// [`pairs_avx512`] then adds into `home` ([`add_halves_avx512`]); the neighbours' are written
/// into `sums.nbr`. A lane outside the reach (the padding) gives zero.
#[inline(always)]
fn pairs<Kern: Kernel, Visc: Viscosity, const N: usize>(
    h: &Home<'_>,
    ln: &Lanes<N>,
    home: &mut [[f32; LANES]; 8],
    sums: &mut LaneSums<N>,
) {
    let (pi, bi, vort) = (&h.pi, h.bi, h.vort);
    let (js, vd) = (&mut sums.nbr, &mut sums.vd);
    // the home particle's sums of this chunk lane by lane, where the chunk is wider than `home`
    let hs = &mut sums.home;
    // a local copy, so that every constant is known to be readable in every lane
    let c = *h.c;
    let reach2 = c.kc.reach2;
    let zero_tau = [0.0f32; 3];
    // the vorticity test of pair_sums reads only whether each index is below nb
    let side = |b: u32| if b != 0 { 0 } else { c.nb };
    let side_i = side(bi);
    for l in 0..N {
        let pj = sorted_particle(std::array::from_fn(|k| ln.c[k][l]));
        let (drx, drz) = (ln.c[0][l], ln.c[1][l]);
        let rr2 = drx * drx + drz * drz;
        let (pre, v) =
            prelude_of::<f32, Kern>(&c, pi, &pj, drx, drz, rr2, |_, fx, fz| (fx, fz, fx, fz));
        let mut ai = Acc::default();
        let mut aj = Acc::default();
        pair_sums::<f32, Visc, false>(
            &c,
            vort,
            pi,
            &pj,
            side_i,
            side(ln.bnd[l]),
            &pre,
            &mut ai,
            &mut aj,
            None,
            &zero_tau,
            &zero_tau,
            FluidPair::Plain,
        );
        // the mask applied to the bits (a select, never a conditional store: masked stores
        // are slow, and a padding lane may hold NaN, which a multiplication by 0 keeps)
        let keep = 0u32.wrapping_sub((rr2 < reach2) as u32);
        let pick = |x: f32, or: f32| f32::from_bits((x.to_bits() & keep) | (or.to_bits() & !keep));
        let si = [
            ai.ax, ai.az, ai.ar, ai.ux, ai.wx, ai.ate, ai.curl_a, ai.curl_b,
        ];
        let sj = [
            aj.ax, aj.az, aj.ar, aj.ux, aj.wx, aj.ate, aj.curl_a, aj.curl_b,
        ];
        for q in 0..8 {
            if N == LANES {
                home[q][l % LANES] += pick(si[q], 0.0);
            } else {
                hs[q][l] = pick(si[q], 0.0);
            }
            js[q][l] = pick(sj[q], 0.0);
        }
        vd[l] = vd[l].max(pick(v, f32::MIN));
    }
}

/// The number of f32 values of a sorted particle: x, z and its [`Rec`].
const NCOL: usize = 10;

/// A sorted particle's u, w, rho, p, pm, cs, pr and pvol in one aligned 32-byte record, so
/// that eight neighbours fill their lanes with eight vector loads and a transposition
/// (x, z and the boundary flag stay in columns: the listing reads them eight at a time).
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(32))]
struct Rec([f32; 8]);

/// Where rho is in a [`Rec`].
const REC_RHO: usize = 2;

/// The sorted arrays.
#[derive(Clone, Copy)]
struct Columns<'a> {
    x: &'a [f32],
    z: &'a [f32],
    rec: &'a [Rec],
    /// 1 for a boundary particle
    bnd: &'a [u32],
}

impl Columns<'_> {
    /// Sorted particle `i` in the order of [`sorted_particle`].
    #[inline(always)]
    fn particle(&self, i: usize) -> [f32; NCOL] {
        let r = &self.rec[i].0;
        [
            self.x[i], self.z[i], r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7],
        ]
    }
}

/// A sorted particle as the pair formulas read it, from its columns (in [`Columns`]' order).
#[inline(always)]
fn sorted_particle([x, z, u, w, rho, p, pm, cs, pr, pvol]: [f32; NCOL]) -> Particle<f32> {
    Particle {
        x,
        z,
        u,
        w,
        rho,
        p,
        pm,
        cs,
        te: 0.0,
        pr,
        pvol,
        one_over_rho: 0.0,
        iflag: 1,
    }
}

/// The records and boundary flags of the sorted particles `idx` copied into lanes (the
/// first two lanes, the differences, are the listing's).
#[inline(always)]
fn lanes_of(cols: &Columns<'_>, idx: &[u32; LANES]) -> Lanes<LANES> {
    let mut ln = Lanes::zero();
    for (l, &j) in idx.iter().enumerate() {
        let j = j as usize;
        for (lane, v) in ln.c[2..].iter_mut().zip(&cols.rec[j].0) {
            lane[l] = *v;
        }
        ln.bnd[l] = cols.bnd[j];
    }
    ln
}

/// For every mask of eight lanes, the lanes that are set, in order, then zeros: the
/// permutation that packs the set lanes at the front.
const PACK: [[u32; LANES]; 256] = {
    let mut t = [[0u32; LANES]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut k, mut l) = (0, 0);
        while l < LANES {
            if m & (1 << l) != 0 {
                t[m][k] = l as u32;
                k += 1;
            }
            l += 1;
        }
        m += 1;
    }
    t
};

/// The listing of [`View::row`] over candidates `a..b` in AVX2, eight at a time: the same
/// distance test (`f32` differences, squares and sum), the indices of those inside the reach
/// packed into `nbr.idx` from `n` on, their differences `xi - xj` and `zi - zj` into
/// `nbr.dx` and `nbr.dz` by the same permutation. Returns the new count.
///
/// # Safety
/// The CPU has AVX2 and POPCNT (the count of the packed lanes); the columns hold `b + LANES`
/// particles or more; each of `nbr`'s lists holds `n + (b - a) + LANES` entries or more.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,popcnt")]
#[allow(clippy::too_many_arguments)]
unsafe fn list_avx2(
    xs: &[f32],
    zs: &[f32],
    bs: &[u32],
    a: usize,
    b: usize,
    (xi, zi, bi): (f32, f32, u32),
    reach2: f32,
    nbr: &mut Listed,
    mut n: usize,
) -> usize {
    use std::arch::x86_64::*;
    debug_assert!(b + LANES <= xs.len() && b + LANES <= zs.len() && b + LANES <= bs.len());
    debug_assert!(n + (b - a) + LANES <= nbr.len());
    let (vx, vz) = (_mm256_set1_ps(xi), _mm256_set1_ps(zi));
    let (vr, vtiny) = (_mm256_set1_ps(reach2), _mm256_set1_ps(1.0e-18));
    let vb = _mm256_set1_epi32(bi as i32);
    let iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let mut j = a;
    while j < b {
        let drx = _mm256_sub_ps(vx, _mm256_loadu_ps(xs.as_ptr().add(j)));
        let drz = _mm256_sub_ps(vz, _mm256_loadu_ps(zs.as_ptr().add(j)));
        let rr2 = _mm256_add_ps(_mm256_mul_ps(drx, drx), _mm256_mul_ps(drz, drz));
        let inside = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_LT_OQ>(rr2, vr),
            _mm256_cmp_ps::<_CMP_GT_OQ>(rr2, vtiny),
        );
        let bj = _mm256_loadu_si256(bs.as_ptr().add(j) as *const __m256i);
        let both = _mm256_cmpeq_epi32(_mm256_and_si256(vb, bj), _mm256_setzero_si256());
        let mut m = _mm256_movemask_ps(_mm256_and_ps(inside, _mm256_castsi256_ps(both))) as u32;
        if b - j < LANES {
            m &= (1u32 << (b - j)) - 1;
        }
        let perm = _mm256_loadu_si256(PACK[m as usize].as_ptr() as *const __m256i);
        let idx = _mm256_add_epi32(_mm256_set1_epi32(j as i32), iota);
        _mm256_storeu_si256(
            nbr.idx.as_mut_ptr().add(n) as *mut __m256i,
            _mm256_permutevar8x32_epi32(idx, perm),
        );
        let (pdx, pdz) = (nbr.dx.as_mut_ptr().add(n), nbr.dz.as_mut_ptr().add(n));
        _mm256_storeu_ps(pdx, _mm256_permutevar8x32_ps(drx, perm));
        _mm256_storeu_ps(pdz, _mm256_permutevar8x32_ps(drz, perm));
        n += m.count_ones() as usize;
        j += LANES;
    }
    n
}

/// `home[q][l] += t[q][l]`, then `home[q][l] += t[q][8 + l]`: a chunk of sixteen lanes'
/// home sums added as two chunks of eight add them (the same two additions in the same
/// order), in registers.
///
/// # Safety
/// The CPU has AVX-512F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn add_halves_avx512(t: &[[f32; WIDE]; 8], home: &mut [[f32; LANES]; 8]) {
    use std::arch::x86_64::*;
    for (h, t) in home.iter_mut().zip(t) {
        let v = _mm512_loadu_ps(t.as_ptr());
        let lo = _mm512_castps512_ps256(v);
        let hi = _mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(_mm512_castps_pd(v)));
        let sum = _mm256_add_ps(_mm256_add_ps(_mm256_loadu_ps(h.as_ptr()), lo), hi);
        _mm256_storeu_ps(h.as_mut_ptr(), sum);
    }
}

/// [`list_avx2`] in AVX-512, sixteen candidates at a time: the same distance test, the
/// candidates inside the reach compressed (in their order) into `nbr` from `n` on. Returns the
/// new count.
///
/// # Safety
/// The CPU has AVX-512F; the columns hold `b + WIDE` particles or more; each of `nbr`'s lists
/// holds `n + (b - a) + WIDE` entries or more.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[allow(clippy::too_many_arguments)]
unsafe fn list_avx512(
    xs: &[f32],
    zs: &[f32],
    bs: &[u32],
    a: usize,
    b: usize,
    (xi, zi, bi): (f32, f32, u32),
    reach2: f32,
    nbr: &mut Listed,
    mut n: usize,
) -> usize {
    use std::arch::x86_64::*;
    debug_assert!(b + WIDE <= xs.len() && b + WIDE <= zs.len() && b + WIDE <= bs.len());
    debug_assert!(n + (b - a) + WIDE <= nbr.len());
    let (vx, vz) = (_mm512_set1_ps(xi), _mm512_set1_ps(zi));
    let (vr, vtiny) = (_mm512_set1_ps(reach2), _mm512_set1_ps(1.0e-18));
    let vb = _mm512_set1_epi32(bi as i32);
    let iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    let mut j = a;
    while j < b {
        let drx = _mm512_sub_ps(vx, _mm512_loadu_ps(xs.as_ptr().add(j)));
        let drz = _mm512_sub_ps(vz, _mm512_loadu_ps(zs.as_ptr().add(j)));
        let rr2 = _mm512_add_ps(_mm512_mul_ps(drx, drx), _mm512_mul_ps(drz, drz));
        let inside = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(rr2, vr)
            & _mm512_cmp_ps_mask::<_CMP_GT_OQ>(rr2, vtiny);
        let bj = _mm512_loadu_epi32(bs.as_ptr().add(j) as *const i32);
        // not both boundary particles: (bi & bj) == 0
        let mut m = inside & _mm512_testn_epi32_mask(vb, bj);
        if b - j < WIDE {
            m &= ((1u32 << (b - j)) - 1) as __mmask16;
        }
        let idx = _mm512_add_epi32(_mm512_set1_epi32(j as i32), iota);
        _mm512_storeu_epi32(
            nbr.idx.as_mut_ptr().add(n) as *mut i32,
            _mm512_maskz_compress_epi32(m, idx),
        );
        let (pdx, pdz) = (nbr.dx.as_mut_ptr().add(n), nbr.dz.as_mut_ptr().add(n));
        _mm512_storeu_ps(pdx, _mm512_maskz_compress_ps(m, drx));
        _mm512_storeu_ps(pdz, _mm512_maskz_compress_ps(m, drz));
        n += m.count_ones() as usize;
        j += WIDE;
    }
    n
}

/// The neighbours' sums of one chunk of eight added into their rows of `out`: `nbr[q][at + l]`
/// into `out[idx[l] - off][q]` for the first `live` lanes. The 8 x 8 block is transposed in
/// registers so that each neighbour's eight sums are added with one vector addition; every
/// element receives the same single addition as in the scalar loop, so the bytes are the
/// same. All eight lanes are written, the lanes past `live` into a scratch row, so that the
/// loop has no exit that depends on the neighbour count.
///
/// # Safety
/// The CPU has AVX2; `live` is at most [`LANES`], and each of the first `live` indices is
/// `off` or more and below `off + out.len()`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn scatter_avx2<const N: usize>(
    nbr: &[[f32; N]; 8],
    at: usize,
    idx: &[u32; LANES],
    live: usize,
    off: usize,
    out: &mut [[f32; 8]],
) {
    use std::arch::x86_64::*;
    debug_assert!(at + LANES <= N);
    let rows: [__m256; 8] = std::array::from_fn(|q| _mm256_loadu_ps(nbr[q][at..].as_ptr()));
    // column l of the block: the eight sums of neighbour l
    let col = transpose8(rows);
    debug_assert!(live <= LANES);
    debug_assert!(idx[..live]
        .iter()
        .all(|&j| j as usize >= off && (j as usize) < off + out.len()));
    let mut scratch = [0.0f32; 8];
    let (base, sink) = (out.as_mut_ptr(), scratch.as_mut_ptr());
    for (l, c) in col.iter().enumerate() {
        // a live lane's row (in bounds, above), or the scratch row: a select, not a branch
        let row = base.wrapping_add((idx[l] as usize).wrapping_sub(off)) as *mut f32;
        let o = if l < live { row } else { sink };
        _mm256_storeu_ps(o, _mm256_add_ps(_mm256_loadu_ps(o), *c));
    }
}

/// [`lanes_of`] in AVX2.
///
/// # Safety
/// The CPU has AVX2, and every index of `idx` is below the length of every column.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn lanes_of_avx2(cols: &Columns<'_>, idx: &[u32; LANES], vort: bool) -> Lanes<LANES> {
    let mut ln = Lanes::zero();
    fill_lanes_avx2(cols, idx, vort, &mut ln, 0);
    ln
}

/// Lanes `at..at + 8` of `ln` from the sorted particles `idx`, in AVX2: where the pairs sum
/// the vorticity (`vort`, the only term that reads it), the boundary flag gathered (one
/// instruction), the eight records loaded and transposed into their eight lanes (the first
/// two columns, the differences, are the listing's).
///
/// # Safety
/// The CPU has AVX2, every index of `idx` is below the length of every column, and
/// `at + 8 <= N`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn fill_lanes_avx2<const N: usize>(
    cols: &Columns<'_>,
    idx: &[u32; LANES],
    vort: bool,
    ln: &mut Lanes<N>,
    at: usize,
) {
    use std::arch::x86_64::*;
    debug_assert!(idx.iter().all(|&j| (j as usize) < cols.rec.len()));
    debug_assert!(at + LANES <= N);
    let vi = _mm256_loadu_si256(idx.as_ptr() as *const __m256i);
    if vort {
        ln.bnd[at..at + LANES].copy_from_slice(&gather8_u32(cols.bnd, vi));
    }
    let rec = cols.rec.as_ptr();
    let rows: [__m256; 8] =
        std::array::from_fn(|l| _mm256_load_ps((*rec.add(idx[l] as usize)).0.as_ptr()));
    for (lane, v) in ln.c[2..].iter_mut().zip(transpose8(rows)) {
        _mm256_storeu_ps(lane[at..].as_mut_ptr(), v);
    }
}

/// The 8 x 8 transposition of `r` (row q, lane l into row l, lane q).
///
/// # Safety
/// The CPU has AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn transpose8(r: [std::arch::x86_64::__m256; 8]) -> [std::arch::x86_64::__m256; 8] {
    use std::arch::x86_64::*;
    let t0 = _mm256_unpacklo_ps(r[0], r[1]);
    let t1 = _mm256_unpackhi_ps(r[0], r[1]);
    let t2 = _mm256_unpacklo_ps(r[2], r[3]);
    let t3 = _mm256_unpackhi_ps(r[2], r[3]);
    let t4 = _mm256_unpacklo_ps(r[4], r[5]);
    let t5 = _mm256_unpackhi_ps(r[4], r[5]);
    let t6 = _mm256_unpacklo_ps(r[6], r[7]);
    let t7 = _mm256_unpackhi_ps(r[6], r[7]);
    let s0 = _mm256_shuffle_ps::<0x44>(t0, t2);
    let s1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
    let s2 = _mm256_shuffle_ps::<0x44>(t1, t3);
    let s3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
    let s4 = _mm256_shuffle_ps::<0x44>(t4, t6);
    let s5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
    let s6 = _mm256_shuffle_ps::<0x44>(t5, t7);
    let s7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
    [
        _mm256_permute2f128_ps::<0x20>(s0, s4),
        _mm256_permute2f128_ps::<0x20>(s1, s5),
        _mm256_permute2f128_ps::<0x20>(s2, s6),
        _mm256_permute2f128_ps::<0x20>(s3, s7),
        _mm256_permute2f128_ps::<0x31>(s0, s4),
        _mm256_permute2f128_ps::<0x31>(s1, s5),
        _mm256_permute2f128_ps::<0x31>(s2, s6),
        _mm256_permute2f128_ps::<0x31>(s3, s7),
    ]
}

/// `v[vi[l]]` for the eight lanes of a `u32` column.
///
/// # Safety
/// The CPU has AVX2 and every lane of `vi` indexes `v`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn gather8_u32(v: &[u32], vi: std::arch::x86_64::__m256i) -> [u32; LANES] {
    use std::arch::x86_64::{__m256i, _mm256_i32gather_epi32, _mm256_storeu_si256};
    let mut o = [0u32; LANES];
    _mm256_storeu_si256(
        o.as_mut_ptr() as *mut __m256i,
        _mm256_i32gather_epi32::<4>(v.as_ptr() as *const i32, vi),
    );
    o
}

impl FastEngine {
    /// The sorted arrays, for [`lanes_of`].
    fn columns(&self) -> Columns<'_> {
        Columns {
            x: &self.x,
            z: &self.z,
            rec: &self.rec,
            bnd: &self.bnd,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` particles at pseudo-random positions in `[0, w] x [0, h]`, the first two at the
    /// corners (they set the bounds), every seventh after them lost.
    fn scatter(n: usize, w: f32, h: f32, seed: u64) -> Vec<Particle<f32>> {
        let mut s = seed;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 40) as f32 / (1u64 << 24) as f32
        };
        (0..n)
            .map(|i| {
                let (x, z) = match i {
                    0 => (0.0, 0.0),
                    1 => (w, h),
                    _ => (w * next(), h * next()),
                };
                Particle {
                    x,
                    z,
                    rho: 1000.0 + i as f32,
                    iflag: (i < 2 || i % 7 != 3) as i32,
                    ..Default::default()
                }
            })
            .collect()
    }

    /// What a sort leaves that the sweep reads: the sorted indices, the cells' starts, the
    /// sorted positions, x and rho in sorted order, the grid's size.
    type Layout = (
        Vec<u32>,
        Vec<u32>,
        Vec<u32>,
        Vec<f32>,
        Vec<f32>,
        (usize, usize),
    );

    fn layout(e: &FastEngine) -> Layout {
        let rho = e.rec.iter().map(|r| r.0[REC_RHO]).collect();
        (
            e.idx.clone(),
            e.start.clone(),
            e.cell.clone(),
            e.x.clone(),
            rho,
            (e.grid.ncx, e.grid.ncz),
        )
    }

    #[test]
    fn a_sort_on_the_last_grid_equals_a_fresh_sort() {
        let a = scatter(5000, 2.0, 1.0, 1);
        // the same bounds, the particles moved: the last grid is reused
        let b = scatter(5000, 2.0, 1.0, 2);
        // other bounds: the grid changes, the cells are counted again
        let c = scatter(4000, 3.0, 0.5, 3);
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
            pool.install(|| {
                let mut reused = FastEngine::new(Simd::Scalar);
                for (q, cell_w) in [(&a, 0.05), (&b, 0.05), (&c, 0.05), (&a, 0.07)] {
                    reused.sort(q, 100, cell_w);
                    let mut fresh = FastEngine::new(Simd::Scalar);
                    fresh.sort(q, 100, cell_w);
                    assert_eq!(layout(&reused), layout(&fresh), "{threads} threads");
                    // a stable sort: every active particle once, by cell, in particle order
                    let active = q.iter().filter(|p| p.iflag != 0).count();
                    assert_eq!(fresh.idx.len(), active);
                    for (i, &s) in fresh.cell.iter().enumerate() {
                        if q[i].iflag == 0 {
                            assert_eq!(s, u32::MAX);
                        } else {
                            assert_eq!(fresh.idx[s as usize] as usize, i);
                            assert_eq!(fresh.bnd[s as usize], (i < 100) as u32);
                        }
                    }
                }
            });
        }
    }
}
