// The plugin ABI number cannot drift from what plugins see: the installed plugin API headers (cmake/install.cmake),
// comments and spacing left out, hash to the value planners/plugin_abi.txt records for RUMMAGE_PLUGIN_ABI_VERSION.
// A field added to StepInfo, a virtual added to Policy or an enum value moved changes the hash, and this test fails
// until the version is bumped and the new hash recorded together.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "planners/plugin.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

// The header's declarations alone: comments dropped and every run of white space made one space, so rewording a
// comment or re-wrapping a line does not count as an ABI change.
std::string Declarations(const std::string& text) {
  std::string out;
  bool space = false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i + 2);
      if (i == std::string::npos) break;
      ++i;
      space = true;
      continue;
    }
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

uint64_t Fnv1a(const std::string& text, uint64_t hash = 14695981039346656037ULL) {
  for (const unsigned char c : text) hash = (hash ^ c) * 1099511628211ULL;
  return hash;
}

std::string ApiHash() {
  std::vector<std::string> headers;
  std::stringstream list(RUMMAGE_PLUGIN_API_HEADERS);
  for (std::string header; std::getline(list, header, ',');) headers.push_back(header);
  uint64_t hash = Fnv1a("");
  for (const std::string& header : headers) {
    std::ifstream in(testing::SourcePath(header));
    EXPECT_TRUE(in.good()) << header;
    std::stringstream text;
    text << in.rdbuf();
    hash = Fnv1a(header + "\n" + Declarations(text.str()) + "\n", hash);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

struct Recorded {
  int version;
  std::string hash;
};

std::vector<Recorded> RecordedVersions() {
  std::ifstream in(testing::SourcePath("planners/plugin_abi.txt"));
  EXPECT_TRUE(in.good()) << "planners/plugin_abi.txt";
  std::vector<Recorded> recorded;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Recorded r{};
    EXPECT_TRUE(static_cast<bool>(fields >> r.version >> r.hash)) << "planners/plugin_abi.txt: " << line;
    recorded.push_back(r);
  }
  return recorded;
}

TEST(PluginAbiTest, TheVersionIsRecordedWithTheHeadersItStandsFor) {
  const std::vector<Recorded> recorded = RecordedVersions();
  ASSERT_FALSE(recorded.empty());
  std::set<std::string> hashes;
  for (size_t i = 0; i < recorded.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(recorded[i].version, recorded[i - 1].version) << "versions must only go up";
    }
    EXPECT_TRUE(hashes.insert(recorded[i].hash).second) << "ABI " << recorded[i].version << " reuses a hash";
  }
  const std::string hash = ApiHash();
  const Recorded& last = recorded.back();
  EXPECT_EQ(last.version, RUMMAGE_PLUGIN_ABI_VERSION)
      << "planners/plugin.h says ABI " << RUMMAGE_PLUGIN_ABI_VERSION << ", planners/plugin_abi.txt last records "
      << last.version;
  EXPECT_EQ(last.hash, hash) << "the plugin API headers changed since ABI " << last.version
                             << " was recorded: bump RUMMAGE_PLUGIN_ABI_VERSION in planners/plugin.h and append '"
                             << RUMMAGE_PLUGIN_ABI_VERSION + (last.version == RUMMAGE_PLUGIN_ABI_VERSION ? 1 : 0)
                             << " " << hash << "' to planners/plugin_abi.txt";
}

TEST(PluginAbiTest, CommentsAndSpacingAreNotDeclarations) {
  EXPECT_EQ(Declarations("struct A {  // why\n  int x;   /* a\nb */ int y;\n};\n"), "struct A { int x; int y; };");
  EXPECT_NE(Declarations("struct A { int x; };"), Declarations("struct A { int x; int y; };"));
}

}  // namespace
}  // namespace rummage
