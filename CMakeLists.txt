cmake_minimum_required(VERSION 3.22)
project(soccer_vision VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the pipeline's real-time budget is only meaningful with optimisation on.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SV_BUILD_GUI "Build the Qt6 GUI (soccer-vision) and widgets/" ON)
option(SV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SV_BUILD_BENCHMARKS "Build the Google Benchmark targets in bench/" ON)
# Sanitizers for the project's own code (scripts/sanitize.sh): OFF, "address,undefined" (ON means
# the same) or "thread".
set(SV_SANITIZE OFF CACHE STRING "OFF, address,undefined (ON) or thread")
option(SV_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz/ (clang; see scripts/fuzz.sh)" OFF)

find_program(SV_CCACHE ccache)
if(SV_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SV_CCACHE})
endif()

include(cmake/warnings.cmake)
include(cmake/fuzzing.cmake)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d objdetect ml aruco)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2 REQUIRED)

# Where the team's shared real RoboCup frames live (tests skip, saying so, when it is absent).
set(SV_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data/real" CACHE PATH "shared real RoboCup data")
set(SV_RESOURCES_DIR "${CMAKE_SOURCE_DIR}/resources")

add_subdirectory(vision)
add_subdirectory(calibration)
if(SV_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Charts LinguistTools)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(SV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SV_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
