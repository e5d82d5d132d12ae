# libFuzzer targets (clang only): configure with -DRASTERSTEP_FUZZ=ON and clang, as
# tools/fuzz does. Each target links core_io built with the same sanitizers.
foreach(target scene obj image lesson)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE rs_core_io)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The image decoder itself instrumented (see stb_image_instrumented.cpp). One check is
# left out there: on an empty IDAT chunk stb calls memcpy(NULL, data, 0), undefined in the
# letter of C and harmless (nothing is copied); tests/fuzz/corpus/image/png-empty-idat.
target_sources(fuzz_image PRIVATE stb_image_instrumented.cpp)
set_source_files_properties(stb_image_instrumented.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
target_link_libraries(fuzz_image PRIVATE PkgConfig::STB)
