#!/usr/bin/env bash
# Builds everything and runs every test: formatting, lints, the Rust tests, then the Python
# package's tests in a virtual environment of their own. CI runs exactly this (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."

# The tests that read the team's shared data (shared/data beside the repository, or
# $HPR_SHARED_DATA) pass without it, each logging here that it skipped; the count ends the run.
export HPR_SKIP_LOG="$PWD/target/skipped-for-shared-data.txt"
mkdir -p target
: >"$HPR_SKIP_LOG"

echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== cargo test"
cargo test --workspace --exclude hpr-python --locked
if [ -x scripts/python-tests.sh ]; then
  echo "== python tests"
  scripts/python-tests.sh
fi
echo "== the recorded RocketPy references hold together (no RocketPy needed)"
target/python-tests-venv/bin/python -m pytest -q -p no:cacheprovider validation/rocketpy/test_references.py

skipped=$(wc -l <"$HPR_SKIP_LOG")
echo "== $skipped tests skipped for want of the shared data (${HPR_SHARED_DATA:-../shared/data})"
sed 's/^/   /' "$HPR_SKIP_LOG"
# CI runs with the shared data beside the clone: there, a skip means a test that did not run.
if [ -n "${CI:-}" ] && [ "$skipped" -gt 0 ]; then
  exit 1
fi
