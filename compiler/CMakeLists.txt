# The compiler: spec reading, validation, lowering, creature generators and reefc.
# SARIF's informationUri and the docs' address: where this copy of Reef is published.
set(REEF_HOMEPAGE_URL "https://example.invalid/reef" CACHE STRING "Where Reef's documentation lives (a URL)")
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/reef/compiler/version.hpp @ONLY)

# A creature is a folder under creatures/: its sources join the library without a line here.
file(GLOB REEF_CREATURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/creatures/*/*.cpp)
# Private headers (the lowering's context and access, the source excerpts, reefc's console
# and report, the timeline commands): never installed, seen by the compiler itself and,
# through reef_compiler_internal, by the tests.
add_library(reef_compiler_internal INTERFACE)
target_include_directories(reef_compiler_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/internal)

add_library(reef_compiler
  src/source/document.cpp src/source/diagnostic.cpp src/source/reader.cpp src/source/excerpt.cpp src/source/sarif.cpp src/source/input.cpp
  src/check/schema.cpp src/check/describe.cpp src/check/warnings.cpp src/schema/vocabulary.cpp src/schema/spec_schema.cpp
  src/lower/access.cpp src/lower/node_reader.cpp src/lower/builder.cpp src/lower/lower.cpp src/lower/phyllotaxis.cpp src/lower/pattern.cpp src/lower/pattern_params.cpp src/lower/surface_scatter.cpp src/lower/settings.cpp src/lower/colour_pattern.cpp
  src/lower/bed.cpp src/lower/bed_params.cpp
  creatures/registry.cpp ${REEF_CREATURE_SOURCES}
  src/schema/kind_schema.cpp
  src/dump/tree_dump.cpp src/dump/tree_diff.cpp src/dump/tree_lines.cpp src/dump/golden.cpp src/dump/reference.cpp
  src/compile.cpp src/population.cpp
  src/timeline/timeline.cpp src/timeline/schema.cpp src/timeline/frames.cpp src/timeline/cli.cpp
  src/api/commands.cpp src/api/console.cpp src/api/explain.cpp src/api/report.cpp src/api/pipeline.cpp src/api/writers.cpp src/api/front_door.cpp src/api/merge.cpp
  src/api/lsp.cpp src/lsp/transport.cpp src/lsp/locate.cpp src/lsp/language.cpp src/lsp/server.cpp
)
target_include_directories(reef_compiler PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(reef_compiler PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(reef_compiler PUBLIC reef_runtime nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:reef_flags> $<BUILD_INTERFACE:reef_compiler_internal> $<BUILD_INTERFACE:reef_runtime_internal> yaml-cpp)

# reefc watch's server: cpp-httplib (Debian's libcpp-httplib-dev, a shared library whose
# pkg-config file carries the build flags it was made with), in reefc alone: the installed
# library needs no HTTP server.
find_path(REEF_HTTPLIB_INCLUDE httplib.h REQUIRED DOC "cpp-httplib's header (libcpp-httplib-dev)")
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(Threads REQUIRED)
add_library(reef_watch STATIC src/api/watch.cpp src/api/watch_files.cpp)
target_link_libraries(reef_watch PUBLIC reef_compiler reef_compiler_internal PkgConfig::HTTPLIB Threads::Threads
  PRIVATE reef_flags reef_runtime_internal)

add_executable(reefc src/cli/main.cpp)
target_link_libraries(reefc PRIVATE reef_compiler reef_watch reef_flags CLI11::CLI11)
set_target_properties(reefc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Its man page and bash completion, written from its own --help after every link.
add_custom_command(TARGET reefc POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DREEFC=$<TARGET_FILE:reefc> -DOUT_DIR=${PROJECT_BINARY_DIR}
    -P ${PROJECT_SOURCE_DIR}/cmake/reefc_manual.cmake
  COMMENT "Writing reefc.1 and reefc.bash from reefc --help" VERBATIM)

# Installed as a library (Reef::compiler) with its public headers, and reefc.
set_target_properties(reef_compiler PROPERTIES EXPORT_NAME compiler)
install(TARGETS reef_compiler EXPORT ReefTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Its headers are the build's: the one installed (reef/reef.hpp) is in the top-level
# REEF_FRONT_DOOR list.
install(TARGETS reefc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_BINARY_DIR}/reefc.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_BINARY_DIR}/reefc.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME reefc)
