#!/usr/bin/env bash
# ctest package_deb (tests/package/CMakeLists.txt): make the .deb with cpack, unpack it into a
# temporary root (dpkg-deb -x, no installation) and run what it holds from there: the CLI's
# version and `info` on the packaged knee sample, the studio's version, `import cutaway` in
# /usr/bin/python3. Exits non-zero naming the first check that fails.
#
#   tests/package/check_deb.sh BUILD_DIR VERSION WORK_DIR
set -euo pipefail
build=$(realpath "$1")
version=$2
work=$3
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
echo "package_deb: the unpacked package runs"
