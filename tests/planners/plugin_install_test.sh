#!/usr/bin/env bash
# Installs this build into a scratch prefix, builds planners/plugin_example against it with find_package(rummage),
# then loads and runs the plugin with the installed rummage; also checks the plugin errors.
set -euo pipefail
trap 'echo "plugin_install_test: line $LINENO failed (exit $?)" >&2' ERR
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
# The plugin API is installed, internals are not.
for header in planners/plugin.h planners/policy.h planners/episode.h env/world.h env/world_registry.h core/version.h; do
  [ -f "$work/prefix/include/rummage/$header" ] || fail "plugin API header $header not installed"
done
for header in inference/reference_packer.h planners/policies/policy_helpers.h env/mujoco/mujoco_world.h; do
  [ ! -e "$work/prefix/include/rummage/$header" ] || fail "internal header $header installed"
done
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$source_dir/planners/plugin_example" -B "$work/plugin" "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/plugin" >/dev/null
cmake -S "$source_dir/planners/plugin_example" -B "$work/plugin-abi" "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DEXAMPLE_PLUGIN_ABI=1 >/dev/null
cmake --build "$work/plugin-abi" >/dev/null
rummage="$work/prefix/bin/rummage"
plugin="$work/plugin/librummage_example_plugin.so"

"$rummage" policies --plugin "$plugin" | grep -q '^nearest-first:' || fail "plugin policy not listed"

cat > "$work/suite.json" <<SUITE
{"name": "plugin-test", "world": "shelf", "catalog": "$source_dir/models/objects/catalog.json",
 "generator": {"name": "kitchen"}, "targets": [{"type": "cup"}], "trials": 3, "seed": 1,
 "policies": [{"name": "nearest-first", "params": {"min_probability": 0.1}}, {"name": "sim"}]}
SUITE
"$rummage" bench run "$work/suite.json" -o "$work/results" --plugin "$plugin" --no-progress >/dev/null
[ "$(grep -c '"policy":"nearest-first"' "$work/results/trials.jsonl")" -eq 3 ] || fail "plugin trials missing"
grep '"policy":"nearest-first"' "$work/results/trials.jsonl" | grep -q '"found":true' || fail "plugin never found the target"

expect_error() {  # expect_error FRAGMENT ARGS...: exit code 2 and one line naming the fragment
  local fragment=$1; shift
  set +e
  err=$("$rummage" "$@" 2>&1 >/dev/null)
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "expected exit 2 for '$fragment', got $code: $err"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "not one line: $err"
  printf '%s' "$err" | grep -q -- "$fragment" || fail "expected '$fragment' in: $err"
}
expect_error "plugin ABI 1," policies --plugin "$work/plugin-abi/librummage_example_plugin.so"
# The same plugin twice is loaded once; a copy under another name clashes, and the error names the first file.
"$rummage" policies --plugin "$plugin" --plugin "$plugin" | grep -q nearest-first || fail "the same plugin twice was not loaded once"
cp "$plugin" "$work/copy-of-plugin.so"
expect_error "which $plugin already registered" policies --plugin "$plugin" --plugin "$work/copy-of-plugin.so"
expect_error "cannot load plugin" policies --plugin "$work/no-such-plugin.so"
expect_error "entry point not found" policies --plugin "$(ls /lib/x86_64-linux-gnu/libm.so.6 /usr/lib/*/libm.so.6 2>/dev/null | head -n 1)"
expect_error "unknown policy 'nearest-first'.*--plugin" bench run "$work/suite.json" -o "$work/results2"
# The package works on its own: the shipped data is installed, a shipped suite runs by name from a folder outside
# the source tree, and a copy of a shipped suite keeps working wherever it is put.
for file in share/rummage/models/objects/catalog.json share/rummage/models/robots/pr2/pr2.urdf \
            share/rummage/models/training/kitchen-example.json share/rummage/benchmark/suites/paper-fig4.json; do
  [ -f "$work/prefix/$file" ] || fail "$file not installed"
done
mkdir -p "$work/elsewhere"
(cd "$work/elsewhere" && "$rummage" bench run paper-fig4-ci -o by-name --no-progress --stop-after 2 >/dev/null) ||
  fail "the shipped suite paper-fig4-ci did not run by name from $work/elsewhere"
[ "$(wc -l < "$work/elsewhere/by-name/trials.jsonl")" -eq 2 ] || fail "the suite run by name wrote no records"
cp "$work/prefix/share/rummage/benchmark/suites/mujoco-pr2-scripted.json" "$work/elsewhere/copied.json"
(cd "$work/elsewhere" && "$rummage" bench run copied.json -o copied --no-progress --stop-after 1 >/dev/null) ||
  fail "a copied shipped suite did not find its catalog and robot"
sed 's|"catalog": "[^"]*"|"catalog": "../nowhere/catalog.json"|' "$work/elsewhere/copied.json" > "$work/elsewhere/broken.json"
expect_error "broken.json: catalog: no such file" bench run "$work/elsewhere/broken.json" -o "$work/elsewhere/broken"
expect_error "no suite file 'paper-fig5' and no shipped suite of that name (shipped: .*paper-fig4" bench run paper-fig5 -o "$work/x"
echo "plugin test passed"
