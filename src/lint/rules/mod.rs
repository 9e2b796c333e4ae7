//! One file per rule: its doc (what, why, example, fix, check_urdf) and, for
//! rules checked on the IR, the pass.

pub mod duplicate_joint;
pub mod duplicate_link;
pub mod duplicate_material;
pub mod invalid_geometry;
pub mod invalid_inertia;
pub mod invalid_number;
pub mod invalid_suppression;
pub mod invalid_version;
pub mod joint_missing_link;
pub mod kinematic_cycle;
pub mod limit_order;
pub mod mesh_not_found;
pub mod mimic_cycle;
pub mod mimic_self;
pub mod mimic_type_mismatch;
pub mod mimic_unknown_joint;
pub mod missing_attribute;
pub mod missing_limit;
pub mod missing_robot_name;
pub mod multiple_parents;
pub mod multiple_roots;
pub mod negative_limit;
pub mod no_links;
pub mod no_root;
pub mod non_unit_axis;
pub mod nonpositive_mass;
pub mod not_a_robot;
pub mod not_utf8;
pub mod resource_limit;
pub mod transmission_unknown_joint;
pub mod unbound_prefix;
pub mod undefined_material;
pub mod unknown_joint_type;
pub mod xml_syntax;
pub mod zero_axis;
