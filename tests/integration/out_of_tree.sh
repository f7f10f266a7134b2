#!/usr/bin/env bash
# out_of_tree.sh BUILD_DIR SOURCE_DIR WORK_DIR
# Installs kitewake into a fresh prefix, builds the starter plugin template
# (plugins/template) against it with find_package(kitewake), loads it through
# the installed CLI and runs the installed conformance kit on it.
set -euo pipefail
build=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
cmake -S "$src/plugins/template" -B "$work/template" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/template" -j 2 > "$work/build.log"
plugin=$work/template/kitewake_smoothed_dipole.so
test -f "$plugin" || { echo "out_of_tree: $plugin was not built"; exit 1; }

# The installed CLI finds the installed plugins with no environment variable.
listing=$(env -u KITEWAKE_PLUGIN_PATH "$prefix/bin/kitewake" plugins)
echo "$listing"
echo "$listing" | grep -Eq "^solver +ipopt .*$prefix/lib/kitewake/plugins/kitewake_ipopt.so$" \
  || { echo "out_of_tree: installed CLI does not list the installed ipopt plugin"; exit 1; }

# The out-of-tree plugin is described, and chosen by config.
"$prefix/bin/kitewake" --plugin-path "$work/template" describe smoothed_dipole | grep -q 'smoothing_length'
cat > "$work/scenario.yaml" <<YAML
plugin_path: [template]
wake:
  type: smoothed_dipole
  smoothing_length: 0.5
YAML
"$prefix/bin/kitewake" check "$work/scenario.yaml" | grep -q "ok (wake = smoothed_dipole)"

# The installed conformance kit passes on it.
"$prefix/bin/kitewake-conformance" --plugin-path "$work/template" --only-plugin-path \
  --plugin smoothed_dipole
echo "out_of_tree: ok"
