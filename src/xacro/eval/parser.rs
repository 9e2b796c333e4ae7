//! Recursive-descent parser for Python's `eval` expression grammar.
//!
//! Precedence, lowest first: `lambda`, `x if c else y`, `or`, `and`, `not`,
//! comparisons (chained), `|`, `^`, `&`, shifts, `+ -`, `* / // % @`,
//! unary `+ - ~`, `**` (right-associative, binds tighter than a unary on
//! its left), then primaries (calls, subscripts, attributes).
//!
//! Nesting is bounded by [`Limits::max_depth`] and tree height by
//! [`Limits::max_eval_depth`], so pathological input such as 100,000 open
//! parentheses fails with an error instead of overflowing the stack.

use crate::diag::Limit;
use std::rc::Rc;

use super::ast::{
    Arg, BinOp, CmpOp, Comprehension, Expr, ExprKind, LambdaDef, Subscript, Target, UnOp,
};
use super::error::{ErrorKind, EvalError, EvalResult};
use super::lexer::{Tok, Token, tokenize};
use super::limits::Limits;
use super::value::Value;

const KEYWORDS: [&str; 35] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// Parse a complete expression (Python `eval` mode, after `strip()`).
pub fn parse_expr(src: &str, limits: &Limits) -> EvalResult<Expr> {
    if src.len() > limits.max_expr_len {
        return Err(EvalError::limit(
            Limit::MaxExprLen,
            format!(
                "expression of {} bytes (limit {})",
                src.len(),
                limits.max_expr_len
            ),
        ));
    }
    let toks = tokenize(src)?;
    let mut p = Parser {
        toks,
        i: 0,
        depth: 0,
        limits: *limits,
        dunders: Vec::new(),
    };
    let e = p.testlist()?;
    let t = p.peek();
    if t.tok != Tok::End {
        return Err(EvalError::at(ErrorKind::Syntax, "invalid syntax", t.pos));
    }
    if let Some((_, pos)) = p.dunders.first() {
        let mut names: Vec<&str> = Vec::new();
        for (n, _) in &p.dunders {
            if !names.contains(&n.as_str()) {
                names.push(n);
            }
        }
        return Err(EvalError::at(
            ErrorKind::Xacro,
            format!("Use of invalid name(s):  {}", names.join(", ")),
            *pos,
        ));
    }
    Ok(e)
}

struct Parser {
    toks: Vec<Token>,
    i: usize,
    depth: usize,
    limits: Limits,
    /// Names and attributes starting with `__` (rejected, as xacro does).
    dunders: Vec<(String, usize)>,
}

fn is_keyword(n: &str) -> bool {
    KEYWORDS.contains(&n)
}

/// What [`Parser::peek`] reads past the last token.
static END: Token = Token {
    tok: Tok::End,
    pos: 0,
};

impl Parser {
    /// The current token, read in place: looking ahead copies no text
    /// (a cloning peek was a tenth of the allocations of expanding PR2).
    fn peek(&self) -> &Token {
        self.toks
            .get(self.i)
            .or_else(|| self.toks.last())
            .unwrap_or(&END)
    }

    fn pos(&self) -> usize {
        self.peek().pos
    }

    fn advance(&mut self) -> Token {
        let t = self.peek().clone();
        if self.i < self.toks.len() {
            self.i += 1;
        }
        t
    }

    fn is_op(&self, op: &str) -> bool {
        matches!(self.peek().tok, Tok::Op(o) if o == op)
    }

    fn is_kw(&self, kw: &str) -> bool {
        matches!(&self.peek().tok, Tok::Name(n) if n == kw)
    }

    fn is_kw_at(&self, off: usize, kw: &str) -> bool {
        matches!(self.toks.get(self.i + off), Some(Token { tok: Tok::Name(n), .. }) if n == kw)
    }

    fn eat_op(&mut self, op: &str) -> bool {
        let hit = self.is_op(op);
        if hit {
            self.i += 1;
        }
        hit
    }

    fn eat_kw(&mut self, kw: &str) -> bool {
        let hit = self.is_kw(kw);
        if hit {
            self.i += 1;
        }
        hit
    }

    fn expect_op(&mut self, op: &str) -> EvalResult<()> {
        if self.eat_op(op) {
            return Ok(());
        }
        let t = self.peek();
        let msg = match t.tok {
            Tok::End => format!("'{op}' expected, got end of expression"),
            _ => "invalid syntax".to_string(),
        };
        Err(EvalError::at(ErrorKind::Syntax, msg, t.pos))
    }

    fn syntax_here<T>(&self) -> EvalResult<T> {
        let t = self.peek();
        let msg = match t.tok {
            Tok::End => "unexpected end of expression",
            _ => "invalid syntax",
        };
        Err(EvalError::at(ErrorKind::Syntax, msg, t.pos))
    }

    /// Run `f` one nesting level deeper, enforcing the depth limit.
    fn nested<T>(&mut self, f: impl FnOnce(&mut Self) -> EvalResult<T>) -> EvalResult<T> {
        if self.depth >= self.limits.max_depth {
            return Err(EvalError::limit(
                Limit::MaxExprDepth,
                format!("expression nested deeper than {}", self.limits.max_depth),
            )
            .or_at(self.pos()));
        }
        self.depth += 1;
        let r = f(self);
        self.depth -= 1;
        r
    }

    /// Build a node, enforcing the tree-height limit.
    fn mk(&self, kind: ExprKind, pos: usize) -> EvalResult<Expr> {
        let e = Expr::new(kind, pos);
        if e.height > self.limits.max_eval_depth {
            return Err(EvalError::limit(
                Limit::ExprEvalDepth,
                format!("expression tree higher than {}", self.limits.max_eval_depth),
            )
            .or_at(pos));
        }
        Ok(e)
    }

    /// `test (',' test)* [',']` — a bare comma makes a tuple.
    fn testlist(&mut self) -> EvalResult<Expr> {
        let pos = self.pos();
        let first = self.test()?;
        if !self.is_op(",") {
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.at_expr_end() {
                break;
            }
            items.push(self.test()?);
        }
        self.mk(ExprKind::Tuple(items), pos)
    }

    fn at_expr_end(&self) -> bool {
        matches!(
            self.peek().tok,
            Tok::End | Tok::Op(")" | "]" | "}" | "=" | ":")
        ) || self.is_kw("for")
            || self.is_kw("in")
    }

    /// `lambda | or_test ['if' or_test 'else' test]`
    fn test(&mut self) -> EvalResult<Expr> {
        if self.is_kw("lambda") {
            return self.nested(|p| p.lambda());
        }
        let pos = self.pos();
        let then = self.or_test()?;
        if !self.eat_kw("if") {
            return Ok(then);
        }
        let cond = self.or_test()?;
        if !self.eat_kw("else") {
            return self.syntax_here();
        }
        let other = self.nested(|p| p.test())?;
        self.mk(
            ExprKind::IfElse(Box::new(cond), Box::new(then), Box::new(other)),
            pos,
        )
    }

    fn lambda(&mut self) -> EvalResult<Expr> {
        let pos = self.advance().pos;
        let mut params = Vec::new();
        let mut defaults = Vec::new();
        while !self.is_op(":") {
            let name = self.ident()?;
            if params.contains(&name) {
                return Err(EvalError::at(
                    ErrorKind::Syntax,
                    format!("duplicate argument '{name}' in function definition"),
                    pos,
                ));
            }
            params.push(name);
            if self.eat_op("=") {
                defaults.push(self.test()?);
            } else if !defaults.is_empty() {
                return Err(EvalError::at(
                    ErrorKind::Syntax,
                    "non-default argument follows default argument",
                    self.pos(),
                ));
            }
            if !self.eat_op(",") {
                break;
            }
        }
        self.expect_op(":")?;
        let body = self.test()?;
        let def = LambdaDef {
            params,
            defaults,
            body,
        };
        self.mk(ExprKind::Lambda(Rc::new(def)), pos)
    }

    fn ident(&mut self) -> EvalResult<String> {
        match &self.peek().tok {
            Tok::Name(n) if !is_keyword(n) => {
                let n = n.clone();
                self.i += 1;
                Ok(n)
            }
            _ => self.syntax_here(),
        }
    }

    fn or_test(&mut self) -> EvalResult<Expr> {
        let pos = self.pos();
        let mut left = self.and_test()?;
        while self.eat_kw("or") {
            let right = self.and_test()?;
            left = self.mk(ExprKind::Or(Box::new(left), Box::new(right)), pos)?;
        }
        Ok(left)
    }

    fn and_test(&mut self) -> EvalResult<Expr> {
        let pos = self.pos();
        let mut left = self.not_test()?;
        while self.eat_kw("and") {
            let right = self.not_test()?;
            left = self.mk(ExprKind::And(Box::new(left), Box::new(right)), pos)?;
        }
        Ok(left)
    }

    fn not_test(&mut self) -> EvalResult<Expr> {
        if self.is_kw("not") {
            let pos = self.advance().pos;
            let inner = self.nested(|p| p.not_test())?;
            return self.mk(ExprKind::Not(Box::new(inner)), pos);
        }
        self.comparison()
    }

    fn comp_op(&mut self) -> Option<CmpOp> {
        let op = match &self.peek().tok {
            Tok::Op("==") => CmpOp::Eq,
            Tok::Op("!=") => CmpOp::Ne,
            Tok::Op("<") => CmpOp::Lt,
            Tok::Op("<=") => CmpOp::Le,
            Tok::Op(">") => CmpOp::Gt,
            Tok::Op(">=") => CmpOp::Ge,
            Tok::Name(n) if n == "in" => CmpOp::In,
            Tok::Name(n) if n == "not" && self.is_kw_at(1, "in") => {
                self.i += 2;
                return Some(CmpOp::NotIn);
            }
            Tok::Name(n) if n == "is" => {
                if self.is_kw_at(1, "not") {
                    self.i += 2;
                    return Some(CmpOp::IsNot);
                }
                CmpOp::Is
            }
            _ => return None,
        };
        self.i += 1;
        Some(op)
    }

    fn comparison(&mut self) -> EvalResult<Expr> {
        let pos = self.pos();
        let first = self.bitor()?;
        let mut rest = Vec::new();
        while let Some(op) = self.comp_op() {
            rest.push((op, self.bitor()?));
        }
        if rest.is_empty() {
            return Ok(first);
        }
        self.mk(ExprKind::Compare(Box::new(first), rest), pos)
    }

    /// Binary operators by precedence (higher binds tighter), parsed by
    /// precedence climbing to keep the parser's stack use per nesting
    /// level small.
    fn binop_at(&self) -> Option<(BinOp, u8)> {
        let Tok::Op(op) = self.peek().tok else {
            return None;
        };
        Some(match op {
            "|" => (BinOp::BitOr, 1),
            "^" => (BinOp::BitXor, 2),
            "&" => (BinOp::BitAnd, 3),
            "<<" => (BinOp::LShift, 4),
            ">>" => (BinOp::RShift, 4),
            "+" => (BinOp::Add, 5),
            "-" => (BinOp::Sub, 5),
            "*" => (BinOp::Mul, 6),
            "/" => (BinOp::Div, 6),
            "//" => (BinOp::FloorDiv, 6),
            "%" => (BinOp::Mod, 6),
            _ => return None,
        })
    }

    fn bitor(&mut self) -> EvalResult<Expr> {
        self.binary(1)
    }

    fn binary(&mut self, min_prec: u8) -> EvalResult<Expr> {
        if self.is_op("@") {
            return self.syntax_here();
        }
        let mut left = self.factor()?;
        while let Some((op, prec)) = self.binop_at() {
            if prec < min_prec {
                break;
            }
            let op_pos = self.advance().pos;
            if self.is_op("@") {
                return self.syntax_here();
            }
            let right = self.nested(|p| p.binary(prec + 1))?;
            left = self.mk(
                ExprKind::Binary(op, Box::new(left), Box::new(right)),
                op_pos,
            )?;
        }
        if self.is_op("@") {
            return self.syntax_here();
        }
        Ok(left)
    }

    fn factor(&mut self) -> EvalResult<Expr> {
        let op = match self.peek().tok {
            Tok::Op("-") => UnOp::Neg,
            Tok::Op("+") => UnOp::Pos,
            Tok::Op("~") => UnOp::Invert,
            _ => return self.power(),
        };
        let pos = self.advance().pos;
        let inner = self.nested(|p| p.factor())?;
        self.mk(ExprKind::Unary(op, Box::new(inner)), pos)
    }

    fn power(&mut self) -> EvalResult<Expr> {
        let base = self.primary()?;
        let pos = self.pos();
        if !self.eat_op("**") {
            return Ok(base);
        }
        let exp = self.nested(|p| p.factor())?;
        self.mk(
            ExprKind::Binary(BinOp::Pow, Box::new(base), Box::new(exp)),
            pos,
        )
    }

    fn primary(&mut self) -> EvalResult<Expr> {
        let pos = self.pos();
        let mut e = self.atom()?;
        loop {
            if self.eat_op(".") {
                let at = self.pos();
                let name = self.ident()?;
                if name.starts_with("__") {
                    self.dunders.push((name.clone(), at));
                }
                e = self.mk(ExprKind::Attr(Box::new(e), name), pos)?;
            } else if self.eat_op("(") {
                let args = self.nested(|p| p.call_args())?;
                e = self.mk(ExprKind::Call(Box::new(e), args), pos)?;
            } else if self.eat_op("[") {
                let sub = self.nested(|p| p.subscript())?;
                e = self.mk(ExprKind::Subscript(Box::new(e), Box::new(sub)), pos)?;
            } else {
                return Ok(e);
            }
        }
    }

    fn call_args(&mut self) -> EvalResult<Vec<Arg>> {
        let mut args = Vec::new();
        let mut seen_kw = false;
        while !self.is_op(")") {
            let pos = self.pos();
            let arg = if self.eat_op("**") {
                Arg::StarStar(self.test()?)
            } else if self.eat_op("*") {
                Arg::Star(self.test()?)
            } else if matches!(self.peek().tok, Tok::Name(_))
                && matches!(
                    self.toks.get(self.i + 1),
                    Some(Token {
                        tok: Tok::Op("="),
                        ..
                    })
                )
            {
                let name = self.ident()?;
                self.i += 1;
                Arg::Kw(name, self.test()?)
            } else {
                let e = self.test()?;
                if self.is_kw("for") {
                    let comps = self.comprehensions()?;
                    let g = self.mk(ExprKind::GenExp(Box::new(e), comps), pos)?;
                    let sole = args.is_empty();
                    args.push(Arg::Pos(g));
                    if !sole || !self.is_op(")") {
                        return Err(EvalError::at(
                            ErrorKind::Syntax,
                            "Generator expression must be parenthesized",
                            pos,
                        ));
                    }
                    break;
                }
                Arg::Pos(e)
            };
            match &arg {
                Arg::Kw(..) | Arg::StarStar(_) => seen_kw = true,
                Arg::Pos(_) if seen_kw => {
                    return Err(EvalError::at(
                        ErrorKind::Syntax,
                        "positional argument follows keyword argument",
                        pos,
                    ));
                }
                _ => {}
            }
            args.push(arg);
            if !self.eat_op(",") {
                break;
            }
        }
        self.expect_op(")")?;
        Ok(args)
    }

    fn subscript(&mut self) -> EvalResult<Subscript> {
        let pos = self.pos();
        let lo = if self.is_op(":") {
            None
        } else {
            Some(self.test()?)
        };
        if !self.eat_op(":") {
            let idx = lo.ok_or_else(|| EvalError::at(ErrorKind::Syntax, "invalid syntax", pos))?;
            let idx = if self.is_op(",") {
                let mut items = vec![idx];
                while self.eat_op(",") && !self.is_op("]") {
                    items.push(self.test()?);
                }
                self.mk(ExprKind::Tuple(items), pos)?
            } else {
                idx
            };
            self.expect_op("]")?;
            return Ok(Subscript::Index(idx));
        }
        let hi = if self.is_op(":") || self.is_op("]") {
            None
        } else {
            Some(self.test()?)
        };
        let step = if self.eat_op(":") && !self.is_op("]") {
            Some(self.test()?)
        } else {
            None
        };
        self.expect_op("]")?;
        Ok(Subscript::Slice(lo, hi, step))
    }

    fn atom(&mut self) -> EvalResult<Expr> {
        let t = self.peek();
        let pos = t.pos;
        let kind = match &t.tok {
            &Tok::Int(i) => {
                self.i += 1;
                ExprKind::Const(Value::Int(i))
            }
            &Tok::Float(f) => {
                self.i += 1;
                ExprKind::Const(Value::Float(f))
            }
            &Tok::Imag(f) => {
                self.i += 1;
                ExprKind::Const(Value::Complex(0.0, f))
            }
            Tok::Str(_) => ExprKind::Const(Value::str(self.strings())),
            Tok::Name(n) => {
                let n = n.clone();
                return self.name_atom(n, pos);
            }
            Tok::Op("(") => {
                self.i += 1;
                return self.nested(|p| p.paren(pos));
            }
            Tok::Op("[") => {
                self.i += 1;
                return self.nested(|p| p.list(pos));
            }
            Tok::Op("{") => {
                self.i += 1;
                return self.nested(|p| p.dict(pos));
            }
            Tok::Op("...") => {
                return Err(EvalError::at(
                    ErrorKind::Unsupported,
                    "Ellipsis is not supported",
                    pos,
                ));
            }
            _ => return self.syntax_here(),
        };
        self.mk(kind, pos)
    }

    /// Adjacent string literals concatenate.
    fn strings(&mut self) -> String {
        let mut s = String::new();
        while let Tok::Str(part) = &self.peek().tok {
            s.push_str(part);
            self.i += 1;
        }
        s
    }

    fn name_atom(&mut self, n: String, pos: usize) -> EvalResult<Expr> {
        let kind = match n.as_str() {
            "None" => ExprKind::Const(Value::None),
            "True" => ExprKind::Const(Value::Bool(true)),
            "False" => ExprKind::Const(Value::Bool(false)),
            _ if is_keyword(&n) => return self.syntax_here(),
            _ => {
                if n.starts_with("__") {
                    self.dunders.push((n.clone(), pos));
                }
                ExprKind::Name(n)
            }
        };
        self.i += 1;
        self.mk(kind, pos)
    }

    fn paren(&mut self, pos: usize) -> EvalResult<Expr> {
        if self.eat_op(")") {
            return self.mk(ExprKind::Tuple(Vec::new()), pos);
        }
        let first = self.test()?;
        if self.is_kw("for") {
            let comps = self.comprehensions()?;
            self.expect_op(")")?;
            return self.mk(ExprKind::GenExp(Box::new(first), comps), pos);
        }
        if self.eat_op(")") {
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.is_op(")") {
                break;
            }
            items.push(self.test()?);
        }
        self.expect_op(")")?;
        self.mk(ExprKind::Tuple(items), pos)
    }

    fn list(&mut self, pos: usize) -> EvalResult<Expr> {
        if self.eat_op("]") {
            return self.mk(ExprKind::List(Vec::new()), pos);
        }
        let first = self.test()?;
        if self.is_kw("for") {
            let comps = self.comprehensions()?;
            self.expect_op("]")?;
            return self.mk(ExprKind::ListComp(Box::new(first), comps), pos);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.is_op("]") {
                break;
            }
            items.push(self.test()?);
        }
        self.expect_op("]")?;
        self.mk(ExprKind::List(items), pos)
    }

    fn dict(&mut self, pos: usize) -> EvalResult<Expr> {
        let mut items = Vec::new();
        while !self.is_op("}") {
            let k = self.test()?;
            if items.is_empty() && !self.is_op(":") {
                return self.set_display(k, pos);
            }
            if !self.eat_op(":") {
                return self.syntax_here();
            }
            let v = self.test()?;
            if self.is_kw("for") {
                return Err(EvalError::at(
                    ErrorKind::Unsupported,
                    "dict comprehensions are not supported",
                    pos,
                ));
            }
            items.push((k, v));
            if !self.eat_op(",") {
                break;
            }
        }
        self.expect_op("}")?;
        self.mk(ExprKind::Dict(items), pos)
    }

    /// `{a, b}` or `{elt for …}` after its first item.
    fn set_display(&mut self, first: Expr, pos: usize) -> EvalResult<Expr> {
        if self.is_kw("for") {
            let comps = self.comprehensions()?;
            self.expect_op("}")?;
            return self.mk(ExprKind::SetComp(Box::new(first), comps), pos);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.is_op("}") {
                break;
            }
            items.push(self.test()?);
        }
        self.expect_op("}")?;
        self.mk(ExprKind::Set(items), pos)
    }

    fn comprehensions(&mut self) -> EvalResult<Vec<Comprehension>> {
        let mut comps = Vec::new();
        while self.eat_kw("for") {
            let target = self.target_list()?;
            if !self.eat_kw("in") {
                return self.syntax_here();
            }
            let iter = self.or_test()?;
            let mut ifs = Vec::new();
            while self.eat_kw("if") {
                ifs.push(self.nested(|p| p.or_test())?);
            }
            comps.push(Comprehension { target, iter, ifs });
        }
        Ok(comps)
    }

    fn target_list(&mut self) -> EvalResult<Target> {
        let first = self.target()?;
        if !self.is_op(",") {
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.is_kw("in") {
                break;
            }
            items.push(self.target()?);
        }
        Ok(Target::Tuple(items))
    }

    fn target(&mut self) -> EvalResult<Target> {
        if self.eat_op("(") {
            let inner = self.nested(|p| p.target_list())?;
            self.expect_op(")")?;
            return Ok(inner);
        }
        if self.eat_op("[") {
            let inner = self.nested(|p| p.target_list())?;
            self.expect_op("]")?;
            return Ok(match inner {
                t @ Target::Tuple(_) => t,
                t => Target::Tuple(vec![t]),
            });
        }
        Ok(Target::Name(self.ident()?))
    }
}
