//! ROS 1 `<transmission>` and `<ros2_control>` blocks.

use super::values::Ctx;
use crate::model::{
    Ros2Control, Ros2Joint, Ros2Transmission, Ros2TransmissionItem, Spanned, Transmission,
    TransmissionActuator, TransmissionJoint,
};
use crate::xml::{Element, NodeId};

pub fn read_ros1(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Transmission {
    let from = cx.diags.len();
    let t = ros1(cx, id, el);
    cx.anchor_since(from, id);
    t
}

fn ros1(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Transmission {
    // The old format put the type in an attribute.
    let kind = cx.child_text(id, "type").or_else(|| cx.str(el, "type"));
    let joints = cx
        .children(id, "joint")
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(jid, jel)| TransmissionJoint {
            span: jel.start_tag(),
            name: cx.str(jel, "name"),
            hardware_interfaces: texts(cx, jid, "hardwareInterface"),
            role: cx.child_text(jid, "role"),
            mechanical_reduction: cx.child_num(jid, "mechanicalReduction"),
            offset: cx.child_num(jid, "offset"),
        })
        .collect();
    let actuators = cx
        .children(id, "actuator")
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(aid, ael)| TransmissionActuator {
            span: ael.start_tag(),
            name: cx.str(ael, "name"),
            hardware_interfaces: texts(cx, aid, "hardwareInterface"),
            role: cx.child_text(aid, "role"),
            mechanical_reduction: cx.child_num(aid, "mechanicalReduction"),
        })
        .collect();
    Transmission {
        span: el.start_tag(),
        node: id,
        name: cx.str(el, "name"),
        kind,
        joints,
        actuators,
    }
}

fn texts(cx: &Ctx<'_>, id: NodeId, local: &'static str) -> Vec<Spanned<String>> {
    cx.children(id, local)
        .map(|(cid, cel)| {
            let span = cx.doc.span(cid).unwrap_or(cel.start_tag());
            Spanned::new(cx.doc.text(cid).trim().to_string(), span)
        })
        .collect()
}

fn names(cx: &Ctx<'_>, id: NodeId, local: &'static str) -> Vec<Spanned<String>> {
    cx.children(id, local)
        .filter_map(|(_, e)| cx.str(e, "name"))
        .collect()
}

pub fn read_ros2(cx: &mut Ctx<'_>, id: NodeId, el: Element<'_>) -> Ros2Control {
    let hardware_plugin = cx
        .child(id, "hardware")
        .and_then(|(hid, _)| cx.child_text(hid, "plugin"));
    let joints = cx
        .children(id, "joint")
        .map(|(jid, jel)| Ros2Joint {
            span: jel.start_tag(),
            name: cx.str(jel, "name"),
            mimic: cx.str(jel, "mimic"),
            command_interfaces: names(cx, jid, "command_interface"),
            state_interfaces: names(cx, jid, "state_interface"),
        })
        .collect();
    let transmissions = cx
        .children(id, "transmission")
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(tid, tel)| {
            let from = cx.diags.len();
            let t = Ros2Transmission {
                span: tel.start_tag(),
                node: tid,
                name: cx.str(tel, "name"),
                plugin: cx.child_text(tid, "plugin"),
                joints: items(cx, tid, "joint"),
                actuators: items(cx, tid, "actuator"),
            };
            cx.anchor_since(from, tid);
            t
        })
        .collect();
    Ros2Control {
        span: el.start_tag(),
        node: id,
        name: cx.str(el, "name"),
        kind: cx.str(el, "type"),
        hardware_plugin,
        joints,
        transmissions,
    }
}

fn items(cx: &mut Ctx<'_>, id: NodeId, local: &'static str) -> Vec<Ros2TransmissionItem> {
    cx.children(id, local)
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(iid, iel)| Ros2TransmissionItem {
            span: iel.start_tag(),
            name: cx.str(iel, "name"),
            role: cx.str(iel, "role"),
            mechanical_reduction: cx.child_num(iid, "mechanical_reduction"),
            offset: cx.child_num(iid, "offset"),
        })
        .collect()
}
