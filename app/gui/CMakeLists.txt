# rasterstep: the window app (GLFW + Dear ImGui 1.86 + OpenGL). It plays core's
# timelines and draws what core returns; glref draws the same scene with OpenGL in the
# app's own (compatibility) context.
find_package(glfw3 CONFIG REQUIRED)
find_package(OpenGL REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Dear ImGui's GLFW and OpenGL3 backends, compiled from Debian's libimgui-dev as shipped.
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(rs_imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp
                                     ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(rs_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(rs_imgui_backends PUBLIC PkgConfig::IMGUI glfw OpenGL::GL ${CMAKE_DL_LIBS})
# Not ours to fix: 1.86's GL loader fills a 53-entry table from a longer name list (UBSan
# reports it), so the backends are built without the sanitizers; our code keeps them.
if(RASTERSTEP_SANITIZE)
  target_compile_options(rs_imgui_backends PRIVATE -fno-sanitize=all)
endif()

# The app's model and its text (no GL, no ImGui): tested headless in gui_model_tests (tests/gui_*_test.cpp).
add_library(rs_gui_model STATIC session.cpp playback.cpp formulas.cpp formulas_geometry.cpp formulas_scanline.cpp formulas_pixel.cpp layout.cpp progress.cpp)
find_package(nlohmann_json CONFIG REQUIRED)
target_link_libraries(rs_gui_model PUBLIC rs_core_io PRIVATE nlohmann_json::nlohmann_json rs_warnings)

add_executable(rasterstep main.cpp window.cpp gl_image.cpp soak.cpp groups.cpp
               panel_stage.cpp panel_values.cpp panel_final.cpp panel_camera.cpp
               panel_opengl.cpp panel_timeline.cpp panel_scene.cpp panel_texture.cpp panel_light.cpp panel_chart.cpp panel_lesson.cpp panel_shading.cpp)
target_compile_definitions(rasterstep PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(rasterstep PRIVATE rs_gui_model rs_glref rs_imgui_backends CLI11::CLI11 rs_version rs_warnings)
add_dependencies(rasterstep rs_version_commit)
