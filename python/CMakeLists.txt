# The Python module isometric_morphing, built with pybind11 (Debian: pybind11-dev, python3-dev, python3-numpy) from
# the package's headers and the tool's pose checks and morph, so that its frames are the tool's.
# Debian's python3 is the one the module is for: it is preferred where another one (pyenv, a venv) comes first
# in PATH; give Python_EXECUTABLE to choose another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)
set(ISOMETRIC_MORPHING_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)  # the documentation's figure runs it
find_package(nlohmann_json 3 REQUIRED)  # the glTF asset's JSON
pybind11_add_module(isometric_morphing_python MODULE NO_EXTRAS isometric_morphing_module.cpp
                    ${PROJECT_SOURCE_DIR}/src/tool_morph.cpp ${PROJECT_SOURCE_DIR}/src/option_values.cpp
                    ${PROJECT_SOURCE_DIR}/src/gltf_animation_writer.cpp ${PROJECT_SOURCE_DIR}/src/output_transaction.cpp
                    ${PROJECT_SOURCE_DIR}/src/output_plan.cpp)
set_target_properties(isometric_morphing_python PROPERTIES OUTPUT_NAME isometric_morphing
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(isometric_morphing_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(isometric_morphing_python PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings
                      nlohmann_json::nlohmann_json)
# Where Debian's python3 finds modules installed under the prefix (/usr/local/lib/python3.11/dist-packages).
set(ISOMETRIC_MORPHING_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python module is installed, under CMAKE_INSTALL_PREFIX")
install(TARGETS isometric_morphing_python LIBRARY DESTINATION ${ISOMETRIC_MORPHING_PYTHON_INSTALL_DIR} COMPONENT python)
if(ISOMETRIC_MORPHING_BUILD_TESTS AND ISOMETRIC_MORPHING_BUILD_TOOL)
  # pytest (Debian: python3-pytest); the frames are compared with the tool's.
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ISOMETRIC_MORPH_TOOL=$<TARGET_FILE:isometric-morph>")
endif()
if(ISOMETRIC_MORPHING_BUILD_EXAMPLES)
  # The Python example (matplotlib: Debian's python3-matplotlib) on the sample pair.
  add_test(NAME example_python_morph_sample_pair
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/Isometric_morphing/python/morph_sample_pair.py
                   ${PROJECT_SOURCE_DIR}/examples/Isometric_morphing/data/finger0.ply
                   ${PROJECT_SOURCE_DIR}/examples/Isometric_morphing/data/finger1.ply
                   ${PROJECT_BINARY_DIR}/examples/Isometric_morphing/example_output/python)
  set_tests_properties(example_python_morph_sample_pair PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
