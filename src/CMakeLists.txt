add_executable(isometric-morph isometric_morph.cpp)
target_link_libraries(isometric-morph PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings Threads::Threads)
