# Every test goes through ctest. Core tests link core only (no OpenGL); the oracle tests
# run glref under OSMesa; the CLI tests run rasterstep-cli as a user would.
include(GoogleTest)

# Under the sanitizers, Mesa's own leaks are suppressed (see lsan.supp); reports fail the test.
set(RS_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

function(rs_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main rs_warnings)
  target_compile_definitions(${name} PRIVATE RASTERSTEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${RS_TEST_ENVIRONMENT}")
endfunction()

rs_test(core_tests camera_test.cpp shading_test.cpp mesh_test.cpp scene_test.cpp compare_test.cpp texture_test.cpp)
target_link_libraries(core_tests PRIVATE rs_core)

rs_test(pipeline_tests tiler_test.cpp stability_test.cpp timeline_test.cpp values_test.cpp stepping_test.cpp
        specular_test.cpp shadow_test.cpp shadow_buffer_test.cpp measure_test.cpp failures_test.cpp
        lesson_test.cpp span_kernel_test.cpp span_recorded_test.cpp)
target_link_libraries(pipeline_tests PRIVATE rs_core_io)

rs_test(io_tests scene_json_test.cpp obj_test.cpp image_io_test.cpp)
target_link_libraries(io_tests PRIVATE rs_core_io)

rs_test(oracle_tests glref_oracle_test.cpp pipeline_oracle_test.cpp texture_oracle_test.cpp shadow_oracle_test.cpp)
target_link_libraries(oracle_tests PRIVATE rs_glref_osmesa rs_core_io)

# The app's model (session, playback, layout, formulas), with no window.
rs_test(gui_model_tests gui_formulas_test.cpp gui_formulas_walk_test.cpp gui_session_test.cpp gui_layout_test.cpp)
target_link_libraries(gui_model_tests PRIVATE rs_gui_model)

# rasterstep-cli as a user runs it: exit codes, one-line errors, nothing half-written.
add_test(NAME CliBehavesAsDocumented
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:rasterstep-cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(CliBehavesAsDocumented PROPERTIES ENVIRONMENT "${RS_TEST_ENVIRONMENT}")

# measure --quick, as CI checks it: every method, finite numbers, the fronts, the orderings.
add_test(NAME MeasureQuickIsComplete
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/measure_cli_test.sh $<TARGET_FILE:rasterstep-cli>)
set_tests_properties(MeasureQuickIsComplete PROPERTIES ENVIRONMENT "${RS_TEST_ENVIRONMENT}" TIMEOUT 900)

# rasterstep, the window app, under Xvfb: screenshots checked by region.
# (Under the sanitizers, every run is several times slower: the layout sweep runs at one
# window and font, 1280 x 800 at 2, the hardest, and the switch and clicker runs are left
# to the normal build; every other check runs in both.)
if(RASTERSTEP_SANITIZE)
  set(RS_APP_TEST_MODE --sanitized)
endif()
add_test(NAME AppUnderXvfb
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/app_test.py $<TARGET_FILE:rasterstep> ${CMAKE_SOURCE_DIR} ${RS_APP_TEST_MODE})
set_tests_properties(AppUnderXvfb PROPERTIES ENVIRONMENT "${RS_TEST_ENVIRONMENT}" TIMEOUT 1200)

# The core boundary: a core file that includes OpenGL must not compile.
add_library(core_boundary_probe OBJECT EXCLUDE_FROM_ALL core_boundary_probe.cpp)
target_compile_options(core_boundary_probe PRIVATE -include ${CMAKE_SOURCE_DIR}/core/boundary.h)
target_link_libraries(core_boundary_probe PRIVATE rs_core)
add_test(NAME CoreCannotIncludeOpenGL
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target core_boundary_probe)
set_tests_properties(CoreCannotIncludeOpenGL PROPERTIES PASS_REGULAR_EXPRESSION "poisoned")

# core's folders stand in layers, none including a folder above it (docs/architecture.md).
add_test(NAME CoreFoldersStandInLayers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${CMAKE_SOURCE_DIR})

# Benchmarks: built with the tests, run by hand (docs/performance.md), never timed in ctest.
add_executable(rasterstep_bench bench/timeline_bench.cpp bench/stepping_bench.cpp bench/shadow_bench.cpp)
target_link_libraries(rasterstep_bench PRIVATE rs_core_io benchmark::benchmark rs_warnings)
target_compile_definitions(rasterstep_bench PRIVATE RASTERSTEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# cmake --install into a DESTDIR, moved, and run from / (docs/install.md).
add_test(NAME InstalledAndRunFromElsewhere
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 $<IF:$<BOOL:${RASTERSTEP_SANITIZE}>,sanitized,plain>)
set_tests_properties(InstalledAndRunFromElsewhere PROPERTIES ENVIRONMENT "${RS_TEST_ENVIRONMENT}" TIMEOUT 300)
