// JSON input: every refusal names the file and the field path, and numbers are checked for what they must be.
#include "core/json_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include "core/error.h"

namespace rummage {
namespace {

// The InputError fn throws, as "source: field: problem".
std::string Refusal(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

const nlohmann::json kDoc = nlohmann::json::parse(R"({
  "name": "kitchen", "ok": true, "size": [0.8, 0.4, 0.3], "count": 3, "big": 5000000000, "negative": -2,
  "zero": 0, "half": 0.5, "types": [{"name": "cup"}, {"name": "pot", "volume": "large"}], "seed": 18446744073709551615
})");

TEST(JsonFieldTest, AccessorsReadWhatIsThere) {
  const JsonField root(kDoc, "suite.json");
  EXPECT_EQ(root["name"].AsString(), "kitchen");
  EXPECT_TRUE(root["ok"].AsBool());
  EXPECT_EQ(root["size"].AsFiniteDoubles(3), (std::vector<double>{0.8, 0.4, 0.3}));
  EXPECT_EQ(root["count"].AsNonNegativeInt32(), 3);
  EXPECT_EQ(root["big"].AsNonNegativeInt(), 5000000000);
  EXPECT_EQ(root["seed"].AsUint64(), std::numeric_limits<uint64_t>::max());
  EXPECT_DOUBLE_EQ(root["half"].AsPositiveDouble(), 0.5);
  EXPECT_EQ(root["types"].Size(), 2u);
  EXPECT_EQ(root["types"][1]["name"].AsString(), "pot");
  EXPECT_EQ(root["types"][1]["name"].path(), "types[1].name");
  EXPECT_TRUE(root.Has("zero"));
  EXPECT_FALSE(root.Has("absent"));
}

TEST(JsonFieldTest, EveryRefusalNamesTheFileAndTheFieldPath) {
  const JsonField root(kDoc, "suite.json");
  EXPECT_EQ(Refusal([&] { root["absent"]; }), "suite.json: absent: missing field");
  EXPECT_EQ(Refusal([&] { root["types"][5]; }), "suite.json: types[5]: index out of range");
  EXPECT_EQ(Refusal([&] { root["types"][1]["volume"].AsFiniteDouble(); }),
            "suite.json: types[1].volume: expected a number, got string");
  EXPECT_EQ(Refusal([&] { root["negative"].AsNonNegativeInt(); }),
            "suite.json: negative: expected a non-negative integer, got -2");
  EXPECT_EQ(Refusal([&] { root["big"].AsNonNegativeInt32(); }), "suite.json: big: integer too large: 5000000000");
  EXPECT_EQ(Refusal([&] { root["zero"].AsPositiveDouble(); }), "suite.json: zero: expected a positive number, got 0");
  EXPECT_EQ(Refusal([&] { root["half"].AsNonNegativeInt(); }),
            "suite.json: half: expected a non-negative integer, got 0.5");
  EXPECT_EQ(Refusal([&] { root["size"].AsFiniteDoubles(2); }), "suite.json: size: expected 2 numbers, got 3");
  EXPECT_EQ(Refusal([&] { root["name"].ExpectArray(); }), "suite.json: name: expected an array, got string");
  EXPECT_EQ(Refusal([&] { root["ok"].AsString(); }), "suite.json: ok: expected a string, got boolean");
  EXPECT_EQ(Refusal([&] { root["name"].AsBool(); }), "suite.json: name: expected true or false, got \"kitchen\"");
  EXPECT_EQ(Refusal([&] { root["types"][0].ExpectOnlyKeys({"type"}); }),
            "suite.json: types[0]: unknown field 'name'");
  EXPECT_EQ(Refusal([&] { root["count"].Size(); }), "suite.json: count: expected an array or an object");
}

TEST(JsonFieldTest, NonFiniteNumbersAreRefused) {
  const nlohmann::json doc = {{"inf", std::numeric_limits<double>::infinity()}, {"list", {1.0, NAN}}};
  const JsonField root(doc, "prior.json");
  EXPECT_EQ(Refusal([&] { root["inf"].AsFiniteDouble(); }), "prior.json: inf: expected a finite number");
  EXPECT_NE(Refusal([&] { root["list"].AsFiniteDoubles(0); }).find("prior.json: list[1]"), std::string::npos);
}

std::string WriteScratch(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("rummage-json-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(JsonFileTest, MissingMalformedAndTooDeepFilesAreOneLineErrorsNamingTheFile) {
  const std::string missing = WriteScratch("gone.json", "") + ".absent";
  EXPECT_NE(Refusal([&] { ReadJsonFile(missing); }).find(missing + ": cannot open"), std::string::npos);
  const std::string malformed = WriteScratch("bad.json", "{\"a\": [1, 2,\n}");
  const std::string said = Refusal([&] { ReadJsonFile(malformed); });
  EXPECT_EQ(said.rfind(malformed + ": malformed JSON (parse error", 0), 0u) << said;
  EXPECT_EQ(said.find('\n'), std::string::npos) << "one line";
  const std::string deep = WriteScratch("deep.json", std::string(kMaxJsonDepth + 1, '[') +
                                                         std::string(kMaxJsonDepth + 1, ']'));
  EXPECT_NE(Refusal([&] { ReadJsonFile(deep); }).find(deep + ": "), std::string::npos);
  const std::string shallow = WriteScratch("shallow.json", std::string(kMaxJsonDepth - 1, '[') +
                                                               std::string(kMaxJsonDepth - 1, ']'));
  EXPECT_NO_THROW(ReadJsonFile(shallow));
  EXPECT_EQ(ParseJsonText("{\"a\": 1}", "flag")["a"], 1);
  EXPECT_EQ(Refusal([&] { ParseJsonText("nope", "--params"); }).rfind("--params: malformed JSON", 0), 0u);
}

}  // namespace
}  // namespace rummage
