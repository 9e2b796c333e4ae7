//! Version 1.1's part of the analysis document (spec §6): the springs over
//! θ, the restrained verdict, the motions the springs set, the maps G and
//! H, and the equilibrium under requested commands.

use super::values::{Matrix, Num, nums};
use crate::analysis::{Analysed, InputPhysics};
use crate::coupling::Coupling;
use crate::coupling::statics::{Command, EquilibriumFailure, Springs, equilibrium};
use serde::Serialize;

/// How a requested command holds its input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Held {
    /// `--tension NAME=N`: a force actuator's tension (a drive's torque).
    Tension,
    /// `--length NAME=M`: the drawn-out length (a drive's angle), through
    /// the tendon's stiffness when it has one.
    Length,
}

/// Commands to find the rest posture under: input row, how, value.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EquilibriumRequest {
    pub commands: Vec<(usize, Held, f64)>,
}

/// A spring of one joint of θ.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpringDoc {
    pub joint: String,
    pub rest: Num,
    pub stiffness: Num,
}

/// One input's command in the equilibrium.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CommandDoc {
    pub held: Held,
    /// Whether the tendon's stiffness is in series (a position command on
    /// an elastic tendon).
    pub elastic: bool,
    pub input: String,
    pub value: Num,
}

/// The rest posture under the requested commands, or why there is none.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquilibriumDoc {
    pub commands: Vec<CommandDoc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// s = M θ per input.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lengths: Option<Vec<Num>>,
    /// Per input: false when an open tendon is slack.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub taut: Option<Vec<bool>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tensions: Option<Vec<Num>>,
    /// θ, in `joints` order.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta: Option<Vec<Num>>,
}

/// What version 1.1 adds to the document.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticsDoc {
    /// Per joint of θ.
    pub springs: Vec<SpringDoc>,
    pub restrained: bool,
    /// When not restrained: a motion no input and no spring resists.
    pub unrestrained_direction: Option<Vec<Num>>,
    /// n − rank(M N).
    pub underactuation: usize,
    /// The motions the springs set, θ order.
    pub spring_motions: Vec<Vec<Num>>,
    /// G, θ × inputs.
    pub compliance: Option<Matrix>,
    /// H, θ × inputs.
    pub posture_map: Option<Matrix>,
}

impl StaticsDoc {
    /// The section of a 1.1 analysis; `None` for a version 1 file.
    pub fn of(an: &Analysed, joints: &[String]) -> Option<StaticsDoc> {
        let s = an.statics()?;
        let r = &s.restraint;
        Some(StaticsDoc {
            springs: joints
                .iter()
                .zip(s.springs.stiffness.iter().zip(&s.springs.rest))
                .map(|(j, (&k, &q))| SpringDoc {
                    joint: j.clone(),
                    rest: Num(q),
                    stiffness: Num(k),
                })
                .collect(),
            restrained: r.restrained,
            unrestrained_direction: (!r.restrained)
                .then(|| r.direction.as_deref().map(nums))
                .flatten(),
            underactuation: r.underactuation,
            spring_motions: r.spring_set.iter().map(|x| nums(x)).collect(),
            compliance: s.compliance.as_ref().map(Matrix::rows),
            posture_map: s.posture_map.as_ref().map(Matrix::rows),
        })
    }
}

/// The springs over θ of `an` (zero for a version 1 file).
fn springs_of(an: &Analysed, c: &Coupling) -> Springs {
    match an.statics() {
        Some(s) => s.springs.clone(),
        None => Springs {
            stiffness: vec![0.0; c.joints.len()],
            rest: vec![0.0; c.joints.len()],
        },
    }
}

/// A requested command as shown: how, elastic, value.
type Shown = (Held, bool, f64);

/// The command each input is held by: the requested one, else its
/// actuator's own at zero (a position actuator holds length 0, a force
/// actuator pulls with 0 N).
fn commands(
    req: &EquilibriumRequest,
    physics: &[InputPhysics],
    ni: usize,
) -> (Vec<Command>, Vec<Option<Shown>>) {
    let mut shown = vec![None; ni];
    let mut out: Vec<Command> = (0..ni)
        .map(|i| match physics.get(i) {
            Some(InputPhysics {
                stiffness: Some(k),
                position: true,
            }) => Command::Elastic {
                s: 0.0,
                stiffness: *k,
            },
            _ => Command::Force(0.0),
        })
        .collect();
    for &(i, held, v) in &req.commands {
        let k = physics.get(i).and_then(|p| p.stiffness);
        let (cmd, elastic) = match (held, k) {
            (Held::Tension, _) => (Command::Force(v), false),
            (Held::Length, Some(k)) => (Command::Elastic { s: v, stiffness: k }, true),
            (Held::Length, None) => (Command::Length(v), false),
        };
        if let (Some(slot), Some(s)) = (out.get_mut(i), shown.get_mut(i)) {
            *slot = cmd;
            *s = Some((held, elastic, v));
        }
    }
    (out, shown)
}

/// The equilibrium of `c` under `req`; `names` are the inputs' names.
pub fn equilibrium_doc(
    an: &Analysed,
    c: &Coupling,
    req: &EquilibriumRequest,
    names: &[String],
) -> EquilibriumDoc {
    let ni = c.inputs.len();
    let physics = an.statics().map_or(&[][..], |s| s.inputs.as_slice());
    let (cmds, shown) = commands(req, physics, ni);
    let commands = shown
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            s.map(|(held, elastic, v)| CommandDoc {
                held,
                elastic,
                input: names.get(i).cloned().unwrap_or_default(),
                value: Num(v),
            })
        })
        .collect();
    let mut out = EquilibriumDoc {
        commands,
        error: None,
        lengths: None,
        taut: None,
        tensions: None,
        theta: None,
    };
    match equilibrium(c, &springs_of(an, c), &cmds) {
        Ok(eq) => {
            out.theta = Some(nums(&eq.theta));
            out.tensions = Some(nums(&eq.tension));
            out.lengths = Some(nums(&eq.length));
            out.taut = Some(eq.taut);
        }
        Err(e) => out.error = Some(failure(&e, names)),
    }
    out
}

fn failure(e: &EquilibriumFailure, names: &[String]) -> String {
    match e {
        EquilibriumFailure::WrongLength { expected, got } => {
            format!("{got} values for {expected}")
        }
        EquilibriumFailure::NotFinite => "a command or spring is not a finite number".into(),
        EquilibriumFailure::Unresisted => {
            "no rest posture: a motion is resisted by no spring, elastic tendon or held length (or held lengths conflict)".into()
        }
        EquilibriumFailure::NotUnique { inputs } => {
            let n: Vec<&str> = inputs
                .iter()
                .filter_map(|&i| names.get(i).map(String::as_str))
                .collect();
            format!(
                "the rest posture is not unique: {} carry no tension and, slack, leave a joint free",
                n.join(", ")
            )
        }
    }
}
