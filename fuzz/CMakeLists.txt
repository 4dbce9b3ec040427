# libFuzzer targets; configure with clang and -DLIGHTLAB_BUILD_FUZZERS=ON:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DLIGHTLAB_BUILD_FUZZERS=ON
#   cmake --build build-fuzz --target gltf_fuzzer
#   ./build-fuzz/fuzz/gltf_fuzzer -max_total_time=60 fuzz/corpus/gltf
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LIGHTLAB_BUILD_FUZZERS needs clang (libFuzzer)")
endif()
set(LIGHTLAB_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
# Instrument the loader and core too, not just the fuzzer's own file.
target_compile_options(lightlab_assets PRIVATE ${LIGHTLAB_FUZZ_FLAGS})
target_compile_options(lightlab_core PRIVATE ${LIGHTLAB_FUZZ_FLAGS})
add_executable(gltf_fuzzer gltf_fuzzer.cpp)
target_compile_options(gltf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(gltf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(gltf_fuzzer PRIVATE LightLab::Assets lightlab_warnings)

add_executable(scene_fuzzer scene_fuzzer.cpp)
target_compile_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(scene_fuzzer PRIVATE LightLab::Core lightlab_warnings)
