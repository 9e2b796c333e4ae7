//! Edge routing: each edge a straight line when clear of the other nodes,
//! otherwise the first bowed quadratic Bézier that misses them; parallel
//! edges between one pair of nodes get distinct bows.

use super::f;
use crate::emit::layout::Placed;
use std::collections::BTreeMap;

/// A node box for collision tests: centre and half sizes.
#[derive(Clone, Copy)]
pub(super) struct Boxed {
    pub cx: f64,
    pub cy: f64,
    pub hw: f64,
    pub hh: f64,
}

impl Boxed {
    pub fn overlaps(&self, o: &Boxed) -> bool {
        (self.cx - o.cx).abs() < self.hw + o.hw && (self.cy - o.cy).abs() < self.hh + o.hh
    }

    pub fn contains(&self, x: f64, y: f64, pad: f64) -> bool {
        (x - self.cx).abs() < self.hw + pad && (y - self.cy).abs() < self.hh + pad
    }
}

/// An edge's route: a straight line or a quadratic Bézier.
#[derive(Clone, Copy)]
pub(super) struct Route {
    a: (f64, f64),
    c: (f64, f64),
    b: (f64, f64),
    curved: bool,
}

impl Route {
    /// The point at parameter `t` in [0, 1].
    pub fn at(&self, t: f64) -> (f64, f64) {
        let u = 1.0 - t;
        (
            u * u * self.a.0 + 2.0 * u * t * self.c.0 + t * t * self.b.0,
            u * u * self.a.1 + 2.0 * u * t * self.c.1 + t * t * self.b.1,
        )
    }

    /// The SVG path data.
    pub fn d(&self) -> String {
        if self.curved {
            format!(
                "M{} {} Q{} {} {} {}",
                f(self.a.0),
                f(self.a.1),
                f(self.c.0),
                f(self.c.1),
                f(self.b.0),
                f(self.b.1)
            )
        } else {
            format!(
                "M{} {} L{} {}",
                f(self.a.0),
                f(self.a.1),
                f(self.b.0),
                f(self.b.1)
            )
        }
    }
}

/// Offsets (control-point distances from the chord) tried for each edge.
const BOWS: [f64; 13] = [
    0.0, 44.0, -44.0, 88.0, -88.0, 132.0, -132.0, 176.0, -176.0, 230.0, -230.0, 300.0, -300.0,
];
/// Above this many node–edge tests the router stops avoiding nodes.
const ROUTE_BUDGET: usize = 4_000_000;

/// Routes for edges `(u, v)` between node boxes: straight when clear,
/// otherwise bowed (the first offset whose curve misses every other node);
/// parallel edges between one pair get distinct offsets.
pub(super) fn route_edges(edges: &[(usize, usize)], boxes: &[Boxed]) -> Vec<Route> {
    let avoid = edges.len().saturating_mul(boxes.len()).saturating_mul(12) <= ROUTE_BUDGET;
    let mut used: BTreeMap<(usize, usize), Vec<f64>> = BTreeMap::new();
    edges
        .iter()
        .map(|&(u, v)| route(u, v, boxes, avoid, &mut used))
        .collect()
}

fn route(
    u: usize,
    v: usize,
    boxes: &[Boxed],
    avoid: bool,
    used: &mut BTreeMap<(usize, usize), Vec<f64>>,
) -> Route {
    let (lo, hi) = (u.min(v), u.max(v));
    let (Some(pl), Some(ph)) = (boxes.get(lo), boxes.get(hi)) else {
        return Route {
            a: (0.0, 0.0),
            c: (0.0, 0.0),
            b: (0.0, 0.0),
            curved: false,
        };
    };
    let (a, b) = ((pl.cx, pl.cy), (ph.cx, ph.cy));
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt().max(1e-9);
    let normal = (-dy / len, dx / len);
    let mid = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
    let taken = used.entry((lo, hi)).or_default();
    let make = |bow: f64| Route {
        a,
        c: (mid.0 + normal.0 * bow, mid.1 + normal.1 * bow),
        b,
        curved: bow != 0.0,
    };
    let clear = |r: &Route| {
        !avoid
            || (1..12).all(|k| {
                let (x, y) = r.at(k as f64 / 12.0);
                boxes
                    .iter()
                    .enumerate()
                    .all(|(i, bx)| i == lo || i == hi || !bx.contains(x, y, 6.0))
            })
    };
    let free = |bow: f64| taken.iter().all(|t| (t - bow).abs() > 30.0);
    let bow = BOWS
        .iter()
        .copied()
        .find(|&bw| free(bw) && clear(&make(bw)))
        .or_else(|| BOWS.iter().copied().find(|&bw| free(bw)))
        .unwrap_or(BOWS.last().copied().unwrap_or(0.0) + 40.0 * taken.len() as f64);
    taken.push(bow);
    // Keep the orientation of the edge as given (from u to v).
    let mut r = make(bow);
    if u != lo {
        std::mem::swap(&mut r.a, &mut r.b);
    }
    r
}

/// The boxes of laid-out nodes of `sizes`, shifted down by `top`.
pub(super) fn node_boxes(p: &Placed, sizes: &[(f64, f64)], top: f64) -> Vec<Boxed> {
    sizes
        .iter()
        .enumerate()
        .map(|(i, &(w, h))| Boxed {
            cx: p.x.get(i).copied().unwrap_or(0.0),
            cy: p.y.get(i).copied().unwrap_or(0.0) + top,
            hw: w / 2.0,
            hh: h / 2.0,
        })
        .collect()
}
