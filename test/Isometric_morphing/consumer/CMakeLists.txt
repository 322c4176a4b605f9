# A separate project that uses the package as a user's project would (run by the consumer_* tests): with
# find_package from an install prefix (CMAKE_PREFIX_PATH), or with add_subdirectory of the source tree
# (-DISOMETRIC_MORPHING_SOURCE_DIR=...).
cmake_minimum_required(VERSION 3.21)
project(Isometric_morphing_consumer LANGUAGES CXX)

# Below the package's C++17: the target must raise it (compile feature cxx_std_17).
set(CMAKE_CXX_STANDARD 14)
set(ISOMETRIC_MORPHING_SOURCE_DIR "" CACHE PATH "Use this source tree with add_subdirectory instead of find_package")
if(ISOMETRIC_MORPHING_SOURCE_DIR)
  add_subdirectory(${ISOMETRIC_MORPHING_SOURCE_DIR} isometric_morphing)
else()
  find_package(Isometric_morphing 0.1 CONFIG REQUIRED)
endif()

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Isometric_morphing)
