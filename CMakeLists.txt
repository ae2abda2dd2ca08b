cmake_minimum_required(VERSION 3.18)
project(linespace LANGUAGES CXX)

# Release, -O2, and no floating-point contraction anywhere: the OpenCL backend
# must reproduce the reference to the bit, and an FMA changes the last bit.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# A compiler cache where one is installed (build.sh installs ccache): a file
# that did not change compiles once, in any checkout. With CCACHE_BASEDIR the
# checkout's own path drops out of the cache key (the paths that reach an
# object at all are in LINESPACE_PATH_DEFINITIONS below), so fresh clones in
# other folders, as CI makes, share it. The cache returns what the compiler
# gave for the same preprocessed input and flags. -DLINESPACE_CCACHE=OFF
# compiles everything afresh.
option(LINESPACE_CCACHE "Compile through ccache where it is installed" ON)
find_program(LINESPACE_CCACHE_PROGRAM ccache)
if(LINESPACE_CCACHE AND LINESPACE_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
      ${LINESPACE_CCACHE_PROGRAM})
endif()

option(LINESPACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(LINESPACE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Each dependency is a Debian 12 package; a missing one stops here and names it.
macro(linespace_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "${package} not found: install the Debian package '${debian_package}' "
                        "(apt-get install ${debian_package})")
  endif()
endmacro()
linespace_require(embree libembree-dev 3)
linespace_require(CGAL libcgal-dev)
linespace_require(OpenMesh libopenmesh-dev CONFIG)
linespace_require(OpenImageIO libopenimageio-dev)
linespace_require(Catch2 catch2 2)
linespace_require(OpenCL ocl-icd-opencl-dev)
linespace_require(nlohmann_json nlohmann-json3-dev)
linespace_require(CLI11 libcli11-dev)
linespace_require(fmt libfmt-dev)
linespace_require(Threads libc6-dev)
linespace_require(ZLIB zlib1g-dev)
# The viewer (viewer/, `linespace view`): a GLFW window with OpenGL and Dear ImGui.
linespace_require(glfw3 libglfw3-dev 3.3 CONFIG)
set(OpenGL_GL_PREFERENCE GLVND)
linespace_require(OpenGL libgl-dev)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
find_library(IMGUI_LIBRARY imgui)
find_library(STB_LIBRARY stb)  # Debian builds Dear ImGui against its libstb-dev (a dependency of libimgui-dev)
if(NOT IMGUI_INCLUDE_DIR OR NOT IMGUI_LIBRARY OR NOT STB_LIBRARY)
  message(FATAL_ERROR "Dear ImGui not found: install the Debian package 'libimgui-dev' (apt-get install libimgui-dev)")
endif()
# Debian 12's OpenImageIO target names /usr/include/opencv4 even when OpenCV is
# not installed; drop include folders that do not exist.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")

# common/: everything every backend shares (common/README.md): the portable
# core the kernels compile (common/portable/), the host's scene model and
# buffers (common/), scene input (common/scene_input/) and outputs
# (common/outputs/). write_image and read_image come from OpenImageIO (linespace_images) in the
# full build and from a PNG writer of our own in the GPU bundle (below).
file(GLOB COMMON_SOURCES CONFIGURE_DEPENDS common/*.cpp common/scene_input/*.cpp common/outputs/*.cpp)
list(REMOVE_ITEM COMMON_SOURCES ${CMAKE_SOURCE_DIR}/common/outputs/image_files_oiio.cpp
     ${CMAKE_SOURCE_DIR}/common/outputs/image_files_png.cpp)
add_library(linespace_common STATIC ${COMMON_SOURCES})
target_include_directories(linespace_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(linespace_common PUBLIC OpenMeshCore nlohmann_json::nlohmann_json fmt::fmt ZLIB::ZLIB)
add_library(linespace_images STATIC common/outputs/image_files_oiio.cpp)
target_link_libraries(linespace_images PUBLIC linespace_common OpenImageIO::OpenImageIO)
# The checkout's paths reach only the files that use them (the scene search
# path, the plot script, the tests), so every other object is the same in any
# checkout (a compiler cache such as ccache can share it).
set(LINESPACE_PATH_DEFINITIONS
  LINESPACE_SHARED_SCENES="${CMAKE_SOURCE_DIR}/../shared/scenes"
  LINESPACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_source_files_properties(common/scene_input/scene_loader.cpp app/measure/python_script.cpp
  PROPERTIES COMPILE_DEFINITIONS "${LINESPACE_PATH_DEFINITIONS}")
# NVIDIA FLIP, installed by build.sh into the build's venv ($LINESPACE_FLIP overrides it).
set_source_files_properties(validation/flip_metric.cpp
  PROPERTIES COMPILE_DEFINITIONS LINESPACE_FLIP_DEFAULT="${CMAKE_BINARY_DIR}/venv/bin/flip")

# reference/: the readable single-threaded implementation (CGAL only where it clips).
file(GLOB REFERENCE_SOURCES CONFIGURE_DEPENDS reference/*.cpp)
add_library(linespace_reference STATIC ${REFERENCE_SOURCES})
target_link_libraries(linespace_reference PUBLIC linespace_common CGAL::CGAL)

# validation/: Embree ground truth and the comparison of results.
file(GLOB VALIDATION_SOURCES CONFIGURE_DEPENDS validation/*.cpp)
list(REMOVE_ITEM VALIDATION_SOURCES ${CMAKE_SOURCE_DIR}/validation/embree_left_out.cpp)
add_library(linespace_validation STATIC ${VALIDATION_SOURCES})
target_link_libraries(linespace_validation PUBLIC linespace_images embree)

# gpu/: the OpenCL backend. The kernels and the portable headers they include
# (all of common/portable/, and only those) are embedded into a generated
# source, so the binary runs anywhere.
file(GLOB GPU_KERNELS CONFIGURE_DEPENDS gpu/kernels/*.cl gpu/kernels/*.h)
file(GLOB PORTABLE_HEADERS CONFIGURE_DEPENDS common/portable/*.h)
set(GPU_EMBEDDED ${GPU_KERNELS} ${PORTABLE_HEADERS})
string(REPLACE ";" "|" _gpu_embedded_arg "${GPU_EMBEDDED}")
set(GPU_EMBEDDED_CPP ${CMAKE_BINARY_DIR}/generated/gpu_embedded_sources.cpp)
add_custom_command(OUTPUT ${GPU_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${GPU_EMBEDDED_CPP} -DSOURCES=${_gpu_embedded_arg}
          -P ${CMAKE_SOURCE_DIR}/gpu/embed_sources.cmake
  DEPENDS ${GPU_EMBEDDED} ${CMAKE_SOURCE_DIR}/gpu/embed_sources.cmake
  COMMENT "Embedding the OpenCL kernels and common/ headers" VERBATIM)
file(GLOB GPU_SOURCES CONFIGURE_DEPENDS gpu/*.cpp)
add_library(linespace_gpu STATIC ${GPU_SOURCES} ${GPU_EMBEDDED_CPP})
target_link_libraries(linespace_gpu PUBLIC linespace_common OpenCL::OpenCL)

# app/: the commands of the command line tool (libraries, so tests can call them).
# linespace_app_portable holds the commands that need neither Embree,
# OpenImageIO nor a window (render, bench, dump, devices, play) with what they
# use; it leaves validation/embree_backend.h and write_image to the binary that
# links it. linespace_app holds the rest.
set(APP_PORTABLE_SOURCES structure/auto_settings structure/backend_factory options/backend_options commands/bench_command
    session/camera_moves session/camera_path commands/devices_command commands/dump_command options/layout_option
    options/line_space_rule commands/play_command session/preview measure/ray_sets commands/render_command options/scene_options
    options/sort_option options/ray_kind_option options/trace_option
    measure/scene_rays measure/scene_summary structure/structure_builder)
list(TRANSFORM APP_PORTABLE_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/app/)
list(TRANSFORM APP_PORTABLE_SOURCES APPEND .cpp)
add_library(linespace_app_portable STATIC ${APP_PORTABLE_SOURCES})
target_link_libraries(linespace_app_portable PUBLIC linespace_reference linespace_gpu CLI11::CLI11)
file(GLOB APP_SOURCES CONFIGURE_DEPENDS app/*.cpp app/*/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_SOURCE_DIR}/app/main.cpp ${CMAKE_SOURCE_DIR}/app/commands/left_out_commands.cpp
     ${APP_PORTABLE_SOURCES})
add_library(linespace_app STATIC ${APP_SOURCES})
target_link_libraries(linespace_app PUBLIC linespace_app_portable linespace_validation)
# viewer/: the window of `linespace view`, linked into the linespace binary alone
# (Debian's libimgui.a holds the GLFW and OpenGL 3 backends; its OpenGL 3
# backend loads libGL itself).
file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS viewer/*.cpp)
add_executable(linespace app/main.cpp ${VIEWER_SOURCES})
target_include_directories(linespace PRIVATE ${IMGUI_INCLUDE_DIR})
target_link_libraries(linespace PRIVATE linespace_app ${IMGUI_LIBRARY} ${STB_LIBRARY} glfw OpenGL::GL ${CMAKE_DL_LIBS})

# The GPU bundle's binary (bash build.sh bundle, gpu/bundle/README.md): the
# same libraries without Embree, OpenImageIO and the viewer, its images written
# by png_encoder.h. Its shared libraries are found in lib/ beside it, through
# an RPATH (not RUNPATH: it also applies to the libraries those load).
option(LINESPACE_BUILD_BUNDLE "Build linespace_bundle, the binary of the GPU bundle" ON)
if(LINESPACE_BUILD_BUNDLE)
  add_library(linespace_left_out STATIC app/commands/left_out_commands.cpp validation/embree_left_out.cpp
              common/outputs/image_files_png.cpp)
  target_link_libraries(linespace_left_out PUBLIC linespace_common CLI11::CLI11)
  add_executable(linespace_bundle app/main.cpp)
  target_compile_definitions(linespace_bundle PRIVATE LINESPACE_BUNDLE)
  target_link_libraries(linespace_bundle PRIVATE linespace_app_portable linespace_left_out)
  target_link_options(linespace_bundle PRIVATE -Wl,--disable-new-dtags)
  set_target_properties(linespace_bundle PROPERTIES BUILD_RPATH "\$ORIGIN/lib")
endif()

# Tests: one Catch2 binary, each TEST_CASE registered with ctest. The fuzz
# targets' bodies (tests/fuzz/*.cpp) are in it too, registered by name for
# tests/test_fuzz_regressions.cpp, which replays their regression inputs.
enable_testing()
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp tests/fuzz/*.cpp)
add_executable(linespace_tests ${TEST_SOURCES})
target_link_libraries(linespace_tests PRIVATE linespace_app Catch2::Catch2)
# The paths reach tests/test_paths.cpp alone (tests/test_paths.h).
set_source_files_properties(tests/test_paths.cpp PROPERTIES COMPILE_DEFINITIONS
                            "LINESPACE_BINARY=\"$<TARGET_FILE:linespace>\";${LINESPACE_PATH_DEFINITIONS}")
add_dependencies(linespace_tests linespace)
include(Catch)
# A test case that lacks an input (a mesh, an OpenCL device) exits with 77:
# ctest reports it as skipped, not passed (tests/test_inputs.h).
catch_discover_tests(linespace_tests PROPERTIES SKIP_RETURN_CODE 77)
# The GPU bundle (gpu/bundle/) made in its quick form and run with `run.sh
# --quick` in an empty environment on whatever OpenCL device this machine has,
# so that the GPU run keeps working where no GPU is lent.
if(LINESPACE_BUILD_BUNDLE)
  add_test(NAME bundle_quick COMMAND bash ${CMAKE_SOURCE_DIR}/gpu/bundle/test-bundle.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(bundle_quick PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The stress suite alone (issue 6, tests/test_stress.cpp) with only the sources
# it needs, for the sanitizer run of CI (.ci/run): a sanitizer build of every
# test takes too long on 2 cores. Not built by default.
add_library(linespace_stress_app STATIC EXCLUDE_FROM_ALL app/structure/backend_factory.cpp app/options/backend_options.cpp
            app/options/layout_option.cpp app/options/line_space_rule.cpp app/options/sort_option.cpp
            app/options/trace_option.cpp app/structure/structure_builder.cpp app/commands/stress_command.cpp)
target_link_libraries(linespace_stress_app PUBLIC linespace_reference linespace_validation linespace_gpu CLI11::CLI11)
add_executable(linespace_stress_tests EXCLUDE_FROM_ALL tests/test_main.cpp tests/test_stress.cpp tests/test_paths.cpp)
target_link_libraries(linespace_stress_tests PRIVATE linespace_stress_app Catch2::Catch2)

# tests/fuzz/: libFuzzer targets of every input parser (docs/fuzzing.md), in a
# clang build folder of their own; off by default.
option(LINESPACE_FUZZ "Build the libFuzzer targets of tests/fuzz/ (needs clang)" OFF)
if(LINESPACE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
