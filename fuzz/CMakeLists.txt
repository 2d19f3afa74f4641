# libFuzzer targets, one per reader, one for scene files, one for session recordings, one for --fixture specs,
# one for experiment configurations and one for the DDS Security documents' XML
# (built with -DTELENANO_FUZZ=ON and
# CMAKE_CXX_COMPILER=clang++; the options add fuzzer-no-link + ASan/UBSan to
# everything, each fuzz executable links the libFuzzer main). make_corpus
# writes a small seed corpus from our own writers and fixtures.
foreach(_r gwy gsf nanoscope sxm ascii png)
  add_executable(fuzz_${_r} ${_r}_fuzz.cpp)
  target_link_libraries(fuzz_${_r} PRIVATE telenano::surface telenano_options)
  target_link_options(fuzz_${_r} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_scene scene_fuzz.cpp)
target_link_libraries(fuzz_scene PRIVATE telenano::objects telenano_options)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_recording recording_fuzz.cpp)
target_link_libraries(fuzz_recording PRIVATE telenano::runtime telenano_options)
target_link_options(fuzz_recording PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_config config_fuzz.cpp)
target_link_libraries(fuzz_config PRIVATE telenano::experiment telenano_options)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_fixture fixture_fuzz.cpp)
target_link_libraries(fuzz_fixture PRIVATE telenano::control telenano_options)
target_link_options(fuzz_fixture PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_permissions permissions_fuzz.cpp)
target_link_libraries(fuzz_permissions PRIVATE telenano::net telenano_options)
target_link_options(fuzz_permissions PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_make_corpus make_corpus.cpp)
target_include_directories(fuzz_make_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests/surface)
target_link_libraries(fuzz_make_corpus PRIVATE telenano::surface telenano::objects telenano::runtime telenano::net telenano_options
                                               fmt::fmt)
