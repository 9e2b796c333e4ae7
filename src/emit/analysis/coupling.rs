//! The coupling part of the analysis document: matrices, factorisations,
//! verdicts and the tension solution, with joint and input names.

use super::values::{Matrix, Num, nums};
use crate::analysis::Names;
use crate::coupling::linalg::Inverse;
use crate::coupling::{Coupling, Factorization, InputKind, NotFactorable, TensionFailure};
use serde::Serialize;

/// Joint torques to distribute over the tendons.
#[derive(Debug, Clone, Default)]
pub struct TensionRequest {
    /// τ in θ order (N·m).
    pub torque: Vec<f64>,
    /// Smallest tension on open tendons (N).
    pub min_tension: f64,
}

/// An input: a row of A_rot and M.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputDoc {
    pub kind: Kind,
    pub name: String,
}

/// Open, endless or drive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    Open,
    Endless,
    Drive,
}

impl Kind {
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Open => "open",
            Kind::Endless => "endless",
            Kind::Drive => "drive",
        }
    }
}

impl From<InputKind> for Kind {
    fn from(k: InputKind) -> Kind {
        match k {
            InputKind::Open => Kind::Open,
            InputKind::Endless => Kind::Endless,
            InputKind::Drive => Kind::Drive,
        }
    }
}

/// The degrees of freedom, counted two ways.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DofCount {
    pub pair_rank: usize,
    #[serde(rename = "paper_F")]
    pub paper_f: i64,
    pub turning_pairs: usize,
}

/// The controllability verdict's sizes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ControllabilityDoc {
    pub motions: usize,
    pub rank: usize,
}

/// The inverse or pseudo-inverse of A_rot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InverseDoc {
    pub kind: InverseKind,
    pub matrix: Matrix,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InverseKind {
    Inverse,
    PseudoInverse,
}

/// `A = B R`, or why not.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum FactorDoc {
    Factors {
        #[serde(rename = "B")]
        b: Matrix,
        #[serde(rename = "R")]
        r: Vec<Num>,
    },
    Not {
        reason: String,
    },
}

/// The n + 1 rule of mechanisms driven only by open tendons.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OpenRuleDoc {
    pub joints: usize,
    pub open_tendons: usize,
    pub satisfied: bool,
}

/// The certificate of the verdict.
#[derive(Debug, Clone, PartialEq)]
pub enum Certificate {
    /// Controllable: tensions that load no joint.
    Tensions(Vec<Num>),
    /// Not: a motion no input resists.
    Direction(Vec<Num>),
    None,
}

/// Tensions for requested torques, or why there are none.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TensionSolution {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub direction: Option<Vec<Num>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    pub min_tension: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tensions: Option<Vec<Num>>,
    pub torque: Vec<Num>,
}

/// Everything the document says about the coupling.
#[derive(Debug, Clone, PartialEq)]
pub struct CouplingDoc {
    /// θ columns.
    pub joints: Vec<String>,
    /// Rows of A_rot and M.
    pub tendons: Vec<InputDoc>,
    /// Rows of A (actuated tendons).
    pub a_rows: Vec<String>,
    pub a: Matrix,
    pub a_rot: Matrix,
    pub m: Matrix,
    pub constraints: Matrix,
    /// A basis of null(C), by columns; `None`: every motion.
    pub allowed_motions: Option<Matrix>,
    pub dof: i64,
    pub dof_count: DofCount,
    pub rank: usize,
    pub controllable: bool,
    pub controllability: ControllabilityDoc,
    pub inverse: Option<InverseDoc>,
    /// A basis of null(Mᵀ), by columns.
    pub tension_null_space: Matrix,
    pub factorization: FactorDoc,
    pub factorization_rot: FactorDoc,
    pub open_tendon_rule: Option<OpenRuleDoc>,
    pub certificate: Certificate,
    pub tension_solution: Option<TensionSolution>,
    /// Version 1.1: springs, restrained, G and H (`None` for version 1).
    pub statics: Option<super::statics::StaticsDoc>,
    /// The rest posture under `--tension`/`--length`, when asked.
    pub equilibrium: Option<super::statics::EquilibriumDoc>,
}

/// The name of mechanism element `e` (a tendon or a drive).
pub(super) fn element_name(n: &Names<'_>, e: usize) -> String {
    match n.built.mech.elements.get(e) {
        Some(crate::graph::Element::Tendon(t)) => t.name.clone(),
        Some(crate::graph::Element::Drive { name, .. }) => name.clone(),
        None => String::new(),
    }
}

impl CouplingDoc {
    /// The section of `c`, names from `n`; tensions for `req` when asked.
    pub fn of(n: &Names<'_>, c: &Coupling, req: Option<&TensionRequest>) -> CouplingDoc {
        let mech = &n.built.mech;
        let joints: Vec<String> = c
            .joints
            .iter()
            .map(|&j| mech.joints.get(j).map_or(String::new(), |x| x.name.clone()))
            .collect();
        let ctl = &c.controllability;
        CouplingDoc {
            tendons: c
                .inputs
                .iter()
                .map(|i| InputDoc {
                    kind: i.kind.into(),
                    name: element_name(n, i.element),
                })
                .collect(),
            a_rows: c.tendon_rows.iter().map(|&e| element_name(n, e)).collect(),
            a: Matrix::rows(&c.a),
            a_rot: Matrix::rows(&c.a_rot),
            m: Matrix::rows(&c.m),
            constraints: Matrix::rows(&c.constraints),
            allowed_motions: c.motions.as_ref().map(Matrix::columns),
            dof: c.dof.dof,
            dof_count: DofCount {
                pair_rank: c.dof.pair_rank,
                paper_f: c.dof.paper_dof,
                turning_pairs: c.dof.turning_pairs,
            },
            rank: c.rank_a_rot,
            controllable: ctl.controllable,
            controllability: ControllabilityDoc {
                motions: ctl.motions,
                rank: ctl.rank,
            },
            inverse: c.inverse.as_ref().map(inverse),
            tension_null_space: Matrix::columns(&c.tension_null_space),
            factorization: factor(&c.factor, &joints, n, c),
            factorization_rot: factor(&c.factor_rot, &joints, n, c),
            open_tendon_rule: c.open_rule.map(|r| OpenRuleDoc {
                joints: r.joints,
                open_tendons: r.tendons,
                satisfied: r.satisfied,
            }),
            certificate: certificate(c),
            tension_solution: req.map(|r| tension(c, r)),
            statics: None,
            equilibrium: None,
            joints,
        }
    }
}

fn certificate(c: &Coupling) -> Certificate {
    let ctl = &c.controllability;
    match (&ctl.tensions, &ctl.direction) {
        (Some(t), _) if ctl.controllable => Certificate::Tensions(nums(t)),
        (_, Some(x)) => Certificate::Direction(nums(x)),
        _ => Certificate::None,
    }
}

fn inverse(i: &Inverse) -> InverseDoc {
    let kind = match i {
        Inverse::Exact(_) => InverseKind::Inverse,
        Inverse::Pseudo(_) => InverseKind::PseudoInverse,
    };
    InverseDoc {
        kind,
        matrix: Matrix::rows(i.matrix()),
    }
}

fn factor(
    f: &Result<Factorization, NotFactorable>,
    joints: &[String],
    n: &Names<'_>,
    c: &Coupling,
) -> FactorDoc {
    match f {
        Ok(f) => FactorDoc::Factors {
            b: Matrix::rows(&f.b),
            r: nums(&f.r),
        },
        Err(e) => FactorDoc::Not {
            reason: not_factorable(e, joints, n, c),
        },
    }
}

/// Why a matrix does not factor, by names.
fn not_factorable(e: &NotFactorable, joints: &[String], n: &Names<'_>, c: &Coupling) -> String {
    let col = |k: usize| joints.get(k).cloned().unwrap_or_default();
    match e {
        NotFactorable::RadiiDiffer {
            column,
            pulleys,
            radii,
        } => {
            let p = |k: usize| {
                n.built
                    .mech
                    .pulleys
                    .get(k)
                    .map_or(String::new(), |p| p.name.as_str().to_owned())
            };
            format!(
                "pulleys `{}` ({}) and `{}` ({}) on joint `{}` differ in radius",
                p(pulleys[0]),
                radii[0],
                p(pulleys[1]),
                radii[1],
                col(*column)
            )
        }
        NotFactorable::EntryNotUnit { row, column, value } => {
            let r = c
                .tendon_rows
                .get(*row)
                .map_or(String::new(), |&e| element_name(n, e));
            format!(
                "entry ({r}, {}) = {value} is not ±R of its column",
                col(*column)
            )
        }
        NotFactorable::MagnitudesDiffer {
            column,
            rows,
            values,
        } => {
            let r = |k: usize| {
                c.inputs
                    .get(k)
                    .map_or(String::new(), |i| element_name(n, i.element))
            };
            format!(
                "column `{}`: rows `{}` ({}) and `{}` ({}) differ in magnitude",
                col(*column),
                r(rows[0]),
                values[0],
                r(rows[1]),
                values[1]
            )
        }
    }
}

fn tension(c: &Coupling, req: &TensionRequest) -> TensionSolution {
    let mut out = TensionSolution {
        direction: None,
        error: None,
        min_tension: req.min_tension,
        tensions: None,
        torque: nums(&req.torque),
    };
    match c.distribute_tensions(&req.torque, req.min_tension) {
        Ok(f) => out.tensions = Some(nums(&f)),
        Err(TensionFailure::Infeasible { direction }) => {
            out.error = Some("no admissible tensions produce these torques".into());
            out.direction = Some(nums(&direction));
        }
        Err(TensionFailure::WrongLength { expected, got }) => {
            out.error = Some(format!("{got} torques for {expected} joints"));
        }
        Err(TensionFailure::BadMinimum) => out.error = Some("bad torque or minimum tension".into()),
        Err(TensionFailure::Numerical) => out.error = Some("the LP gave up".into()),
    }
    out
}
