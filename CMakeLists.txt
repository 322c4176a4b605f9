cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL
project(Isometric_morphing VERSION 0.1.0 LANGUAGES CXX)

# The package is the header-only INTERFACE target CGAL::Isometric_morphing, also when this project is a
# subdirectory of another one (add_subdirectory) or installed (cmake --install, then find_package). The tool,
# tests, examples, benchmarks and documentation are built only at top level or when asked for, and only then are
# their dependencies looked up: a parent project gets no target, test or cache entry of theirs.
option(ISOMETRIC_MORPHING_BUILD_TOOL "Build and install the command-line tool isometric-morph" ${PROJECT_IS_TOP_LEVEL})
option(ISOMETRIC_MORPHING_BUILD_TESTS "Build the tests (ctest); they need the tool" ${PROJECT_IS_TOP_LEVEL})
option(ISOMETRIC_MORPHING_BUILD_EXAMPLES "Build the examples (run by ctest)" ${PROJECT_IS_TOP_LEVEL})
option(ISOMETRIC_MORPHING_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(ISOMETRIC_MORPHING_BUILD_DOC "Build the documentation target (doc) and its figures; needs the tool's renderer"
       ${PROJECT_IS_TOP_LEVEL})
# The libFuzzer harness test/Isometric_morphing/fuzz (needs clang: -DCMAKE_CXX_COMPILER=clang++).
option(ISOMETRIC_MORPHING_BUILD_PYTHON "Build and install the Python module isometric_morphing (pybind11, numpy)"
       ${PROJECT_IS_TOP_LEVEL})
option(ISOMETRIC_MORPHING_FUZZ "Build the fuzzer fuzz_pose_pair" OFF)
option(ISOMETRIC_MORPHING_SANITIZE "Build our programs with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
foreach(part TESTS DOC)
  if(ISOMETRIC_MORPHING_BUILD_${part} AND NOT ISOMETRIC_MORPHING_BUILD_TOOL)
    message(FATAL_ERROR "ISOMETRIC_MORPHING_BUILD_${part} needs ISOMETRIC_MORPHING_BUILD_TOOL=ON")
  endif()
endforeach()

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Directory-scoped: our own programs only (a consumer gets C++17 from the target's compile feature).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The library: CGAL and Eigen (the same look-ups as cmake/Isometric_morphingConfig.cmake.in makes for a user).
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
add_library(Isometric_morphing INTERFACE)
target_include_directories(Isometric_morphing INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Isometric_morphing INTERFACE cxx_std_17)
target_link_libraries(Isometric_morphing INTERFACE CGAL::CGAL CGAL::Eigen3_support)
add_library(CGAL::Isometric_morphing ALIAS Isometric_morphing)

# Installed: the headers, the target exported as CGAL::Isometric_morphing, a package config and a version file.
set(ISOMETRIC_MORPHING_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Isometric_morphing)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Isometric_morphing EXPORT Isometric_morphingTargets)
install(EXPORT Isometric_morphingTargets NAMESPACE CGAL:: DESTINATION ${ISOMETRIC_MORPHING_CMAKE_DIR})
configure_package_config_file(cmake/Isometric_morphingConfig.cmake.in
  ${PROJECT_BINARY_DIR}/Isometric_morphingConfig.cmake INSTALL_DESTINATION ${ISOMETRIC_MORPHING_CMAKE_DIR})
# Before 1.0 a minor version may change the API: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/Isometric_morphingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/Isometric_morphingConfig.cmake
              ${PROJECT_BINARY_DIR}/Isometric_morphingConfigVersion.cmake
        DESTINATION ${ISOMETRIC_MORPHING_CMAKE_DIR})

# Warnings for our own code only (CGAL and Boost headers are system headers). Every program of the project links
# Isometric_morphing_warnings, so the sanitizer options apply to all of them. Under ctest, set
# ASAN_OPTIONS=exitcode=66 and UBSAN_OPTIONS=exitcode=66 (scripts/test.sh does): the default exit code of a
# sanitizer report, 1, is also the tool's exit code for bad input.
add_library(Isometric_morphing_warnings INTERFACE)
target_compile_options(Isometric_morphing_warnings INTERFACE -Wall -Wextra)
if(ISOMETRIC_MORPHING_SANITIZE)
  # GCC's -Wmaybe-uninitialized gives false positives under the sanitizers' instrumentation (GCC's manual says so;
  # here in CGAL's property maps and Boost's property trees, which warn in no other build).
  target_compile_options(Isometric_morphing_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(Isometric_morphing_warnings INTERFACE -fsanitize=address,undefined)
endif()

# TBB (Debian's libtbb-dev), in CGAL's convention: CGAL::TBB_support defines CGAL_LINKED_WITH_TBB, and the
# parallel loops of the Gauss-Newton setup, the tool's frames and the Python module's poses() run on its threads;
# without it they run on the calling thread (the same results). The library target does not link it: a user
# links CGAL::TBB_support to get the parallel setup, as with CGAL's own packages.
option(ISOMETRIC_MORPHING_WITH_TBB "Link our programs with TBB when it is found" ON)
if(ISOMETRIC_MORPHING_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(Isometric_morphing_warnings INTERFACE CGAL::TBB_support)
  else()
    message(STATUS "TBB not found: the parallel loops run on one thread")
  endif()
endif()

# The viewer page of the tool (--viewer): tools/viewer/ and three.js, vendored there by scripts/install-deps.sh
# (npm). viewer_assets.cpp includes them byte for byte; without three.js the tool is built without the viewer.
set(ISOMETRIC_MORPHING_THREE_DIR ${PROJECT_SOURCE_DIR}/tools/viewer/node_modules/three)
function(isometric_morphing_viewer_assets target)
  if(EXISTS ${ISOMETRIC_MORPHING_THREE_DIR}/build/three.min.js)
    set(viewer ${PROJECT_SOURCE_DIR}/tools/viewer)
    set(three ${ISOMETRIC_MORPHING_THREE_DIR})
    set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/viewer_assets.cpp TARGET_DIRECTORY ${target} APPEND PROPERTY
                 COMPILE_DEFINITIONS ISOMETRIC_MORPH_VIEWER_DIR="${viewer}" ISOMETRIC_MORPH_THREE_DIR="${three}")
    set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/viewer_assets.cpp TARGET_DIRECTORY ${target} APPEND PROPERTY
                 OBJECT_DEPENDS ${viewer}/index.html ${viewer}/viewer.js ${three}/build/three.min.js
                 ${three}/examples/js/controls/OrbitControls.js ${three}/LICENSE)
  endif()
endfunction()
if(ISOMETRIC_MORPHING_BUILD_TOOL AND NOT EXISTS ${ISOMETRIC_MORPHING_THREE_DIR}/build/three.min.js)
  message(STATUS "three.js is not in tools/viewer/node_modules (scripts/install-deps.sh): the tool is built "
                 "without --viewer")
endif()

if(ISOMETRIC_MORPHING_BUILD_TOOL)
  find_package(Threads REQUIRED)
  # The tool's --preview and the manual's figures render headless with Mesa's OSMesa (software OpenGL) and write
  # PNG with stb (Debian: libosmesa6-dev libstb-dev, see scripts/install-deps.sh).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)  # the tool's metrics file and glTF asset
  add_subdirectory(src)
endif()
if(ISOMETRIC_MORPHING_BUILD_TESTS OR ISOMETRIC_MORPHING_BUILD_EXAMPLES)
  enable_testing()
endif()
if(ISOMETRIC_MORPHING_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ISOMETRIC_MORPHING_BUILD_EXAMPLES)
  add_subdirectory(examples/Isometric_morphing)
endif()
if(ISOMETRIC_MORPHING_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Isometric_morphing)
endif()
if(ISOMETRIC_MORPHING_BUILD_TESTS)
  # The tests read the tool's glTF assets back with an independent reader: Debian's tinygltf (libtinygltf-dev).
  find_package(TinyGLTF REQUIRED)
  add_subdirectory(test/Isometric_morphing)
endif()
if(ISOMETRIC_MORPHING_BUILD_DOC)
  add_subdirectory(doc/Isometric_morphing)
endif()
if(ISOMETRIC_MORPHING_FUZZ)
  add_subdirectory(test/Isometric_morphing/fuzz)
endif()
