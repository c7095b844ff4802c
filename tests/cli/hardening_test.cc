// Bad input that used to crash the program, hang it, or give a wrong answer with exit 0: each case now gets exit
// code 2 and one line naming the file and field (issue "Hardening"), or is handled as stated in its comment.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::ExpectCleanError;
using testing::RunRummage;
using testing::SourcePath;
using testing::WriteTempFile;

const std::string kCatalog = SourcePath("models/objects/catalog.json");
const std::string kTraining = SourcePath("models/training/kitchen-example.json");
const std::string kUrdf = SourcePath("models/robots/pr2/pr2.urdf");
const std::string kExtras = SourcePath("models/robots/pr2/pr2_mjcf.json");

std::string Catalog(int types, double size = 0.1) {
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < types; ++i) {
    list.push_back({{"name", "t" + std::to_string(i)}, {"shape", "box"}, {"size", {size, size, size}},
                    {"color", {0.5, 0.5, 0.5}}});
  }
  return nlohmann::json{{"types", list}}.dump();
}

std::string Chain(int links) {
  std::string urdf = "<robot name='r'>";
  for (int i = 0; i < links; ++i) urdf += "<link name='l" + std::to_string(i) + "'/>";
  for (int i = 0; i + 1 < links; ++i) {
    urdf += "<joint name='j" + std::to_string(i) + "' type='fixed'><parent link='l" + std::to_string(i) +
            "'/><child link='l" + std::to_string(i + 1) + "'/></joint>";
  }
  return urdf + "</robot>";
}

std::string Suite(const std::string& extra) {
  return R"({"name": "h", "catalog": ")" + kCatalog + R"(", "generator": {"name": "kitchen", "containers": 3},
    "policies": [{"name": "systematic"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 1)" + extra + "}";
}

TEST(HardeningTest, LimitsRefuseUnboundedWork) {
  const std::string many = WriteTempFile("many.json", Catalog(3000));
  ExpectCleanError(RunRummage("prior fit --catalog " + many + " --training " + kTraining + " -o -"),
                   {many, "types", "more than 200 object types"});
  ExpectCleanError(RunRummage("scene --catalog " + many + " --generate 0 -o -"), {many, "more than 200"});
  ExpectCleanError(RunRummage("posterior --prior /dev/zero"), {"/dev/zero", "64 MiB input limit"});
  const std::string chain = WriteTempFile("chain.urdf", Chain(10000));
  ExpectCleanError(RunRummage("urdf2mjcf --urdf " + chain + " --extras " + kExtras + " -o -"),
                   {chain, "robot", "more than 500 links"});
  const std::string suite = WriteTempFile("threads.json", Suite(""));
  const std::string dir = std::filesystem::path(suite).parent_path().string() + "/threads-results";
  std::filesystem::remove_all(dir);
  ExpectCleanError(RunRummage("bench run " + suite + " -o " + dir + " --threads 40000 --no-progress"),
                   {"--threads", "[0, 256]"});
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(HardeningTest, WrongTypesAndNonsenseValuesExitTwo) {
  const std::string yaw = WriteTempFile("yaw.json", R"({"base_joints": {"x": [-1, 1], "y": [-1, 1], "yaw": 1}})");
  ExpectCleanError(RunRummage("urdf2mjcf --urdf " + kUrdf + " --extras " + yaw + " -o -"),
                   {yaw, "base_joints.yaw", "expected true or false"});
  const std::string side_width = WriteTempFile("width.json", R"({"camera": {"name": "c", "link": "head_camera_frame",
      "horizontal_fov_deg": 57, "width": 4294967312, "height": 480}})");
  ExpectCleanError(RunRummage("urdf2mjcf --urdf " + kUrdf + " --extras " + side_width + " -o -"),
                   {side_width, "camera.width", "too large"});
  const std::string long_path = WriteTempFile(
      "longpath.json", R"({"types": [{"name": "a", "shape": "box", "size": [0.1, 0.1, 0.1], "color": [0, 0, 0],
      "mjcf": ")" + std::string(300, 'x') + R"(.xml"}]})");
  ExpectCleanError(RunRummage("scene --catalog " + long_path + " --generate 0 -o -"),
                   {long_path, "types[0].mjcf", "longer than 255"});
  const std::string huge = WriteTempFile("huge.json", Catalog(2, 3e7));
  ExpectCleanError(RunRummage("prior fit --catalog " + huge + " --training " + kTraining + " -o -"),
                   {huge, "types[0].size[0]", "(0, 5] metres"});
  const std::string sigma = WriteTempFile("sigma.json", R"({"types": ["a", "b"], "mu": [0], "sigma": [[1e308]]})");
  ExpectCleanError(RunRummage("posterior --prior " + sigma + " --json"), {sigma, "sigma", "[-1e4, 1e4]"});
  const std::string labels = WriteTempFile(
      "labels.json", R"({"name": "h", "catalog": ")" + kCatalog + R"(", "generator": {"name": "kitchen"},
      "policies": [{"name": "sim"}], "targets": [{"type": "cup", "label": "x"}, {"type": "pot", "label": "x"}],
      "trials": 1, "seed": 1})");
  ExpectCleanError(RunRummage("bench run " + labels + " -o " + labels + ".out"), {labels, "targets[1]", "label 'x'"});
  ExpectCleanError(RunRummage("render --catalog " + kCatalog + " --generate 0 --width 4294967312 -o x.png"),
                   {"--width"});
}

// The shipped catalog with the cup's asset replaced by `cup_mjcf` (every other asset by its absolute path).
std::string CatalogWithCup(const std::string& cup_mjcf) {
  nlohmann::json catalog = nlohmann::json::parse(std::ifstream(kCatalog));
  for (auto& type : catalog["types"]) {
    type["mjcf"] = type["name"] == "cup" ? WriteTempFile("cup.xml", cup_mjcf)
                                         : SourcePath("models/objects/" + type["mjcf"].get<std::string>());
  }
  return WriteTempFile("catalog.json", catalog.dump());
}

const char kOneCup[] = R"({"target": "cup", "containers": [{"name": "c", "interior": [0.40, 0.34, 0.30],
    "resolution": 0.02}], "objects": [{"type": "cup", "container": 0, "box": [0.1, 0.1, 0.0, 0.18, 0.18, 0.10]}]})";

TEST(HardeningTest, RenderJsonStaysJsonForHeavyAndBrokenAssets) {
  // A cup of 10 000 geoms: the scene's buffer is sized from the model, so the view is complete, the cup is
  // detected, and stdout carries only the JSON.
  std::string geoms = "<geom type='cylinder' size='0.04 0.05' mass='0.2'/>";
  for (int i = 0; i < 9999; ++i) {
    geoms += "<geom type='box' size='0.001 0.001 0.001' pos='" + std::to_string((i % 20 - 10) * 0.002) + " " +
             std::to_string((i / 20 % 20 - 10) * 0.002) + " " + std::to_string((i / 400 - 12) * 0.002) +
             "' mass='0.00001'/>";
  }
  const std::string heavy =
      CatalogWithCup("<mujoco><worldbody><body name='cup'><freejoint/>" + geoms + "</body></worldbody></mujoco>");
  const std::string domain = WriteTempFile("one-cup.json", kOneCup);
  const auto run = RunRummage("render --catalog " + heavy + " --domain " + domain + " -o " +
                              WriteTempFile("heavy.png", "") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);  // nothing but the JSON on stdout
  ASSERT_EQ(out.at("detections").size(), 1u);
  EXPECT_EQ(out["detections"][0]["type"], "cup");
  // A zero quaternion made MuJoCo draw the cup nowhere (0 detections, exit 0); NaN gravity made it warn on stdout.
  ExpectCleanError(RunRummage("render --catalog " +
                              CatalogWithCup("<mujoco><worldbody><body name='cup'><freejoint/><geom type='cylinder' "
                                             "size='0.04 0.05' mass='0.3' quat='0 0 0 0'/></body></worldbody></mujoco>") +
                              " --domain " + domain + " -o x.png --json"),
                   {"cup.xml", "quat", "zero quaternion"});
  ExpectCleanError(RunRummage("render --catalog " +
                              CatalogWithCup("<mujoco><option gravity='nan 0 0'/><worldbody><body name='cup'><freejoint/>"
                                             "<geom type='cylinder' size='0.04 0.05' mass='0.3'/></body></worldbody>"
                                             "</mujoco>") +
                              " --domain " + domain + " -o x.png --json"),
                   {"cup.xml", "gravity", "non-finite"});
}

TEST(HardeningTest, NothingIsWrittenBeforeEverythingIsValidated) {
  // The prior fit is validated with the rest: a refused suite leaves no results directory (which would then refuse
  // the corrected suite as a different one).
  const std::string suite =
      WriteTempFile("shrink.json", Suite(R"(, "prior_fit": {"shrinkage_strength": 1e308})"));
  const std::string dir = std::filesystem::path(suite).parent_path().string() + "/shrink-results";
  std::filesystem::remove_all(dir);
  ExpectCleanError(RunRummage("bench run " + suite + " -o " + dir), {suite, "prior_fit", "shrinkage_strength"});
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(HardeningTest, UnknownKeysAreRefusedInEveryFile) {
  const std::string catalog = WriteTempFile(
      "catalog-key.json", R"({"types": [{"name": "a", "shape": "box", "size": [0.1, 0.1, 0.1], "color": [0, 0, 0],
      "colour": [1, 1, 1]}]})");
  ExpectCleanError(RunRummage("prior fit --catalog " + catalog + " --training " + kTraining + " -o -"),
                   {catalog, "types[0]", "unknown field 'colour'"});
  const std::string prior = WriteTempFile("prior-key.json", R"({"types": ["a", "b"], "mu": [0], "sigma": [[1]], "sgima": 1})");
  ExpectCleanError(RunRummage("posterior --prior " + prior), {prior, "unknown field 'sgima'"});
  const std::string container = WriteTempFile("container-key.json", R"({"name": "c", "interior": [0.4, 0.3, 0.3],
      "resolutoin": 0.02})");
  const std::string fitted = WriteTempFile("fitted.json", RunRummage("prior fit --catalog " + kCatalog + " --training " +
                                                                     kTraining + " -o -").out);
  ExpectCleanError(RunRummage("query --catalog " + kCatalog + " --prior " + fitted + " --container " + container),
                   {container, "unknown field 'resolutoin'"});
  // A domain's container errors name the container (containers[1].interior[1], not interior[1]).
  const std::string domain = WriteTempFile("domain-key.json", R"({"target": "cup",
      "containers": [{"name": "a", "interior": [0.4, 0.3, 0.3]}, {"name": "b", "interior": [0.4, -0.3, 0.3]}],
      "objects": []})");
  ExpectCleanError(RunRummage("scene --catalog " + kCatalog + " --domain " + domain + " -o -"),
                   {domain, "containers[1].interior[1]"});
  const std::string objects = WriteTempFile("object-key.json", R"({"target": "cup",
      "containers": [{"name": "a", "interior": [0.4, 0.3, 0.3]}],
      "objects": [{"type": "cup", "container": 0, "box": [0, 0, 0, 0.08, 0.08, 0.1], "yaw": 0}]})");
  ExpectCleanError(RunRummage("scene --catalog " + kCatalog + " --domain " + objects + " -o -"),
                   {objects, "objects[0]", "unknown field 'yaw'"});
}

TEST(HardeningTest, ReportNeedsAWholeContext) {
  const std::string dir = std::filesystem::path(WriteTempFile("anchor", "")).parent_path().string() + "/bad-context";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/trials.jsonl") << "";
  for (const std::string& context : {std::string("[]"), std::string(R"({"suite_hash": "x", "trials_total": 1})"),
                                     std::string(R"({"suite": {"name": "s", "targets": [{}], "policies": []},
                                                     "suite_hash": "x", "trials_total": 1})")}) {
    std::ofstream(dir + "/context.json") << context;
    const auto result = RunRummage("bench report " + dir + " --no-plots");
    ExpectCleanError(result, {dir + "/context.json"});
  }
}

// A URDF that urdfdom complains about is refused with urdfdom's reason on the one line, not converted without the
// bad element.
TEST(HardeningTest, UrdfdomComplaintsAreErrors) {
  const std::string extras = WriteTempFile("empty-extras.json", "{}");
  const std::string nan_inertia = WriteTempFile("nan.urdf", R"(<robot name='r'><link name='a'><inertial>
      <origin xyz='nan 0 0'/><mass value='116'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>
      </inertial></link></robot>)");
  const auto result = RunRummage("urdf2mjcf --urdf " + nan_inertia + " --extras " + extras + " -o -");
  ExpectCleanError(result, {nan_inertia, "robot", "urdfdom: Unable to parse component [nan]"});
  EXPECT_TRUE(result.out.empty()) << "nothing may be printed before the error: " << result.out;
}

TEST(HardeningTest, TheBuildTreeProgramSearchesNoCurrentFolder) {
  // An empty RUNPATH entry would make the loader look in the working folder (an empty libfmt.so.9 there broke it).
  const std::string folder = std::filesystem::path(WriteTempFile("anchor-rpath", "")).parent_path().string() + "/cwd";
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/libfmt.so.9") << "";
  const std::string command = "cd " + folder + " && " RUMMAGE_CLI_PATH " --version >/dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << "rummage loaded a library from its working folder";
}

// Plugins that misbehave become errors naming the plugin, or a trial's status; never a crash.
TEST(HardeningTest, MisbehavingPluginsAreNamedNotFatal) {
  ExpectCleanError(RunRummage("policies --plugin " RUMMAGE_TEST_PLUGIN_1), {RUMMAGE_TEST_PLUGIN_1, "not a std::exception"});
  ExpectCleanError(RunRummage("policies --plugin " RUMMAGE_TEST_PLUGIN_3), {RUMMAGE_TEST_PLUGIN_3, "not a function"});
  // Another plugin's name is reported as that plugin's, not as a built-in.
  const std::string shared = RUMMAGE_TEST_PLUGIN_5;
  const std::string copy = std::filesystem::path(WriteTempFile("anchor-plugin", "")).parent_path().string() + "/copy.so";
  std::filesystem::copy_file(shared, copy, std::filesystem::copy_options::overwrite_existing);
  ExpectCleanError(RunRummage("policies --plugin " + shared + " --plugin " + copy),
                   {copy, "shared-name", "plugin 'misbehaving' registers the policy 'shared-name', which " + shared +
                                             " already registered"});
  EXPECT_EQ(RunRummage("policies --plugin " + shared + " --plugin " + copy).err.find("built-in"), std::string::npos);
  // The same plugin twice, however spelled, is loaded once.
  const std::string dotted = std::filesystem::path(shared).parent_path().string() + "/./" +
                             std::filesystem::path(shared).filename().string();
  const auto twice = RunRummage("policies --plugin " + shared + " --plugin " + dotted);
  EXPECT_EQ(twice.exit_code, 0) << twice.err;
  EXPECT_NE(twice.out.find("shared-name"), std::string::npos) << twice.out;
  // A bare file name is found in the current folder; one that is nowhere says how names are looked up.
  const std::string folder = std::filesystem::path(copy).parent_path().string();
  std::filesystem::copy_file(shared, folder + "/librummage_here.so", std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(std::system(("cd " + folder + " && " RUMMAGE_CLI_PATH " policies --plugin librummage_here.so >/dev/null").c_str()), 0);
  ExpectCleanError(RunRummage("policies --plugin libnowhere.so"), {"libnowhere.so", "give the plugin's path"});
  // An unknown policy says where more come from.
  const std::string tiny = WriteTempFile(
      "unknown-policy.json", R"({"name": "u", "catalog": ")" + kCatalog + R"(", "generator": {"name": "kitchen", "containers": 2},
      "policies": [{"name": "my-policy"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 1})");
  ExpectCleanError(RunRummage("bench run " + tiny + " -o " + tiny + ".out"),
                   {tiny, "policies[0].name", "unknown policy 'my-policy'", "--plugin"});
  ExpectCleanError(RunRummage("policies --plugin " RUMMAGE_TEST_PLUGIN_1 " --plugin " + shared),
                   {RUMMAGE_TEST_PLUGIN_1});
  // A factory that returns nothing is refused when the suite is read, before anything is written.
  const std::string null_suite = WriteTempFile(
      "null.json", R"({"name": "n", "catalog": ")" + kCatalog + R"(", "generator": {"name": "kitchen", "containers": 2},
      "policies": [{"name": "null-factory"}], "targets": [{"type": "cup"}], "trials": 1, "seed": 1})");
  ExpectCleanError(RunRummage("bench run " + null_suite + " -o " + null_suite + ".out --plugin " RUMMAGE_TEST_PLUGIN_2),
                   {RUMMAGE_TEST_PLUGIN_2, "null-factory", "returned no policy"});
  EXPECT_FALSE(std::filesystem::exists(null_suite + ".out"));
  // A policy that throws from Choose fails its trials, recorded as such; the run goes on and exits 0.
  const std::string throw_suite = WriteTempFile(
      "throws.json", R"({"name": "t", "catalog": ")" + kCatalog + R"(", "generator": {"name": "kitchen", "containers": 2},
      "policies": [{"name": "choose-throws"}, {"name": "systematic"}], "targets": [{"type": "cup"}], "trials": 2,
      "seed": 1})");
  const std::string dir = throw_suite + ".out";
  std::filesystem::remove_all(dir);
  const auto run = RunRummage("bench run " + throw_suite + " -o " + dir + " --no-progress --plugin " RUMMAGE_TEST_PLUGIN_4);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream trials(dir + "/trials.jsonl");
  std::string line;
  int failures = 0, found = 0;
  while (std::getline(trials, line)) {
    const auto record = nlohmann::json::parse(line);
    if (record["policy"] == "choose-throws") {
      EXPECT_EQ(record["status"], "policy_failure");
      EXPECT_NE(record["status_detail"].get<std::string>().find("not a std::exception"), std::string::npos);
      ++failures;
    } else {
      found += record["found"].get<bool>() ? 1 : 0;
    }
  }
  EXPECT_EQ(failures, 2);
  EXPECT_EQ(found, 2);
  // The run's summary, the report and `rummage episode` say what happened (they said "4 of 4 trials done" and
  // "0.0 %" before, and the episode exited 0).
  EXPECT_NE(run.out.find("2 found, 2 policy_failure (the policy threw: something that is not a std::exception)"),
            std::string::npos) << run.out;
  ASSERT_EQ(RunRummage("bench report " + dir + " --no-plots").exit_code, 0);
  std::ifstream report_in(dir + "/report.md");
  const std::string report((std::istreambuf_iterator<char>(report_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("## How trials ended"), std::string::npos) << report;
  EXPECT_NE(report.find("| 2 policy_failure | – | policy_failure: the policy threw: something that is not a "
                        "std::exception (2) |"),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("## Costs"), std::string::npos) << "unit costs are items: no cost columns";
  std::ifstream summary_in(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_in);
  for (const auto& row : summary["rows"]) {
    if (row["policy"] != "choose-throws") continue;
    EXPECT_EQ(row["outcomes"]["statuses"], (nlohmann::json{{"policy_failure", 2}}));
    EXPECT_EQ(row["outcomes"]["reasons"][0]["status"], "policy_failure");
  }
  // --video on a resumed run's finished trials films nothing, and says so in one line.
  const auto refilm = RunRummage("bench run " + throw_suite + " -o " + dir + " --no-progress --video 0-1 --plugin "
                                 RUMMAGE_TEST_PLUGIN_4);
  EXPECT_EQ(refilm.exit_code, 0) << refilm.err;
  EXPECT_NE(refilm.err.find("rummage: warning: --video: 2 of the selected trials were done before this run and are "
                            "not filmed"),
            std::string::npos) << refilm.err;
  EXPECT_EQ(std::count(refilm.err.begin(), refilm.err.end(), '\n'), 1) << refilm.err;
}

// `rummage episode` exits 3 with the reason when its trial ended by a fault outside the search (here the policy
// threw), after writing the video; a trial the search ended exits 0. (A rendering test: its own name, so the
// sanitizer stage runs it with the rendering tests, without leak detection for Mesa's driver.)
TEST(EpisodeCommandTest, ATrialEndedByAFaultExitsWithItsReason) {
  const std::string throw_suite = WriteTempFile(
      "throws.json", R"({"name": "t", "catalog": ")" + kCatalog + R"(", "generator": {"name": "kitchen", "containers": 2},
      "policies": [{"name": "choose-throws"}, {"name": "systematic"}], "targets": [{"type": "cup"}], "trials": 2,
      "seed": 1})");
  const std::string video = throw_suite + ".mp4";
  const auto episode = RunRummage("episode " + throw_suite + " --trial 0 -o " + video + " --plugin " RUMMAGE_TEST_PLUGIN_4);
  EXPECT_EQ(episode.exit_code, 3) << episode.err;
  EXPECT_NE(episode.err.find("rummage: the trial ended as policy_failure, not by the search: the policy threw"),
            std::string::npos) << episode.err;
  EXPECT_TRUE(std::filesystem::exists(video)) << "the video is written before the command fails";
  const auto searched = RunRummage("episode " + throw_suite + " --trial 1 -o " + video + " --plugin " RUMMAGE_TEST_PLUGIN_4);
  EXPECT_EQ(searched.exit_code, 0) << searched.err;
}

}  // namespace
}  // namespace rummage
