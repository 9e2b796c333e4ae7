//! A small YAML writer for JSON values (block style, flow style for rows of
//! scalars). Strings are double-quoted JSON strings, which YAML reads as is;
//! floats always carry a `.` and a signed exponent so YAML 1.1 readers see floats.

use super::analysis::{Document, Entry};
use serde_json::Value;

/// YAML text of `v`, ending in a newline.
pub fn to_yaml(v: &Value) -> String {
    let mut out = String::new();
    match v {
        Value::Object(_) | Value::Array(_) if !is_flow(v) => block(v, 0, &mut out),
        _ => {
            out.push_str(&flow(v));
            out.push('\n');
        }
    }
    out
}

fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
}

/// Written on one line: scalars, empty containers, arrays of scalars.
fn is_flow(v: &Value) -> bool {
    match v {
        Value::Array(a) => a.iter().all(is_scalar),
        Value::Object(o) => o.is_empty(),
        _ => true,
    }
}

fn number(n: &serde_json::Number) -> String {
    let s = n.to_string();
    if !n.is_f64() {
        return s;
    }
    let (mant, exp) = match s.split_once(['e', 'E']) {
        Some((m, e)) => (m.to_string(), Some(e.to_string())),
        None => (s, None),
    };
    let mant = if mant.contains('.') {
        mant
    } else {
        format!("{mant}.0")
    };
    match exp {
        None => mant,
        Some(e) if e.starts_with(['-', '+']) => format!("{mant}e{e}"),
        Some(e) => format!("{mant}e+{e}"),
    }
}

fn flow(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => number(n),
        Value::String(s) => Value::String(s.clone()).to_string(),
        Value::Array(a) => {
            let items: Vec<String> = a.iter().map(flow).collect();
            format!("[{}]", items.join(", "))
        }
        Value::Object(o) if o.is_empty() => "{}".into(),
        Value::Object(_) => "{}".into(),
    }
}

fn key(k: &str) -> String {
    let plain = !k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if plain {
        k.to_string()
    } else {
        Value::String(k.to_string()).to_string()
    }
}

fn block(v: &Value, indent: usize, out: &mut String) {
    let pad = " ".repeat(indent);
    match v {
        Value::Object(o) => {
            for (k, val) in o {
                map_entry(k, val, indent, out);
            }
        }
        Value::Array(a) => {
            for item in a {
                seq_item(item, indent, out);
            }
        }
        _ => out.push_str(&format!("{pad}{}\n", flow(v))),
    }
}

/// One `key: value` of a block map at `indent`.
fn map_entry(k: &str, val: &Value, indent: usize, out: &mut String) {
    let pad = " ".repeat(indent);
    if is_flow(val) {
        out.push_str(&format!("{pad}{}: {}\n", key(k), flow(val)));
    } else {
        out.push_str(&format!("{pad}{}:\n", key(k)));
        block(val, indent + 2, out);
    }
}

/// One `- item` of a block sequence at `indent`.
fn seq_item(item: &Value, indent: usize, out: &mut String) {
    let pad = " ".repeat(indent);
    if is_flow(item) {
        out.push_str(&format!("{pad}- {}\n", flow(item)));
        return;
    }
    let mut inner = String::new();
    block(item, indent + 2, &mut inner);
    let rest = inner.get(indent + 2..).unwrap_or("");
    out.push_str(&format!("{pad}- {rest}"));
}

/// `key:` and the sequence of `items` (maps, as the graph section's lists
/// hold) at `indent`, as [`block`] writes an array of them, without
/// collecting it.
fn seq_entry(k: &str, items: impl Iterator<Item = Value>, indent: usize, out: &mut String) {
    let pad = " ".repeat(indent);
    let mut items = items.peekable();
    if items.peek().is_none() {
        out.push_str(&format!("{pad}{}: []\n", key(k)));
        return;
    }
    out.push_str(&format!("{pad}{}:\n", key(k)));
    for item in items {
        seq_item(&item, indent + 2, out);
    }
}

/// YAML text of an analysis document, byte for byte what [`to_yaml`] writes
/// for its collected value ([`Document::to_value`]), with the graph section
/// written one vertex, edge and f-circuit at a time.
pub fn document_to_yaml(doc: &Document<'_>) -> String {
    let value = doc.value_without_graph();
    let (Value::Object(o), Some(g)) = (&value, doc.graph) else {
        return to_yaml(&value);
    };
    let mut out = String::new();
    for (k, val) in o {
        if k != "graph" {
            map_entry(k, val, 0, &mut out);
            continue;
        }
        out.push_str("graph:\n");
        for (k, e) in g.entries() {
            match e {
                Entry::List(items) => seq_entry(k, items, 2, &mut out),
                Entry::Value(v) => map_entry(k, &v, 2, &mut out),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn nested_values() {
        let v = json!({"a": [[1.0, 0.5], [1.5e-12, 2e20]], "b": [{"name": "t", "kind": "open"}], "c": null, "d": {}});
        let y = to_yaml(&v);
        assert_eq!(
            y,
            "a:\n  - [1.0, 0.5]\n  - [1.5e-12, 2.0e+20]\nb:\n  - kind: \"open\"\n    name: \"t\"\nc: null\nd: {}\n"
        );
    }
}
