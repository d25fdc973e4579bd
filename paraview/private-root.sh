#!/usr/bin/env bash
# paraview/private-root.sh ROOT: a private ParaView prefix for building and testing the plugin on
# a machine that has python3-vtk9 (which libvtk9-dev, and so the rest of Cutaway, needs) and
# therefore cannot install python3-paraview (Debian 12: python3-paraview Conflicts:
# python3-vtk9, both ship /usr/lib/python3/dist-packages/vtkmodules).
#
# ParaView's CMake config (paraview-dev) imports Python targets whose files python3-paraview
# holds, and pvbatch's Python needs its vtkmodules (VTK 9.2) and paraview packages. So this
# script takes python3-paraview's .deb (apt's cache, or `apt-get download`; its version must be
# the installed paraview's exactly), unpacks it with dpkg-deb -x into ROOT (nothing is
# installed), and makes ROOT/usr a prefix ParaView's config accepts:
#   ROOT/usr/lib/python3/dist-packages     python3-paraview's files (real)
#   ROOT/usr/lib/<arch>/vtk/hierarchy      python3-paraview's wrapping hierarchy files (real)
#   ROOT/usr/lib/<arch>/cmake/paraview-5.11  a copy of paraview-dev's config (a copy, not a
#                                          link: its *-targets.cmake compute their prefix from
#                                          their own real path, and check that files exist)
#   everything else                        symbolic links to /usr's files
# Then: cmake -DParaView_DIR=ROOT/usr/lib/<arch>/cmake/paraview-5.11, and pvbatch with
# PYTHONPATH=ROOT/usr/lib/python3/dist-packages (paraview/tests/CMakeLists.txt sets it).
# Prints ParaView_DIR on its last line. Run again, it starts over (ROOT is its own).
set -euo pipefail
root=${1:?usage: private-root.sh ROOT}
arch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || gcc -print-multiarch)
fail() { echo "private-root.sh: $*" >&2; exit 1; }

version=$(dpkg-query -W -f='${Version}' paraview 2>/dev/null) ||
  fail "the paraview package is not installed (apt-get install paraview-dev)"
[ -n "$version" ] || fail "the paraview package is not installed (apt-get install paraview-dev)"
config=/usr/lib/$arch/cmake/paraview-5.11
[ -f "$config/paraview-config.cmake" ] ||
  fail "$config/paraview-config.cmake is missing (apt-get install paraview-dev)"

# The .deb: apt's cache (the version's file name: an epoch's ':' is '%3a' there), else download.
deb=/var/cache/apt/archives/python3-paraview_${version//:/%3a}_$(dpkg --print-architecture).deb
if [ ! -f "$deb" ]; then
  mkdir -p "$root.download"
  (cd "$root.download" && apt-get download "python3-paraview=$version") ||
    fail "cannot download python3-paraview=$version (apt-get update?)"
  deb=$(ls "$root.download"/python3-paraview_*.deb | head -n 1)
fi
got=$(dpkg-deb -f "$deb" Version)
[ "$got" = "$version" ] ||
  fail "$deb is python3-paraview $got, the installed paraview is $version: they must be the same build"

rm -rf "$root"
mkdir -p "$root"
dpkg-deb -x "$deb" "$root"
[ -f "$root/usr/lib/python3/dist-packages/paraview/simple.py" ] ||
  fail "$deb has no usr/lib/python3/dist-packages/paraview/simple.py"

# link_missing DIR: in ROOT/DIR, a link to each entry of /DIR that ROOT/DIR does not have. Only
# these folders, never recursively: python3-paraview's lib/python3/dist-packages must not get
# python3-vtk9's files (vtkmodules/*.cpython-311-*.so would be imported before ParaView's
# vtkmodules/*.so and load VTK 9.1 into pvbatch: a crash).
link_missing() {
  local entry
  mkdir -p "$root/$1"
  for entry in "/$1"/* "/$1"/.[!.]*; do
    [ -e "$entry" ] || [ -L "$entry" ] || continue
    [ -e "$root/$1/${entry##*/}" ] || [ -L "$root/$1/${entry##*/}" ] ||
      ln -s "$entry" "$root/$1/${entry##*/}"
  done
}
mkdir -p "$root/usr/lib/$arch/cmake"
cp -r "$config" "$root/usr/lib/$arch/cmake/paraview-5.11"
for dir in usr usr/bin usr/share usr/lib "usr/lib/$arch" "usr/lib/$arch/cmake"; do
  link_missing "$dir"
done
echo "private-root.sh: python3-paraview $version unpacked into $root" >&2
echo "$root/usr/lib/$arch/cmake/paraview-5.11"
