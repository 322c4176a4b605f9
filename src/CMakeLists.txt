# The contact-sheet renderer, shared by the tool (--preview) and the manual's figures.
add_library(isometric_morph_contact_sheet STATIC contact_sheet.cpp)
target_include_directories(isometric_morph_contact_sheet PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(isometric_morph_contact_sheet SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(isometric_morph_contact_sheet PRIVATE PkgConfig::OSMESA Isometric_morphing_warnings)

# glibc's allocator tuned for large meshes, shared by the tool and the speed benchmark.
add_library(isometric_morph_tuned_allocator STATIC tuned_allocator.cpp)
target_include_directories(isometric_morph_tuned_allocator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isometric_morph_tuned_allocator PRIVATE Isometric_morphing_warnings)

# The tool, one unit per concern: options, output plan and transaction, signals, frame loop, metrics, glTF, the
# viewer page.
add_executable(isometric-morph isometric_morph.cpp tool_options.cpp help_text.cpp output_transaction.cpp
               output_plan.cpp interruption.cpp frame_loop.cpp metrics_json.cpp gltf_animation_writer.cpp
               tool_morph.cpp option_values.cpp viewer_page.cpp viewer_assets.cpp)
isometric_morphing_viewer_assets(isometric-morph)
target_link_libraries(isometric-morph PRIVATE CGAL::Isometric_morphing Isometric_morphing_warnings Threads::Threads
                      isometric_morph_contact_sheet isometric_morph_tuned_allocator nlohmann_json::nlohmann_json)
install(TARGETS isometric-morph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
