// The object library: one MJCF asset per catalog type, checked against the catalog, and scenes built from it.
#include "env/mujoco/object_library.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "core/json_io.h"
#include "core/random.h"
#include "env/kitchen_domains.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/scene_mjcf.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

using testing::KitchenCatalog;
using testing::KitchenObjects;

TEST(ObjectLibraryTest, EveryCatalogTypeHasAPlausibleAssetOfItsSize) {
  const ObjectLibrary& objects = KitchenObjects();
  ASSERT_EQ(objects.size(), KitchenCatalog().size());
  for (size_t i = 0; i < KitchenCatalog().size(); ++i) {
    const ObjectType& type = KitchenCatalog().type(i);
    const ObjectAsset& asset = objects.asset(static_cast<int>(i));
    EXPECT_NEAR(asset.extent.x(), type.size[0], 1e-3) << type.name;
    EXPECT_NEAR(asset.extent.y(), type.size[1], 1e-3) << type.name;
    EXPECT_NEAR(asset.extent.z(), type.size[2], 1e-3) << type.name;
    EXPECT_GT(asset.mass, 0.05) << type.name;
    EXPECT_LT(asset.mass, 5.0) << type.name;
    EXPECT_GT(asset.inertia.minCoeff(), 0.0) << type.name;
  }
  // Heavier things are heavier: a stack of plates outweighs a cup, a pot a spice jar.
  const auto mass = [&](const char* name) { return objects.asset(testing::KitchenType(name)).mass; };
  EXPECT_GT(mass("plate_stack"), 4 * mass("cup"));
  EXPECT_GT(mass("pot"), 4 * mass("spice_jar"));
}

// Each object of a generated scene is its asset: the asset's mass, and a footprint kClearance narrower than its
// domain box (turned with it), in a row of cupboards and in a ring of four, whose frames turn.
TEST(ObjectLibraryTest, ScenesInstantiateTheAssetsInTheirDomainBoxes) {
  KitchenDomainOptions four;
  four.containers = 4;
  const KitchenDomainGenerator generator(KitchenCatalog(), four, "test");
  int turned = 0;
  for (uint64_t index = 0; index < 8; ++index) {
    const Domain domain = generator.Generate(7, index, testing::KitchenType("cup"));
    SceneOptions options;
    options.layout.arrangement = index % 2 == 0 ? SceneArrangement::kRow : SceneArrangement::kRing;
    const MjModelPtr model = LoadMjcfString(DomainToMjcf(domain, KitchenObjects(), options), "scene");
    MjDataPtr data(mj_makeData(model.get()));
    mj_forward(model.get(), data.get());
    const SceneLayout layout = LayoutScene(domain, options.layout);
    for (size_t i = 0; i < domain.objects.size(); ++i) {
      const DomainObject& o = domain.objects[i];
      const int body = mj_name2id(model.get(), mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
      ASSERT_GE(body, 0);
      EXPECT_NEAR(model->body_mass[body], KitchenObjects().asset(o.type).mass, 1e-9);
      // World-frame bounding box over the body's geoms.
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
      for (int g = 0; g < model->ngeom; ++g) {
        if (model->geom_bodyid[g] != body) continue;
        Eigen::Vector4d quat;
        mju_mat2Quat(quat.data(), data->geom_xmat + 9 * g);
        const Eigen::Vector3d centre(data->geom_xpos + 3 * g),
            extent = GeomHalfExtents(model->geom_type[g], model->geom_size + 3 * g, quat, "scene", "geom");
        lo = lo.cwiseMin(centre - extent);
        hi = hi.cwiseMax(centre + extent);
      }
      const Box3 local = layout.frames[static_cast<size_t>(o.container)].BoxToLocal({{lo.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), hi.z()}});
      for (int a = 0; a < 2; ++a) {
        EXPECT_GE(local.min[a], o.box.min[a] + kClearance / 2 - 2e-4) << "object " << i << " axis " << a;
        EXPECT_LE(local.max[a], o.box.max[a] - kClearance / 2 + 2e-4) << "object " << i << " axis " << a;
      }
      EXPECT_NEAR(local.min[2], 0.0, 1e-9) << "object " << i << " stands on the floor";
      const ObjectType& type = KitchenCatalog().type(static_cast<size_t>(o.type));
      turned += type.size[0] != type.size[1] && std::abs((o.box.max[0] - o.box.min[0]) - type.size[1]) < 1e-9;
    }
  }
  EXPECT_GT(turned, 0) << "no turned box was exercised";
}

// The exact bounding box of a turned primitive against the extremes of many points on its surface.
TEST(ObjectLibraryTest, GeomHalfExtentsAreExactForEveryPose) {
  Rng rng(17);
  const double size[3] = {0.03, 0.05, 0.02};
  for (int type : {mjGEOM_BOX, mjGEOM_CYLINDER, mjGEOM_CAPSULE, mjGEOM_SPHERE, mjGEOM_ELLIPSOID}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Vector4d q(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal());
      q.normalize();
      const Eigen::Matrix3d r = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
      const Eigen::Vector3d half = GeomHalfExtents(type, size, q, "test", "geom");
      // Surface points, parametrised by two angles (and, for boxes, the 8 corners, where a box's extremes are).
      Eigen::Vector3d reach = Eigen::Vector3d::Zero();
      const auto visit = [&](const Eigen::Vector3d& local) { reach = reach.cwiseMax((r * local).cwiseAbs()); };
      if (type == mjGEOM_BOX) {
        for (int c = 0; c < 8; ++c) visit({(c & 1 ? 1 : -1) * size[0], (c & 2 ? 1 : -1) * size[1], (c & 4 ? 1 : -1) * size[2]});
      }
      for (int i = 0; i < 400; ++i) {
        for (int j = 0; j <= 200; ++j) {
          const double a = 2 * M_PI * i / 400, b = M_PI * j / 200 - M_PI / 2;
          switch (type) {
            case mjGEOM_CYLINDER:  // the two rims
              visit({size[0] * std::cos(a), size[0] * std::sin(a), (j % 2 ? 1 : -1) * size[1]});
              break;
            case mjGEOM_CAPSULE:  // the two hemispheres
              visit({size[0] * std::cos(b) * std::cos(a), size[0] * std::cos(b) * std::sin(a),
                     size[0] * std::sin(b) + (b > 0 ? 1 : -1) * size[1]});
              break;
            case mjGEOM_SPHERE:
              visit({size[0] * std::cos(b) * std::cos(a), size[0] * std::cos(b) * std::sin(a), size[0] * std::sin(b)});
              break;
            case mjGEOM_ELLIPSOID:
              visit({size[0] * std::cos(b) * std::cos(a), size[1] * std::cos(b) * std::sin(a), size[2] * std::sin(b)});
              break;
            default: break;
          }
        }
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_LE(reach[k], half[k] + 1e-12) << "type " << type << " trial " << trial << " axis " << k;
        EXPECT_GE(reach[k], half[k] - 2e-4) << "type " << type << " trial " << trial << " axis " << k;
      }
    }
  }
  testing::ExpectInputError([&] { GeomHalfExtents(mjGEOM_MESH, size, Eigen::Vector4d(1, 0, 0, 0), "a.xml", "geom 2"); },
                            {"a.xml", "geom 2", "only box"});
}

// A turned asset (a capsule lying along x, written with fromto) gets its exact bounding box.
TEST(ObjectLibraryTest, TurnedGeomsGetTheirExactBoundingBox) {
  const std::string file = testing::WriteTempFile("lying.xml", R"(<mujoco><worldbody><body><freejoint/>
      <geom type="capsule" fromto="-0.025 0 0 0.025 0 0" size="0.015" mass="0.25"/>
      <geom type="box" size="0.04 0.015 0.02" pos="0 0 0.03" mass="0.05"/>
      </body></worldbody></mujoco>)");
  ObjectType type;
  type.name = "lying";
  type.shape = Shape::kBox;
  type.size = {0.08, 0.03, 0.065};  // x: capsule tip to tip and the box; z: -0.015 .. 0.05, so off centre
  testing::ExpectInputError([&] { LoadObjectAsset(file, type); }, {file, "centred"});
  const std::string centred = testing::WriteTempFile("lying-centred.xml", R"(<mujoco><worldbody><body><freejoint/>
      <geom type="capsule" fromto="-0.025 0 -0.0175 0.025 0 -0.0175" size="0.015" mass="0.25"/>
      <geom type="box" size="0.04 0.015 0.02" pos="0 0 0.0125" mass="0.05"/>
      </body></worldbody></mujoco>)");
  const ObjectAsset asset = LoadObjectAsset(centred, type);
  EXPECT_NEAR(asset.extent.x(), 0.08, 1e-9);
  EXPECT_NEAR(asset.extent.y(), 0.03, 1e-9);
  EXPECT_NEAR(asset.extent.z(), 0.065, 1e-9);
}

struct BadAsset {
  const char* name;
  const char* mjcf;
  const char* field;
  const char* problem;
  friend void PrintTo(const BadAsset& b, std::ostream* os) { *os << b.name; }
};

class BadAssetTest : public ::testing::TestWithParam<BadAsset> {};

// Each asset stands for the catalog's cup (8 cm across, 10 cm tall).
TEST_P(BadAssetTest, NamesFileAndField) {
  const std::string file = testing::WriteTempFile(std::string(GetParam().name) + ".xml", GetParam().mjcf);
  testing::ExpectInputError([&] { LoadObjectAsset(file, KitchenCatalog().type(testing::KitchenType("cup"))); },
                            {file, GetParam().field, GetParam().problem});
}

#define CUP_BODY(joint, geoms) \
  "<mujoco><worldbody><body name='cup'>" joint geoms "</body></worldbody></mujoco>"
#define GOOD_GEOM "<geom type='cylinder' size='0.04 0.05' mass='0.3'/>"

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadAssetTest,
    ::testing::Values(
        BadAsset{"NotMjcf", "<mujoco><worldbody><geom type='blob'/></worldbody></mujoco>", "mjcf", "MuJoCo cannot compile"},
        BadAsset{"Malformed", "<mujoco><worldbody>", "mjcf", "not well-formed XML"},
        BadAsset{"MismatchedTag", "<mujoco><worldbody></body></mujoco>", "mjcf", "not well-formed XML"},
        BadAsset{"TwoBodies",
                 "<mujoco><worldbody><body><freejoint/>" GOOD_GEOM "</body><body><freejoint/>" GOOD_GEOM
                 "</body></worldbody></mujoco>",
                 "worldbody", "exactly one body, found 2"},
        BadAsset{"NoFreeJoint", CUP_BODY("", GOOD_GEOM), "body", "<freejoint/>"},
        BadAsset{"HingeJoint", CUP_BODY("<joint type='hinge'/>", GOOD_GEOM), "body", "<freejoint/>"},
        BadAsset{"WrongSize", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.05 0.05' mass='0.3'/>"), "geom",
                 "differs from catalog type 'cup'"},
        BadAsset{"OffCentre", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' pos='0 0 0.0005' mass='0.3'/>"),
                 "geom", "centred on the body origin"},
        BadAsset{"VisualOnly", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='0.3' contype='0'/>"),
                 "geom 0", "visual-only"},
        BadAsset{"Unsupported",
                 "<mujoco><asset><mesh name='m' vertex='0 0 0  0.08 0 0  0 0.08 0  0 0 0.1'/></asset><worldbody>"
                 "<body><freejoint/><geom type='mesh' mesh='m' mass='0.3'/></body></worldbody></mujoco>",
                 "geom 0", "only box, cylinder"},
        BadAsset{"TooHeavy", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='40'/>"), "mass",
                 "implausible"},
        BadAsset{"NanMass", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='nan'/>"), "mass",
                 "non-finite number (nan)"},
        BadAsset{"ZeroQuat", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='0.3' quat='0 0 0 0'/>"),
                 "quat", "zero quaternion"},
        BadAsset{"TooSlippery",
                 CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='0.3' friction='0.01'/>"),
                 "geom 0.friction", "implausible"},
        BadAsset{"WorldGeom",
                 "<mujoco><worldbody><geom type='box' size='1 1 1'/><body><freejoint/>" GOOD_GEOM
                 "</body></worldbody></mujoco>",
                 "geom 0", "must belong to the body"}),
    [](const auto& test) { return std::string(test.param.name); });

// Regression: the attributes were scanned with std::regex, whose executor recursed once per character, and a 5 MB
// comment overflowed the stack. A long comment is harmless now; nesting past the limit is refused before any parser.
TEST(ObjectLibraryTest, LongCommentsLoadAndDeepNestingIsRefused) {
  const std::string cup = KitchenCatalog().type(testing::KitchenType("cup")).mjcf;
  std::string text = ReadTextFile(cup);
  text.insert(text.find("<mujoco"), "<!-- " + std::string(size_t{5} << 20, 'x') + " -->\n");
  const std::string commented = testing::WriteTempFile("long-comment.xml", text);
  const ObjectAsset asset = LoadObjectAsset(commented, KitchenCatalog().type(testing::KitchenType("cup")));
  EXPECT_EQ(asset.geoms.size(), LoadObjectAsset(cup, KitchenCatalog().type(testing::KitchenType("cup"))).geoms.size());

  std::string deep = "<mujoco>";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  const std::string nested = testing::WriteTempFile("deep.xml", deep);
  testing::ExpectInputError([&] { LoadObjectAsset(nested, KitchenCatalog().type(testing::KitchenType("cup"))); },
                            {nested, "mjcf", "nested deeper than 64 levels"});
  // Comments, quoted '>' and self-closing tags do not count as levels.
  std::string shallow = "<mujoco><!-- <a><a><a> -->";
  for (int i = 0; i < 1000; ++i) shallow += "<geom name='x>y'/>";
  shallow += "</mujoco>";
  const std::string flat = testing::WriteTempFile("flat.xml", shallow);
  testing::ExpectInputError([&] { LoadObjectAsset(flat, KitchenCatalog().type(testing::KitchenType("cup"))); },
                            {flat, "MuJoCo cannot compile"});
}

TEST(ObjectLibraryTest, MissingAssetsNameTheCatalogField) {
  testing::ExpectInputError([] { LoadObjectAsset("/nonexistent/cup.xml", KitchenCatalog().type(0)); },
                            {"/nonexistent/cup.xml", "cannot open"});
  const Catalog missing = Catalog::FromJson(
      nlohmann::json::parse(R"({"types": [{"name": "cup", "shape": "cylinder", "size": [0.08, 0.08, 0.1],
                                           "color": [0, 1, 0], "mjcf": "/nonexistent/cup.xml"}]})"),
      "inline.json");
  testing::ExpectInputError([&] { ObjectLibrary::Load(missing, "inline.json"); },
                            {"inline.json", "types[0].mjcf", "no such file /nonexistent/cup.xml"});
  const Catalog no_assets = Catalog::FromJson(
      nlohmann::json::parse(R"({"types": [{"name": "cup", "shape": "cylinder", "size": [0.08, 0.08, 0.1],
                                           "color": [0, 1, 0]}]})"),
      "inline.json");
  testing::ExpectInputError([&] { ObjectLibrary::Load(no_assets, "inline.json"); },
                            {"inline.json", "types[0].mjcf", "no MJCF asset"});
}

TEST(ObjectLibraryTest, CatalogResolvesAssetPathsAgainstItsFolder) {
  const std::string path = testing::WriteTempFile("catalog.json", R"({"types": [{"name": "cup", "shape": "cylinder",
      "size": [0.08, 0.08, 0.1], "color": [0, 1, 0], "mjcf": "assets/cup.xml"}]})");
  const Catalog catalog = Catalog::Load(path);
  EXPECT_EQ(catalog.type(0).mjcf, (std::filesystem::path(path).parent_path() / "assets/cup.xml").string());
  // The JSON keeps the path as written, so it does not depend on where the catalog was read from, and a copy of
  // it in another folder resolves against that folder.
  EXPECT_EQ(catalog.ToJson()["types"][0]["mjcf"], "assets/cup.xml");
  EXPECT_EQ(Catalog::FromJson(catalog.ToJson(), "/elsewhere/catalog.json").type(0).mjcf, "/elsewhere/assets/cup.xml");
}

}  // namespace
}  // namespace rummage
