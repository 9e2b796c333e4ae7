//! Do two lines coincide in space?

use super::math::Line;

/// Relative orientation of two coaxial lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Sense {
    /// Directions agree.
    Same,
    /// Directions are opposite.
    Opposite,
}

/// Tolerances for [`coaxial`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoaxialTol {
    /// Largest angle between the (unoriented) directions, radians.
    pub angle: f64,
    /// Largest distance from each line's reference point to the other line.
    pub distance: f64,
}

impl Default for CoaxialTol {
    /// 1e-6 rad and 1e-6 (m): exact-geometry checks with float noise.
    fn default() -> Self {
        CoaxialTol {
            angle: 1e-6,
            distance: 1e-6,
        }
    }
}

/// `Some(sense)` when `l1` and `l2` are the same line within `tol`.
///
/// The angle between the lines is `atan2(|d1 × d2|, |d1 · d2|)`. The distance
/// is the larger of `dist(l2.point, l1)` and `dist(l1.point, l2)`, so it is
/// measured near the two reference points (for almost-parallel lines the gap
/// grows away from them). Directions need not be unit length; zero or
/// non-finite input gives `None`.
pub fn coaxial(l1: &Line, l2: &Line, tol: &CoaxialTol) -> Option<Sense> {
    let l1 = Line::new(l1.point, l1.dir)?;
    let l2 = Line::new(l2.point, l2.dir)?;
    let dot = l1.dir.dot(&l2.dir);
    let angle = l1.dir.cross(&l2.dir).norm().atan2(dot.abs());
    let distance = l1
        .distance_to_point(&l2.point)
        .max(l2.distance_to_point(&l1.point));
    // Written so that NaN fails both tests.
    let close = angle <= tol.angle && distance <= tol.distance;
    match (close, dot >= 0.0) {
        (true, true) => Some(Sense::Same),
        (true, false) => Some(Sense::Opposite),
        (false, _) => None,
    }
}
