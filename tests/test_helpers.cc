#include "tests/test_helpers.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <sstream>

#include "env/mujoco/mujoco_world.h"

#include "core/error.h"
#include "inference/prior_fit.h"

namespace rummage::testing {

CompositionPrior RandomPrior(int types, Rng& rng) {
  const int d = types - 1;
  Eigen::VectorXd mu(d);
  Eigen::MatrixXd a(d, d);
  for (int i = 0; i < d; ++i) {
    mu[i] = 2.0 * rng.Uniform() - 1.0;
    for (int j = 0; j < d; ++j) a(i, j) = rng.Normal();
  }
  Eigen::MatrixXd sigma = a * a.transpose() / d + 0.3 * Eigen::MatrixXd::Identity(d, d);
  std::vector<std::string> names;
  for (int t = 0; t < types; ++t) names.push_back("t" + std::to_string(t));
  return CompositionPrior::Create(names, mu, sigma);
}

void ExpectInputError(const std::function<void()>& fn, const std::vector<std::string>& fragments) {
  try {
    fn();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "error spans several lines: " << message;
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' missing from: " << message;
    }
  }
}

std::string WriteTempFile(const std::string& name, const std::string& text) {
  // Per test, so parallel ctest runs do not share files. Suite set-up code runs outside any test, once in each
  // test's process (ctest runs every test in its own process, several at a time): per process there.
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string leaf =
      info != nullptr ? std::string(info->test_suite_name()) + "." + info->name()
                      : std::string(::testing::UnitTest::GetInstance()->current_test_suite()->name()) + ".setup-" +
                            std::to_string(getpid());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rummage_tests" / leaf;
  const std::filesystem::path path = dir / name;  // name may hold folders
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

CommandResult RunRummage(const std::string& arguments) {
  const std::string out = WriteTempFile("stdout.txt", "");
  const std::string err = WriteTempFile("stderr.txt", "");
  const std::string command = std::string(RUMMAGE_CLI_PATH) + " " + arguments + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = Slurp(out);
  result.err = Slurp(err);
  return result;
}

void ExpectCleanError(const CommandResult& result, const std::vector<std::string>& fragments) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(result.err.find("rummage: error: "), 0u) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << "not one line: " << result.err;
  for (const std::string& f : fragments) EXPECT_NE(result.err.find(f), std::string::npos) << f << " in " << result.err;
}

std::string SourcePath(const std::string& relative) { return std::string(RUMMAGE_SOURCE_DIR) + "/" + relative; }

std::string ReadFile(const std::string& path) { return Slurp(path); }

std::string ReadSourceFile(const std::string& relative) { return Slurp(SourcePath(relative)); }

const Catalog& KitchenCatalog() {
  static const Catalog catalog = Catalog::Load(SourcePath("models/objects/catalog.json"));
  return catalog;
}

const CompositionPrior& KitchenPrior() {
  static const CompositionPrior prior = [] {
    std::vector<std::string> types;
    for (const ObjectType& t : KitchenCatalog().types()) types.push_back(t.name);
    return FitPrior(types, LoadTrainingContainers(SourcePath("models/training/kitchen-example.json")), PriorFitOptions{});
  }();
  return prior;
}

int KitchenType(const char* name) { return static_cast<int>(*KitchenCatalog().Find(name)); }

std::vector<int> SeenIds(const Observation& observation) {
  std::vector<int> ids;
  for (const ObjectSighting& s : observation.objects) ids.push_back(s.object);
  std::sort(ids.begin(), ids.end());
  return ids;
}

const ObjectLibrary& KitchenObjects() {
  static const ObjectLibrary objects = ObjectLibrary::Load(KitchenCatalog(), SourcePath("models/objects/catalog.json"));
  return objects;
}

MujocoWorldOptions Pr2WorldOptions() {
  MujocoWorldOptions options;
  options.robot_urdf = SourcePath("models/robots/pr2/pr2.urdf");
  options.robot_extras = SourcePath("models/robots/pr2/pr2_mjcf.json");
  return options;
}

}  // namespace rummage::testing
