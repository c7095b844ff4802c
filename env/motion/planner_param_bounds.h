// The values each OMPL planner parameter may take, enforced by Rummage: OMPL's ParamSet stores any number it can
// parse (a negative range, a goal bias of 7), and a planner given one plans badly or not at all. Each parameter the
// offered planners declare (OMPL 1.5) has its bounds here, by name; a name OMPL declares but this table lacks is
// refused rather than passed through, and a test checks that every declared parameter is covered.
#pragma once

#include <optional>
#include <string>

namespace rummage {

// Why `value` is no acceptable value of the parameter `name`, or none. On none, *ompl_text (if given) is the value
// as OMPL's parser takes it: integral reals such as "300.0" become "300", and booleans "0" or "1".
std::optional<std::string> PlannerParamValueProblem(const std::string& name, const std::string& value,
                                                    std::string* ompl_text = nullptr);
// Whether the table has bounds for `name`.
bool HasPlannerParamBounds(const std::string& name);
// The bounds of `name` as a reader would write them, e.g. "a number in (0, 10000]" or "true or false".
std::string PlannerParamBoundsText(const std::string& name);

}  // namespace rummage
