# gs_fuzz_font: the libFuzzer target over the font loader and the generators (issue 8).
# core's sources are compiled again here with the fuzzer's coverage instrumentation and
# AddressSanitizer + UndefinedBehaviorSanitizer; the rest of the build is unaffected.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GLYPHSCOPE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(gs_fuzz_font ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_font.cpp ${GS_CORE_SOURCES})
target_include_directories(gs_fuzz_font PRIVATE ${CMAKE_SOURCE_DIR}/core)
target_link_libraries(gs_fuzz_font PRIVATE Freetype::Freetype glm::glm PkgConfig::HARFBUZZ PkgConfig::FRIBIDI Threads::Threads)
# -Wshadow=local is GCC's spelling; clang warns that it does not know it.
target_compile_options(gs_fuzz_font PRIVATE -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer -Wno-unknown-warning-option)
target_link_options(gs_fuzz_font PRIVATE -fsanitize=fuzzer,address,undefined)
