# Each test program is a Boost.Test module run by ctest.
function(isometric_morphing_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings
                        Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

isometric_morphing_test(test_shape_space)
isometric_morphing_test(test_polygon_morph)
isometric_morphing_test(test_general_morph)
isometric_morphing_test(test_baselines)
isometric_morphing_test(test_real_data)
target_compile_definitions(test_real_data PRIVATE
  ISOMETRIC_MORPHING_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
set_tests_properties(test_real_data PROPERTIES SKIP_RETURN_CODE 77)
isometric_morphing_test(test_tool)
target_compile_definitions(test_tool PRIVATE ISOMETRIC_MORPH_TOOL="$<TARGET_FILE:isometric-morph>")
add_dependencies(test_tool isometric-morph)
isometric_morphing_test(test_bad_input)
target_link_libraries(test_bad_input PRIVATE Threads::Threads)
