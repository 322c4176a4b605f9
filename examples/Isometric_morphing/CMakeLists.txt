add_executable(polygon_strip_morph polygon_strip_morph.cpp)
target_link_libraries(polygon_strip_morph PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings)
add_test(NAME example_polygon_strip_morph
         COMMAND polygon_strip_morph ${CMAKE_CURRENT_BINARY_DIR}/example_output 9)
