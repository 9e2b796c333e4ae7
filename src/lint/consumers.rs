//! What the consumers of a robot description do with the input a rule
//! reports (issue 12 item 2): urdfdom (check_urdf, robot_state_publisher,
//! RViz), ros2_control (its component parser and transmission loaders),
//! MuJoCo (its own URDF importer, `xml_urdf.cc`) and Gazebo (sdformat's
//! URDF parser, which reads the file with urdfdom, and gz_ros2_control).
//! Sources: `/work/shared/reference/formats.md` §2-§4 and each rule's doc.
//!
//! `docs/rules.md` prints one line per consumer under every rule;
//! `tests/it/rules_doc.rs` fails when a rule has no entry here, when the
//! urdfdom line contradicts the rule's `check_urdf`, and
//! `tests/it/convert_effects.rs` loads every example with MuJoCo's own
//! importer to check the MuJoCo line's "refuses".

use crate::diag::Code;

/// One statement per consumer. A statement that begins with "refuses"
/// says the consumer does not load the file at all.
#[derive(Debug)]
pub struct Consumers {
    pub urdfdom: &'static str,
    pub ros2_control: &'static str,
    pub mujoco: &'static str,
    pub gazebo: &'static str,
}

/// What the consumers do with a file that triggers `code`'s rule.
pub fn of(code: Code) -> Option<&'static Consumers> {
    TABLE
        .iter()
        .find(|(c, _)| c.eq_ignore_ascii_case(code.as_str()))
        .map(|(_, k)| k)
}

/// Every code with an entry (for the tests).
pub fn codes() -> impl Iterator<Item = &'static str> {
    TABLE.iter().map(|(c, _)| *c)
}

const R2C_VIA_UD: &str = "refuses it: its component parser reads the description with urdfdom first (\"Failed to parse URDF file\")";
const GZ_VIA_UD: &str = "refuses it: sdformat reads URDF through urdfdom";
const UD_EXT: &str = "ignores it: unknown top-level elements (the tendon extension) are skipped";
const R2C_EXT: &str = "ignores it: it reads only `<ros2_control>` and the URDF joints";
const MJ_EXT: &str = "ignores it: the importer reads no extension element (only `<mujoco>`'s compiler, option and size)";
const GZ_EXT: &str = "ignores it: sdformat skips unknown elements";
const UD_TRANS: &str = "ignores it: urdfdom does not read transmissions or `<ros2_control>`";
const MJ_TRANS: &str =
    "ignores it: transmissions and `<ros2_control>` are not imported (no actuator is made)";
const GZ_TRANS: &str =
    "loads the model; gz_ros2_control uses ros2_control's parser, so it fails as ros2_control does";
const XA_ALL: &str = "never sees it: xacro runs before any consumer reads the URDF";

macro_rules! c {
    ($u:expr, $r:expr, $m:expr, $g:expr) => {
        Consumers {
            urdfdom: $u,
            ros2_control: $r,
            mujoco: $m,
            gazebo: $g,
        }
    };
}

static TABLE: &[(&str, Consumers)] = &[
    // R: transmissions.
    (
        "R001",
        c!(
            UD_TRANS,
            "does not read ROS 1 `<transmission>` (ROS 1's transmission loader refuses the joint)",
            MJ_TRANS,
            "gazebo_ros_control (ROS 1) refuses that transmission; gz_ros2_control ignores ROS 1 transmissions"
        ),
    ),
    (
        "R002",
        c!(
            UD_TRANS,
            "refuses the hardware: every transmission constructor throws \"Transmission reduction ratio(s) cannot be zero.\"; an unparsable number falls back to 1",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "R003",
        c!(
            UD_TRANS,
            "refuses the hardware: two transmissions cannot drive one actuator (the resource manager's interface names collide)",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "R004",
        c!(
            UD_TRANS,
            "loads it: it does not know the tendon extension's actuators, so the transmission drives another motor than the tendons say",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "R005",
        c!(
            UD_TRANS,
            "refuses the hardware: pluginlib finds no such transmission loader",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "R006",
        c!(
            UD_TRANS,
            "refuses the hardware: the loader takes actuators and joints by position and throws on the wrong count",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "R007",
        c!(
            UD_TRANS,
            "refuses the hardware: \"Transmission '…' declared joint '…' is not available in component\"",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "R008",
        c!(
            "accepts the file (mimic is read, `<ros2_control>` is not)",
            "refuses the hardware: a URDF mimic joint must have no command interfaces unless mimic=\"false\"",
            "loads it: the mimic becomes an equality, `<ros2_control>` is ignored",
            GZ_TRANS
        ),
    ),
    (
        "R009",
        c!(
            UD_TRANS,
            "loads it and drives the joints with the declared transmission, not the one the tendons give",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "S001",
        c!(
            "ignores it: XML comments are not read",
            "ignores it: XML comments are not read",
            "ignores it: XML comments are not read",
            "ignores it: XML comments are not read"
        ),
    ),
    // T: the tendon extension.
    ("T001", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T002", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T003", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T004", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T005", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T006", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T007", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T008", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T009", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T010", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T011", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T012", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T013", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T014", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    (
        "T015",
        c!(
            "refuses the file when the links do not form one tree (two roots, or none)",
            R2C_VIA_UD,
            "loads a forest as several bodies welded to the world; refuses a cycle",
            GZ_VIA_UD
        ),
    ),
    ("T016", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T017", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T018", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T019", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T020", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T021", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T022", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T023", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    ("T024", c!(UD_EXT, R2C_EXT, MJ_EXT, GZ_EXT)),
    // U: URDF.
    (
        "U001",
        c!(
            "refuses the file (\"Could not find the 'robot' element\")",
            R2C_VIA_UD,
            "refuses it: without a `<robot>` root the file is read as MJCF, and fails",
            GZ_VIA_UD
        ),
    ),
    (
        "U002",
        c!(
            "refuses the file (\"No name given for the robot.\")",
            R2C_VIA_UD,
            "loads it (the model has no name)",
            GZ_VIA_UD
        ),
    ),
    (
        "U003",
        c!(
            "refuses the file (\"Invalid 'version' specified\")",
            R2C_VIA_UD,
            "loads it: the version is not read",
            GZ_VIA_UD
        ),
    ),
    (
        "U004",
        c!(
            "refuses the file (\"link '…' is not unique.\")",
            R2C_VIA_UD,
            "refuses it: body names must be unique",
            GZ_VIA_UD
        ),
    ),
    (
        "U005",
        c!(
            "refuses the file (\"joint '…' is not unique.\")",
            R2C_VIA_UD,
            "refuses it: joint names must be unique",
            GZ_VIA_UD
        ),
    ),
    (
        "U006",
        c!(
            "refuses the file (\"material '…' is not unique.\")",
            R2C_VIA_UD,
            "loads it",
            GZ_VIA_UD
        ),
    ),
    (
        "U007",
        c!(
            "depends on the item: a missing joint `type` or link `name` is refused; a missing inertia entry drops that inertial with a message",
            "refuses it where urdfdom does (it parses the description with urdfdom first)",
            "refuses it where it needs the item (this example: \"required attribute missing: 'ixy'\")",
            "refuses it where urdfdom does"
        ),
    ),
    (
        "U008",
        c!(
            "refuses the file (\"Joint [...] has no known type\")",
            R2C_VIA_UD,
            "refuses it (unknown joint type)",
            GZ_VIA_UD
        ),
    ),
    (
        "U009",
        c!(
            "refuses the file (the parent or child link does not exist)",
            R2C_VIA_UD,
            "refuses it (the link does not exist)",
            GZ_VIA_UD
        ),
    ),
    (
        "U010",
        c!(
            "accepts the file: the later joint silently becomes the link's parent",
            "loads it as urdfdom reads it",
            "refuses it (\"URDF body has multiple parents\")",
            "loads it as urdfdom reads it, one joint dropped"
        ),
    ),
    (
        "U011",
        c!(
            "loops forever printing the tree, or \"No root link found\" for a cycle away from the root",
            "hangs or refuses it with urdfdom",
            "refuses it (a link of the loop has two parents)",
            "hangs or refuses it with urdfdom"
        ),
    ),
    (
        "U012",
        c!(
            "refuses the file (\"No root link found\")",
            R2C_VIA_UD,
            "refuses it",
            GZ_VIA_UD
        ),
    ),
    (
        "U013",
        c!(
            "refuses the file (\"Two root links found\")",
            R2C_VIA_UD,
            "loads every root as a body welded to the world",
            GZ_VIA_UD
        ),
    ),
    (
        "U014",
        c!(
            "refuses the file (\"No link elements found in urdf file\")",
            R2C_VIA_UD,
            "loads an empty model",
            GZ_VIA_UD
        ),
    ),
    (
        "U015",
        c!(
            "accepts the file: urdfdom does not check axes",
            "loads it: ros2_control does not use the axis",
            "refuses it (\"axis too small in joint\")",
            "loads it; the joint has no direction (the physics engine divides by its length)"
        ),
    ),
    (
        "U016",
        c!(
            "accepts the file and keeps the axis as written",
            "loads it: ros2_control does not use the axis",
            "loads it and normalises the axis",
            "loads it and normalises the axis"
        ),
    ),
    (
        "U017",
        c!(
            "refuses the file (\"… does not specify limits\", or no effort or velocity)",
            R2C_VIA_UD,
            "loads the joint unlimited",
            GZ_VIA_UD
        ),
    ),
    (
        "U018",
        c!(
            "accepts the file",
            "loads it with a position range whose min is above its max: every command is out of range",
            "loads the joint unlimited (lower < upper is what turns a range on)",
            "loads it; the joint is stuck between crossed limits"
        ),
    ),
    (
        "U019",
        c!(
            "accepts the file",
            "loads it and takes the limit's magnitude (abs) for effort and velocity",
            "loads it: the effort's magnitude becomes the force range, velocity is dropped",
            "loads it; a negative effort or velocity limit stops the joint"
        ),
    ),
    (
        "U020",
        c!(
            "accepts the file: the mimic's target is not checked",
            "refuses the hardware where the mimic joint is in `<ros2_control>`: the mimicked joint must exist in the same block",
            "loads it and skips that mimic with a warning",
            "loads it; the mimic is dropped"
        ),
    ),
    (
        "U021",
        c!(
            "accepts the file: the mimic's target is not checked",
            "loads it; the joint follows itself (position = m·q + o)",
            "refuses it (\"element '…' is repeated in equality constraint\"): the mimic becomes an equality of the joint with itself",
            "loads it"
        ),
    ),
    (
        "U022",
        c!(
            "accepts the file: mimic loops are not checked",
            "loads it; the joints' positions follow each other in a circle",
            "loads it; the equalities over-constrain the joints",
            "loads it"
        ),
    ),
    (
        "U023",
        c!(
            "accepts the file",
            "loads it and applies position = m·q_leader + o as written",
            "loads it and skips, with a warning, a mimic whose joints are fixed, planar or floating",
            "loads it"
        ),
    ),
    (
        "U024",
        c!(
            "accepts the file: urdfdom does not check physics",
            "loads it: ros2_control does not use inertia",
            "refuses it (\"inertia must satisfy A + B >= C; use 'balanceinertia' to fix\")",
            "loads it; the simulation goes unstable"
        ),
    ),
    (
        "U025",
        c!(
            "accepts the file: urdfdom does not check physics",
            "loads it: ros2_control does not use mass",
            "refuses it (\"mass and inertia of moving bodies must be larger than mjMINVAL\")",
            "loads it and drops (or lumps) the massless link with a warning"
        ),
    ),
    (
        "U026",
        c!(
            "refuses the file (\"Unable to parse component … to a double\"); transmissions are not read",
            "refuses it where urdfdom does; an unparsable reduction in a transmission falls back to 1",
            "refuses it (an attribute is not a number)",
            "refuses it where urdfdom does"
        ),
    ),
    (
        "U027",
        c!(
            "prints \"Unknown geometry type\" and drops that visual or collision; a zero size is accepted",
            "loads it: ros2_control does not use geometry",
            "refuses an empty or unknown `<geometry>` (\"geometry specification not found\"); a zero-sized visual goes with the visuals, which the importer discards",
            "loads it without that shape"
        ),
    ),
    (
        "U028",
        c!(
            "accepts the file: urdfdom never opens meshes",
            "loads it: ros2_control does not open meshes",
            "loads it when the mesh is only in a `<visual>` (the importer discards visuals); refuses a collision mesh it cannot open",
            "loads it and draws nothing for that mesh"
        ),
    ),
    (
        "U029",
        c!(
            "accepts the file with a warning (\"material '…' undefined.\"): the visual has no colour",
            "loads it: ros2_control does not use materials",
            "loads it; the geom has no colour",
            "loads it; the visual has the default colour"
        ),
    ),
    (
        "U030",
        c!(
            UD_TRANS,
            "refuses the hardware: the joint does not exist in the URDF",
            MJ_TRANS,
            GZ_TRANS
        ),
    ),
    (
        "U031",
        c!(
            "accepts the file but refuses that visual (\"Visual material must contain a name attribute\"): the link loses it, its later visuals and all its collisions",
            "loads it: ros2_control does not use materials",
            "loads it with the visual's `<color>` (without one it refuses the file)",
            "loads it as urdfdom reads it: that link without those visuals and collisions"
        ),
    ),
    (
        "U032",
        c!(
            "accepts the file and uses the first `<material>` (the later ones are never drawn)",
            "loads it: ros2_control does not use materials",
            "refuses it (\"Schema violation: repeated element: material\")",
            "loads it as urdfdom reads it (the first material)"
        ),
    ),
    (
        "U033",
        c!(
            "accepts the file: urdfdom does not check physics",
            "loads it: ros2_control does not use inertia",
            "refuses it (an all-zero inertia is undefined: \"mass and inertia of moving bodies must be larger than mjMINVAL\")",
            "loads it; the physics engine divides by the zero inertia"
        ),
    ),
    (
        "U034",
        c!(
            "refuses the file (\"Unable to parse component [$(…] to a double\")",
            R2C_VIA_UD,
            "refuses it (\"bad format in attribute\")",
            GZ_VIA_UD
        ),
    ),
    (
        "U035",
        c!(
            "accepts the file but refuses the capsule (\"Unknown geometry type 'capsule'\"): the link loses that geometry and the ones after it",
            "loads it: ros2_control does not use geometry",
            "loads it: capsules are read",
            "loads it as urdfdom reads it, without those geometries"
        ),
    ),
    // X: XML.
    (
        "X001",
        c!(
            "refuses the file (tinyxml2's parse error)",
            R2C_VIA_UD,
            "refuses it (XML parse error)",
            GZ_VIA_UD
        ),
    ),
    (
        "X002",
        c!(
            "refuses the file (not XML text it can read)",
            R2C_VIA_UD,
            "refuses it",
            GZ_VIA_UD
        ),
    ),
    (
        "X003",
        c!(
            "reads it as far as its memory lasts",
            "as urdfdom",
            "reads it as far as its memory lasts",
            "as urdfdom"
        ),
    ),
    (
        "X004",
        c!(
            "accepts the file: tinyxml2 is not namespace-aware",
            "accepts it: its parser is not namespace-aware",
            "accepts it: its parser is not namespace-aware",
            "accepts it; namespace-aware tools in the chain (xacro) refuse it"
        ),
    ),
    (
        "X005",
        c!(
            "accepts the file: it checks no tendon (they are elements in another namespace)",
            "as urdfdom",
            "accepts it: its importer reads no tendon extension",
            "as urdfdom"
        ),
    ),
    // XA: xacro.
    ("XA001", c!(XA_ALL, XA_ALL, XA_ALL, XA_ALL)),
    ("XA002", c!(XA_ALL, XA_ALL, XA_ALL, XA_ALL)),
    ("XA003", c!(XA_ALL, XA_ALL, XA_ALL, XA_ALL)),
    ("XA004", c!(XA_ALL, XA_ALL, XA_ALL, XA_ALL)),
    (
        "XA005",
        c!(
            "refuses the expanded file (\"No link elements found in urdf file\")",
            R2C_VIA_UD,
            "loads an empty model",
            GZ_VIA_UD
        ),
    ),
    ("XA006", c!(XA_ALL, XA_ALL, XA_ALL, XA_ALL)),
];
