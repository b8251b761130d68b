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

# Hybrid vs planar at the same k (no CGAL), the ABC ground-truth report, and
# the remeshing comparisons of the paper (§4).
foreach(tool hybrid_compare abc_report remesh_compare)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE hvsa)
  target_compile_options(${tool} PRIVATE ${HVSA_WARNINGS})
  target_compile_definitions(${tool} PRIVATE
    HVSA_BENCH_CGAL_MESHES="${HVSA_BENCH_CGAL_MESHES}"
    HVSA_BENCH_SHARED_MESHES="${HVSA_BENCH_SHARED_MESHES}")
endforeach()

# The remeshing comparison also runs CGAL's VSA for its anchor mesh.
target_sources(remesh_compare PRIVATE cgal_vsa_mesh.cpp)
target_link_libraries(remesh_compare PRIVATE CGAL::CGAL)

# Google Benchmark micro-benchmarks of one Lloyd step.
find_package(benchmark REQUIRED)
add_executable(micro_bench micro_bench.cpp)
target_link_libraries(micro_bench PRIVATE hvsa benchmark::benchmark)
target_compile_options(micro_bench PRIVATE ${HVSA_WARNINGS})
target_compile_definitions(micro_bench PRIVATE HVSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
