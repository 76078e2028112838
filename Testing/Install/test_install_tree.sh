#!/usr/bin/env bash
# The install.tree test (see CMakeLists.txt here): installs the build into a temporary
# prefix, moves the prefix elsewhere, and uses every installed part from there. Fails on
# the first part that does not work, naming it. With HT_CHECK_PREFIX set, checks that tree
# instead of installing (scripts/package-deb.sh: the unpacked .deb).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$HT_WORK_DIR"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "install.tree FAILED: $*"; exit 1; }
# Nothing may come from the build tree or the caller's environment.
unset LD_LIBRARY_PATH PYTHONPATH PV_PLUGIN_PATH PV_PLUGIN_CONFIG_FILE

step() { echo "--- $* ($(( SECONDS ))s)"; }
if [ -n "${HT_CHECK_PREFIX:-}" ]; then
  prefix="$HT_CHECK_PREFIX"
else
  step "cmake --install into $work/staged, then moved to $work/prefix"
  "$HT_CMAKE" --install "$HT_BUILD_DIR" --prefix "$work/staged" >"$work/install.log" 2>&1 ||
    { tail -n 20 "$work/install.log"; fail "cmake --install"; }
  mv "$work/staged" "$work/prefix"
  prefix="$work/prefix"
fi
for path in "$HT_INSTALL_BINDIR/harmonic-transfer" "$HT_INSTALL_PLUGIN" \
  "$HT_INSTALL_PYTHON/harmonictransfer/__init__.py"; do
  [ -e "$prefix/$path" ] || fail "$path is not installed"
done
config="$(find "$prefix" -name HarmonicTransferConfig.cmake)"
[ -n "$config" ] || fail "no HarmonicTransferConfig.cmake"
[ -n "$(find "$prefix" -name CotangentStiffness.h)" ] || fail "the core's headers are not installed"

step "run paths: every installed ELF file's entries are relative to \$ORIGIN"
while IFS= read -r -d '' file; do
  head -c 4 "$file" | grep -q ELF || continue
  runpath="$(readelf -d "$file" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]/\2/p')"
  IFS=: read -r -a entries <<<"$runpath"
  for entry in "${entries[@]}"; do
    case "$entry" in
      '$ORIGIN'*) ;;
      *) fail "${file#"$prefix"/} has the run path entry $entry" ;;
    esac
  done
done < <(find "$prefix" -type f \( -name '*.so*' -o -perm -u+x \) -print0)

# Our libraries as the dynamic loader resolves them for a file: all inside the prefix.
check_resolved() {
  local file="$1" line
  ldd "$file" >"$work/ldd.txt" 2>&1 || fail "ldd ${file#"$prefix"/}"
  if grep -q "not found" "$work/ldd.txt"; then
    grep "not found" "$work/ldd.txt"
    fail "${file#"$prefix"/} has unresolved libraries"
  fi
  while read -r line; do
    case "$line" in
      *"=> $prefix/"*) ;;
      *) fail "${file#"$prefix"/} resolves $line outside the prefix" ;;
    esac
  done < <(grep "libHarmonicTransfer" "$work/ldd.txt")
}
check_resolved "$prefix/$HT_INSTALL_BINDIR/harmonic-transfer"
check_resolved "$prefix/$HT_INSTALL_PLUGIN"

step "pvpython: import harmonictransfer (without the plugin)"
PYTHONPATH="$prefix/$HT_INSTALL_PYTHON" HT_PREFIX="$prefix" \
  "$HT_PVPYTHON" "$here/check_installed.py" module || fail "the installed Python package"

step "pvpython: LoadPlugin and an HT Tetrahedralize proxy"
HT_PREFIX="$prefix" HT_PLUGIN="$prefix/$HT_INSTALL_PLUGIN" \
  "$HT_PVPYTHON" "$here/check_installed.py" plugin || fail "the installed plugin"

step "the installed CLI on $(basename "$HT_SURFACE")"
"$prefix/$HT_INSTALL_BINDIR/harmonic-transfer" parameterize --input "$HT_SURFACE" \
  --output "$work/cli" --map harmonic >"$work/cli.log" 2>&1 ||
  { tail -n 20 "$work/cli.log"; fail "harmonic-transfer parameterize"; }
for file in volume.vtu cuboid.vtu patches.vtp report.json; do
  [ -s "$work/cli/$file" ] || fail "the CLI wrote no $file"
done

step "C++ programs with find_package(HarmonicTransfer COMPONENTS Filters)"
"$HT_CMAKE" -S "$here/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$HT_CXX" -DCMAKE_PREFIX_PATH="$prefix" >"$work/consumer.log" 2>&1 ||
  { tail -n 30 "$work/consumer.log"; fail "configuring the consumer"; }
"$HT_CMAKE" --build "$work/consumer" >>"$work/consumer.log" 2>&1 ||
  { tail -n 30 "$work/consumer.log"; fail "building the consumer"; }
check_resolved "$work/consumer/consumer"
"$work/consumer/consumer" || fail "the consumer's checks"
check_resolved "$work/consumer/consumer_filters"
"$work/consumer/consumer_filters" || fail "the Filters consumer's checks"

step "done"
echo "install.tree ok: $prefix"
