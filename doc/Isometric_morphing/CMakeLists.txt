# The documentation: `cmake --build build --target doc` runs Doxygen (warnings are errors) on the public
# headers and the manual pages, with figures drawn by make_figures from real morphs.
add_executable(make_figures make_figures.cpp)
target_link_libraries(make_figures PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings
                      isometric_morph_contact_sheet)

find_package(Doxygen)
if(DOXYGEN_FOUND)
  set(DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  set(DOC_FIGURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fig)
  file(MAKE_DIRECTORY ${DOC_FIGURE_DIR})
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND make_figures ${DOC_FIGURE_DIR}
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Building the documentation in ${CMAKE_CURRENT_BINARY_DIR}/html"
    VERBATIM)
  add_dependencies(doc make_figures)
else()
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found: install it (scripts/install-deps.sh)"
                        COMMAND ${CMAKE_COMMAND} -E false)
endif()
