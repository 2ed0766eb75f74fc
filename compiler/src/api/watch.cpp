// `reefc watch`: a save of the spec is compiled through the one pipeline (load, mesh at
// draft, then at the quality asked for, encode with the .glb writer) on one thread while the
// HTTP server (cpp-httplib's thread pool) serves the page, the last good model, the status
// and a stream of server-sent events. A newer save abandons the compile in progress: its
// mesher stops at its next check of the cancel flag (every 2^16 field values), and between
// stages nothing more is done for it.
#include "reef/compiler/api/watch.hpp"

#include <httplib.h>
#include <pthread.h>
#include <sys/socket.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "reef/compiler/api/console.hpp"
#include "reef/compiler/api/pipeline.hpp"
#include "reef/compiler/api/watch_files.hpp"
#include "reef/compiler/source/excerpt.hpp"
#include "reef/export/html.hpp"

namespace reef::compiler {

namespace {

using json = nlohmann::ordered_json;

// A good model, as GET /model.glb serves it.
struct Model {
  std::uint64_t serial = 0;  // counts the models served, across revisions and qualities
  long revision = 0;
  std::string quality, spec_hash;
  std::shared_ptr<const std::vector<unsigned char>> bytes;
};

// What the server shows: written by the compile thread, read by the server's; every change
// bumps `changes` and wakes the event streams.
struct Board {
  std::mutex mutex;
  std::condition_variable changed;
  std::uint64_t changes = 0;
  json status;
  std::optional<Model> model;
  bool stopping = false;

  void publish(json s, std::optional<Model> m = std::nullopt) {
    const std::lock_guard lock(mutex);
    if (m) model = std::move(m);
    s["model"] = model ? json{{"serial", model->serial}, {"revision", model->revision}, {"quality", model->quality},
                              {"spec_hash", model->spec_hash}, {"bytes", model->bytes->size()}}
                       : json(nullptr);
    status = std::move(s);
    ++changes;
    changed.notify_all();
  }
  void stop() {
    const std::lock_guard lock(mutex);
    stopping = true;
    changed.notify_all();
  }
};

// A save: the spec's text (or why it could not be read) and its revision number.
struct Save {
  long revision = 0;
  SourceRead read;
};

// The diagnostics as `reefc validate --format json` gives them, each with its text form
// (the message, the source line and the caret) for the page.
json diagnostics_json(const LoadedSpec& loaded) {
  Diagnostics sorted = loaded.diagnostics;
  sorted.sort();
  const SourceLines lines(loaded.source);
  json out = json::array();
  for (const Diagnostic& d : sorted.list()) {
    json j = json::parse(format_diagnostic(as_shown(d, lines), DiagnosticFormat::json));
    j["text"] = format_text_diagnostic(d, lines, false);
    out.push_back(std::move(j));
  }
  return out;
}

// A timeline's failed mesh: a diagnostic at the file, as reefc compile reports it.
LoadedSpec timeline_failure(const std::string& spec, const LoadedSpec& loaded, const Status& s) {
  LoadedSpec out;
  out.source = loaded.source;
  const bool limit = s.code == StatusCode::triangle_budget || s.code == StatusCode::time_limit;
  out.diagnostics.error(limit ? DiagnosticCode::limit : DiagnosticCode::semantic, {}, "", s.message);
  out.diagnostics.set_file(source_name(spec));
  return out;
}

class Compiler {
 public:
  Compiler(const WatchRequest& r, std::optional<QualityPreset> quality, Board& board)
      : request_(r), quality_(quality), board_(board) {}

  // From the watcher's thread: the newest save, which abandons the one being compiled.
  void submit(Save save) {
    const std::lock_guard lock(mutex_);
    pending_ = std::move(save);
    cancel_ = true;
    wake_.notify_one();
  }
  void stop() {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    cancel_ = true;
    wake_.notify_one();
  }
  void run() {
    for (;;) {
      Save save;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || pending_; });
        if (stopping_) return;
        save = std::move(*pending_);
        pending_.reset();
        cancel_ = false;
      }
      compile(save);
    }
  }

 private:
  json status(const Save& s, const char* state) const {
    json j;
    j["state"] = state;
    j["revision"] = s.revision;
    j["spec"] = request_.spec;
    j["diagnostics"] = json::array();
    return j;
  }

  void fail(const Save& s, json j, const LoadedSpec& shown) {
    j["state"] = "error";
    j["diagnostics"] = diagnostics_json(shown);
    board_.publish(std::move(j));
    std::cerr << "reefc: revision " << s.revision << ": error, the last good model still served\n";
    print_diagnostics(shown, DiagnosticFormat::text, colour_of(request_.colour), std::cerr, STDERR_FILENO);
  }

  void compile(const Save& s) {
    const Clock total;
    json j = status(s, "compiling");
    j["meshing"] = "load";
    board_.publish(j);
    const Clock load_clock;
    const LoadedSpec loaded = load_spec_read(s.read, request_.spec);
    j["stages"] = json::array();
    j["stages"].push_back({{"stage", "load"}, {"seconds", load_clock.seconds()}});
    if (s.read.text) j["spec_hash"] = loaded.hash;
    if (cancel_) return;  // a newer save is waiting
    if (!loaded.spec) return fail(s, std::move(j), loaded);
    j["diagnostics"] = diagnostics_json(loaded);  // its warnings
    const QualityPreset wanted = quality_.value_or(loaded.spec->preset);
    j["quality"] = std::string(preset_name(wanted));
    // A draft first, served at once; then the quality asked for, when it is another.
    std::vector<QualityPreset> phases{QualityPreset::draft};
    if (wanted != QualityPreset::draft) phases.push_back(wanted);
    for (std::size_t i = 0; i < phases.size(); ++i) {
      j["meshing"] = std::string(preset_name(phases[i]));
      j["state"] = "compiling";
      board_.publish(j);
      if (!mesh_and_serve(s, loaded, phases[i], i + 1 == phases.size(), j, total)) return;
    }
  }

  // False when the compile ends here: abandoned, or failed.
  bool mesh_and_serve(const Save& s, const LoadedSpec& loaded, QualityPreset q, bool last, json& j, const Clock& total) {
    MeshStep step;
    step.quality = q;
    step.cancel = &cancel_;
    const Clock mesh_clock;
    const Built built = mesh_loaded(loaded, request_.spec, step);
    if (cancel_) return false;  // a newer save is waiting: this result is abandoned
    const std::string quality(preset_name(q));
    j["stages"].push_back({{"stage", "mesh"}, {"quality", quality}, {"seconds", mesh_clock.seconds()}});
    if (!built.status.ok()) {
      fail(s, std::move(j), built.timeline ? timeline_failure(request_.spec, loaded, built.status)
                                           : item_failures(source_name(request_.spec), loaded, built));
      return false;
    }
    const Clock encode_clock;
    std::vector<FileBytes> files = writer_named("glb")->encode(built.scene(), "model.glb");
    j["stages"].push_back({{"stage", "encode"}, {"quality", quality}, {"seconds", encode_clock.seconds()}});
    j["seconds"] = total.seconds();
    Model m{++serial_, s.revision, quality, loaded.hash,
            std::make_shared<const std::vector<unsigned char>>(std::move(files.back().bytes))};
    j["state"] = last ? "ok" : "compiling";
    if (last) j.erase("meshing");
    board_.publish(j, std::move(m));
    std::fprintf(stderr, "reefc: revision %ld: served at %s (%.2f s)\n", s.revision, quality.c_str(), total.seconds());
    return true;
  }

  const WatchRequest& request_;
  const std::optional<QualityPreset> quality_;
  Board& board_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Save> pending_;
  bool stopping_ = false;
  std::atomic<bool> cancel_{false};
  std::uint64_t serial_ = 0;
};

// GET /events: the status at once, then again after every change (several changes while
// a client reads make one event: the newest); a comment every 10 s keeps the stream open.
void serve_events(Board& board, httplib::Response& res) {
  res.set_header("Cache-Control", "no-store");
  auto seen = std::make_shared<std::uint64_t>(0);
  res.set_chunked_content_provider("text/event-stream", [&board, seen](std::size_t, httplib::DataSink& sink) {
    std::string event;
    {
      std::unique_lock lock(board.mutex);
      board.changed.wait_for(lock, std::chrono::seconds(10), [&] { return board.stopping || board.changes != *seen; });
      if (board.stopping) return false;
      if (board.changes != *seen) {
        *seen = board.changes;
        event = "event: status\ndata: " + board.status.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n\n";
      } else {
        event = ": still here\n\n";
      }
    }
    return sink.write(event.data(), event.size());
  });
}

void routes(httplib::Server& server, Board& board, const std::string& page) {
  server.Get("/", [&page](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(page, "text/html; charset=utf-8");
  });
  server.Get("/status.json", [&board](const httplib::Request&, httplib::Response& res) {
    std::string body;
    {
      const std::lock_guard lock(board.mutex);
      body = board.status.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(body + "\n", "application/json");
  });
  server.Get("/model.glb", [&board](const httplib::Request&, httplib::Response& res) {
    std::optional<Model> m;
    {
      const std::lock_guard lock(board.mutex);
      m = board.model;
    }
    res.set_header("Cache-Control", "no-store");
    if (!m) {
      res.status = 404;
      res.set_content("no good model yet: see /status.json\n", "text/plain");
      return;
    }
    res.set_header("X-Reef-Model", std::to_string(m->serial));
    res.set_header("X-Reef-Revision", std::to_string(m->revision));
    res.set_content(std::string(m->bytes->begin(), m->bytes->end()), "model/gltf-binary");
  });
  // Browsers ask for it: an empty answer, not a 404 in the page's console.
  server.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  server.Get("/events", [&board](const httplib::Request&, httplib::Response& res) { serve_events(board, res); });
}

// The address, bound before anything runs: the port chosen, or the reason it cannot be had.
int listen_address(httplib::Server& server, const WatchRequest& r, std::string& error) {
  errno = 0;
  const int port = r.port == 0 ? server.bind_to_any_port(r.host) : server.bind_to_port(r.host, r.port) ? r.port : -1;
  if (port > 0) return port;
  const std::string why = errno == EADDRINUSE ? "the port is in use (another reefc watch?); choose another with --port, or --port 0 for any free one"
                          : errno != 0        ? std::string(std::strerror(errno))
                                              : "not an address of this machine, or the port is taken";
  error = "cannot listen on " + r.host + ":" + std::to_string(r.port) + ": " + why;
  return -1;
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace

ExitCode run_watch(const WatchRequest& r) {
  std::optional<QualityPreset> quality;
  if (!r.quality.empty()) {
    std::string error;
    quality = parse_quality(r.quality, error);
    if (!quality) return refuse(error);
  }
  if (r.port < 0 || r.port > 65535) return refuse("--port must be from 0 to 65535, found " + std::to_string(r.port));
  if (const SourceRead first = read_source(r.spec, ReaderLimits{}.max_bytes); !first.text && !first.too_large)
    return refuse("cannot read '" + r.spec + "': " + first.error);
  HtmlOptions html;
  html.title = std::filesystem::path(r.spec).stem().string();
  html.generator = std::string("Reef ") + kReefVersion + " (reefc watch)";
  html.live = true;
  const std::string page = encode_html({}, html);

  // SIGINT and SIGTERM go to one thread, which stops the others; every thread started from
  // here on inherits the mask. A client that goes away mid-write is no reason to exit.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  ::signal(SIGPIPE, SIG_IGN);

  Board board;
  board.publish({{"state", "compiling"}, {"revision", 0}, {"spec", r.spec}, {"diagnostics", json::array()}});
  httplib::Server server;
  server.new_task_queue = [] { return new httplib::ThreadPool(16); };
  server.set_keep_alive_timeout(1);
  // SO_REUSEADDR alone: cpp-httplib's default, SO_REUSEPORT, lets a second server listen on
  // the port in use and share its connections, where it must be refused.
  server.set_socket_options([](int sock) {
    const int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  routes(server, board, page);
  std::string error;
  const int port = listen_address(server, r, error);
  if (port < 0) return refuse(error);
  if (!is_loopback(r.host))
    std::cerr << "reefc: warning: serving on " << printable(r.host) << ": other machines on the network can reach it\n";
  std::cout << "reefc: watching " << printable(r.spec) << " at http://" << printable(r.host.find(':') != std::string::npos ? "[" + r.host + "]" : r.host)
            << ":" << port << "/ (Ctrl-C stops)" << std::endl;

  SpecWatcher watcher(r.spec);
  if (!watcher.notified()) std::cerr << "reefc: note: inotify is unavailable: the spec is read every 250 ms instead\n";
  Compiler compiler(r, quality, board);
  std::thread compiling([&] { compiler.run(); });
  std::thread watching([&] {
    long revision = 0;
    while (std::optional<SourceRead> read = watcher.next()) compiler.submit({++revision, std::move(*read)});
  });
  std::atomic<bool> listened{false};
  std::thread stopping([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    watcher.stop();
    compiler.stop();
    board.stop();
    // A signal can come before the server listens, when stop() has nothing to stop yet;
    // stopped once only (cpp-httplib asserts that its socket is open).
    while (!listened) {
      if (server.is_running()) {
        server.stop();
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const bool served = server.listen_after_bind();
  listened = true;
  if (!served) ::kill(::getpid(), SIGTERM);  // the stopping thread's sigwait takes it
  stopping.join();
  watching.join();
  compiling.join();
  std::cerr << "reefc: watch stopped\n";
  return served ? ExitCode::ok : ExitCode::usage;
}

}  // namespace reef::compiler
