//! Neighbour search on a uniform cell grid, with a brute-force oracle.
//!
//! Pair criterion: r_ij < 2·h_ij with the symmetrised h_ij = (h_i + h_j)/2
//! (kernel support 2h, see `kernel`). The search covers local particles
//! plus ghosts (indices ≥ n_local) but builds lists only for locals.

use super::kernel::{Dimension, SUPPORT};
use glam::DVec3;
use rayon::prelude::*;

/// Compressed neighbour lists: the neighbours of local particle i are
/// `neighbours[offsets[i]..offsets[i + 1]]`.
#[derive(Clone, Debug, Default)]
pub struct NeighbourList {
    /// Start of each particle's list (length n_local + 1).
    pub offsets: Vec<usize>,
    /// Neighbour indices into the local+ghost arrays.
    pub neighbours: Vec<u32>,
}

impl NeighbourList {
    /// Neighbours of particle i.
    #[inline]
    pub fn of(&self, i: usize) -> &[u32] {
        &self.neighbours[self.offsets[i]..self.offsets[i + 1]]
    }
    /// Total number of (directed) pairs.
    pub fn pair_count(&self) -> usize {
        self.neighbours.len()
    }
}

/// Which pairs a list holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListKind {
    /// Every neighbour j of each local i (gather loops).
    Full,
    /// Each local–local pair once (j > i), plus every ghost: pair loops
    /// that update both ends.
    Half,
}

/// A uniform grid of cubic cells holding point indices, sorted by cell.
pub struct CellGrid {
    origin: DVec3,
    inv_cell: f64,
    dims: [usize; 3],
    cell_start: Vec<u32>,
    sorted: Vec<u32>,
    reach: [i64; 3],
}

impl CellGrid {
    /// Bin `points` into cells of edge ≥ `cell_size` (enlarged if the box
    /// would need more than ~4 cells per point). Unused dimensions get one cell.
    pub fn build(points: &[DVec3], cell_size: f64, dim: Dimension) -> Self {
        let d = dim.count();
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for p in points {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        if points.is_empty() {
            lo = DVec3::ZERO;
            hi = DVec3::ZERO;
        }
        let extent = hi - lo;
        let mut cell = cell_size.max(f64::MIN_POSITIVE);
        let budget = 4.0 * points.len() as f64 + 1024.0;
        loop {
            let total: f64 = (0..d).map(|a| (extent[a] / cell).floor() + 1.0).product();
            if total <= budget {
                break;
            }
            cell *= (total / budget).powf(1.0 / d as f64).max(1.01);
        }
        let mut dims = [1usize; 3];
        for (a, n) in dims.iter_mut().enumerate().take(d) {
            *n = (extent[a] / cell).floor() as usize + 1;
        }
        let inv_cell = 1.0 / cell;
        let ncell = dims[0] * dims[1] * dims[2];
        let cell_of: Vec<u32> = points
            .par_iter()
            .map(|p| Self::flat(&dims, Self::coords(lo, inv_cell, &dims, *p)) as u32)
            .collect();
        let mut cell_start = vec![0u32; ncell + 1];
        for &c in &cell_of {
            cell_start[c as usize + 1] += 1;
        }
        for c in 0..ncell {
            cell_start[c + 1] += cell_start[c];
        }
        let mut fill = cell_start.clone();
        let mut sorted = vec![0u32; points.len()];
        for (i, &c) in cell_of.iter().enumerate() {
            sorted[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
        let reach_of = |a: usize| {
            if a < d {
                ((cell_size * inv_cell).ceil() as i64).max(1)
            } else {
                0
            }
        };
        CellGrid {
            origin: lo,
            inv_cell,
            dims,
            cell_start,
            sorted,
            reach: [reach_of(0), reach_of(1), reach_of(2)],
        }
    }

    #[inline]
    fn coords(origin: DVec3, inv_cell: f64, dims: &[usize; 3], p: DVec3) -> [i64; 3] {
        let mut c = [0i64; 3];
        for a in 0..3 {
            c[a] = (((p[a] - origin[a]) * inv_cell).floor() as i64).clamp(0, dims[a] as i64 - 1);
        }
        c
    }

    #[inline]
    fn flat(dims: &[usize; 3], c: [i64; 3]) -> usize {
        (c[0] as usize) + dims[0] * ((c[1] as usize) + dims[1] * (c[2] as usize))
    }

    /// Call `f(j)` for every point in the cells within one search radius
    /// (the `cell_size` given to `build`) of `x`.
    #[inline]
    pub fn for_each_candidate(&self, x: DVec3, mut f: impl FnMut(u32)) {
        let c = Self::coords(self.origin, self.inv_cell, &self.dims, x);
        let range = |a: usize| {
            let lo = (c[a] - self.reach[a]).max(0);
            let hi = (c[a] + self.reach[a]).min(self.dims[a] as i64 - 1);
            lo..=hi
        };
        for cz in range(2) {
            for cy in range(1) {
                let row = self.dims[0] * (cy as usize + self.dims[1] * cz as usize);
                let xr = range(0);
                let start = self.cell_start[row + *xr.start() as usize] as usize;
                let end = self.cell_start[row + *xr.end() as usize + 1] as usize;
                for &j in &self.sorted[start..end] {
                    f(j);
                }
            }
        }
    }
}

/// Neighbour lists of the first `n_local` points among `points` (locals then
/// ghosts), with smoothing lengths `h`: every j with r_ij < 2 h_ij + `skin`.
/// A positive skin keeps the list valid for several steps (Verlet list).
/// Parallel over locals.
pub fn build_neighbour_list(
    points: &[DVec3],
    h: &[f64],
    n_local: usize,
    dim: Dimension,
    skin: f64,
    kind: ListKind,
) -> NeighbourList {
    let h_max = h.iter().cloned().fold(0.0, f64::max);
    let grid = CellGrid::build(points, SUPPORT * h_max + skin, dim);
    const CHUNK: usize = 512;
    let chunks: Vec<(Vec<usize>, Vec<u32>)> = (0..n_local.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let range = c * CHUNK..((c + 1) * CHUNK).min(n_local);
            let mut counts = Vec::with_capacity(range.len());
            let mut list = Vec::with_capacity(range.len() * 64);
            for i in range {
                let before = list.len();
                let (xi, hi) = (points[i], h[i]);
                grid.for_each_candidate(xi, |j| {
                    let j_us = j as usize;
                    if j_us != i && (kind == ListKind::Full || j_us > i || j_us >= n_local) {
                        let reach = SUPPORT * 0.5 * (hi + h[j_us]) + skin;
                        if (points[j_us] - xi).length_squared() < reach * reach {
                            list.push(j);
                        }
                    }
                });
                counts.push(list.len() - before);
            }
            (counts, list)
        })
        .collect();
    let mut offsets = Vec::with_capacity(n_local + 1);
    offsets.push(0);
    let mut neighbours = Vec::with_capacity(chunks.iter().map(|c| c.1.len()).sum());
    for (counts, list) in chunks {
        for n in counts {
            offsets.push(offsets.last().unwrap() + n);
        }
        neighbours.extend_from_slice(&list);
    }
    NeighbourList {
        offsets,
        neighbours,
    }
}

/// O(N²) oracle with the same criterion; lists are in increasing index order.
pub fn brute_force_neighbour_list(points: &[DVec3], h: &[f64], n_local: usize) -> NeighbourList {
    let mut offsets = vec![0];
    let mut neighbours = Vec::new();
    for i in 0..n_local {
        for j in 0..points.len() {
            let support = SUPPORT * 0.5 * (h[i] + h[j]);
            if j != i && (points[j] - points[i]).length_squared() < support * support {
                neighbours.push(j as u32);
            }
        }
        offsets.push(neighbours.len());
    }
    NeighbourList {
        offsets,
        neighbours,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn sorted_lists(l: &NeighbourList, n: usize) -> Vec<Vec<u32>> {
        (0..n)
            .map(|i| {
                let mut v = l.of(i).to_vec();
                v.sort();
                v
            })
            .collect()
    }

    #[test]
    fn grid_search_equals_brute_force_on_random_sets() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for (dim, n) in [
            (Dimension::One, 300),
            (Dimension::Two, 800),
            (Dimension::Three, 1500),
        ] {
            for trial in 0..3 {
                let pts: Vec<DVec3> = (0..n)
                    .map(|_| {
                        let mut p = DVec3::ZERO;
                        for a in 0..dim.count() {
                            p[a] = rng.random::<f64>() * if trial == 2 { 10.0 } else { 1.0 };
                        }
                        p
                    })
                    .collect();
                // Variable smoothing lengths, spanning a factor of 4.
                let h: Vec<f64> = (0..n).map(|_| 0.02 + 0.06 * rng.random::<f64>()).collect();
                let n_local = n * 3 / 4; // the rest act as ghosts
                let fast = build_neighbour_list(&pts, &h, n_local, dim, 0.0, ListKind::Full);
                let slow = brute_force_neighbour_list(&pts, &h, n_local);
                // The half list holds each local pair once and every ghost pair.
                let half = build_neighbour_list(&pts, &h, n_local, dim, 0.0, ListKind::Half);
                let expect: Vec<Vec<u32>> = sorted_lists(&slow, n_local)
                    .into_iter()
                    .enumerate()
                    .map(|(i, l)| {
                        l.into_iter()
                            .filter(|&j| j as usize > i || j as usize >= n_local)
                            .collect()
                    })
                    .collect();
                assert_eq!(sorted_lists(&half, n_local), expect);
                // With a skin, the list holds exactly the pairs within 2 h_ij + skin.
                let skinned = build_neighbour_list(&pts, &h, n_local, dim, 0.01, ListKind::Full);
                let wider: Vec<f64> = h.iter().map(|v| v + 0.005).collect();
                let slow_wide = brute_force_neighbour_list(&pts, &wider, n_local);
                assert_eq!(
                    sorted_lists(&skinned, n_local),
                    sorted_lists(&slow_wide, n_local)
                );
                assert_eq!(
                    sorted_lists(&fast, n_local),
                    sorted_lists(&slow, n_local),
                    "{dim:?} trial {trial}"
                );
                if trial < 2 {
                    assert!(slow.pair_count() > n_local, "test must have neighbours");
                }
            }
        }
    }
}
