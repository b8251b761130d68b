# The Python module: hvsa._hvsa (pybind11) inside the package hvsa, which
# the build tree holds ready to import (PYTHONPATH=<build>/python) and
# `cmake --install` puts under <prefix>/${HVSA_PYTHON_INSTALL_DIR}
# (lib/python3.11/dist-packages on Debian 12).

# Debian's interpreter, the one with numpy (another python3 may come first
# on PATH); -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# Python3 found first: pybind11 builds for that interpreter.
find_package(pybind11 2.6 CONFIG REQUIRED)
# Debian's python3 looks in <prefix>/lib/python3.X/dist-packages for both
# /usr/local and /usr (lib/python3/dist-packages only under /usr).
set(HVSA_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the package hvsa, relative to the prefix")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/hvsa)
# NO_EXTRAS: no link-time optimisation (a serial LTO link of the bindings
# for nothing: the work is in libhvsa, built without it) and no stripping.
pybind11_add_module(hvsa_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/arrays.cpp
  src/json_to_python.cpp
  src/options.cpp
  src/mesh_io.cpp
  src/approximate.cpp
  src/projection.cpp
  src/remesh.cpp
  src/distance.cpp
)
set_target_properties(hvsa_python PROPERTIES OUTPUT_NAME _hvsa LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(hvsa_python PRIVATE hvsa hvsa_outputs TBB::tbb)
target_compile_options(hvsa_python PRIVATE ${HVSA_WARNINGS})

# The package's .py files, copied next to the module at build time (a new
# file needs a re-configure: CONFIGURE_DEPENDS does that by itself).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hvsa/*.py)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
add_custom_target(hvsa_python_files ALL DEPENDS ${package_copies})
add_dependencies(hvsa_python hvsa_python_files)

install(TARGETS hvsa_python LIBRARY DESTINATION ${HVSA_PYTHON_INSTALL_DIR}/hvsa)
install(FILES ${package_sources} DESTINATION ${HVSA_PYTHON_INSTALL_DIR}/hvsa)

if(HVSA_BUILD_TESTS AND TARGET hvsa_cli)
  if(NOT Python3_EXECUTABLE STREQUAL "/usr/bin/python3")
    message(WARNING "The Python tests run /usr/bin/python3, the module is built for ${Python3_EXECUTABLE}")
  endif()
  # pytest on the build tree's package; the tests run the CLI for the round
  # trip. Only test_module.py: python_batch runs test_batch.py.
  add_test(NAME python_module
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_module.py)
  set_tests_properties(python_module PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};HVSA_CLI=$<TARGET_FILE:hvsa_cli>;HVSA_CGAL_MESHES=${HVSA_CGAL_MESHES}")
  # Installs into a fresh prefix and imports hvsa from there, not from the build tree.
  add_test(NAME python_install
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_test
                   -DPACKAGE_DIR=${HVSA_PYTHON_INSTALL_DIR}
                   -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/tests/check_install.py
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.cmake)
  set_tests_properties(python_install PROPERTIES TIMEOUT 300)
endif()
