// The page reefc writes for -o NAME.html: one offline file with the very .glb inside, and,
// in a real browser (headless Chromium), it loads without errors and draws the model.
// REEF_VIEWER_HTML and REEF_VIEWER_GLB are the page and the .glb of one spec at one quality
// (ctest compiles them first); REEF_CHROMIUM is the browser, empty when none was found.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "reef/export/html.hpp"
#include "support/read_text.hpp"
#include "support/paths.hpp"

namespace reef {
namespace {

using test::read_text;

namespace fs = std::filesystem;

// A decoder of its own, so that the page's base64 is not judged by the code that wrote it.
std::vector<unsigned char> decode_base64(const std::string& text) {
  auto digit = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=' || c == '\n') continue;
    const int d = digit(c);
    if (d < 0) throw std::runtime_error(std::string("not base64: '") + c + "'");
    acc = (acc << 6) | std::uint32_t(d);
    if ((bits += 6) >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

// The text of the element that holds the .glb.
std::string embedded_base64(const std::string& page) {
  const std::string open = "<script type=\"application/octet-stream\" id=\"reef-glb\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos) return {};
  const std::size_t begin = from + open.size();
  const std::size_t end = page.find("</script>", begin);
  std::string text = page.substr(begin, end - begin);
  std::erase_if(text, [](char c) { return c == '\n'; });
  return text;
}

TEST(HtmlViewer, Base64IsRfc4648InLinesOf76) {
  auto b64 = [](std::string_view s) {
    return base64_lines(std::span(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
  };
  // RFC 4648, section 10.
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
  // 57 bytes make one full line; a break only between lines, never at the end.
  const std::string line57(57, 'x'), line114(114, 'x');
  EXPECT_EQ(b64(line57).size(), 76u);
  EXPECT_EQ(b64(line57).find('\n'), std::string::npos);
  EXPECT_EQ(b64(line114).size(), 153u);
  EXPECT_EQ(b64(line114)[76], '\n');
  std::vector<unsigned char> all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<unsigned char>(i);
  EXPECT_EQ(decode_base64(base64_lines(all)), all);
}

TEST(HtmlViewer, TitleIsEscapedAndEveryFieldFilled) {
  HtmlOptions o;
  o.title = "a<b> & 'c\"";
  o.background = {1, 2, 255};
  const std::vector<unsigned char> glb{'g', 'l', 'T', 'F'};
  const std::string page = encode_html(glb, o);
  EXPECT_EQ(page.find("a<b>"), std::string::npos);
  EXPECT_NE(page.find("<title>a&lt;b&gt; &amp; &#39;c&quot;</title>"), std::string::npos);
  EXPECT_NE(page.find("background: #0102ff;"), std::string::npos);
  EXPECT_EQ(page.find("@@REEF_"), std::string::npos);
  EXPECT_EQ(embedded_base64(page), "Z2xURg==");
  EXPECT_NE(page.find("THREE.GLTFLoader"), std::string::npos);
  EXPECT_NE(page.find("three.js r" + three_js_revision()), std::string::npos);
  EXPECT_NE(three_js_revision(), "unknown");
}

// The libraries go in byte for byte, in the order they need one another.
TEST(HtmlViewer, ThreeJsInlinedWhole) {
  const std::string page = encode_html({}, HtmlOptions{});
  std::size_t last = 0;
  for (const char* file : {"three.min.js", "examples/js/loaders/GLTFLoader.js", "examples/js/controls/OrbitControls.js"}) {
    const std::string js = read_text(fs::path(REEF_THREE_DIR) / file);
    ASSERT_GT(js.size(), 10000u) << file;
    const std::size_t at = page.find("<script>\n" + js + "\n</script>");
    ASSERT_NE(at, std::string::npos) << file << " is not in the page whole";
    EXPECT_GT(at, last) << file << " comes too early";
    last = at;
  }
}

// reefc writes the page as it writes a .glb: whole or not at all, an earlier page kept.
TEST(HtmlViewer, ReefcWritesThePageAtomically) {
  const fs::path dir = fs::temp_directory_path() / ("reef_html_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ball.yaml") << "version: 1\nscene:\n  - kind: point\n    name: ball\n    radius: 1\n";
  std::ofstream(dir / "bad.yaml") << "version: 1\nscene:\n  - kind: point\n    radus: 1\n";
  auto reefc = [&](const std::string& spec) {
    const std::string cmd = std::string("CI=true ") + REEF_REEFC + " compile " + (dir / spec).string() + " -o " +
                            (dir / "ball.html").string() + " --quiet 2>/dev/null";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(reefc("ball.yaml"), 0);
  const std::string page = read_text(dir / "ball.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("<title>ball</title>"), std::string::npos);
  const std::vector<unsigned char> glb = decode_base64(embedded_base64(page));
  EXPECT_EQ(std::string(glb.begin(), glb.begin() + std::min<std::ptrdiff_t>(4, std::ssize(glb))), "glTF");
  EXPECT_EQ(reefc("bad.yaml"), 1);
  EXPECT_EQ(read_text(dir / "ball.html"), page);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3u) << "a stray file beside the page";
  fs::remove_all(dir);
}

class Page : public ::testing::Test {
 protected:
  void SetUp() override {
    page = read_text(html_path);
    ASSERT_FALSE(page.empty()) << html_path;
  }
  const fs::path html_path = REEF_VIEWER_HTML, glb_path = REEF_VIEWER_GLB;
  std::string page;
};

// The page carries the very bytes reefc writes to a .glb of the same spec.
TEST_F(Page, EmbeddedGlbRoundTrips) {
  const std::string glb = read_text(glb_path);
  ASSERT_GT(glb.size(), 1000u);
  const std::vector<unsigned char> decoded = decode_base64(embedded_base64(page));
  ASSERT_EQ(decoded.size(), glb.size());
  EXPECT_TRUE(std::string(decoded.begin(), decoded.end()) == glb) << "the same size, other bytes";
}

// Nothing in the page may fetch: no http(s) URL outside comments except XML namespace
// names (createElementNS takes them as identifiers), and no src, href or url() in the markup.
TEST_F(Page, NoNetworkReferences) {
  const std::regex in_comment(R"((^|\n)[ \t]*(\*|/\*|//)[^\n]*$|(^|[^:])//[^"'\n]*$)");
  const std::regex namespace_name(R"(^http://www\.w3\.org/(1999/xhtml|2000/svg)["'])");
  std::string lower = page;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::size_t urls = 0, allowed = 0;
  for (std::size_t at = 0; (at = lower.find("http", at)) != std::string::npos; ++at) {
    if (lower.compare(at, 7, "http://") != 0 && lower.compare(at, 8, "https://") != 0) continue;
    ++urls;
    // What stands before the URL on its line, at most 200 characters (three.min.js is one line).
    const std::size_t line = page.rfind('\n', at);
    const std::size_t from = std::max(line == std::string::npos ? 0 : line, at > 200 ? at - 200 : 0);
    const std::string before = page.substr(from, at - from);
    const std::string after = page.substr(at, 40);
    if (std::regex_search(after, namespace_name) || std::regex_search(before, in_comment)) {
      ++allowed;
      continue;
    }
    ADD_FAILURE() << "a URL outside a comment: ..." << before.substr(before.size() > 60 ? before.size() - 60 : 0) << after
                  << "...";
  }
  EXPECT_EQ(allowed, urls);
  // Only three.js's own comments and namespace names: a handful, not none.
  EXPECT_GT(urls, 0u);

  // The markup outside <script> elements refers to nothing either.
  std::string markup;
  for (std::size_t pos = 0;;) {
    const std::size_t open = page.find("<script", pos);
    markup += page.substr(pos, open == std::string::npos ? std::string::npos : open - pos);
    if (open == std::string::npos) break;
    const std::size_t close = page.find("</script>", open);
    ASSERT_NE(close, std::string::npos);
    markup += page.substr(open, page.find('>', open) + 1 - open);  // the tag itself, attributes and all
    pos = close;
  }
  for (const char* ref : {"src=", "href=", "url(", "@import", "<link", "<iframe", "<img"})
    EXPECT_EQ(markup.find(ref), std::string::npos) << ref;
  // Not a module: an import statement would need a URL to resolve.
  EXPECT_EQ(page.find("type=\"module\""), std::string::npos);
}

// Headless Chromium on a page, with WebGL on SwiftShader and every host name unresolvable,
// so that a page needing the network could not load. Console messages go to stderr.
struct BrowserRun {
  int code = -1;
  std::string out, err;
};

BrowserRun chromium(const fs::path& page, const std::string& mode) {
  static int runs = 0;
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(runs++);
  const fs::path profile = fs::temp_directory_path() / ("reef_chromium_" + tag);
  const fs::path err_file = fs::temp_directory_path() / ("reef_chromium_err_" + tag);
  const std::string cmd = std::string("timeout 300 ") + REEF_CHROMIUM +
                          " --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader"
                          " --disable-quic --no-first-run --disable-background-networking --disable-component-update"
                          " --disable-sync '--host-resolver-rules=MAP * ~NOTFOUND' --user-data-dir=" +
                          profile.string() +
                          " --enable-logging=stderr --v=0 --virtual-time-budget=10000 --window-size=800,600 " + mode +
                          " 'file://" + fs::absolute(page).string() + "' 2>" + err_file.string();
  BrowserRun r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err_file);
  fs::remove(err_file);
  fs::remove_all(profile);
  return r;
}

// The page's console messages; SwiftShader's notes on its own speed ("GPU stall due to
// ReadPixels", when headless Chromium reads a frame back) are the browser's, not the page's.
std::vector<std::string> console_messages(const std::string& err) {
  std::vector<std::string> out;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    const bool console = line.find(":CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos;
    if (console && line.find("GL Driver Message (OpenGL, Performance") == std::string::npos) out.push_back(line);
  }
  return out;
}

// What the page says of itself: loading, loaded or "error: ...".
std::string reef_state(const std::string& dom) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex(R"re(data-reef-state="([^"]*)")re"))) return "(no data-reef-state)";
  return m[1].str();
}

class Browser : public Page {
 protected:
  void SetUp() override {
    Page::SetUp();
    if (HasFatalFailure()) return;
    if (std::string(REEF_CHROMIUM).empty() || !fs::exists(REEF_CHROMIUM))
      GTEST_SKIP() << "Chromium not found (tools/setup.sh installs it)";
  }
};

TEST_F(Browser, PageLoadsWithoutConsoleErrors) {
  const BrowserRun r = chromium(html_path, "--dump-dom");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(reef_state(r.out), "loaded");
  // The caption counts what the page drew: the .glb's triangles.
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(id="status">[0-9,]+ triangles, )"))) << r.out.substr(0, 2000);
  std::string messages;
  for (const std::string& m : console_messages(r.err)) messages += m + "\n";
  EXPECT_EQ(messages, "") << "the page wrote to the console";
}

// The harness sees a page that fails: a broken model is reported, on the page and in the state.
TEST_F(Browser, BrokenModelIsReported) {
  const std::string good = embedded_base64(page);
  ASSERT_FALSE(good.empty());
  std::string broken = page;
  broken.replace(broken.find(good.substr(0, 76)), 76, std::string(76, 'A'));  // the magic "glTF" gone
  const fs::path path = fs::temp_directory_path() / ("reef_broken_" + std::to_string(::getpid()) + ".html");
  std::ofstream(path, std::ios::binary) << broken;
  const BrowserRun r = chromium(path, "--dump-dom");
  fs::remove(path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(reef_state(r.out).rfind("error: cannot read the model", 0), 0u) << reef_state(r.out);
  EXPECT_NE(r.out.find("cannot show the model: "), std::string::npos);
}

// The screenshot shows the model: enough pixels unlike the background, at the centre,
// framed whole, in the anemone's warm colours (from the .glb's vertex colours).
TEST_F(Browser, ScreenshotShowsTheModel) {
  const fs::path png = fs::temp_directory_path() / ("reef_viewer_" + std::to_string(::getpid()) + ".png");
  const BrowserRun r = chromium(html_path, "--screenshot=" + png.string());
  ASSERT_EQ(r.code, 0) << r.err;
  int w = 0, h = 0, channels = 0;
  unsigned char* rgb = stbi_load(png.string().c_str(), &w, &h, &channels, 3);
  fs::remove(png);
  ASSERT_NE(rgb, nullptr) << "no screenshot: " << r.err;
  ASSERT_EQ(w, 800);
  ASSERT_EQ(h, 600);
  auto at = [&](int x, int y) { return rgb + 3 * (std::size_t(y) * std::size_t(w) + std::size_t(x)); };
  // The page's background, #c9ced6, fills the top corners.
  const std::array<int, 3> bg{201, 206, 214};
  for (int x : {0, w - 1})
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at(x, 0)[k], bg[k], 2) << "corner " << x;
  auto is_model = [&](int x, int y) {
    const unsigned char* p = at(x, y);
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(p[k]) - bg[k]));
    return d > 24;
  };
  // Above the caption, which sits in the bottom 64 rows.
  const int rows = h - 64;
  std::size_t count = 0;
  double warm = 0;
  int x0 = w, x1 = -1, y0 = rows, y1 = -1;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < w; ++x)
      if (is_model(x, y)) {
        ++count;
        warm += int(at(x, y)[0]) - int(at(x, y)[2]);
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  int centre = 0;  // of the 21 x 21 pixels at the middle of the picture
  for (int y = h / 2 - 10; y <= h / 2 + 10; ++y)
    for (int x = w / 2 - 10; x <= w / 2 + 10; ++x) centre += is_model(x, y);
  stbi_image_free(rgb);
  const double fraction = double(count) / (double(w) * rows);
  EXPECT_GT(fraction, 0.08) << count << " model pixels";
  ASSERT_GT(count, 0u);
  EXPECT_GT(centre, 21 * 21 / 2);
  EXPECT_GT(x0, 2);
  EXPECT_LT(x1, w - 3);
  EXPECT_GT(y0, 2);
  EXPECT_LT(y1, rows - 1);
  EXPECT_NEAR((x0 + x1) / 2.0, w / 2.0, 0.1 * w) << "model spans x " << x0 << ".." << x1;
  EXPECT_NEAR((y0 + y1) / 2.0, h / 2.0, 0.1 * h) << "model spans y " << y0 << ".." << y1;
  EXPECT_GT(warm / double(count), 15.0) << "mean red minus blue of the model";
}

}  // namespace
}  // namespace reef
