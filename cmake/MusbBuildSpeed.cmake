# Build speed on a 2-core machine with no compiler cache (issue 18): every library parses its
# heavy headers (Qt, Eigen, Boost.Geometry) once, as a precompiled header, instead of once per
# source; the tests share two precompiled headers (with and without Widgets); and, where asked,
# a library compiles its sources in batches (a unity build), which pays off for Boost.Geometry's
# templates. Both are on in the presets and in .ci/build, which start from nothing; a plain
# `cmake -B build` leaves them off (MUSB_UNITY recompiles a whole batch for one edit).

option(MUSB_PCH "Precompile each layer's heavy headers" OFF)
option(MUSB_UNITY "Compile the libraries' sources in batches (unity build)" OFF)
set(MUSB_UNITY_BATCH 8 CACHE STRING "Sources per batch of a unity build")

# The planner's vocabulary (Eigen, Boost.Geometry's models) and the standard library.
set(MUSB_PCH_PLANNER <algorithm> <cmath> <functional> <limits> <memory> <optional> <string>
    <vector> <planner/types.h>)
# The document layer and everything above it: QtCore, QtGui and the home model.
set(MUSB_PCH_QT <QtCore/QtCore> <QtGui/QtGui> ${MUSB_PCH_PLANNER} <planner/home.h>)

# musb_build_speed(TARGET PCH header…): a library's precompiled header and unity batches.
function(musb_build_speed target)
  cmake_parse_arguments(A "" "" "PCH" ${ARGN})
  if(MUSB_PCH AND A_PCH)
    target_precompile_headers(${target} PRIVATE ${A_PCH})
  endif()
  if(MUSB_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${MUSB_UNITY_BATCH})
  endif()
endfunction()
