//! Edge labels: greedy placement along each route, with a white halo.

use super::route::{Boxed, Route};
use super::text_at;
use crate::emit::xml::El;

/// Greedy label placement along a route: the first spot (midpoint first)
/// that overlaps no node and no earlier label.
pub(super) struct Labels {
    placed: Vec<Boxed>,
    check: bool,
}

impl Labels {
    /// A placer for `count` labels (past 3000 it stops avoiding overlaps).
    pub fn new(count: usize) -> Labels {
        Labels {
            placed: Vec::new(),
            check: count <= 3000,
        }
    }

    /// Where a label of size (w, h) on route `r` goes.
    pub fn place(&mut self, r: &Route, w: f64, h: f64, nodes: &[Boxed]) -> (f64, f64) {
        const TS: [f64; 9] = [0.5, 0.4, 0.6, 0.3, 0.7, 0.22, 0.78, 0.15, 0.85];
        let mut first = None;
        for &t in &TS {
            let (x, y) = r.at(t);
            let bx = Boxed {
                cx: x,
                cy: y,
                hw: w / 2.0 + 5.0,
                hh: h / 2.0 + 1.5,
            };
            first.get_or_insert(bx);
            if !self.check
                || (nodes.iter().all(|n| !n.overlaps(&bx))
                    && self.placed.iter().all(|p| !p.overlaps(&bx)))
            {
                self.placed.push(bx);
                return (x, y);
            }
        }
        match first {
            Some(bx) => {
                self.placed.push(bx);
                (bx.cx, bx.cy)
            }
            None => r.at(0.5),
        }
    }
}

/// `<text>` with a white halo, centred on (x, y).
pub(super) fn halo_text(x: f64, y: f64, fs: f64, fill: &str, text: &str) -> El {
    text_at(x, y, fs, "middle")
        .attr("dominant-baseline", "central")
        .attr("fill", fill)
        .attr("stroke", "#ffffff")
        .attr("stroke-width", "4")
        .attr("stroke-linejoin", "round")
        .attr("paint-order", "stroke")
        .text(text)
}
