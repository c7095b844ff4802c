#include "env/cost_model.h"

namespace rummage {

double RemovalCost(CostModel model, const Box3& box) {
  return model == CostModel::kUnit ? 1.0 : 0.5 + 50.0 * box.Volume();
}

bool ParseCostModel(const std::string& name, CostModel* model) {
  if (name == "unit") {
    *model = CostModel::kUnit;
  } else if (name == "volume") {
    *model = CostModel::kVolume;
  } else {
    return false;
  }
  return true;
}

const char* CostModelName(CostModel model) { return model == CostModel::kUnit ? "unit" : "volume"; }

}  // namespace rummage
