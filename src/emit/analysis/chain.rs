//! The equivalent open-loop chain of the analysis document: the modified-DH
//! tables of the robot with its pulley links removed.

use super::values::Num;
use crate::analysis::{Analysed, kin::robot_kin};
use crate::model::{Handle, Robot};
use serde::Serialize;

/// The DH tables, or why they could not be made.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ChainDoc {
    Chains { chains: Vec<DhTable> },
    Error { error: String },
}

/// The table of the chain to one tip link.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DhTable {
    pub convention: &'static str,
    pub rows: Vec<DhRowDoc>,
    pub tip: String,
}

/// One joint's row: a_{i−1}, α_{i−1}, d_i, θ_i at q = 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DhRowDoc {
    pub a: Num,
    pub alpha: Num,
    pub d: Num,
    pub joint: Option<String>,
    pub theta: Num,
    #[serde(rename = "type")]
    pub kind: &'static str,
}

const CONVENTION: &str = "modified DH (Craig): a_{i-1}, alpha_{i-1}, d_i, theta_i at q = 0";

impl ChainDoc {
    /// The chain of `robot` without the pulley links `analysis` dropped.
    pub fn of(robot: &Robot, analysis: &Analysed) -> ChainDoc {
        let ch = &analysis.built().chain;
        let kin = match robot_kin(robot, &ch.dropped_links, &ch.dropped_joints) {
            Ok(k) => k,
            Err(e) => {
                return ChainDoc::Error {
                    error: e.to_string(),
                };
            }
        };
        let chains = match kin.dh() {
            Ok(c) => c,
            Err(e) => {
                return ChainDoc::Error {
                    error: e.to_string(),
                };
            }
        };
        let tables = chains.iter().filter(|c| !c.rows.is_empty()).map(|c| {
            let rows = c
                .rows
                .iter()
                .map(|r| DhRowDoc {
                    a: Num(r.a),
                    alpha: Num(r.alpha),
                    d: Num(r.d),
                    joint: kin
                        .robot_joint(r.joint)
                        .map(|j| robot.joint_name(Handle::new(j)).to_string()),
                    theta: Num(r.theta),
                    kind: if r.prismatic { "prismatic" } else { "revolute" },
                })
                .collect();
            DhTable {
                convention: CONVENTION,
                rows,
                tip: robot.link_name(Handle::new(c.tip)).to_string(),
            }
        });
        ChainDoc::Chains {
            chains: tables.collect(),
        }
    }
}
