find_package(GTest REQUIRED)
include(GoogleTest)

# The paths a test needs (support/paths.hpp) in one generated translation unit, so that no
# other test object holds the clone's path and ccache serves them to any clone.
set(REEF_VIEWER_HTML ${PROJECT_BINARY_DIR}/e2e/viewer/stomphia_coccinea_72.draft.html)
set(REEF_VIEWER_GLB ${PROJECT_BINARY_DIR}/e2e/stomphia_coccinea_72.draft.glb)
# Per configuration: a multi-config generator (Ninja Multi-Config, Visual Studio) has a reefc in each.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths_$<CONFIG>.cpp CONTENT "#include \"support/paths.hpp\"
namespace reef::test::paths {
const char* const source_dir = \"${PROJECT_SOURCE_DIR}\";
const char* const binary_dir = \"${PROJECT_BINARY_DIR}\";
const char* const reefc = \"$<TARGET_FILE:reefc>\";
const char* const viewer_html = \"${REEF_VIEWER_HTML}\";
const char* const viewer_glb = \"${REEF_VIEWER_GLB}\";
}  // namespace reef::test::paths
")
add_library(reef_test_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/test_paths_$<CONFIG>.cpp)
target_include_directories(reef_test_paths PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reef_test_paths PRIVATE reef_flags)

add_library(reef_test_support INTERFACE)
target_include_directories(reef_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reef_test_support INTERFACE reef_test_paths reef_flags reef_compiler_internal reef_runtime_internal GTest::gtest
  GTest::gtest_main)

# A test tool that is missing: under CI=true configuring fails (a CI machine must never
# test less without saying so); elsewhere a warning says which tests are left out.
function(reef_require_tool found what tests)
  if(found)
    return()
  endif()
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "${what} not found, and CI=true: ${tests} would not run. Install it with tools/setup.sh --test.")
  endif()
  message(WARNING "${what} not found: ${tests} will not run. tools/setup.sh --test installs it.")
endfunction()

find_program(NODE_EXECUTABLE node REQUIRED DOC "Node.js, which runs the npm test tools of tests/tools/")
set(REEF_NPM_TOOLS_FOUND TRUE)
foreach(m gltf-validator ajv ajv-formats yaml @microsoft/sarif-multitool-linux @google/model-viewer)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/node_modules/${m})
    set(REEF_NPM_TOOLS_FOUND FALSE)
  endif()
endforeach()
reef_require_tool(${REEF_NPM_TOOLS_FOUND} "the npm test tools (tests/tools/node_modules)" "the Khronos validator, ajv and model-viewer")

# Under ThreadSanitizer only the binaries that run threads are built (the others stay out of
# `all`); see the tsan.* entries below.
set(REEF_TSAN_TESTS reef_runtime_tests reef_creature_mesh_tests reef_population_tests reef_timeline_tests reef_scale_tests)

# The GoogleTest tests of the slow tier, which the Release tree runs and the sanitizer tree
# does not: final quality, every example compiled over and over (the determinism sweep), a
# shape's property measured on meshes finer than draft (the sanitizer tree meshes the same
# creatures through the same code at draft, in e2e.compile.*.draft and the tests at draft),
# the heap's tuning (a sanitizer owns malloc) and the external checkers of reefc's output
# (ajv, the SARIF multitool), whose reefc side other tests run under the sanitizers.
set(REEF_SLOW_TESTS
  Reliability.EveryExampleGivesTheSameBytesAtOneAndTwoThreads
  Reliability.HowTheHeapIsTunedLeavesTheBytesAlone
  CreatureMesh.EveryAnemoneTipSurvivesEveryPreset
  CreatureMesh.EveryVisibleStarBumpIsInTheFinalMesh
  CreatureMesh.EveryAnemoneExampleIsGenusZeroAtEveryPreset
  Writers.EscapeResponseUnderSeedsIsEachSeedsAnimatedFile
  Contact.TidePoolAtFinalIsPreciseAndTheStarIsHeldUp
  EscapeResponse.EachCreatureRestsOnTheRock
  EscapeResponse.AFrameIsAnOrdinaryStaticFile
  AnemoneBody.ClosingAndOpeningFramesAreOnePieceOfGenusZero
  SeaUrchin.SpinesHideMostOfTheTest
  SeaUrchin.OralSideRestsOnTheGround
  Dermasterias.OralSideLiesFlatOnTheSubstrate
  AjvAgreement.AcceptsExamplesRejectsSchemaErrors
  SarifMultitool.ReefcsSarifPassesGithubsRules)
# The GoogleTest tests that drive headless Chromium: the `browser` label, as the viewer's.
set(REEF_BROWSER_TESTS
  Writers.TimelinePagePlaysTheAnimation)

# In the sanitizer tree a GoogleTest binary runs as a few ctest entries, GoogleTest's own
# shards, rather than one entry per test: each start of an instrumented binary (some 400 MB)
# costs about 0.4 s of CPU, which over its 640 entries was a fifth of that tree's test time.
# NAME=SHARDS:COST, COST being a shard's CPU seconds there, roughly, so that a fresh tree's
# ctest (which has no timings yet) starts the longest first. A binary not listed is 1:10.
# The slow and browser tests are not registered in this tree (the plain tree runs them).
set(REEF_SANITIZER_SHARDS reef_creature_mesh_tests=4:40 reef_compiler_tests=3:40 reef_runtime_tests=2:30
  reef_timeline_tests=2:30 reef_edges_cli_tests=2:30 reef_writers_tests=2:20 reef_scale_tests=2:20
  reef_diagnostics_cli_tests=2:20 reef_golden_tests=1:50 reef_material_tests=1:30 reef_golden_cli_tests=1:20)
function(reef_sharded_test name label left_out)
  set(shards 1)
  set(cost 10)
  foreach(entry ${REEF_SANITIZER_SHARDS})
    if(entry MATCHES "^${name}=([0-9]+):([0-9]+)$")
      set(shards ${CMAKE_MATCH_1})
      set(cost ${CMAKE_MATCH_2})
    endif()
  endforeach()
  math(EXPR last "${shards} - 1")
  foreach(k RANGE ${last})
    add_test(NAME ${name}/${k} COMMAND ${name} "--gtest_filter=-${left_out}" --gtest_brief=1)
    set_tests_properties(${name}/${k} PROPERTIES LABELS ${label} TIMEOUT 1800 COST ${cost}
      ENVIRONMENT "REEF_NODE=${NODE_EXECUTABLE};GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${k}")
  endforeach()
endfunction()

# A GoogleTest binary, its tests discovered one ctest entry each. The label is `e2e` for the
# binaries of e2e/ and `unit` for the others; every test gets node (REEF_NODE) so that the
# ones that run the npm tools run here and nowhere else.
function(reef_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE reef_compiler reef_runtime reef_test_support)
  if(REEF_SANITIZE_THREAD)
    if(NOT name IN_LIST REEF_TSAN_TESTS)
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
    return()
  endif()
  set(label unit)
  foreach(source ${ARGN})
    if(source MATCHES "^e2e/")
      set(label e2e)
    endif()
  endforeach()
  # A sanitizer owns malloc, so there is no glibc heap to prepare: that test runs in the
  # plain trees only, rather than showing as skipped here.
  set(left_out ${REEF_SLOW_TESTS} ${REEF_BROWSER_TESTS})
  if(REEF_SANITIZE)
    list(APPEND left_out Heap.PreparedHeapAsksForHugePages)
  endif()
  list(JOIN left_out ":" left_out)
  if(REEF_SANITIZE)
    reef_sharded_test(${name} ${label} "${left_out}")
    return()
  endif()
  list(JOIN REEF_SLOW_TESTS ":" slow)
  list(JOIN REEF_BROWSER_TESTS ":" browser)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "-${left_out}" PROPERTIES TIMEOUT 600 LABELS ${label}
    ENVIRONMENT "REEF_NODE=${NODE_EXECUTABLE}")
  # COST: a fresh tree's ctest, with no timings yet, starts the slow ones first.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "${slow}" PROPERTIES TIMEOUT 1200 LABELS slow COST 20
    ENVIRONMENT "REEF_NODE=${NODE_EXECUTABLE}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "${browser}" PROPERTIES TIMEOUT 600 LABELS browser
    ENVIRONMENT "REEF_NODE=${NODE_EXECUTABLE}")
endfunction()

# A ctest entry that runs the tests of a GoogleTest binary that `filter` selects, and fails
# when any of the filter's positive patterns selects nothing (GoogleTest 1.12 exits 0 then).
function(reef_filtered_test name binary filter)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DREEF_TEST_BINARY=$<TARGET_FILE:${binary}> "-DREEF_TEST_FILTER=${filter}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_filtered.cmake)
endfunction()

reef_test(reef_runtime_tests
  runtime/kernel_test.cpp runtime/kind_test.cpp runtime/primitive_test.cpp runtime/operator_test.cpp runtime/warp_test.cpp
  runtime/surface_search_test.cpp runtime/mesh_check_test.cpp runtime/mesher_test.cpp runtime/gltf_test.cpp
  runtime/render_test.cpp runtime/heap_test.cpp runtime/value_cache_test.cpp runtime/feature_test.cpp
  runtime/atomic_file_test.cpp)
reef_test(reef_compiler_tests
  compiler/flat_field_test.cpp compiler/creature_params_test.cpp compiler/reader_test.cpp compiler/schema_test.cpp compiler/phyllotaxis_test.cpp compiler/stomphia_test.cpp compiler/stomphia_crown_test.cpp compiler/dermasterias_test.cpp
  compiler/invalid_specs_test.cpp compiler/fuzz_regression_test.cpp compiler/pattern_test.cpp
  compiler/pattern_options_test.cpp compiler/describe_test.cpp compiler/feature_test.cpp compiler/kind_schema_test.cpp)
# The bump method's private header (compiler/src/lower/surface_scatter.hpp), tested directly.
target_include_directories(reef_compiler_tests PRIVATE ${PROJECT_SOURCE_DIR}/compiler/src)
# The bed: its expansion, its placement (meshed at draft: no instance inside another, each
# resting on the rock), its streams and its errors.
reef_test(reef_bed_tests compiler/bed_test.cpp)
reef_test(reef_golden_tests e2e/golden_test.cpp)
# Golden checks for anyone's specs (reefc tree --check): the diff, the check, the CLI.
reef_test(reef_tree_diff_tests compiler/tree_diff_test.cpp)
reef_test(reef_golden_cli_tests e2e/golden_check_test.cpp)
add_dependencies(reef_golden_cli_tests reefc)
# Scene items of several pieces (the `pieces` key).
reef_test(reef_pieces_tests compiler/pieces_test.cpp e2e/pieces_cli_test.cpp)
add_dependencies(reef_pieces_tests reefc)
# .pre-commit-hooks.yaml: it parses, and its entry runs reefc validate.
reef_test(reef_hooks_tests e2e/hooks_test.cpp)
target_link_libraries(reef_hooks_tests PRIVATE yaml-cpp)
add_dependencies(reef_hooks_tests reefc)
reef_test(reef_cli_tests e2e/cli_test.cpp)
# reefc's commands through the library, and its exit code for a bug.
reef_test(reef_api_tests compiler/api_test.cpp)
reef_test(reef_creature_mesh_tests e2e/creature_mesh_test.cpp e2e/contact_test.cpp e2e/anemone_body_test.cpp)
# Urticina and the urchin, the species written from raw nodes, measured on their meshes.
reef_test(reef_species_tests e2e/species_test.cpp)
reef_test(reef_reliability_tests e2e/reliability_test.cpp)
reef_test(reef_material_tests e2e/material_test.cpp e2e/anemone_colour_test.cpp)
reef_test(reef_timeline_tests e2e/timeline_test.cpp e2e/escape_contact_test.cpp)
add_dependencies(reef_timeline_tests reefc)
add_dependencies(reef_reliability_tests reefc)
add_dependencies(reef_cli_tests reefc)
reef_test(reef_population_tests e2e/population_test.cpp)
add_dependencies(reef_population_tests reefc)
# Many scene items: threads, shared meshes, shards and their merge (issue 29).
reef_test(reef_scale_tests e2e/scale_test.cpp)
add_dependencies(reef_scale_tests reefc)
# Diagnostics with their source line and caret, colour and SARIF: the library, then reefc
# on pipes and on a pseudo-terminal.
reef_test(reef_diagnostics_tests compiler/excerpt_test.cpp compiler/sarif_test.cpp)
reef_test(reef_diagnostics_cli_tests e2e/diagnostics_cli_test.cpp)
add_dependencies(reef_diagnostics_cli_tests reefc)
# Input and output at their edges: bounded reads, I/O errors, strict JSON, printable text,
# stdin, and the command-line conventions (issue 26).
reef_test(reef_edges_cli_tests e2e/edges_cli_test.cpp)
add_dependencies(reef_edges_cli_tests reefc)
# reefc lsp: the protocol, diagnostics, hover, completion and definition spoken over pipes
# to the server in this process; then `reefc lsp` as an editor starts it (and, below,
# under Neovim's own LSP client).
reef_test(reef_lsp_tests compiler/lsp_test.cpp)
reef_test(reef_lsp_cli_tests e2e/lsp_cli_test.cpp)
add_dependencies(reef_lsp_cli_tests reefc)
# reefc watch, driven over HTTP with cpp-httplib's client: edits, a broken edit, a save
# storm, a vanishing spec, a port in use, the signals.
reef_test(reef_watch_tests e2e/watch_test.cpp)
target_link_libraries(reef_watch_tests PRIVATE PkgConfig::HTTPLIB)
add_dependencies(reef_watch_tests reefc)

# Under ThreadSanitizer only what runs threads: scene items meshed side by side at 1 and 2
# threads, and each mesh's checks and error report beside its shading.
if(REEF_SANITIZE_THREAD)
  reef_filtered_test(tsan.scene_items_in_parallel reef_creature_mesh_tests "*TidePool*")
  # Not Mesh_3's parallel mode: Debian's TBB is not instrumented, so TSan cannot see its
  # synchronisation and reports races inside CGAL's refinement queues (none in Reef's code).
  reef_filtered_test(tsan.checks_beside_shading reef_runtime_tests "Mesher.*:Fidelity.*:-Mesher.Parallel*")
  # A population's seeds meshed side by side in reefc (which the tests run with this environment).
  reef_filtered_test(tsan.population_seeds_in_parallel reef_population_tests
    "Population.ManifestAndFilesEqualPlainCompiles:Population.ShardsUnionIsTheWhole:Population.CarriesOnPastFailedSeeds")
  # A timeline's frames lowered and its distinct meshes made side by side, compared at 1 and 2 threads.
  reef_filtered_test(tsan.timeline_frames_in_parallel reef_timeline_tests "Timeline.SameBytes*:Timeline.FramesLower*")
  set_tests_properties(tsan.checks_beside_shading PROPERTIES LABELS unit)
  set_tests_properties(tsan.scene_items_in_parallel tsan.population_seeds_in_parallel tsan.timeline_frames_in_parallel PROPERTIES LABELS e2e)
  set_tests_properties(tsan.scene_items_in_parallel tsan.checks_beside_shading tsan.population_seeds_in_parallel tsan.timeline_frames_in_parallel PROPERTIES
    TIMEOUT 1800
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
  # Alike items sharing a mesh, and shards, meshed side by side in reefc at 1, 2 and 3 threads;
  # meshes handed to the streaming writer in order while two threads wait for room, and a
  # hand-out that throws.
  reef_filtered_test(tsan.alike_items_and_shards_in_parallel reef_scale_tests
    "Scale.ManyItemsGiveTheSameBytesOnOneTwoAndThreeThreads:Scale.TwoAndThreeShardsMergeToTheWholesBytes:Scale.MeshesHandedOutInOrderAreHeldAFewAtATimeWhereHoldingAllHoldsEveryOne:Scale.AHandOutThatThrowsStopsTheMeshingAndReachesTheCaller")
  set_tests_properties(tsan.alike_items_and_shards_in_parallel PROPERTIES LABELS e2e TIMEOUT 1800
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
  return()
endif()

# End to end: compile every example, then check the written file twice, with our own
# independent manifold check and with the Khronos validator.
add_executable(reef_glb_check e2e/example_mesh_test.cpp)
target_link_libraries(reef_glb_check PRIVATE reef_runtime reef_test_support)
file(GLOB REEF_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.yaml ${PROJECT_SOURCE_DIR}/examples/*.json)
foreach(spec ${REEF_EXAMPLES})
  get_filename_component(name ${spec} NAME_WE)
  # A timeline meshes every distinct frame: draft and preview keep CI fast.
  file(STRINGS ${spec} timeline_line REGEX "^timeline:")
  set(qualities draft preview final)
  if(timeline_line)
    set(qualities draft preview)
  endif()
  # The reef bed meshes 300 creatures (1.3 to 3.6 min at draft on 2 shared cores,
  # 2026-12-21): at draft, in the Release tree only; the sanitizer tree meshes a bed of 145
  # in MeshedBed.*, through the same code.
  if(name STREQUAL "reef_bed")
    set(qualities draft)
  endif()
  foreach(quality ${qualities})
    set(glb ${PROJECT_BINARY_DIR}/e2e/${name}.${quality}.glb)
    add_test(NAME e2e.compile.${name}.${quality}
      COMMAND ${CMAKE_COMMAND} -E env CI=true $<TARGET_FILE:reefc> compile ${spec} -o ${glb} --quiet --quality ${quality})
    # Draft is the sanitizer tree's; preview and final are the slow tier, which the Release
    # tree runs (the same code meshes finer).
    set(label e2e)
    if(NOT quality STREQUAL "draft" OR name STREQUAL "reef_bed")
      set(label slow)
    endif()
    # Roughly its CPU seconds, so that a fresh tree's ctest starts the longest first.
    set(cost 10)
    if(quality STREQUAL "final" OR name MATCHES "^(reef_bed|escape_response|sea_urchin)$")
      set(cost 40)
    endif()
    set_tests_properties(e2e.compile.${name}.${quality} PROPERTIES FIXTURES_SETUP e2e_${name}_${quality} TIMEOUT 600 LABELS ${label}
      COST ${cost})
    add_test(NAME e2e.manifold.${name}.${quality} COMMAND ${CMAKE_COMMAND} -E env REEF_GLB=${glb} $<TARGET_FILE:reef_glb_check>)
    add_test(NAME e2e.validator.${name}.${quality}
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_gltf.mjs ${glb})
    set_tests_properties(e2e.manifold.${name}.${quality} e2e.validator.${name}.${quality}
      PROPERTIES FIXTURES_REQUIRED e2e_${name}_${quality} LABELS ${label})
  endforeach()
endforeach()
# The text form: a .gltf with its .bin beside it, checked the same two ways.
set(gltf ${PROJECT_BINARY_DIR}/e2e/text_form/tide_pool.gltf)
add_test(NAME e2e.compile.gltf_text
  COMMAND ${CMAKE_COMMAND} -E env CI=true $<TARGET_FILE:reefc> compile ${PROJECT_SOURCE_DIR}/examples/tide_pool.yaml -o ${gltf} --quiet)
set_tests_properties(e2e.compile.gltf_text PROPERTIES FIXTURES_SETUP e2e_gltf_text TIMEOUT 600 LABELS e2e)
add_test(NAME e2e.manifold.gltf_text COMMAND ${CMAKE_COMMAND} -E env REEF_GLB=${gltf} $<TARGET_FILE:reef_glb_check>)
add_test(NAME e2e.validator.gltf_text COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_gltf.mjs ${gltf})
set_tests_properties(e2e.manifold.gltf_text e2e.validator.gltf_text PROPERTIES FIXTURES_REQUIRED e2e_gltf_text LABELS e2e)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/e2e/text_form)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/e2e)

# The viewer page: the 72 anemone's page at draft, checked beside the .glb of the same
# compile above (the very bytes inside, nothing that would fetch), then in headless Chromium
# (it loads without a console error and draws the model). tools/setup.sh --test installs
# Chromium; without it (and not under CI=true) the Chromium tests skip and model-viewer's
# is not registered.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/e2e/viewer)
add_test(NAME e2e.viewer.compile
  COMMAND ${CMAKE_COMMAND} -E env CI=true $<TARGET_FILE:reefc> compile ${PROJECT_SOURCE_DIR}/examples/stomphia_coccinea_72.yaml
    -o ${REEF_VIEWER_HTML} --quiet --quality draft)
# The page is reefc's own writer, so its compile is e2e (the sanitizer tree runs it too).
set_tests_properties(e2e.viewer.compile PROPERTIES FIXTURES_SETUP e2e_viewer TIMEOUT 600 LABELS e2e)
find_program(REEF_CHROMIUM NAMES chromium chromium-browser DOC "Headless Chromium for the viewer page's tests")
reef_require_tool("${REEF_CHROMIUM}" "Chromium" "the viewer page's and model-viewer's tests")
if(NOT REEF_CHROMIUM)
  set(REEF_CHROMIUM "")
endif()
add_executable(reef_html_tests e2e/html_viewer_test.cpp)
target_link_libraries(reef_html_tests PRIVATE reef_runtime reef_test_support PkgConfig::STB)
target_compile_definitions(reef_html_tests PRIVATE REEF_CHROMIUM="${REEF_CHROMIUM}" REEF_THREE_DIR="${REEF_THREE_DIR}")
# One fixture each (a list does not survive gtest_discover_tests): the page's compile
# requires the .glb's, so both come first.
set_tests_properties(e2e.viewer.compile PROPERTIES FIXTURES_REQUIRED e2e_stomphia_coccinea_72_draft)
gtest_discover_tests(reef_html_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED e2e_viewer LABELS browser)
# The writer table under every command shape, the refusals before the mesh step, and a
# timeline's page played in headless Chromium (skipped without it).
reef_test(reef_writers_tests e2e/writers_test.cpp)
target_link_libraries(reef_writers_tests PRIVATE PkgConfig::STB)
target_compile_definitions(reef_writers_tests PRIVATE REEF_CHROMIUM="${REEF_CHROMIUM}")
add_dependencies(reef_writers_tests reefc)

# An animated timeline played in three.js: Debian's libjs-three, whose folder the runtime
# found (REEF_THREE_DIR) to inline it in the viewer page.
set(REEF_THREE_LOADER ${REEF_THREE_DIR}/examples/js/loaders/GLTFLoader.js)
if(NOT EXISTS ${REEF_THREE_LOADER})
  set(REEF_THREE_LOADER "")
endif()
reef_require_tool("${REEF_THREE_LOADER}" "three.js's GLTFLoader (libjs-three)" "e2e.three.escape_response.draft")
if(REEF_THREE_LOADER AND NODE_EXECUTABLE)
  add_test(NAME e2e.three.escape_response.draft
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/three_play.cjs ${PROJECT_BINARY_DIR}/e2e/escape_response.draft.glb)
  set_tests_properties(e2e.three.escape_response.draft PROPERTIES FIXTURES_REQUIRED e2e_escape_response_draft LABELS browser)
endif()
# And in a second viewer, model-viewer (tests/tools/package.json) in headless Chromium, offline.
if(REEF_CHROMIUM AND NODE_EXECUTABLE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/node_modules/@google/model-viewer/dist/model-viewer-umd.min.js)
  add_test(NAME e2e.model_viewer.escape_response.draft
    COMMAND ${NODE_EXECUTABLE} --experimental-websocket ${CMAKE_CURRENT_SOURCE_DIR}/tools/model_viewer_play.mjs
            ${PROJECT_BINARY_DIR}/e2e/escape_response.draft.glb ${REEF_CHROMIUM})
  set_tests_properties(e2e.model_viewer.escape_response.draft PROPERTIES FIXTURES_REQUIRED e2e_escape_response_draft TIMEOUT 600 LABELS browser
    COST 80)
endif()
# reefc watch's page, live in headless Chromium: an edit swaps the model in with no reload.
if(REEF_CHROMIUM AND NODE_EXECUTABLE)
  add_test(NAME e2e.watch.page
    COMMAND ${NODE_EXECUTABLE} --experimental-websocket ${CMAKE_CURRENT_SOURCE_DIR}/tools/watch_page.mjs $<TARGET_FILE:reefc> ${REEF_CHROMIUM})
  set_tests_properties(e2e.watch.page PROPERTIES TIMEOUT 600 LABELS browser)
endif()
# And in Blender (Debian's, headless), through its own glTF importer.
find_program(BLENDER_EXECUTABLE blender)
reef_require_tool("${BLENDER_EXECUTABLE}" "Blender" "e2e.blender.escape_response.draft")
if(BLENDER_EXECUTABLE)
  add_test(NAME e2e.blender.escape_response.draft
    COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
            --python ${CMAKE_CURRENT_SOURCE_DIR}/tools/blender_play.py -- ${PROJECT_BINARY_DIR}/e2e/escape_response.draft.glb)
  set_tests_properties(e2e.blender.escape_response.draft PROPERTIES FIXTURES_REQUIRED e2e_escape_response_draft LABELS browser)
endif()
# reefc lsp under a real editor: Neovim's built-in LSP client, headless, driven by a Lua
# script (tools/setup.sh --test installs Neovim).
find_program(REEF_NVIM nvim DOC "Neovim, whose built-in LSP client drives reefc lsp in e2e.lsp.neovim")
reef_require_tool("${REEF_NVIM}" "Neovim" "e2e.lsp.neovim")
if(REEF_NVIM)
  add_test(NAME e2e.lsp.neovim
    COMMAND ${CMAKE_COMMAND} -E env REEFC=$<TARGET_FILE:reefc> REEF_LSP_DIR=${PROJECT_BINARY_DIR}/e2e/lsp
            ${REEF_NVIM} --headless -u NONE -i NONE -c "luafile ${CMAKE_CURRENT_SOURCE_DIR}/e2e/lsp_neovim.lua")
  set_tests_properties(e2e.lsp.neovim PROPERTIES TIMEOUT 120 LABELS e2e)
endif()
# A filtered entry whose filter selects nothing fails (the check above, shown failing).
reef_filtered_test(ctest.empty_filter_fails reef_tree_diff_tests "NoSuchSuite.*")
set_tests_properties(ctest.empty_filter_fails PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "pattern 'NoSuchSuite[.][*]' selects no test")
# The tests that run node (the Khronos validator over the anemone's materials and every
# timeline frame, ajv over the schema and over reefc's SARIF) are discovered with the
# others, which all carry REEF_NODE.

if(REEF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench bench/reef_bench.cpp)
  target_link_libraries(bench PRIVATE reef_compiler reef_compiler_internal reef_runtime reef_runtime_internal reef_flags benchmark::benchmark
    reef_test_paths)
  target_include_directories(bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# The docs: schema/reef.schema.json is what `reefc schema` prints, schema/REFERENCE.md what
# `reefc schema --markdown` prints, and every example has a preview in docs/images/ that
# the README shows.
reef_test(reef_docs_tests e2e/docs_test.cpp)
add_dependencies(reef_docs_tests reefc)

# Reef as a library: install this build into a fresh prefix, then configure, build and run
# tests/consumer against it with find_package(Reef).
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND} -DREEF_BUILD_DIR=${PROJECT_BINARY_DIR} -DREEF_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DREEF_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DREEF_WORK_DIR=${PROJECT_BINARY_DIR}/consumer-test -DREEF_CXX=${CMAKE_CXX_COMPILER} "-DREEF_GENERATOR=${CMAKE_GENERATOR}"
    "-DREEF_FRONT_DOOR=${REEF_FRONT_DOOR}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
# It installs, then builds the consumer and compiles each installed header on its own.
set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 1500 LABELS e2e)
