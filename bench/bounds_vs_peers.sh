#!/usr/bin/env bash
# isect's bounding volumes against scipy (Qhull), trimesh, Open3D and cyminiball, side by side
# on the shared meshes. Makes its own venv (bench/.venv-peers, gitignored) with the peers,
# builds isect into it (maturin, release), and runs bench/bounds_vs_peers.py single-threaded.
# Open3D and cyminiball are optional: if a wheel is missing the bench says so and goes on.
#   bench/bounds_vs_peers.sh [--quick] [--meshes DIR] [--only NAME,...]
set -euo pipefail
cd "$(dirname "$0")/.."
V=bench/.venv-peers
if [ ! -x "$V/bin/python" ]; then
  python3 -m venv "$V"
fi
"$V/bin/python" -m pip install -q --upgrade pip >/dev/null
"$V/bin/python" -m pip install -q "maturin>=1.5,<2" "numpy>=1.21" scipy trimesh networkx
"$V/bin/python" -m pip install -q open3d \
  || echo "open3d: not installable here (no wheel for this Python/platform); the bench runs without it"
if ! "$V/bin/python" -c "import open3d" >/dev/null 2>&1; then
  echo "open3d: installed but not importable: $("$V/bin/python" -c "import open3d" 2>&1 | tail -1)"
  echo "        (on Debian/Ubuntu it needs libusb: apt-get install libusb-1.0-0); the bench runs without it"
fi
"$V/bin/python" -m pip install -q cyminiball >/dev/null 2>&1 \
  || echo "cyminiball: not installable here (its sdist does not build against NumPy 2); the bench runs without it"
(cd crates/isect-py && VIRTUAL_ENV="$PWD/../../$V" "../../$V/bin/maturin" develop --release -q)
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 RAYON_NUM_THREADS=1
exec "$V/bin/python" bench/bounds_vs_peers.py "$@"
