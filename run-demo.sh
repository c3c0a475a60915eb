#!/usr/bin/env bash
# The main job: installs what is missing (Debian 12, as root), builds segwave in Release,
# runs the translating hydrofoil (the INMESH report's Figure 8: a foil abruptly put in motion
# beneath a free surface, the grid regenerated at every stage) and Duncan's (1983)
# hydrofoil against the measured wave profile, then the INMESH report's example grids, each drawn
# with `segwave plot`, writing everything under out/demo/<run>/. Idempotent (each run
# directory is rewritten).
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
(( jobs > 2 )) && jobs=2
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target segwave
bin=build/release/cases/segwave
out=out/demo
mkdir -p "$out"

# name | grid arguments | plot arguments: Example 4 (the free-surface case's topology), Example 1
# with and without spacing control, Examples 2 and 3.
runs=(
  "foil_in_rectangle|cases/foil_in_rectangle/foil_in_rectangle.inp|--title|Example 4: foil in a rectangle (free-surface topology)|--layout|11:0:4 10:2:4 9:4:4 12:0:2 1:1:2 2:2:3 3:3:2 4:2:1 8:4:2 5:0:0 6:2:0 7:4:0"
  "c_grid_foil_control|cases/c_grid_foil/c_grid_foil.inp|--title|Example 1: C-grid with spacing control|--layout|1:0:0 2:1:1 3:2:0 4:1:-0.3|--zoom|-0.5|2.0|-0.8|0.8"
  "c_grid_foil_no_control|cases/c_grid_foil/c_grid_foil.inp --no-control|--title|Example 1: C-grid without control|--layout|1:0:0 2:1:1 3:2:0 4:1:-0.3|--zoom|-0.5|2.0|-0.8|0.8"
  "slotted_foil|cases/slotted_foil/slotted_foil.inp|--title|Example 2: C-grid for foil with slot|--layout|1:0:0 2:1:1 3:2:0 4:1:-0.3|--zoom|-0.3|1.5|-0.6|0.6"
  "tri_element|cases/tri_element/tri_element.inp|--title|Example 3: tri-element foil|--layout|$(cat cases/tri_element/tri_element_layout.txt)|--zoom|-0.4|2.0|-0.8|0.8"
)
pngs=()
# The free-surface cases: `segwave run` writes summary.json, free_surface.csv, forces.csv,
# history.csv, fields/*.vtm with grid.pvd (ParaView time series) and the PNGs.
for c in translating_hydrofoil/translating_hydrofoil duncan1983/duncan1983; do
  name=$(basename "$c")
  rm -rf "${out:?}/$name"
  echo "run-demo: segwave run cases/$c.toml --out $out/$name"
  "$bin" run "cases/$c.toml" --out "$out/$name" | tail -n 6
  for p in free_surface forces duncan_comparison; do
    [[ -f "$out/$name/$p.png" ]] && pngs+=("$out/$name/$p.png")
  done
done
for r in "${runs[@]}"; do
  IFS='|' read -r -a f <<<"$r"
  name=${f[0]}
  read -r -a grid_args <<<"${f[1]}"
  plot_args=("${f[@]:2}")
  rm -rf "${out:?}/$name"
  echo "run-demo: segwave grid ${grid_args[*]} --out $out/$name"
  "$bin" grid "${grid_args[@]}" --out "$out/$name" | tail -n 4
  if "$bin" plot "$out/$name" --prefix "$name" "${plot_args[@]}" >/dev/null; then
    pngs+=("$out/$name/${name}_physical.png" "$out/$name/${name}_computational.png")
  else
    echo "run-demo: no pictures for $name (grid outputs are complete)"
  fi
done
echo
echo "run-demo: free-surface runs (summary.json, forces.csv, grid.pvd) and grids (grid.xyz Plot3D, grid.vtm for"
echo "ParaView, quality.json) in $out/<run>/; pictures:"
for p in "${pngs[@]}"; do echo "  $p"; done
