//! Tick marks and their labels for chart axes, chosen here rather than by plotters: its log
//! axis puts labels on whole decades only, so an axis spanning less than a decade (two runs of
//! 40 s and 60 s) had no label at all.

/// Tick values for a log axis over `lo..hi` (both positive): whole decades when there are at
/// least three of them in the range (one in `k` when there are more than eight), else
/// 1, 2, 5 × 10^k, else 1, 2, ..., 9 × 10^k, else (a range narrower than about a factor 1.3,
/// or one where those ticks leave more than [`MAX_END_GAP`] of the axis at either end without
/// a label, as 8, 9, 10 on an axis from 7.7 to 16) round, evenly spaced values. Every tick
/// lies in the range; empty for a range that is not positive and finite.
pub fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    // checked before min/max, which drop a NaN
    if !(lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    if lo <= 0.0 {
        return Vec::new();
    }
    let mantissas: [&[f64]; 3] = [
        &[1.0],
        &[1.0, 2.0, 5.0],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    ];
    for (k, m) in mantissas.iter().enumerate() {
        let t = in_decades(lo, hi, m);
        if t.len() >= 3 && covers(&t, lo, hi) {
            if k == 0 && t.len() > 8 {
                let every = t.len().div_ceil(8);
                return t.into_iter().step_by(every).collect();
            }
            return t;
        }
    }
    // at least four round values where they fit (a step of 1, 2 or 5 × 10^k can skip from
    // two ticks to five as the count asked for grows)
    (5..=8)
        .map(|n| linear_ticks(lo, hi, n))
        .find(|t| t.len() >= 4)
        .unwrap_or_else(|| linear_ticks(lo, hi, 8))
}

/// The largest share of a log axis that may lie beyond its first or its last tick.
pub const MAX_END_GAP: f64 = 0.4;

/// Whether ticks `t` (ascending, inside `lo..hi`) leave at most [`MAX_END_GAP`] of the log
/// axis unlabelled at either end.
fn covers(t: &[f64], lo: f64, hi: f64) -> bool {
    let span = (hi / lo).ln();
    match (t.first(), t.last()) {
        (Some(a), Some(b)) if span > 0.0 => {
            (a / lo).ln() <= MAX_END_GAP * span && (hi / b).ln() <= MAX_END_GAP * span
        }
        _ => false,
    }
}

/// The light grid lines of a log axis: 1, 2, ..., 9 × 10^k inside the range.
pub fn log_minor(lo: f64, hi: f64) -> Vec<f64> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    if !(lo > 0.0 && hi.is_finite()) {
        return Vec::new();
    }
    in_decades(lo, hi, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
}

/// `m × 10^d` for every decade `d` that meets `lo..hi`, kept when inside it.
fn in_decades(lo: f64, hi: f64, mantissas: &[f64]) -> Vec<f64> {
    let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let tol = 1e-9;
    (d0..=d1)
        .flat_map(|d| mantissas.iter().map(move |m| round_sig(m * 10f64.powi(d))))
        .filter(|v| *v >= lo * (1.0 - tol) && *v <= hi * (1.0 + tol))
        .collect()
}

/// Round values (multiples of 1, 2 or 5 × 10^k) over `lo..hi`, about `n` of them.
pub fn linear_ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw * (1.0 - 1e-9))
        .unwrap_or(10.0 * mag);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|k| round_sig(k as f64 * step)).collect()
}

/// `v` to 12 significant digits: `3.0 * 0.01` is 0.03, not 0.030000000000000002.
fn round_sig(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// The labels of `ticks`: the fewest significant digits (at least one) that write every tick
/// exactly (to 1e-9 relative) and tell them apart; plain decimals when every tick lies between
/// 0.001 and 10^5, else all in `2.5e6` style.
pub fn labels(ticks: &[f64]) -> Vec<String> {
    let sci = ticks
        .iter()
        .any(|v| *v != 0.0 && !(1e-3..1e5).contains(&v.abs()));
    for sig in 1..=12 {
        let l: Vec<String> = ticks.iter().map(|v| format_sig(*v, sig, sci)).collect();
        let exact = l.iter().zip(ticks).all(|(s, v)| {
            s.parse::<f64>()
                .is_ok_and(|p| (p - v).abs() <= 1e-9 * v.abs().max(1e-300))
        });
        let distinct = l.iter().enumerate().all(|(i, s)| !l[..i].contains(s));
        if exact && distinct {
            return l;
        }
    }
    ticks.iter().map(|v| format!("{v:e}")).collect()
}

/// `v` with `sig` significant digits, trailing zeros dropped; in `2.5e6` style when `sci`.
pub fn format_sig(v: f64, sig: usize, sci: bool) -> String {
    let sig = sig.max(1);
    if v == 0.0 {
        return "0".into();
    }
    if !sci {
        let r: f64 = format!("{v:.prec$e}", prec = sig - 1).parse().unwrap_or(v);
        let decimals = (sig as i32 - 1 - r.abs().log10().floor() as i32).max(0) as usize;
        trim_zeros(format!("{r:.decimals$}"))
    } else {
        let s = format!("{v:.prec$e}", prec = sig - 1);
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim_zeros(m.to_string())),
            None => s,
        }
    }
}

fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The label of the tick nearest to `v` (plotters hands the formatter the tick's value).
pub fn label_of(ticks: &[f64], labels: &[String], v: f64) -> String {
    ticks
        .iter()
        .zip(labels)
        .min_by(|a, b| (a.0 - v).abs().total_cmp(&(b.0 - v).abs()))
        .map(|(_, l)| l.clone())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(lo: f64, hi: f64) -> (Vec<f64>, Vec<String>) {
        let t = log_ticks(lo, hi);
        assert!(t.len() >= 2, "{lo}..{hi}: {t:?}");
        assert!(t.len() <= 12, "{lo}..{hi}: {t:?}");
        for v in &t {
            assert!(
                *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9),
                "{v} outside {lo}..{hi}"
            );
        }
        let l = labels(&t);
        for (s, v) in l.iter().zip(&t) {
            let p: f64 = s.parse().unwrap();
            assert!((p - v).abs() <= 1e-9 * v, "label {s} of {v}");
        }
        (t, l)
    }

    /// A log axis spanning less than a decade still gets labelled ticks (the wall-time axis of
    /// two runs of 40 s and 60 s had none).
    #[test]
    fn a_narrow_log_axis_has_labelled_ticks() {
        let (t, l) = check(40.0 / 1.5, 60.0 * 1.5);
        assert_eq!(l, ["30", "40", "50", "60", "70", "80", "90"], "{t:?}");
        let (_, l) = check(0.35, 0.5);
        assert!(l.len() >= 3, "{l:?}");
        let (_, l) = check(100.0, 101.0);
        assert!(
            l.len() >= 3 && l.iter().all(|s| s.starts_with("10")),
            "{l:?}"
        );
        let (_, l) = check(1.0e5, 1.4e5);
        assert!(l.len() >= 3, "{l:?}");
        // two runs of 11.7 s and 12.4 s: 8, 9, 10 alone would leave 11-16 unlabelled
        let (t, l) = check(7.7, 16.0);
        assert_eq!(l, ["8", "10", "12", "14", "16"], "{t:?}");
        let (t, l) = check(7.2, 17.6);
        assert_eq!(l, ["8", "10", "12", "14", "16"], "{t:?}");
    }

    #[test]
    fn wide_log_axes_use_decades_or_1_2_5() {
        let (_, l) = check(0.5, 2000.0);
        assert_eq!(l, ["1", "10", "100", "1000"]);
        let (_, l) = check(3.0e4, 5.0e5);
        assert_eq!(l, ["5e4", "1e5", "2e5", "5e5"]);
        let (t, _) = check(1e-20, 1e20);
        assert!(t.len() <= 8, "{t:?}");
        assert!(log_ticks(0.0, 1.0).is_empty() && log_ticks(f64::NAN, 1.0).is_empty());
    }

    #[test]
    fn labels_are_exact_and_distinct() {
        assert_eq!(labels(&[0.001, 0.002, 0.005]), ["0.001", "0.002", "0.005"]);
        assert_eq!(labels(&[0.25, 0.3]), ["0.25", "0.3"]);
        assert_eq!(labels(&[1.0e-4, 2.5e-4]), ["1e-4", "2.5e-4"]);
        assert_eq!(format_sig(-12345.0, 2, false), "-12000");
        assert_eq!(format_sig(0.000123, 2, true), "1.2e-4");
        assert_eq!(label_of(&[1.0, 2.0], &labels(&[1.0, 2.0]), 1.9), "2");
    }
}
