# core: the algorithms of the lecture notes, C++20 and GLM only.
# core_io adds loading and saving (JSON scenes, OBJ meshes, PNG/BMP images) with
# nlohmann-json and stb. Neither links OpenGL, GLFW or ImGui, and boundary.h makes
# their headers fail to compile here.
add_library(rs_core STATIC
  camera/camera.cpp
  shading/shading.cpp
  scene/mesh.cpp
  scene/scene.cpp
  scene/stage_size.cpp
  scene/fingerprint.cpp
  image/compare.cpp
  raster/edges.cpp
  raster/polygon_shape.cpp
  image/framebuffer.cpp
  raster/scan_line.cpp
  raster/tiler.cpp
  raster/span_kernel.cpp
  raster/span_recorded.cpp
  raster/span_textured.cpp
  raster/depth_plane.cpp
  pipeline/clip.cpp
  pipeline/vertex_stage.cpp
  pipeline/faces.cpp
  pipeline/pass.cpp
  pipeline/pipeline.cpp
  pipeline/workers.cpp
  pipeline/explain.cpp
  trace/timeline.cpp
  trace/fill_counts.cpp
  texture/texture.cpp
  texture/procedural.cpp
  measure/stepping_error.cpp
  shadow/projected.cpp
  shadow/shadow_buffer.cpp
  measure/shadow_reference.cpp
  pipeline/shadow_cache.cpp
  measure/exact.cpp
  measure/measure.cpp
  measure/chart.cpp
  measure/needs.cpp
  lesson/lesson.cpp
)
target_include_directories(rs_core PUBLIC ${CMAKE_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(rs_core PUBLIC glm::glm Threads::Threads PRIVATE rs_warnings)
target_compile_options(rs_core PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/boundary.h)
# Core's float arithmetic is done as written: a * b + c is never fused into one rounding
# behind its back (as GCC would where the processor has fused multiply-add), since the
# vertex transform and the light pass's depth round as Mesa's do (vertex_stage.h,
# depth_plane.h), and the fast path and the recorder must agree to the bit.
target_compile_options(rs_core PRIVATE -ffp-contract=off)
# The tiler's chunk loops are written to be vectorized; -O3 lets GCC do it, and
# -fno-trapping-math lets it turn the clamps of toByte and depthAt (float and double
# selects) into SIMD blends. Results are unchanged: no fast-math, every operation in the
# same order, IEEE arithmetic throughout (the flag only drops the promise that a
# floating-point exception trap would fire where the source compares).
# framebuffer.cpp clears the targets (a million depths at 1024 x 1024), a loop that -O2
# leaves scalar.
set_source_files_properties(pipeline/pipeline.cpp image/framebuffer.cpp raster/span_kernel.cpp
                            PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")

add_library(rs_core_io STATIC
  io/json_reader.cpp
  io/scene_textures.cpp
  io/scene_shadows.cpp
  io/scene_json.cpp
  io/model_scene.cpp
  io/scene_writer.cpp
  io/obj.cpp
  io/files.cpp
  io/image_io.cpp
  io/lesson_json.cpp
)
target_link_libraries(rs_core_io PUBLIC rs_core PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB rs_warnings)
target_compile_options(rs_core_io PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/boundary.h)
# (The data is found from the program's own file: core/io/files.h, dataDirectory.)
