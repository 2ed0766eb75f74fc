// `reefc watch` driven as a user's editor and browser drive it: the built reefc serving a
// copied spec on a free port (--port 0, the port read from its first line on stdout),
// the spec saved in place and by rename, broken, deleted and stormed, and the server's
// answers read with cpp-httplib's client.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "reef/compiler/compile.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"
#include "support/run_reefc.hpp"
#include "support/timeline_spec.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace std::chrono_literals;

// FNV-1a, 64 bits, hex: the spec hash a .glb carries, computed here on its own.
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A .glb's JSON chunk.
json glb_json(const std::string& glb) {
  if (glb.size() < 20 || glb.compare(0, 4, "glTF") != 0) return nullptr;
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  return json::parse(glb.substr(20, length));
}

// The served model's field, or null before there is one.
json model_field(const json& status, const char* key) {
  return status.contains("model") && status["model"].is_object() && status["model"].contains(key) ? status["model"][key]
                                                                                                  : json(nullptr);
}

std::string ball(double radius, const std::string& extra = "") {
  std::ostringstream s;
  s << "version: 1\nmesh: {quality: draft}\nscene:\n  - kind: point\n    name: ball\n    radius: " << radius << "\n" << extra;
  return s.str();
}

// How editors save: the new text written beside, then renamed over the file; or in place.
void save(const fs::path& spec, const std::string& text, bool by_rename = true) {
  if (!by_rename) {
    std::ofstream(spec, std::ios::binary | std::ios::trunc) << text;
    return;
  }
  const fs::path tmp = spec.parent_path() / (".#" + spec.filename().string() + ".tmp");
  std::ofstream(tmp, std::ios::binary | std::ios::trunc) << text;
  fs::rename(tmp, spec);
}

class Folder {
 public:
  Folder() : path_(fs::temp_directory_path() / ("reef_watch_" + std::to_string(::getpid()) + "_" + std::to_string(count_++))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  static inline int count_ = 0;
  fs::path path_;
};

// reefc watch in a child process, stopped (SIGTERM) when it goes out of scope.
class Watch {
 public:
  explicit Watch(const fs::path& spec, std::vector<std::string> args = {"--port", "0"}) {
    err_path_ = spec.parent_path() / ("watch_stderr_" + std::to_string(serial_++));
    int out[2];
    if (::pipe(out) != 0) return;
    std::vector<std::string> words{REEF_REEFC, "watch", spec.string()};
    words.insert(words.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      if (FILE* err = std::fopen(err_path_.c_str(), "w")) ::dup2(fileno(err), STDERR_FILENO);
      ::close(out[0]);
      ::setenv("CI", "true", 1);
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
    first_line_ = read_line(60s);
    std::smatch m;
    if (std::regex_search(first_line_, m, std::regex(R"(http://127\.0\.0\.1:([0-9]+)/)"))) port_ = std::stoi(m[1]);
  }
  ~Watch() {
    if (pid_ > 0 && code_ == kRunning) stop();
    if (out_ >= 0) ::close(out_);
  }
  int port() const { return port_; }
  const std::string& first_line() const { return first_line_; }
  std::string err() const { return test::read_text(err_path_); }
  bool running() {
    if (code_ != kRunning) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return code_ == kRunning;
  }
  // Its exit code once it has ended (within `timeout`), or -1.
  int wait(std::chrono::seconds timeout) {
    for (auto until = std::chrono::steady_clock::now() + timeout; std::chrono::steady_clock::now() < until;) {
      if (!running()) return code_;
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }
  int stop(int sig = SIGTERM) {
    if (!running()) return code_;
    ::kill(pid_, sig);
    const int code = wait(60s);
    if (code < 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      code_ = -2;
    }
    return code;
  }

  httplib::Result get(const std::string& path) const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(30, 0);
    return c.Get(path.c_str());
  }
  json status() const {
    const auto r = get("/status.json");
    return r && r->status == 200 ? json::parse(r->body) : json(nullptr);
  }
  std::string model() const {
    const auto r = get("/model.glb");
    return r && r->status == 200 ? r->body : std::string();
  }
  // The status once `done` holds (polled), or the last one seen after `timeout`.
  json wait_for(const std::function<bool(const json&)>& done, std::chrono::seconds timeout = 120s) const {
    json s;
    for (auto until = std::chrono::steady_clock::now() + timeout; std::chrono::steady_clock::now() < until;) {
      s = status();
      if (!s.is_null() && done(s)) return s;
      std::this_thread::sleep_for(20ms);
    }
    return s;
  }
  json wait_ok_after(long revision) const {
    return wait_for([&](const json& s) { return s["state"] == "ok" && s["revision"].get<long>() > revision; });
  }

 private:
  std::string read_line(std::chrono::seconds timeout) {
    std::string line;
    for (auto until = std::chrono::steady_clock::now() + timeout; std::chrono::steady_clock::now() < until;) {
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      char c;
      if (::read(out_, &c, 1) != 1) break;
      if (c == '\n') break;
      line += c;
    }
    return line;
  }
  static constexpr int kRunning = -100;
  static inline int serial_ = 0;
  pid_t pid_ = -1;
  int out_ = -1, port_ = 0, code_ = kRunning;
  std::string first_line_;
  fs::path err_path_;
};

TEST(Watch, EditRecompilesAndABrokenEditKeepsTheLastGoodModel) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.first_line() << w.err();
  const json first = w.wait_ok_after(0);
  ASSERT_EQ(first["state"], "ok") << first.dump(2) << w.err();
  EXPECT_EQ(first["revision"], 1);
  EXPECT_EQ(first["spec_hash"], fnv1a(ball(1)));
  ASSERT_TRUE(first["model"].is_object());
  EXPECT_EQ(first["model"]["revision"], 1);
  EXPECT_EQ(first["model"]["quality"], "draft");
  // The timings of the compile, stage by stage.
  ASSERT_TRUE(first["stages"].is_array());
  ASSERT_EQ(first["stages"].size(), 3u) << first.dump(2);
  EXPECT_EQ(first["stages"][0]["stage"], "load");
  EXPECT_EQ(first["stages"][1]["stage"], "mesh");
  EXPECT_GT(first["stages"][1]["seconds"].get<double>(), 0.0);
  const std::string model1 = w.model();
  ASSERT_EQ(glb_json(model1)["asset"]["extras"]["spec_hash"], fnv1a(ball(1)));
  // The very bytes reefc compile writes: one pipeline, one writer.
  const fs::path compiled = f.path() / "compiled.glb";
  ASSERT_EQ(test::run_reefc("compile " + spec.string() + " -o " + compiled.string() + " --quiet").code, 0);
  EXPECT_TRUE(test::read_text(compiled) == model1) << "the served model differs from reefc compile's";

  // A saved edit: a new revision and a new model, the new text's.
  save(spec, ball(1.5));
  const json second = w.wait_ok_after(1);
  ASSERT_EQ(second["state"], "ok") << second.dump(2);
  EXPECT_EQ(second["revision"], 2);
  const std::string model2 = w.model();
  EXPECT_NE(fnv1a(model2), fnv1a(model1));
  EXPECT_EQ(glb_json(model2)["asset"]["extras"]["spec_hash"], fnv1a(ball(1.5)));
  EXPECT_GT(second["model"]["serial"].get<long>(), first["model"]["serial"].get<long>());

  // A broken edit: the error at its line, the last good model still served.
  const std::string broken = "version: 1\nmesh: {quality: draft}\nscene:\n  - kind: point\n    radus: 1.5\n";
  save(spec, broken, false);
  const json bad = w.wait_for([](const json& s) { return s["state"] == "error"; });
  ASSERT_EQ(bad["state"], "error") << bad.dump(2);
  EXPECT_EQ(bad["revision"], 3);
  ASSERT_FALSE(bad["diagnostics"].empty());
  const json& d = bad["diagnostics"][0];
  EXPECT_EQ(d["file"], spec.string());
  EXPECT_EQ(d["line"], 5);
  EXPECT_EQ(d["column"], 5);
  EXPECT_EQ(d["pointer"], "/scene/0/radus");
  EXPECT_EQ(d["code"], "unknown-key");
  EXPECT_NE(d["text"].get<std::string>().find("^"), std::string::npos) << "the caret under the source line";
  EXPECT_EQ(bad["model"]["revision"], 2);
  EXPECT_EQ(w.model(), model2);
  // The same diagnostics as reefc validate --format json, field for field.
  const test::ReefcRun v = test::run_reefc("validate --format json " + spec.string());
  EXPECT_EQ(v.code, 1);
  std::istringstream lines(v.out);
  std::size_t i = 0;
  for (std::string line; std::getline(lines, line); ++i) {
    ASSERT_LT(i, bad["diagnostics"].size());
    json shown = bad["diagnostics"][i];
    shown.erase("text");
    EXPECT_EQ(shown, json::parse(line));
  }
  EXPECT_EQ(i, bad["diagnostics"].size());

  // Fixed: served again.
  save(spec, ball(2));
  const json fixed = w.wait_ok_after(3);
  EXPECT_EQ(fixed["state"], "ok") << fixed.dump(2);
  EXPECT_TRUE(fixed["diagnostics"].empty());
  EXPECT_EQ(glb_json(w.model())["asset"]["extras"]["spec_hash"], fnv1a(ball(2)));
  EXPECT_EQ(w.stop(), 0) << w.err();
}

// A spec at preview: served at draft first (the first model), then at preview (the second).
TEST(Watch, DraftFirstThenTheQualityAskedFor) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  std::string text = ball(1);
  text.replace(text.find("quality: draft"), 14, "quality: preview");
  save(spec, text);
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.first_line() << w.err();
  const json s = w.wait_ok_after(0);
  ASSERT_EQ(s["state"], "ok") << s.dump(2) << w.err();
  EXPECT_EQ(s["quality"], "preview");
  EXPECT_EQ(model_field(s, "quality"), "preview");
  EXPECT_EQ(model_field(s, "serial"), 2) << "the draft was not served first";
  std::vector<std::string> meshed;
  for (const json& stage : s["stages"])
    if (stage["stage"] == "mesh") meshed.push_back(stage["quality"]);
  EXPECT_EQ(meshed, (std::vector<std::string>{"draft", "preview"}));
  EXPECT_EQ(glb_json(w.model())["asset"]["extras"]["quality"], "preview");
  // --quality draft: the draft alone.
  Watch d(spec, {"--port", "0", "--quality", "draft"});
  const json only = d.wait_ok_after(0);
  EXPECT_EQ(model_field(only, "quality"), "draft") << only.dump(2);
  EXPECT_EQ(model_field(only, "serial"), 1);
}

// The event stream: the status at once, then an event for the new model after a save.
TEST(Watch, EventsAnnounceEachNewModel) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.first_line() << w.err();
  ASSERT_EQ(w.wait_ok_after(0)["state"], "ok") << w.err();
  std::mutex mutex;
  std::vector<json> events;
  std::atomic<bool> enough{false};
  std::thread reader([&] {
    httplib::Client c("127.0.0.1", w.port());
    c.set_read_timeout(60, 0);
    std::string buffer;
    c.Get("/events", [&](const char* data, std::size_t n) {
      buffer.append(data, n);
      for (std::size_t end; (end = buffer.find("\n\n")) != std::string::npos; buffer.erase(0, end + 2)) {
        const std::string event = buffer.substr(0, end);
        const std::size_t at = event.find("data: ");
        if (event.rfind("event: status\n", 0) == 0 && at != std::string::npos) {
          const std::lock_guard lock(mutex);
          events.push_back(json::parse(event.substr(at + 6)));
        }
      }
      return !enough;
    });
  });
  auto seen = [&](const std::function<bool(const json&)>& what) {
    for (auto until = std::chrono::steady_clock::now() + 120s; std::chrono::steady_clock::now() < until;
         std::this_thread::sleep_for(20ms)) {
      const std::lock_guard lock(mutex);
      for (const json& e : events)
        if (what(e)) return true;
    }
    return false;
  };
  EXPECT_TRUE(seen([](const json& e) { return e["state"] == "ok" && e["revision"] == 1; })) << "no event at once";
  save(spec, ball(0.7));
  EXPECT_TRUE(seen([](const json& e) { return e["revision"] == 2 && e["state"] == "compiling"; }));
  EXPECT_TRUE(seen([](const json& e) { return e["state"] == "ok" && model_field(e, "revision") == 2; }));
  enough = true;
  save(spec, ball(0.8));  // one more event, for the reader to see that it is done
  reader.join();
  EXPECT_EQ(w.stop(), 0) << w.err();
}

// 50 saves in a second, in place and by rename: no crash, and the end is the last text's.
TEST(Watch, SaveStormEndsWithTheLastText) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.first_line() << w.err();
  ASSERT_EQ(w.wait_ok_after(0)["state"], "ok") << w.err();
  std::string last;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 50; ++i) {
    last = ball(1.0 + 0.02 * (i + 1));
    save(spec, last, i % 2 == 0);
    std::this_thread::sleep_until(start + (i + 1) * 20ms);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1100ms);
  const json end = w.wait_for([&](const json& s) {
    return s["state"] == "ok" && s.value("spec_hash", "") == fnv1a(last) && model_field(s, "spec_hash") == fnv1a(last);
  });
  EXPECT_EQ(end["state"], "ok") << end.dump(2) << w.err();
  EXPECT_EQ(end["spec_hash"], fnv1a(last));
  EXPECT_EQ(glb_json(w.model())["asset"]["extras"]["spec_hash"], fnv1a(last));
  EXPECT_LE(end["revision"].get<long>(), 51);
  // Still the last text a second later: no stale compile finishing after it.
  std::this_thread::sleep_for(1s);
  EXPECT_EQ(model_field(w.status(), "spec_hash"), fnv1a(last));
  EXPECT_TRUE(w.running());
  EXPECT_EQ(w.stop(), 0) << w.err();
}

// Deleted: an io-error with the model kept; back: served again.
TEST(Watch, SpecThatVanishesAndComesBack) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.first_line() << w.err();
  ASSERT_EQ(w.wait_ok_after(0)["state"], "ok") << w.err();
  const std::string model = w.model();
  fs::remove(spec);
  const json gone = w.wait_for([](const json& s) { return s["state"] == "error"; });
  ASSERT_EQ(gone["state"], "error") << gone.dump(2);
  ASSERT_EQ(gone["diagnostics"].size(), 1u);
  EXPECT_EQ(gone["diagnostics"][0]["code"], "io-error");
  EXPECT_NE(gone["diagnostics"][0]["message"].get<std::string>().find("No such file"), std::string::npos);
  EXPECT_EQ(w.model(), model);
  save(spec, ball(1.25));
  const json back = w.wait_ok_after(gone["revision"].get<long>());
  EXPECT_EQ(back["state"], "ok") << back.dump(2);
  EXPECT_EQ(glb_json(w.model())["asset"]["extras"]["spec_hash"], fnv1a(ball(1.25)));
  EXPECT_EQ(w.stop(), 0) << w.err();
}

TEST(Watch, PortInUseIsAUsageError) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch first(spec);
  ASSERT_GT(first.port(), 0) << first.err();
  Watch second(spec, {"--port", std::to_string(first.port())});
  EXPECT_EQ(second.wait(60s), 2);
  EXPECT_NE(second.err().find("cannot listen on 127.0.0.1:" + std::to_string(first.port()) + ": the port is in use"),
            std::string::npos)
      << second.err();
  EXPECT_TRUE(first.running());
}

TEST(Watch, SigintAndSigtermStopIt) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  for (int sig : {SIGINT, SIGTERM}) {
    Watch w(spec);
    ASSERT_GT(w.port(), 0) << w.err();
    ASSERT_EQ(w.wait_ok_after(0)["state"], "ok") << w.err();
    EXPECT_EQ(w.stop(sig), 0) << w.err();
    EXPECT_NE(w.err().find("reefc: watch stopped"), std::string::npos) << w.err();
  }
}

// 127.0.0.1 alone, not every interface: another loopback address finds nothing listening.
TEST(Watch, ServesThisMachineOnly) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.err();
  auto connects = [&](const char* address) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(w.port()));
    ::inet_pton(AF_INET, address, &a.sin_addr);
    const bool ok = ::connect(s, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    ::close(s);
    return ok;
  };
  EXPECT_TRUE(connects("127.0.0.1"));
  EXPECT_FALSE(connects("127.0.0.2"));
}

TEST(Watch, RefusesBeforeServing) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  const test::ReefcRun q = test::run_reefc("watch " + spec.string() + " --quality fine --port 0");
  EXPECT_EQ(q.code, 2);
  EXPECT_NE(q.err.find("unknown quality 'fine'"), std::string::npos) << q.err;
  const test::ReefcRun missing = test::run_reefc("watch " + (f.path() / "nope.yaml").string() + " --port 0");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("No such file"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.out, "");
}

// The page: the viewer with the live script and no model inside; it fetches the model.
TEST(Watch, PageIsTheViewerWithItsLiveScript) {
  Folder f;
  const fs::path spec = f.path() / "ball.yaml";
  save(spec, ball(1));
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.err();
  const auto r = w.get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("THREE.GLTFLoader"), std::string::npos);
  EXPECT_NE(r->body.find("new EventSource('/events')"), std::string::npos);
  EXPECT_NE(r->body.find("<title>ball</title>"), std::string::npos);
  EXPECT_NE(r->body.find("<script type=\"application/octet-stream\" id=\"reef-glb\">\n\n</script>"), std::string::npos)
      << "a model inside the page";
  EXPECT_EQ(w.get("/nothing")->status, 404);
}

// A timeline's model is its animated .glb, as reefc compile writes it.
TEST(Watch, TimelineServesTheAnimatedModel) {
  Folder f;
  const fs::path spec = f.path() / "grow.yaml";
  save(spec, test::kSmallTimeline);
  Watch w(spec);
  ASSERT_GT(w.port(), 0) << w.err();
  ASSERT_EQ(w.wait_ok_after(0)["state"], "ok") << w.err();
  const json gltf = glb_json(w.model());
  ASSERT_TRUE(gltf.contains("animations"));
  EXPECT_EQ(gltf["animations"].size(), 3u);  // grow, hold and all_of_it
}

// The cancel flag stops the mesher: an anemone at draft takes far more than 2^16 values.
TEST(Watch, CancelFlagStopsMeshing) {
  const compiler::LoadedSpec loaded = compiler::load_spec(test::source_dir() + "/examples/stomphia_coccinea_72.yaml");
  ASSERT_TRUE(loaded.spec);
  std::atomic<bool> cancel{true};
  compiler::CompileOptions o;
  o.quality = QualityPreset::draft;
  o.cancel = &cancel;
  const std::vector<compiler::ItemMesh> meshes = compiler::mesh_spec(*loaded.spec, o);
  ASSERT_FALSE(meshes.empty());
  for (const compiler::ItemMesh& m : meshes) EXPECT_EQ(m.result.status.code, StatusCode::cancelled) << m.name;
}

}  // namespace
}  // namespace reef
