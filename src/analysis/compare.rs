//! A result against a reference (`sphysics compare`).
//!
//! Profiles: for every time both hold (equal within `time_tol`), the result profile is
//! interpolated linearly at the reference's x (points outside the result's bins are left out)
//! and dh = h_result − h_reference gives RMSE = sqrt(Σdh²/n) and the Euclidean error norm
//! sqrt(Σdh²)/n. The summary pools every point of every time the same way.
//!
//! Fronts: at every reference time inside the result's time range, the result front is
//! interpolated linearly in time; the relative error is (result − reference)/reference and the
//! summary is its root mean square.
//!
//! Time shift: experiments start their clock when the gate clears the water, models at t = 0.
//! With `shift_time` the result is also read at `reference time + s` (interpolated linearly in
//! time between output instants) and the shift s minimising the pooled error is searched
//! within ± half the reference's time span (`max_shift` to change it), among shifts that keep
//! at least three quarters of the unshifted comparison points. The rows then use the best
//! shift; the summary gives the error with and without it.

use super::front::{FrontRow, Fronts};
use super::surface::{interpolate, Profile};
use super::table::num;
use anyhow::{bail, Result};

/// How to compare.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CompareOptions {
    /// also search the best time shift
    pub shift_time: bool,
    /// largest shift tried, in the files' time unit; `None`: half the reference's time span
    pub max_shift: Option<f64>,
    /// two profile times are the same when closer than this; `None`: 1e-6·(1 + |t|)
    pub time_tol: Option<f64>,
}

/// The error of one profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceError {
    pub time: f64,
    pub n: usize,
    pub rmse: f64,
    pub error_norm: f64,
}

/// Errors pooled over every compared point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pooled {
    pub times: usize,
    pub points: usize,
    pub rmse: f64,
    pub error_norm: f64,
}

/// Profiles compared: rows (at `shift`), and the pooled errors without and with the shift.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceComparison {
    pub rows: Vec<SurfaceError>,
    /// the shift the rows use (0 without `shift_time`)
    pub shift: f64,
    /// times both files hold, compared without interpolation in time
    pub unshifted: Pooled,
    /// with `shift_time`: the pooled errors at the best shift
    pub shifted: Option<Pooled>,
}

/// The relative error of one front.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontError {
    pub time: f64,
    pub result: f64,
    pub reference: f64,
    pub rel_error: f64,
}

/// Fronts compared: rows (at `shift`), and the RMS relative error without and with the shift.
#[derive(Debug, Clone, PartialEq)]
pub struct FrontComparison {
    pub rows: Vec<FrontError>,
    pub shift: f64,
    pub rms: f64,
    /// with `shift_time`: the RMS relative error at the best shift
    pub rms_shifted: Option<f64>,
    /// reference times outside the result's (left out)
    pub left_out: usize,
}

fn same_time(a: f64, b: f64, tol: Option<f64>) -> bool {
    (a - b).abs() <= tol.unwrap_or(1e-6 * (1.0 + a.abs().max(b.abs())))
}

fn errors(time: f64, dh: &[f64]) -> SurfaceError {
    let n = dh.len();
    let s2: f64 = dh.iter().map(|d| d * d).sum();
    let nf = n.max(1) as f64;
    SurfaceError {
        time,
        n,
        rmse: (s2 / nf).sqrt(),
        error_norm: s2.sqrt() / nf,
    }
}

fn pool(rows: &[SurfaceError]) -> Pooled {
    let points: usize = rows.iter().map(|r| r.n).sum();
    let s2: f64 = rows.iter().map(|r| r.rmse * r.rmse * r.n as f64).sum();
    let nf = points.max(1) as f64;
    Pooled {
        times: rows.len(),
        points,
        rmse: (s2 / nf).sqrt(),
        error_norm: s2.sqrt() / nf,
    }
}

/// The result's h at (t, x), interpolated linearly between the two output instants around t.
fn h_at(result: &[Profile], t: f64, x: f64) -> Option<f64> {
    let k = result.partition_point(|p| p.time <= t);
    if k == 0 || (k == result.len() && t > result[k - 1].time) {
        return None;
    }
    let a = &result[k - 1];
    if k == result.len() || a.time == t {
        return a.at(x);
    }
    let b = &result[k];
    let s = (t - a.time) / (b.time - a.time);
    Some(a.at(x)? * (1.0 - s) + b.at(x)? * s)
}

fn surface_rows(result: &[Profile], reference: &[Profile], shift: f64) -> Vec<SurfaceError> {
    reference
        .iter()
        .filter_map(|r| {
            let dh: Vec<f64> =
                r.x.iter()
                    .zip(&r.h)
                    .filter_map(|(&x, &h)| Some(h_at(result, r.time + shift, x)? - h))
                    .collect();
            (!dh.is_empty()).then(|| errors(r.time, &dh))
        })
        .collect()
}

/// Compares two sets of profiles (times ascending in both).
pub fn compare_surfaces(
    result: &[Profile],
    reference: &[Profile],
    opts: &CompareOptions,
) -> Result<SurfaceComparison> {
    let mut rows = Vec::new();
    for r in reference {
        let Some(p) = result
            .iter()
            .find(|p| same_time(p.time, r.time, opts.time_tol))
        else {
            continue;
        };
        let dh: Vec<f64> =
            r.x.iter()
                .zip(&r.h)
                .filter_map(|(&x, &h)| Some(p.at(x)? - h))
                .collect();
        if !dh.is_empty() {
            rows.push(errors(r.time, &dh));
        }
    }
    let unshifted = pool(&rows);
    if !opts.shift_time {
        if rows.is_empty() {
            bail!("no time and x the result and the reference both hold (try --shift-time)");
        }
        return Ok(SurfaceComparison {
            rows,
            shift: 0.0,
            unshifted,
            shifted: None,
        });
    }
    let times: Vec<f64> = reference.iter().map(|p| p.time).collect();
    let n0 = pool(&surface_rows(result, reference, 0.0)).points;
    let score = |s: f64| {
        let p = pool(&surface_rows(result, reference, s));
        (p.points > 0 && 4 * p.points >= 3 * n0).then_some(p.rmse)
    };
    let shift = best_shift(&times, opts.max_shift, score)
        .ok_or_else(|| anyhow::anyhow!("no time shift leaves points to compare"))?;
    let rows = surface_rows(result, reference, shift);
    let shifted = Some(pool(&rows));
    Ok(SurfaceComparison {
        rows,
        shift,
        unshifted,
        shifted,
    })
}

fn front_rows(result: &[FrontRow], reference: &[FrontRow], shift: f64) -> (Vec<FrontError>, usize) {
    let ts: Vec<f64> = result.iter().map(|r| r.time).collect();
    let fs: Vec<f64> = result.iter().map(|r| r.front).collect();
    let mut left_out = 0;
    let mut rows = Vec::new();
    for r in reference {
        match interpolate(&ts, &fs, r.time + shift) {
            Some(f) if r.front != 0.0 => rows.push(FrontError {
                time: r.time,
                result: f,
                reference: r.front,
                rel_error: (f - r.front) / r.front,
            }),
            _ => left_out += 1,
        }
    }
    (rows, left_out)
}

fn rms(rows: &[FrontError]) -> f64 {
    (rows.iter().map(|r| r.rel_error * r.rel_error).sum::<f64>() / rows.len().max(1) as f64).sqrt()
}

/// Compares two front series; both must be dimensional or both non-dimensional.
pub fn compare_fronts(
    result: &Fronts,
    reference: &Fronts,
    opts: &CompareOptions,
) -> Result<FrontComparison> {
    if result.scaled != reference.scaled {
        bail!(
            "the result is {} and the reference {}: write the front with the same --scale as the reference (T,Z tables need --scale a)",
            if result.scaled { "non-dimensional (T,Z)" } else { "dimensional (time,front)" },
            if reference.scaled { "non-dimensional (T,Z)" } else { "dimensional (time,front)" },
        );
    }
    let (rows, left_out) = front_rows(&result.rows, &reference.rows, 0.0);
    if rows.is_empty() {
        let span = |r: &[FrontRow]| match (r.first(), r.last()) {
            (Some(a), Some(b)) => format!("{} to {}", a.time, b.time),
            _ => "none".to_string(),
        };
        bail!(
            "a reference time within the result's times ({}) with a front other than 0, found none among the reference's {} times ({})",
            span(&result.rows),
            left_out,
            span(&reference.rows)
        );
    }
    let rms0 = rms(&rows);
    if !opts.shift_time {
        return Ok(FrontComparison {
            rows,
            shift: 0.0,
            rms: rms0,
            rms_shifted: None,
            left_out,
        });
    }
    let n0 = rows.len();
    let times: Vec<f64> = reference.rows.iter().map(|r| r.time).collect();
    let score = |s: f64| {
        let (r, _) = front_rows(&result.rows, &reference.rows, s);
        (!r.is_empty() && 4 * r.len() >= 3 * n0).then(|| rms(&r))
    };
    let shift = best_shift(&times, opts.max_shift, score)
        .ok_or_else(|| anyhow::anyhow!("no time shift leaves fronts to compare"))?;
    let (rows, left_out) = front_rows(&result.rows, &reference.rows, shift);
    let rms1 = rms(&rows);
    Ok(FrontComparison {
        rows,
        shift,
        rms: rms0,
        rms_shifted: Some(rms1),
        left_out,
    })
}

/// The shift in [−m, m] minimising `score` (None where not allowed): a grid of 401 shifts, then
/// golden-section search around the best of them. Ties go to the smaller |shift|.
fn best_shift(times: &[f64], max: Option<f64>, score: impl Fn(f64) -> Option<f64>) -> Option<f64> {
    let span = times.last().copied().unwrap_or(0.0) - times.first().copied().unwrap_or(0.0);
    let m = max.unwrap_or(0.5 * span).abs();
    let f = |s: f64| score(s).unwrap_or(f64::INFINITY);
    let steps = 400;
    let step = 2.0 * m / steps as f64;
    let mut best: (f64, f64) = (f(0.0), 0.0);
    for k in 0..=steps {
        let s = -m + k as f64 * step;
        let v = f(s);
        if v < best.0 || (v == best.0 && s.abs() < best.1.abs()) {
            best = (v, s);
        }
    }
    if !best.0.is_finite() {
        return None;
    }
    if step > 0.0 {
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let (mut a, mut b) = (best.1 - step, best.1 + step);
        for _ in 0..60 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if f(c) <= f(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let s = 0.5 * (a + b);
        if f(s) < best.0 {
            best = (f(s), s);
        }
    }
    Some(best.1)
}

/// The CSV of a profile comparison: `time,n,rmse,error_norm`, then `#` summary lines.
pub fn surfaces_csv(c: &SurfaceComparison) -> String {
    let mut s = String::from("time,n,rmse,error_norm\n");
    for r in &c.rows {
        s.push_str(&format!(
            "{},{},{},{}\n",
            num(r.time),
            r.n,
            num(r.rmse),
            num(r.error_norm)
        ));
    }
    s.push_str(&surfaces_summary(c));
    s
}

/// The `#` summary lines of a profile comparison.
pub fn surfaces_summary(c: &SurfaceComparison) -> String {
    let u = &c.unshifted;
    let mut s = format!(
        "# without time shift: {} times, {} points, pooled rmse = {}, error_norm = {}\n",
        u.times,
        u.points,
        num(u.rmse),
        num(u.error_norm)
    );
    match &c.shifted {
        Some(p) => s.push_str(&format!(
            "# best time shift = {} (result read at reference time + shift, interpolated in time): {} times, {} points, pooled rmse = {}, error_norm = {}; the rows use this shift\n",
            num(c.shift),
            p.times,
            p.points,
            num(p.rmse),
            num(p.error_norm)
        )),
        None => s.push_str("# time shift: none (the rows compare equal times)\n"),
    }
    s
}

/// The CSV of a front comparison: `time,result,reference,rel_error`, then `#` summary lines.
pub fn fronts_csv(c: &FrontComparison) -> String {
    let mut s = String::from("time,result,reference,rel_error\n");
    for r in &c.rows {
        s.push_str(&super::table::line(&[
            r.time,
            r.result,
            r.reference,
            r.rel_error,
        ]));
    }
    s.push_str(&fronts_summary(c));
    s
}

/// The `#` summary lines of a front comparison.
pub fn fronts_summary(c: &FrontComparison) -> String {
    let mut s = format!(
        "# without time shift: rms relative error = {}\n",
        num(c.rms)
    );
    match c.rms_shifted {
        Some(e) => s.push_str(&format!(
            "# best time shift = {} (result read at reference time + shift): rms relative error = {} over {} times; the rows use this shift\n",
            num(c.shift),
            num(e),
            c.rows.len()
        )),
        None => s.push_str(&format!(
            "# time shift: none; {} reference times compared\n",
            c.rows.len()
        )),
    }
    if c.left_out > 0 {
        s.push_str(&format!(
            "# {} reference times outside the result's times were left out\n",
            c.left_out
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prof(time: f64, h: impl Fn(f64) -> f64) -> Profile {
        let x: Vec<f64> = (0..=20).map(|i| i as f64 * 0.05).collect();
        Profile {
            time,
            h: x.iter().map(|&x| h(x)).collect(),
            x,
        }
    }

    #[test]
    fn surface_errors_by_hand() {
        // result h = 0.1 everywhere; reference 0.1 except two points 0.03 and 0.04 off
        let res = vec![prof(0.0, |_| 0.1), prof(0.5, |_| 0.1)];
        let reference = vec![Profile {
            time: 0.5,
            x: vec![0.125, 0.5, 0.9],
            h: vec![0.13, 0.1, 0.06],
        }];
        let c = compare_surfaces(&res, &reference, &CompareOptions::default()).unwrap();
        assert_eq!(c.rows.len(), 1);
        let r = c.rows[0];
        assert_eq!(r.n, 3);
        assert!((r.rmse - (0.0025f64 / 3.0).sqrt()).abs() < 1e-12);
        assert!((r.error_norm - 0.05 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn the_time_shift_is_found() {
        // a front moving at speed 2 that starts 0.3 late
        let res: Vec<FrontRow> = (0..=100)
            .map(|k| {
                let t = k as f64 * 0.05;
                FrontRow {
                    time: t,
                    front: 1.0 + 2.0 * t,
                    height: 0.0,
                }
            })
            .collect();
        let reference: Vec<FrontRow> = (1..=10)
            .map(|k| {
                let t = k as f64 * 0.3;
                FrontRow {
                    time: t,
                    front: 1.0 + 2.0 * (t + 0.3),
                    height: 0.0,
                }
            })
            .collect();
        let (r, e) = (
            Fronts {
                scaled: true,
                rows: res,
            },
            Fronts {
                scaled: true,
                rows: reference,
            },
        );
        let c = compare_fronts(&r, &e, &CompareOptions::default()).unwrap();
        assert!(c.rms > 0.05);
        let opts = CompareOptions {
            shift_time: true,
            ..Default::default()
        };
        let c = compare_fronts(&r, &e, &opts).unwrap();
        assert!((c.shift - 0.3).abs() < 1e-6, "{}", c.shift);
        assert!(c.rms_shifted.unwrap() < 1e-6);
        let bad = Fronts {
            scaled: false,
            rows: r.rows.clone(),
        };
        assert!(compare_fronts(&bad, &e, &opts).is_err());
    }

    #[test]
    fn surface_shift() {
        // a bump travelling at 1 m/s; the reference is 0.1 s ahead
        let bump = |t: f64| move |x: f64| 0.1 + 0.05 * (-(x - 0.2 - t).powi(2) / 0.01).exp();
        let res: Vec<Profile> = (0..=20)
            .map(|k| prof(k as f64 * 0.025, bump(k as f64 * 0.025)))
            .collect();
        let reference: Vec<Profile> = (1..=4)
            .map(|k| prof(k as f64 * 0.1, bump(k as f64 * 0.1 + 0.1)))
            .collect();
        let opts = CompareOptions {
            shift_time: true,
            max_shift: Some(0.2),
            ..Default::default()
        };
        let c = compare_surfaces(&res, &reference, &opts).unwrap();
        assert!((c.shift - 0.1).abs() < 2e-3, "{}", c.shift);
        assert!(c.shifted.unwrap().rmse < 0.2 * c.unshifted.rmse);
    }
}
