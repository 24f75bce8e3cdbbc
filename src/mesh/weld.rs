//! Merges coincident triangle corners into shared vertices. Neighbouring faces
//! evaluate their common boundary at the same parameters, through different
//! formulas, so their points agree to about 1e-12 mm; points of one face lie
//! at least the mesh spacing apart. A spatial hash with cells far larger than
//! the agreement and far smaller than the spacing finds every match.

use super::Mesh;
use crate::geom::V3;
use rustc_hash::FxHashMap;

/// Points closer than this are one vertex, mm.
const WELD: f64 = 1e-7;

/// Builds an indexed mesh from a triangle soup, in first-seen vertex order
/// (deterministic for a deterministic soup).
pub fn weld(soup: &[[V3; 3]]) -> Mesh {
    let cell = 1e-6;
    let scaled = |p: &V3| [p.x, p.y, p.z].map(|c| c / cell);
    // The grid is only looked up, never iterated, so its hasher cannot
    // change the output; Fx is several times cheaper than the default SipHash.
    let mut grid: FxHashMap<[i64; 3], Vec<u32>> = FxHashMap::default();
    let mut mesh = Mesh::default();
    let mut index_of = |p: &V3, mesh: &mut Mesh| -> u32 {
        let s = scaled(p);
        let k = s.map(|c| c.floor() as i64);
        // A point within WELD (0.1 cell) of p lies in a neighbouring cell
        // only along an axis where p is that near the cell's side; the other
        // neighbours hold no match, so skipping them (0.25 cell of margin for
        // rounding) finds the same first match in the same order.
        let near = |c: f64| {
            let f = c - c.floor();
            (if f < 0.25 { -1 } else { 0 })..=(if f > 0.75 { 1 } else { 0 })
        };
        for dx in near(s[0]) {
            for dy in near(s[1]) {
                for dz in near(s[2]) {
                    if let Some(list) = grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                        for &i in list {
                            if (mesh.vertices[i as usize] - p).norm() < WELD {
                                return i;
                            }
                        }
                    }
                }
            }
        }
        let i = mesh.vertices.len() as u32;
        mesh.vertices.push(*p);
        grid.entry(k).or_default().push(i);
        i
    };
    for t in soup {
        let idx = t.map(|p| index_of(&p, &mut mesh));
        if idx[0] != idx[1] && idx[1] != idx[2] && idx[0] != idx[2] {
            mesh.triangles.push(idx);
        }
    }
    mesh
}
