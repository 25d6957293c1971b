# Sanitizer and fuzzing instrumentation for every target of the tree (CMakePresets.json: asan, fuzz).
#
# MUSB_SANITIZE: a -fsanitize= list, e.g. "address,undefined"; every finding aborts
# (-fno-sanitize-recover), so a test that triggers one fails.
# MUSB_FUZZ: builds the libFuzzer harnesses of tests/fuzz with clang; the libraries of core/ (what
# the harnesses exercise) are compiled with -fsanitize=fuzzer-no-link so that the fuzzer sees their
# coverage. One such build (preset asan) serves both the sanitizer suite and the fuzzers.

set(MUSB_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
option(MUSB_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)

if(MUSB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MUSB_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14 or the preset asan)")
  endif()
  if(NOT MUSB_SANITIZE)
    set(MUSB_SANITIZE "address,undefined")
  endif()
  set(MUSB_FUZZ_COMPILE_OPTIONS -fsanitize=fuzzer-no-link) # core/CMakeLists.txt, tests/fuzz
endif()

if(MUSB_SANITIZE)
  add_compile_options(-fsanitize=${MUSB_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MUSB_SANITIZE} -fno-sanitize-recover=all)
endif()
