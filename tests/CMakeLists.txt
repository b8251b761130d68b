find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes: CGAL's data set unpacked by scripts/setup.sh into data/cgal,
# and the developer set in ../shared when it is there.
set(HVSA_CGAL_MESHES "${PROJECT_SOURCE_DIR}/data/cgal/data/meshes" CACHE PATH "CGAL's meshes")
set(HVSA_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH "Developer meshes")

# Label "slow" marks real-mesh runs that the sanitizer build skips (they
# exercise no code the fast tests do not); OFF leaves them out of the build.
option(HVSA_SLOW_TESTS "Build the tests labelled slow (real-mesh hybrid runs)" ON)

# The generated shapes and the mesh finder, compiled once for every test.
add_library(hvsa_test_support STATIC support/shapes.cpp support/cad_shapes.cpp support/cad_parts.cpp
            support/meshes.cpp
            support/ground_truth.cpp support/cad_generator.cpp)
target_link_libraries(hvsa_test_support PUBLIC hvsa)
target_include_directories(hvsa_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_options(hvsa_test_support PRIVATE ${HVSA_WARNINGS})
target_compile_definitions(hvsa_test_support PRIVATE
  HVSA_CGAL_MESHES="${HVSA_CGAL_MESHES}" HVSA_SHARED_MESHES="${HVSA_SHARED_MESHES}")

# hvsa_test(NAME sources... [LABELS l...] [SLOW pattern...]): one GoogleTest
# executable, its tests discovered by CTest; the tests matching a SLOW
# pattern (gtest filter syntax) are labelled slow as well, and left out
# when HVSA_SLOW_TESTS is OFF.
function(hvsa_test name)
  cmake_parse_arguments(T "" "FILTER" "LABELS;SLOW" ${ARGN})
  set(ARGN ${T_UNPARSED_ARGUMENTS})
  if("slow" IN_LIST T_LABELS AND NOT HVSA_SLOW_TESTS)
    return()
  endif()
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE hvsa hvsa_test_support GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${HVSA_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    HVSA_CGAL_MESHES="${HVSA_CGAL_MESHES}" HVSA_SHARED_MESHES="${HVSA_SHARED_MESHES}"
    HVSA_CLI="$<TARGET_FILE:hvsa_cli>")
  if(NOT T_FILTER)
    set(T_FILTER "*")
  endif()
  if(NOT T_SLOW)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_FILTER}"
                         PROPERTIES TIMEOUT 900 LABELS "${T_LABELS}")
    return()
  endif()
  list(JOIN T_SLOW ":" slow)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_FILTER}-${slow}"
                       PROPERTIES TIMEOUT 900 LABELS "${T_LABELS}")
  if(HVSA_SLOW_TESTS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow}"
                         PROPERTIES TIMEOUT 900 LABELS "${T_LABELS};slow")
  endif()
endfunction()

hvsa_test(fit_test)
hvsa_test(metric_test)
hvsa_test(partition_test)
hvsa_test(flooding_test)
hvsa_test(split_merge_test)
hvsa_test(teleport_pay_test)
hvsa_test(tolerance_test)
target_link_libraries(tolerance_test PRIVATE TBB::tbb)
hvsa_test(primitive_fit_test)
hvsa_test(cone_fit_test)
hvsa_test(torus_fit_test)
hvsa_test(blend_fit_test)
hvsa_test(hybrid_test LABELS slow)
hvsa_test(determinism_test)
target_link_libraries(determinism_test PRIVATE TBB::tbb)
hvsa_test(io_test)
# Crash inputs of the fuzzers (fuzz/regressions), replayed with gcc.
hvsa_test(io_regression_test)
target_include_directories(io_regression_test PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(io_regression_test PRIVATE HVSA_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions")
hvsa_test(distance_test)
hvsa_test(displaced_hausdorff_test)
hvsa_test(remesh_test)
hvsa_test(remesh_structure_test SLOW RemeshStructure.OneProxyOnFandiskIsNoWorseThanQem)
target_link_libraries(remesh_structure_test PRIVATE CGAL::CGAL)
target_link_libraries(distance_test PRIVATE TBB::tbb)
hvsa_test(cli_test)
hvsa_test(structure_test)
# Real-mesh hybrid runs in otherwise fast suites: Release only.
hvsa_test(regression_test SLOW Regression.ARejectedPickIsNeverConfirmedAgain_776caa4)
hvsa_test(golden_test LABELS slow)
hvsa_test(multiresolution_test)
hvsa_test(block_collapse_test)
hvsa_test(self_intersection_test)
hvsa_test(mesh_defects_test)
hvsa_test(cad_shapes_test)
hvsa_test(generated_parts_test LABELS slow)
target_link_libraries(multiresolution_test PRIVATE TBB::tbb)
hvsa_test(threads_test LABELS slow)
if(TARGET threads_test)
  target_link_libraries(threads_test PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(threads_test hvsa_cli)
endif()
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test hvsa_cli)
# The CLI's progress line: its source compiled in, as the renderer's below.
hvsa_test(progress_line_test ${PROJECT_SOURCE_DIR}/apps/hvsa/progress_line.cpp)
if(TARGET progress_line_test)
  target_include_directories(progress_line_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/hvsa)
endif()
# The renderer is part of the CLI, not of the library: its sources are
# compiled in here.
hvsa_test(render_test ${PROJECT_SOURCE_DIR}/apps/hvsa/render.cpp
          ${PROJECT_SOURCE_DIR}/apps/hvsa/png_image.cpp ${PROJECT_SOURCE_DIR}/apps/hvsa/atomic_file.cpp)
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/hvsa ${OSMESA_INCLUDE_DIR})
target_link_libraries(render_test PRIVATE ${OSMESA_LIBRARY} PNG::PNG)
add_dependencies(render_test hvsa_cli)

# ---- The CMake package: install into a temporary prefix, then build and run a
# ten-line consumer against it (Release only: a sanitized library would need
# the sanitizer flags in the consumer too).
if(NOT HVSA_SANITIZE)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_COMMAND} -D BUILD_DIR=${PROJECT_BINARY_DIR} -D SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer -D GENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.cmake)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 LABELS package)
endif()

# --- python_batch: python3 -m hvsa.batch (python/hvsa/batch*.py) ---------------
# Release only: pytest drives the CLI in subprocesses, nothing to sanitize there.
if(NOT HVSA_SANITIZE AND TARGET hvsa_cli)
  add_test(NAME python_batch
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests/test_batch.py)
  set_tests_properties(python_batch PROPERTIES TIMEOUT 300
    ENVIRONMENT "HVSA_CLI=$<TARGET_FILE:hvsa_cli>;PYTHONPATH=${PROJECT_SOURCE_DIR}/python")
endif()
# --- end python_batch -----------------------------------------------------------

# STEP export: links hvsa_step and reads the files back with OpenCASCADE.
if(TARGET hvsa_step)
  hvsa_test(step_test SLOW Step.FandiskManyRegions:Step.AFaceThatFailsAmongTheOthersIsMadeAgainOnItsOwnEdges)
  target_link_libraries(step_test PRIVATE nlohmann_json::nlohmann_json)
  target_link_libraries(step_test PRIVATE hvsa_step TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep
                        TKTopAlgo TKXSBase TKSTEP)
  target_include_directories(step_test SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  add_dependencies(step_test hvsa_cli)
  hvsa_test(step_face_area_test)
  target_link_libraries(step_face_area_test PRIVATE hvsa_step TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo
                        TKBRep TKTopAlgo)
  target_include_directories(step_face_area_test SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
endif()
