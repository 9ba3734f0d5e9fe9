# Core: pure rotation mathematics. Never prints; throws orient::InvalidValue.
add_library(orient_core STATIC
  core/chars.cpp
  core/libm.cpp
  core/quaternion.cpp
  core/euler.cpp
  core/matrix.cpp
  core/axis_angle.cpp
  core/interpolate.cpp
  core/keyframes.cpp
  core/frame.cpp
  core/preset.cpp
  core/pose.cpp
  core/continuity.cpp
  core/rational.cpp
  core/times.cpp
  core/average.cpp
  core/look_at.cpp
  core/representation.cpp
  core/diagnose.cpp)
add_library(orient::core ALIAS orient_core)
target_include_directories(orient_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orient>)
set_target_properties(orient_core PROPERTIES EXPORT_NAME core)  # find_package(orient): orient::core
# Its headers need C++20 (a consumer gets it from the package); the warnings are this
# build's own, never exported.
target_compile_features(orient_core PUBLIC cxx_std_20)
target_link_libraries(orient_core PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:orient_warnings>)

# I/O: numbers and records in and out.
add_library(orient_io STATIC
  io/number.cpp
  io/source.cpp
  io/output.cpp
  io/format.cpp
  io/fields.cpp
  io/text.cpp
  io/csv.cpp
  io/json_reader.cpp
  io/json_writer.cpp
  io/blocks.cpp)
add_library(orient::io ALIAS orient_io)
target_include_directories(orient_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)  # (--threads: io/blocks.cpp)
target_link_libraries(orient_io PUBLIC orient_core Threads::Threads PRIVATE nlohmann_json::nlohmann_json orient_warnings)

# CLI: option parsing, one file per command, exit codes. A library so that tests can reach
# what the binary does not show (the mapping of unexpected exceptions).
add_library(orient_cli STATIC
  cli/app.cpp
  cli/errors.cpp
  cli/files.cpp
  cli/options.cpp
  cli/driver.cpp
  cli/layouts.cpp
  cli/values.cpp
  cli/cmd_convert.cpp
  cli/cmd_compose.cpp
  cli/cmd_inverse.cpp
  cli/cmd_rotate.cpp
  cli/cmd_interp.cpp
  cli/cmd_check.cpp
  cli/cmd_explain.cpp
  cli/cmd_presets.cpp
  cli/cmd_mean.cpp
  cli/cmd_align.cpp
  cli/cmd_delta.cpp
  cli/cmd_distance.cpp
  cli/cmd_random.cpp
  cli/cmd_swing_twist.cpp
  cli/cmd_lookat.cpp
  cli/cmd_completions.cpp)
target_include_directories(orient_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# --version names the commit of a git checkout (read when CMake configures; empty elsewhere).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE ORIENT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
target_compile_definitions(orient_cli PRIVATE ORIENT_VERSION="${PROJECT_VERSION}" ORIENT_COMMIT="${ORIENT_COMMIT}")
target_link_libraries(orient_cli PUBLIC orient_io CLI11::CLI11 PRIVATE orient_warnings)

add_executable(orient main.cpp)
target_link_libraries(orient PRIVATE orient_cli orient_warnings)
if(ORIENT_STATIC)
  target_link_options(orient PRIVATE -static)
endif()
if(EMSCRIPTEN)
  # orient.js + orient.wasm: createOrient(options) makes a fresh instance; the page runs
  # each command in one (callMain), its standard streams given by FS.init (web/orient-web.js).
  target_link_options(orient PRIVATE -sMODULARIZE=1 -sEXPORT_NAME=createOrient -sINVOKE_RUN=0
    -sEXIT_RUNTIME=1 -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1 -sENVIRONMENT=web,node
    "-sEXPORTED_RUNTIME_METHODS=['callMain','FS']")
  return()  # (no completions: the page has no shell)
endif()

# Shell completions, written by the binary itself from its own definitions.
set(orient_completions ${PROJECT_BINARY_DIR}/completions)
add_custom_command(
  OUTPUT ${orient_completions}/orient ${orient_completions}/_orient ${orient_completions}/orient.fish
  COMMAND ${CMAKE_COMMAND} -E make_directory ${orient_completions}
  COMMAND sh -c "\"$0\" completions bash > \"$1\"" $<TARGET_FILE:orient> ${orient_completions}/orient
  COMMAND sh -c "\"$0\" completions zsh > \"$1\"" $<TARGET_FILE:orient> ${orient_completions}/_orient
  COMMAND sh -c "\"$0\" completions fish > \"$1\"" $<TARGET_FILE:orient> ${orient_completions}/orient.fish
  DEPENDS orient
  COMMENT "Shell completions from orient's own definitions"
  VERBATIM)
add_custom_target(orient_completions ALL DEPENDS ${orient_completions}/orient)

# The man page: the template man/orient.1.in with the option table's entries put in by the
# binary (orient completions man), so that the page installed is the one the binary makes.
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/orient.1 ${PROJECT_BINARY_DIR}/orient.1.gz
  COMMAND sh -c "\"$0\" completions man < \"$1\" > \"$2\"" $<TARGET_FILE:orient> ${PROJECT_SOURCE_DIR}/man/orient.1.in
          ${PROJECT_BINARY_DIR}/orient.1
  COMMAND sh -c "gzip -9nc \"$0\" > \"$1\"" ${PROJECT_BINARY_DIR}/orient.1 ${PROJECT_BINARY_DIR}/orient.1.gz
  DEPENDS orient ${PROJECT_SOURCE_DIR}/man/orient.1.in
  COMMENT "orient.1 from man/orient.1.in and the option table"
  VERBATIM)
add_custom_target(orient_man ALL DEPENDS ${PROJECT_BINARY_DIR}/orient.1.gz)
install(FILES ${PROJECT_BINARY_DIR}/orient.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
install(FILES ${orient_completions}/orient DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        COMPONENT runtime)
install(FILES ${orient_completions}/_orient DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions
        COMPONENT runtime)
install(FILES ${orient_completions}/orient.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d
        COMPONENT runtime)
