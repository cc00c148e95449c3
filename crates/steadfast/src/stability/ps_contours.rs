//! Contour lines of a PS map: the CoM positions at which percentage
//! stability (thesis §4.3, eq. 4.23) crosses a level, as line segments by
//! marching squares over the [`PercentageMap`]'s grid (linear between grid
//! points; a cell with an unknown corner draws nothing).

use crate::stability::equilibrium_region::PercentageMap;

/// The segments, CoM positions in the world frame (m), of the level-`level`
/// (%) line of PS over `map`. A saddle cell (two opposite corners above the
/// level) is split by its corners' mean.
pub fn ps_contour(map: &PercentageMap, level: f64) -> Vec<[[f64; 3]; 2]> {
    let n = map.side;
    let [u, v] = map.axes;
    let at = |i: usize, j: usize| -> [f64; 3] {
        let (a, b) = (i as f64 * map.step[0], j as f64 * map.step[1]);
        std::array::from_fn(|k| map.origin[k] + a * u[k] + b * v[k])
    };
    let mut out = Vec::new();
    for j in 0..n.saturating_sub(1) {
        for i in 0..n - 1 {
            // Corners counter-clockwise from (i, j).
            let idx = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let Some(val) = idx
                .iter()
                .map(|&(a, b)| map.values[b * n + a])
                .collect::<Option<Vec<f64>>>()
            else {
                continue;
            };
            let p: Vec<[f64; 3]> = idx.iter().map(|&(a, b)| at(a, b)).collect();
            // Where the line crosses edge k (corner k to k + 1).
            let cross = |k: usize| -> [f64; 3] {
                let (a, b) = (k, (k + 1) % 4);
                let s = (level - val[a]) / (val[b] - val[a]);
                std::array::from_fn(|c| p[a][c] + s * (p[b][c] - p[a][c]))
            };
            let above: Vec<bool> = val.iter().map(|&x| x >= level).collect();
            let edges: Vec<usize> = (0..4).filter(|&k| above[k] != above[(k + 1) % 4]).collect();
            match edges.len() {
                2 => out.push([cross(edges[0]), cross(edges[1])]),
                4 => {
                    let centre = val.iter().sum::<f64>() / 4.0 >= level;
                    if above[0] == centre {
                        out.push([cross(0), cross(3)]);
                        out.push([cross(1), cross(2)]);
                    } else {
                        out.push([cross(0), cross(1)]);
                        out.push([cross(2), cross(3)]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// PS = 100·x/2 on a 3 × 3 grid over [0, 2]²: the 50 % line is x = 1.
    #[test]
    fn a_linear_map_has_a_straight_contour_where_it_crosses_the_level() {
        let values: Vec<Option<f64>> = (0..3)
            .flat_map(|_| (0..3).map(|i| Some(50.0 * i as f64)))
            .collect();
        let map = PercentageMap {
            axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            origin: [0.0, 0.0, 0.5],
            step: [1.0, 1.0],
            side: 3,
            intervals: values.iter().map(|v| v.map(|x| [x, x])).collect(),
            values,
            methods: Vec::new(),
        };
        let segs = ps_contour(&map, 25.0);
        assert_eq!(segs.len(), 2);
        for s in &segs {
            for p in s {
                assert!(
                    (p[0] - 0.5).abs() < 1e-12 && (p[2] - 0.5).abs() < 1e-12,
                    "{p:?}"
                );
            }
        }
        assert!(ps_contour(&map, 150.0).is_empty());
    }
}
