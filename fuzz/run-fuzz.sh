#!/usr/bin/env bash
# Builds the libFuzzer target fuzz/scene_parser_fuzz.cpp with clang++ (libFuzzer, AddressSanitizer,
# UndefinedBehaviorSanitizer) and feeds it RUNS inputs grown from the seed corpus fuzz/corpus/.
# Passes when no input crashes it. Usage: fuzz/run-fuzz.sh [BUILD_DIR [RUNS]]
# Needs clang and libclang-rt-14-dev (scripts/setup.sh installs them).
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$src/build/fuzz}"
runs="${2:-20000}"
mkdir -p "$build/objects" "$build/corpus"

# What `shearbox check` reads with: the scene layer, the engine under it, the two loaders and the
# stability check.
sources=("$src"/src/engine/*.cpp "$src"/src/scene/*.cpp "$src"/src/scenarios/load.cpp
         "$src"/src/scenarios/shear_box/shear_box.cpp "$src"/src/scenarios/world_setup.cpp "$src"/fuzz/scene_parser_fuzz.cpp)
flags=(-std=c++20 -O1 -g -fno-omit-frame-pointer -ffp-contract=off -fopenmp -I"$src/src"
       $(pkg-config --cflags tomlplusplus fmt) -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
objects=()
for s in "${sources[@]}"; do
  o="$build/objects/$(echo "${s#$src/}" | tr '/' '_').o"
  objects+=("$o")
  # Rebuild an object when its source or any header of the tree is newer.
  if [ ! -f "$o" ] || [ -n "$(find "$s" "$src/src" "$src/fuzz" -name '*.[ch]pp' -newer "$o" -print -quit)" ]; then
    clang++ "${flags[@]}" -c "$s" -o "$o" &
  fi
done
wait
clang++ "${flags[@]}" "${objects[@]}" $(pkg-config --libs tomlplusplus fmt) -o "$build/scene_parser_fuzz"

# New inputs go to the build's corpus; the seeds stay as they are. One process, a fixed count.
# The target writes each input to a scratch file in TMPDIR: the build's, emptied first.
rm -rf "$build/tmp" && mkdir -p "$build/tmp"
TMPDIR="$build/tmp" ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$build/scene_parser_fuzz" -runs="$runs" -max_len=4096 -timeout=20 -rss_limit_mb=2048 \
  -artifact_prefix="$build/" "$build/corpus" "$src/fuzz/corpus"
echo "fuzz: $runs inputs, no crash"
