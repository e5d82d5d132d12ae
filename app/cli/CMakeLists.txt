add_executable(rasterstep-cli main.cpp common.cpp scene_options.cpp verb_render.cpp verb_trace.cpp
               verb_explain.cpp verb_bench.cpp verb_measure.cpp verb_lesson.cpp verb_glref.cpp verb_compare.cpp record_json.cpp)
target_link_libraries(rasterstep-cli PRIVATE rs_glref_osmesa rs_core_io CLI11::CLI11 nlohmann_json::nlohmann_json rs_version rs_warnings)
add_dependencies(rasterstep-cli rs_version_commit)
