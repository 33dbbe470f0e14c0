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
    let blocks = (n / PAR_MIN).clamp(1, rayon::current_num_threads().max(1));
    n.div_ceil(blocks).max(1)
}

/// `f(k, block)` for every block, block `k` on the pool's thread `k`, on all threads at once
/// (more blocks than threads: the rest on the calling thread, after its own); the results in
/// the blocks' order.
///
/// The element-wise loops over the run's arrays in particle order (the steppers' updates,
/// `ac`'s start, the fast engine's sort and its sums put back) are cut into the same blocks of
/// [`thread_block_len`] every time, so each block's particles stay in the cache of the core
/// that last touched them. A rayon iterator hands its halves to whichever thread steals them
/// first, a different one from loop to loop, and the arrays' cache lines then move between
/// the cores. On the 2-core machine of the fast bench (the fast engine on Case1 to 0.5 s,
/// two threads, three rounds alternated with the rayon iterators): 3.60, 4.67 and 4.79 s
/// against 3.90, 5.19 and 4.82 s; `ac`'s start 0.069–0.117 s against 0.106–0.150 s, the
/// predictor's update 0.103–0.160 s against 0.195–0.219 s. Which thread runs a block never
/// changes a value: the files are the same bytes.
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
/// thread on its own block of particles ([`on_threads`]).
#[inline]
pub fn each_particle<K, F>(p: &mut [Particle<K>], old: &mut [Old<K>], rates: &[Rates], f: F)
where
    K: Real,
    F: Fn(usize, &mut Particle<K>, &mut Old<K>, &Rates) + Sync + Send,
{
    let len = thread_block_len(p.len());
    let blocks = p
        .chunks_mut(len)
        .zip(old.chunks_mut(len))
        .zip(rates.chunks(len));
    on_threads(blocks, |k, ((p, old), rates)| {
        for (i, ((q, o), r)) in (k * len..).zip(p.iter_mut().zip(old).zip(rates)) {
            f(i, q, o, r);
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
    fn on_threads_runs_every_block_once_on_any_pool() {
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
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
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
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
