//! A small layered ("Sugiyama-style") layout for the pictures `emit::svg`
//! draws: the mechanism graph and the kinematic tree.
//!
//! 1. **Layers**: breadth-first from the roots over the directed tree edges
//!    (parent → child); a root is a node no tree edge enters (the base
//!    link). Nodes no root reaches (a cycle) start a new search from the
//!    lowest index, so every node gets a layer.
//! 2. **Order within layers**: the tree's depth-first preorder, then
//!    barycentre sweeps (down and up) over the edges between adjacent
//!    layers; the order with the fewest crossings is kept.
//! 3. **x coordinates**: each node is pulled towards the mean x of its
//!    neighbours in the adjacent layers, then the layer is packed left to
//!    right and right to left around those wishes with the minimum gap
//!    and the two packings averaged.
//!
//! Everything is index based, with sorted, stable orders and no hash
//! maps, so the same input gives the same picture bit for bit. Edges that
//! name a node out of range are ignored.
#![allow(
    clippy::indexing_slicing,
    reason = "the layout indexes only vectors it built from the node and edge lists it was given, with indices it produced itself"
)]

/// The input: node sizes and edges by index.
#[derive(Debug, Clone, Default)]
pub struct Graph {
    /// Width and height of each node's box.
    pub sizes: Vec<(f64, f64)>,
    /// Directed edges that define the layers (parent, child).
    pub tree: Vec<(usize, usize)>,
    /// Other edges: they take part in ordering, not in layering.
    pub extra: Vec<(usize, usize)>,
}

/// Gaps between nodes and layers.
#[derive(Debug, Clone, Copy)]
pub struct Spacing {
    /// Smallest horizontal gap between two boxes in a layer.
    pub node_gap: f64,
    /// Vertical distance between the centres of two layers.
    pub layer_gap: f64,
    /// Margin around the drawing.
    pub margin: f64,
}

impl Default for Spacing {
    fn default() -> Spacing {
        Spacing {
            node_gap: 56.0,
            layer_gap: 110.0,
            margin: 24.0,
        }
    }
}

/// The result: centre coordinates per node.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Placed {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub layer: Vec<usize>,
    /// Nodes of each layer, left to right.
    pub layers: Vec<Vec<usize>>,
    /// Size of the drawing, margins included.
    pub width: f64,
    pub height: f64,
}

/// Lays out `g`.
pub fn layout(g: &Graph, sp: &Spacing) -> Placed {
    let n = g.sizes.len();
    if n == 0 {
        return Placed {
            width: 2.0 * sp.margin,
            height: 2.0 * sp.margin,
            ..Placed::default()
        };
    }
    let ok = |&(a, b): &(usize, usize)| a < n && b < n && a != b;
    let tree: Vec<(usize, usize)> = g.tree.iter().copied().filter(ok).collect();
    let extra: Vec<(usize, usize)> = g.extra.iter().copied().filter(ok).collect();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut has_parent = vec![false; n];
    for &(p, c) in &tree {
        children[p].push(c);
        has_parent[c] = true;
    }
    let (layer, preorder) = layers(n, &children, &has_parent);
    let nl = layer.iter().max().map_or(1, |m| m + 1);
    let mut layers: Vec<Vec<usize>> = vec![Vec::new(); nl];
    for &v in &preorder {
        layers[layer[v]].push(v);
    }
    // Neighbours in each direction (with repetition: parallel edges weigh more).
    let mut up: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut down: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in tree.iter().chain(&extra) {
        let (la, lb) = (layer[a], layer[b]);
        if la + 1 == lb {
            down[a].push(b);
            up[b].push(a);
        } else if lb + 1 == la {
            down[b].push(a);
            up[a].push(b);
        }
    }
    order_layers(&mut layers, &up, &down, n);
    let x = x_coordinates(&layers, &up, &down, &g.sizes, sp);
    let mut x = x;
    let mut y = vec![0.0; n];
    let row_h: Vec<f64> = layers
        .iter()
        .map(|l| l.iter().map(|&v| g.sizes[v].1).fold(0.0, f64::max))
        .collect();
    let mut centre = sp.margin + row_h.first().copied().unwrap_or(0.0) / 2.0;
    for (li, l) in layers.iter().enumerate() {
        if li > 0 {
            centre += sp
                .layer_gap
                .max((row_h[li - 1] + row_h[li]) / 2.0 + sp.node_gap);
        }
        for &v in l {
            y[v] = centre;
        }
    }
    let left = (0..n)
        .map(|v| x[v] - g.sizes[v].0 / 2.0)
        .fold(f64::INFINITY, f64::min);
    let right = (0..n)
        .map(|v| x[v] + g.sizes[v].0 / 2.0)
        .fold(f64::NEG_INFINITY, f64::max);
    let bottom = (0..n)
        .map(|v| y[v] + g.sizes[v].1 / 2.0)
        .fold(f64::NEG_INFINITY, f64::max);
    for xv in &mut x {
        *xv += sp.margin - left;
    }
    Placed {
        x,
        y,
        layer,
        layers,
        width: right - left + 2.0 * sp.margin,
        height: bottom + sp.margin,
    }
}

/// Breadth-first layers from the roots, and a depth-first preorder.
fn layers(n: usize, children: &[Vec<usize>], has_parent: &[bool]) -> (Vec<usize>, Vec<usize>) {
    const NONE: usize = usize::MAX;
    let mut layer = vec![NONE; n];
    let mut preorder = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let roots = (0..n)
        .filter(|&v| !has_parent[v])
        .chain(0..n)
        .collect::<Vec<_>>();
    for r in roots {
        if layer[r] != NONE {
            continue;
        }
        layer[r] = 0;
        let mut queue = std::collections::VecDeque::from([r]);
        while let Some(v) = queue.pop_front() {
            for &c in &children[v] {
                if layer[c] == NONE {
                    layer[c] = layer[v] + 1;
                    queue.push_back(c);
                }
            }
        }
        // Preorder over the same BFS tree (iterative; children in edge order).
        let mut stack = vec![r];
        while let Some(v) = stack.pop() {
            if seen[v] {
                continue;
            }
            seen[v] = true;
            preorder.push(v);
            for &c in children[v].iter().rev() {
                if !seen[c] && layer[c] == layer[v] + 1 {
                    stack.push(c);
                }
            }
        }
    }
    // Nodes reached by BFS but not by the layered preorder (a child met at a
    // deeper level from another parent): append in index order.
    for (v, s) in seen.iter_mut().enumerate() {
        if !*s {
            *s = true;
            preorder.push(v);
        }
    }
    (layer, preorder)
}

/// Number of crossings between edges of adjacent layers.
fn crossings(layers: &[Vec<usize>], down: &[Vec<usize>], pos: &[usize]) -> usize {
    let mut total = 0;
    for l in layers {
        let mut segs: Vec<(usize, usize)> = Vec::new();
        for &v in l {
            for &w in &down[v] {
                segs.push((pos[v], pos[w]));
            }
        }
        segs.sort_unstable();
        for i in 0..segs.len() {
            for j in i + 1..segs.len() {
                let (a, b) = (segs[i], segs[j]);
                if a.0 < b.0 && a.1 > b.1 {
                    total += 1;
                }
            }
        }
    }
    total
}

fn positions(layers: &[Vec<usize>], n: usize) -> Vec<usize> {
    let mut pos = vec![0; n];
    for l in layers {
        for (k, &v) in l.iter().enumerate() {
            pos[v] = k;
        }
    }
    pos
}

/// Above this many edges between adjacent layers, crossings are not
/// counted (the count is quadratic) and the last sweep's order is kept.
const COUNT_LIMIT: usize = 2000;

/// Barycentre sweeps; keeps the ordering with the fewest crossings.
fn order_layers(layers: &mut [Vec<usize>], up: &[Vec<usize>], down: &[Vec<usize>], n: usize) {
    const SWEEPS: usize = 12;
    let count = down.iter().map(Vec::len).sum::<usize>() <= COUNT_LIMIT;
    let mut pos = positions(layers, n);
    let mut best = layers.to_vec();
    let mut best_c = if count {
        crossings(layers, down, &pos)
    } else {
        usize::MAX
    };
    for sweep in 0..SWEEPS {
        let going_down = sweep % 2 == 0;
        let idx: Vec<usize> = if going_down {
            (1..layers.len()).collect()
        } else {
            (0..layers.len().saturating_sub(1)).rev().collect()
        };
        for li in idx {
            let nbrs = if going_down { up } else { down };
            let mut keyed: Vec<(f64, usize, usize)> = layers[li]
                .iter()
                .map(|&v| {
                    let ns = &nbrs[v];
                    let b = if ns.is_empty() {
                        pos[v] as f64
                    } else {
                        ns.iter().map(|&w| pos[w] as f64).sum::<f64>() / ns.len() as f64
                    };
                    (b, pos[v], v)
                })
                .collect();
            keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            layers[li] = keyed.into_iter().map(|(_, _, v)| v).collect();
            for (k, &v) in layers[li].iter().enumerate() {
                pos[v] = k;
            }
        }
        let c = if count {
            crossings(layers, down, &pos)
        } else {
            0
        };
        if c < best_c || !count {
            best_c = c;
            best = layers.to_vec();
        }
    }
    layers.clone_from_slice(&best);
}

/// Packs one layer around the wished centres, keeping order and gaps.
fn pack(wish: &[f64], widths: &[f64], gap: f64) -> Vec<f64> {
    let m = wish.len();
    let sep = |i: usize| (widths[i] + widths[i + 1]) / 2.0 + gap;
    let mut fwd = wish.to_vec();
    for i in 1..m {
        fwd[i] = fwd[i].max(fwd[i - 1] + sep(i - 1));
    }
    let mut bwd = wish.to_vec();
    for i in (0..m.saturating_sub(1)).rev() {
        bwd[i] = bwd[i].min(bwd[i + 1] - sep(i));
    }
    let mut x: Vec<f64> = fwd.iter().zip(&bwd).map(|(a, b)| (a + b) / 2.0).collect();
    for i in 1..m {
        x[i] = x[i].max(x[i - 1] + sep(i - 1));
    }
    x
}

fn x_coordinates(
    layers: &[Vec<usize>],
    up: &[Vec<usize>],
    down: &[Vec<usize>],
    sizes: &[(f64, f64)],
    sp: &Spacing,
) -> Vec<f64> {
    let n = sizes.len();
    let mut x = vec![0.0; n];
    // Start: each layer packed and centred on 0.
    for l in layers {
        let widths: Vec<f64> = l.iter().map(|&v| sizes[v].0).collect();
        let total: f64 =
            widths.iter().sum::<f64>() + sp.node_gap * (l.len().saturating_sub(1)) as f64;
        let mut left = -total / 2.0;
        for (k, &v) in l.iter().enumerate() {
            x[v] = left + widths[k] / 2.0;
            left += widths[k] + sp.node_gap;
        }
    }
    const ROUNDS: usize = 16;
    for round in 0..ROUNDS {
        let idx: Vec<usize> = if round % 2 == 0 {
            (0..layers.len()).collect()
        } else {
            (0..layers.len()).rev().collect()
        };
        for li in idx {
            let l = &layers[li];
            let wish: Vec<f64> = l
                .iter()
                .map(|&v| {
                    let ns: Vec<usize> = up[v].iter().chain(&down[v]).copied().collect();
                    if ns.is_empty() {
                        x[v]
                    } else {
                        ns.iter().map(|&w| x[w]).sum::<f64>() / ns.len() as f64
                    }
                })
                .collect();
            let widths: Vec<f64> = l.iter().map(|&v| sizes[v].0).collect();
            let placed = pack(&wish, &widths, sp.node_gap);
            for (k, &v) in l.iter().enumerate() {
                x[v] = placed[k];
            }
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g(n: usize, tree: &[(usize, usize)], extra: &[(usize, usize)]) -> Graph {
        Graph {
            sizes: vec![(40.0, 30.0); n],
            tree: tree.to_vec(),
            extra: extra.to_vec(),
        }
    }

    #[test]
    fn a_chain_is_one_node_per_layer() {
        let p = layout(&g(4, &[(0, 1), (1, 2), (2, 3)], &[]), &Spacing::default());
        assert_eq!(p.layer, vec![0, 1, 2, 3]);
        assert!(p.y.windows(2).all(|w| w[0] < w[1]));
        assert!(p.x.windows(2).all(|w| (w[0] - w[1]).abs() < 1e-9));
    }

    #[test]
    fn boxes_in_a_layer_do_not_overlap() {
        let tree: Vec<(usize, usize)> = (1..8).map(|c| (0, c)).collect();
        let p = layout(&g(8, &tree, &[]), &Spacing::default());
        let l = &p.layers[1];
        assert_eq!(l.len(), 7);
        for w in l.windows(2) {
            assert!(p.x[w[1]] - p.x[w[0]] >= 40.0 + Spacing::default().node_gap - 1e-9);
        }
    }

    #[test]
    fn barycentres_remove_a_crossing() {
        // 0 → 1, 2; 1 → 4, 2 → 3: preorder puts 4 before 3 and needs no fix,
        // but with the children listed the other way round, ordering fixes it.
        let p = layout(
            &g(5, &[(0, 2), (0, 1), (1, 3), (2, 4)], &[]),
            &Spacing::default(),
        );
        let pos = positions(&p.layers, 5);
        let down: Vec<Vec<usize>> = vec![vec![2, 1], vec![3], vec![4], vec![], vec![]];
        assert_eq!(crossings(&p.layers, &down, &pos), 0);
    }

    #[test]
    fn cycles_bad_indices_and_empty_input_are_fine() {
        let p = layout(
            &g(3, &[(0, 1), (1, 2), (2, 0), (7, 1), (1, 1)], &[(9, 9)]),
            &Spacing::default(),
        );
        assert_eq!(p.layer.len(), 3);
        assert!(p.width.is_finite() && p.height.is_finite());
        let e = layout(&Graph::default(), &Spacing::default());
        assert!(e.x.is_empty());
    }

    #[test]
    fn deterministic() {
        let gr = g(
            6,
            &[(0, 1), (0, 2), (1, 3), (2, 4), (2, 5)],
            &[(3, 5), (0, 4)],
        );
        assert_eq!(
            layout(&gr, &Spacing::default()),
            layout(&gr, &Spacing::default())
        );
    }
}
