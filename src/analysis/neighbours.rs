//! Fluid neighbours on a uniform grid of cells as wide as the link radius: neighbour counts
//! (to tell water from lone droplets) and connected fluid (to find the body of water).

use std::collections::HashMap;

/// Calls `f(i, j)` once for every pair `i < j` of points closer than `r` (distance <= r).
#[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(r > 0.0)` also refuses a NaN radius
pub fn for_each_pair(pts: &[[f64; 2]], r: f64, mut f: impl FnMut(usize, usize)) {
    if pts.is_empty() || !(r > 0.0) {
        return;
    }
    let cell = |p: &[f64; 2]| ((p[0] / r).floor() as i64, (p[1] / r).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, p) in pts.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(i);
    }
    let r2 = r * r;
    for (&(cx, cz), here) in &grid {
        // this cell with itself, then with four of its eight neighbours (each pair of cells once)
        for (a, &i) in here.iter().enumerate() {
            for &j in &here[a + 1..] {
                if dist2(&pts[i], &pts[j]) <= r2 {
                    f(i.min(j), i.max(j));
                }
            }
        }
        for (dx, dz) in [(1, 0), (1, 1), (0, 1), (-1, 1)] {
            if let Some(there) = grid.get(&(cx + dx, cz + dz)) {
                for &i in here {
                    for &j in there {
                        if dist2(&pts[i], &pts[j]) <= r2 {
                            f(i.min(j), i.max(j));
                        }
                    }
                }
            }
        }
    }
}

fn dist2(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// For every point, the number of other points within `r`.
pub fn neighbour_counts(pts: &[[f64; 2]], r: f64) -> Vec<usize> {
    let mut n = vec![0; pts.len()];
    for_each_pair(pts, r, |i, j| {
        n[i] += 1;
        n[j] += 1;
    });
    n
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// Connected components of the graph linking points within `r`: one label per point, labels
/// numbered 0.. by the first point of each component.
pub fn components(pts: &[[f64; 2]], r: f64) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..pts.len()).collect();
    for_each_pair(pts, r, |i, j| {
        let (a, b) = (find(&mut parent, i), find(&mut parent, j));
        if a != b {
            parent[a.max(b)] = a.min(b);
        }
    });
    let mut label = vec![usize::MAX; pts.len()];
    let mut next = 0;
    let mut out = Vec::with_capacity(pts.len());
    for i in 0..pts.len() {
        let root = find(&mut parent, i);
        if label[root] == usize::MAX {
            label[root] = next;
            next += 1;
        }
        out.push(label[root]);
    }
    out
}

/// Which points belong to the largest connected component (the first one on a tie).
pub fn largest_component(pts: &[[f64; 2]], r: f64) -> Vec<bool> {
    let labels = components(pts, r);
    let mut size = vec![0usize; labels.iter().max().map_or(0, |m| m + 1)];
    for &l in &labels {
        size[l] += 1;
    }
    let best = (0..size.len()).max_by_key(|&l| (size[l], std::cmp::Reverse(l)));
    labels.iter().map(|&l| Some(l) == best).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_on_a_lattice_and_a_droplet() {
        // a 3x3 block with spacing 1, and a lone point far away
        let mut pts: Vec<[f64; 2]> = (0..9).map(|k| [(k % 3) as f64, (k / 3) as f64]).collect();
        pts.push([10.0, 10.0]);
        let n = neighbour_counts(&pts, 1.5);
        assert_eq!(n[4], 8); // centre: 4 sides + 4 diagonals (1.414 < 1.5)
        assert_eq!(n[0], 3); // corner
        assert_eq!(n[9], 0);
        let big = largest_component(&pts, 1.5);
        assert!(big[..9].iter().all(|&b| b));
        assert!(!big[9]);
    }

    #[test]
    fn pairs_across_cells_are_found_once() {
        // brute force against the grid on scattered points
        let pts: Vec<[f64; 2]> = (0..200)
            .map(|k| {
                let a = k as f64 * 0.618_033_988_7;
                [(a.fract()) * 5.0 - 2.0, ((a * 7.3).fract()) * 5.0 - 2.0]
            })
            .collect();
        let mut grid = Vec::new();
        for_each_pair(&pts, 0.4, |i, j| grid.push((i, j)));
        grid.sort();
        let mut brute = Vec::new();
        for i in 0..pts.len() {
            for j in i + 1..pts.len() {
                if dist2(&pts[i], &pts[j]) <= 0.16 {
                    brute.push((i, j));
                }
            }
        }
        assert_eq!(grid, brute);
        assert!(!brute.is_empty());
    }
}
