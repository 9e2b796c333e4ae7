//! Tree structure of a [`KinTree`]: parents, children, roots, order, paths.
//!
//! Everything here is iterative (no recursion), so arbitrarily deep chains
//! are fine.
#![allow(
    clippy::indexing_slicing,
    reason = "Topology::new checks every stored index against links()/joints() (the invariant on the struct); public queries check their arguments"
)]

use super::{KinError, KinTree};

/// The validated structure of a [`KinTree`].
///
/// Invariant (established by [`Topology::new`]): every stored link index is
/// `< links()` and every stored joint index `< joints()`, so internal
/// indexing cannot go out of bounds; public queries check their arguments.
#[derive(Debug, Clone, PartialEq)]
pub struct Topology {
    parent_joint: Vec<Option<usize>>,
    children: Vec<Vec<usize>>,
    roots: Vec<usize>,
    link_order: Vec<usize>,
    joint_order: Vec<usize>,
    depth: Vec<usize>,
    joint_parent: Vec<usize>,
    joint_child: Vec<usize>,
}

/// The joints between two links: climb `up` from the first link to the
/// common ancestor, then go `down` to the second link.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkPath {
    /// Joints traversed child → parent, nearest the start link first.
    pub up: Vec<usize>,
    /// The lowest common ancestor link.
    pub ancestor: usize,
    /// Joints traversed parent → child, nearest the ancestor first.
    pub down: Vec<usize>,
}

impl Topology {
    /// Checks link indices, single parents and acyclicity.
    pub fn new(tree: &KinTree) -> Result<Topology, KinError> {
        let n = tree.links;
        let mut parent_joint: Vec<Option<usize>> = vec![None; n];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (j, joint) in tree.joints.iter().enumerate() {
            for link in [joint.parent, joint.child] {
                if link >= n {
                    return Err(KinError::LinkOutOfRange {
                        joint: j,
                        link,
                        links: n,
                    });
                }
            }
            if joint.parent == joint.child {
                return Err(KinError::SelfLoop { joint: j });
            }
            let slot = &mut parent_joint[joint.child];
            if let Some(first) = *slot {
                return Err(KinError::MultipleParents {
                    link: joint.child,
                    first,
                    second: j,
                });
            }
            *slot = Some(j);
            children[joint.parent].push(j);
        }
        let roots: Vec<usize> = (0..n).filter(|&l| parent_joint[l].is_none()).collect();
        let mut topo = Topology {
            parent_joint,
            children,
            roots,
            link_order: Vec::with_capacity(n),
            joint_order: Vec::with_capacity(tree.joints.len()),
            depth: vec![0; n],
            joint_parent: tree.joints.iter().map(|j| j.parent).collect(),
            joint_child: tree.joints.iter().map(|j| j.child).collect(),
        };
        topo.order_depth_first()?;
        Ok(topo)
    }

    /// Fills `link_order`, `joint_order` and `depth` by an explicit-stack
    /// depth-first walk; links not reached lie on a cycle.
    fn order_depth_first(&mut self) -> Result<(), KinError> {
        let mut visited = vec![false; self.links()];
        let mut stack: Vec<usize> = self.roots.iter().rev().copied().collect();
        while let Some(link) = stack.pop() {
            visited[link] = true;
            self.link_order.push(link);
            if let Some(j) = self.parent_joint[link] {
                self.joint_order.push(j);
            }
            for &j in self.children[link].iter().rev() {
                let child = self.joint_child[j];
                self.depth[child] = self.depth[link] + 1;
                stack.push(child);
            }
        }
        match visited.iter().position(|v| !v) {
            Some(link) => Err(KinError::Cycle { link }),
            None => Ok(()),
        }
    }

    /// Number of joints.
    pub fn joints(&self) -> usize {
        self.joint_parent.len()
    }

    /// Parent and child link of `joint`.
    pub fn joint_links(&self, joint: usize) -> Result<(usize, usize), KinError> {
        match (self.joint_parent.get(joint), self.joint_child.get(joint)) {
            (Some(&p), Some(&c)) => Ok((p, c)),
            _ => Err(KinError::NoSuchJoint {
                joint,
                joints: self.joints(),
            }),
        }
    }

    /// Number of links.
    pub fn links(&self) -> usize {
        self.parent_joint.len()
    }

    /// Links without a parent joint, in increasing index order.
    pub fn roots(&self) -> &[usize] {
        &self.roots
    }

    /// The parent joint of every link (`None` for roots).
    pub fn parent_joints(&self) -> &[Option<usize>] {
        &self.parent_joint
    }

    /// The parent joint of `link`, `Ok(None)` for a root.
    pub fn parent_joint(&self, link: usize) -> Result<Option<usize>, KinError> {
        self.check_link(link)?;
        Ok(self.parent_joint[link])
    }

    /// The joints whose parent is `link`, in declaration order.
    pub fn child_joints(&self, link: usize) -> Result<&[usize], KinError> {
        self.check_link(link)?;
        Ok(&self.children[link])
    }

    /// Links in depth-first pre-order: every link after its parent.
    pub fn link_order(&self) -> &[usize] {
        &self.link_order
    }

    /// Joints in depth-first order: every joint after the parent joint of
    /// its parent link.
    pub fn joint_order(&self) -> &[usize] {
        &self.joint_order
    }

    /// Number of joints between `link` and its root.
    pub fn depth(&self, link: usize) -> Result<usize, KinError> {
        self.check_link(link)?;
        Ok(self.depth[link])
    }

    /// Links with no child joint, in depth-first order.
    pub fn leaves(&self) -> Vec<usize> {
        self.link_order
            .iter()
            .copied()
            .filter(|&l| self.children[l].is_empty())
            .collect()
    }

    /// The root of the tree containing `link`.
    pub fn root_of(&self, link: usize) -> Result<usize, KinError> {
        self.check_link(link)?;
        let mut l = link;
        while let Some(j) = self.parent_joint[l] {
            l = self.joint_parent[j];
        }
        Ok(l)
    }

    /// Joints from the root down to `link`, root-most first.
    pub fn chain_to(&self, link: usize) -> Result<Vec<usize>, KinError> {
        self.check_link(link)?;
        let mut chain = Vec::with_capacity(self.depth[link]);
        let mut l = link;
        while let Some(j) = self.parent_joint[l] {
            chain.push(j);
            l = self.joint_parent[j];
        }
        chain.reverse();
        Ok(chain)
    }

    /// The joints between links `from` and `to`.
    pub fn path(&self, from: usize, to: usize) -> Result<LinkPath, KinError> {
        self.check_link(from)?;
        self.check_link(to)?;
        let (mut a, mut b) = (from, to);
        let (mut up, mut down) = (Vec::new(), Vec::new());
        while self.depth[a] > self.depth[b] {
            a = self.step_up(a, &mut up);
        }
        while self.depth[b] > self.depth[a] {
            b = self.step_up(b, &mut down);
        }
        while a != b {
            if self.parent_joint[a].is_none() {
                return Err(KinError::NoPath { from, to });
            }
            a = self.step_up(a, &mut up);
            b = self.step_up(b, &mut down);
        }
        down.reverse();
        Ok(LinkPath {
            up,
            ancestor: a,
            down,
        })
    }

    /// Moves from `link` to its parent, recording the joint; a root stays.
    fn step_up(&self, link: usize, out: &mut Vec<usize>) -> usize {
        match self.parent_joint[link] {
            Some(j) => {
                out.push(j);
                self.joint_parent[j]
            }
            None => link,
        }
    }

    fn check_link(&self, link: usize) -> Result<(), KinError> {
        if link < self.links() {
            Ok(())
        } else {
            Err(KinError::NoSuchLink {
                link,
                links: self.links(),
            })
        }
    }
}
