// Videos of a suite's trials: a TrialObserverFactory that records each selected trial to
// DIR/videos/<trial>-<policy label>-<target label>-<status>.mp4. MuJoCo worlds are filmed as they simulate; other
// worlds (the shelf simulator) are replayed kinematically in the MuJoCo scene of their domain.
#pragma once

#include <memory>
#include <string>

#include "benchmark/runner/suite.h"
#include "benchmark/runner/trial.h"
#include "benchmark/runner/trial_selection.h"
#include "benchmark/video/episode_recorder.h"

namespace rummage {

// The file name of trial `trial`'s video without its status, e.g. "017-Sim_Geom-small" (labels as FileLabel makes
// them, benchmark/runner/report.h; the index is padded so names sort in trial order).
std::string TrialVideoStem(const Suite& suite, const TrialKey& key);

// The object library a suite's replays need; null for MuJoCo suites, which are filmed in their own scenes. Throws
// InputError for a catalog type without an MJCF asset.
std::shared_ptr<const ObjectLibrary> ReplayObjects(const Suite& suite);

// The suite must outlive the factory. DIR/videos is made with the first video. Throws InputError for invalid
// options or a catalog type without an MJCF asset (a replayed domain needs one per type); a recorder throws it for
// a folder or file that cannot be written.
TrialObserverFactory MakeTrialVideos(const Suite& suite, const TrialSelection& selection,
                                     const RecorderOptions& options, const std::string& dir);

// One suite trial (its index in trials.jsonl) run exactly as `bench run` runs it, filmed to path: `rummage episode
// SUITE --trial N` and rummage.record. Throws InputError("--trial", ...) for an index outside the suite.
struct FilmedTrial {
  TrialRecord record;
  std::unique_ptr<EpisodeRecorder> recorder;  // finished: its file, frame count and strip can be read
};
FilmedTrial FilmTrial(const Suite& suite, const PolicyRegistry& registry, long long trial, const RecorderOptions& options,
                      const std::string& path);

// For the world and domain of an episode about to start, an observer filming it to path with the recorder above
// (the shelf world replayed in its domain's MuJoCo scene; the object library kept as long as the observer): for
// environments driven from outside (benchmark/runner/trial_env.h). The video is finished when the episode ends.
std::unique_ptr<EpisodeObserver> FilmEpisode(const Suite& suite, World& world, const Domain& domain,
                                             const RecorderOptions& options, const std::string& path);

}  // namespace rummage
