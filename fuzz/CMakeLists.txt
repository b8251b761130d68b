# libFuzzer harnesses (clang only): see docs/fuzzing.md and scripts/fuzz.sh.
#
# The harnesses do not link the `hvsa` target: it would compile the remeshing
# and distance code (the slowest CGAL translation units), which no harness
# reaches. Instead two static libraries are built from hvsa's own source list,
# with the fuzzing and sanitizer instrumentation:
#   hvsa_fuzz_io      the readers (src/io/) and the mesh basics;
#   hvsa_fuzz_engine  everything but the readers, distances and remeshing (the
#                     plain decimator is in, for the coarse copy).
# A harness links only the archive members it needs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HVSA_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()

option(HVSA_FUZZ_COVERAGE "Harnesses with clang source coverage instead of sanitizers (docs/fuzzing.md)" OFF)
if(HVSA_FUZZ_COVERAGE)
  set(HVSA_FUZZ_FLAGS -fprofile-instr-generate -fcoverage-mapping -g -O1 -DNDEBUG)
  set(HVSA_FUZZ_LINK -fsanitize=fuzzer -fprofile-instr-generate)
else()
  # -g1: line tables suffice for the sanitizers' stacks, at half the compile time of -g.
  set(HVSA_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer -g1 -O1 -DNDEBUG -D_GLIBCXX_ASSERTIONS)
  set(HVSA_FUZZ_LINK -fsanitize=fuzzer,address,undefined)
endif()

get_target_property(hvsa_sources hvsa SOURCES)
set(io_sources)
set(engine_sources)
foreach(source IN LISTS hvsa_sources)
  set(file ${PROJECT_SOURCE_DIR}/${source})
  if(source MATCHES "(^|/)io/" OR source MATCHES "(^|/)mesh\\.cpp$")
    list(APPEND io_sources ${file})
  endif()
  # Measurement is out (CGAL AABB trees, not what is fuzzed here).
  # The plain decimator is in: multi-resolution's coarse copy uses it (in
  # two stages, block_collapse).
  if(NOT source MATCHES "(^|/)io/|(^|/)io_|distance|measure/|approximation/" OR
     source MATCHES "approximation/(simplify_qem|edge_collapse|block_collapse|decimator_build|collapse_rules)\\.cpp$")
    list(APPEND engine_sources ${file})
  endif()
endforeach()

function(hvsa_fuzz_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen CGAL::CGAL TBB::tbb)
  target_compile_options(${name} PRIVATE ${HVSA_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
endfunction()
hvsa_fuzz_library(hvsa_fuzz_io ${io_sources})
hvsa_fuzz_library(hvsa_fuzz_engine ${engine_sources})

# hvsa_fuzzer(NAME SOURCE LIBRARY [DEFINITIONS...]): the harness fuzz_NAME.
function(hvsa_fuzzer name source library)
  add_executable(fuzz_${name} ${source})
  target_compile_definitions(fuzz_${name} PRIVATE ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_compile_options(fuzz_${name} PRIVATE ${HVSA_FUZZ_FLAGS} -fsanitize=fuzzer ${HVSA_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE ${HVSA_FUZZ_LINK})
  set_property(GLOBAL APPEND PROPERTY HVSA_FUZZERS fuzz_${name})
endfunction()

hvsa_fuzzer(approximate approximate.cpp hvsa_fuzz_engine)
# One reader harness per format and encoding, from one source (reader_inputs.h).
foreach(reader off obj ply_ascii ply_binary stl_ascii stl_binary)
  hvsa_fuzzer(read_${reader} read.cpp hvsa_fuzz_io HVSA_FUZZ_READER=${reader})
endforeach()

get_property(fuzzers GLOBAL PROPERTY HVSA_FUZZERS)
add_custom_target(fuzzers DEPENDS ${fuzzers})
