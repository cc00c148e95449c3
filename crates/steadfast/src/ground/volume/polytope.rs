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

/// The double-description state: the vertices of [0, side]^d cut so far,
/// the normalised constraint rows (box first) and scratch buffers.
struct Cutter {
    v: Vertices,
    normals: Vec<f64>,
    eps: f64,
    /// Constraints cut so far (box rows included).
    rows: usize,
    s: Vec<f64>,
    common: Vec<u64>,
    tight_rows: Vec<f64>,
}

impl Cutter {
    /// The box [0, side]^d, with room in the incidence for `m` more rows.
    fn cube(d: usize, side: f64, m: usize) -> Self {
        let total = 2 * d + m;
        let words = total.div_ceil(64);
        let mut v = Vertices {
            d,
            words,
            coords: Vec::with_capacity((1 << d) * d),
            incidence: Vec::with_capacity((1 << d) * words),
        };
        let mut normals = Vec::with_capacity(total * d);
        // Box rows: −f_j ≤ 0 (row 2j) and f_j ≤ side (row 2j + 1).
        for j in 0..d {
            for s in [-1.0, 1.0] {
                normals.extend((0..d).map(|k| if k == j { s } else { 0.0 }));
            }
        }
        for corner in 0..1usize << d {
            let at = v.incidence.len();
            v.incidence.resize(at + words, 0);
            for j in 0..d {
                let up = corner >> j & 1 == 1;
                v.coords.push(if up { side } else { 0.0 });
                let row = 2 * j + usize::from(up);
                v.incidence[at + row / 64] |= 1 << (row % 64);
            }
        }
        Self {
            v,
            normals,
            eps: 1e-10 * side.max(f64::MIN_POSITIVE),
            rows: 2 * d,
            s: Vec::new(),
            common: vec![0; words],
            tight_rows: Vec::new(),
        }
    }

    /// Cuts by every halfspace in turn.
    fn cut_all(&mut self, hs: &[Halfspace]) -> Result<(), VolumeFailure> {
        for h in hs {
            self.cut(h)?;
            if self.v.len() == 0 {
                break;
            }
        }
        Ok(())
    }

    /// Cuts by g·f ≤ h: a vertex is born on every edge whose ends the cut
    /// separates.
    fn cut(&mut self, (g, h): &Halfspace) -> Result<(), VolumeFailure> {
        let (d, words, eps) = (self.v.d, self.v.words, self.eps);
        let row = self.rows;
        self.rows += 1;
        let n = g.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n <= 1e-14 {
            self.normals.extend(std::iter::repeat_n(0.0, d));
            // 0 ≤ h: all or nothing.
            if *h < -eps {
                self.v.coords.clear();
                self.v.incidence.clear();
            }
            return Ok(());
        }
        let b = h / n;
        self.normals.extend(g.iter().map(|x| x / n));
        let a = &self.normals[row * d..(row + 1) * d];
        let v = &mut self.v;
        self.s.clear();
        self.s.extend((0..v.len()).map(|k| {
            let p = v.point(k);
            p.iter().zip(a).map(|(x, y)| x * y).sum::<f64>() - b
        }));
        let s = &self.s;
        let bit = (row / 64, 1u64 << (row % 64));
        for (k, sk) in s.iter().enumerate() {
            if sk.abs() <= eps {
                v.incidence[k * words + bit.0] |= bit.1;
            }
        }
        if s.iter().all(|&x| x <= eps) {
            return Ok(());
        }
        let mut new_coords = Vec::new();
        let mut new_inc = Vec::new();
        for p in (0..s.len()).filter(|&k| s[k] > eps) {
            for q in (0..s.len()).filter(|&k| s[k] < -eps) {
                let mut count = 0;
                let (tp, tq) = (v.tight(p), v.tight(q));
                for (w, c) in self.common.iter_mut().enumerate() {
                    *c = tp[w] & tq[w];
                    count += c.count_ones() as usize;
                }
                if count + 1 < d {
                    continue;
                }
                // Combinatorial test first (Fukuda–Prodon): a third vertex
                // tight wherever both are lies on their face, so they span
                // no edge; the rank test decides the rest.
                let common = &self.common;
                let third = (0..v.len()).any(|r| {
                    r != p && r != q && v.tight(r).iter().zip(common).all(|(t, c)| c & !t == 0)
                });
                if third {
                    continue;
                }
                self.tight_rows.clear();
                for (w, word) in self.common.iter().enumerate() {
                    let mut x = *word;
                    while x != 0 {
                        let r = w * 64 + x.trailing_zeros() as usize;
                        x &= x - 1;
                        self.tight_rows
                            .extend_from_slice(&self.normals[r * d..(r + 1) * d]);
                    }
                }
                if rank(&mut self.tight_rows, d, 1e-9) + 1 != d {
                    continue;
                }
                let t = s[p] / (s[p] - s[q]);
                let (vp, vq) = (v.point(p), v.point(q));
                new_coords.extend(vp.iter().zip(vq).map(|(x, y)| x + t * (y - x)));
                self.common[bit.0] |= bit.1;
                new_inc.extend_from_slice(&self.common);
            }
        }
        // Keep the vertices on the feasible side (in place), then add the
        // new ones.
        let mut kept = 0;
        for (k, &sk) in s.iter().enumerate() {
            if sk <= eps {
                if kept != k {
                    v.coords.copy_within(k * d..(k + 1) * d, kept * d);
                    v.incidence
                        .copy_within(k * words..(k + 1) * words, kept * words);
                }
                kept += 1;
            }
        }
        v.coords.truncate(kept * d);
        v.incidence.truncate(kept * words);
        v.coords.extend_from_slice(&new_coords);
        v.incidence.extend_from_slice(&new_inc);
        if v.len() > MAX_VERTICES {
            return Err(VolumeFailure::TooManyVertices);
        }
        Ok(())
    }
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
/// Vertex sets are bitsets of `words` words, stored flat.
struct Triangulation<'a> {
    v: &'a Vertices,
    words: usize,
    /// Vertex sets of the constraints tight at ≥ d vertices (facet rows).
    columns: Vec<u64>,
    /// Per face dimension: the facets of the face being split (reused, so
    /// the recursion allocates only while its buffers grow).
    pools: Vec<Vec<u64>>,
    chain: Vec<usize>,
    scratch: Vec<f64>,
    sum: f64,
}

/// a ⊆ b.
fn subset(a: &[u64], b: &[u64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x & !y == 0)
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
            let w = self.words;
            let mut facets = std::mem::take(&mut self.pools[k]);
            facets.clear();
            let n_f: u32 = f.iter().map(|x| x.count_ones()).sum();
            for col in self.columns.chunks_exact(w) {
                let start = facets.len();
                let mut n_g = 0;
                for (a, b) in f.iter().zip(col) {
                    facets.push(a & b);
                    n_g += (a & b).count_ones();
                }
                let (old, g) = facets.split_at(start);
                if n_g == n_f || (n_g as usize) < k || old.chunks_exact(w).any(|h| subset(g, h)) {
                    facets.truncate(start);
                    continue;
                }
                // Drop the earlier sets inside the new one, keep it last.
                let mut kept = 0;
                for i in 0..start / w {
                    let (old, g) = facets.split_at(start);
                    if !subset(&old[i * w..(i + 1) * w], g) {
                        facets.copy_within(i * w..(i + 1) * w, kept * w);
                        kept += 1;
                    }
                }
                facets.copy_within(start..start + w, kept * w);
                facets.truncate((kept + 1) * w);
            }
            let (word, bit) = (v / 64, 1u64 << (v % 64));
            for g in facets.chunks_exact(w) {
                if g[word] & bit == 0 {
                    self.face(g, k - 1);
                }
            }
            self.pools[k] = facets;
        }
        self.chain.pop();
    }
}

/// The d-volume of [0, side]^d ∩ {g·f ≤ h} (1 ≤ d ≤ 7), exactly up to
/// rounding; 0 when empty or flat.
#[cfg(test)]
pub(crate) fn volume(d: usize, side: f64, hs: &[Halfspace]) -> Result<f64, VolumeFailure> {
    Ok(volumes(d, side, hs, &[])?.0)
}

/// The volumes of P = [0, side]^d ∩ `first` and of P ∩ `more` (1 ≤ d ≤ 7),
/// exactly up to rounding; 0 when empty or flat. The second polytope is cut
/// from the first one's vertices, not from the box again.
pub(crate) fn volumes(
    d: usize,
    side: f64,
    first: &[Halfspace],
    more: &[Halfspace],
) -> Result<(f64, f64), VolumeFailure> {
    if d == 0 || d > MAX_DIM {
        return Err(VolumeFailure::Dimension);
    }
    if side.is_nan() || side <= 0.0 {
        return Ok((0.0, 0.0));
    }
    let mut cut = Cutter::cube(d, side, first.len() + more.len());
    cut.cut_all(first)?;
    let a = measure(&cut.v, side);
    if more.is_empty() || a == 0.0 {
        return Ok((a, 0.0));
    }
    cut.cut_all(more)?;
    Ok((a, measure(&cut.v, side)))
}

/// The volume of a polytope given by its vertices and their incidence.
fn measure(v: &Vertices, side: f64) -> f64 {
    let (d, n) = (v.d, v.len());
    if n <= d {
        return 0.0;
    }
    // Flat: the vertices span less than d dimensions.
    let o = v.point(0);
    let mut diffs: Vec<f64> = Vec::with_capacity((n - 1) * d);
    for k in 1..n {
        diffs.extend(v.point(k).iter().zip(o).map(|(x, y)| x - y));
    }
    if rank(&mut diffs, d, 1e-9 * side) < d {
        return 0.0;
    }
    let vwords = n.div_ceil(64);
    let m = v.words * 64;
    let mut columns: Vec<u64> = Vec::new();
    let mut col = vec![0u64; vwords];
    for r in 0..m {
        let (w, bit) = (r / 64, 1u64 << (r % 64));
        col.iter_mut().for_each(|c| *c = 0);
        let mut count = 0;
        for k in 0..n {
            if v.tight(k)[w] & bit != 0 {
                col[k / 64] |= 1 << (k % 64);
                count += 1;
            }
        }
        if count >= d && !columns.chunks_exact(vwords).any(|c| c == col.as_slice()) {
            columns.extend_from_slice(&col);
        }
    }
    let mut all = vec![u64::MAX; vwords];
    if n % 64 != 0 {
        all[vwords - 1] = (1u64 << (n % 64)) - 1;
    }
    let mut t = Triangulation {
        v,
        words: vwords,
        columns,
        pools: vec![Vec::new(); d + 1],
        chain: Vec::with_capacity(d + 1),
        scratch: Vec::with_capacity(d * d),
        sum: 0.0,
    };
    t.face(&all, d);
    let fact: f64 = (1..=d).map(|k| k as f64).product();
    t.sum / fact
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
