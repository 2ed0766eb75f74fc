cmake_minimum_required(VERSION 3.25)
project(Reef VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REEF_WERROR "Treat compiler warnings as errors" OFF)
option(REEF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REEF_SANITIZE_THREAD "Build with ThreadSanitizer; the tests are then only those that run threads" OFF)
option(REEF_BUILD_TESTS "Build the tests" ON)
option(REEF_BUILD_BENCH "Build the benchmarks" ON)
option(REEF_FUZZ "Build the libFuzzer spec fuzzer (clang only); instruments every library with ASan and UBSan" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths under the source tree hashed as relative ones, so a fresh clone elsewhere (as CI
  # makes) reuses what an earlier build compiled.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CCACHE_PROGRAM})
  # -g writes the build folder into the debug info, so ccache hashes that folder too and a
  # sanitizer tree in a fresh clone missed every object; mapped to ".", it is left out.
  add_compile_options($<$<CONFIG:Debug,RelWithDebInfo>:-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.>)
endif()

# Every test binary holds both static libraries (with their debug info in the sanitizer
# trees, some 370 MB each): lld links one in a third of GNU ld's time. Used where installed
# (tools/setup.sh --test installs it); the link options stay out of the installed package.
option(REEF_USE_LLD "Link with lld when the compiler can" ON)
if(REEF_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld REEF_HAVE_LLD)
  if(REEF_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# One place for warning and sanitizer flags, applied per target so that
# third-party headers (CGAL, tinygltf) are included as SYSTEM and stay quiet.
add_library(reef_flags INTERFACE)
target_compile_options(reef_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# g++ 12 reports false -Wrestrict errors inside std::string's operator+ at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(reef_flags INTERFACE -Wno-restrict)
endif()
if(REEF_WERROR)
  target_compile_options(reef_flags INTERFACE -Werror)
endif()
if(REEF_SANITIZE)
  # Sanitizers change inlining and g++ 12 then reports false -Wmaybe-uninitialized in
  # std::regex and boost::optional: that warning is off in this build only.
  target_compile_options(reef_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    -Wno-maybe-uninitialized)
  target_link_options(reef_flags INTERFACE -fsanitize=address,undefined)
endif()
if(REEF_SANITIZE_THREAD)
  if(REEF_SANITIZE OR REEF_FUZZ)
    message(FATAL_ERROR "ThreadSanitizer cannot be combined with AddressSanitizer: use a tree of its own")
  endif()
  target_compile_options(reef_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  target_link_options(reef_flags INTERFACE -fsanitize=thread)
endif()
if(REEF_FUZZ)
  target_compile_options(reef_flags INTERFACE -fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(reef_flags INTERFACE -fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CGAL REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

include(GNUInstallDirs)
# The front door: the only headers installed (tests/consumer checks that every other header
# of the source tree stays out of the install, and that a project builds with these alone).
set(REEF_FRONT_DOOR compiler/include/reef/reef.hpp runtime/include/reef/status.hpp)
add_subdirectory(runtime)
add_subdirectory(compiler)

if(REEF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REEF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Reef as a library: `cmake --install build --prefix P` installs reefc, the static
# libraries with the front door's headers, the schema and a CMake package, so that another
# project can find_package(Reef) and link Reef::compiler (or Reef::runtime alone).
include(CMakePackageConfigHelpers)
set(REEF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Reef)
if(REEF_SANITIZE OR REEF_FUZZ)
  # Instrumented libraries need the sanitizer runtimes wherever they are linked.
  target_link_options(reef_runtime INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
install(EXPORT ReefTargets NAMESPACE Reef:: DESTINATION ${REEF_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/ReefConfig.cmake.in ${PROJECT_BINARY_DIR}/ReefConfig.cmake
  INSTALL_DESTINATION ${REEF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ReefConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ReefConfig.cmake ${PROJECT_BINARY_DIR}/ReefConfigVersion.cmake
  DESTINATION ${REEF_INSTALL_CMAKEDIR})
install(FILES schema/reef.schema.json schema/REFERENCE.md DESTINATION ${CMAKE_INSTALL_DATADIR}/reef)
install(FILES ${REEF_FRONT_DOOR} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/reef)
