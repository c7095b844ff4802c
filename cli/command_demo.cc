// rummage demo cups-cans -o DIR: the paper's Fig. 2 demonstration, as CSV and PNG/SVG plots.
// rummage demo pr2 -o DIR: the paper's PR2 demonstration (Sec. V, Figs. 6 and 7): the PR2 searches four cupboards
//   for the green cup in the MuJoCo world; P(green cup in c) after every step (printed, CSV, JSON), the video and
//   a strip of key frames.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "benchmark/demos/cups_cans.h"
#include "benchmark/demos/pr2_search.h"
#include "benchmark/plots/python_plot.h"
#include "benchmark/video/episode_recorder.h"
#include "cli/command_common.h"
#include "cli/commands.h"
#include "cli/video_args.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "env/mujoco/egl_context.h"
#include "env/mujoco/mujoco_world.h"

extern const char* const kCupsCansPlotScript;

namespace rummage::cli {
namespace {

void MakeDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create output directory: " + ec.message());
}

void RegisterPr2Demo(CLI::App* demo) {
  CLI::App* pr2 = demo->add_subcommand("pr2", "Sec. V / Figs. 6-7: the PR2 searches cupboards N, S, E, W for the green cup");
  struct Args {
    std::string demo_file = "models/demos/pr2-search/demo.json";
    std::string output = "out/pr2-demo";
    int strip_frames = 4;
    bool json = false, no_video = false;
    VideoArgs video;
  };
  auto args = std::make_shared<Args>();
  pr2->add_option("--demo", args->demo_file, "Demo file: catalog, training, domain, policy, seed, world")->capture_default_str();
  pr2->add_option("-o,--output", args->output, "Output directory (created if missing)")->capture_default_str();
  pr2->add_option("--strip-frames", args->strip_frames, "Key frames in the PNG strip")->capture_default_str();
  pr2->add_flag("--no-video", args->no_video, "Write the CSV and JSON only");
  pr2->add_flag("--json", args->json, "Print the result as JSON");
  args->video.options.video.width = 1280;
  args->video.options.video.height = 720;
  args->video.options.keep_strip = true;
  args->video.AddTo(pr2);
  pr2->callback([args] {
    if (args->strip_frames < 1 || args->strip_frames > 16) throw InputError("--strip-frames", "", "expected 1 to 16");
    // The default names the shipped demo relative to the source tree; from elsewhere (an installed rummage), the
    // shipped copy under the data root.
    if (std::error_code error; !std::filesystem::exists(args->demo_file, error) &&
                               std::filesystem::path(args->demo_file).is_relative()) {
      if (const std::optional<std::string> root = DataRoot()) {
        const std::string shipped = *root + "/" + args->demo_file;
        if (std::filesystem::exists(shipped, error)) args->demo_file = shipped;
      }
    }
    const RecorderOptions video_options = args->video.Options();
    MakeDirectory(args->output);
    const std::string stem = args->output + "/pr2_search";
    EnsureThreadEglContext();
    std::unique_ptr<EpisodeRecorder> recorder;
    Pr2SearchHooks hooks;
    if (!args->no_video) {
      hooks.observe = [&](World& world, const Domain& domain, const Catalog& catalog) -> EpisodeObserver* {
        recorder = std::make_unique<EpisodeRecorder>(
            SceneToFilm(world, domain, nullptr, video_options.video.width, video_options.video.height), catalog,
            video_options, stem + ".mp4");
        return recorder.get();
      };
    }
    std::vector<size_t> row_frames;  // the recorder's kept frame when each row was written
    hooks.on_row = [&, json = args->json](const Pr2SearchResult& so_far, const Pr2SearchStep& row) {
      if (recorder && recorder->kept_frames() > 0) row_frames.push_back(recorder->kept_frames() - 1);
      if (json) return;
      std::string line = fmt::format("{:<28}", row.what);
      for (size_t c = 0; c < so_far.cupboards.size(); ++c) {
        line += fmt::format("  P({} in {}) {:5.3f} [{:5.3f}]", so_far.target, so_far.cupboards[c], row.p_target[c],
                            row.p_the_one[c]);
      }
      std::cout << line << (row.target_seen ? "  <- found" : "") << std::endl;
    };
    if (!args->json) std::cout << "P(target in c) after each step [P(the one target is in c)]\n";
    const Pr2SearchResult result = RunPr2Search(args->demo_file, hooks);
    WriteFileAtomically(stem + ".csv", Pr2SearchCsv(result));
    nlohmann::json out = Pr2SearchJson(result);
    out["csv"] = stem + ".csv";
    if (recorder) {
      out["video"] = recorder->writer().path();
      // The paper's key frames (Fig. 6 a-d): the video's frame as each row was written (after the first looks,
      // after each removal), the last one replaced by the end's.
      std::vector<size_t> picks = row_frames;
      if (!picks.empty()) picks.back() = recorder->kept_frames() - 1;
      const RgbImage strip = picks.size() <= static_cast<size_t>(args->strip_frames) ? recorder->Strip(picks)
                                                                                   : recorder->Strip(args->strip_frames);
      if (strip.width > 0) {
        WriteFileAtomically(stem + "_strip.png", EncodePng(strip));
        out["strip"] = stem + "_strip.png";
      }
    }
    WriteFileAtomically(stem + ".json", out.dump(2) + "\n");
    if (args->json) {
      WriteJson(out, "-");
    } else {
      std::cout << fmt::format("{}: {} items moved, {:.0f} s of robot motion; wrote {}.csv, .json{}\n",
                               EpisodeStatusName(result.episode.status), result.episode.removals.size(),
                               result.episode.motion_s, stem, recorder ? ", .mp4 and _strip.png" : "");
    }
    const auto departures = out["narrative_departures"].get<std::vector<std::string>>();  // Pr2SearchJson's check
    if (!departures.empty()) {
      // The demo claims the paper's narrative: a run that departs from it says so and fails.
      std::string text;
      for (const std::string& d : departures) text += (text.empty() ? "" : "; ") + d;
      throw InputError(args->demo_file, "", "the run departs from the paper's narrative: " + text);
    }
    if (!args->json) std::cout << "the paper's narrative (Fig. 6 a-d) holds\n";
  });
}

}  // namespace

void RegisterDemoCommand(CLI::App& app) {
  CLI::App* demo = app.add_subcommand("demo", "Demonstrations of the model");
  demo->require_subcommand(1);
  RegisterPr2Demo(demo);
  CLI::App* cups = demo->add_subcommand("cups-cans", "Sec. III-C / Fig. 2: cups revealed one by one, P(can) and theta");
  struct Args {
    std::string output = "out/cups-cans";
    CupsCansOptions options;
    bool json = false, no_plot = false;
  };
  auto args = std::make_shared<Args>();
  cups->add_option("-o,--output", args->output, "Output directory (created if missing)")->capture_default_str();
  cups->add_option("--seed", args->options.seed, "Random seed")->capture_default_str();
  cups->add_option("--samples", args->options.samples, "Posterior samples per step")->capture_default_str();
  cups->add_flag("--no-plot", args->no_plot, "Write the CSV only");
  cups->add_flag("--json", args->json, "Print the rows as JSON");
  cups->callback([args] {
    if (args->options.samples < 1) throw InputError("--samples", "", "expected at least 1");
    MakeDirectory(args->output);
    const std::vector<CupsCansRow> rows = RunCupsCansDemo(args->options);
    const std::string csv_path = args->output + "/cups_cans.csv";
    WriteFileAtomically(csv_path, CupsCansCsv(rows));
    if (!args->no_plot) {
      RunPythonScript("cups_cans.py", kCupsCansPlotScript,
                      {csv_path, args->output + "/cups_cans.png", args->output + "/cups_cans.svg"});
    }
    if (args->json) {
      nlohmann::json out = nlohmann::json::array();
      for (const CupsCansRow& r : rows) {
        out.push_back({{"prior", r.prior}, {"training_containers", r.training_containers}, {"revealed_cups", r.revealed},
                       {"theta_cup", r.theta_cup}, {"theta_can", r.theta_can}, {"p_cup", r.p_cup},
                       {"p_can", r.p_can}, {"expected_hidden", r.expected_hidden}});
      }
      WriteJson({{"rows", out}, {"csv", csv_path}, {"seed", args->options.seed}}, "-");
    } else {
      std::cout << "wrote " << csv_path << (args->no_plot ? "" : " and cups_cans.png/.svg") << "\n";
    }
  });
}

}  // namespace rummage::cli
