//! Random tendon mechanisms of extension version 1.1 (spec §6), for
//! property tests: seeded and deterministic, written apart from src/.
//!
//! [`Mech::generate`] draws a serial or branching chain of 1 to 6 revolute
//! or continuous joints, 1 to n + 1 tendons (open, endless, passive) routed
//! from a joint along consecutive axes to a pulley fixed to the last
//! child link (idlers between), random radii and senses, return springs on
//! some joints, elastic tendons of which some are position controlled,
//! and sometimes a drive. It knows its own matrices by the spec's closed
//! form (row = σ_k R_k on every axis passed; a passive tendon, anchored at
//! its first end, gives that row = 0), writes itself as URDF with the 1.1
//! extension ([`Mech::urdf`]) or without the 1.1 additions ([`Mech::urdf_v1`],
//! which today's reader and analysis understand), and as MJCF in the form
//! docs/mjcf-equilibrium.md prescribes ([`Mech::mjcf`]) so that MuJoCo can
//! be held against [`super::equilibrium`] before capstan writes it.
#![allow(dead_code)]

use super::equilibrium::{Command, Problem};
use nalgebra::DMatrix;

mod files;

pub use files::rref;

/// Joint range of revolute joints: ±this (rad).
pub const LIMIT: f64 = 2.0;
/// Commands are scaled down until every |θ| is at most this (rad).
pub const REACH: f64 = 1.2;

/// xorshift64: the same mechanisms on every machine.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1)
    }
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    /// A value rounded to 4 significant digits (short, exact in the files).
    pub fn round(&mut self, lo: f64, hi: f64) -> f64 {
        round4(self.range(lo, hi))
    }
}

/// `v` rounded to 4 significant digits.
pub fn round4(v: f64) -> f64 {
    if v == 0.0 {
        return 0.0;
    }
    let scale = 10f64.powi(3 - v.abs().log10().floor() as i32);
    (v * scale).round() / scale
}

#[derive(Clone, Debug)]
pub struct Link {
    pub name: String,
    pub mass: f64,
    /// Diagonal inertia about the centre of mass (kg·m²).
    pub inertia: [f64; 3],
    pub com: [f64; 3],
}

#[derive(Clone, Copy, Debug)]
pub struct Spring {
    pub stiffness: f64,
    pub rest: f64,
}

#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    /// Link indices (0 is the base).
    pub parent: usize,
    pub child: usize,
    pub axis: [f64; 3],
    pub xyz: [f64; 3],
    /// `continuous` (no range) instead of `revolute` (±[`LIMIT`]).
    pub continuous: bool,
    pub spring: Option<Spring>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Open,
    Endless,
    /// Anchored at both ends: its first pulley is fixed to the first
    /// joint's parent link.
    Passive,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    Force,
    Position,
}

#[derive(Clone, Copy, Debug)]
pub struct Wrap {
    pub joint: usize,
    pub radius: f64,
    pub sense: i8,
}

#[derive(Clone, Debug)]
pub struct Tendon {
    pub name: String,
    pub kind: Kind,
    pub wraps: Vec<Wrap>,
    /// N/m; None: inextensible.
    pub stiffness: Option<f64>,
    pub control: Control,
    pub reduction: f64,
}

#[derive(Clone, Debug)]
pub enum Element {
    Tendon(Tendon),
    Drive { name: String, joint: usize },
}

/// One input of the mechanism: an actuated tendon or a drive, in document
/// order (the spec's rows of A_rot).
#[derive(Clone, Debug)]
pub struct InputInfo {
    /// The actuator's name (MJCF actuator name).
    pub actuator: String,
    /// The tendon's name (MJCF fixed tendon), None for a drive.
    pub tendon: Option<String>,
    pub open: bool,
    pub position: bool,
    pub stiffness: Option<f64>,
    /// Motor gear (reduction / R_first; 1 for drives and position actuators).
    pub gear: f64,
    /// Row over θ.
    pub row: Vec<f64>,
}

#[derive(Clone, Debug)]
pub struct Mech {
    pub name: String,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    pub elements: Vec<Element>,
}

impl Mech {
    /// The mechanism of `seed`.
    pub fn generate(seed: u64) -> Mech {
        let mut r = Rng::new(seed);
        let n = 1 + r.below(6);
        let serial = r.chance(0.5);
        let mut m = Mech {
            name: format!("gen{seed}"),
            links: vec![link(&mut r, "base")],
            joints: Vec::new(),
            elements: Vec::new(),
        };
        for j in 0..n {
            let parent = if serial { j } else { r.below(j + 1) };
            m.links.push(link(&mut r, &format!("l{}", j + 1)));
            m.joints.push(joint(&mut r, j, parent));
        }
        let tendons = 1 + r.below(n + 1);
        for t in 0..tendons {
            let tendon = m.tendon(&mut r, t);
            m.elements.push(Element::Tendon(tendon));
        }
        if r.chance(0.3) {
            let j = r.below(n);
            let at = r.below(m.elements.len() + 1);
            m.elements.insert(
                at,
                Element::Drive {
                    name: format!("d{}", j + 1),
                    joint: j,
                },
            );
        }
        let cols = m.columns();
        for j in 0..n {
            if cols.contains(&j) && r.chance(0.7) {
                let stiffness = r.round(0.01, 0.3);
                let rest = if r.chance(0.7) {
                    r.round(0.02, 0.3) * if r.chance(0.5) { 1.0 } else { -1.0 }
                } else {
                    0.0
                };
                m.joints[j].spring = Some(Spring { stiffness, rest });
            }
        }
        m
    }

    /// A tendon from a random joint along random consecutive axes.
    fn tendon(&self, r: &mut Rng, t: usize) -> Tendon {
        let mut path = vec![r.below(self.joints.len())];
        while let Some(&last) = path.last() {
            let child = self.joints[last].child;
            let next: Vec<usize> = (0..self.joints.len())
                .filter(|&k| self.joints[k].parent == child)
                .collect();
            if next.is_empty() || !r.chance(0.6) {
                break;
            }
            path.push(next[r.below(next.len())]);
        }
        let wraps = path
            .iter()
            .map(|&joint| Wrap {
                joint,
                radius: r.round(0.005, 0.02),
                sense: if r.chance(0.5) { 1 } else { -1 },
            })
            .collect::<Vec<_>>();
        let kind = match r.below(20) {
            0..=11 => Kind::Open,
            12..=16 => Kind::Endless,
            _ if wraps.len() >= 2 => Kind::Passive,
            _ => Kind::Open,
        };
        let elastic = kind != Kind::Passive && r.chance(0.45);
        let stiffness = elastic.then(|| r.round(200.0, 5000.0));
        let control = if elastic && r.chance(0.75) {
            Control::Position
        } else {
            Control::Force
        };
        let reduction = if r.chance(0.3) {
            r.round(0.5, 4.0)
        } else {
            1.0
        };
        Tendon {
            name: format!("t{}", t + 1),
            kind,
            wraps,
            stiffness,
            control,
            reduction,
        }
    }

    /// The θ joints: reached by a wrap or a drive, in joint order.
    pub fn columns(&self) -> Vec<usize> {
        let mut used = vec![false; self.joints.len()];
        for e in &self.elements {
            match e {
                Element::Tendon(t) => t.wraps.iter().for_each(|w| used[w.joint] = true),
                Element::Drive { joint, .. } => used[*joint] = true,
            }
        }
        (0..self.joints.len()).filter(|&j| used[j]).collect()
    }

    /// The θ joints' names.
    pub fn column_names(&self) -> Vec<String> {
        self.columns()
            .iter()
            .map(|&j| self.joints[j].name.clone())
            .collect()
    }

    /// A tendon's closed-form row over θ: σ_k R_k on each axis passed.
    fn row(&self, t: &Tendon) -> Vec<f64> {
        let cols = self.columns();
        let mut row = vec![0.0; cols.len()];
        for w in &t.wraps {
            if let Some(c) = cols.iter().position(|&j| j == w.joint) {
                row[c] += f64::from(w.sense) * w.radius;
            }
        }
        row
    }

    /// The inputs (actuated tendons and drives) in document order.
    pub fn inputs(&self) -> Vec<InputInfo> {
        let cols = self.columns();
        let mut out = Vec::new();
        for e in &self.elements {
            match e {
                Element::Tendon(t) if t.kind != Kind::Passive => {
                    let position = t.control == Control::Position;
                    out.push(InputInfo {
                        actuator: format!("a_{}", t.name),
                        tendon: Some(t.name.clone()),
                        open: t.kind == Kind::Open,
                        position,
                        stiffness: t.stiffness,
                        gear: if position {
                            1.0
                        } else {
                            t.reduction / t.wraps[0].radius
                        },
                        row: self.row(t),
                    });
                }
                Element::Tendon(_) => {}
                Element::Drive { name, joint } => out.push(InputInfo {
                    actuator: name.clone(),
                    tendon: None,
                    open: false,
                    position: false,
                    stiffness: None,
                    gear: 1.0,
                    row: cols
                        .iter()
                        .map(|&j| f64::from(u8::from(j == *joint)))
                        .collect(),
                }),
            }
        }
        out
    }

    /// A: one row per actuated tendon (drives are not rows), over θ.
    pub fn a(&self) -> DMatrix<f64> {
        let rows: Vec<Vec<f64>> = self
            .inputs()
            .into_iter()
            .filter(|i| i.tendon.is_some())
            .map(|i| i.row)
            .collect();
        matrix(&rows, self.columns().len())
    }

    /// C: one row per passive tendon, over θ (not reduced).
    pub fn c(&self) -> DMatrix<f64> {
        let rows: Vec<Vec<f64>> = self
            .elements
            .iter()
            .filter_map(|e| match e {
                Element::Tendon(t) if t.kind == Kind::Passive => Some(self.row(t)),
                _ => None,
            })
            .collect();
        matrix(&rows, self.columns().len())
    }

    /// Spring stiffness and rest over θ.
    pub fn springs(&self) -> (Vec<f64>, Vec<f64>) {
        self.columns()
            .iter()
            .map(|&j| {
                self.joints[j]
                    .spring
                    .map_or((0.0, 0.0), |s| (s.stiffness, s.rest))
            })
            .unzip()
    }

    /// The reference problem under `commands` (one per input).
    pub fn problem(&self, commands: &[Command]) -> Problem {
        let (k, rest) = self.springs();
        let mut p = Problem::new(&k, &rest);
        for row in self.c().row_iter() {
            p = p.constraint(row.clone_owned().as_slice());
        }
        for (info, cmd) in self.inputs().iter().zip(commands) {
            p = p.input(&info.row, info.open, *cmd);
        }
        p
    }

    /// Random commands, scaled down until the reference equilibrium stays
    /// within ±[`REACH`] rad; None when the mechanism has no unique
    /// equilibrium under them (not restrained).
    pub fn commands(&self, seed: u64) -> Option<Vec<Command>> {
        let mut r = Rng::new(seed ^ 0x5bd1_e995);
        let (_, rest) = self.springs();
        let mut cmds: Vec<Command> = self
            .inputs()
            .iter()
            .map(|i| command(&mut r, i, &rest))
            .collect();
        for _ in 0..30 {
            let eq = super::equilibrium::solve(&self.problem(&cmds)).ok()?;
            if eq.theta.amax() <= REACH {
                return Some(cmds);
            }
            cmds = cmds.iter().map(|c| halve(*c)).collect();
        }
        None
    }

    /// The MuJoCo control of each input for `commands`, by actuator name:
    /// a motor's torque F = f / gear, a drive's torque, a position
    /// actuator's commanded length (gear 1).
    pub fn controls(&self, commands: &[Command]) -> Vec<(String, f64)> {
        self.inputs()
            .iter()
            .zip(commands)
            .map(|(i, c)| {
                let v = match *c {
                    Command::Force(f) => f / i.gear,
                    Command::Elastic { s, .. } | Command::Length(s) => s,
                };
                (i.actuator.clone(), v)
            })
            .collect()
    }
}

/// Rows stacked into a matrix with `n` columns.
fn matrix(rows: &[Vec<f64>], n: usize) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(rows.len(), n);
    for (i, row) in rows.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            m[(i, j)] = *v;
        }
    }
    m
}

fn link(r: &mut Rng, name: &str) -> Link {
    let mass = r.round(0.02, 0.2);
    let base = r.round(2e-6, 5e-5);
    let inertia = [
        base,
        round4(r.range(1.0, 1.8) * base),
        round4(r.range(1.0, 1.8) * base),
    ];
    Link {
        name: name.to_string(),
        mass,
        inertia,
        com: [0.0, 0.0, r.round(0.005, 0.03)],
    }
}

fn joint(r: &mut Rng, j: usize, parent: usize) -> Joint {
    const AXES: [[f64; 3]; 6] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ];
    let axis = if r.chance(0.8) {
        AXES[r.below(6)]
    } else {
        let v = [r.round(0.1, 1.0), r.round(-1.0, -0.1), r.round(0.1, 1.0)];
        let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / norm)
    };
    Joint {
        name: format!("j{}", j + 1),
        parent,
        child: j + 1,
        axis,
        xyz: [r.round(0.005, 0.02), 0.0, r.round(0.02, 0.05)],
        continuous: r.chance(0.2),
        spring: None,
    }
}

/// A random command for input `i` (`rest`: the springs' rests over θ).
fn command(r: &mut Rng, i: &InputInfo, rest: &[f64]) -> Command {
    match (i.position, i.stiffness) {
        (true, Some(k)) => {
            // Around the length at the springs' rest, pretensioned by
            // −1 … 4 N (so some open ones go slack).
            let s0: f64 = i.row.iter().zip(rest).map(|(a, q)| a * q).sum();
            Command::Elastic {
                s: s0 + r.range(-1.0, 4.0) / k,
                stiffness: k,
            }
        }
        _ if i.tendon.is_none() => Command::Force(r.range(-0.05, 0.05)),
        _ if i.open => Command::Force(r.range(0.2, 5.0)),
        _ => Command::Force(r.range(-5.0, 5.0)),
    }
}

/// The command halved (a position command: toward the zero configuration).
fn halve(c: Command) -> Command {
    match c {
        Command::Force(f) => Command::Force(f / 2.0),
        Command::Elastic { s, stiffness } => Command::Elastic {
            s: s / 2.0,
            stiffness,
        },
        Command::Length(s) => Command::Length(s / 2.0),
    }
}
