#!/usr/bin/env bash
# Looks for new counterexamples: runs the Rust test suite (release build) ROUNDS times
# (default 5), each with a fresh random proptest seed, and stops at the first failure,
# printing the seed that reproduces it (PROPTEST_RNG_SEED=<seed> cargo test --release ...).
# scripts/test.sh, the CI command, uses one fixed seed so that its verdict is repeatable.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-5}"
for ((i = 1; i <= rounds; i++)); do
  seed=$(od -An -N8 -tu8 /dev/urandom | tr -d ' ')
  echo "== round $i/$rounds: PROPTEST_RNG_SEED=$seed"
  if ! PROPTEST_RNG_SEED="$seed" cargo test -q --release --workspace --exclude isect-py; then
    echo "FAILED with PROPTEST_RNG_SEED=$seed"
    exit 1
  fi
done
echo "soak: $rounds rounds passed"
