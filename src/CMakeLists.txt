# Core: pure rotation mathematics. Never prints; throws orient::InvalidValue.
add_library(orient_core STATIC
  core/quaternion.cpp
  core/euler.cpp
  core/matrix.cpp
  core/axis_angle.cpp
  core/interpolate.cpp
  core/representation.cpp
  core/diagnose.cpp)
add_library(orient::core ALIAS orient_core)
target_include_directories(orient_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_core PUBLIC glm::glm PRIVATE orient_warnings)

# I/O: numbers and records in and out.
add_library(orient_io STATIC
  io/number.cpp
  io/source.cpp
  io/output.cpp
  io/format.cpp
  io/fields.cpp
  io/text.cpp
  io/csv.cpp
  io/json.cpp)
add_library(orient::io ALIAS orient_io)
target_include_directories(orient_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_io PUBLIC orient_core PRIVATE nlohmann_json::nlohmann_json orient_warnings)

# CLI: option parsing, one file per command, exit codes.
add_executable(orient
  main.cpp
  cli/app.cpp
  cli/options.cpp
  cli/driver.cpp
  cli/cmd_convert.cpp
  cli/cmd_compose.cpp
  cli/cmd_rotate.cpp
  cli/cmd_interp.cpp
  cli/cmd_check.cpp
  cli/cmd_explain.cpp)
target_compile_definitions(orient PRIVATE ORIENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(orient PRIVATE orient_io CLI11::CLI11 orient_warnings)
