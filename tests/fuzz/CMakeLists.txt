# libFuzzer targets, one per input format and one that detects the format (clang only).
foreach(format csv jsonl json text detect)
  add_executable(orient_fuzz_${format} fuzz_records.cpp)
  target_compile_definitions(orient_fuzz_${format} PRIVATE ORIENT_FUZZ_FORMAT="${format}")
  target_include_directories(orient_fuzz_${format} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(orient_fuzz_${format} PRIVATE orient_io nlohmann_json::nlohmann_json orient_warnings)
  target_link_options(orient_fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
