# Benchmarks against CGAL's Surface_mesh_approximation. Built only with
# -DHVSA_BUILD_BENCH=ON; meant for Release (bench/run.sh configures build/bench).
# CGAL is confined to vsa_compare.cpp; its headers come from system include
# directories, so their own warnings stay silent.

set(HVSA_BENCH_CGAL_MESHES "${PROJECT_SOURCE_DIR}/data/cgal/data/meshes" CACHE PATH
    "CGAL's example meshes (unpacked by scripts/setup.sh)")
set(HVSA_BENCH_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
    "Developer mesh set (rocker-arm.off)")

add_executable(vsa_compare vsa_compare.cpp)
target_link_libraries(vsa_compare PRIVATE hvsa CGAL::CGAL)
target_compile_options(vsa_compare PRIVATE ${HVSA_WARNINGS})
target_compile_definitions(vsa_compare PRIVATE
  HVSA_BENCH_CGAL_MESHES="${HVSA_BENCH_CGAL_MESHES}"
  HVSA_BENCH_SHARED_MESHES="${HVSA_BENCH_SHARED_MESHES}"
  HVSA_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  HVSA_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
