// Populations (`reefc compile SPEC --seeds ...`): the manifest, carrying on past a failed
// seed, shards, re-runs that skip, and each seed's file against a plain compile of the
// spec with that seed written in.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reef/compiler/population.hpp"
#include "support/helpers.hpp"
#include "support/run_reefc.hpp"
#include "support/read_text.hpp"

namespace reef {
namespace {

using test::read_text;

namespace fs = std::filesystem;
using namespace reef::compiler;

using CommandResult = test::ReefcRun;

CommandResult run(const std::string& cmd) { return test::run_command(cmd); }

CommandResult reefc(const std::string& args) { return test::run_reefc(args); }

std::vector<nlohmann::json> manifest_lines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// A fresh folder per test: ctest runs tests as parallel processes.
struct Folder {
  fs::path path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() / ("reef_pop_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

// Two small balls blended, at draft: a fraction of a second per seed. Raw nodes draw
// nothing from the seed, but the file records the seed and the spec's hash.
const std::string kBalls =
    "version: 1\nseed: 1\nmesh: {quality: draft}\nscene:\n"
    "  - kind: sum\n    name: balls\n    colour: '#c04020'\n"
    "    children:\n"
    "      - {kind: point, radius: 1}\n"
    "      - {kind: point, radius: 0.8, transform: {translate: [0.9, 0, 0]}}\n";

std::string write(const Folder& f, const std::string& name, const std::string& text) {
  std::ofstream(f / name) << text;
  return f / name;
}

std::string with_seed(std::string text, std::uint32_t seed) {
  const std::size_t at = text.find("seed: 1\n");
  return text.replace(at, 8, "seed: " + std::to_string(seed) + "\n");
}

TEST(Population, SeedListsShardsAndTemplates) {
  std::string e;
  EXPECT_EQ(parse_seed_list("3-7,20", e), (std::vector<std::uint32_t>{3, 4, 5, 6, 7, 20}));
  EXPECT_EQ(parse_seed_list("9, 1,5,5", e), (std::vector<std::uint32_t>{1, 5, 9}));
  EXPECT_EQ(parse_seed_list("4294967295", e), (std::vector<std::uint32_t>{4294967295u}));
  for (const char* bad : {"", "1-", "-3", "7-3", "a", "1,,2", "4294967296", "1-4000000000"})
    EXPECT_FALSE(parse_seed_list(bad, e)) << bad;
  ASSERT_TRUE(parse_shard("2/3", e));
  EXPECT_EQ(parse_shard("2/3", e)->index, 2u);
  for (const char* bad : {"0/3", "4/3", "3", "1/0", "a/b"}) EXPECT_FALSE(parse_shard(bad, e)) << bad;
  const std::vector<std::uint32_t> all{1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(shard_seeds(all, {1, 3}), (std::vector<std::uint32_t>{1, 4, 7}));
  EXPECT_EQ(shard_seeds(all, {3, 3}), (std::vector<std::uint32_t>{3, 6}));
  EXPECT_EQ(check_output_template("out/{name}-{seed}.glb", 5), "");
  EXPECT_EQ(check_output_template("out/one.glb", 1), "");
  EXPECT_NE(check_output_template("out/{name}.glb", 2), "");
  EXPECT_NE(check_output_template("out/{nmae}-{seed}.glb", 2), "");
  EXPECT_NE(check_output_template("out/{seed.glb", 2), "");
  // A '..' after {seed} would give every seed one file (an invariant the spec fuzzer checks).
  EXPECT_NE(check_output_template("out/{seed}/../{name}.glb", 2), "");
  EXPECT_NE(check_output_template("out/x{seed}y/../../a.glb", 3), "");
  EXPECT_EQ(check_output_template("out/{seed}/../{seed}.glb", 2), "");  // still one file per seed
  EXPECT_EQ(check_output_template("out/{seed}/../a.glb", 1), "");       // one seed: one file anyway
  EXPECT_EQ(expand_output_template("o/{name}/{name}-{seed}.glb", "star", 42), "o/star/star-42.glb");
}

TEST(Population, Sha256MatchesKnownDigests) {
  const auto hex = [](const std::string& s) {
    return sha256_hex(std::span(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
  };
  EXPECT_EQ(hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the padding needs a second block.
  EXPECT_EQ(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Population, SeedWrittenIntoTheText) {
  std::string e;
  const std::string yaml = "version: 1\nseed: 72  # the usual\nscene: []\n";
  const auto slot = locate_seed(yaml, "s.yaml", e);
  ASSERT_TRUE(slot) << e;
  EXPECT_EQ(text_with_seed(yaml, *slot, 9), "version: 1\nseed: 9  # the usual\nscene: []\n");
  const std::string none = "version: 1\nscene: []";
  EXPECT_EQ(text_with_seed(none, *locate_seed(none, "s.yaml", e), 9), "version: 1\nscene: []\nseed: 9\n");
  const std::string json = "{\"version\": 1, \"scene\": []}";
  EXPECT_EQ(text_with_seed(json, *locate_seed(json, "s.json", e), 9), "{\"seed\": 9, \"version\": 1, \"scene\": []}");
  const std::string json_seed = "{\"version\": 1,\n \"seed\": 3, \"scene\": []}";
  EXPECT_EQ(text_with_seed(json_seed, *locate_seed(json_seed, "s.json", e), 12345),
            "{\"version\": 1,\n \"seed\": 12345, \"scene\": []}");
}

// Every seed's file is a plain compile of the spec with that seed in it, and the manifest
// says so: a line per seed, in seed order, with sha256sum's digest of each file.
TEST(Population, ManifestAndFilesEqualPlainCompiles) {
  const Folder f("manifest");
  const std::string spec = write(f, "balls.yaml", kBalls);
  const CommandResult r = reefc("compile " + spec + " --seeds 3,1-2 --threads 2 -o '" + f / "out/{name}-{seed}.glb" + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = manifest_lines(f / "out/manifest.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  std::set<std::string> hashes;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const nlohmann::json& j = lines[seed - 1];
    const std::string out = f / ("out/balls-" + std::to_string(seed) + ".glb");
    EXPECT_EQ(j["seed"], seed);
    EXPECT_EQ(j["output"], out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_GT(j["triangles"].get<int>(), 100);
    EXPECT_GE(j["seconds"].get<double>(), 0.0);
    EXPECT_EQ(j["quality"], "draft");
    const CommandResult sum = run("sha256sum " + out);
    EXPECT_EQ(sum.out.substr(0, 64), j["sha256"]) << out;
    hashes.insert(j["sha256"]);
    const std::string single = write(f, "single.yaml", with_seed(kBalls, seed));
    ASSERT_EQ(reefc("compile " + single + " --quiet --threads 1 -o " + f / "single.glb").code, 0);
    EXPECT_EQ(read_text(out), read_text(f / "single.glb")) << "seed " << seed;
  }
  EXPECT_EQ(hashes.size(), 3u) << "the seeds gave the same file";
}

// Each seed of a scene of many items streams its file as `compile` does: with one thread
// a seed, at most 4 of its 16 meshes are held at once (every one, were the file written
// whole), and the file is the plain compile's, .glb and .gltf alike.
TEST(Population, EachSeedStreamsItsFileHoldingAFewMeshes) {
  const Folder f("streamed_seeds");
  std::string many = "version: 1\nseed: 1\nmesh: {quality: draft}\nscene:\n";
  for (int i = 0; i < 16; ++i)
    many += "  - {kind: point, name: ball_" + std::to_string(i) + ", radius: " + std::to_string(0.5 + 0.02 * i) +
            ", transform: {translate: [" + std::to_string(3 * i) + ", 0, 0]}}\n";
  const std::string spec = write(f, "many.yaml", many);
  for (const std::string ext : {".glb", ".GLTF"}) {
    const CommandResult r = reefc("compile " + spec + " --seeds 1-2 --threads 2 -o '" + f / ("out/{seed}" + ext) + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto lines = manifest_lines(f / "out/manifest.jsonl");
    ASSERT_EQ(lines.size(), ext == ".glb" ? 2u : 4u);
    const std::string single = write(f, "single.yaml", with_seed(many, 2));
    // In a folder of its own under the same name, so that a .gltf names the same .bin.
    std::filesystem::create_directories(f / "single");
    ASSERT_EQ(reefc("compile " + single + " -q --threads 1 -o " + f / ("single/2" + ext)).code, 0);
    const auto line = std::find_if(lines.begin(), lines.end(), [&](const nlohmann::json& l) { return l["output"] == f / ("out/2" + ext); });
    ASSERT_NE(line, lines.end());
    const nlohmann::json& j = *line;
    // Said on stderr, not in the manifest: with more threads than seeds it varies with timing.
    EXPECT_FALSE(j.contains("most_meshes_held"));
    const std::size_t at = r.err.find("reefc: seed 2: ");
    ASSERT_NE(at, std::string::npos) << r.err;
    const std::size_t most = r.err.find(", at most ", at);
    ASSERT_NE(most, std::string::npos) << r.err;
    EXPECT_LE(std::stoul(r.err.substr(most + 10)), 4u) << r.err;
    EXPECT_TRUE(read_text(f / ("out/2" + ext)) == read_text(f / ("single/2" + ext))) << ext << ": not the plain compile's bytes";
    EXPECT_EQ(run("sha256sum " + f / ("out/2" + ext)).out.substr(0, 64), j["sha256"]);
    if (ext == ".GLTF") {
      EXPECT_EQ(j["bin"], f / "out/2.bin");
      EXPECT_TRUE(read_text(f / "out/2.bin") == read_text(f / "single/2.bin"));
      EXPECT_EQ(run("sha256sum " + f / "out/2.bin").out.substr(0, 64), j["bin_sha256"]);
    }
  }
}

// A JSON spec without a seed gets one after its opening brace: the file is the plain
// compile of that text.
TEST(Population, JsonSpecWithoutASeed) {
  const Folder f("json");
  const std::string body = "\"version\": 1, \"mesh\": {\"quality\": \"draft\"}, "
                           "\"scene\": [{\"kind\": \"point\", \"name\": \"ball\", \"radius\": 1}]}";
  const std::string spec = write(f, "ball.json", "{" + body);
  const CommandResult r = reefc("compile " + spec + " --seeds 2,3 -q -o '" + f / "{name}-{seed}.glb" + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* seed : {"2", "3"}) {
    const std::string single = write(f, "single.json", std::string("{\"seed\": ") + seed + ", " + body);
    ASSERT_EQ(reefc("compile " + single + " --quiet -o " + f / "single.glb").code, 0);
    EXPECT_EQ(read_text(f / (std::string("ball-") + seed + ".glb")), read_text(f / "single.glb")) << seed;
  }
}

TEST(Population, ShardsUnionIsTheWhole) {
  const Folder f("shards");
  const std::string spec = write(f, "balls.yaml", kBalls);
  ASSERT_EQ(reefc("compile " + spec + " --seeds 1-5 --quiet -o '" + f / "whole/{seed}.glb" + "'").code, 0);
  for (const char* k : {"1", "2"}) {
    const CommandResult r =
        reefc("compile " + spec + " --seeds 1-5 --quiet --threads 1 --shard " + k + "/2 -o '" + f / "split/{seed}.glb" + "'");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // Round-robin: shard 1 has seeds 1, 3, 5, shard 2 has 2 and 4, each its own manifest
  // (a contiguous split would give the same sizes with 1-3 and 4-5).
  const auto seeds_of = [](const std::vector<nlohmann::json>& lines) {
    std::vector<std::uint32_t> out;
    for (const nlohmann::json& j : lines) out.push_back(j["seed"].get<std::uint32_t>());
    return out;
  };
  EXPECT_EQ(seeds_of(manifest_lines(f / "split/manifest-1of2.jsonl")), (std::vector<std::uint32_t>{1, 3, 5}));
  EXPECT_EQ(seeds_of(manifest_lines(f / "split/manifest-2of2.jsonl")), (std::vector<std::uint32_t>{2, 4}));
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string name = std::to_string(seed) + ".glb";
    ASSERT_TRUE(fs::exists(f / ("split/" + name))) << name;
    EXPECT_EQ(read_text(f / ("split/" + name)), read_text(f / ("whole/" + name))) << name;
  }
  // An unsharded re-run over the shards' folder finds every seed in their manifests.
  const CommandResult again = reefc("compile " + spec + " --seeds 1-5 -o '" + f / "split/{seed}.glb" + "'");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("skipping 5 of 5 seeds"), std::string::npos) << again.err;
}

TEST(Population, ReRunSkipsOnlyUntouchedFiles) {
  const Folder f("rerun");
  const std::string spec = write(f, "balls.yaml", kBalls);
  const std::string into = "compile " + spec + " -o '" + f / "{name}-{seed}.glb" + "'";
  const std::string args = into + " --seeds 1-3";
  ASSERT_EQ(reefc(args).code, 0);
  const std::string first = read_text(f / "manifest.jsonl");
  const std::string two = read_text(f / "balls-2.glb");
  // Seed 2's file edited, seed 3's removed: those two compile again, seed 1 is skipped.
  // Lines a killed run or a hand edit left are passed over.
  std::ofstream(f / "manifest.jsonl", std::ios::app) << "{\"seed\": \"2\", \"output\": 7}\n{\"seed\": 3, \"outp";
  std::ofstream(f / "balls-2.glb", std::ios::binary) << "not a glb";
  fs::remove(f / "balls-3.glb");
  const CommandResult r = reefc(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("skipping 1 of 3 seeds"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("seed 1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seed 2:"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(f / "balls-2.glb"), two);
  EXPECT_TRUE(fs::exists(f / "balls-3.glb"));
  // The manifest is rewritten whole: still one line per seed, the same hashes.
  const auto before = manifest_lines(f / "manifest.jsonl");
  ASSERT_EQ(before.size(), 3u);
  std::istringstream in(first);
  std::size_t i = 0;
  for (std::string line; std::getline(in, line); ++i) EXPECT_EQ(nlohmann::json::parse(line)["sha256"], before[i]["sha256"]);
  EXPECT_EQ(i, 3u);
  // A changed spec (another quality) is not the same population: nothing is skipped.
  const CommandResult preview = reefc(into + " --quality preview --seeds 1");
  EXPECT_EQ(preview.code, 0) << preview.err;
  EXPECT_EQ(preview.err.find("skipping"), std::string::npos) << preview.err;
  EXPECT_NE(read_text(f / "balls-1.glb").find("\"quality\":\"preview\""), std::string::npos);
}

// A seed-dependent failure: each arm's length is a seeded draw, and the declared bounds hold
// only the shorter stars. The others are still written, the failures listed, exit 1.
TEST(Population, CarriesOnPastFailedSeeds) {
  const Folder f("failures");
  const std::string star =
      "version: 1\nseed: 1\n"
      "mesh: {quality: draft, bounds: {min: [-9, -9, -9], max: [9, 9, 9]}}\n"
      "scene:\n  - kind: dermasterias_imbricata\n    name: star\n"
      "    arms: {count: 5, length: {min: 6, max: 9.5}}\n"
      "    bumps: {layout: none}\n";
  const std::string spec = write(f, "star.yaml", star);
  const CommandResult r = reefc("compile " + spec + " --seeds 1-6 -o '" + f / "{seed}.glb" + "'");
  EXPECT_EQ(r.code, 1) << r.err;
  const auto lines = manifest_lines(f / "manifest.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  int ok = 0, failed = 0;
  for (const nlohmann::json& j : lines) {
    const std::string out = j["output"];
    if (j["status"] == "ok") {
      ++ok;
      // Here the seed shapes the creature: still the plain compile's bytes.
      const std::string single = write(f, "single.yaml", with_seed(star, j["seed"].get<std::uint32_t>()));
      ASSERT_EQ(reefc("compile " + single + " --quiet -o " + f / "single.glb").code, 0);
      EXPECT_EQ(read_text(out), read_text(f / "single.glb")) << out;
    } else {
      ++failed;
      EXPECT_EQ(j["status"], "failed");
      EXPECT_NE(j["error"].get<std::string>().find("beyond the declared bounds"), std::string::npos) << j.dump();
      EXPECT_FALSE(fs::exists(out)) << out;
      // Listed at the end as a diagnostic at the item's line, with its excerpt.
      EXPECT_NE(r.err.find("seed " + std::to_string(j["seed"].get<int>()) + " failed:\n" + spec + ":5:5: error: /scene/0: scene item 'star': "),
                std::string::npos)
          << r.err;
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(failed, 0);
}

// "Lines are appended as seeds finish, so a killed run keeps its record": reefc killed
// (SIGKILL, no chance to tidy up) once its manifest has a line; every line it left is a
// whole JSON line for a seed whose file is complete and has the recorded digest.
TEST(Population, AKilledRunKeepsItsRecord) {
  const Folder f("killed");
  const std::string spec = write(f, "balls.yaml", kBalls);
  const std::string manifest = f / "out/manifest.jsonl";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setenv("CI", "true", 1);
    const std::string out = f / "out/{seed}.glb";
    ::execl(REEF_REEFC, REEF_REEFC, "compile", spec.c_str(), "--seeds", "1-400", "--threads", "1", "--quiet", "-o",
            out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the first whole line (at most a minute), then kill at once.
  bool appeared = false;
  for (int i = 0; i < 6000 && !appeared; ++i) {
    appeared = read_text(manifest).find('\n') != std::string::npos;
    if (!appeared) ::usleep(10000);
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(appeared) << "no manifest line within a minute";
  ASSERT_TRUE(WIFSIGNALED(status)) << "reefc finished before it was killed: give it more seeds";
  const std::string text = read_text(manifest);
  std::istringstream in(text);
  std::size_t whole = 0;
  for (std::string line; std::getline(in, line);) {
    if (in.eof() && text.back() != '\n') break;  // a line being written when the kill came
    const nlohmann::json j = nlohmann::json::parse(line);
    ++whole;
    ASSERT_EQ(j["status"], "ok") << line;
    const std::string out = j["output"];
    EXPECT_EQ(run("sha256sum " + out).out.substr(0, 64), j["sha256"]) << out;
  }
  EXPECT_GE(whole, 1u);
  EXPECT_LT(whole, 400u);
  // And a re-run picks up from it: the recorded seeds are skipped.
  const CommandResult again = reefc("compile " + spec + " --seeds 1-" + std::to_string(whole) + " -o '" + f / "out/{seed}.glb" + "'");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("skipping " + std::to_string(whole) + " of " + std::to_string(whole) + " seeds"), std::string::npos)
      << again.err;
}

TEST(Population, UsageErrors) {
  const Folder f("usage");
  const std::string spec = write(f, "balls.yaml", kBalls);
  EXPECT_EQ(reefc("compile " + spec + " --seeds 1-3 -o " + f / "one.glb").code, 2);
  EXPECT_EQ(reefc("compile " + spec + " --seeds 3-1 -o '" + f / "{seed}.glb" + "'").code, 2);
  EXPECT_EQ(reefc("compile " + spec + " --seeds 1-3 --shard 3/2 -o '" + f / "{seed}.glb" + "'").code, 2);
  EXPECT_EQ(reefc("compile " + spec + " --shard 1/2 -o " + f / "one.glb").code, 2);
  EXPECT_EQ(reefc("compile " + spec + " --seeds 1-3 --json -o '" + f / "{seed}.glb" + "'").code, 2);
  EXPECT_FALSE(fs::exists(f / "1.glb"));
}

}  // namespace
}  // namespace reef
