//! The analysis input: an open-loop tree of links and joints, pulleys on its
//! axes, and the tendons and drives that act on it. Everything is referenced by
//! plain indices; [`crate::graph::validate`] checks them before any use.

/// A mechanism to analyse, independent of any file format.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mechanism {
    /// Links of the equivalent open-loop tree (pulley links excluded).
    pub links: Vec<String>,
    /// Every moving joint of the robot, in document order.
    pub joints: Vec<ChainJoint>,
    /// Pulleys, each turning about one joint axis.
    pub pulleys: Vec<PulleySpec>,
    /// Tendons and drives, in document order.
    pub elements: Vec<Element>,
}

/// A joint of the open-loop tree: `child` turns relative to `parent`.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainJoint {
    /// Joint name (for messages only).
    pub name: String,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// True for revolute and continuous joints (turning pairs).
    pub revolute: bool,
}

/// A pulley turning about a joint axis, either an idler or fixed to a link.
#[derive(Debug, Clone, PartialEq)]
pub struct PulleySpec {
    /// Pulley name (for messages only); inline up to 22 bytes, as the
    /// reader's (500,000 pulleys in a 1000-joint chain).
    pub name: crate::model::Name,
    /// Index of the joint whose axis the pulley turns about.
    pub joint: usize,
    /// Pitch radius in metres (finite, > 0).
    pub radius: f64,
    /// Link the pulley is rigidly fixed to (the joint's parent or child);
    /// `None` for an idler free to turn about the axis.
    pub fixed_to: Option<usize>,
}

/// A tendon or a direct joint drive.
#[derive(Debug, Clone, PartialEq)]
pub enum Element {
    /// A tendon routed over pulleys.
    Tendon(TendonSpec),
    /// A joint driven directly by its own actuator (a unit input row).
    Drive {
        /// Actuator name.
        name: String,
        /// Index of the driven joint.
        joint: usize,
    },
}

/// Open-ended (pull only) or endless (both ways) tendon.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TendonKind {
    /// Pulled at its first end by a linear actuator or drum; tensions ≥ 0.
    Open,
    /// A closed loop driven by a rotary actuator at its first pulley.
    Endless,
}

/// One tendon: its route from the proximal pulley to the distal one.
#[derive(Debug, Clone, PartialEq)]
pub struct TendonSpec {
    /// Tendon name.
    pub name: String,
    /// Open or endless.
    pub kind: TendonKind,
    /// Wraps from proximal to distal, one per axis passed.
    pub wraps: Vec<Wrap>,
    /// The actuator pulling it, if any.
    pub actuator: Option<ActuatorSpec>,
}

/// The tendon passes over `pulley`, turning it in direction `sense` (±1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrap {
    /// Pulley index.
    pub pulley: usize,
    /// +1 or -1, right-hand rule about the pulley's joint axis.
    pub sense: i8,
}

/// The actuator at a tendon's first end.
#[derive(Debug, Clone, PartialEq)]
pub struct ActuatorSpec {
    /// Actuator name.
    pub name: String,
    /// Motor turns per turn of the first pulley (> 0).
    pub reduction: f64,
    /// Maximum tension, newtons (open tendons).
    pub max_tension: Option<f64>,
    /// Maximum torque at the first pulley, N·m (endless tendons).
    pub max_torque: Option<f64>,
}

impl Mechanism {
    /// Adds a link and returns its index.
    pub fn add_link(&mut self, name: &str) -> usize {
        self.links.push(name.to_owned());
        self.links.len() - 1
    }

    /// Adds a revolute joint `parent → child` and returns its index.
    pub fn add_joint(&mut self, name: &str, parent: usize, child: usize) -> usize {
        self.joints.push(ChainJoint {
            name: name.to_owned(),
            parent,
            child,
            revolute: true,
        });
        self.joints.len() - 1
    }

    /// Adds a pulley and returns its index.
    pub fn add_pulley(
        &mut self,
        name: &str,
        joint: usize,
        radius: f64,
        fixed_to: Option<usize>,
    ) -> usize {
        self.pulleys.push(PulleySpec {
            name: name.into(),
            joint,
            radius,
            fixed_to,
        });
        self.pulleys.len() - 1
    }

    /// Adds a tendon (without actuator) over `(pulley, sense)` wraps; returns its element index.
    pub fn add_tendon(&mut self, name: &str, kind: TendonKind, wraps: &[(usize, i8)]) -> usize {
        let wraps = wraps
            .iter()
            .map(|&(pulley, sense)| Wrap { pulley, sense })
            .collect();
        let spec = TendonSpec {
            name: name.to_owned(),
            kind,
            wraps,
            actuator: None,
        };
        self.elements.push(Element::Tendon(spec));
        self.elements.len() - 1
    }

    /// Adds a direct drive on `joint`; returns its element index.
    pub fn add_drive(&mut self, name: &str, joint: usize) -> usize {
        self.elements.push(Element::Drive {
            name: name.to_owned(),
            joint,
        });
        self.elements.len() - 1
    }

    /// The pulley, if the index is valid.
    pub fn pulley(&self, index: usize) -> Option<&PulleySpec> {
        self.pulleys.get(index)
    }

    /// The joint, if the index is valid.
    pub fn joint(&self, index: usize) -> Option<&ChainJoint> {
        self.joints.get(index)
    }

    /// The tendon at element `index`, if it is one.
    pub fn tendon(&self, index: usize) -> Option<&TendonSpec> {
        match self.elements.get(index) {
            Some(Element::Tendon(t)) => Some(t),
            _ => None,
        }
    }

    /// True when `tendon` has two or more wraps and its first pulley is fixed to a link:
    /// anchored at both ends, it is a constraint, not an input.
    pub fn is_passive(&self, tendon: &TendonSpec) -> bool {
        let first = tendon.wraps.first().and_then(|w| self.pulley(w.pulley));
        tendon.wraps.len() >= 2 && first.is_some_and(|p| p.fixed_to.is_some())
    }
}
