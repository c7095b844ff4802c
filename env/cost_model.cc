#include "env/cost_model.h"

namespace rummage {

double RemovalCost(CostModel model, const Box3& box) {
  return model == CostModel::kUnit ? 1.0 : 0.5 + 50.0 * box.Volume();
}

bool ParseCostModel(const std::string& name, CostModel* model) { return ParseIn(kCostModelNames, name, model); }

const char* CostModelName(CostModel model) { return NameIn(kCostModelNames, model); }

}  // namespace rummage
