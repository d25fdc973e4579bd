#!/usr/bin/env bash
# ctest package_deb (tests/package/CMakeLists.txt): make the .deb with cpack, unpack it into a
# temporary root (dpkg-deb -x, no installation) and run what it holds from there: the CLI's
# version and `info` on the packaged knee sample, the studio's version, `import cutaway` in
# /usr/bin/python3. With `paraview` (a CUTAWAY_PARAVIEW build) also the second package,
# cutaway-paraview: the plugin in ParaView's plugin folder, loaded in pvpython from the
# unpacked root when pvpython is installed. Exits non-zero naming the first check that fails.
#
#   tests/package/check_deb.sh BUILD_DIR VERSION WORK_DIR [paraview]
set -euo pipefail
build=$(realpath "$1")
version=$2
work=$3
with_paraview=${4:-}
fail() {
  echo "package_deb: $*" >&2
  exit 1
}

SECONDS=0
(cd "$build" && cpack -G DEB --config CPackConfig.cmake) > "$build/cpack.log" 2>&1 ||
  { tail -30 "$build/cpack.log"; fail "cpack failed (log: $build/cpack.log)"; }
deb="$build/cutaway_${version}_$(dpkg --print-architecture).deb"
[ -f "$deb" ] || fail "cpack made no $deb"
echo "package_deb: $deb, $(stat -c %s "$deb") bytes, cpack ${SECONDS} s"

# The control fields: the project's version, dependencies found by dpkg-shlibdeps (VTK, Qt)
# and the declared Python ones.
info=$(dpkg-deb -f "$deb" Package Version Depends)
echo "$info"
grep -qx "Package: cutaway" <<<"$info" || fail "the package is not named cutaway"
grep -qx "Version: $version" <<<"$info" || fail "the package's version is not $version"
for dependency in libvtk9.1 libqt5widgets5 python3-vtk9; do
  grep -q "$dependency" <<<"$info" || fail "Depends names no $dependency"
done

rm -rf "$work"
mkdir -p "$work"
root="$work/root"
dpkg-deb -x "$deb" "$root"
for path in usr/bin/cutaway usr/bin/cutaway-studio usr/share/applications/cutaway-studio.desktop \
  usr/lib/python3/dist-packages/cutaway/__init__.py usr/share/cutaway/knee-sample/knee-sample.mrml \
  usr/share/doc/cutaway/copyright; do
  [ -e "$root/$path" ] || fail "the package has no /$path"
done
[ ! -e "$root/usr/include" ] || fail "the package holds headers (the development component)"
grep -qx "Exec=cutaway-studio %f" "$root/usr/share/applications/cutaway-studio.desktop" ||
  fail "the desktop entry does not run cutaway-studio"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$root/usr/share/applications/cutaway-studio.desktop"
fi

out=$("$root/usr/bin/cutaway" --version)
[ "$out" = "cutaway $version" ] || fail "cutaway --version says '$out', not 'cutaway $version'"
out=$("$root/usr/bin/cutaway-studio" --version)
[ "$out" = "cutaway-studio $version" ] || fail "cutaway-studio --version says '$out'"
sample="$root/usr/share/cutaway/knee-sample"
parts=$(find "$sample/Data" -name '*.vtp' | wc -l)
out=$("$root/usr/bin/cutaway" info "$sample/knee-sample.mrml")
echo "$out" | tail -1
echo "$out" | tail -1 | grep -q "^$parts parts (" ||
  fail "cutaway info names not the sample's $parts parts"

packaged="$root/usr/lib/python3/dist-packages"
out=$(cd "$work" && PYTHONPATH="$packaged" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -c \
  "import cutaway, vtk; f = cutaway.vtkCwCutFilter(); print(cutaway.__file__, cutaway.__version__)")
echo "$out"
[[ "$out" == "$packaged/cutaway/__init__.py $version" ]] ||
  fail "import cutaway did not load the packaged module $version"

if [ "$with_paraview" = paraview ]; then
  pvdeb="$build/cutaway-paraview_${version}_$(dpkg --print-architecture).deb"
  [ -f "$pvdeb" ] || fail "cpack made no $pvdeb"
  echo "package_deb: $pvdeb, $(stat -c %s "$pvdeb") bytes"
  info=$(dpkg-deb -f "$pvdeb" Package Version Depends)
  echo "$info"
  grep -qx "Package: cutaway-paraview" <<<"$info" || fail "the plugin's package is not cutaway-paraview"
  grep -qx "Version: $version" <<<"$info" || fail "the plugin's package's version is not $version"
  grep -q "paraview" <<<"$(grep '^Depends' <<<"$info")" || fail "cutaway-paraview depends on no paraview"
  if dpkg-deb -f "$deb" Depends | grep -q paraview; then
    fail "the cutaway package depends on paraview (only cutaway-paraview may)"
  fi
  pvroot="$work/paraview-root"
  dpkg-deb -x "$pvdeb" "$pvroot"
  plugin=$(cd "$pvroot" && find usr -name CutawayParaView.so)
  [ -n "$plugin" ] || fail "cutaway-paraview holds no CutawayParaView.so"
  echo "package_deb: /$plugin"
  case "$plugin" in
    usr/lib/*/paraview-*/plugins/CutawayParaView/CutawayParaView.so) ;;
    *) fail "the plugin is not in ParaView's plugin folder (/$plugin)" ;;
  esac
  # pvpython: python3-paraview's, or the one unpacked from it (CUTAWAY_PVPYTHON, with its
  # dist-packages in CUTAWAY_PARAVIEW_PYTHONPATH: cmake/CutawayParaView.cmake).
  pvpython=${CUTAWAY_PVPYTHON:-$(command -v pvpython || true)}
  if [ -n "$pvpython" ] && [ -x "$pvpython" ]; then
    # A sphere less an overlapping one, through the packaged plugin's Cutaway Cut.
    out=$(cd "$work" && PYTHONPATH=${CUTAWAY_PARAVIEW_PYTHONPATH:-${PYTHONPATH:-}} \
      "$pvpython" --force-offscreen-rendering -c "
from paraview.simple import *
LoadPlugin('$pvroot/$plugin', remote=False, ns=globals())
part = Sphere(ThetaResolution=32, PhiResolution=32)
tool = Sphere(Center=[0.5, 0, 0], ThetaResolution=32, PhiResolution=32)
cut = CutawayCut(Input=part, CuttingVolume=tool)
cut.UpdatePipeline()
print('cut', cut.GetDataInformation().GetNumberOfCells())" 2>&1) ||
      { echo "$out"; fail "pvpython could not load /$plugin"; }
    echo "$out" | tail -1
    grep -Eq "^cut [1-9][0-9]*$" <<<"$(tail -1 <<<"$out")" ||
      fail "pvpython's Cutaway Cut from /$plugin gave no cut"
  else
    echo "package_deb: SKIPPED: pvpython is not installed; the plugin was not loaded"
  fi
fi
echo "package_deb: the unpacked package runs"
