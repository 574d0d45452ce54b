#!/usr/bin/env bash
# check_package.sh BUILD_DIR PREFIX RESOURCE_DIR: builds the .deb from BUILD_DIR with cpack
# into a temporary folder, checks what it holds and its control fields, extracts it and runs
# the installed programs on the installed resources. PREFIX is the package's install prefix,
# RESOURCE_DIR the folder core looks in when installed (NESY_INSTALLED_RESOURCE_DIR).
# Exit 0 when every check passes.
set -euo pipefail

usage="usage: check_package.sh BUILD_DIR PREFIX RESOURCE_DIR"
build=${1:?$usage}
prefix=${2:?$usage}
resources=${3:?$usage}
prefix=${prefix#/}  # the paths in the archive are ./usr/...

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# cpack installs from the build folder, so the programs and icons must be built already.
echo "== cpack -G DEB"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/out" >"$tmp/cpack.log" 2>&1 || {
  cat "$tmp/cpack.log" >&2
  echo "FAIL: cpack" >&2
  exit 1
}
debs=("$tmp"/out/nesyplan_*.deb)
[ -f "${debs[0]}" ] || { echo "FAIL: no nesyplan_*.deb in $tmp/out" >&2; ls -R "$tmp/out" >&2; exit 1; }
deb=${debs[0]}
echo "package: $(basename "$deb")"

echo "== contents"
dpkg-deb -c "$deb" | awk '{print $NF}' | sed 's|^\./||' >"$tmp/contents"
for path in \
  bin/nesyplan \
  bin/nesyplan-operator \
  share/applications/nesyplan-operator.desktop \
  share/icons/hicolor/scalable/apps/nesyplan.svg \
  share/icons/hicolor/48x48/apps/nesyplan.png \
  share/icons/hicolor/128x128/apps/nesyplan.png \
  share/icons/hicolor/256x256/apps/nesyplan.png \
  share/mime/packages/nesyplan-session.xml \
  share/nesyplan/domains/blocksworld.pddl \
  share/nesyplan/domains/examples/stack.pddl \
  share/nesyplan/scenes/stack.scene.json \
  share/nesyplan/scenes/pickplace.scene.json \
  share/nesyplan/scenes/rearrange.scene.json \
  share/nesyplan/prompts/formulate.txt \
  share/nesyplan/robot/dual_ur5e.urdf; do
  grep -qxF "$prefix/$path" "$tmp/contents" || fail "the package lacks /$prefix/$path"
done

echo "== control fields"
[ "$(dpkg-deb -f "$deb" Package)" = nesyplan ] || fail "Package is not nesyplan"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
[ -n "$depends" ] || fail "Depends is empty"
# dpkg-shlibdeps ran: the linked Qt and C++ runtime are there, next to what is opened at run time.
tr ',' '\n' <<<"$depends" | sed 's/^ *//; s/ .*//' >"$tmp/depends"
for dep in libqt6widgets6 libstdc++6 libcurl4 libssl3 libqt6svg6; do
  grep -qxF "$dep" "$tmp/depends" || fail "Depends lacks $dep"
done
[ -n "$(dpkg-deb -f "$deb" Maintainer)" ] || fail "Maintainer is empty"
[ "$(dpkg-deb -f "$deb" Section)" = science ] || fail "Section is not science"

echo "== desktop entry and MIME type"
root="$tmp/root"
dpkg-deb -x "$deb" "$root"
desktop="$root/$prefix/share/applications/nesyplan-operator.desktop"
grep -qx 'Exec=nesyplan-operator %f' "$desktop" || fail "desktop entry: Exec"
grep -qx 'Icon=nesyplan' "$desktop" || fail "desktop entry: Icon"
grep -qx 'MimeType=application/x-nesyplan-session;' "$desktop" || fail "desktop entry: MimeType"
# desktop-file-utils and shared-mime-info: packaging/install-deps.sh installs them.
desktop-file-validate "$desktop" || fail "desktop-file-validate"
mkdir -p "$tmp/mime/packages"
cp "$root/$prefix/share/mime/packages/nesyplan-session.xml" "$tmp/mime/packages/"
update-mime-database "$tmp/mime" >"$tmp/mime.log" 2>&1 || { cat "$tmp/mime.log" >&2; fail "update-mime-database"; }
grep -qx 'application/x-nesyplan-session:\*\.nesy' "$tmp/mime/globs" || fail "MIME: *.nesy is not application/x-nesyplan-session"
file -b --mime-type "$root/$prefix/share/icons/hicolor/48x48/apps/nesyplan.png" | grep -qx image/png ||
  fail "the 48x48 icon is not a PNG"

echo "== the installed programs, on the installed resources"
# Installed, the programs look in RESOURCE_DIR: the package must put resources/ there.
[ "$resources" = "/$prefix/share/nesyplan" ] ||
  fail "the programs look for resources in $resources, the package installs them in /$prefix/share/nesyplan"
# NESY_RESOURCES: the binaries look in /$prefix/share/nesyplan, which is not this copy.
export NESY_RESOURCES="$root/$prefix/share/nesyplan"
export XDG_RUNTIME_DIR="$tmp/xdg" HOME="$tmp/home"
mkdir -p "$HOME" && mkdir -m 0700 "$XDG_RUNTIME_DIR"
bin="$root/$prefix/bin"
"$bin/nesyplan" --version >"$tmp/version" || fail "nesyplan --version"
"$bin/nesyplan" check "$NESY_RESOURCES/domains/blocksworld.pddl" "$NESY_RESOURCES/domains/examples/stack.pddl" ||
  fail "nesyplan check on the installed example"
"$bin/nesyplan" plan "$NESY_RESOURCES/domains/blocksworld.pddl" "$NESY_RESOURCES/domains/examples/stack.pddl" \
  --plan-file "$tmp/stack.plan" >/dev/null || fail "nesyplan plan on the installed example"
"$bin/nesyplan-operator" --help >"$tmp/help" || fail "nesyplan-operator --help"
grep -q -- '--screenshot' "$tmp/help" || fail "nesyplan-operator --help does not list --screenshot"
# The window on an installed scene: reads the installed robot model and meshes.
"$bin/nesyplan-operator" --scene "$NESY_RESOURCES/scenes/stack.scene.json" --screenshot "$tmp/window.png" ||
  fail "nesyplan-operator --scene (installed) --screenshot"
[ -s "$tmp/window.png" ] || fail "no screenshot from the installed nesyplan-operator"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all package checks passed"
