# The browser build (tools/web; docs/web.md): core and the ImGui app, unchanged but for
# what a page lacks (OSMesa, threads, a terminal), compiled by Debian's emscripten into
# rasterstep.js + rasterstep.wasm + rasterstep.data (the preloaded lessons, scenes, meshes,
# textures and the desktop build's OpenGL pictures), with the page index.html beside them.
#
# Header-only libraries come from Debian's own packages (/usr/include), each through a
# folder of its own so that no host header reaches emscripten's compiler.
set(RS_WEB_INCLUDE ${CMAKE_BINARY_DIR}/debian-include)
file(MAKE_DIRECTORY ${RS_WEB_INCLUDE})
foreach(dir glm nlohmann stb CLI)
  if(NOT EXISTS ${RS_WEB_INCLUDE}/${dir})
    file(CREATE_LINK /usr/include/${dir} ${RS_WEB_INCLUDE}/${dir} SYMBOLIC)
  endif()
endforeach()
if(NOT RASTERSTEP_IMGUI_SOURCE)
  message(FATAL_ERROR "RASTERSTEP_IMGUI_SOURCE: the folder of Debian's imgui source package (tools/web fetches it)")
endif()
if(NOT RASTERSTEP_GL_SET)
  message(FATAL_ERROR "RASTERSTEP_GL_SET: the folder of OpenGL pictures the desktop build wrote (rasterstep --gl-set)")
endif()

add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${RS_WEB_INCLUDE})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${RS_WEB_INCLUDE})
add_library(CLI11::CLI11 INTERFACE IMPORTED)
target_include_directories(CLI11::CLI11 SYSTEM INTERFACE ${RS_WEB_INCLUDE})
# Debian's libstb holds stb_image's and stb_image_write's code compiled for the host; here
# they are compiled from the same package's headers.
add_library(rs_stb STATIC ${CMAKE_CURRENT_SOURCE_DIR}/stb_code.c)
target_include_directories(rs_stb SYSTEM PUBLIC ${RS_WEB_INCLUDE} ${RS_WEB_INCLUDE}/stb)
add_library(PkgConfig::STB ALIAS rs_stb)
add_library(Threads::Threads INTERFACE IMPORTED)

add_library(rs_warnings INTERFACE)
target_compile_options(rs_warnings INTERFACE -Wall -Wextra -Werror)

# Everything is built with C++ exceptions on: the loaders' errors are exceptions.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
add_subdirectory(${CMAKE_SOURCE_DIR}/core ${CMAKE_BINARY_DIR}/core)

# Dear ImGui 1.86 and its GLFW and OpenGL3 backends, from Debian's source package imgui.
set(IMGUI ${RASTERSTEP_IMGUI_SOURCE})
add_library(rs_imgui STATIC ${IMGUI}/imgui.cpp ${IMGUI}/imgui_draw.cpp ${IMGUI}/imgui_tables.cpp
                            ${IMGUI}/imgui_widgets.cpp ${IMGUI}/misc/cpp/imgui_stdlib.cpp
                            ${IMGUI}/backends/imgui_impl_glfw.cpp ${IMGUI}/backends/imgui_impl_opengl3.cpp)
target_include_directories(rs_imgui SYSTEM PUBLIC ${IMGUI} ${IMGUI}/backends ${IMGUI}/misc/cpp)
target_compile_definitions(rs_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)

add_subdirectory(${CMAKE_SOURCE_DIR}/app/version ${CMAKE_BINARY_DIR}/version)
set(GUI ${CMAKE_SOURCE_DIR}/app/gui)
add_executable(rasterstep ${GUI}/main.cpp ${GUI}/window.cpp ${GUI}/gl_image.cpp ${GUI}/groups.cpp ${GUI}/web.cpp
               ${GUI}/panel_stage.cpp ${GUI}/panel_values.cpp ${GUI}/panel_final.cpp ${GUI}/panel_camera.cpp
               ${GUI}/panel_opengl.cpp ${GUI}/panel_timeline.cpp ${GUI}/panel_scene.cpp ${GUI}/panel_texture.cpp
               ${GUI}/panel_light.cpp ${GUI}/panel_chart.cpp ${GUI}/panel_lesson.cpp ${GUI}/panel_shading.cpp
               ${GUI}/session.cpp ${GUI}/playback.cpp ${GUI}/formulas.cpp ${GUI}/formulas_geometry.cpp ${GUI}/formulas_scanline.cpp ${GUI}/formulas_pixel.cpp ${GUI}/layout.cpp ${GUI}/progress.cpp)
target_link_libraries(rasterstep PRIVATE rs_core_io rs_imgui nlohmann_json::nlohmann_json CLI11::CLI11 rs_version rs_warnings)
add_dependencies(rasterstep rs_version_commit)
# The data the page preloads, laid out as an installed share/rasterstep/ (core/io/files.h):
# /data holds the assets (scenes, meshes, textures), lessons/, gl/ (the desktop build's
# OpenGL pictures) and the committed chart's table.
# ("SHELL:" keeps CMake from merging the repeated --preload-file.)
set(RS_WEB_DATA "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets@/data"
                "SHELL:--preload-file ${RASTERSTEP_GL_SET}@/data/gl"
                "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/lessons@/data/lessons"
                "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/docs/speed-accuracy.csv@/data/speed-accuracy.csv"
                "SHELL:--exclude-file *.md")
target_link_options(rasterstep PRIVATE -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
                    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB -sMAXIMUM_MEMORY=2GB
                    -sEXPORTED_FUNCTIONS=_main,_rs_web_open,_rs_web_resize,_rs_web_state,_rs_web_bench
                    -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString,FS -lidbfs.js
                    ${RS_WEB_DATA})
set_target_properties(rasterstep PROPERTIES SUFFIX ".js")
# The page, beside the program.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_BINARY_DIR}/index.html COPYONLY)
