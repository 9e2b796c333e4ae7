//! The driver: what a run of the command line needs around the library's
//! stages. [`session`] holds a run's state and the steps every command
//! shares (read, expand, parse, read the robot, analyse, lint); [`config`]
//! reads `capstan.toml`; [`discover`] walks the paths to lint. The stages
//! below (readers, analysis, lint, writers) never import the driver.

pub mod config;
pub mod discover;
pub mod session;
