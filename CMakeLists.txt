cmake_minimum_required(VERSION 3.25)
project(glyphscope VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(GLYPHSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLYPHSCOPE_INSPECTOR "Build the inspector and the image commands (GLFW, ImGui, OpenImageIO)" ON)
option(GLYPHSCOPE_FUZZ "Build the libFuzzer target gs_fuzz_font (clang only, tests/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow=local)
if(GLYPHSCOPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Freetype REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
pkg_check_modules(FRIBIDI REQUIRED IMPORTED_TARGET fribidi)

# Shaders are embedded into the binaries so results never depend on the working directory.
file(GLOB GS_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag
     ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(GS_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${GS_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GS_SHADER_CPP} -DDIR=${CMAKE_SOURCE_DIR}/shaders -P ${CMAKE_SOURCE_DIR}/shaders/embed.cmake
  DEPENDS ${GS_SHADER_FILES} ${CMAKE_SOURCE_DIR}/shaders/embed.cmake
  COMMENT "Embedding shaders")

# core: geometry, generators, reference, metrics — no GL.
file(GLOB GS_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(gs_core STATIC ${GS_CORE_SOURCES})
target_include_directories(gs_core PUBLIC core)
target_link_libraries(gs_core PUBLIC Freetype::Freetype glm::glm PkgConfig::HARFBUZZ PkgConfig::FRIBIDI)
find_package(Threads REQUIRED)
target_link_libraries(gs_core PUBLIC Threads::Threads)
if(GLYPHSCOPE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# core/gl: EGL context, programs, textures, one renderer per method.
file(GLOB GS_GL_SOURCES CONFIGURE_DEPENDS core/gl/*.cpp)
add_library(gs_gl STATIC ${GS_GL_SOURCES} ${GS_SHADER_CPP})
target_include_directories(gs_gl PUBLIC core/gl)
target_link_libraries(gs_gl PUBLIC gs_core PkgConfig::EPOXY PkgConfig::EGL)

# The command implementations shared by both executables (JSON only, no image files).
file(GLOB GS_CMD_SOURCES CONFIGURE_DEPENDS app/commands/*.cpp)
add_library(gs_commands STATIC ${GS_CMD_SOURCES})
target_include_directories(gs_commands PUBLIC app/commands)
target_link_libraries(gs_commands PUBLIC gs_gl nlohmann_json::nlohmann_json)
target_compile_definitions(gs_commands PUBLIC GLYPHSCOPE_VERSION="${PROJECT_VERSION}")
target_compile_definitions(gs_commands PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")  # table's thesis CSV

# The inspector's model without its window (state, options, persistence, copy-as-command, the
# chart run): no ImGui, GLFW or OpenImageIO, so every build has it and the tests drive it in process.
set(GS_INSPECTOR_MODEL_SOURCES ui/inspector_state.cpp app/inspector/inspector_persist.cpp
    app/inspector/inspector_options.cpp app/inspector/inspector_command.cpp app/inspector/inspector_chart.cpp)
add_library(gs_inspector_model STATIC ${GS_INSPECTOR_MODEL_SOURCES})
target_include_directories(gs_inspector_model PUBLIC app/inspector ui)
target_link_libraries(gs_inspector_model PUBLIC gs_commands)

add_executable(glyphscope-bench app/bench_main.cpp)
target_link_libraries(glyphscope-bench PRIVATE gs_commands)

if(GLYPHSCOPE_INSPECTOR)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  file(GLOB GS_UI_SOURCES CONFIGURE_DEPENDS ui/*.cpp)
  # app/commands/images and app/commands/export: the commands that write image files (render,
  # reference, compare, chart, export), in glyphscope only.
  file(GLOB GS_APP_SOURCES CONFIGURE_DEPENDS app/main.cpp app/inspector/*.cpp app/commands/images/*.cpp
       app/commands/export/*.cpp)
  list(FILTER GS_APP_SOURCES EXCLUDE REGEX "image_io_module\\.cpp$")
  list(TRANSFORM GS_INSPECTOR_MODEL_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/)
  list(REMOVE_ITEM GS_APP_SOURCES ${GS_INSPECTOR_MODEL_SOURCES})
  list(REMOVE_ITEM GS_UI_SOURCES ${GS_INSPECTOR_MODEL_SOURCES})
  # OpenImageIO only in a module beside the executable, opened on the first image read or write
  # (app/commands/images/image_io.cpp): its ~265 libraries would otherwise load with every command.
  add_library(glyphscope-imageio MODULE app/commands/images/image_io_module.cpp)
  set_target_properties(glyphscope-imageio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(glyphscope-imageio PRIVATE PkgConfig::OIIO)
  add_executable(glyphscope ${GS_APP_SOURCES} ${GS_UI_SOURCES})
  set_target_properties(glyphscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_include_directories(glyphscope PRIVATE app/inspector app/commands/images app/commands/export ui)
  target_link_libraries(glyphscope PRIVATE gs_inspector_model PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
  target_compile_definitions(glyphscope PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(glyphscope glyphscope-imageio)
  install(TARGETS glyphscope glyphscope-bench RUNTIME DESTINATION bin)
  install(TARGETS glyphscope-imageio LIBRARY DESTINATION bin)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB GS_TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.cpp)
  add_executable(gs_tests ${GS_TEST_SOURCES})
  target_include_directories(gs_tests PRIVATE tests)
  target_link_libraries(gs_tests PRIVATE gs_inspector_model GTest::gtest GTest::gtest_main)
  target_compile_definitions(gs_tests PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(gs_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  # The standalone loader of `glyphscope export` folders: EGL, epoxy, stb and nlohmann-json, no Glyphscope code.
  file(GLOB GS_LOADER_SOURCES CONFIGURE_DEPENDS tests/export_loader/*.cpp)
  add_executable(gs_export_loader ${GS_LOADER_SOURCES})
  target_link_libraries(gs_export_loader PRIVATE PkgConfig::EPOXY PkgConfig::EGL nlohmann_json::nlohmann_json)
  if(GLYPHSCOPE_INSPECTOR)
    add_dependencies(gs_tests glyphscope glyphscope-bench gs_export_loader)
  endif()
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB GS_BENCH_SOURCES CONFIGURE_DEPENDS tests/bench_*.cpp)
    if(GS_BENCH_SOURCES)
      add_executable(gs_cpu_bench ${GS_BENCH_SOURCES})
      target_link_libraries(gs_cpu_bench PRIVATE gs_core benchmark::benchmark benchmark::benchmark_main)
    endif()
  endif()
endif()
