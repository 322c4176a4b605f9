cmake_minimum_required(VERSION 3.16)
project(Isometric_morphing VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(Threads REQUIRED)
# The tool's --preview and the manual's figures render headless with Mesa's OSMesa (software OpenGL) and write
# PNG with stb (Debian: libosmesa6-dev libstb-dev, see scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
# The tool's glTF writer and its tests: Debian's tinygltf, a shared library (libtinygltf-dev).
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the tool's metrics file

# The package itself is header-only, as CGAL packages are.
add_library(Isometric_morphing INTERFACE)
target_include_directories(Isometric_morphing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(Isometric_morphing INTERFACE CGAL::CGAL CGAL::Eigen3_support)
# Eigen as a system header: its own code does not get our warnings (GCC's -Wmaybe-uninitialized inside JacobiSVD).
target_include_directories(Isometric_morphing SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})
add_library(CGAL::Isometric_morphing ALIAS Isometric_morphing)

# Warnings for our own code only (CGAL and Boost headers are system headers).
add_library(Isometric_morphing_warnings INTERFACE)
target_compile_options(Isometric_morphing_warnings INTERFACE -Wall -Wextra)

# Every target of the project links Isometric_morphing_warnings, so these options apply to all of them.
# Under ctest, set ASAN_OPTIONS=exitcode=66 and UBSAN_OPTIONS=exitcode=66 (scripts/test.sh does): the default
# exit code of a sanitizer report, 1, is also the tool's exit code for bad input.
option(ISOMETRIC_MORPHING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ISOMETRIC_MORPHING_SANITIZE)
  target_compile_options(Isometric_morphing_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(Isometric_morphing_warnings INTERFACE -fsanitize=address,undefined)
endif()

enable_testing()
add_subdirectory(src)
add_subdirectory(examples/Isometric_morphing)
option(ISOMETRIC_MORPHING_BENCHMARKS "Build the benchmarks" ON)
option(ISOMETRIC_MORPHING_DOC "Build the documentation target (doc) and its figures" ON)
# The libFuzzer harness test/Isometric_morphing/fuzz (needs clang: -DCMAKE_CXX_COMPILER=clang++).
option(ISOMETRIC_MORPHING_FUZZ "Build the fuzzer fuzz_pose_pair" OFF)
if(ISOMETRIC_MORPHING_BENCHMARKS)
  add_subdirectory(benchmark/Isometric_morphing)
endif()
add_subdirectory(test/Isometric_morphing)
if(ISOMETRIC_MORPHING_DOC)
  add_subdirectory(doc/Isometric_morphing)
endif()
if(ISOMETRIC_MORPHING_FUZZ)
  add_subdirectory(test/Isometric_morphing/fuzz)
endif()
