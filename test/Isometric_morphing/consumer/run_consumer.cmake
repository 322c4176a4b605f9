# Configures, builds and runs the consumer project (cmake -P, from the consumer_* tests), from scratch in WORK_DIR:
#   MODE=find_package     installs the package (cmake --install PACKAGE_BINARY_DIR) into a fresh prefix and
#                         finds it there; checks that the tool was installed as bin/isometric-morph.
#   MODE=add_subdirectory adds PACKAGE_SOURCE_DIR as a subdirectory, with TinyGLTF disabled and pkg-config finding
#                         nothing (so no OSMesa), and checks that none of the tool's, tests' or documentation's
#                         look-ups, targets or cache entries reached the consumer, nor a build type.
# Other variables: CONSUMER_SOURCE_DIR, GENERATOR, CXX_COMPILER, COMPILER_LAUNCHER (may be empty), BUILD_TYPE.
cmake_minimum_required(VERSION 3.21)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${output}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(build ${WORK_DIR}/build)
set(configure ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${build} -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER})
if(MODE STREQUAL "find_package")
  set(prefix ${WORK_DIR}/prefix)
  run(${CMAKE_COMMAND} --install ${PACKAGE_BINARY_DIR} --prefix ${prefix})
  if(NOT EXISTS ${prefix}/bin/isometric-morph)
    message(FATAL_ERROR "cmake --install did not install bin/isometric-morph")
  endif()
  run(${configure} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix})
elseif(MODE STREQUAL "add_subdirectory")
  # No build type given: the package must not force one into the consumer's cache.
  file(MAKE_DIRECTORY ${WORK_DIR}/no-pkg-config)
  run(${CMAKE_COMMAND} -E env PKG_CONFIG_LIBDIR=${WORK_DIR}/no-pkg-config PKG_CONFIG_PATH=
      ${configure} -DISOMETRIC_MORPHING_SOURCE_DIR=${PACKAGE_SOURCE_DIR} -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON)
  file(READ ${build}/CMakeCache.txt cache)
  foreach(entry CMAKE_BUILD_TYPE:STRING=[^\n] STB_INCLUDE_DIR OSMESA_ TinyGLTF_DIR PKG_CONFIG_EXECUTABLE
          NODE_EXECUTABLE boost_unit_test_framework_DIR DOXYGEN_EXECUTABLE)
    if(cache MATCHES "\n${entry}")
      message(FATAL_ERROR "the package left '${CMAKE_MATCH_0}' in the consumer's cache")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "MODE must be find_package or add_subdirectory")
endif()

run(${CMAKE_COMMAND} --build ${build})
# The consumer's `all` holds only its own program.
file(GLOB_RECURSE programs LIST_DIRECTORIES false ${build}/*isometric-morph ${build}/*test_* ${build}/*_morph)
if(programs)
  message(FATAL_ERROR "the consumer's build made the package's programs: ${programs}")
endif()
run(${build}/consumer)
message(STATUS "${output}")
