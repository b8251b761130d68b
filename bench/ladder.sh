# Sourced by the scale benchmarks, after `tmp` is made: builds
# bench/make_ladder (build/bench) and sets `ladder`, the folder of the
# ladder's meshes (LADDER, or one in $tmp).
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DHVSA_BUILD_BENCH=ON -DHVSA_BUILD_TESTS=OFF >/dev/null
cmake --build build/bench --target make_ladder -j "${JOBS:-2}" >/dev/null
ladder=${LADDER:-$tmp/ladder}
mkdir -p "$ladder"
