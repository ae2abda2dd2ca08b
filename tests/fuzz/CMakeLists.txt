# tests/fuzz/: one libFuzzer target per input the program reads (docs/fuzzing.md),
# under AddressSanitizer and UndefinedBehaviorSanitizer. Included by the top
# CMakeLists.txt only with -DLINESPACE_FUZZ=ON, in a build folder of its own:
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINESPACE_FUZZ=ON
#   cmake --build build-fuzz --target linespace_fuzz -j1
# The targets are build-fuzz/fuzz_<name>; each links only the project sources
# its parser needs. The project's flags (-ffp-contract=off, ...) apply as everywhere.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LINESPACE_FUZZ needs clang (libFuzzer), but the C++ compiler is "
                      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. Configure a separate build folder with "
                      "CC=clang-14 CXX=clang++-14 (Debian packages 'clang-14' and 'libfuzzer-14-dev').")
endif()

# Coverage for libFuzzer, every UB report fatal (a finding, not a line of output).
set(LINESPACE_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(src ${CMAKE_SOURCE_DIR})

# Scene and mesh input (common/scene_input/) with the scene model it fills. The
# shared scenes are pointed at a folder that does not exist, so that a fuzzed
# scene file finds only the small meshes of tests/fuzz/scene.cpp.
file(GLOB FUZZ_SCENE_INPUT_SOURCES CONFIGURE_DEPENDS ${src}/common/scene_input/*.cpp)
add_library(linespace_fuzz_scene_input STATIC EXCLUDE_FROM_ALL ${FUZZ_SCENE_INPUT_SOURCES} ${src}/common/scene.cpp)
target_include_directories(linespace_fuzz_scene_input PUBLIC ${src})
target_compile_options(linespace_fuzz_scene_input PUBLIC ${LINESPACE_FUZZ_FLAGS})
target_link_libraries(linespace_fuzz_scene_input PUBLIC OpenMeshCore nlohmann_json::nlohmann_json fmt::fmt)
set_source_files_properties(${src}/common/scene_input/scene_loader.cpp PROPERTIES COMPILE_DEFINITIONS
                            LINESPACE_SHARED_SCENES="/nonexistent/linespace-fuzz-has-no-shared-scenes")

# fuzz_<name> from <name>.cpp and the project sources beyond the scene input it needs.
add_custom_target(linespace_fuzz)
function(linespace_fuzz_target name)
  add_executable(fuzz_${name} EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${ARGN})
  target_compile_definitions(fuzz_${name} PRIVATE LINESPACE_FUZZ_ENTRY)
  target_compile_options(fuzz_${name} PRIVATE ${LINESPACE_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(fuzz_${name} PRIVATE ${src})
  target_link_libraries(fuzz_${name} PRIVATE fmt::fmt)
  add_dependencies(linespace_fuzz fuzz_${name})
endfunction()

foreach(mesh_input ply obj mtl off stl scene camera)
  linespace_fuzz_target(${mesh_input})
  target_link_libraries(fuzz_${mesh_input} PRIVATE linespace_fuzz_scene_input)
endforeach()
linespace_fuzz_target(path ${src}/app/session/camera_path.cpp ${src}/app/session/camera_moves.cpp)
target_link_libraries(fuzz_path PRIVATE linespace_fuzz_scene_input)
linespace_fuzz_target(script ${src}/app/session/view_script.cpp)
linespace_fuzz_target(ids ${src}/common/outputs/output_files.cpp)
