#!/usr/bin/env bash
# links_only_the_sdk.sh PLUGIN.so...
# Each plugin library needs the plugin SDK (libkitewake_sdk) and not the
# engine (libkitewake: loader, config, simulation, OCP, commands).
set -euo pipefail
status=0
for lib in "$@"; do
  needed=$(readelf -d "$lib" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p')
  if ! printf '%s\n' "$needed" | grep -q '^libkitewake_sdk\.so'; then
    echo "links_only_the_sdk: $lib does not link libkitewake_sdk"; status=1
  fi
  if printf '%s\n' "$needed" | grep -q '^libkitewake\.so'; then
    echo "links_only_the_sdk: $lib links the engine, libkitewake"; status=1
  fi
done
[ $status -eq 0 ] && echo "links_only_the_sdk: $# plugin libraries link the SDK alone"
exit $status
