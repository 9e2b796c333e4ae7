//! Evaluate xacro text from the command line: `cargo run --example xeval -- '${1+2}'`.
use capstan::xacro::eval::{EmptyScope, NoSubst, eval_text, py_str};

fn main() {
    for arg in std::env::args().skip(1) {
        match eval_text(&arg, &EmptyScope, &NoSubst) {
            Ok(v) => println!("{} ({})", py_str(&v), v.type_name()),
            Err(e) => println!("error: {} [{}]", e, e.kind.python_name()),
        }
    }
}
