add_executable(polygon_strip_morph polygon_strip_morph.cpp)
target_link_libraries(polygon_strip_morph PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings)
add_test(NAME example_polygon_strip_morph
         COMMAND polygon_strip_morph ${CMAKE_CURRENT_BINARY_DIR}/example_output 9)
add_executable(general_mesh_morph general_mesh_morph.cpp)
target_link_libraries(general_mesh_morph PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings)
add_test(NAME example_general_mesh_morph COMMAND general_mesh_morph)
