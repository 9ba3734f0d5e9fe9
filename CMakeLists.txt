cmake_minimum_required(VERSION 3.25)
# (No DESCRIPTION: CPack would prepend it to each package's own synopsis, below.)
project(orient VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})  # build/<preset>/orient

option(ORIENT_WERROR "Treat compiler warnings as errors" OFF)
option(ORIENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ORIENT_BUILD_TESTS "Build the Catch2 test suite" ON)
option(ORIENT_BUILD_BENCH "Build the benchmark programs in bench/" OFF)
option(ORIENT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; see tests/fuzz/run.sh)" OFF)
# A static binary starts without the dynamic loader (a one-value call costs about half as
# much; bench/README.md) and runs on any x86-64 Linux. Sanitizers need dynamic linking.
option(ORIENT_STATIC "Link the orient binary statically (glibc, libstdc++)" ON)
if(ORIENT_SANITIZE OR ORIENT_FUZZ OR EMSCRIPTEN)
  set(ORIENT_STATIC OFF)
endif()

# Every target links this one INTERFACE target: one place for warnings, sanitizers and the
# floating-point rule. -ffp-contract=off: a * b + c is two roundings in every build, never
# a fused multiply-add where the target has one (-march=native, a wasm FMA), so that the
# binary and the web page compute the same bits (src/core/libm.hpp).
add_library(orient_warnings INTERFACE)
target_compile_options(orient_warnings INTERFACE -ffp-contract=off
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wnull-dereference -Wdouble-promotion
  $<$<BOOL:${ORIENT_WERROR}>:-Werror>)
if(ORIENT_SANITIZE)
  target_compile_options(orient_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=all)
  target_link_options(orient_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(ORIENT_FUZZ)  # every target instrumented for coverage; the targets link libFuzzer itself
  target_compile_options(orient_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                   -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(orient_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(EMSCRIPTEN)
  # The web page's build (scripts/build-web.sh): orient as a WebAssembly module. The
  # header-only libraries are the host's Debian packages, seen through ORIENT_WEB_INCLUDE
  # (their directories alone: the host's /usr/include would hide emscripten's libc).
  set(ORIENT_WEB_INCLUDE "" CACHE PATH "A directory holding glm/, CLI/ and nlohmann/ (scripts/build-web.sh)")
  foreach(dep glm::glm CLI11::CLI11 nlohmann_json::nlohmann_json)
    add_library(${dep} INTERFACE IMPORTED)
    set_target_properties(${dep} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${ORIENT_WEB_INCLUDE})
  endforeach()
  add_compile_options(-fexceptions)  # orient reports bad input by exceptions
  add_link_options(-fexceptions)
else()
  find_package(glm REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3.11 REQUIRED)
endif()

include(GNUInstallDirs)
add_subdirectory(src)

if(ORIENT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(ORIENT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(ORIENT_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()

# Two packages' worth of files (cpack -G DEB makes one .deb each): "runtime" is the binary
# with its man page (made and gzipped in src/, as Debian keeps them), completions and copyright; "dev" the
# core library as a CMake package: find_package(orient) gives orient::core, its headers
# under include/orient (#include "core/quaternion.hpp"), GLM found for it.
install(TARGETS orient RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/changelog.gz
  COMMAND gzip -9nc ${PROJECT_SOURCE_DIR}/cmake/changelog > ${PROJECT_BINARY_DIR}/changelog.gz
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/changelog COMMENT "changelog.gz")
add_custom_target(orient_changelog ALL DEPENDS ${PROJECT_BINARY_DIR}/changelog.gz)
install(FILES cmake/copyright ${PROJECT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/orient
        COMPONENT runtime)
install(FILES cmake/copyright ${PROJECT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/liborient-dev
        COMPONENT dev)

install(TARGETS orient_core EXPORT orientTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY src/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/orient/core COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT orientTargets NAMESPACE orient:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orient COMPONENT dev)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/orientConfig.cmake.in ${PROJECT_BINARY_DIR}/orientConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orient)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/orientConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/orientConfig.cmake ${PROJECT_BINARY_DIR}/orientConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/orient COMPONENT dev)

# cpack -G DEB: orient_VERSION_ARCH.deb (the binary: a static one depends on nothing) and
# liborient-dev_VERSION_ARCH.deb (depends on libglm-dev, which its headers include).
set(CPACK_PACKAGE_NAME orient)
set(CPACK_PACKAGE_CONTACT "orient maintainers <maintainers@orient.example.org>")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME orient)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)  # libc, libstdc++ of a dynamic binary; none of a static one
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "3D rotations on the command line
Converts, composes, interpolates and checks rotations between Euler angles (12
sequences, intrinsic and extrinsic), quaternions, rotation matrices, axis-angle
and rotation vectors, record by record on CSV and JSON streams.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME liborient-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libglm-dev")
set(CPACK_DEBIAN_DEV_DESCRIPTION "3D rotation library of orient (C++20, static)
The core of the orient tool: exact conversions between Euler angles,
quaternions, matrices and axis-angle, interpolation and averaging, as the
CMake package orient (find_package(orient), target orient::core).")
include(CPack)

# `cmake --build --preset dev --target format` formats the sources (if clang-format is there).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE orient_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.[ch]pp
       ${PROJECT_SOURCE_DIR}/tests/*.[ch]pp ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_custom_target(format COMMAND ${CLANG_FORMAT} -i ${orient_sources} COMMENT "clang-format")
endif()
