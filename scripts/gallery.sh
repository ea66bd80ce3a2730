#!/usr/bin/env bash
# Regenerates the README gallery (docs/gallery/*.png): geode meshes the bundled sample models,
# writes its HTML report of each (--report), and headless Chromium screenshots the top of every
# report (the 3D view of the boundary coloured by scaled Jacobian, and the summary).
# Needs a build (build/cli/geode, build/models; scripts/setup.sh makes both) and chromium
# (scripts/deps.sh installs it). Python's PIL (python3-pil), if present, shrinks the PNGs.
#   scripts/gallery.sh     # GEODE_BUILD_DIR=build; GALLERY_HEXES=20000 for the assembly, as in the
#                          # README walkthrough; ASSEMBLY_REPORT=build/assembly3.html reuses the
#                          # walkthrough's report instead of meshing the assembly again
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${GEODE_BUILD_DIR:-build}
GEODE=$BUILD/cli/geode
MODELS=$BUILD/models
OUT=docs/gallery
HEXES=${GALLERY_HEXES:-20000}
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
[ -x "$GEODE" ] || { echo "gallery: $GEODE missing: build first (scripts/setup.sh)" >&2; exit 1; }
GEODE=$(realpath "$GEODE")
[ -n "$CHROMIUM" ] || { echo "gallery: chromium missing (scripts/deps.sh installs it)" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT"

shoot() {  # shoot NAME: $WORK/NAME.html -> $OUT/NAME.png
  "$CHROMIUM" --headless --no-sandbox --hide-scrollbars --window-size=1100,820 \
    --virtual-time-budget=10000 --enable-unsafe-swiftshader --user-data-dir="$WORK/profile" \
    --screenshot="$WORK/$1.png" "file://$(realpath "$WORK/$1.html")" 2>/dev/null
  /usr/bin/python3 - "$WORK/$1.png" "$OUT/$1.png" <<'EOF'
import shutil, sys
try:
    from PIL import Image
except ImportError:  # no PIL: the full-size screenshot
    shutil.copy(sys.argv[1], sys.argv[2]); sys.exit(0)
im = Image.open(sys.argv[1]).convert("RGB")
im = im.resize((im.width * 3 // 4, im.height * 3 // 4), Image.LANCZOS)
im.quantize(colors=128, method=Image.MEDIANCUT).save(sys.argv[2], optimize=True)
EOF
  echo "gallery: $OUT/$1.png" >&2
}

# The three-part sample assembly, all hexes (block mapped, boss swept, base by Geode; conformal).
if [ -n "${ASSEMBLY_REPORT:-}" ]; then
  cp "$ASSEMBLY_REPORT" "$WORK/assembly3.html"
else
  "$GEODE" mesh "$MODELS/assembly3.step" -o "$WORK/assembly3.exo" --hexes "$HEXES" \
    --report "$WORK/assembly3.html" --quiet
fi
shoot assembly3
# A cylinder, all hexes.
"$GEODE" mesh "$MODELS/cylinder.step" -o "$WORK/cylinder.exo" --hexes 3000 \
  --report "$WORK/cylinder.html" --quiet
shoot cylinder
# The quad mesh of the faces of the plate with a hole.
"$GEODE" surface "$MODELS/box_hole.step" -o "$WORK/box_hole_surface.vtu" --hexes 4000 \
  --report "$WORK/box_hole_surface.html" --quiet
shoot box_hole_surface
# The 26-hex transition template of the necklace hexes.
(cd "$WORK" && "$GEODE" debug template -o template.vtu >/dev/null &&
  "$GEODE" quality template.vtu --report template.html --quiet)
shoot template
ls -l "$OUT"/*.png >&2
