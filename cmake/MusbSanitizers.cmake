# Sanitizer and fuzzing instrumentation for every target of the tree (CMakePresets.json: asan, fuzz).
#
# MUSB_SANITIZE: a -fsanitize= list, e.g. "address,undefined"; every finding aborts
# (-fno-sanitize-recover), so a test that triggers one fails.
# MUSB_FUZZ: builds the libFuzzer harnesses of tests/fuzz with clang; every library is compiled
# with -fsanitize=fuzzer-no-link,address,undefined so that the fuzzer sees their coverage.

set(MUSB_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
option(MUSB_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)

if(MUSB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MUSB_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14 or the preset fuzz)")
  endif()
  if(NOT MUSB_SANITIZE)
    set(MUSB_SANITIZE "address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(MUSB_SANITIZE)
  add_compile_options(-fsanitize=${MUSB_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MUSB_SANITIZE} -fno-sanitize-recover=all)
endif()
