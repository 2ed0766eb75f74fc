#pragma once

// Where this build's source tree, build tree and reefc are, and the viewer page's files
// that ctest compiles first. They are defined in one translation unit that CMake writes
// (test_paths.cpp in the build tree), not as -D flags on every test: a flag holding the
// clone's path made every test object differ from clone to clone, so that a fresh CI clone
// compiled them all again instead of taking them from ccache.
namespace reef::test::paths {
extern const char* const source_dir;
extern const char* const binary_dir;
extern const char* const reefc;
extern const char* const viewer_html;
extern const char* const viewer_glb;
}  // namespace reef::test::paths

#define REEF_SOURCE_DIR (::reef::test::paths::source_dir)
#define REEF_BINARY_DIR (::reef::test::paths::binary_dir)
#define REEF_REEFC (::reef::test::paths::reefc)
#define REEF_VIEWER_HTML (::reef::test::paths::viewer_html)
#define REEF_VIEWER_GLB (::reef::test::paths::viewer_glb)
