# The fuzzer: clang's libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer, optimized but with the
# CGAL and Eigen assertions on (no NDEBUG), so that a broken invariant is a finding too.
add_executable(fuzz_pose_pair fuzz_pose_pair.cpp)
target_link_libraries(fuzz_pose_pair PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings)
target_compile_options(fuzz_pose_pair PRIVATE -O1 -g -UNDEBUG -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_pose_pair PRIVATE -fsanitize=fuzzer,address,undefined)

# The fuzzer of the tool's command line (src/tool_options.cpp), with the same instrumentation.
add_executable(fuzz_options fuzz_options.cpp ${PROJECT_SOURCE_DIR}/src/tool_options.cpp
               ${PROJECT_SOURCE_DIR}/src/option_values.cpp ${PROJECT_SOURCE_DIR}/src/help_text.cpp
               ${PROJECT_SOURCE_DIR}/src/viewer_assets.cpp)
isometric_morphing_viewer_assets(fuzz_options)
target_link_libraries(fuzz_options PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings)
target_compile_options(fuzz_options PRIVATE -O1 -g -UNDEBUG -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_options PRIVATE -fsanitize=fuzzer,address,undefined)
