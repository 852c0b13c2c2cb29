#!/usr/bin/env bash
# Runs every test of aviator-neck: formatting, lints, the packaged FMU, Rust unit and integration
# tests, the Python host tests (fmpy, libcosimpy, OpenSim cross-checks) and the valgrind check.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

step() { echo; echo "=== $*"; }
step "cargo fmt --check"
cargo fmt --all -- --check
step "cargo clippy -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
step "cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace
step "package the FMU (target/fmu/AviatorNeck.fmu)"
if [ -f fmu-build/src/main.rs ] && grep -q "fn main" fmu-build/src/main.rs && [ -d src/fmi ]; then
  cargo run --release -q -p fmu-build
  # ElbowFatigue.fmu from the library just built (tests/fmi_elbow.rs, tests/python/test_fmpy.py)
  cargo run --release -q -p fmu-build -- --model elbow --no-build
  # A user's own model (docs/own-model.md; tests/fmi_osim_task.rs, tests/python/test_fmpy_own_model.py)
  cargo run --release -q -p fmu-build -- --osim data/arm26/arm26.osim \
    --config examples/own-model/arm26.toml --no-build
fi
step "cargo test"
cargo test --workspace --release
if compgen -G "tests/python/test_*.py" >/dev/null; then
  step "pytest"
  .venv/bin/python -m pytest -q tests/python
fi
if [ -f tests/valgrind.sh ]; then
  step "valgrind memcheck"
  bash tests/valgrind.sh
fi
step "stand-alone clone: no reference outside the repository, the FMU packages from a clone alone"
bash scripts/standalone_check.sh
echo
echo "all tests passed"
