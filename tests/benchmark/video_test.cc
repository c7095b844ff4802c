// Episode videos: the writer's files decode (independently, through libavformat) to the codec, size, frame count
// and duration asked for; bad options are refused; an abandoned or killed recording leaves no file under the final
// name; the recorder's video matches its episode's time, shows motion during removals, draws the probability bars
// where its layout says, and is the same for the same seed; recording changes no trial record.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "benchmark/video/episode_recorder.h"
#include "benchmark/video/video_scene.h"
#include "env/mujoco/mujoco_world.h"
#include "env/media/video_writer.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"
#include "tests/env/mujoco/egl_fixture.h"
#include "tests/test_helpers.h"
#include "tests/benchmark/video_decode.h"

namespace rummage {
namespace {

using testing::DecodeVideo;
using testing::ExpectInputError;
using testing::KitchenCatalog;
using testing::KitchenObjects;
using testing::KitchenPrior;
const auto Type = testing::KitchenType;

std::string TempPath(const std::string& name) {
  const std::string path = testing::WriteTempFile(name, "");
  std::filesystem::remove_all(path);
  return path;
}

// A w x h RGB frame whose pattern moves with k, bottom row first.
std::vector<uint8_t> Pattern(int w, int h, int k) {
  std::vector<uint8_t> rgb(static_cast<size_t>(3 * w * h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgb[static_cast<size_t>(3 * (y * w + x))];
      p[0] = static_cast<uint8_t>((x + 4 * k) * 4);
      p[1] = static_cast<uint8_t>(y * 5);
      p[2] = static_cast<uint8_t>(((x / 8 + y / 8 + k) % 2) * 200);
    }
  }
  return rgb;
}

VideoOptions Small(const std::string& codec = "auto") {
  VideoOptions options;
  options.width = 96;
  options.height = 64;
  options.fps = 12;
  options.codec = codec;
  return options;
}

TEST(VideoWriterTest, H264FileDecodesToTheFramesWritten) {
  const std::string path = TempPath("clip.mp4");
  VideoWriter writer(path, Small());
  EXPECT_EQ(writer.codec(), "h264");  // libx264 is part of Debian's libavcodec
  for (int k = 0; k < 30; ++k) writer.AddFrame(Pattern(96, 64, k).data(), 3 * 96, true);
  EXPECT_FALSE(std::filesystem::exists(path)) << "nothing under the final name before Finish";
  EXPECT_TRUE(std::filesystem::exists(writer.temporary_path()));
  writer.Finish();
  EXPECT_FALSE(std::filesystem::exists(writer.temporary_path()));
  const testing::DecodedVideo video = DecodeVideo(path);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, 96);
  EXPECT_EQ(video.height, 64);
  EXPECT_DOUBLE_EQ(video.fps, 12.0);
  ASSERT_EQ(video.frame_hashes.size(), 30u);
  EXPECT_NEAR(video.duration_s, 30.0 / 12.0, 1.0 / 12.0);
  EXPECT_NE(video.frame_hashes[0], video.frame_hashes[1]);  // the moving pattern moves
}

TEST(VideoWriterTest, Mpeg4IsTheFallbackCodec) {
  const std::string path = TempPath("clip.mp4");
  VideoWriter writer(path, Small("mpeg4"));
  EXPECT_EQ(writer.codec(), "mpeg4");
  for (int k = 0; k < 7; ++k) writer.AddFrame(Pattern(96, 64, k).data(), 3 * 96, false);
  writer.FinishAs(TempPath("renamed.mp4"));
  const testing::DecodedVideo video = DecodeVideo(writer.path());
  EXPECT_EQ(video.codec, "mpeg4");
  EXPECT_EQ(video.frame_hashes.size(), 7u);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(VideoWriterTest, BadOptionsAndPathsAreRefusedWithTheirName) {
  const std::string path = TempPath("bad.mp4");
  struct Case {
    void (*edit)(VideoOptions&);
    const char* field;
  };
  const Case cases[] = {
      {[](VideoOptions& o) { o.width = 97; }, "width"},       {[](VideoOptions& o) { o.height = 0; }, "height"},
      {[](VideoOptions& o) { o.width = 100000; }, "width"},   {[](VideoOptions& o) { o.fps = 0; }, "fps"},
      {[](VideoOptions& o) { o.crf = 52; }, "crf"},           {[](VideoOptions& o) { o.codec = "vp9"; }, "codec"},
      {[](VideoOptions& o) { o.preset = "warp"; }, "preset"},
  };
  for (const Case& c : cases) {
    VideoOptions options = Small();
    c.edit(options);
    ExpectInputError([&] { VideoWriter writer(path, options); }, {path, c.field});
  }
  ExpectInputError([] { VideoWriter writer("/nonexistent-folder/x.mp4", Small()); },
                   {"/nonexistent-folder/x.mp4", "cannot write the video"});
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(VideoWriterTest, AnAbandonedVideoLeavesNoFile) {
  const std::string path = TempPath("abandoned.mp4");
  std::string partial;
  {
    VideoWriter writer(path, Small());
    for (int k = 0; k < 5; ++k) writer.AddFrame(Pattern(96, 64, k).data(), 3 * 96, true);
    partial = writer.temporary_path();
    EXPECT_TRUE(std::filesystem::exists(partial));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(partial));
}

TEST(VideoWriterTest, AKilledRecordingLeavesNothingUnderTheFinalName) {
  const std::string path = TempPath("killed.mp4");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // writes frames until it is killed
    VideoWriter writer(path, Small());
    for (int k = 0;; ++k) writer.AddFrame(Pattern(96, 64, k).data(), 3 * 96, true);
  }
  const std::string partial = PartialVideoPath(path);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((!std::filesystem::exists(partial) || std::filesystem::file_size(partial) < 20000) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(std::filesystem::exists(partial)) << "the child never got going; the test proves less";
  EXPECT_FALSE(std::filesystem::exists(path));
}

// Two cupboards: a cup behind a plate stack in the first, a can alone in the second.
Domain TwoCupboards() {
  Domain d;
  d.containers.push_back(ContainerGeometry{"left", {0.40, 0.34, 0.30}, 0.02});
  d.containers.push_back(ContainerGeometry{"right", {0.40, 0.34, 0.30}, 0.02});
  d.objects.push_back({Type("plate_stack"), 0, Box3{{0.0, 0.0, 0.0}, {0.24, 0.24, 0.10}}});
  d.objects.push_back({Type("cup"), 0, Box3{{0.08, 0.25, 0.0}, {0.16, 0.33, 0.10}}});
  d.objects.push_back({Type("can"), 1, Box3{{0.30, 0.02, 0.0}, {0.37, 0.09, 0.11}}});
  d.target_type = Type("cup");
  return d;
}

// Removes the first removable object of container 0, saying P(target) is 0.75 there and 0.25 in container 1.
class FirstCupboardPolicy final : public Policy {
 public:
  Decision Choose(SearchContext& context) override {
    const std::vector<int> removable = context.RemovableObjects(0);
    if (removable.empty()) return Decision::GiveUp("nothing to remove", {0.75, 0.25});
    return Decision::Act(Action::Remove(removable.front()), {0.75, 0.25});
  }
};

// Counts what the recorder's clock is made of, and marks frames rendered during a removal.
class EpisodeClock final : public EpisodeObserver {
 public:
  explicit EpisodeClock(const mjData* data) : data_(data) {}
  void OnEpisodeStart(const SearchContext&) override { start = data_->time; }
  void OnDecision(const SearchContext&, const Decision& d) override {
    removing = d.status == Decision::Status::kAct && d.action.kind == Action::Kind::kRemove;
  }
  void OnStep(const Action& action, const StepResult& result) override {
    if (result.ok && action.kind == Action::Kind::kLook) ++looks;
    removing = false;
  }
  void OnEpisodeEnd(const EpisodeResult&) override { end = data_->time; }
  const mjData* data_;
  double start = 0, end = 0;
  int looks = 0;
  bool removing = false;
};

RecorderOptions SmallRecorder() {
  RecorderOptions options;
  options.video.width = 160;
  options.video.height = 120;
  options.video.fps = 20;
  options.cameras = RecorderCameras::kBoth;
  return options;
}

using RecorderTest = testing::EglTest;

struct Recording {
  testing::DecodedVideo video;
  EpisodeResult result;
  EpisodeClock clock{nullptr};
  std::vector<uint64_t> removal_frames;  // hashes of the frames rendered while a removal ran
  std::vector<uint8_t> removal_frame;    // one frame from the middle of the first removal
  RecorderLayout layout;
};

Recording RecordMujocoEpisode(const std::string& name, uint64_t seed) {
  const Domain domain = TwoCupboards();
  MujocoWorld world(domain, KitchenCatalog(), KitchenObjects(), MujocoWorldOptions{});
  world.Reset(seed);
  MujocoWorldScene scene(world);
  const RecorderOptions options = SmallRecorder();
  const std::string path = TempPath(name);
  EpisodeRecorder recorder(scene, KitchenCatalog(), options, path);
  Recording out;
  out.clock = EpisodeClock(world.data());
  recorder.set_frame_hook([&](const std::vector<uint8_t>& pixels) {
    if (!out.clock.removing) return;
    uint64_t hash = 1469598103934665603ULL;
    for (uint8_t v : pixels) hash = (hash ^ v) * 1099511628211ULL;
    out.removal_frames.push_back(hash);
    if (out.removal_frames.size() == 8) out.removal_frame = pixels;
  });
  FirstCupboardPolicy policy;
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
  Rng rng(seed);
  ObserverList observers({&out.clock, &recorder});
  out.result = RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{},
                          &observers);
  out.video = DecodeVideo(path);
  out.layout = recorder.layout();
  return out;
}

TEST_F(RecorderTest, TheVideoLastsTheEpisodesTimeAtItsFrameRate) {
  const Recording r = RecordMujocoEpisode("episode.mp4", 7);
  ASSERT_EQ(r.result.status, EpisodeStatus::kFound);
  EXPECT_EQ(r.result.removals.size(), 1u);
  EXPECT_EQ(r.video.codec, "h264");
  EXPECT_EQ(r.video.width, 160);
  EXPECT_EQ(r.video.height, 120);
  // Simulated time, a hold per look, the end's hold; a frame at t = 0 and every 1/fps after.
  const RecorderOptions options = SmallRecorder();
  const double seconds = (r.clock.end - r.clock.start) + r.clock.looks * options.look_hold_s + options.end_hold_s;
  EXPECT_GT(r.clock.end - r.clock.start, 0.5);  // the removal's physics ran
  EXPECT_EQ(r.clock.looks, 2);
  const double expected = std::floor(seconds * options.video.fps) + 1;
  EXPECT_NEAR(static_cast<double>(r.video.frame_hashes.size()), expected, 1.0);
  EXPECT_NEAR(r.video.duration_s, r.video.frame_hashes.size() / 20.0, 0.051);
}

TEST_F(RecorderTest, FramesDuringARemovalShowMotionAndTheBarsTheirProbability) {
  const Recording r = RecordMujocoEpisode("motion.mp4", 7);
  // The slide out takes about 0.8 s: at 20 fps over a dozen frames, each different from the one before.
  ASSERT_GE(r.removal_frames.size(), 12u);
  for (size_t k = 1; k < 12; ++k) EXPECT_NE(r.removal_frames[k], r.removal_frames[k - 1]) << "frame " << k;
  // The bars: container 0 (chosen, P 0.75) orange to three quarters; container 1 (P 0.25) blue to a quarter.
  const RecorderLayout layout = r.layout;
  const auto pixel = [&](int x, int y) {
    const uint8_t* p = &r.removal_frame[static_cast<size_t>(3 * (y * 160 + x))];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const auto colour = [](const Rgb& c) {
    return std::array<int, 3>{static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
                              static_cast<int>(std::lround(c.b * 255))};
  };
  const auto near = [](std::array<int, 3> a, std::array<int, 3> b) {
    for (int i = 0; i < 3; ++i) {
      if (std::abs(a[i] - b[i]) > 2) return false;
    }
    return true;
  };
  ASSERT_FALSE(r.removal_frame.empty());
  for (int c = 0; c < 2; ++c) {
    const mjrRect& bar = layout.bars[static_cast<size_t>(c)];
    const int x = bar.left + bar.width / 2;
    const double p = c == 0 ? 0.75 : 0.25;
    const Rgb fill = c == 0 ? kChosenBarColour : kBarColour;
    EXPECT_TRUE(near(pixel(x, bar.bottom + static_cast<int>(0.9 * p * bar.height)), colour(fill))) << "container " << c;
    EXPECT_TRUE(near(pixel(x, bar.bottom + static_cast<int>((p + 0.1) * bar.height)), colour(kBarSlotColour)))
        << "container " << c;
  }
}

TEST_F(RecorderTest, TheSameSeedGivesTheSameVideo) {
  const Recording a = RecordMujocoEpisode("a.mp4", 11), b = RecordMujocoEpisode("b.mp4", 11);
  EXPECT_EQ(a.video.frame_hashes.size(), b.video.frame_hashes.size());
  EXPECT_EQ(a.video.frame_hashes, b.video.frame_hashes);
}

TEST_F(RecorderTest, AShelfWorldEpisodeIsReplayedInItsMujocoScene) {
  const Domain domain = TwoCupboards();
  ShelfWorld world(domain, ShelfWorldOptions{});
  KinematicReplayScene scene(domain, KitchenObjects(), 160, 120);
  const std::string path = TempPath("replay.mp4");
  EpisodeRecorder recorder(scene, KitchenCatalog(), SmallRecorder(), path);
  EpisodeClock clock(scene.data());
  std::vector<uint64_t> removal_frames;
  recorder.set_frame_hook([&](const std::vector<uint8_t>& pixels) {
    if (!clock.removing) return;
    uint64_t hash = 1469598103934665603ULL;
    for (uint8_t v : pixels) hash = (hash ^ v) * 1099511628211ULL;
    removal_frames.push_back(hash);
  });
  FirstCupboardPolicy policy;
  SearchBelief belief(KitchenPrior(), KitchenCatalog(), domain.containers, policy.posterior_options());
  Rng rng(3);
  ObserverList observers({&recorder, &clock});  // the replay animates in the recorder's OnStep, before the clock's
  const EpisodeResult result =
      RunEpisode(world, policy, belief, SearchTask(domain.target_type, &domain), rng, EpisodeOptions{}, &observers);
  ASSERT_EQ(result.status, EpisodeStatus::kFound);
  // The replay's own clock ran while the plate stack slid out (0.4 m at 0.5 m/s and a lift), and it moved.
  EXPECT_GT(clock.end - clock.start, 0.5);
  ASSERT_GE(removal_frames.size(), 10u);
  for (size_t k = 1; k < removal_frames.size(); ++k) EXPECT_NE(removal_frames[k], removal_frames[k - 1]);
  const testing::DecodedVideo video = DecodeVideo(path);
  const double seconds = (clock.end - clock.start) + clock.looks * 0.5 + 1.0;
  EXPECT_NEAR(static_cast<double>(video.frame_hashes.size()), std::floor(seconds * 20) + 1, 1.0);
  // The plate stack stands on the side table afterwards.
  const int body = mj_name2id(scene.model(), mjOBJ_BODY, "object_0");
  EXPECT_NEAR(scene.data()->xpos[3 * body + 0], SideTableSlot(0).x(), 1e-9);
}

TEST_F(RecorderTest, BadRecorderOptionsAreRefused) {
  const Domain domain = TwoCupboards();
  KinematicReplayScene scene(domain, KitchenObjects(), 160, 120);
  const std::string path = TempPath("bad.mp4");
  RecorderOptions options = SmallRecorder();
  options.look_hold_s = -1;
  ExpectInputError([&] { EpisodeRecorder r(scene, KitchenCatalog(), options, path); }, {path, "look_hold_s"});
  options = SmallRecorder();
  options.video.width = 32;
  ExpectInputError([&] { EpisodeRecorder r(scene, KitchenCatalog(), options, path); }, {path, "width"});
  options = SmallRecorder();
  options.end_hold_s = std::nan("");
  ExpectInputError([&] { EpisodeRecorder r(scene, KitchenCatalog(), options, path); }, {path, "end_hold_s"});
  testing::ExpectNamesEveryValue(kRecorderCameraNames, RecorderCameras::kBoth);
  RecorderCameras cameras;
  EXPECT_FALSE(ParseRecorderCameras("side", &cameras));
  EXPECT_TRUE(ParseRecorderCameras("overview", &cameras));
  EXPECT_EQ(cameras, RecorderCameras::kOverview);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A small suite of `world` (shelf, or mujoco with fixed cameras): 3 containers, 2 policies, one target.
std::string SuiteText(const std::string& world, int trials) {
  const std::string block = world == "mujoco" ? R"(, "mujoco": {"width": 160, "height": 120})" : "";
  return R"({"name": "video-test", "world": ")" + world + R"(", "catalog": ")" +
         testing::SourcePath("models/objects/catalog.json") +
         R"(", "generator": {"name": "kitchen", "containers": 3}, "policies": [{"name": "systematic", "label": "Sys tematic"}, {"name": "oracle"}], "targets": [{"type": "cup", "label": "small"}], "trials": )" +
         std::to_string(trials) + R"(, "seed": 5)" + block + "}";
}

// trial index -> record without its wall-clock times.
std::map<size_t, nlohmann::json> Records(const std::string& dir) {
  std::map<size_t, nlohmann::json> records;
  std::ifstream in(dir + "/trials.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json record = nlohmann::json::parse(line);
    record.erase("timing");
    records[record.at("trial").get<size_t>()] = record;
  }
  return records;
}

class VideoCliTest : public ::testing::TestWithParam<const char*> {};

TEST_P(VideoCliTest, BenchRunFilmsTheChosenTrialsAndRecordsTheSame) {
  const std::string world = GetParam();
  const std::string suite = testing::WriteTempFile("suite.json", SuiteText(world, 2));
  const std::string plain = TempPath("plain"), filmed = TempPath("filmed");
  ASSERT_EQ(testing::RunRummage("bench run " + suite + " -o " + plain + " --threads 1 --no-progress").exit_code, 0);
  const auto run = testing::RunRummage("bench run " + suite + " -o " + filmed +
                                       " --threads 2 --no-progress --video 0,2-3 --video-width 128 --video-height 96"
                                       " --video-fps 10");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto records = Records(filmed);
  EXPECT_EQ(records, Records(plain));  // the videos changed nothing
  ASSERT_EQ(records.size(), 4u);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(filmed + "/videos")) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  std::vector<std::string> expected;
  for (size_t trial : {0, 2, 3}) {
    const nlohmann::json& r = records.at(trial);
    expected.push_back(std::to_string(trial) + "-" + (trial % 2 == 0 ? "Sys_tematic" : "oracle") + "-small-" +
                       r.at("status").get<std::string>() + ".mp4");
  }
  EXPECT_EQ(names, expected);  // no partial file left either
  const testing::DecodedVideo video = DecodeVideo(filmed + "/videos/" + expected[0]);
  EXPECT_EQ(video.width, 128);
  EXPECT_EQ(video.height, 96);
  EXPECT_GT(video.frame_hashes.size(), 10u);
}

INSTANTIATE_TEST_SUITE_P(Worlds, VideoCliTest, ::testing::Values("shelf", "mujoco"));

TEST(VideoCliErrorTest, BadTrialListsAndVideoOptionsAreOneLine) {
  const std::string suite = testing::WriteTempFile("suite.json", SuiteText("shelf", 2));
  const std::string out = TempPath("out");
  struct Case {
    std::string flags;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases = {
      {"--video 3-1", {"--video", "backwards"}},
      {"--video x", {"--video", "'x'"}},
      {"--video 0,", {"--video", "''"}},
      {"--video 4", {"--video", "trial 4", "0-3"}},
      {"--video all --video-width 127", {"--video-width", "even"}},
      {"--video all --video-fps 0", {"--video-fps"}},
      {"--video all --video-camera side", {"--video-camera", "side"}},
      {"--video all --video-look-hold -1", {"--video-look-hold"}},
      {"--video-fps 10", {"--video-fps", "--video"}},  // a video flag without --video would be ignored
  };
  for (const Case& c : cases) {
    testing::ExpectCleanError(testing::RunRummage("bench run " + suite + " -o " + out + " --no-progress " + c.flags),
                              c.fragments);
    EXPECT_FALSE(std::filesystem::exists(out)) << c.flags << ": refused after writing";
  }
}

TEST(VideoCliErrorTest, EpisodeCommandWritesOneTrialAndRefusesBadInput) {
  const std::string suite = testing::WriteTempFile("suite.json", SuiteText("shelf", 2));
  const std::string video = TempPath("one.mp4"), strip = TempPath("strip.png");
  const auto run = testing::RunRummage("episode " + suite + " --trial 1 -o " + video + " --strip " + strip +
                                       " --strip-frames 3 --video-width 128 --video-height 96 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary.at("output"), video);
  EXPECT_EQ(DecodeVideo(video).frame_hashes.size(), summary.at("frames").get<size_t>());
  EXPECT_TRUE(std::filesystem::exists(strip));
  testing::ExpectCleanError(testing::RunRummage("episode " + suite + " --trial 9 -o " + TempPath("x.mp4")),
                            {"--trial", "0-3"});
  testing::ExpectCleanError(testing::RunRummage("episode " + suite + " --trial 0 --strip-grasps -o " + TempPath("x.mp4")),
                            {"--strip-grasps", "--strip"});
  testing::ExpectCleanError(testing::RunRummage("episode " + suite + " --trial 0 -o /nonexistent-dir/x.mp4"),
                            {"/nonexistent-dir/x.mp4"});
  testing::ExpectCleanError(
      testing::RunRummage("episode --domain " + testing::SourcePath("models/containers/shelf-80x40x40.json") +
                          " --catalog " + testing::SourcePath("models/objects/catalog.json") + " --prior /nonexistent.json -o " +
                          TempPath("y.mp4")),
      {"/nonexistent.json"});
}

TEST(EpisodeCommandTest, ADomainFileIsSearchedAndFilmedInEitherWorld) {
  const std::string catalog = testing::SourcePath("models/objects/catalog.json");
  const std::string domain = testing::WriteTempFile("domain.json", TwoCupboards().ToJson(KitchenCatalog()).dump());
  const std::string prior = TempPath("prior.json");
  ASSERT_EQ(testing::RunRummage("prior fit --catalog " + catalog + " --training " +
                                testing::SourcePath("models/training/kitchen-example.json") + " -o " + prior)
                .exit_code,
            0);
  for (const std::string world : {"shelf", "mujoco"}) {
    const std::string video = TempPath(world + ".mp4");
    const auto run = testing::RunRummage("episode --domain " + domain + " --catalog " + catalog + " --prior " + prior +
                                         " --policy systematic --target cup --world " + world + " -o " + video +
                                         " --video-width 128 --video-height 96 --video-fps 10 --json");
    ASSERT_EQ(run.exit_code, 0) << world << ": " << run.err;
    const nlohmann::json summary = nlohmann::json::parse(run.out);
    EXPECT_EQ(summary.at("status"), "found") << world;
    EXPECT_GE(summary.at("items_moved").get<int>(), 1) << world;  // the plate stack hides the cup
    EXPECT_EQ(DecodeVideo(video).frame_hashes.size(), summary.at("frames").get<size_t>()) << world;
  }
  testing::ExpectCleanError(testing::RunRummage("episode --domain " + domain + " --catalog " + catalog + " --prior " +
                                                prior + " --policy nonesuch -o " + TempPath("z.mp4")),
                            {"--policy", "nonesuch"});
  testing::ExpectCleanError(testing::RunRummage("episode --domain " + domain + " --catalog " + catalog + " --prior " +
                                                prior + " --world moon -o " + TempPath("z.mp4")),
                            {"--world", "moon"});
}

}  // namespace
}  // namespace rummage
