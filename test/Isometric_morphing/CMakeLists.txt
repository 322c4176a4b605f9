# Each test program is a Boost.Test module run by ctest.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
function(isometric_morphing_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings
                        Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

isometric_morphing_test(test_shape_space)
isometric_morphing_test(test_screw_motion)
isometric_morphing_test(test_keyframe_curves)
isometric_morphing_test(test_keyframe_morph)
isometric_morphing_test(test_keyframe_generator)
isometric_morphing_test(test_component_placement)
isometric_morphing_test(test_polygon_morph)
isometric_morphing_test(test_api)
isometric_morphing_test(test_general_morph)
isometric_morphing_test(test_baselines)
isometric_morphing_test(test_frame_checksums)
isometric_morphing_test(test_real_data)
isometric_morphing_test(test_gauss_newton)
isometric_morphing_test(test_gauss_newton_method)
target_compile_definitions(test_gauss_newton_method PRIVATE
  ISOMETRIC_MORPHING_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data" ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_gauss_newton_method isometric-morph)
isometric_morphing_test(test_polygon_faces)
target_compile_definitions(test_real_data PRIVATE
  ISOMETRIC_MORPHING_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
set_tests_properties(test_real_data PROPERTIES SKIP_RETURN_CODE 77)
isometric_morphing_test(test_tool)
target_compile_definitions(test_tool PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_tool isometric-morph)
isometric_morphing_test(test_preview)
target_compile_definitions(test_preview PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
target_include_directories(test_preview SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_include_directories(test_preview PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(test_preview isometric-morph)
# The output formats: reads the glTF asset back with tinygltf and runs the Khronos validator with node (installed
# by scripts/install-deps.sh; a missing node fails the test, it is not skipped).
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  set(NODE_EXECUTABLE node)
endif()
isometric_morphing_test(test_tool_formats)
target_link_libraries(test_tool_formats PRIVATE TinyGLTF::TinyGLTF)
target_compile_definitions(test_tool_formats PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>"
  NODE_EXECUTABLE="${NODE_EXECUTABLE}" GLTF_VALIDATOR="${PROJECT_SOURCE_DIR}/tools/gltf-validator/validate.mjs")
add_dependencies(test_tool_formats isometric-morph)
isometric_morphing_test(test_bad_input)
target_link_libraries(test_bad_input PRIVATE Threads::Threads)
isometric_morphing_test(test_readers)
target_compile_definitions(test_readers PRIVATE ISOMETRIC_MORPHING_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
isometric_morphing_test(test_tool_bad_input)
target_compile_definitions(test_tool_bad_input PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_tool_bad_input isometric-morph)
# Collisions, killed and concurrent runs, injected write failures, closed pipes, finiteness, limits.
isometric_morphing_test(test_tool_reliability)
target_link_libraries(test_tool_reliability PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_tool_reliability PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_tool_reliability isometric-morph)
# Quads and n-gons through the tool: the input's faces in the frames, the triangulation's morph (issue 16).
isometric_morphing_test(test_tool_polygon_faces)
target_link_libraries(test_tool_polygon_faces PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(test_tool_polygon_faces PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(test_tool_polygon_faces PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_tool_polygon_faces isometric-morph)
# The package as a separate project uses it (consumer/): found in a fresh install prefix, and added as a
# subdirectory without the tool's dependencies. Each configures and builds one small program that morphs a strip.
# Packaging, not memory: not repeated in the sanitizer build (the consumer is built without sanitizers anyway).
if(NOT ISOMETRIC_MORPHING_SANITIZE)
  foreach(mode find_package add_subdirectory)
    add_test(NAME consumer_${mode} COMMAND ${CMAKE_COMMAND} -DMODE=${mode}
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${mode}
      -DPACKAGE_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DPACKAGE_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  endforeach()
endif()
# Keyframes through the tool (issue 14): K >= 3 poses, --key-times, metrics, glTF timing, n-gon keys, refusals.
isometric_morphing_test(test_tool_keyframes)
target_link_libraries(test_tool_keyframes PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_tool_keyframes PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_tool_keyframes isometric-morph)
