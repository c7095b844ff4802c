// rummage episode SUITE --trial N -o video.mp4 [--plugin LIB]... [--strip strip.png]
// rummage episode --domain D.json --catalog C --prior P.json --policy NAME --target TYPE [--world shelf|mujoco
//                 --robot-urdf U --robot-extras E] -o video.mp4
//   runs one episode and writes its video: a suite's trial exactly as `bench run` runs it, or a domain file searched
//   by a named policy (with its default parameters).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial.h"
#include "benchmark/runner/trial_outcomes.h"
#include "benchmark/video/episode_recorder.h"
#include "benchmark/video/trial_videos.h"
#include "cli/command_common.h"
#include "cli/commands.h"
#include "cli/registries.h"
#include "cli/video_args.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/object_library.h"
#include "env/shelf_sim/shelf_world.h"
#include "planners/episode.h"

namespace rummage::cli {
namespace {

struct EpisodeArgs {
  std::string suite, domain, catalog, prior, policy = "sim-geom", target = "cup", world = "shelf";
  std::string robot_urdf, robot_extras, output, strip;
  std::vector<std::string> plugins;
  int64_t trial = -1;
  int strip_frames = 4;
  bool strip_grasps = false;
  uint64_t seed = 2013;
  VideoArgs video;
  bool json = false;
};

// The summary both forms print.
nlohmann::json Summary(const EpisodeArgs& args, const EpisodeRecorder& recorder, const EpisodeResult& result) {
  return {{"output", recorder.writer().path()}, {"status", EpisodeStatusName(result.status)},
          {"status_detail", result.detail}, {"items_moved", result.removals.size()},
          {"refusals", result.refusals_by_kind}, {"frames", recorder.writer().frames()},
          {"codec", recorder.writer().codec()}, {"fps", args.video.options.video.fps}, {"strip", args.strip}};
}

void WriteStrip(const EpisodeArgs& args, const EpisodeRecorder& recorder) {
  if (args.strip.empty()) return;
  const RgbImage strip = recorder.Strip(args.strip_frames);
  if (strip.width == 0) throw InputError("--strip", "", "the episode showed no frame to put in a strip");
  WriteFileAtomically(args.strip, EncodePng(strip));
}

// Prints the summary; a trial that ended by a fault outside the search (EndedBySearch) then fails the command, with
// its reason, once the video and strip are written.
void Report(const EpisodeArgs& args, const EpisodeRecorder& recorder, const EpisodeResult& result) {
  WriteStrip(args, recorder);
  const char* status = EpisodeStatusName(result.status);
  if (args.json) {
    WriteJson(Summary(args, recorder, result), "-");
  } else {
    std::cout << fmt::format("{}: {} items moved{} -> {} ({} frames, {})\n", status, result.removals.size(),
                             result.detail.empty() ? "" : " (" + result.detail + ")", recorder.writer().path(),
                             recorder.writer().frames(), recorder.writer().codec());
  }
  if (!EndedBySearch(result.status)) {
    throw CommandFault(fmt::format("the trial ended as {}, not by the search: {}", status,
                                   result.detail.empty() ? "no reason given" : result.detail));
  }
}

// A suite's trial, exactly as `bench run` runs it, with the recorder watching.
void RunSuiteTrial(const EpisodeArgs& args, const RecorderOptions& options) {
  const PolicyRegistry registry = MakeRegistry(args.plugins);
  const Suite suite = LoadSuite(args.suite, registry, MakeWorldRegistry());
  const FilmedTrial filmed = FilmTrial(suite, registry, args.trial, options, args.output);
  Report(args, *filmed.recorder, filmed.record.episode);
}

// A domain file searched by a named policy with its defaults, in the shelf world or the MuJoCo world.
void RunDomainEpisode(const EpisodeArgs& args, const RecorderOptions& options) {
  if (args.catalog.empty() || args.prior.empty()) {
    throw InputError(args.catalog.empty() ? "--catalog" : "--prior", "", "a domain episode needs --catalog and --prior");
  }
  const PolicyRegistry registry = MakeRegistry(args.plugins);
  const Catalog catalog = Catalog::Load(args.catalog);
  const ObjectLibrary objects = ObjectLibrary::Load(catalog, args.catalog);
  const CompositionPrior prior = CompositionPrior::Load(args.prior);
  const Domain domain = Domain::FromJson(ReadJsonFile(args.domain), catalog, args.domain);
  const int target = static_cast<int>(catalog.IndexOf(args.target, "--target", ""));
  if (registry.Find(args.policy) == nullptr) throw InputError("--policy", "", "no policy '" + args.policy + "' (see rummage policies)");
  const std::unique_ptr<Policy> policy =
      registry.Create(args.policy, registry.ValidateParams(args.policy, nullptr, "--policy", args.policy));
  EnsureThreadEglContext();
  std::unique_ptr<World> world;
  if (args.world == "shelf") {
    if (!args.robot_urdf.empty()) throw InputError("--robot-urdf", "", "a robot needs --world mujoco");
    world = std::make_unique<ShelfWorld>(domain, ShelfWorldOptions{});
  } else if (args.world == "mujoco") {
    MujocoWorldOptions world_options;
    world_options.robot_urdf = args.robot_urdf;
    world_options.robot_extras = args.robot_extras;
    world = std::make_unique<MujocoWorld>(domain, catalog, objects, world_options);
  } else {
    throw InputError("--world", "", "must be shelf or mujoco (not '" + args.world + "')");
  }
  world->Reset(args.seed);
  SearchBelief belief(prior, catalog, domain.containers, policy->posterior_options());
  EpisodeRecorder recorder(SceneToFilm(*world, domain, &objects, options.video.width, options.video.height), catalog,
                           options, args.output);
  Rng rng(args.seed);
  EpisodeOptions episode_options;
  episode_options.ground_truth = &domain;
  const EpisodeResult result =
      RunEpisode(*world, *policy, belief, SearchTask(target, &domain), rng, episode_options, &recorder);
  Report(args, recorder, result);
}

}  // namespace

void RegisterEpisodeCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("episode", "Run one episode (a suite's trial, or a domain file) and write its video");
  auto args = std::make_shared<EpisodeArgs>();
  auto* suite = cmd->add_option("suite", args->suite, "Suite file or shipped suite name: run its trial --trial exactly as bench run does");
  auto* trial = cmd->add_option("--trial", args->trial, "Trial index of the suite (as in trials.jsonl)");
  auto* domain = cmd->add_option("--domain", args->domain, "Instead: a domain file (docs/formats.md)")->excludes(suite);
  trial->needs(suite);
  suite->needs(trial);
  cmd->add_option("--catalog", args->catalog, "Domain episode: object catalog")->needs(domain);
  cmd->add_option("--prior", args->prior, "Domain episode: fitted prior (rummage prior fit)")->needs(domain);
  cmd->add_option("--policy", args->policy, "Domain episode: policy (default parameters)")->needs(domain)->capture_default_str();
  cmd->add_option("--target", args->target, "Domain episode: target type")->needs(domain)->capture_default_str();
  cmd->add_option("--world", args->world, "Domain episode: shelf or mujoco")->needs(domain)->capture_default_str();
  cmd->add_option("--seed", args->seed, "Domain episode: seed of the world and the policy")->needs(domain)->capture_default_str();
  auto* urdf = cmd->add_option("--robot-urdf", args->robot_urdf, "Domain episode in mujoco: the robot")->needs(domain);
  auto* extras = cmd->add_option("--robot-extras", args->robot_extras, "The robot's side file")->needs(domain);
  urdf->needs(extras);
  extras->needs(urdf);
  cmd->add_option("--plugin", args->plugins, "Policy plugin shared library (repeatable)");
  cmd->add_option("-o,--output", args->output, "MP4 file to write")->required();
  cmd->add_option("--strip", args->strip, "Also write a PNG strip of frames from the episode");
  cmd->add_option("--strip-frames", args->strip_frames, "Frames in the strip")->capture_default_str();
  cmd->add_flag("--strip-grasps", args->strip_grasps,
                "The strip picks from the frames where an arm's hand is nearest the object it takes out (one per removal)");
  cmd->add_flag("--json", args->json, "Print a JSON summary");
  args->video.AddTo(cmd);
  cmd->callback([args] {
    RecorderOptions options = args->video.Options();
    options.keep_strip = !args->strip.empty();
    options.strip_grasps = args->strip_grasps;
    if (args->strip_grasps && args->strip.empty()) throw InputError("--strip-grasps", "", "needs --strip");
    if (args->strip_frames < 1 || args->strip_frames > 16) throw InputError("--strip-frames", "", "must be in [1, 16]");
    if (!args->suite.empty()) {
      RunSuiteTrial(*args, options);
    } else if (!args->domain.empty()) {
      RunDomainEpisode(*args, options);
    } else {
      throw InputError("episode", "", "give a suite and --trial N, or --domain FILE");
    }
  });
}

}  // namespace rummage::cli
