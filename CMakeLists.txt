cmake_minimum_required(VERSION 3.20)
project(hvsa VERSION 0.1.0 LANGUAGES CXX)

# Options default ON only when hvsa is the top-level project.
set(HVSA_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HVSA_TOP_LEVEL ON)
endif()
option(HVSA_BUILD_CLI "Build the hvsa command line" ${HVSA_TOP_LEVEL})
option(HVSA_BUILD_TESTS "Build the GoogleTest suite" ${HVSA_TOP_LEVEL})
option(HVSA_BUILD_BENCH "Build the benchmarks against CGAL's VSA (slow to compile)" OFF)
option(HVSA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HVSA_BUILD_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only, see docs/fuzzing.md)" OFF)
option(HVSA_BUILD_PYTHON "Build the Python module hvsa (pybind11, numpy; python/)" ${HVSA_TOP_LEVEL})
# The Python tests run on the Release build only: a module loaded into an
# uninstrumented interpreter cannot run under AddressSanitizer.
if(HVSA_SANITIZE AND HVSA_BUILD_PYTHON)
  message(STATUS "HVSA_SANITIZE is ON: HVSA_BUILD_PYTHON forced OFF")
  set(HVSA_BUILD_PYTHON OFF CACHE BOOL "Build the Python module hvsa (pybind11, numpy; python/)" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)
include(GNUInstallDirs)

set(HVSA_WARNINGS -Wall -Wextra -Wshadow -pedantic)
if(HVSA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# CGAL is confined to the translation units that need it (I/O, distances,
# simplification); the engine itself sees only Eigen.
add_library(hvsa
  # The mesh and its per-face data
  src/mesh/mesh.cpp
  src/mesh/mesh_defects.cpp
  src/mesh/face_data.cpp
  src/mesh/face_adjacency.cpp
  src/mesh/curvature.cpp
  # Reading and writing meshes
  src/io/format.cpp
  src/io/guard.cpp
  src/io/off_guard.cpp
  src/io/obj_guard.cpp
  src/io/ply_guard.cpp
  src/io/stl_guard.cpp
  src/io/read_soup.cpp
  src/io/soup.cpp
  src/io/orient_mesh.cpp
  src/io/read_mesh.cpp
  src/io/write_ply.cpp
  # Proxy types (paper §2, §3.1-3.3): geometry, metrics, fits
  src/proxies/proxy_types.cpp
  src/proxies/proxy.cpp
  src/proxies/metric.cpp
  src/proxies/pratt.cpp
  src/proxies/plane.cpp
  src/proxies/sphere.cpp
  src/proxies/cylinder.cpp
  src/proxies/cone.cpp
  src/proxies/torus.cpp
  src/proxies/bspline.cpp
  src/proxies/blend.cpp
  # The variational partition (paper §2): seeding, flooding, fitting, Lloyd, teleports
  src/vsa/options.cpp
  src/vsa/multiresolution.cpp
  src/vsa/vsa_state.cpp
  src/vsa/regions.cpp
  src/vsa/seeding.cpp
  src/vsa/flooding.cpp
  src/vsa/region_fitting.cpp
  src/vsa/lloyd.cpp
  src/vsa/teleport.cpp
  src/vsa/split_merge.cpp
  src/vsa/tolerance_search.cpp
  src/vsa/hybrid_vsa.cpp
  src/vsa/approximate.cpp
  # Approximation (paper §4): vertex projection, structure-preserving remesh
  src/approximation/projection.cpp
  src/approximation/decimator_build.cpp
  src/approximation/collapse_rules.cpp
  src/approximation/edge_collapse.cpp
  src/approximation/block_collapse.cpp
  src/approximation/fit_to_input.cpp
  src/approximation/remesh.cpp
  src/approximation/simplify_qem.cpp
  src/approximation/self_intersection.cpp
  # Measurement: Hausdorff and RMS distances
  src/measure/closest_point.h
  src/measure/displaced_hausdorff.cpp
  src/measure/distance.cpp
  src/measure/surface_samples.cpp
)
target_include_directories(hvsa PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvsa PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL TBB::tbb)
target_compile_options(hvsa PRIVATE ${HVSA_WARNINGS})
target_compile_features(hvsa PUBLIC cxx_std_20)
add_library(hvsa::hvsa ALIAS hvsa)
# Position-independent so that the static library links into the Python
# module (a shared object) as well as into executables.
set_target_properties(hvsa PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The JSON and text forms of the outputs (proxies.json, report.json,
# labels.txt, the distance report), shared by the CLI and the Python module
# so that both give the same form.
if(HVSA_BUILD_CLI OR HVSA_BUILD_PYTHON)
  add_library(hvsa_outputs STATIC
    apps/hvsa/outputs.cpp
    apps/hvsa/json_file.cpp
    apps/hvsa/labels_file.cpp
    apps/hvsa/proxies_file.cpp
    apps/hvsa/report_file.cpp
    apps/hvsa/distance_file.cpp
    apps/hvsa/atomic_file.cpp
    apps/hvsa/progress_line.cpp
  )
  target_include_directories(hvsa_outputs PUBLIC ${PROJECT_SOURCE_DIR}/apps/hvsa)
  target_link_libraries(hvsa_outputs PUBLIC hvsa nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
  target_compile_options(hvsa_outputs PRIVATE ${HVSA_WARNINGS})
  set_target_properties(hvsa_outputs PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# ---- STEP export (hvsa_step) -------------------------------------------------
# OpenCASCADE 7.6 (Debian: libocct-data-exchange-dev) is confined to this
# library; the core library hvsa does not see it.
option(HVSA_BUILD_STEP "Build hvsa_step, the STEP export (needs OpenCASCADE; the CLI links it)" ON)
if(HVSA_BUILD_CLI AND NOT HVSA_BUILD_STEP)
  message(FATAL_ERROR "HVSA_BUILD_CLI needs HVSA_BUILD_STEP (primitives.step, hvsa export-step)")
endif()
if(HVSA_BUILD_STEP)
  find_package(OpenCASCADE REQUIRED NO_MODULE)
  add_library(hvsa_step STATIC
    src/export/region_boundary.cpp
    src/export/triangles_outline.cpp
    src/export/step_surface.cpp
    src/export/step_face.cpp
    src/export/brep_status.cpp
    src/export/face_area.cpp
    src/export/seam_path.cpp
    src/export/trim_points.cpp
    src/export/uv_loops.cpp
    src/export/step_writer.cpp
  )
  target_include_directories(hvsa_step PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(hvsa_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(hvsa_step PUBLIC hvsa PRIVATE CGAL::CGAL
    TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo TKPrim TKShHealing
    TKXSBase TKSTEPBase TKSTEP)
  target_compile_options(hvsa_step PRIVATE ${HVSA_WARNINGS})
  if(HVSA_SANITIZE)
    # CGAL 5.5's arrangement iterators (Polygon_set_2) cast a face to its
    # derived type in a way UBSan's vptr check cannot see is valid: a known
    # false positive (CGAL issues #5241, #9140, #9525).
    set_source_files_properties(src/export/triangles_outline.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
  endif()
endif()
# ---- end of STEP export ------------------------------------------------------

if(HVSA_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  add_executable(hvsa_cli
    apps/hvsa/main.cpp
    apps/hvsa/validators.cpp
    apps/hvsa/cmd_approximate.cpp
    apps/hvsa/cmd_simplify.cpp
    apps/hvsa/cmd_distance.cpp
    apps/hvsa/cmd_render.cpp
    apps/hvsa/tolerance_run.cpp
    apps/hvsa/render.cpp
    apps/hvsa/png_image.cpp
    apps/hvsa/threads.cpp
    apps/hvsa/cmd_export_step.cpp
    apps/hvsa/proxies_reader.cpp
    apps/hvsa/step_output.cpp
  )
  set_target_properties(hvsa_cli PROPERTIES OUTPUT_NAME hvsa)
  target_link_libraries(hvsa_cli PRIVATE hvsa hvsa_outputs hvsa_step CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
  # `hvsa render`: offscreen OpenGL (Mesa's OSMesa) and libpng, CLI only.
  find_package(PNG REQUIRED)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_library(OSMESA_LIBRARY OSMesa)
  if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
    message(FATAL_ERROR "OSMesa not found: apt-get install libosmesa6-dev (scripts/setup.sh)")
  endif()
  target_include_directories(hvsa_cli PRIVATE ${OSMESA_INCLUDE_DIR})
  target_link_libraries(hvsa_cli PRIVATE ${OSMESA_LIBRARY} PNG::PNG)
  target_compile_options(hvsa_cli PRIVATE ${HVSA_WARNINGS})
endif()

# ---- CMake package: cmake --install puts the library, its headers, the CLI and
# hvsaConfig.cmake in place, for find_package(hvsa) and hvsa::hvsa.
include(CMakePackageConfigHelpers)
install(TARGETS hvsa EXPORT hvsaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/hvsa DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(HVSA_PACKAGE_HAS_STEP OFF)
if(TARGET hvsa_step)
  # hvsa::step, the STEP export; its OpenCASCADE toolkits are linked privately.
  install(TARGETS hvsa_step EXPORT hvsaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set_target_properties(hvsa_step PROPERTIES EXPORT_NAME step)
  set(HVSA_PACKAGE_HAS_STEP ON)
endif()
if(HVSA_BUILD_CLI)
  install(TARGETS hvsa_cli EXPORT hvsaTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_target_properties(hvsa_cli PROPERTIES EXPORT_NAME cli)
endif()
set(HVSA_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hvsa)
install(EXPORT hvsaTargets NAMESPACE hvsa:: DESTINATION ${HVSA_PACKAGE_DIR})
configure_package_config_file(cmake/hvsaConfig.cmake.in ${PROJECT_BINARY_DIR}/hvsaConfig.cmake
                              INSTALL_DESTINATION ${HVSA_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hvsaConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hvsaConfig.cmake ${PROJECT_BINARY_DIR}/hvsaConfigVersion.cmake
        DESTINATION ${HVSA_PACKAGE_DIR})
# ---- end of the CMake package

if(HVSA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HVSA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HVSA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- Python module (python/): hvsa._hvsa, its package, its tests ----------
if(HVSA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# ---- end of the Python module ---------------------------------------------
