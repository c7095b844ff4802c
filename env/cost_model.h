// What a removal costs, the same in every world so that cost-aware policies mean the same thing everywhere:
// "unit" = 1 per item moved (the paper's measure); "volume" = 0.5 + 50 * volume in m^3 (a pot costs about twice a
// cup).
#pragma once

#include <string>

#include "core/box.h"
#include "core/enum_names.h"

namespace rummage {

enum class CostModel { kUnit, kVolume };
constexpr EnumName<CostModel> kCostModelNames[] = {{CostModel::kUnit, "unit"}, {CostModel::kVolume, "volume"}};

double RemovalCost(CostModel model, const Box3& box);
// "unit" / "volume"; false for anything else.
bool ParseCostModel(const std::string& name, CostModel* model);
const char* CostModelName(CostModel model);

}  // namespace rummage
