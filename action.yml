name: capstan lint
description: Lint URDF and xacro robot descriptions with capstan; findings appear as pull-request annotations.
branding:
  icon: anchor
  color: orange
inputs:
  args:
    description: Arguments after `capstan` (default lints the repository with GitHub annotations).
    required: false
    default: lint --format github
  sarif:
    description: Also write SARIF to this file (for github/codeql-action/upload-sarif); empty to skip.
    required: false
    default: ''
runs:
  using: composite
  steps:
    - name: Install capstan (the same `cargo install --path .` the README uses)
      shell: bash
      run: cargo install --locked --path "$GITHUB_ACTION_PATH" --root "$RUNNER_TEMP/capstan"
    - name: Write SARIF
      if: inputs.sarif != ''
      shell: bash
      run: '"$RUNNER_TEMP/capstan/bin/capstan" lint --format sarif --exit-zero > "${{ inputs.sarif }}"'
    - name: Lint
      shell: bash
      run: '"$RUNNER_TEMP/capstan/bin/capstan" ${{ inputs.args }}'
