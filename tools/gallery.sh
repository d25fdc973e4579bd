#!/usr/bin/env bash
# The README's demo picture and the gallery (issue 18): automatic cutaways in the legible
# default style (targets framed, highlighted, outlined and labelled first), made by one
# command so they can be made again after any change to the look -- and looked at before they
# are committed. Needs a Release build (build/) and, for the gallery, ../shared/data and
# Debian's assimp-testmodels.
#
#   tools/gallery.sh [OUTDIR]    default OUTDIR: resources/gallery
set -euo pipefail
cd "$(dirname "$0")/.."
B=${CUTAWAY_BUILD_DIR:-build}/app/cutaway/cutaway
OUT=${1:-resources/gallery}
mkdir -p "$OUT"
# The reports (contrast, extent, framing per target) beside the pictures would bloat the
# repository: they go to a temporary folder, printed at the end.
REPORTS=$(mktemp -d)

# The demo: the bundled knee sample's anterior cruciate ligament (README).
"$B" expose resources/knee-sample/knee-sample.mrml --target Model_31_anterior_cruciate_ligament \
  --size 1000x700 -o resources/knee-sample/expose-acl.png --json "$REPORTS/knee-sample-acl.json"
cp resources/knee-sample/expose-acl.png "$OUT/knee-sample-acl.png"

ATLAS=../shared/data/knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml
if [ -f "$ATLAS" ]; then
  # Four deep structures of the real knee atlas (47 parts, 2.1 M triangles).
  for t in Model_31_anterior_cruciate_ligament Model_32_posterior_cruciate_ligament \
    Model_82_medial_meniscus Model_71_popliteal_artery; do
    "$B" expose "$ATLAS" --target "$t" --interactive-cuts --size 800x600 \
      -o "$OUT/knee-atlas-$t.png" --json "$REPORTS/knee-atlas-$t.json"
  done
else
  echo "gallery: $ATLAS not found; the knee atlas pictures are skipped" >&2
fi

ENGINE=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
if [ -f "$ENGINE" ]; then
  # Two inner parts of the 115-part engine: grey CAD parts among grey CAD parts.
  "$B" expose "$ENGINE" --target Piston_123-844_0_Parts_1 --size 800x600 \
    -o "$OUT/engine-piston.png" --json "$REPORTS/engine-piston.json"
  "$B" expose "$ENGINE" --target rod_123-699_0_Parts_1 --size 800x600 \
    -o "$OUT/engine-rod.png" --json "$REPORTS/engine-rod.json"
else
  echo "gallery: $ENGINE not found (apt-get install assimp-testmodels); engine skipped" >&2
fi
echo "gallery: reports in $REPORTS; look at every picture in $OUT before committing it"
