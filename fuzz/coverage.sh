#!/usr/bin/env bash
# Line coverage of src/io by the reader corpora: builds the harnesses with
# clang source coverage (build/fuzz-cov, HVSA_FUZZ_COVERAGE=ON), replays each
# corpus once (-runs=0) and prints llvm-cov's report for src/io.
#   bash fuzz/coverage.sh [CORPUS_ROOT]   (default build/fuzz/corpus, else fuzz/corpus)
set -euo pipefail
cd "$(dirname "$0")/.."
root=${1:-build/fuzz/corpus}
[ -d "$root" ] || root=fuzz/corpus
cov=build/fuzz-cov
readers=(read_off read_obj read_ply_ascii read_ply_binary read_stl_ascii read_stl_binary)
cmake -S . -B "$cov" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release \
  -DHVSA_BUILD_FUZZ=ON -DHVSA_FUZZ_COVERAGE=ON -DHVSA_BUILD_CLI=OFF -DHVSA_BUILD_TESTS=OFF \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
cmake --build "$cov" -j "${HVSA_FUZZ_JOBS:-2}" --target "${readers[@]/#/fuzz_}" >/dev/null
rm -rf "$cov/profiles"
mkdir -p "$cov/profiles"
objects=()
for h in "${readers[@]}"; do
  # libFuzzer stops at a directory that is not there: only those that are.
  dirs=()
  for d in "$root/$h" fuzz/regressions/"$h"; do [ -d "$d" ] && dirs+=("$d"); done
  LLVM_PROFILE_FILE="$cov/profiles/$h.profraw" nice -n 19 "$cov/fuzz/fuzz_$h" -runs=0 \
    "${dirs[@]}" >/dev/null 2>&1 || true
  objects+=(-object "$cov/fuzz/fuzz_$h")
done
llvm-profdata-14 merge -sparse "$cov"/profiles/*.profraw -o "$cov/io.profdata"
llvm-cov-14 report "${objects[@]:1}" -instr-profile="$cov/io.profdata" src/io/*.cpp
