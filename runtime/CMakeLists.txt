# The BlobTree runtime: fields, operators, warps, attributes, evaluation, search, meshing,
# export and previews. It never includes the compiler.
# A node kind's source sits beside its header in field/, ops/ or warp/: it joins the
# library without a line here.
file(GLOB REEF_KIND_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/field/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/ops/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/warp/*.cpp)
add_library(reef_runtime
  src/tree.cpp ${REEF_KIND_SOURCES}
  src/attr/colour.cpp src/attr/noise.cpp src/attr/pattern.cpp
  src/eval/evaluate.cpp src/eval/features.cpp src/eval/flat_field.cpp
  src/search/surface_search.cpp
  src/mesh/mesh_check.cpp src/mesh/mesh_tree.cpp src/mesh/parts.cpp src/mesh/sizing.cpp src/mesh/heap.cpp
  src/io/atomic_file.cpp src/io/read_file.cpp src/io/format_number.cpp
  src/render/render.cpp src/render/gif.cpp
  src/export/gltf_anim.cpp src/export/gltf_buffer.cpp
  src/export/html_viewer.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
)
# The viewer page (reefc compile -o X.html) inlines three.js (r111 in Debian 12) with its
# GLTFLoader and OrbitControls: the classic, non-module builds from Debian's libjs-three, so
# plain <script> elements need no import map; read here, so that a page fetches nothing.
find_path(REEF_THREE_DIR three.min.js PATHS /usr/share/javascript PATH_SUFFIXES three
  DOC "The folder of three.js and its examples/js (Debian's libjs-three)")
set(REEF_THREE_FILES three.min.js examples/js/loaders/GLTFLoader.js examples/js/controls/OrbitControls.js)
foreach(f ${REEF_THREE_FILES})
  if(NOT REEF_THREE_DIR OR NOT EXISTS ${REEF_THREE_DIR}/${f})
    message(FATAL_ERROR "three.js not found (${f}): install libjs-three (tools/setup.sh) or set REEF_THREE_DIR")
  endif()
  # Inlined into a <script>: its text must not end the element early.
  file(STRINGS ${REEF_THREE_DIR}/${f} closing REGEX "</[sS][cC][rR][iI][pP][tT]|<!--")
  if(closing)
    message(FATAL_ERROR "${REEF_THREE_DIR}/${f} holds '</script' or '<!--' and cannot be inlined")
  endif()
endforeach()
include(${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
reef_embed_text(${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp reef::viewer_assets
  page_template ${CMAKE_CURRENT_SOURCE_DIR}/src/export/viewer.html
  three_js ${REEF_THREE_DIR}/three.min.js
  gltf_loader_js ${REEF_THREE_DIR}/examples/js/loaders/GLTFLoader.js
  orbit_controls_js ${REEF_THREE_DIR}/examples/js/controls/OrbitControls.js
  live_js ${CMAKE_CURRENT_SOURCE_DIR}/src/export/viewer_live.js)
target_include_directories(reef_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# Private headers (the heap tuning, the value cache, sizing, parts): never installed, seen
# by the runtime itself and, through reef_runtime_internal, by the tests and the benchmark.
add_library(reef_runtime_internal INTERFACE)
target_include_directories(reef_runtime_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/internal)
target_link_libraries(reef_runtime PRIVATE $<BUILD_INTERFACE:reef_runtime_internal>)
# The object libraries' objects are inside reef_runtime itself: they and reef_flags are
# build-only. Installed, reef_runtime links what they link (CGAL's GMP and MPFR, tinygltf),
# link-only, so no CGAL header or flag reaches a consumer.
find_package(GIF REQUIRED)
target_link_libraries(reef_runtime PUBLIC glm::glm
  PRIVATE $<BUILD_INTERFACE:reef_flags> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:GIF::GIF> PkgConfig::STB TBB::tbb $<BUILD_INTERFACE:reef_cgal> $<BUILD_INTERFACE:reef_gltf>
  INTERFACE $<INSTALL_INTERFACE:$<LINK_ONLY:CGAL::CGAL>> $<INSTALL_INTERFACE:$<LINK_ONLY:TinyGLTF::TinyGLTF>>
            $<INSTALL_INTERFACE:$<LINK_ONLY:TBB::tbb>> $<INSTALL_INTERFACE:$<LINK_ONLY:gif>> $<INSTALL_INTERFACE:$<LINK_ONLY:TBB::tbbmalloc>>)

# CGAL lives in this one translation unit (about two minutes and 3 GB to compile). TBB is
# for Mesh_3's parallel mode, which only the unreproducible option turns on.
add_library(reef_cgal OBJECT src/mesh/cgal_mesher.cpp)
target_include_directories(reef_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src/internal)
target_compile_definitions(reef_cgal PRIVATE CGAL_LINKED_WITH_TBB)
target_link_libraries(reef_cgal PUBLIC CGAL::CGAL glm::glm TBB::tbb TBB::tbbmalloc PRIVATE reef_flags)
set_target_properties(reef_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
# boost::optional inside CGAL trips g++ 12's -Wmaybe-uninitialized (a known false positive) once
# sanitizers change inlining.
target_compile_options(reef_cgal PRIVATE -Wno-maybe-uninitialized)
# Mesh_3's parallel refinement copies a conflict zone whose locate_type it never set
# (CGAL 5.5, Meshes/Triangulation_mesher_level_traits_3.h:62): UBSan's enum check stops
# there. A source property, so that it comes after the sanitizer flags.
if(REEF_SANITIZE)
  set_source_files_properties(src/mesh/cgal_mesher.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=enum)
endif()

# tinygltf lives in this one translation unit.
add_library(reef_gltf OBJECT src/export/gltf_io.cpp)
target_include_directories(reef_gltf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src/internal)
target_link_libraries(reef_gltf PUBLIC TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json glm::glm PRIVATE reef_flags)

# Installed as a library (Reef::runtime) with its public headers.
set_target_properties(reef_runtime PROPERTIES EXPORT_NAME runtime)
install(TARGETS reef_runtime EXPORT ReefTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Its headers are the build's: the one installed (reef/status.hpp) is in the top-level
# REEF_FRONT_DOOR list.
