#!/usr/bin/env bash
# Runs every test of isect, Rust and Python, on a fresh machine: only cargo and python3 are
# assumed. Creates .venv (maturin, numpy, pytest; scipy and trimesh for the bounding-volume
# tests), builds the extension into it, and runs
# fmt, clippy, cargo test and pytest.
set -euo pipefail
cd "$(dirname "$0")/.."

# Property tests draw from a fixed seed here, so that this command gives the same verdict on
# every run and machine; scripts/soak.sh runs them with fresh random seeds and more cases to
# look for new counterexamples. Set PROPTEST_RNG_SEED yourself to pick another seed.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261215}"

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo test"
cargo test --workspace --exclude isect-py

echo "== python"
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
.venv/bin/python -m pip install -q "maturin>=1.5,<2" "numpy>=1.21" pytest scipy trimesh
(cd crates/isect-py && ../../.venv/bin/maturin develop --release -q)
.venv/bin/python -m pytest -q crates/isect-py/tests
