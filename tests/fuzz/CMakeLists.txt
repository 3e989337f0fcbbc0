# libFuzzer targets (OCCNAV_FUZZ=ON; needs clang):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DOCCNAV_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz --target fuzz_loaders && scripts/fuzz 60
# The loader libraries get coverage instrumentation and ASan+UBSan; the target links libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OCCNAV_FUZZ needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake -DOCCNAV_FUZZ=ON ...")
endif()

set(OCCNAV_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
foreach(lib occnav_base occnav_sweep occnav_report)
  target_compile_options(${lib} PRIVATE ${OCCNAV_FUZZ_FLAGS})
endforeach()

add_executable(fuzz_loaders fuzz_loaders.cpp)
target_link_libraries(fuzz_loaders PRIVATE occnav_report occnav_warnings)
target_compile_options(fuzz_loaders PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
target_link_options(fuzz_loaders PRIVATE -fsanitize=fuzzer,address,undefined)

# A short run when the binary is built (scripts/fuzz runs longer ones).
add_test(NAME fuzz_loaders_short
         COMMAND fuzz_loaders -max_total_time=20 -max_len=65536 -timeout=10 -rss_limit_mb=2048
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz_loaders_short PROPERTIES LABELS fuzz TIMEOUT 120)
