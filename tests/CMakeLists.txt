find_package(GTest REQUIRED)
include(GoogleTest)

add_library(reef_test_support INTERFACE)
target_include_directories(reef_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(reef_test_support INTERFACE
  REEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REEF_BINARY_DIR="${PROJECT_BINARY_DIR}" REEF_REEFC="$<TARGET_FILE:reefc>")
target_link_libraries(reef_test_support INTERFACE reef_flags GTest::gtest GTest::gtest_main)

function(reef_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE reef_compiler reef_runtime reef_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

reef_test(reef_runtime_tests
  runtime/kernel_test.cpp runtime/primitive_test.cpp runtime/operator_test.cpp runtime/warp_test.cpp
  runtime/surface_search_test.cpp runtime/mesh_check_test.cpp runtime/mesher_test.cpp runtime/gltf_test.cpp
  runtime/render_test.cpp)
reef_test(reef_compiler_tests
  compiler/flat_field_test.cpp compiler/reader_test.cpp compiler/schema_test.cpp compiler/phyllotaxis_test.cpp compiler/stomphia_test.cpp
  compiler/invalid_specs_test.cpp)
reef_test(reef_golden_tests e2e/golden_test.cpp)
reef_test(reef_cli_tests e2e/cli_test.cpp)
add_dependencies(reef_cli_tests reefc)

# End to end: compile every example, then check the written file twice, with our own
# independent manifold check and with the Khronos validator.
add_executable(reef_glb_check e2e/example_mesh_test.cpp)
target_link_libraries(reef_glb_check PRIVATE reef_runtime reef_test_support)
find_program(NODE_EXECUTABLE node REQUIRED)
file(GLOB REEF_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.yaml ${PROJECT_SOURCE_DIR}/examples/*.json)
foreach(spec ${REEF_EXAMPLES})
  get_filename_component(name ${spec} NAME_WE)
  set(glb ${PROJECT_BINARY_DIR}/e2e/${name}.glb)
  add_test(NAME e2e.compile.${name}
    COMMAND ${CMAKE_COMMAND} -E env CI=true $<TARGET_FILE:reefc> compile ${spec} -o ${glb} --quiet)
  set_tests_properties(e2e.compile.${name} PROPERTIES FIXTURES_SETUP e2e_${name} TIMEOUT 600)
  add_test(NAME e2e.manifold.${name} COMMAND ${CMAKE_COMMAND} -E env REEF_GLB=${glb} $<TARGET_FILE:reef_glb_check>)
  add_test(NAME e2e.validator.${name}
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_gltf.mjs ${glb})
  set_tests_properties(e2e.manifold.${name} e2e.validator.${name} PROPERTIES FIXTURES_REQUIRED e2e_${name})
endforeach()
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/e2e)

# The schema judged by a second validator: ajv (tests/tools/ajv_check.mjs) must accept every
# example and reject every invalid spec that expected.json marks "schema": true.
add_test(NAME spec.ajv_agreement COMMAND ${CMAKE_COMMAND} -E env REEF_NODE=${NODE_EXECUTABLE}
  $<TARGET_FILE:reef_compiler_tests> --gtest_filter=AjvAgreement.*)

if(REEF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench bench/reef_bench.cpp)
  target_link_libraries(bench PRIVATE reef_compiler reef_runtime reef_flags benchmark::benchmark)
  target_compile_definitions(bench PRIVATE REEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
