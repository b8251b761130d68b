# Benchmarks against CGAL's Surface_mesh_approximation. Built only with
# -DHVSA_BUILD_BENCH=ON; meant for Release (bench/run.sh configures build/bench).
# CGAL is confined to vsa_compare.cpp, cgal_vsa_mesh.cpp, qem_baselines.cpp and
# ransac_reference.cpp; its headers come from system include directories, so their own warnings stay silent.

set(HVSA_BENCH_CGAL_MESHES "${PROJECT_SOURCE_DIR}/data/cgal/data/meshes" CACHE PATH
    "CGAL's example meshes (unpacked by scripts/setup.sh)")
set(HVSA_BENCH_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
    "Developer mesh set (rocker-arm.off)")

add_executable(vsa_compare vsa_compare.cpp)
target_link_libraries(vsa_compare PRIVATE hvsa CGAL::CGAL)
target_compile_options(vsa_compare PRIVATE ${HVSA_WARNINGS})
# It measures the energy of CGAL's labels with hvsa's own plane moments (src/proxies).
target_include_directories(vsa_compare PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(vsa_compare PRIVATE
  HVSA_BENCH_CGAL_MESHES="${HVSA_BENCH_CGAL_MESHES}"
  HVSA_BENCH_SHARED_MESHES="${HVSA_BENCH_SHARED_MESHES}"
  HVSA_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  HVSA_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Hybrid vs planar at the same k (no CGAL), the ABC ground-truth report, and
# the remeshing comparisons of the paper (§4).
foreach(tool hybrid_compare abc_report remesh_compare autok_report)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE hvsa)
  target_compile_options(${tool} PRIVATE ${HVSA_WARNINGS})
  target_compile_definitions(${tool} PRIVATE
    HVSA_BENCH_CGAL_MESHES="${HVSA_BENCH_CGAL_MESHES}"
    HVSA_BENCH_SHARED_MESHES="${HVSA_BENCH_SHARED_MESHES}")
endforeach()

# The plain-QEM baselines (CGAL's edge collapse under every policy, with and
# without the normal filter, and hvsa::simplify_qem) and the scale ladder
# (flat midpoint subdivision, noisy and two-component copies, OFF writer).
add_library(qem_baselines STATIC qem_baselines.cpp)
target_link_libraries(qem_baselines PUBLIC hvsa PRIVATE CGAL::CGAL)
# -Wno-maybe-uninitialized: GCC 12 flags Eigen's 4x4 copy inside CGAL's
# Garland–Heckbert property maps (a false positive in system headers,
# reported at the instantiation in our file).
target_compile_options(qem_baselines PRIVATE ${HVSA_WARNINGS} -Wno-maybe-uninitialized)
add_library(ladder STATIC ladder.cpp)
target_link_libraries(ladder PUBLIC hvsa)
target_compile_options(ladder PRIVATE ${HVSA_WARNINGS})

add_executable(qem_variants qem_variants.cpp)
target_link_libraries(qem_variants PRIVATE qem_baselines ladder)
target_compile_options(qem_variants PRIVATE ${HVSA_WARNINGS})
add_executable(make_ladder make_ladder.cpp)
target_link_libraries(make_ladder PRIVATE ladder)
target_compile_options(make_ladder PRIVATE ${HVSA_WARNINGS})

# The remeshing comparison also runs CGAL's VSA for its anchor mesh, and
# takes the best plain QEM of qem_baselines per row.
target_sources(remesh_compare PRIVATE cgal_vsa_mesh.cpp)
target_link_libraries(remesh_compare PRIVATE CGAL::CGAL qem_baselines ladder)

# Google Benchmark micro-benchmarks of one Lloyd step.
find_package(benchmark REQUIRED)
add_executable(micro_bench micro_bench.cpp)
target_link_libraries(micro_bench PRIVATE hvsa benchmark::benchmark)
target_compile_options(micro_bench PRIVATE ${HVSA_WARNINGS})
target_compile_definitions(micro_bench PRIVATE HVSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The generated CAD parts with ground truth and the scorer (type accuracy,
# patch recovery), from the test support (no CGAL).
add_library(bench_parts STATIC
  ${PROJECT_SOURCE_DIR}/tests/support/shapes.cpp ${PROJECT_SOURCE_DIR}/tests/support/cad_shapes.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/cad_parts.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/cad_generator.cpp ${PROJECT_SOURCE_DIR}/tests/support/ground_truth.cpp)
target_link_libraries(bench_parts PUBLIC hvsa)
target_include_directories(bench_parts PUBLIC ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_compile_options(bench_parts PRIVATE ${HVSA_WARNINGS})

# CGAL's Efficient RANSAC, swept for its best configuration on an annotated
# mesh, and its report.
add_library(ransac_reference STATIC ransac_reference.cpp)
target_link_libraries(ransac_reference PUBLIC bench_parts PRIVATE CGAL::CGAL)
target_compile_options(ransac_reference PRIVATE ${HVSA_WARNINGS})
add_executable(ransac_report ransac_report.cpp)
target_link_libraries(ransac_report PRIVATE ransac_reference)
target_compile_options(ransac_report PRIVATE ${HVSA_WARNINGS})

# hvsa and the reference on the generated parts.
add_executable(generated_parts generated_parts.cpp)
target_link_libraries(generated_parts PRIVATE bench_parts ransac_reference)
target_compile_options(generated_parts PRIVATE ${HVSA_WARNINGS})

# What a STEP reader gets back of primitives.step (bench/step_report.sh).
if(TARGET hvsa_step)
  add_executable(step_readback step_readback.cpp)
  target_link_libraries(step_readback PRIVATE hvsa_step nlohmann_json::nlohmann_json TKernel TKMath TKG2d TKG3d
                        TKGeomBase TKGeomAlgo TKBRep TKTopAlgo TKXSBase TKSTEP)
  target_include_directories(step_readback PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(step_readback SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_options(step_readback PRIVATE ${HVSA_WARNINGS})
endif()
