include(Catch)

# Catch2's main, compiled once for every test program.
add_library(orient_test_main OBJECT support/main.cpp)
target_link_libraries(orient_test_main PUBLIC Catch2::Catch2)

# The core library, tested directly: one file per module, the generic property tester,
# and the lecture's examples.
add_executable(orient_core_tests
  core/test_libm.cpp
  core/test_quaternion.cpp
  core/test_euler.cpp
  core/test_matrix.cpp
  core/test_axis_angle.cpp
  core/test_interpolate.cpp
  core/test_keyframes.cpp
  core/test_representation.cpp
  core/test_properties.cpp
  core/test_diagnose.cpp
  core/test_preset.cpp
  core/test_rational.cpp
  core/test_times.cpp
  core/test_chars.cpp
  core/test_look_at.cpp
  io/test_number.cpp
  io/test_formats.cpp
  io/test_argument.cpp
  io/test_blocks.cpp
  lecture/test_lecture.cpp)
target_include_directories(orient_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_core_tests PRIVATE orient_test_main orient_io orient_warnings)
# --warn NoTests: a name CTest mangles (a ";" splits it) fails rather than running nothing.
catch_discover_tests(orient_core_tests TEST_PREFIX "core: " EXTRA_ARGS --warn NoTests)

# The binary, run as a user runs it: exit statuses, messages, numbers.
add_executable(orient_cli_tests
  support/process.cpp
  cli/test_cli.cpp
  cli/test_errors.cpp
  cli/test_interp.cpp
  cli/test_check.cpp
  cli/test_hardening.cpp
  cli/test_conventions.cpp
  cli/test_poses.cpp
  cli/test_animation.cpp
  cli/test_statistics.cpp
  cli/test_options.cpp
  cli/test_explain.cpp
  cli/test_fields.cpp
  cli/test_hostile.cpp
  cli/test_times.cpp
  cli/test_delta.cpp
  cli/test_homework.cpp
  cli/test_threads.cpp
  cli/test_chunks.cpp
  cli/test_operations.cpp
  cli/test_tables.cpp
  lecture/test_lecture_cli.cpp)
target_include_directories(orient_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(orient_cli_tests PRIVATE ORIENT_BINARY="$<TARGET_FILE:orient>")
target_link_libraries(orient_cli_tests PRIVATE orient_test_main orient_cli orient_warnings)
add_dependencies(orient_cli_tests orient)
catch_discover_tests(orient_cli_tests TEST_PREFIX "cli: " EXTRA_ARGS --warn NoTests)

# The man page renders without a warning and names every command.
add_test(NAME "docs: man page renders cleanly and names every command"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_man.sh ${PROJECT_BINARY_DIR}/orient.1 $<TARGET_FILE:orient> ${PROJECT_SOURCE_DIR}/man/orient.1.in)

# No sin, cos, atan2, hypot or pow of the C library in src/ (the web page's bits, src/core/libm.hpp).
add_test(NAME "docs: every elementary function is orient's own, as the web page's"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_libm.sh ${PROJECT_SOURCE_DIR}/src)

# The presets and poses against the tools themselves (Blender as bpy, three.js, SciPy, evo), in
# build/oracles by scripts/oracles.sh; skipped with a message when they are missing.
set(ORIENT_ORACLES ${PROJECT_SOURCE_DIR}/build/oracles CACHE PATH "Where scripts/oracles.sh installs the oracle tools")
foreach(oracle blender blender_swing_twist three scipy_presets scipy_fields scipy_delta scipy_resample evo_poses evo_delta evo_euroc transforms3d_axes scipy_mrp scipy_lookat)
  add_test(NAME "oracle: ${oracle}"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oracles/run.sh ${ORIENT_ORACLES} ${oracle} $<TARGET_FILE:orient>)
  set_tests_properties("oracle: ${oracle}" PROPERTIES LABELS oracle SKIP_RETURN_CODE 77)
endforeach()

# The install: shell completions asked as bash asks them; find_package(orient) from an
# installed tree; the .deb cpack makes (skipped without dpkg-dev).
add_test(NAME "install: bash completes commands, options and their values"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/check_completion.sh $<TARGET_FILE:orient>)
add_test(NAME "install: find_package(orient) gives orient::core"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.sh ${PROJECT_BINARY_DIR} $<BOOL:${ORIENT_SANITIZE}>)
set_tests_properties("install: find_package(orient) gives orient::core" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "install: cpack makes a .deb that declares, holds and runs orient"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package/check_deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("install: cpack makes a .deb that declares, holds and runs orient" PROPERTIES SKIP_RETURN_CODE 77)

# A CSV over every core with GNU parallel equals one process's output (skipped without it).
add_test(NAME "example: parallel"
  COMMAND env ORIENT=$<TARGET_FILE:orient> sh ${PROJECT_SOURCE_DIR}/examples/parallel.sh --check)
set_tests_properties("example: parallel" PROPERTIES SKIP_RETURN_CODE 77)

# examples/spark_pipe.py on PySpark in local[2] equals one process (label spark; skipped
# without the PySpark and Java that scripts/oracles.sh installs).
add_test(NAME "example: spark"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/spark/check_spark.sh ${ORIENT_ORACLES} $<TARGET_FILE:orient>)
set_tests_properties("example: spark" PROPERTIES LABELS spark SKIP_RETURN_CODE 77)

# The web page (scripts/build-web.sh into build/web) in headless Chromium, against the
# binary (label browser; skipped without the page, Chromium or playwright-core).
add_test(NAME "web: the page gives the binary's output, draws the rotation, loads"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/web/check_web.sh ${PROJECT_SOURCE_DIR}/build/web $<TARGET_FILE:orient> ${ORIENT_ORACLES})
set_tests_properties("web: the page gives the binary's output, draws the rotation, loads" PROPERTIES LABELS browser SKIP_RETURN_CODE 77)

# Every example in examples/ is run and compared with its expected output.
foreach(example lecture pipeline keyframes jsonl-pipeline resample-30fps homework tum-to-euler bvh-frames blender-to-three kitti-to-tum gltf-channel continuous-euler)
  add_test(NAME "example: ${example}"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_example.sh
            ${PROJECT_SOURCE_DIR}/examples/${example}.sh $<TARGET_FILE:orient>)
endforeach()

# Golden end-to-end cases, one directory each (see golden/run.sh for the layout).
file(GLOB golden_cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*)
foreach(case_dir ${golden_cases})
  if(IS_DIRECTORY ${case_dir})
    get_filename_component(case_name ${case_dir} NAME)
    add_test(NAME "golden: ${case_name}"
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/golden/run.sh ${case_dir} $<TARGET_FILE:orient>)
  endif()
endforeach()

# The README's console examples print what they show.
add_test(NAME "docs: README examples print what they show"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.sh ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:orient>)
add_test(NAME "docs: README lists exactly orient's commands"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_commands.sh ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:orient>)

# The fuzz targets as plain programs, replaying the seed corpus and every crash ever found
# (tests/fuzz/README.md); libFuzzer campaigns are run by tests/fuzz/run.sh.
foreach(format csv jsonl json text detect)
  add_executable(orient_fuzz_replay_${format} fuzz/fuzz_records.cpp fuzz/replay.cpp)
  target_compile_definitions(orient_fuzz_replay_${format} PRIVATE ORIENT_FUZZ_FORMAT="${format}")
  target_include_directories(orient_fuzz_replay_${format} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(orient_fuzz_replay_${format} PRIVATE orient_io nlohmann_json::nlohmann_json orient_warnings)
  add_test(NAME "fuzz: ${format} reader replays the seed corpus and past crashes"
    COMMAND orient_fuzz_replay_${format} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/crashes)
endforeach()
