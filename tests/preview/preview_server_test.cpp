// `fracaleido preview`'s server on lavapipe, driven through its HTTP API as the page drives it:
// the refusals (token, Host, Origin, size), pictures at each refinement level, overrides, a
// save re-read, a broken file reported with its location while the last good picture stays.
#include "preview/preview_server.h"

#include <httplib.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "../audio/test_tones.h"
#include "../output/scratch_dir.h"
#include "core/errors.h"
#include "preview/preview_document.h"

namespace fracaleido::preview {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kTimeline = R"(version: 1
output: {resolution: [64, 36], fps: 4, frames: 8}
render: {max_steps: 60, samples: 2}
fractal:
  iterations: 8
  operators:
    - plane_fold: {normal: [0.71, 0.71, 0]}
    - plane_fold: {normal: [0.71, 0, 0.71]}
    - plane_fold: {normal: [0, 0.71, 0.71]}
    - sphere_fold: {min_radius2: {keys: [{time: 0, value: 0.25}, {time: 2, value: 0.6}]}, fixed_radius2: 1.0}
camera: {position: [-1.32, -2.15, 1.15], up: [0, 0, 1], fov: 56}
)";

struct Session {
  output::testing::ScratchDir dir;
  fs::path file = dir / "t.yaml";
  std::unique_ptr<PreviewServer> server;
  std::thread thread;
  std::string token = "00112233445566778899aabbccddeeff";

  Session() {
    std::ofstream(file) << kTimeline;
    PreviewOptions options;
    options.timeline = file;
    options.port = 0;
    options.resolution = {64, 36};
    options.device.validation = true;
    options.token = token;
    server = std::make_unique<PreviewServer>(options);
    thread = std::thread([this] { server->run(); });
  }
  ~Session() {
    server->stop();
    thread.join();
  }
  std::string host() const { return "127.0.0.1:" + std::to_string(server->port()); }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", server->port());
    c.set_read_timeout(60, 0);
    return c;
  }
  httplib::Result get(const std::string& path, httplib::Headers headers = {}) const {
    return client().Get(path + (path.find('?') == std::string::npos ? "?" : "&") + "token=" + token, headers);
  }
  httplib::Result post(const std::string& path, const std::string& body, httplib::Headers headers = {}) const {
    headers.emplace("Origin", "http://" + host());
    return client().Post(path + "?token=" + token, headers, body, "application/x-www-form-urlencoded");
  }
  int generation() const {
    const auto r = get("/api/version");
    return std::stoi(r->body.substr(r->body.find(':') + 1));
  }
  // Waits (bounded) for the generation to move past `before`: a save is seen by inotify.
  bool waitForGeneration(int before) const {
    for (int i = 0; i < 200; ++i) {
      if (generation() != before) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }
};

}  // namespace

TEST(PreviewServer, RefusesWithoutTokenForeignHostOrForeignOrigin) {
  Session s;
  httplib::Client c = s.client();
  EXPECT_EQ(c.Get("/api/version")->status, 403) << "no token";
  EXPECT_EQ(c.Get("/?token=ffffffffffffffffffffffffffffffff")->status, 403) << "a wrong token";
  EXPECT_EQ(s.get("/api/version", {{"Host", "evil.example:" + std::to_string(s.server->port())}})->status, 403)
      << "DNS rebinding";
  const auto foreign = c.Post("/api/override?token=" + s.token, {{"Origin", "http://evil.example"}},
                              "path=fractal.scale&value=2", "application/x-www-form-urlencoded");
  EXPECT_EQ(foreign->status, 403);
  EXPECT_NE(foreign->body.find("another origin"), std::string::npos);
  const auto large = s.post("/api/override", "path=fractal.scale&value=" + std::string(70000, '1'));
  EXPECT_EQ(large->status, 413);
  EXPECT_EQ(s.generation(), 1) << "nothing refused changed anything";
}

TEST(PreviewServer, ThePageSetsTheCookieThatLetsTheApiIn) {
  Session s;
  const auto page = s.get("/");
  ASSERT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>Fracaleido preview</title>"), std::string::npos);
  const std::string cookie = page->get_header_value("Set-Cookie");
  const std::string name = "fracaleido_token_" + std::to_string(s.server->port());
  EXPECT_EQ(cookie, name + "=" + s.token + "; Path=/; HttpOnly; SameSite=Strict");
  httplib::Client c = s.client();
  EXPECT_EQ(c.Get("/api/version", {{"Cookie", name + "=" + s.token}})->status, 200);
  EXPECT_EQ(c.Get("/api/version", {{"Cookie", "fracaleido_token=" + s.token}})->status, 403)
      << "another session's name";
}

TEST(PreviewServer, PicturesAtEachLevelAndStaleRequestsRefused) {
  Session s;
  const auto quarter = s.get("/api/frame?t=0&level=0");
  ASSERT_EQ(quarter->status, 200) << quarter->body;
  EXPECT_EQ(quarter->get_header_value("X-Width"), "16");
  EXPECT_EQ(quarter->get_header_value("X-Height"), "9");
  EXPECT_EQ(quarter->body.size(), 16u * 9 * 3);
  const auto full = s.get("/api/frame?t=0&level=1&generation=1");
  ASSERT_EQ(full->status, 200);
  EXPECT_EQ(full->body.size(), 64u * 36 * 3);
  const auto later = s.get("/api/frame?t=1.5&level=1");
  EXPECT_NE(later->body, full->body) << "the sphere fold is animated";
  const auto refined = s.get("/api/frame?t=0&level=2");
  EXPECT_NE(refined->body, full->body) << "two samples smooth the edges";
  EXPECT_EQ(s.get("/api/frame?t=0&level=1&generation=7")->status, 409);
  EXPECT_EQ(s.get("/api/frame?t=x&level=1")->status, 400);
  EXPECT_EQ(s.get("/api/frame?t=0&level=3")->status, 400);
}

TEST(PreviewServer, AnOverrideChangesThePictureAndABadOneIsLocated) {
  Session s;
  const std::string before = s.get("/api/frame?t=0&level=1")->body;
  const auto set = s.post("/api/override", "path=fractal.scale&value=2.3");
  ASSERT_EQ(set->status, 200) << set->body;
  EXPECT_EQ(s.generation(), 2);
  EXPECT_NE(s.get("/api/frame?t=0&level=1")->body, before);
  const auto state = s.get("/api/state?t=0");
  EXPECT_NE(state->body.find(R"("overrides": [{"path": "fractal.scale", "value": "2.3"}])"), std::string::npos);
  EXPECT_NE(state->body.find(R"("scale": 2.3)"), std::string::npos) << state->body.substr(0, 600);

  const auto bad = s.post("/api/override", "path=fractal.scale&value=abc");
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(bad->body.find("--set fractal.scale=abc: fractal.scale: expected a number, got 'abc'"), std::string::npos)
      << bad->body;
  EXPECT_EQ(s.generation(), 2) << "a refused override changes nothing";
  ASSERT_EQ(s.post("/api/reset", "")->status, 200);
  EXPECT_EQ(s.get("/api/frame?t=0&level=1")->body, before);
}

TEST(PreviewServer, ASaveIsReadAgainAndABrokenFileKeepsTheLastPicture) {
  Session s;
  const std::string before = s.get("/api/frame?t=0&level=1")->body;
  int generation = s.generation();
  {
    std::string changed = kTimeline;
    changed.replace(changed.find("fov: 56"), 7, "fov: 40");
    std::ofstream(s.file) << changed;
  }
  ASSERT_TRUE(s.waitForGeneration(generation)) << "the save was not seen";
  EXPECT_NE(s.get("/api/frame?t=0&level=1")->body, before);

  generation = s.generation();
  std::ofstream(s.file) << kTimeline << "camera: {fov: [1, 2]}\n";  // a second camera key: a YAML error
  ASSERT_TRUE(s.waitForGeneration(generation));
  const auto state = s.get("/api/state?t=0");
  EXPECT_NE(state->body.find(s.file.string() + ":"), std::string::npos) << "located: " << state->body.substr(0, 400);
  EXPECT_EQ(s.get("/api/frame?t=0&level=1")->status, 200) << "the last good timeline still renders";

  generation = s.generation();
  std::ofstream(s.file) << kTimeline;
  ASSERT_TRUE(s.waitForGeneration(generation));
  EXPECT_NE(s.get("/api/state?t=0")->body.find(R"("error": "")"), std::string::npos);
  EXPECT_EQ(s.get("/api/frame?t=0&level=1")->body, before);
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

TEST(PreviewServer, WriteAndKeyChangeOnlyTheirValuesInTheFile) {
  Session s;
  ASSERT_EQ(s.post("/api/override", "path=fractal.iterations&value=9")->status, 200);
  const auto written = s.post("/api/write", "");
  ASSERT_EQ(written->status, 200) << written->body;
  std::string expected = kTimeline;
  expected.replace(expected.find("iterations: 8"), 13, "iterations: 9");
  EXPECT_EQ(readText(s.file), expected);
  EXPECT_NE(s.get("/api/state?t=0")->body.find(R"("overrides": [])"), std::string::npos) << "written, so no override";

  const auto constant = s.post("/api/key", "path=camera.fov&value=50&t=1");
  EXPECT_EQ(constant->status, 400);
  EXPECT_NE(constant->body.find("is a constant, not a track"), std::string::npos) << constant->body;
  const auto track = s.post("/api/key", "path=camera.fov&value=50&t=1&make_track=1");
  ASSERT_EQ(track->status, 200) << track->body;
  expected.replace(expected.find("fov: 56"), 7, "fov: {keys: [{time: 0, value: 56}, {time: 1, value: 50}]}");
  EXPECT_EQ(readText(s.file), expected);
}

TEST(PreviewDocument, AFileChangedOnDiskIsNotOverwritten) {
  output::testing::ScratchDir dir;
  const fs::path file = dir / "t.yaml";
  std::ofstream(file) << kTimeline;
  PreviewDocument document(file);
  document.setOverride("fractal.iterations", "9");
  const std::string theirs = kTimeline + "# someone else's line\n";
  std::ofstream(file) << theirs;
  EXPECT_THROW(document.writeOverridesToFile(), Conflict);
  EXPECT_EQ(readText(file), theirs) << "nothing written";
  EXPECT_EQ(document.overrides().size(), 1u) << "the override stays, on the file as read again";
  document.writeOverridesToFile();
  std::string expected = theirs;
  expected.replace(expected.find("iterations: 8"), 13, "iterations: 9");
  EXPECT_EQ(readText(file), expected);
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

TEST(PreviewServer, ATakenPortIsRefusedNotShared) {
  Session s;
  PreviewOptions second;
  second.timeline = s.file;
  second.port = s.server->port();
  try {
    PreviewServer other(second);
    FAIL() << "a second server bound the same port";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "fracaleido: error: --port: cannot listen on 127.0.0.1:" + std::to_string(s.server->port()) +
                  " (taken, or not an address of this machine)");
  }
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

TEST(PreviewServer, TheCameraMovesAsOneOverrideAndTheDollyKnowsTheDistance) {
  Session s;
  const auto moved =
      s.post("/api/override", "path=camera.position&value=[0, -3, 1]&path=camera.look_at&value=[0, 0, 0.5]");
  ASSERT_EQ(moved->status, 200) << moved->body;
  EXPECT_EQ(s.generation(), 2) << "both values in one change";
  const std::string state = s.get("/api/state?t=0")->body;
  EXPECT_NE(state.find(R"("position": [0, -3, 1])"), std::string::npos);
  EXPECT_NE(state.find(R"("look_at": [0, 0, 0.5])"), std::string::npos);
  const auto distance = s.get("/api/distance?t=0");
  ASSERT_EQ(distance->status, 200);
  // {"distance": d, "target": |(0, -3, 1) - (0, 0, 0.5)|}
  const double d = std::stod(distance->body.substr(distance->body.find(':') + 1));
  const double target = std::stod(distance->body.substr(distance->body.rfind(':') + 1));
  EXPECT_GT(d, 0.5) << "the camera is outside the fractal";
  EXPECT_LT(d, 3.1);
  EXPECT_NEAR(target, std::sqrt(9.25), 1e-5);
  EXPECT_EQ(s.post("/api/override", "path=camera.position&path=camera.look_at&value=[0, 0, 0]")->status, 400)
      << "a value for each path";
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

// The path views' data: a position and look_at per frame, the up axis, and the stretch where
// a camera flown through the fractal's middle enters it (the same stretch `validate` warns of).
TEST(PreviewServer, ThePathHasEveryFrameAndItsSafetyStretches) {
  Session s;
  const auto clear = s.get("/api/path");
  ASSERT_EQ(clear->status, 200) << clear->body;
  EXPECT_NE(clear->body.find(R"("frames": 8, "step": 1, "up": 2)"), std::string::npos) << clear->body;
  EXPECT_NE(clear->body.find(R"("warnings": []})"), std::string::npos) << clear->body;
  size_t positions = 0;
  const std::string list = clear->body.substr(clear->body.find("\"positions\""));
  for (size_t at = list.find('['); at < list.find("]]"); at = list.find('[', at + 1)) ++positions;
  EXPECT_EQ(positions, 1u + 8u) << "the list's own bracket and one per frame";

  // Through the middle: from (-3, 0, 0) to (3, 0, 0), looking ahead.
  ASSERT_EQ(
      s.post("/api/override",
             "path=camera.position&value={keys: [{frame: 0, value: [-3, 0, 0]}, {frame: 7, value: [3, 0, "
             "0]}]}&path=camera.look_at&value={keys: [{frame: 0, value: [0, 0, 0]}, {frame: 7, value: [6, 0, 0]}]}")
          ->status,
      200);
  const auto through = s.get("/api/path");
  ASSERT_EQ(through->status, 200) << through->body;
  EXPECT_NE(through->body.find(R"("inside": true)"), std::string::npos) << through->body;
  EXPECT_NE(through->body.find("the camera enters the fractal"), std::string::npos) << through->body;
  EXPECT_NE(through->body.find(R"("positions": [[-3, 0, 0], )"), std::string::npos) << through->body;
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

// Playback: after a played frame the next ones are rendered ahead while the client is idle,
// served as they are (X-Ahead: 1), and they are the very pictures a plain request renders.
TEST(PreviewServer, PlaybackServesFramesRenderedAhead) {
  Session s;
  const auto first = s.get("/api/frame?t=0&level=1&play=1");
  ASSERT_EQ(first->status, 200);
  EXPECT_EQ(first->get_header_value("X-Ahead"), "0") << "nothing was played before";
  // Frames 1-3 at 4 fps, rendered while the client waits (bounded).
  for (int i = 0; i < 400 && s.get("/api/version")->body.find(R"("ahead": 3)") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_NE(s.get("/api/version")->body.find(R"("ahead": 3)"), std::string::npos);
  const auto second = s.get("/api/frame?t=0.25&level=1&play=1");
  ASSERT_EQ(second->status, 200);
  EXPECT_EQ(second->get_header_value("X-Ahead"), "1");
  const auto third = s.get("/api/frame?t=0.5&level=1&play=1");
  EXPECT_EQ(third->get_header_value("X-Ahead"), "1");
  EXPECT_EQ(third->body, s.get("/api/frame?t=0.5&level=1")->body) << "the same picture as a plain render";
  EXPECT_NE(third->body, second->body);
  // An edit makes what was rendered ahead stale.
  ASSERT_EQ(s.post("/api/override", "path=fractal.scale&value=1.9")->status, 200);
  EXPECT_EQ(s.get("/api/frame?t=0.75&level=1&play=1")->get_header_value("X-Ahead"), "0");
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

// Found by tests/fuzz/preview_request_fuzz: a key whose value the timeline refuses left the
// document holding a moved-from timeline (no lights), which the next state request read.
TEST(PreviewServer, ARefusedKeyLeavesTheTimelineAsItWas) {
  Session s;
  const std::string before = s.get("/api/state?t=0.5")->body;
  const auto key = s.post("/api/key", "path=fractal.operators[3].sphere_fold.min_radius2&value=abc&t=0.5");
  EXPECT_EQ(key->status, 400) << key->body;
  const auto after = s.get("/api/state?t=0.5");
  ASSERT_EQ(after->status, 200);
  EXPECT_EQ(after->body, before);
  EXPECT_EQ(s.get("/api/frame?t=0.5&level=1")->status, 200);
}

}  // namespace fracaleido::preview

namespace fracaleido::preview {

// A slider on a value with an audio drive, then Write: the file's value changes, its drive stays,
// and the preview's check agrees with the file (the override kept the drive too).
TEST(PreviewDocument, WritingADrivenValueKeepsItsDrive) {
  output::testing::ScratchDir dir;
  fracaleido::testing::writeWav(dir / "song.wav", 22050, 1,
                                fracaleido::testing::toneBursts(22050, 2.0, {{0.5, 0.3, 110, 0.5}}));
  const std::string text =
      "version: 1\noutput: {resolution: [64, 36], fps: 4, frames: 8}\naudio: {file: song.wav}\n"
      "fractal:\n  scale: {value: 2, audio: {band: [60, 250], gain: 0.3}}   # the kick\n"
      "  operators: [{box_fold: {}}]\ncamera: {position: [0, 0, 4]}\n";
  std::ofstream(dir / "t.yaml") << text;
  PreviewDocument document(dir / "t.yaml");
  document.setOverrides({{"fractal.scale", std::optional<std::string>("2.1")}});
  document.writeOverridesToFile();
  std::string expected = text;
  expected.replace(expected.find("value: 2,"), 9, "value: 2.1,");
  EXPECT_EQ(readText(dir / "t.yaml"), expected);
}

// Playback of a timeline shorter than the frames rendered ahead: every played frame is a
// picture (the played frame never queues behind itself).
TEST(PreviewServer, PlaybackOfATwoFrameTimeline) {
  Session s;
  ASSERT_EQ(s.post("/api/override", "path=output.frames&value=2")->status, 200);
  const std::string zero = s.get("/api/frame?t=0&level=1")->body, one = s.get("/api/frame?t=0.25&level=1")->body;
  ASSERT_FALSE(zero.empty());
  for (int lap = 0; lap < 3; ++lap) {
    for (const auto& [t, picture] : {std::pair{"0", &zero}, std::pair{"0.25", &one}}) {
      for (int i = 0; i < 200 && s.get("/api/version")->body.find(R"("ahead": 1)") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      const auto played = s.get(std::string("/api/frame?level=1&play=1&t=") + t);
      ASSERT_EQ(played->status, 200);
      EXPECT_EQ(played->body, *picture) << "lap " << lap << ", t " << t;
    }
  }
}

}  // namespace fracaleido::preview
