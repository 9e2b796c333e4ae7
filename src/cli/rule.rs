//! `capstan rule [CODE]`.

use super::output::{Failure, print};
use crate::lint::{all_rules, find_rule, rules_markdown};
use clap::{Args, ValueEnum};

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RuleFormat {
    #[default]
    Text,
    /// Every rule's documentation as docs/rules.md.
    Markdown,
}

#[derive(Args, Debug)]
pub struct RuleArgs {
    /// A rule code (`U004`) or name (`duplicate-link`); omit to list all.
    pub code: Option<String>,
    #[arg(long, value_enum, default_value_t)]
    pub format: RuleFormat,
}

pub fn run(a: &RuleArgs) -> Result<i32, Failure> {
    if a.format == RuleFormat::Markdown && a.code.is_none() {
        print(&rules_markdown())?;
        return Ok(0);
    }
    match &a.code {
        None => {
            let mut s = String::new();
            for r in all_rules() {
                s.push_str(&format!(
                    "{}  {:<30} {:<8} {:<7} {}\n",
                    r.code,
                    r.name,
                    r.severity().as_str(),
                    r.status().as_str(),
                    r.summary()
                ));
            }
            print(&s)?;
            Ok(0)
        }
        Some(c) => match find_rule(c) {
            Some(r) => {
                print(&format!(
                    "# {} {}\n\nSeverity: {} · status: {}\n\n{}\n\n{}\n\n{}",
                    r.code,
                    r.name,
                    r.severity().as_str(),
                    r.status().as_str(),
                    r.effects(),
                    r.consumers(),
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
