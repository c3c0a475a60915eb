#!/usr/bin/env bash
# The main job: installs what is missing (Debian 12, as root), builds segwave in Release
# and runs the richest grid case available, writing its outputs under out/demo/.
# Idempotent; quick when everything is already built.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target segwave
bin=build/release/cases/segwave
out=out/demo
mkdir -p "$out"

# The richest grid case present: the seed's C-grid or foil-in-rectangle examples when
# they exist, else the quarter annulus.
case_input=""
for c in cases/foil_in_rectangle/*.inp cases/c_grid_foil/*.inp cases/quarter_annulus/quarter_annulus.toml; do
  if [[ -f "$c" ]]; then case_input="$c"; break; fi
done
echo "run-demo: segwave grid $case_input --out $out/grid"
"$bin" grid "$case_input" --out "$out/grid"
if [[ -f postprocess/scripts/plot_grid.py ]] && /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 postprocess/scripts/plot_grid.py "$out/grid" || echo "run-demo: plotting failed (grid outputs are complete)"
fi
echo
echo "run-demo: outputs in $out/grid:"
ls -1 "$out/grid" | sed 's/^/  /'
echo "Open $out/grid/grid.vtm in ParaView; grid.xyz is Plot3D (2D multi-block, formatted)."
