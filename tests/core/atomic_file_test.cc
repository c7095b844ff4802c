// Result files are written whole or not at all: a refused write leaves no temporary file and the old contents.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"

namespace rummage {
namespace {

std::filesystem::path Scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("rummage-atomic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string Contents(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFileTest, WritesAndReplacesWholeFilesAndLeavesNoTemporary) {
  const std::filesystem::path path = Scratch("summary.json");
  WriteFileAtomically(path.string(), "first\n");
  EXPECT_EQ(Contents(path), "first\n");
  const std::string big(1 << 20, 'x');
  WriteFileAtomically(path.string(), big);
  EXPECT_EQ(Contents(path), big);
  WriteFileAtomically(path.string(), "");
  EXPECT_EQ(Contents(path), "");
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST(AtomicFileTest, AMissingFolderIsAnInputErrorNamingThePath) {
  const std::string path = Scratch("no-such-folder").string() + "/report.md";
  try {
    WriteFileAtomically(path, "text");
    FAIL() << "wrote into a missing folder";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find("cannot write file"), std::string::npos) << e.what();
  }
}

TEST(AtomicFileTest, ARefusedRenameKeepsWhatWasThere) {
  // A folder where the file should be: the rename fails, the folder stays, no temporary is left beside it.
  const std::filesystem::path path = Scratch("taken");
  std::filesystem::create_directories(path / "inside");
  EXPECT_THROW(WriteFileAtomically(path.string(), "text"), InputError);
  EXPECT_TRUE(std::filesystem::is_directory(path / "inside"));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find("taken.tmp."), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace rummage
