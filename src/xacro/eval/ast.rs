//! Syntax tree of the expression subset.

use std::rc::Rc;

use super::value::Value;

/// An expression node with the byte offset of its first token.
#[derive(Debug, Clone)]
pub struct Expr {
    /// What the node is.
    pub kind: ExprKind,
    /// Byte offset in the source.
    pub pos: usize,
    /// Height of the subtree (a leaf is 1); bounds evaluation recursion.
    pub height: usize,
}

impl Expr {
    /// Build a node, computing its height from its children.
    pub fn new(kind: ExprKind, pos: usize) -> Expr {
        let height = 1 + kind.max_child_height();
        Expr { kind, pos, height }
    }
}

fn h(e: &Expr) -> usize {
    e.height
}

fn h_opt(e: &Option<Expr>) -> usize {
    e.as_ref().map_or(0, h)
}

fn h_all<'a>(es: impl IntoIterator<Item = &'a Expr>) -> usize {
    es.into_iter().map(h).max().unwrap_or(0)
}

fn h_comps(cs: &[Comprehension]) -> usize {
    cs.iter()
        .map(|c| h(&c.iter).max(h_all(&c.ifs)))
        .max()
        .unwrap_or(0)
}

impl ExprKind {
    fn max_child_height(&self) -> usize {
        match self {
            ExprKind::Const(_) | ExprKind::Name(_) => 0,
            ExprKind::List(v) | ExprKind::Tuple(v) | ExprKind::Set(v) => h_all(v),
            ExprKind::Dict(kv) => kv.iter().map(|(k, v)| h(k).max(h(v))).max().unwrap_or(0),
            ExprKind::Unary(_, a) | ExprKind::Not(a) | ExprKind::Attr(a, _) => h(a),
            ExprKind::Binary(_, a, b) | ExprKind::And(a, b) | ExprKind::Or(a, b) => h(a).max(h(b)),
            ExprKind::Compare(a, rest) => h(a).max(h_all(rest.iter().map(|(_, e)| e))),
            ExprKind::IfElse(a, b, c) => h(a).max(h(b)).max(h(c)),
            ExprKind::Subscript(a, s) => h(a).max(match s.as_ref() {
                Subscript::Index(i) => h(i),
                Subscript::Slice(x, y, z) => h_opt(x).max(h_opt(y)).max(h_opt(z)),
            }),
            ExprKind::Call(f, args) => h(f).max(
                args.iter()
                    .map(|a| match a {
                        Arg::Pos(e) | Arg::Star(e) | Arg::Kw(_, e) | Arg::StarStar(e) => h(e),
                    })
                    .max()
                    .unwrap_or(0),
            ),
            ExprKind::ListComp(e, cs) | ExprKind::GenExp(e, cs) | ExprKind::SetComp(e, cs) => {
                h(e).max(h_comps(cs))
            }
            ExprKind::Lambda(l) => h(&l.body).max(h_all(&l.defaults)),
        }
    }
}

/// Binary arithmetic and bitwise operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `//`
    FloorDiv,
    /// `%`
    Mod,
    /// `**`
    Pow,
    /// `<<`
    LShift,
    /// `>>`
    RShift,
    /// `&`
    BitAnd,
    /// `|`
    BitOr,
    /// `^`
    BitXor,
}

impl BinOp {
    /// The Python spelling.
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::FloorDiv => "//",
            BinOp::Mod => "%",
            BinOp::Pow => "** or pow()",
            BinOp::LShift => "<<",
            BinOp::RShift => ">>",
            BinOp::BitAnd => "&",
            BinOp::BitOr => "|",
            BinOp::BitXor => "^",
        }
    }
}

/// Unary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnOp {
    /// `-x`
    Neg,
    /// `+x`
    Pos,
    /// `~x`
    Invert,
}

/// Comparison operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CmpOp {
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `in`
    In,
    /// `not in`
    NotIn,
    /// `is`
    Is,
    /// `is not`
    IsNot,
}

impl CmpOp {
    /// The Python spelling.
    pub fn symbol(self) -> &'static str {
        match self {
            CmpOp::Eq => "==",
            CmpOp::Ne => "!=",
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
            CmpOp::In => "in",
            CmpOp::NotIn => "not in",
            CmpOp::Is => "is",
            CmpOp::IsNot => "is not",
        }
    }
}

/// A call argument.
#[derive(Debug, Clone)]
pub enum Arg {
    /// `f(x)`
    Pos(Expr),
    /// `f(*xs)`
    Star(Expr),
    /// `f(k=x)`
    Kw(String, Expr),
    /// `f(**d)`
    StarStar(Expr),
}

/// An assignment target in a comprehension (`for x in …`, `for k, v in …`).
#[derive(Debug, Clone)]
pub enum Target {
    /// A single name.
    Name(String),
    /// A tuple of targets.
    Tuple(Vec<Target>),
}

/// One `for … in … [if …]*` clause.
#[derive(Debug, Clone)]
pub struct Comprehension {
    /// Loop variable(s).
    pub target: Target,
    /// Iterated expression.
    pub iter: Expr,
    /// Filters.
    pub ifs: Vec<Expr>,
}

/// A parsed `lambda`.
#[derive(Debug)]
pub struct LambdaDef {
    /// Parameter names.
    pub params: Vec<String>,
    /// Default expressions for the last `defaults.len()` params.
    pub defaults: Vec<Expr>,
    /// The body.
    pub body: Expr,
}

/// A subscript: index or slice.
#[derive(Debug, Clone)]
pub enum Subscript {
    /// `a[i]`
    Index(Expr),
    /// `a[lo:hi:step]`
    Slice(Option<Expr>, Option<Expr>, Option<Expr>),
}

/// Expression node kinds.
#[derive(Debug, Clone)]
pub enum ExprKind {
    /// A literal constant.
    Const(Value),
    /// A name.
    Name(String),
    /// `[a, b]`
    List(Vec<Expr>),
    /// `(a, b)` or `a, b`
    Tuple(Vec<Expr>),
    /// `{k: v}`
    Dict(Vec<(Expr, Expr)>),
    /// `{a, b}`
    Set(Vec<Expr>),
    /// `{elt for …}`
    SetComp(Box<Expr>, Vec<Comprehension>),
    /// Unary operator.
    Unary(UnOp, Box<Expr>),
    /// Binary operator.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a and b`
    And(Box<Expr>, Box<Expr>),
    /// `a or b`
    Or(Box<Expr>, Box<Expr>),
    /// `not a`
    Not(Box<Expr>),
    /// Comparison chain `a < b < c`.
    Compare(Box<Expr>, Vec<(CmpOp, Expr)>),
    /// `then if cond else other`
    IfElse(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `a.name`
    Attr(Box<Expr>, String),
    /// `a[…]`
    Subscript(Box<Expr>, Box<Subscript>),
    /// `f(args)`
    Call(Box<Expr>, Vec<Arg>),
    /// `[elt for …]`
    ListComp(Box<Expr>, Vec<Comprehension>),
    /// `(elt for …)`
    GenExp(Box<Expr>, Vec<Comprehension>),
    /// `lambda params: body`
    Lambda(Rc<LambdaDef>),
}
