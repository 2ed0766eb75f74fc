# The compiler: spec reading, validation, lowering, creature generators and reefc.
set(REEF_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schema/reef.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${REEF_SCHEMA_FILE})
file(READ ${REEF_SCHEMA_FILE} REEF_SCHEMA_TEXT)
configure_file(src/check/schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp @ONLY)
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/reef/compiler/version.hpp @ONLY)

# A creature is a folder under creatures/: its sources join the library without a line here.
file(GLOB REEF_CREATURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/creatures/*/*.cpp)
add_library(reef_compiler
  src/source/document.cpp src/source/diagnostic.cpp src/source/reader.cpp src/source/excerpt.cpp src/source/sarif.cpp
  src/check/schema.cpp ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp
  src/lower/access.cpp src/lower/builder.cpp src/lower/lower.cpp src/lower/phyllotaxis.cpp src/lower/dermasterias.cpp src/lower/pattern.cpp
  creatures/registry.cpp ${REEF_CREATURE_SOURCES}
  src/dump/tree_dump.cpp src/dump/tree_diff.cpp src/dump/golden.cpp src/dump/reference.cpp
  src/compile.cpp src/population.cpp
  src/timeline/timeline.cpp src/timeline/frames.cpp src/timeline/cli.cpp
)
target_include_directories(reef_compiler PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/creatures)
target_include_directories(reef_compiler PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(reef_compiler PUBLIC reef_runtime nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:reef_flags> yaml-cpp)

add_executable(reefc src/cli/main.cpp)
target_link_libraries(reefc PRIVATE reef_compiler reef_flags CLI11::CLI11)
set_target_properties(reefc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Installed as a library (Reef::compiler) with its public headers, and reefc.
set_target_properties(reef_compiler PROPERTIES EXPORT_NAME compiler)
install(TARGETS reef_compiler EXPORT ReefTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/reef/compiler DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/reef)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/reef/compiler/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/reef/compiler)
install(TARGETS reefc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
