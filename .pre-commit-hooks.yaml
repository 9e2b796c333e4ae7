# pre-commit hooks for robot description repositories.
# pre-commit builds this repository with `cargo install --path .`, the same
# binary the README installs.
- id: capstan-lint
  name: capstan lint
  description: Check URDF and xacro robot descriptions (structure, physics, meshes, transmissions, tendons).
  entry: capstan lint
  language: rust
  files: '\.(urdf|xacro)$'
  require_serial: false
