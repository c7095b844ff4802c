// The object library: one MJCF asset per catalog type, checked against the catalog, and scenes built from it.
#include "env/mujoco/object_library.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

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
// domain box (turned with it).
TEST(ObjectLibraryTest, ScenesInstantiateTheAssetsInTheirDomainBoxes) {
  const KitchenDomainGenerator generator(KitchenCatalog(), KitchenDomainOptions{}, "test");
  int turned = 0;
  for (uint64_t index = 0; index < 4; ++index) {
    const Domain domain = generator.Generate(7, index, testing::KitchenType("cup"));
    const MjModelPtr model = LoadMjcfString(DomainToMjcf(domain, KitchenObjects()), "scene");
    MjDataPtr data(mj_makeData(model.get()));
    mj_forward(model.get(), data.get());
    const SceneLayout layout = LayoutScene(domain);
    for (size_t i = 0; i < domain.objects.size(); ++i) {
      const DomainObject& o = domain.objects[i];
      const int body = mj_name2id(model.get(), mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
      ASSERT_GE(body, 0);
      EXPECT_NEAR(model->body_mass[body], KitchenObjects().asset(o.type).mass, 1e-9);
      // World-frame bounding box over the body's geoms.
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
      for (int g = 0; g < model->ngeom; ++g) {
        if (model->geom_bodyid[g] != body) continue;
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(data->geom_xmat + 9 * g);
        const double* s = model->geom_size + 3 * g;
        const Eigen::Vector3d half = model->geom_type[g] == mjGEOM_CYLINDER ? Eigen::Vector3d(s[0], s[0], s[1])
                                                                           : Eigen::Vector3d(s[0], s[1], s[2]);
        const Eigen::Vector3d centre(data->geom_xpos + 3 * g), extent = r.cwiseAbs() * half;
        lo = lo.cwiseMin(centre - extent);
        hi = hi.cwiseMax(centre + extent);
      }
      const Eigen::Vector3d& origin = layout.container_origins[static_cast<size_t>(o.container)];
      for (int a = 0; a < 2; ++a) {
        EXPECT_GE(lo[a] - origin[a], o.box.min[a] + kClearance / 2 - 2e-4) << "object " << i << " axis " << a;
        EXPECT_LE(hi[a] - origin[a], o.box.max[a] - kClearance / 2 + 2e-4) << "object " << i << " axis " << a;
      }
      EXPECT_NEAR(lo.z() - origin.z(), 0.0, 1e-9) << "object " << i << " stands on the floor";
      const ObjectType& type = KitchenCatalog().type(static_cast<size_t>(o.type));
      turned += type.size[0] != type.size[1] && std::abs((o.box.max[0] - o.box.min[0]) - type.size[1]) < 1e-9;
    }
  }
  EXPECT_GT(turned, 0) << "no turned box was exercised";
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
        BadAsset{"Malformed", "<mujoco><worldbody>", "mjcf", "MuJoCo cannot compile"},
        BadAsset{"TwoBodies",
                 "<mujoco><worldbody><body><freejoint/>" GOOD_GEOM "</body><body><freejoint/>" GOOD_GEOM
                 "</body></worldbody></mujoco>",
                 "worldbody", "exactly one body, found 2"},
        BadAsset{"NoFreeJoint", CUP_BODY("", GOOD_GEOM), "body", "<freejoint/>"},
        BadAsset{"HingeJoint", CUP_BODY("<joint type='hinge'/>", GOOD_GEOM), "body", "<freejoint/>"},
        BadAsset{"WrongSize", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.05 0.05' mass='0.3'/>"), "geom",
                 "differs from catalog type 'cup'"},
        BadAsset{"OffCentre", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' pos='0 0 0.02' mass='0.3'/>"),
                 "geom", "centred on the body origin"},
        BadAsset{"Unsupported",
                 "<mujoco><asset><mesh name='m' vertex='0 0 0  0.08 0 0  0 0.08 0  0 0 0.1'/></asset><worldbody>"
                 "<body><freejoint/><geom type='mesh' mesh='m' mass='0.3'/></body></worldbody></mujoco>",
                 "geom 0", "only box, cylinder"},
        BadAsset{"TooHeavy", CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='40'/>"), "mass",
                 "implausible"},
        BadAsset{"TooSlippery",
                 CUP_BODY("<freejoint/>", "<geom type='cylinder' size='0.04 0.05' mass='0.3' friction='0.01'/>"),
                 "geom 0.friction", "implausible"},
        BadAsset{"WorldGeom",
                 "<mujoco><worldbody><geom type='box' size='1 1 1'/><body><freejoint/>" GOOD_GEOM
                 "</body></worldbody></mujoco>",
                 "geom 0", "must belong to the body"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ObjectLibraryTest, MissingAssetsNameTheCatalogField) {
  testing::ExpectInputError([] { LoadObjectAsset("/nonexistent/cup.xml", KitchenCatalog().type(0)); },
                            {"/nonexistent/cup.xml", "cannot open"});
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
  EXPECT_EQ(Catalog::FromJson(catalog.ToJson(), "<again>").type(0).mjcf, catalog.type(0).mjcf);
}

}  // namespace
}  // namespace rummage
