//! Targeted tests of the xacro evaluator: limits, error offsets, text
//! substitution, host callbacks (files, messages, namespaces) and YAML.

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use capstan::xacro::eval::{
    EmptyScope, ErrorKind, EvalError, EvalResult, Limits, MessageLevel, NoSubst, Piece, PyObject,
    Scope, SubstArgs, Value, eval_expr, eval_expr_with, eval_literal, eval_text, eval_text_str,
    float_repr, get_boolean_value, is_global_symbol, lex_text, py_str,
};

fn ev(src: &str) -> Result<String, EvalError> {
    eval_expr(src, &EmptyScope, &NoSubst).map(|v| py_str(&v))
}

fn ev_ok(src: &str) -> String {
    match ev(src) {
        Ok(s) => s,
        Err(e) => panic!("{src}: {e}"),
    }
}

fn ev_err(src: &str) -> EvalError {
    match ev(src) {
        Ok(s) => panic!("{src}: expected an error, got {s}"),
        Err(e) => e,
    }
}

/// Stack for the stack-safety tests: 2 MiB, the default for spawned threads.
const STACK: usize = 2 << 20;

/// Run `f` on a thread with a default-sized stack to prove stack safety.
fn on_small_stack(f: impl FnOnce() + Send + 'static) {
    let h = std::thread::Builder::new().stack_size(STACK).spawn(f);
    match h {
        Ok(h) => assert!(h.join().is_ok(), "thread panicked"),
        Err(e) => panic!("spawn failed: {e}"),
    }
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    on_small_stack(|| {
        let n = 100_000;
        let cases = [
            format!("{}1{}", "(".repeat(n), ")".repeat(n)),
            format!("{}]", "[".repeat(n)),
            format!("{}1", "-".repeat(n)),
            format!("{}1", "not ".repeat(n)),
            format!("{}1", "2**".repeat(n)),
            vec!["1"; n].join("+"),
            format!("f{}", "(1)".repeat(n)),
            format!("a{}", ".b".repeat(n)),
        ];
        for src in cases {
            let e = ev(&src).err();
            assert!(
                matches!(
                    e.as_ref().map(|e| e.kind),
                    Some(ErrorKind::Limit | ErrorKind::Syntax)
                ),
                "{:?} for {}…",
                e,
                src.get(..20).unwrap_or("")
            );
        }
    });
}

#[test]
fn moderate_nesting_works() {
    on_small_stack(|| {
        let src = format!("{}1{}", "(".repeat(95), ")".repeat(95));
        assert_eq!(ev(&src).ok().as_deref(), Some("1"));
        let chain = vec!["1"; 300].join(" + ");
        assert_eq!(ev(&chain).ok().as_deref(), Some("300"));
    });
}

#[test]
fn runaway_recursion_is_bounded() {
    on_small_stack(|| {
        let e = ev("(lambda f: f(f))(lambda f: f(f))").err();
        assert_eq!(e.map(|e| e.kind), Some(ErrorKind::Limit));
    });
}

#[test]
fn no_hangs_on_huge_work() {
    let t = std::time::Instant::now();
    assert_eq!(ev_err("'a' * 10**12").kind, ErrorKind::Limit);
    assert_eq!(ev_err("[0] * 10**12").kind, ErrorKind::Limit);
    assert_eq!(ev_err("10**10**10").kind, ErrorKind::Overflow);
    assert_eq!(ev_err("2**64").kind, ErrorKind::Overflow);
    assert_eq!(ev_err("list(python.range(10**12))").kind, ErrorKind::Limit);
    assert_eq!(ev_err("'{:999999999}'.format(1)").kind, ErrorKind::Limit);
    assert_eq!(ev_err("'%999999999d' % 1").kind, ErrorKind::Limit);
    assert_eq!(ev_err("'x'.center(10**12)").kind, ErrorKind::Limit);
    let limits = Limits {
        max_steps: 100_000,
        ..Limits::default()
    };
    let e = eval_expr_with(
        "[x for x in python.range(1000) for y in python.range(1000)]",
        &EmptyScope,
        &NoSubst,
        &limits,
    )
    .err();
    assert_eq!(e.map(|e| e.kind), Some(ErrorKind::Limit));
    assert!(t.elapsed().as_secs() < 20, "took {:?}", t.elapsed());
}

#[test]
fn expression_length_limit() {
    let limits = Limits {
        max_expr_len: 10,
        ..Limits::default()
    };
    let e = eval_expr_with("1 + 1 + 1 + 1", &EmptyScope, &NoSubst, &limits).err();
    assert_eq!(e.map(|e| e.kind), Some(ErrorKind::Limit));
}

#[test]
fn errors_carry_byte_offsets() {
    let cases: [(&str, usize, ErrorKind); 8] = [
        ("1 + undefined", 4, ErrorKind::Name),
        ("1 + 'a'", 2, ErrorKind::Type),
        ("(1, 2", 5, ErrorKind::Syntax),
        ("[1, 2][7]", 7, ErrorKind::Index),
        ("  1 / 0", 4, ErrorKind::ZeroDivision),
        ("x.__class__", 2, ErrorKind::Xacro),
        ("1 @ 2", 2, ErrorKind::Syntax),
        ("'abc", 0, ErrorKind::Syntax),
    ];
    for (src, off, kind) in cases {
        let e = ev_err(src);
        assert_eq!((e.offset, e.kind), (Some(off), kind), "{src}: {e}");
    }
}

#[test]
fn python_error_messages() {
    let cases = [
        ("undefined", "name 'undefined' is not defined"),
        (
            "1 + 'a'",
            "unsupported operand type(s) for +: 'int' and 'str'",
        ),
        ("'a' + 1", "can only concatenate str (not \"int\") to str"),
        ("1 / 0", "division by zero"),
        ("1 // 0", "integer division or modulo by zero"),
        ("1.0 / 0", "float division by zero"),
        ("[1][3]", "list index out of range"),
        ("int('x')", "invalid literal for int() with base 10: 'x'"),
        ("math.sqrt(-1)", "math domain error"),
        ("abs(1)", "name 'abs' is not defined"),
        ("__import__('os')", "Use of invalid name(s):  __import__"),
        (
            "1 < 'a'",
            "'<' not supported between instances of 'int' and 'str'",
        ),
        ("len(1)", "object of type 'int' has no len()"),
    ];
    for (src, msg) in cases {
        assert_eq!(ev_err(src).message, msg, "{src}");
    }
}

#[test]
fn float_formatting_edges() {
    let cases = [
        (0.1 + 0.2, "0.30000000000000004"),
        (1e-5, "1e-05"),
        (1e16, "1e+16"),
        (1.5e16, "1.5e+16"),
        (1234567890123456.0, "1234567890123456.0"),
        (0.1, "0.1"),
        (1.0, "1.0"),
        (-0.0, "-0.0"),
        (f64::INFINITY, "inf"),
        (f64::NAN, "nan"),
        (5e-324, "5e-324"),
        (1.7976931348623157e308, "1.7976931348623157e+308"),
        (100.0, "100.0"),
        (0.001, "0.001"),
        (123e-7, "1.23e-05"),
    ];
    for (f, s) in cases {
        assert_eq!(float_repr(f), s);
    }
    assert_eq!(ev_ok("3 * 0.1"), "0.30000000000000004");
    assert_eq!(ev_ok("6 / 2"), "3.0");
    assert_eq!(ev_ok("[1.0, 'a', None, (2,)]"), "[1.0, 'a', None, (2,)]");
    assert_eq!(ev_ok("dict(a=1.5)"), "{'a': 1.5}");
    assert_eq!(ev_ok("True"), "True");
}

#[test]
fn banker_rounding_and_int_promotion() {
    assert_eq!(ev_ok("round(0.5)"), "0");
    assert_eq!(ev_ok("round(1.5)"), "2");
    assert_eq!(ev_ok("round(2.5)"), "2");
    assert_eq!(ev_ok("round(2.675, 2)"), "2.67");
    assert_eq!(ev_ok("7 // 2"), "3");
    assert_eq!(ev_ok("7.0 // 2"), "3.0");
    assert_eq!(ev_ok("2 ** -1"), "0.5");
    assert_eq!(ev_ok("-7 % 3"), "2");
}

#[test]
fn text_substitution() {
    let s = |t: &str| eval_text_str(t, &EmptyScope, &NoSubst);
    assert_eq!(s("$${x}").ok().as_deref(), Some("${x}"));
    assert_eq!(s("$$$(x)").ok().as_deref(), Some("$$(x)"));
    assert_eq!(s("a$b").ok().as_deref(), Some("a$b"));
    assert_eq!(s("${1}${2}").ok().as_deref(), Some("12"));
    assert_eq!(s("${'x'}_$(eval 2*3)").ok().as_deref(), Some("x_6"));
    assert!(s("${unclosed").is_err());
    assert!(s("$$").is_err());
    // `}` ends the expression, as in the reference lexer.
    assert!(s("${dict(a=1)['a']}").is_ok());
    assert!(s("${'}'}").is_err());
    // A single token keeps its type.
    let v = eval_text("${[1, 2]}", &EmptyScope, &NoSubst).ok();
    assert!(matches!(v, Some(Value::List(_))));
    let v = eval_text("${1.5}", &EmptyScope, &NoSubst).ok();
    assert!(matches!(v, Some(Value::Float(_))));
    let v = eval_text("x${1}", &EmptyScope, &NoSubst).ok();
    assert!(matches!(v, Some(Value::Str(_))));
    let e = eval_text("${1 +}", &EmptyScope, &NoSubst).err();
    assert_eq!(
        e.map(|e| e.context),
        Some(vec!["when evaluating expression '1 +'".to_string()])
    );
}

#[test]
fn lexer_pieces() {
    let p = lex_text("a${b}c$(d e)").ok();
    assert_eq!(
        p,
        Some(vec![
            Piece::Text("a"),
            Piece::Expr("b"),
            Piece::Text("c"),
            Piece::Extension("d e")
        ])
    );
}

struct Args(HashMap<&'static str, &'static str>);

impl SubstArgs for Args {
    fn arg(&self, name: &str) -> Option<String> {
        self.0.get(name).map(|s| s.to_string())
    }
    fn env(&self, name: &str) -> Option<String> {
        (name == "HOME_X").then(|| "/home/x".to_string())
    }
    fn find(&self, pkg: &str) -> EvalResult<String> {
        Ok(format!("/share/{pkg}"))
    }
    fn dirname(&self) -> Option<String> {
        Some("/robots".into())
    }
    fn cwd(&self) -> EvalResult<String> {
        Ok("/cwd".into())
    }
}

#[test]
fn substitution_args() {
    let args = Args(HashMap::from([
        ("p", "my_pkg"),
        ("path", "$(find other)/x"),
        ("n", "3"),
    ]));
    let s = |t: &str| eval_text_str(t, &EmptyScope, &args);
    assert_eq!(
        s("$(find pkg)/urdf").ok().as_deref(),
        Some("/share/pkg/urdf")
    );
    assert_eq!(s("$(arg p)").ok().as_deref(), Some("my_pkg"));
    // `find` in an arg's value is resolved in the second pass (xacro #339).
    assert_eq!(s("$(arg path)").ok().as_deref(), Some("/share/other/x"));
    assert_eq!(s("$(env HOME_X)").ok().as_deref(), Some("/home/x"));
    assert_eq!(s("$(optenv NOPE a b)").ok().as_deref(), Some("a b"));
    assert_eq!(s("$(dirname)/m.stl").ok().as_deref(), Some("/robots/m.stl"));
    assert_eq!(s("$(cwd)").ok().as_deref(), Some("/cwd"));
    assert_eq!(s("$(eval n * 2)").ok().as_deref(), Some("6"));
    assert_eq!(s("$(eval 'a' + p)").ok().as_deref(), Some("amy_pkg"));
    assert_eq!(s("${$(arg n) + 1}").ok().as_deref(), Some("4"));
    assert_eq!(s("$(arg ${'p'})").ok().as_deref(), Some("my_pkg"));
    assert_eq!(s("${xacro.arg('n')}").ok().as_deref(), Some("3"));
    let e = s("$(arg missing)").err();
    assert_eq!(e.map(|e| e.kind), Some(ErrorKind::Subst));
    let e = s("$(bogus x)").err();
    assert!(e.is_some_and(|e| {
        e.message
            .starts_with("Unknown substitution command [bogus x]")
    }));
    // Parentheses cannot appear inside $( ), exactly as in xacro.
    assert!(s("$(eval abs(-1))").is_err());
}

#[test]
fn literal_typing_and_booleans() {
    assert!(matches!(eval_literal("3"), Value::Int(3)));
    assert!(matches!(eval_literal("0.5"), Value::Float(_)));
    assert!(matches!(eval_literal("1_2"), Value::Str(_)));
    assert!(matches!(eval_literal("false"), Value::Bool(false)));
    assert_eq!(get_boolean_value(&Value::str("1"), "c").ok(), Some(true));
    assert_eq!(get_boolean_value(&Value::str("True"), "c").ok(), Some(true));
    assert!(get_boolean_value(&Value::str("1.0"), "c").is_err());
    assert_eq!(get_boolean_value(&Value::Float(1.0), "c").ok(), Some(true));
    assert!(is_global_symbol("pi") && is_global_symbol("len") && !is_global_symbol("abs"));
}

/// A host scope with properties, files, captured messages and a namespace.
#[derive(Default)]
struct Host {
    props: HashMap<String, Value>,
    files: HashMap<String, String>,
    messages: RefCell<Vec<(MessageLevel, String, bool)>>,
}

impl Scope for Host {
    fn lookup(&self, name: &str) -> EvalResult<Option<Value>> {
        Ok(self.props.get(name).cloned())
    }
    fn load_file(&self, path: &str) -> EvalResult<String> {
        self.files
            .get(path)
            .cloned()
            .ok_or_else(|| EvalError::new(ErrorKind::Io, format!("No such file: {path}")))
    }
    fn message(&self, level: MessageLevel, text: &str, loc: bool) {
        self.messages
            .borrow_mut()
            .push((level, text.to_string(), loc));
    }
}

struct Ns(HashMap<String, Value>);

impl PyObject for Ns {
    fn type_name(&self) -> &str {
        "NameSpace"
    }
    fn getattr(&self, name: &str) -> EvalResult<Option<Value>> {
        match self.0.get(name) {
            Some(v) => Ok(Some(v.clone())),
            None => Err(EvalError::new(
                ErrorKind::Name,
                format!("name '{name}' is not defined"),
            )),
        }
    }
}

fn host() -> Host {
    let mut h = Host::default();
    h.files.insert(
        "cfg.yaml".into(),
        "arm:\n  length: !millimeters 250\n  joints: [{name: j1, limit: !degrees 90}]\nlist: [1, 2]\n"
            .into(),
    );
    h.props.insert("pi".into(), Value::Int(3));
    let ns = Ns(HashMap::from([("width".to_string(), Value::Float(0.5))]));
    h.props.insert("inc".into(), Value::Object(Rc::new(ns)));
    h
}

fn hv(h: &Host, src: &str) -> Result<String, EvalError> {
    eval_expr(src, h, &NoSubst).map(|v| py_str(&v))
}

#[test]
fn yaml_through_scope() {
    let h = host();
    let y = "xacro.load_yaml('cfg.yaml')";
    assert_eq!(
        hv(&h, &format!("{y}.arm.length")).ok().as_deref(),
        Some("0.25")
    );
    assert_eq!(
        hv(&h, &format!("{y}.arm.joints[0].limit")).ok().as_deref(),
        Some("1.5707963267948966")
    );
    assert_eq!(
        hv(&h, &format!("[j.name for j in {y}.arm.joints]"))
            .ok()
            .as_deref(),
        Some("['j1']")
    );
    assert_eq!(
        hv(&h, &format!("{y}['list'][1]")).ok().as_deref(),
        Some("2")
    );
    assert_eq!(
        hv(&h, &format!("'arm' in {y}")).ok().as_deref(),
        Some("True")
    );
    let e = hv(&h, &format!("{y}.nope")).err();
    assert_eq!(
        e.map(|e| (e.kind, e.message)),
        Some((
            ErrorKind::Attribute,
            "The yaml dictionary has no key 'nope'".to_string()
        ))
    );
    assert_eq!(
        hv(&h, "xacro.load_yaml('missing.yaml')")
            .err()
            .map(|e| e.kind),
        Some(ErrorKind::Io)
    );
}

#[test]
fn properties_shadow_builtins_and_namespaces_work() {
    let h = host();
    assert_eq!(hv(&h, "pi").ok().as_deref(), Some("3"));
    assert_eq!(hv(&h, "math.pi").ok().as_deref(), Some("3.141592653589793"));
    assert_eq!(hv(&h, "inc.width * 2").ok().as_deref(), Some("1.0"));
    assert_eq!(
        hv(&h, "inc.nope").err().map(|e| e.kind),
        Some(ErrorKind::Name)
    );
}

#[test]
fn messages_and_deprecations_reach_the_host() {
    let h = host();
    assert_eq!(
        hv(&h, "xacro.warning('careful', 1)").ok().as_deref(),
        Some("")
    );
    assert_eq!(
        hv(&h, "xacro.message('hi', print_location=True)")
            .ok()
            .as_deref(),
        Some("")
    );
    assert_eq!(hv(&h, "sorted([2, 1])").ok().as_deref(), Some("[1, 2]"));
    let e = hv(&h, "xacro.fatal('stop', 2)").err();
    assert_eq!(
        e.map(|e| (e.kind, e.message)),
        Some((ErrorKind::Xacro, "stop 2".into()))
    );
    let msgs = h.messages.borrow();
    assert_eq!(
        *msgs,
        vec![
            (MessageLevel::Warning, "careful 1".to_string(), true),
            (MessageLevel::Message, "hi".to_string(), true),
            (
                MessageLevel::Warning,
                "Using sorted() directly is deprecated. Use python.sorted() instead.".to_string(),
                false
            ),
        ]
    );
}

#[test]
fn comprehensions_lambdas_and_calls() {
    assert_eq!(
        ev_ok("[x * y for x in [1, 2] for y in [10, 100] if x * y != 20]"),
        "[10, 100, 200]"
    );
    assert_eq!(ev_ok("python.sum(i for i in python.range(5))"), "10");
    assert_eq!(ev_ok("(lambda a, b=2: a ** b)(3)"), "9");
    assert_eq!(ev_ok("(lambda a, b=2: a ** b)(b=3, a=2)"), "8");
    assert_eq!(ev_ok("max([3, -5, 2], key=lambda v: v * v)"), "-5");
    assert_eq!(ev_ok("'{}-{}'.format(*[1, 2])"), "1-2");
    assert_eq!(ev_ok("dict(**dict(a=1), b=2)"), "{'a': 1, 'b': 2}");
    assert_eq!(ev_ok("1 if 0 else 2 if 0 else 3"), "3");
    assert_eq!(ev_ok("0 < 1 < 2 > 1 != 3"), "True");
}

/// Precisions above Rust's formatter limit (65535) are Python's: exact
/// digits, then zeros. The first input is the xacro_expr fuzz crash
/// (`Formatting argument out of range`).
#[test]
fn huge_format_precisions_do_not_panic() {
    let s = ev_ok("'%.99999G999999999999999999999999999999.re9999909' % 2345");
    assert_eq!(s, "2345999999999999999999999999999999.re9999909");
    let f = ev_ok("'%.70000f' % 1.5");
    assert_eq!(f.len(), 70002);
    assert!(f.starts_with("1.5000") && f.ends_with('0'), "{}", &f[..10]);
    let e = ev_ok("'{:.70000e}'.format(0.1)");
    assert!(
        e.starts_with("1.000000000000000055511151231257827021181583404541015625000")
            && e.ends_with("0e-01"),
        "{}",
        &e[..70]
    );
    assert_eq!(e.len(), 70000 + 6);
    let g = ev_ok("'%#.70000g' % 0.5");
    assert_eq!(g.len(), 70002); // "0." and 70000 significant digits
    assert_eq!(ev_ok("'%.70000d' % 7").len(), 70000);
}
