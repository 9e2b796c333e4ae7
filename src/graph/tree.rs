//! The open-loop link tree: parent joint and depth of every link.
#![allow(
    clippy::indexing_slicing,
    reason = "the graph's own vectors are sized from the mechanism, whose indices graph::validate checked before MechanismGraph::build runs (analyze calls them in that order)"
)]

use super::mechanism::Mechanism;
use super::problem::Problem;

/// Parent joint and depth of each link of a valid tree.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkTree {
    /// Root link index.
    pub root: usize,
    /// For each link, the joint whose child it is (`None` for the root).
    pub parent_joint: Vec<Option<usize>>,
    /// Distance of each link from the root, in joints.
    pub depth: Vec<usize>,
}

impl LinkTree {
    /// Builds the tree, or returns every structural problem (§4 ii). Assumes the
    /// joints' link indices are in range (out-of-range ones are skipped).
    pub fn build(m: &Mechanism) -> Result<LinkTree, Vec<Problem>> {
        let n = m.links.len();
        let mut problems = Vec::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; n];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (j, joint) in m.joints.iter().enumerate() {
            if joint.parent >= n || joint.child >= n {
                continue;
            }
            if joint.parent == joint.child {
                problems.push(Problem::JointSelfLoop { joint: j });
                continue;
            }
            match parent_joint[joint.child] {
                Some(first) => problems.push(Problem::LinkHasTwoParents {
                    link: joint.child,
                    first,
                    second: j,
                }),
                None => {
                    parent_joint[joint.child] = Some(j);
                    children[joint.parent].push(joint.child);
                }
            }
        }
        let roots: Vec<usize> = (0..n).filter(|&l| parent_joint[l].is_none()).collect();
        let root = match roots.as_slice() {
            [] if n == 0 => 0,
            [] => {
                problems.push(Problem::NoRoot);
                return Err(problems);
            }
            [r] => *r,
            _ => {
                problems.push(Problem::SeveralRoots {
                    roots: roots.clone(),
                });
                roots[0]
            }
        };
        let depth = depths(n, &roots, &children);
        let unreachable: Vec<usize> = (0..n).filter(|&l| depth[l] == usize::MAX).collect();
        if !unreachable.is_empty() {
            problems.push(Problem::Unreachable { links: unreachable });
        }
        if problems.is_empty() {
            Ok(LinkTree {
                root,
                parent_joint,
                depth,
            })
        } else {
            Err(problems)
        }
    }
}

fn depths(n: usize, roots: &[usize], children: &[Vec<usize>]) -> Vec<usize> {
    let mut depth = vec![usize::MAX; n];
    let mut stack: Vec<usize> = roots.to_vec();
    for &r in roots {
        depth[r] = 0;
    }
    while let Some(l) = stack.pop() {
        for &c in &children[l] {
            if depth[c] == usize::MAX {
                depth[c] = depth[l] + 1;
                stack.push(c);
            }
        }
    }
    depth
}
