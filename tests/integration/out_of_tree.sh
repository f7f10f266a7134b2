#!/usr/bin/env bash
# out_of_tree.sh BUILD_DIR SOURCE_DIR WORK_DIR
# docs/writing-a-plugin.md, command for command, with WORK_DIR/prefix for
# $HOME/kitewake: installs kitewake into a fresh prefix, copies the installed
# plugin template, builds it with no build type against the install, runs its
# own tests (its physics with non-default parameters, and the conformance
# kit), loads it by config, installs it into the kitewake prefix and finds it
# there with no path given.
set -euo pipefail
build=$1; src=$2; work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"; mkdir -p "$work"; cd "$work"
prefix=$work/prefix
step() { echo "out_of_tree: $*"; }

step "1. install kitewake"
cmake --install "$build" --prefix "$prefix" > install.log

step "3. copy the installed template and build it against the install"
cp -r "$prefix/share/kitewake/template" my_plugin
cmake -S my_plugin -B build-plugin -DCMAKE_PREFIX_PATH="$prefix" > configure.log
grep -q "plugins are built optimized" configure.log || { step "no build type, but no note that plugins build optimized"; exit 1; }
cmake --build build-plugin -j 2 > build.log
test -f build-plugin/kitewake_smoothed_dipole.so || { step "the plugin was not built"; exit 1; }
grep -q -- "-O3" build-plugin/CMakeFiles/smoothed_dipole.dir/flags.make || { step "the plugin was not compiled optimized"; exit 1; }
"$here/links_only_the_sdk.sh" build-plugin/kitewake_smoothed_dipole.so

step "4. load it by config"
"$prefix/bin/kitewake" --plugin-path build-plugin describe smoothed_dipole | grep -q 'smoothing_length'
cat > scenario.yaml <<YAML
plugin_path: [build-plugin]
wake:
  type: smoothed_dipole
  smoothing_length: 0.5
YAML
"$prefix/bin/kitewake" check scenario.yaml | grep -q "ok (wake = smoothed_dipole)"

step "5. its own tests: physics and the conformance kit"
ctest --test-dir build-plugin --output-on-failure
sets=$("$prefix/bin/kitewake-conformance" --plugin-path build-plugin --plugin smoothed_dipole \
    --parameters "smoothed_dipole smoothing_length=20 near_wake_cutoff=2" --list-parameter-sets)
echo "$sets"
echo "$sets" | grep -q "^smoothed_dipole: --parameters 'smoothed_dipole smoothing_length=20 near_wake_cutoff=2'$" \
  || { step "the author's parameter set is not among the kit's"; exit 1; }
"$prefix/bin/kitewake-conformance" --plugin-path build-plugin --plugin smoothed_dipole \
    --parameters "smoothed_dipole smoothing_length=20 near_wake_cutoff=2" --gtest_brief=1

step "6. install it into the kitewake prefix, where the CLI finds it by itself"
cmake --install build-plugin > install-plugin.log
test -f "$prefix/lib/kitewake/plugins/kitewake_smoothed_dipole.so" || { step "not installed into the kitewake prefix"; exit 1; }
listing=$(env -u KITEWAKE_PLUGIN_PATH "$prefix/bin/kitewake" plugins)
echo "$listing"
echo "$listing" | grep -Eq "^wake +smoothed_dipole .*$prefix/lib/kitewake/plugins/kitewake_smoothed_dipole.so$" \
  || { step "the installed CLI does not list the installed plugin"; exit 1; }
echo "$listing" | grep -Eq "^solver +ipopt .*$prefix/lib/kitewake/plugins/kitewake_ipopt.so$" \
  || { step "the installed CLI does not list the installed ipopt plugin"; exit 1; }
env -u KITEWAKE_PLUGIN_PATH "$prefix/bin/kitewake-conformance" --plugin smoothed_dipole --gtest_brief=1
step "ok"
