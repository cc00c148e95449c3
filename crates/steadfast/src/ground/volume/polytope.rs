//! Exact volume of an H-polytope {f : g·f ≤ h} ∩ [0, side]^d for
//! 4 ≤ d ≤ 7, the chart dimensions n_z of V_N and S ∩ V_N past the clipping
//! of `volume` (thesis §4.2–4.3, eq. (4.23) with the chart of eq. (4.24)).
//!
//! Two exact steps, no sampling:
//! 1. vertex enumeration by the double-description method: the box is cut
//!    by one halfspace at a time; a new vertex is born on every edge whose
//!    ends the cut separates, and two vertices span an edge iff the normals
//!    of the constraints tight at both have rank d − 1;
//! 2. a pulling triangulation from the vertex–constraint incidence: a face's
//!    facets are the maximal non-trivial intersections of its vertex set with
//!    a constraint's; pulling the face's first vertex cones it over the facets
//!    that miss that vertex, and the simplices' volumes add up exactly.
//!
//! Why our own and not qhull: the `qhull` crate (0.4) returns volumes only
//! through raw pointers into qhull's state, needs a strictly interior point
//! and joggling (`QJ`, not exact) for the degenerate polytopes S ∩ V_N is
//! made of (many rows of S meet V_N's faces exactly), and compiles qhull's
//! C sources and programs into every build. The incidence kept here also
//! decides S's zero volume exactly (the vertices' affine rank), where qhull
//! would report a precision error.

use crate::ground::volume::Halfspace;

/// Largest dimension handled (n_z = 7, n_c = 10).
pub(crate) const MAX_DIM: usize = 7;

/// Most vertices kept while cutting; beyond it the volume is not attempted.
pub(crate) const MAX_VERTICES: usize = 200_000;

/// Why no volume came back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum VolumeFailure {
    /// d outside 1..=MAX_DIM.
    Dimension,
    /// More than MAX_VERTICES vertices.
    TooManyVertices,
}

/// A bounded polytope as vertices with their tight constraints.
struct Vertices {
    d: usize,
    words: usize,
    coords: Vec<f64>,
    incidence: Vec<u64>,
}

impl Vertices {
    fn len(&self) -> usize {
        self.coords.len() / self.d
    }
    fn point(&self, v: usize) -> &[f64] {
        &self.coords[v * self.d..(v + 1) * self.d]
    }
    fn tight(&self, v: usize) -> &[u64] {
        &self.incidence[v * self.words..(v + 1) * self.words]
    }
}

/// Rank of the rows (each of length d) up to a relative tolerance.
fn rank(rows: &mut [f64], d: usize, tol: f64) -> usize {
    let n = rows.len() / d;
    let mut r = 0;
    for col in 0..d {
        if r == n {
            break;
        }
        let (mut best, mut piv) = (tol, None);
        for i in r..n {
            let x = rows[i * d + col].abs();
            if x > best {
                best = x;
                piv = Some(i);
            }
        }
        let Some(p) = piv else { continue };
        for k in 0..d {
            rows.swap(r * d + k, p * d + k);
        }
        for i in r + 1..n {
            let f = rows[i * d + col] / rows[r * d + col];
            if f != 0.0 {
                for k in col..d {
                    rows[i * d + k] -= f * rows[r * d + k];
                }
            }
        }
        r += 1;
    }
    r
}

/// The vertices of [0, side]^d ∩ {g·f ≤ h}, with the normalised constraint
/// rows (box first) and the incidence.
fn enumerate(d: usize, side: f64, hs: &[Halfspace]) -> Result<(Vertices, Vec<f64>), VolumeFailure> {
    let m = 2 * d + hs.len();
    let words = m.div_ceil(64);
    let eps = 1e-10 * side.max(f64::MIN_POSITIVE);
    let mut normals = Vec::with_capacity(m * d);
    let mut v = Vertices {
        d,
        words,
        coords: Vec::with_capacity((1 << d) * d),
        incidence: Vec::with_capacity((1 << d) * words),
    };
    // Box rows: −f_j ≤ 0 (row 2j) and f_j ≤ side (row 2j + 1).
    for j in 0..d {
        for s in [-1.0, 1.0] {
            let mut a = vec![0.0; d];
            a[j] = s;
            normals.extend_from_slice(&a);
        }
    }
    for corner in 0..1usize << d {
        let mut inc = vec![0u64; words];
        for j in 0..d {
            let up = corner >> j & 1 == 1;
            v.coords.push(if up { side } else { 0.0 });
            let row = 2 * j + usize::from(up);
            inc[row / 64] |= 1 << (row % 64);
        }
        v.incidence.extend_from_slice(&inc);
    }
    let mut s = Vec::new();
    let mut common = vec![0u64; words];
    let mut rows = Vec::new();
    for (c, (g, h)) in hs.iter().enumerate() {
        let row = 2 * d + c;
        let n = g.iter().map(|x| x * x).sum::<f64>().sqrt();
        let a: Vec<f64> = if n > 0.0 {
            g.iter().map(|x| x / n).collect()
        } else {
            vec![0.0; d]
        };
        let b = if n > 0.0 { h / n } else { *h };
        normals.extend_from_slice(&a);
        if n <= 1e-14 {
            // 0 ≤ h: all or nothing.
            if *h < -eps {
                v.coords.clear();
                v.incidence.clear();
                return Ok((v, normals));
            }
            continue;
        }
        s.clear();
        s.extend((0..v.len()).map(|k| {
            let p = v.point(k);
            p.iter().zip(&a).map(|(x, y)| x * y).sum::<f64>() - b
        }));
        let (plus, minus): (Vec<usize>, Vec<usize>) = (
            (0..s.len()).filter(|&k| s[k] > eps).collect(),
            (0..s.len()).filter(|&k| s[k] < -eps).collect(),
        );
        let bit = (row / 64, 1u64 << (row % 64));
        if plus.is_empty() {
            for (k, sk) in s.iter().enumerate() {
                if sk.abs() <= eps {
                    v.incidence[k * words + bit.0] |= bit.1;
                }
            }
            continue;
        }
        let mut new_coords = Vec::new();
        let mut new_inc = Vec::new();
        for &p in &plus {
            for &q in &minus {
                let mut count = 0;
                let (tp, tq) = (v.tight(p), v.tight(q));
                for (w, c) in common.iter_mut().enumerate() {
                    *c = tp[w] & tq[w];
                    count += c.count_ones() as usize;
                }
                if count + 1 < d {
                    continue;
                }
                rows.clear();
                for (w, word) in common.iter().enumerate() {
                    let mut x = *word;
                    while x != 0 {
                        let r = w * 64 + x.trailing_zeros() as usize;
                        x &= x - 1;
                        rows.extend_from_slice(&normals[r * d..(r + 1) * d]);
                    }
                }
                if rank(&mut rows, d, 1e-9) + 1 != d {
                    continue;
                }
                let t = s[p] / (s[p] - s[q]);
                let (vp, vq) = (v.point(p), v.point(q));
                new_coords.extend(vp.iter().zip(vq).map(|(x, y)| x + t * (y - x)));
                common[bit.0] |= bit.1;
                new_inc.extend_from_slice(&common);
            }
        }
        for (k, sk) in s.iter().enumerate() {
            if sk.abs() <= eps {
                v.incidence[k * words + bit.0] |= bit.1;
            }
        }
        // Keep the vertices on the feasible side, then add the new ones.
        let mut kept = Vertices {
            d,
            words,
            coords: Vec::with_capacity(v.coords.len()),
            incidence: Vec::with_capacity(v.incidence.len()),
        };
        for (k, sk) in s.iter().enumerate() {
            if *sk <= eps {
                kept.coords.extend_from_slice(v.point(k));
                kept.incidence.extend_from_slice(v.tight(k));
            }
        }
        kept.coords.extend_from_slice(&new_coords);
        kept.incidence.extend_from_slice(&new_inc);
        v = kept;
        if v.len() > MAX_VERTICES {
            return Err(VolumeFailure::TooManyVertices);
        }
        if v.len() == 0 {
            break;
        }
    }
    Ok((v, normals))
}

/// |det| of the d × d matrix (row-major) by Gaussian elimination.
fn abs_det(m: &mut [f64], d: usize) -> f64 {
    let mut det = 1.0;
    for col in 0..d {
        let p = (col..d)
            .max_by(|&i, &j| m[i * d + col].abs().total_cmp(&m[j * d + col].abs()))
            .unwrap_or(col);
        let piv = m[p * d + col];
        if piv == 0.0 {
            return 0.0;
        }
        if p != col {
            for k in 0..d {
                m.swap(col * d + k, p * d + k);
            }
        }
        det *= piv;
        for i in col + 1..d {
            let f = m[i * d + col] / piv;
            for k in col..d {
                m[i * d + k] -= f * m[col * d + k];
            }
        }
    }
    det.abs()
}

/// Pulling triangulation over the face lattice given by the incidence.
struct Triangulation<'a> {
    v: &'a Vertices,
    /// Vertex sets of the constraints tight at ≥ d vertices (facet rows).
    columns: Vec<Vec<u64>>,
    chain: Vec<usize>,
    scratch: Vec<f64>,
    sum: f64,
}

impl Triangulation<'_> {
    fn first(&self, f: &[u64]) -> Option<usize> {
        f.iter()
            .enumerate()
            .find(|(_, w)| **w != 0)
            .map(|(i, w)| i * 64 + w.trailing_zeros() as usize)
    }

    /// Adds the simplices of face `f` (dimension k) coned from the chain.
    fn face(&mut self, f: &[u64], k: usize) {
        let Some(v) = self.first(f) else { return };
        self.chain.push(v);
        if k == 0 {
            let d = self.v.d;
            let o = self.v.point(self.chain[0]);
            self.scratch.clear();
            for &c in &self.chain[1..] {
                let p = self.v.point(c);
                self.scratch.extend(p.iter().zip(o).map(|(x, y)| x - y));
            }
            let mut m = std::mem::take(&mut self.scratch);
            self.sum += abs_det(&mut m, d);
            self.scratch = m;
        } else {
            // The facets of f: maximal proper non-empty f ∩ column sets with
            // at least k vertices; keep those that miss v.
            let mut facets: Vec<Vec<u64>> = Vec::new();
            let n_f: u32 = f.iter().map(|w| w.count_ones()).sum();
            for col in &self.columns {
                let g: Vec<u64> = f.iter().zip(col).map(|(a, b)| a & b).collect();
                let n_g: u32 = g.iter().map(|w| w.count_ones()).sum();
                if n_g == n_f || (n_g as usize) < k {
                    continue;
                }
                let sub = |a: &[u64], b: &[u64]| a.iter().zip(b).all(|(x, y)| x & !y == 0);
                if facets.iter().any(|h| sub(&g, h)) {
                    continue;
                }
                facets.retain(|h| !sub(h, &g));
                facets.push(g);
            }
            let (w, bit) = (v / 64, 1u64 << (v % 64));
            for g in facets {
                if g[w] & bit == 0 {
                    self.face(&g, k - 1);
                }
            }
        }
        self.chain.pop();
    }
}

/// The d-volume of [0, side]^d ∩ {g·f ≤ h} (1 ≤ d ≤ 7), exactly up to
/// rounding; 0 when empty or flat.
pub(crate) fn volume(d: usize, side: f64, hs: &[Halfspace]) -> Result<f64, VolumeFailure> {
    if d == 0 || d > MAX_DIM {
        return Err(VolumeFailure::Dimension);
    }
    if side.is_nan() || side <= 0.0 {
        return Ok(0.0);
    }
    let (v, _) = enumerate(d, side, hs)?;
    let n = v.len();
    if n <= d {
        return Ok(0.0);
    }
    // Flat: the vertices span less than d dimensions.
    let o = v.point(0).to_vec();
    let mut diffs: Vec<f64> = (1..n)
        .flat_map(|k| {
            v.point(k)
                .iter()
                .zip(&o)
                .map(|(x, y)| x - y)
                .collect::<Vec<_>>()
        })
        .collect();
    if rank(&mut diffs, d, 1e-9 * side) < d {
        return Ok(0.0);
    }
    let vwords = n.div_ceil(64);
    let m = v.words * 64;
    let mut columns = Vec::new();
    for r in 0..m {
        let (w, bit) = (r / 64, 1u64 << (r % 64));
        let mut col = vec![0u64; vwords];
        let mut count = 0;
        for k in 0..n {
            if v.tight(k)[w] & bit != 0 {
                col[k / 64] |= 1 << (k % 64);
                count += 1;
            }
        }
        if count >= d && !columns.contains(&col) {
            columns.push(col);
        }
    }
    let mut all = vec![u64::MAX; vwords];
    if n % 64 != 0 {
        all[vwords - 1] = (1u64 << (n % 64)) - 1;
    }
    let mut t = Triangulation {
        v: &v,
        columns,
        chain: Vec::with_capacity(d + 1),
        scratch: Vec::with_capacity(d * d),
        sum: 0.0,
    };
    t.face(&all, d);
    let fact: f64 = (1..=d).map(|k| k as f64).product();
    Ok(t.sum / fact)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ground::volume::clip_all;

    #[test]
    fn unit_simplex_in_seven_dimensions_has_volume_one_over_seven_factorial() {
        let hs = vec![(vec![1.0; 7], 1.0)];
        let v = volume(7, 1.0, &hs).unwrap();
        assert!((v - 1.0 / 5040.0).abs() < 1e-15, "{v}");
    }

    #[test]
    fn cut_cube_matches_clipping_in_three_dimensions() {
        let hs = vec![
            (vec![1.0, 1.0, 0.5], 1.2),
            (vec![-1.0, 0.3, 0.0], 0.1),
            (vec![0.2, -1.0, 1.0], 0.7),
        ];
        let a = volume(3, 1.0, &hs).unwrap();
        let b = clip_all(3, 1.0, &hs).unwrap().measure();
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }

    /// A small deterministic generator for the random cuts.
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn random_cuts_match_clipping_in_two_and_three_dimensions() {
        let mut st = 7u64;
        for case in 0..3000 {
            let d = 2 + case % 2;
            let m = 1 + case % 9;
            let hs: Vec<Halfspace> = (0..m)
                .map(|k| {
                    let g: Vec<f64> = (0..d).map(|_| 2.0 * lcg(&mut st) - 1.0).collect();
                    // Some cuts through a box vertex or along a face.
                    let h = if k % 4 == 3 {
                        0.0
                    } else {
                        lcg(&mut st) * 0.8 - 0.1
                    };
                    (g, h)
                })
                .collect();
            let a = volume(d, 1.0, &hs).unwrap();
            let b = clip_all(d, 1.0, &hs).unwrap().measure();
            assert!((a - b).abs() < 1e-9, "case {case}: {a} vs {b} for {hs:?}");
        }
    }

    #[test]
    fn random_cuts_of_the_simplex_corner_add_up_in_high_dimensions() {
        // vol(P ∩ {g·x ≤ h}) + vol(P ∩ {g·x ≥ h}) = vol(P), for P a cut box.
        let mut st = 3u64;
        for case in 0..300 {
            let d = 4 + case % 4;
            let mut hs: Vec<Halfspace> = (0..1 + case % 5)
                .map(|_| {
                    let g: Vec<f64> = (0..d).map(|_| lcg(&mut st)).collect();
                    (g, 0.3 + lcg(&mut st))
                })
                .collect();
            let whole = volume(d, 1.0, &hs).unwrap();
            let g: Vec<f64> = (0..d).map(|_| 2.0 * lcg(&mut st) - 1.0).collect();
            let h = 0.2 * lcg(&mut st);
            hs.push((g.clone(), h));
            let below = volume(d, 1.0, &hs).unwrap();
            *hs.last_mut().unwrap() = (g.iter().map(|x| -x).collect(), -h);
            let above = volume(d, 1.0, &hs).unwrap();
            assert!(
                (below + above - whole).abs() < 1e-9 * whole.max(1e-3),
                "case {case} d = {d}: {below} + {above} vs {whole}"
            );
        }
    }

    #[test]
    fn flat_polytope_has_zero_volume() {
        let hs = vec![
            (vec![1.0, 1.0, 1.0, 1.0], 1.0),
            (vec![-1.0, -1.0, -1.0, -1.0], -1.0),
        ];
        assert_eq!(volume(4, 1.0, &hs).unwrap(), 0.0);
    }
}
