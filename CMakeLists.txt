# rasterstep: a step-through visualizer of the classic rendering pipeline.
# Parts (see CONVENTIONS.md and docs/): core/ (no OpenGL), app/glref (the OpenGL oracle),
# app/cli (rasterstep-cli), tests/ (GoogleTest through ctest).
cmake_minimum_required(VERSION 3.25)
project(rasterstep VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The browser build (tools/web, docs/web.md): core and the app only, by emscripten.
if(EMSCRIPTEN)
  add_subdirectory(app/web)
  return()
endif()

option(RASTERSTEP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(RASTERSTEP_FUZZ)
  # The fuzz targets and everything they link: AddressSanitizer, UndefinedBehaviorSanitizer
  # (with the float checks), and the coverage libFuzzer steers by.
  set(RS_FUZZ_SANITIZERS address,undefined,float-cast-overflow,float-divide-by-zero)
  add_compile_options(-fsanitize=${RS_FUZZ_SANITIZERS},fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RS_FUZZ_SANITIZERS})
endif()
if(RASTERSTEP_SANITIZE)
  # GCC's -fsanitize=undefined leaves out float-cast-overflow (a float or double too large
  # for the integer it is converted to) and float-divide-by-zero: both are asked for.
  set(RS_SANITIZERS address,undefined,float-cast-overflow,float-divide-by-zero)
  add_compile_options(-fsanitize=${RS_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RS_SANITIZERS})
endif()

# Warnings for our own targets only (third-party headers are system headers).
add_library(rs_warnings INTERFACE)
target_compile_options(rs_warnings INTERFACE -Wall -Wextra -Werror)

find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# The data, as the programs find it (core/io/files.h, dataDirectory): installed, in
# PREFIX/share/rasterstep beside PREFIX/bin; in a build tree, in BUILD/share/rasterstep,
# links to the sources made here, so that no binary names the source tree.
set(RS_BUILD_DATA ${CMAKE_BINARY_DIR}/share/rasterstep)
file(MAKE_DIRECTORY ${RS_BUILD_DATA})
file(GLOB RS_ASSET_ENTRIES RELATIVE ${CMAKE_SOURCE_DIR}/assets ${CMAKE_SOURCE_DIR}/assets/*)
foreach(entry ${RS_ASSET_ENTRIES})
  if(NOT EXISTS ${RS_BUILD_DATA}/${entry})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/assets/${entry} ${RS_BUILD_DATA}/${entry} SYMBOLIC)
  endif()
endforeach()
if(NOT EXISTS ${RS_BUILD_DATA}/lessons)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/lessons ${RS_BUILD_DATA}/lessons SYMBOLIC)
endif()

add_subdirectory(core)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)

# Installing (docs/install.md): cmake --install build --prefix PREFIX, or the .deb.
include(GNUInstallDirs)
install(TARGETS rasterstep rasterstep-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rasterstep)
install(DIRECTORY lessons/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rasterstep/lessons FILES_MATCHING PATTERN "*.json")
install(FILES README.md CONVENTIONS.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES lessons/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/lessons)
add_subdirectory(app/package)

# libFuzzer targets (tools/fuzz builds them with clang into build-fuzz/).
option(RASTERSTEP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(RASTERSTEP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
