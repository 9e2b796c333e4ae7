//! Evaluate one `${}`-free expression per stdin line; print `str()` or the error class.
use std::io::BufRead;

use capstan::xacro::eval::{EmptyScope, NoSubst, eval_expr, py_str};

fn main() {
    for line in std::io::stdin().lock().lines().map_while(Result::ok) {
        match eval_expr(&line, &EmptyScope, &NoSubst) {
            Ok(v) => println!("{}", py_str(&v)),
            Err(e) => println!("!{}", e.kind.python_name()),
        }
    }
}
