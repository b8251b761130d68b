# ctest python_install: `cmake --install` into an empty PREFIX, then import
# hvsa from PREFIX/PACKAGE_DIR with the build tree out of sight.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc})")
endif()
# From PREFIX as the working directory, so that neither the source nor the
# build tree is on sys.path.
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${PACKAGE_DIR}
                        /usr/bin/python3 ${CHECK} ${PREFIX}/${PACKAGE_DIR}
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hvsa does not import from the install tree ${PREFIX}/${PACKAGE_DIR}")
endif()
