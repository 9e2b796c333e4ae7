//! `capstan rule [CODE]`.

use super::output::{Failure, print};
use crate::lint::{all_rules, find_rule};
use clap::Args;

#[derive(Args, Debug)]
pub struct RuleArgs {
    /// A rule code (`U004`) or name (`duplicate-link`); omit to list all.
    pub code: Option<String>,
}

pub fn run(a: &RuleArgs) -> Result<i32, Failure> {
    match &a.code {
        None => {
            let mut s = String::new();
            for r in all_rules() {
                s.push_str(&format!(
                    "{}  {:<28} {:<8} {}\n",
                    r.code,
                    r.name,
                    r.severity.as_str(),
                    r.summary()
                ));
            }
            print(&s)?;
            Ok(0)
        }
        Some(c) => match find_rule(c) {
            Some(r) => {
                print(&format!(
                    "# {} {}\n\nSeverity: {}\n\n{}",
                    r.code,
                    r.name,
                    r.severity.as_str(),
                    r.doc
                ))?;
                Ok(0)
            }
            None => Err(Failure::Usage(format!(
                "no rule `{c}` (run `capstan rule` for the list)"
            ))),
        },
    }
}
