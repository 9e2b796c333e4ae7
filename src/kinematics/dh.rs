//! Denavit–Hartenberg parameters of the open chains of a tree.
//!
//! Convention: **modified DH (Craig)**. DH frame `i` has `z_i` along the
//! (oriented) axis of the i-th movable joint of the chain and is fixed in that
//! joint's child link. Row `i` holds `(a_{i-1}, α_{i-1}, d_i, θ_i)` and
//! `T_{i-1,i} = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)`, with
//! `θ_i = theta + q` for revolute rows and `d_i = d + q` for prismatic rows.
//! See `docs/kinematics.md` for the choices made in degenerate cases.

use super::math::{Iso3, Line, Mat3, Point3, UnitQuat, Vec3, any_perpendicular, normalize};
use super::{CoaxialTol, KinError, KinModel, Sense, coaxial};

/// `|z_i × z_{i+1}|` below this: the axes are treated as parallel.
pub const DH_PARALLEL_EPS: f64 = 1e-9;
/// Distances below this are treated as zero (intersecting / coincident axes).
pub const DH_DISTANCE_EPS: f64 = 1e-9;

/// One row of a modified-DH table: from DH frame `i-1` to DH frame `i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhRow {
    /// Index of the joint in the tree.
    pub joint: usize,
    /// Index of the joint's value in `q`.
    pub q_index: usize,
    /// Whether the joint translates (`d` varies) rather than rotates (`θ` varies).
    pub prismatic: bool,
    /// `a_{i-1}`: distance from `z_{i-1}` to `z_i` along `x_{i-1}` (≥ 0).
    pub a: f64,
    /// `α_{i-1}`: angle from `z_{i-1}` to `z_i` about `x_{i-1}`.
    pub alpha: f64,
    /// `d_i` at q = 0: offset from `x_{i-1}` to `x_i` along `z_i`.
    pub d: f64,
    /// `θ_i` at q = 0: angle from `x_{i-1}` to `x_i` about `z_i`.
    pub theta: f64,
}

impl DhRow {
    /// `Rx(α) · Tx(a) · Rz(θ) · Tz(d)` with the joint value `q` added to θ
    /// (revolute) or d (prismatic).
    pub fn transform(&self, q: f64) -> Iso3 {
        let (theta, d) = if self.prismatic {
            (self.theta, self.d + q)
        } else {
            (self.theta + q, self.d)
        };
        let rx = Iso3::from_parts(
            Vec3::zeros().into(),
            UnitQuat::from_axis_angle(&Vec3::x_axis(), self.alpha),
        );
        let rz = Iso3::from_parts(
            Vec3::zeros().into(),
            UnitQuat::from_axis_angle(&Vec3::z_axis(), theta),
        );
        rx * Iso3::translation(self.a, 0.0, 0.0) * rz * Iso3::translation(0.0, 0.0, d)
    }
}

/// The DH description of the chain from a root to `tip`.
#[derive(Debug, Clone, PartialEq)]
pub struct DhChain {
    /// The last link of the chain.
    pub tip: usize,
    /// One row per revolute, continuous or prismatic joint, root-most first.
    pub rows: Vec<DhRow>,
    /// World pose of DH frame 0 (frame 1 with the first joint at 0).
    pub base: Iso3,
    /// DH frame n → `tip` link frame (the identity-free remainder).
    pub tool: Iso3,
    /// Planar and floating joints on the chain: held at their reference
    /// values, the table is only valid while they stay there.
    pub frozen: Vec<usize>,
    /// Length of the q vector the chain reads from.
    pub nq: usize,
}

impl DhChain {
    /// World poses of DH frames 1..=n at `q` (full configuration vector).
    pub fn frames(&self, q: &[f64]) -> Result<Vec<Iso3>, KinError> {
        if q.len() != self.nq {
            return Err(KinError::WrongQLength {
                expected: self.nq,
                got: q.len(),
            });
        }
        let mut pose = self.base;
        let mut out = Vec::with_capacity(self.rows.len());
        for row in &self.rows {
            let qi = *q
                .get(row.q_index)
                .ok_or(KinError::NonFiniteQ { index: row.q_index })?;
            pose *= row.transform(qi);
            out.push(pose);
        }
        Ok(out)
    }

    /// The joint axes rebuilt from the table: the z axes of the DH frames.
    pub fn axes(&self, q: &[f64]) -> Result<Vec<Line>, KinError> {
        let frames = self.frames(q)?;
        Ok(frames
            .iter()
            .map(|f| Line {
                point: f.translation.vector.into(),
                dir: f.rotation * Vec3::z(),
            })
            .collect())
    }

    /// World pose of the tip link rebuilt from the table.
    pub fn tip_pose(&self, q: &[f64]) -> Result<Iso3, KinError> {
        let last = self.frames(q)?.last().copied().unwrap_or(self.base);
        Ok(last * self.tool)
    }
}

/// One DH frame during extraction.
#[derive(Clone, Copy)]
struct Frame {
    origin: Point3,
    x: Vec3,
    z: Vec3,
}

impl Frame {
    /// The frame as a transform. x and z are unit and orthogonal by
    /// construction; x is re-orthogonalised against float drift.
    fn iso(&self) -> Iso3 {
        let x =
            orthogonal_part(Some(self.x), &self.z).unwrap_or_else(|| any_perpendicular(&self.z));
        let y = self.z.cross(&x);
        let m = Mat3::from_columns(&[x, y, self.z]);
        let rot = UnitQuat::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m));
        Iso3::from_parts(self.origin.coords.into(), rot)
    }
}

impl KinModel {
    /// The DH chain from the root to `tip`, extracted at configuration
    /// `q_ref` (usually the neutral one).
    pub fn dh_chain_to(&self, tip: usize, q_ref: &[f64]) -> Result<DhChain, KinError> {
        let poses = self.forward(q_ref)?;
        let path = self.topology().chain_to(tip)?;
        let mut movable = Vec::new();
        let mut frozen = Vec::new();
        for &j in &path {
            let kind = self.kind(j)?;
            if kind.is_scalar() {
                movable.push(j);
            } else if kind.nq() > 0 {
                frozen.push(j);
            }
        }
        let lines = movable
            .iter()
            .map(|&j| {
                self.joint_axis(&poses, j)?
                    .ok_or(KinError::ZeroAxis { joint: j })
            })
            .collect::<Result<Vec<Line>, KinError>>()?;
        let own_x = movable
            .iter()
            .map(|&j| Ok(self.joint_frame(&poses, j)?.rotation * Vec3::x()))
            .collect::<Result<Vec<Vec3>, KinError>>()?;
        let motion = movable
            .iter()
            .map(|&j| {
                let i = self.layout().q_index(j)?;
                let q = *q_ref.get(i).ok_or(KinError::NonFiniteQ { index: i })?;
                Ok(Motion {
                    prismatic: !self.kind(j)?.is_rotational(),
                    q,
                })
            })
            .collect::<Result<Vec<Motion>, KinError>>()?;
        let frames = dh_frames(&lines, &own_x, &motion);
        let rows = self.dh_rows(&movable, &frames, q_ref)?;
        let tip_pose = *poses.get(tip).ok_or(KinError::NoSuchLink {
            link: tip,
            links: poses.len(),
        })?;
        let (base, tool) = match (frames.first(), frames.last(), rows.first()) {
            (Some(f1), Some(fnn), Some(r1)) => {
                let q1 = *q_ref
                    .get(r1.q_index)
                    .ok_or(KinError::NonFiniteQ { index: r1.q_index })?;
                (
                    f1.iso() * r1.transform(q1).inverse(),
                    fnn.iso().inverse() * tip_pose,
                )
            }
            _ => (Iso3::identity(), tip_pose),
        };
        Ok(DhChain {
            tip,
            rows,
            base,
            tool,
            frozen,
            nq: self.layout().nq(),
        })
    }

    /// One DH chain per leaf link (root → leaf path), in depth-first order.
    pub fn dh_branches(&self, q_ref: &[f64]) -> Result<Vec<DhChain>, KinError> {
        self.topology()
            .leaves()
            .into_iter()
            .map(|leaf| self.dh_chain_to(leaf, q_ref))
            .collect()
    }

    /// Whether the axes rebuilt from `chain` at `q` coincide (same sense) with
    /// the world joint axes from forward kinematics. Frozen joints must hold
    /// the values the chain was extracted at.
    pub fn dh_matches(
        &self,
        chain: &DhChain,
        q: &[f64],
        tol: &CoaxialTol,
    ) -> Result<bool, KinError> {
        let poses = self.forward(q)?;
        let rebuilt = chain.axes(q)?;
        for (row, dh_line) in chain.rows.iter().zip(&rebuilt) {
            let Some(world) = self.joint_axis(&poses, row.joint)? else {
                return Ok(false);
            };
            if coaxial(&world, dh_line, tol) != Some(Sense::Same) {
                return Ok(false);
            }
        }
        Ok(rebuilt.len() == chain.rows.len())
    }

    /// Rows 1..=n from the extracted frames (row 1 is `a=α=0`, frame 0 being
    /// frame 1 with joint 1 at zero).
    fn dh_rows(
        &self,
        joints: &[usize],
        frames: &[Frame],
        q_ref: &[f64],
    ) -> Result<Vec<DhRow>, KinError> {
        let mut rows = Vec::with_capacity(joints.len());
        for (i, &j) in joints.iter().enumerate() {
            let q_index = self.layout().q_index(j)?;
            let qj = *q_ref
                .get(q_index)
                .ok_or(KinError::NonFiniteQ { index: q_index })?;
            let prismatic = !self.kind(j)?.is_rotational();
            let (a, alpha, mut d, mut theta) =
                match (i.checked_sub(1).and_then(|p| frames.get(p)), frames.get(i)) {
                    (Some(prev), Some(cur)) => row_between(prev, cur),
                    _ => (
                        0.0,
                        0.0,
                        if prismatic { qj } else { 0.0 },
                        if prismatic { 0.0 } else { qj },
                    ),
                };
            if prismatic {
                d -= qj;
            } else {
                theta -= qj;
            }
            rows.push(DhRow {
                joint: j,
                q_index,
                prismatic,
                a,
                alpha,
                d,
                theta,
            });
        }
        Ok(rows)
    }
}

/// `(a_{i-1}, α_{i-1}, d_i, θ_i)` between two consecutive DH frames.
fn row_between(prev: &Frame, cur: &Frame) -> (f64, f64, f64, f64) {
    let foot = prev.origin + prev.x * (cur.origin - prev.origin).dot(&prev.x);
    let a = (foot - prev.origin).dot(&prev.x);
    // a ≥ 0 by construction; clear float noise around zero.
    let a = if a.abs() < DH_DISTANCE_EPS { 0.0 } else { a };
    let alpha = prev.z.cross(&cur.z).dot(&prev.x).atan2(prev.z.dot(&cur.z));
    let d = (cur.origin - foot).dot(&cur.z);
    let theta = prev.x.cross(&cur.x).dot(&cur.z).atan2(prev.x.dot(&cur.x));
    (a, alpha, d, theta)
}

/// A joint's own motion at the reference configuration.
#[derive(Clone, Copy)]
struct Motion {
    prismatic: bool,
    q: f64,
}

impl Motion {
    /// Where geometry leaves the origin free: `d_i = 0` at `q_i = 0`.
    fn free_origin(&self, foot: Point3, z: &Vec3) -> Point3 {
        if self.prismatic {
            foot + z * self.q
        } else {
            foot
        }
    }

    /// Where geometry leaves x free: `θ_i = 0` at `q_i = 0`.
    fn free_x(&self, x: Vec3, z: &Vec3) -> Vec3 {
        if self.prismatic {
            x
        } else {
            x * self.q.cos() + z.cross(&x) * self.q.sin()
        }
    }
}

/// The DH frames of consecutive joint axes `lines`; `own_x[i]` is the world
/// x axis of joint i's frame, used when the common normal does not fix x.
fn dh_frames(lines: &[Line], own_x: &[Vec3], motion: &[Motion]) -> Vec<Frame> {
    let mut frames: Vec<Frame> = Vec::with_capacity(lines.len());
    // Foot on the current axis of the normal from the previous one.
    let Some(mut foot) = lines.first().map(|l| l.point) else {
        return frames;
    };
    for (i, line) in lines.iter().enumerate() {
        let z = line.dir;
        let m = motion.get(i).copied().unwrap_or(Motion {
            prismatic: false,
            q: 0.0,
        });
        let fallback = orthogonal_part(frames.last().map(|f| f.x), &z)
            .or_else(|| orthogonal_part(own_x.get(i).copied(), &z))
            .unwrap_or_else(|| any_perpendicular(&z));
        let fallback = m.free_x(fallback, &z);
        let free_origin = m.free_origin(foot, &z);
        let frame = match lines.get(i + 1) {
            Some(next) => {
                let (frame, next_foot) = frame_toward(line, next, free_origin, fallback);
                foot = next_foot;
                frame
            }
            None => Frame {
                origin: free_origin,
                x: fallback,
                z,
            },
        };
        frames.push(frame);
    }
    frames
}

/// Frame on `line` with x along the common normal toward `next`; also the
/// normal's foot on `next`. Parallel axes: the normal through `free_origin`;
/// coincident axes: x = `fallback`.
fn frame_toward(line: &Line, next: &Line, free_origin: Point3, fallback: Vec3) -> (Frame, Point3) {
    let z = line.dir;
    let cross = z.cross(&next.dir);
    if cross.norm() > DH_PARALLEL_EPS {
        let (o, c) = closest_points(line, next);
        let n = cross.normalize();
        let w = c - o;
        let x = if w.norm() <= DH_DISTANCE_EPS || w.dot(&n) >= 0.0 {
            n
        } else {
            -n
        };
        return (Frame { origin: o, x, z }, c);
    }
    let c = next.project(&free_origin);
    let w = c - free_origin;
    let x = if w.norm() > DH_DISTANCE_EPS {
        w.normalize()
    } else {
        fallback
    };
    (
        Frame {
            origin: free_origin,
            x,
            z,
        },
        c,
    )
}

/// The unit component of `v` perpendicular to the unit vector `z`, if any.
fn orthogonal_part(v: Option<Vec3>, z: &Vec3) -> Option<Vec3> {
    let v = v?;
    let p = v - z * v.dot(z);
    normalize(&p).filter(|_| p.norm() > 1e-6)
}

/// Closest points of two non-parallel lines (unit directions).
fn closest_points(l1: &Line, l2: &Line) -> (Point3, Point3) {
    let w0 = l1.point - l2.point;
    let b = l1.dir.dot(&l2.dir);
    let d = l1.dir.dot(&w0);
    let e = l2.dir.dot(&w0);
    let denom = 1.0 - b * b;
    let t = (b * e - d) / denom;
    let s = (e - b * d) / denom;
    (l1.point + l1.dir * t, l2.point + l2.dir * s)
}
