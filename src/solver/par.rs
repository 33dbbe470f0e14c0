//! Element-wise loops over the particles on all of rayon's threads.
//!
//! The time steppers' updates (`step_predictor_corrector_2D.f`, `step_symplectic_2D.f`), the
//! start and end of `ac` and `correct` change each particle from its own values only, so
//! splitting them into blocks changes nothing in any particle's arithmetic: both engines'
//! files are the same bytes on any number of threads. Reductions run on all threads only
//! where blocks joined in particle order give the serial loop's value (the time step's
//! maxima, `check_limits`' highest particle, the first non-finite particle); sums whose
//! rounding depends on their order (the energies) and loops that write messages in particle
//! order stay serial.

use super::particles::{Old, Particle, Rates};
use super::real::Real;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// The fewest particles a thread takes of a loop: below it, handing a block to another
/// thread costs more than the block.
pub const PAR_MIN: usize = 1024;

/// The length of the blocks [`on_threads`] cuts a loop over `n` elements into: one block per
/// thread of the pool, as even as can be, but no block under [`PAR_MIN`] (one block for a
/// short loop).
pub fn thread_block_len(n: usize) -> usize {
    n.div_ceil(thread_blocks(n)).max(1)
}

/// How many threads a loop over `n` elements is cut for: one per thread of the pool, but
/// none with fewer than [`PAR_MIN`] elements (one for a short loop).
fn thread_blocks(n: usize) -> usize {
    (n / PAR_MIN).clamp(1, rayon::current_num_threads().max(1))
}

/// Each thread's share of the particles in the element-wise loops over the run's arrays in
/// particle order (the steppers' updates, `ac`'s start, the fast engine's sums put back): for
/// thread `k`, its part of the walls `0..nb` and its part of the fluid `nb..n`, each cut as
/// evenly as can be, as many threads as [`thread_block_len`] cuts the `n` particles for
/// ([`thread_blocks`]).
///
/// Those loops do little for a wall particle (its density every `ndt_DBCPerform` steps, no
/// position or velocity) and most of their work for a fluid one, and the walls come first:
/// one block of `n / 2` particles per thread gave the first thread all the walls and the
/// second 59 % of the fluid (Case1: 801 walls, 4322 fluid). With a part of each, every
/// thread gets the same work in every such loop, whatever the walls' share. All these loops
/// use the same shares, so a particle's values stay with one core from loop to loop.
pub fn shares(n: usize, nb: usize) -> Vec<[std::ops::Range<usize>; 2]> {
    let nb = nb.min(n);
    let t = thread_blocks(n);
    let part = |lo: usize, hi: usize, k: usize| {
        let len = (hi - lo).div_ceil(t);
        (lo + k * len).min(hi)..(lo + (k + 1) * len).min(hi)
    };
    (0..t).map(|k| [part(0, nb, k), part(nb, n, k)]).collect()
}

/// `v` cut into the pieces of [`shares`] `sh` (the walls' pieces, then the fluid's, in
/// particle order), grouped by thread: `[its walls, its fluid]`.
pub fn cut_mut<'a, T>(v: &'a mut [T], sh: &[[std::ops::Range<usize>; 2]]) -> Vec<[&'a mut [T]; 2]> {
    let mut rest = v;
    let mut pieces = Vec::with_capacity(2 * sh.len());
    for side in 0..2 {
        for s in sh {
            let (piece, tail) = std::mem::take(&mut rest).split_at_mut(s[side].len());
            pieces.push(piece);
            rest = tail;
        }
    }
    let fluid = pieces.split_off(sh.len());
    pieces.into_iter().zip(fluid).map(|(w, f)| [w, f]).collect()
}

/// [`cut_mut`] of a shared slice.
pub fn cut<'a, T>(v: &'a [T], sh: &[[std::ops::Range<usize>; 2]]) -> Vec<[&'a [T]; 2]> {
    sh.iter()
        .map(|[w, f]| [&v[w.clone()], &v[f.clone()]])
        .collect()
}

/// `f(k, block)` for every block, block `k` on the pool's thread `k`, on all threads at once
/// (more blocks than threads: the rest on the calling thread, after its own); the results in
/// the blocks' order.
///
/// The element-wise loops over the run's arrays in particle order are cut into the same
/// blocks every time (the steppers' updates, `ac`'s start and the fast engine's sums put back
/// into the [`shares`], its sort into blocks of [`thread_block_len`]), so each block's
/// particles stay in the cache of the core that last touched them. A rayon iterator hands
/// its halves to whichever thread steals them first, a different one from loop to loop, and
/// the arrays' cache lines then move between the cores. On the 2-core machine of the fast
/// bench (the fast engine on Case1 to 0.5 s, two threads, three rounds alternated with the
/// rayon iterators): 3.60, 4.67 and 4.79 s against 3.90, 5.19 and 4.82 s; `ac`'s start
/// 0.069–0.117 s against 0.106–0.150 s, the predictor's update 0.103–0.160 s against
/// 0.195–0.219 s. Which thread runs a block never changes a value: the files are the same
/// bytes.
pub fn on_threads<T: Send, R: Send>(
    blocks: impl IntoIterator<Item = T>,
    f: impl Fn(usize, T) -> R + Sync,
) -> Vec<R> {
    let mut blocks: Vec<T> = blocks.into_iter().collect();
    let threads = rayon::current_num_threads();
    if threads < 2 || blocks.len() < 2 {
        return blocks
            .into_iter()
            .enumerate()
            .map(|(k, b)| f(k, b))
            .collect();
    }
    let rest: Vec<T> = blocks.drain(threads.min(blocks.len())..).collect();
    let mine: Vec<std::sync::Mutex<Option<T>>> = blocks
        .into_iter()
        .map(|b| std::sync::Mutex::new(Some(b)))
        .collect();
    let mut out: Vec<R> = rayon::broadcast(|ctx| {
        let k = ctx.index();
        mine.get(k)
            .and_then(|m| m.lock().ok().and_then(|mut b| b.take()))
            .map(|b| f(k, b))
    })
    .into_iter()
    .flatten()
    .collect();
    let first = out.len();
    out.extend(rest.into_iter().enumerate().map(|(k, b)| f(first + k, b)));
    out
}

/// `f(i, particle, its saved state, its rates)` for every particle, on all threads, each
/// thread on its own share of the walls `0..nb` and of the fluid ([`shares`], [`on_threads`]).
#[inline]
pub fn each_particle<K, F>(
    p: &mut [Particle<K>],
    old: &mut [Old<K>],
    rates: &[Rates],
    nb: usize,
    f: F,
) where
    K: Real,
    F: Fn(usize, &mut Particle<K>, &mut Old<K>, &Rates) + Sync + Send,
{
    let sh = shares(p.len(), nb);
    let blocks = cut_mut(p, &sh)
        .into_iter()
        .zip(cut_mut(old, &sh))
        .zip(cut(rates, &sh))
        .zip(&sh);
    on_threads(blocks, |_, (((p, old), rates), sh)| {
        for (((p, old), rates), range) in p.into_iter().zip(old).zip(rates).zip(sh) {
            for (i, ((q, o), r)) in range.clone().zip(p.iter_mut().zip(old).zip(rates)) {
                f(i, q, o, r);
            }
        }
    });
}

/// The index of the first element for which `bad` holds, on all threads. Each block of
/// [`PAR_MIN`] elements is tested whole, without stopping at a hit (a pass the compiler keeps
/// free of branches), and only the first block with a hit is searched again: the usual
/// answer, none, costs one pass over the elements and no per-element bookkeeping.
pub fn position_first<T, F>(v: &[T], bad: F) -> Option<usize>
where
    T: Sync,
    F: Fn(&T) -> bool + Sync,
{
    let block = v
        .par_chunks(PAR_MIN)
        .position_first(|c| c.iter().fold(false, |hit, x| hit | bad(x)))?;
    let c = &v[block * PAR_MIN..];
    c.iter().position(&bad).map(|k| block * PAR_MIN + k)
}

/// Polls without work (each a `pause`, some tens of nanoseconds) before a waiting thread of
/// [`awake`] yields its core between polls: a few microseconds, the length of the short
/// serial stretches between the loops.
const SPINS: u32 = 128;

/// Runs `f` on one of the pool's threads while every other thread of the pool stays awake,
/// taking the parallel loops' blocks as soon as `f` hands them out.
///
/// A run alternates parallel loops with short serial stretches (tens of microseconds: the
/// sort's prefix, the time step, the outputs). A rayon thread that finds no work for a few
/// microseconds goes to sleep, and waking it costs some 30 µs on a virtual machine, longer
/// than many of the loops it is woken for (the fast engine on Case1 to 0.5 s, two threads:
/// 3.40–3.51 s so, 3.12–3.26 s awake). Here the other threads wait for work by polling for
/// it ([`rayon::yield_now`]) instead, until `f` returns (or panics). Nothing of the
/// arithmetic changes: which thread takes a block never changes a value. With one thread,
/// `f` just runs.
///
/// After `SPINS` polls without work a waiting thread also yields its core to the OS
/// between polls. Without that, a pool with more threads than free cores (a busy machine,
/// `RAYON_NUM_THREADS` above the cores) had its waiting threads spin on the cores while a
/// thread holding a loop's block waited for one: the fast engine on Case1 to 0.5 s took
/// 60 s with three threads on two cores, against 3–4 s with two.
pub fn awake<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    if rayon::current_num_threads() < 2 {
        return rayon::scope(|_| f());
    }
    struct Release<'a>(&'a AtomicBool);
    impl Drop for Release<'_> {
        fn drop(&mut self) {
            self.0.store(true, Ordering::Release);
        }
    }
    let done = AtomicBool::new(false);
    let f = std::sync::Mutex::new(Some(f));
    let mut out = rayon::broadcast(|ctx| {
        if ctx.index() == 0 {
            let _release = Release(&done);
            let f = f.lock().ok().and_then(|mut f| f.take());
            return f.map(|f| f());
        }
        let mut idle = 0u32;
        while !done.load(Ordering::Acquire) {
            if rayon::yield_now() == Some(rayon::Yield::Executed) {
                idle = 0;
            } else if idle < SPINS {
                idle += 1;
                std::hint::spin_loop();
            } else {
                // no work for a while: let the OS run another thread on this core (with more
                // threads than free cores, the one holding the loop's last block)
                std::thread::yield_now();
            }
        }
        None
    });
    match out.get_mut(0).and_then(Option::take) {
        Some(r) => r,
        None => unreachable!("the pool's first thread runs f"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pool of `threads` threads.
    fn pool(threads: usize) -> rayon::ThreadPool {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
    }

    #[test]
    fn position_first_finds_the_first_hit_in_any_block() {
        let n = 5 * PAR_MIN + 17;
        let v: Vec<usize> = (0..n).collect();
        assert_eq!(position_first(&v, |_| false), None);
        for first in [0, 1, PAR_MIN - 1, PAR_MIN, 3 * PAR_MIN + 5, n - 1] {
            // every later element is a hit too: the first one must win
            let got = position_first(&v, |&x| x >= first || x == n - 1);
            assert_eq!(got, Some(first), "first hit at {first}");
        }
        assert_eq!(position_first(&Vec::<f32>::new(), |_| true), None);
    }

    #[test]
    fn shares_split_the_walls_and_the_fluid_evenly() {
        for threads in [1, 2, 3] {
            let pool = pool(threads);
            for (n, nb) in [
                (0, 0),
                (10, 3),
                (5123, 801),
                (5123, 0),
                (5123, 5123),
                (9000, 7),
            ] {
                let sh = pool.install(|| shares(n, nb));
                assert!(!sh.is_empty() && sh.len() <= threads, "{n}, {nb}: {sh:?}");
                // the walls' parts, then the fluid's, cover 0..n in order
                let order = (0..2).flat_map(|s| sh.iter().map(move |t| t[s].clone()));
                let mut at = 0;
                for r in order {
                    assert_eq!(r.start, at, "{n}, {nb}: {sh:?}");
                    at = r.end;
                }
                assert_eq!(at, n, "{n}, {nb}: {sh:?}");
                assert!(sh.iter().all(|t| t[0].end <= nb && t[1].start >= nb.min(n)));
                for side in 0..2 {
                    let lens: Vec<usize> = sh.iter().map(|t| t[side].len()).collect();
                    let (lo, hi) = (lens.iter().min(), lens.iter().max());
                    // `div_ceil` parts: the last may be short by up to the number of parts
                    assert!(
                        hi.zip(lo).is_some_and(|(h, l)| h - l <= sh.len()),
                        "{lens:?}"
                    );
                }
                let mut v: Vec<usize> = (0..n).collect();
                let pieces = cut_mut(&mut v, &sh);
                let shared = cut(&(0..n).collect::<Vec<usize>>(), &sh)
                    .into_iter()
                    .map(|[w, f]| [w.to_vec(), f.to_vec()])
                    .collect::<Vec<_>>();
                for ((p, t), c) in pieces.iter().zip(&sh).zip(&shared) {
                    for side in 0..2 {
                        let want: Vec<usize> = t[side].clone().collect();
                        assert_eq!(p[side].to_vec(), want);
                        assert_eq!(c[side], want);
                    }
                }
            }
        }
    }

    #[test]
    fn on_threads_runs_every_block_once_on_any_pool() {
        for threads in [1, 2, 3] {
            let pool = pool(threads);
            for n in [0, 1, PAR_MIN - 1, 2 * PAR_MIN + 1, 5123, 7 * PAR_MIN] {
                let len = pool.install(|| thread_block_len(n));
                let blocks = n.div_ceil(len);
                assert!(blocks <= threads, "{n} on {threads}: {blocks} blocks");
                assert!(
                    blocks < 2 || len >= PAR_MIN,
                    "{n} on {threads}: blocks of {len}"
                );
                let mut v = vec![0u32; n];
                pool.install(|| {
                    awake(|| {
                        on_threads(v.chunks_mut(len), |k, b| {
                            for (i, x) in (k * len..).zip(b) {
                                *x += i as u32 + 1;
                            }
                        })
                    })
                });
                assert!(
                    v.iter().enumerate().all(|(i, &x)| x == i as u32 + 1),
                    "{n} on {threads}"
                );
            }
            // more blocks than threads: the rest on the calling thread
            let mut v = vec![0u32; 10];
            pool.install(|| on_threads(v.chunks_mut(1), |k, b| b[0] = k as u32));
            assert_eq!(v, (0..10).collect::<Vec<u32>>(), "{threads} threads");
        }
    }

    #[test]
    fn awake_runs_f_once_and_returns_its_result() {
        for threads in [1, 2, 3] {
            let pool = pool(threads);
            let calls = std::sync::atomic::AtomicUsize::new(0);
            let sum = pool.install(|| {
                awake(|| {
                    calls.fetch_add(1, Ordering::Relaxed);
                    (0..100_000u64).into_par_iter().sum::<u64>()
                })
            });
            assert_eq!(sum, 100_000 * 99_999 / 2);
            assert_eq!(calls.load(Ordering::Relaxed), 1, "{threads} threads");
        }
    }
}
