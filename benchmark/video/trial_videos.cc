#include "benchmark/video/trial_videos.h"

#include <filesystem>
#include <memory>

#include "benchmark/runner/report.h"
#include "core/error.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/object_library.h"

namespace rummage {
std::string TrialVideoStem(const Suite& suite, const TrialKey& key) {
  const size_t last = suite.num_trials() == 0 ? 0 : suite.num_trials() - 1;
  std::string index = std::to_string(key.Index(suite));
  index.insert(0, std::to_string(last).size() - std::min(index.size(), std::to_string(last).size()), '0');
  return index + "-" + FileLabel(suite.policies[static_cast<size_t>(key.policy)].label) + "-" +
         FileLabel(suite.targets[static_cast<size_t>(key.target)].label);
}

std::shared_ptr<const ObjectLibrary> ReplayObjects(const Suite& suite) {
  if (suite.world->name() == "mujoco") return nullptr;
  return std::make_shared<const ObjectLibrary>(ObjectLibrary::Load(suite.catalog, suite.catalog_path));
}

TrialObserverFactory MakeTrialVideos(const Suite& suite, const TrialSelection& selection,
                                     const RecorderOptions& options, const std::string& dir) {
  ThrowIfProblem(options.Problem(), "video options");
  const std::string folder = (std::filesystem::path(dir) / "videos").string();
  const std::shared_ptr<const ObjectLibrary> objects = ReplayObjects(suite);  // shared by the trials' threads
  return [&suite, selection, options, folder, objects](const TrialKey& key, World& world,
                                                         const Domain& domain) -> std::unique_ptr<EpisodeObserver> {
    if (!selection.Contains(key.Index(suite))) return nullptr;
    // Made with the first video, not before: nothing is written until the suite's run has validated everything.
    std::error_code made;
    std::filesystem::create_directories(folder, made);
    if (made) throw InputError(folder, "", "cannot make the videos folder: " + made.message());
    EnsureThreadEglContext();
    std::unique_ptr<VideoScene> scene =
        SceneToFilm(world, domain, objects.get(), options.video.width, options.video.height);
    const std::string stem = (std::filesystem::path(folder) / TrialVideoStem(suite, key)).string();
    return std::make_unique<EpisodeRecorder>(
        std::move(scene), suite.catalog, options, stem + ".mp4",
        [stem](const EpisodeResult& result) { return stem + "-" + EpisodeStatusName(result.status) + ".mp4"; });
  };
}

namespace {

// A recorder with the object library its replayed scene refers to.
class FilmingObserver final : public EpisodeObserver {
 public:
  FilmingObserver(std::shared_ptr<const ObjectLibrary> objects, std::unique_ptr<EpisodeRecorder> recorder)
      : objects_(std::move(objects)), recorder_(std::move(recorder)) {}
  ~FilmingObserver() override { recorder_.reset(); }  // before the library its scene refers to
  void OnEpisodeStart(const SearchContext& context) override { recorder_->OnEpisodeStart(context); }
  void OnDecision(const SearchContext& context, const Decision& decision) override {
    recorder_->OnDecision(context, decision);
  }
  void OnStep(const Action& action, const StepResult& result) override { recorder_->OnStep(action, result); }
  void OnPhysicsFrame(const PhysicsFrame& frame) override { recorder_->OnPhysicsFrame(frame); }
  void OnEpisodeEnd(const EpisodeResult& result) override { recorder_->OnEpisodeEnd(result); }

 private:
  std::shared_ptr<const ObjectLibrary> objects_;
  std::unique_ptr<EpisodeRecorder> recorder_;
};

}  // namespace

std::unique_ptr<EpisodeObserver> FilmEpisode(const Suite& suite, World& world, const Domain& domain,
                                             const RecorderOptions& options, const std::string& path) {
  ThrowIfProblem(options.Problem(), "video options");
  std::shared_ptr<const ObjectLibrary> objects = ReplayObjects(suite);
  EnsureThreadEglContext();
  auto recorder = std::make_unique<EpisodeRecorder>(
      SceneToFilm(world, domain, objects.get(), options.video.width, options.video.height), suite.catalog, options,
      path);
  return std::make_unique<FilmingObserver>(std::move(objects), std::move(recorder));
}

FilmedTrial FilmTrial(const Suite& suite, const PolicyRegistry& registry, long long trial, const RecorderOptions& options,
                      const std::string& path) {
  if (trial < 0 || static_cast<size_t>(trial) >= suite.num_trials()) {
    throw InputError("--trial", "", "the suite has trials 0-" + std::to_string(suite.num_trials() - 1));
  }
  ThrowIfProblem(options.Problem(), "video options");
  const SuiteSetup setup(suite, registry);
  const std::shared_ptr<const ObjectLibrary> objects = ReplayObjects(suite);
  FilmedTrial filmed;
  // The recorder outlives the trial so that its file and strip can be read after; only the world and domain it
  // films end with the trial, and nothing reads them after.
  const TrialObserverFactory observe = [&](const TrialKey&, World& world, const Domain& domain) {
    EnsureThreadEglContext();
    filmed.recorder = std::make_unique<EpisodeRecorder>(
        SceneToFilm(world, domain, objects.get(), options.video.width, options.video.height), suite.catalog, options,
        path);
    return std::unique_ptr<EpisodeObserver>(new ObserverList({filmed.recorder.get()}));
  };
  filmed.record = RunTrial(setup, TrialKey::FromIndex(suite, static_cast<size_t>(trial)), observe);
  return filmed;
}

}  // namespace rummage
