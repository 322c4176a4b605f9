# The documentation: `cmake --build build --target doc` runs Doxygen (warnings are errors) on the public
# headers and the manual pages, with figures drawn by make_figures from real morphs, the Python example's plot, and
# a screenshot of the tool's viewer page (viewer_screenshot.sh, Debian's headless chromium). Formulas render offline with
# Debian's MathJax (libjs-mathjax), linked as html/mathjax; check_offline.cmake then fails the target if a page
# loads anything from the network.
add_executable(make_figures make_figures.cpp)
target_link_libraries(make_figures PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings
                      isometric_morph_contact_sheet)

find_package(Doxygen)
find_path(MATHJAX_DIR MathJax.js PATHS /usr/share/javascript/mathjax NO_DEFAULT_PATH
          DOC "Folder of MathJax 2 (MathJax.js), linked into the HTML for offline formulas")
if(DOXYGEN_FOUND AND MATHJAX_DIR)
  set(DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  set(DOC_FIGURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fig)
  file(MAKE_DIRECTORY ${DOC_FIGURE_DIR} ${DOC_OUTPUT_DIR}/html)
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  # The Python example's plot, drawn by the example itself with the module of this build.
  if(NOT TARGET isometric_morphing_python)
    message(FATAL_ERROR "the documentation's Python figure needs the module: ISOMETRIC_MORPHING_BUILD_PYTHON=ON")
  endif()
  set(example_dir ${PROJECT_SOURCE_DIR}/examples/Isometric_morphing)
  add_custom_target(doc
    COMMAND make_figures ${DOC_FIGURE_DIR}
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${ISOMETRIC_MORPHING_PYTHON_EXECUTABLE} ${example_dir}/python/morph_sample_pair.py ${example_dir}/data/finger0.ply
            ${example_dir}/data/finger1.ply ${DOC_FIGURE_DIR}/python
    COMMAND ${CMAKE_COMMAND} -E copy ${DOC_FIGURE_DIR}/python/length_error.png ${DOC_FIGURE_DIR}/python_length_error.png
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_screenshot.sh $<TARGET_FILE:isometric-morph> ${example_dir}/data
            ${DOC_FIGURE_DIR}/viewer_page.png
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${MATHJAX_DIR} ${DOC_OUTPUT_DIR}/html/mathjax
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${DOC_OUTPUT_DIR}/html -P ${CMAKE_CURRENT_SOURCE_DIR}/check_offline.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Building the documentation in ${CMAKE_CURRENT_BINARY_DIR}/html"
    VERBATIM)
  add_dependencies(doc make_figures isometric_morphing_python isometric-morph)
else()
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E echo
                        "doxygen or MathJax (libjs-mathjax) not found: install them (scripts/install-deps.sh)"
                        COMMAND ${CMAKE_COMMAND} -E false)
endif()
