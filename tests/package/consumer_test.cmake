# CTest driver: install the build tree into a fresh prefix, then configure,
# build and run tests/package/consumer against that prefix alone.
# -D BUILD_DIR=... -D SOURCE_DIR=... -D WORK_DIR=... -D GENERATOR=...
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f include/hvsa/hvsa.h lib/cmake/hvsa/hvsaConfig.cmake bin/hvsa)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install left out ${f}")
  endif()
endforeach()
# Only the prefix: no path back into the build or source tree.
run("configure" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/package/consumer" -B "${WORK_DIR}/build"
    -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("build" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("run" "${WORK_DIR}/build/consumer" "${WORK_DIR}/cube.step")
if(NOT last_output MATCHES "^regions 6 .* trimmed 6 free_edges 0" OR NOT EXISTS "${WORK_DIR}/cube.step")
  message(FATAL_ERROR "the consumer printed '${last_output}'")
endif()
message(STATUS "consumer: ${last_output}")
file(STRINGS "${WORK_DIR}/build/CMakeCache.txt" hvsa_dir REGEX "^hvsa_DIR")
if(NOT hvsa_dir MATCHES "${prefix}")
  message(FATAL_ERROR "find_package(hvsa) found ${hvsa_dir}, not the installed prefix")
endif()
