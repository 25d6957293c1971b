cmake_minimum_required(VERSION 3.25)
project(musb-studio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Plans a care robot's search for several residents (the M-USB Search)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MUSB_BUILD_TESTS "Build the Qt Test suites" ON)
option(MUSB_BUILD_STUDIO "Build the Qt Widgets studio" ON)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(MusbSanitizers) # MUSB_SANITIZE, MUSB_FUZZ: before any target
include(MusbBuildSpeed) # MUSB_PCH: musb_build_speed()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                    -Wcast-align -Woverloaded-virtual -Wno-unused-parameter)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Svg PrintSupport Sql Network WebSockets Test
             OPTIONAL_COMPONENTS Widgets)
qt_standard_project_setup()

include(GNUInstallDirs)
add_subdirectory(core)
if(MUSB_BUILD_STUDIO AND TARGET Qt6::Widgets)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(MUSB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(MUSB_FUZZ)
  add_subdirectory(tests/fuzz) # the harnesses alone (with the tests, tests/ adds it)
endif()
include(MusbPackaging) # install rules of the shared files, CPack DEB
