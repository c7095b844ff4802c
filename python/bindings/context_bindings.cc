// What a policy decides on: the search context, the belief with its per-container estimates, actions and
// decisions, the trial's generator. References handed to a policy are valid during the call only.
#include <pybind11/stl.h>

#include "planners/policy.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

// A vector of unique_ptr looks copyable to type traits: tell pybind11 the belief is not (it is always referenced).
template <>
struct pybind11::detail::is_copy_constructible<rummage::SearchBelief> : std::false_type {};

namespace rummage::python {
namespace {

void CheckContainer(const SearchBelief& belief, int c) {
  if (c < 0 || c >= belief.num_containers()) {
    throw py::index_error("container " + std::to_string(c) + " is outside [0, " +
                          std::to_string(belief.num_containers()) + ")");
  }
}

}  // namespace

void BindContext(py::module_& m) {
  py::class_<Rng>(m, "Rng", "The trial's seeded generator (core/random.h); use it so that a seed fixes a trial.")
      .def(py::init<uint64_t>(), py::arg("seed"))
      .def(
          "below",
          [](Rng& rng, uint64_t n) {
            if (n == 0) throw py::value_error("below(n) needs n >= 1");
            return rng.Below(n);
          },
          py::arg("n"), "A uniform integer in [0, n).")
      .def("uniform", &Rng::Uniform, "A uniform float in [0, 1).");

  py::class_<Action> action(m, "Action", "Look into a container or take an object out.");
  py::enum_<Action::Kind>(action, "Kind").value("LOOK", Action::Kind::kLook).value("REMOVE", Action::Kind::kRemove);
  action.def_static("look", &Action::Look, py::arg("container"))
      .def_static("remove", &Action::Remove, py::arg("object"))
      .def_readonly("kind", &Action::kind)
      .def_readonly("container", &Action::container)
      .def_readonly("object", &Action::object)
      .def("__repr__", [](const Action& a) {
        return a.kind == Action::Kind::kLook ? "Action.look(" + std::to_string(a.container) + ")"
                                             : "Action.remove(" + std::to_string(a.object) + ")";
      });

  py::class_<Decision>(m, "Decision", "What a policy's choose() returns: an action, or giving up.")
      .def_static(
          "act", [](const Action& a, std::vector<double> p) { return Decision::Act(a, std::move(p)); },
          py::arg("action"), py::arg("p_target") = std::vector<double>{})
      .def_static(
          "remove", [](int o, std::vector<double> p) { return Decision::Act(Action::Remove(o), std::move(p)); },
          py::arg("object"), py::arg("p_target") = std::vector<double>{},
          "Take the object out; p_target (optional): the policy's P(target in c) per container, for calibration.")
      .def_static(
          "look", [](int c, std::vector<double> p) { return Decision::Act(Action::Look(c), std::move(p)); },
          py::arg("container"), py::arg("p_target") = std::vector<double>{})
      .def_static(
          "give_up", [](std::string reason, std::vector<double> p) { return Decision::GiveUp(std::move(reason), std::move(p)); },
          py::arg("reason"), py::arg("p_target") = std::vector<double>{})
      .def_property_readonly("gives_up", [](const Decision& d) { return d.status == Decision::Status::kGiveUp; })
      .def_readonly("action", &Decision::action)
      .def_readonly("reason", &Decision::reason)
      .def_readonly("p_target", &Decision::p_target);

  py::class_<Box3>(m, "Box3", "An axis-aligned box in a container's frame (metres): x across, y deep, z up.")
      .def_property_readonly("min", [](const Box3& b) { return std::array<double, 3>{b.min[0], b.min[1], b.min[2]}; })
      .def_property_readonly("max", [](const Box3& b) { return std::array<double, 3>{b.max[0], b.max[1], b.max[2]}; });

  py::class_<SeenObject>(m, "SeenObject")
      .def_readonly("id", &SeenObject::id)
      .def_readonly("type", &SeenObject::type)
      .def_readonly("container", &SeenObject::container)
      .def_readonly("box", &SeenObject::box)
      .def_readonly("removed", &SeenObject::removed);

  py::class_<ContentsEstimate>(m, "ContentsEstimate", "Algorithm 1's estimate of a container's hidden contents.")
      .def_readonly("p_in", &ContentsEstimate::p_in, "per type: P(at least one object of the type is hidden here)")
      .def_readonly("theta_mean", &ContentsEstimate::theta_mean, "per type: posterior mean composition")
      .def_readonly("expected_hidden", &ContentsEstimate::expected_hidden)
      .def_readonly("num_samples", &ContentsEstimate::num_samples);

  py::class_<ContainerBelief>(m, "ContainerBelief")
      .def_property_readonly("counts",
                             [](const ContainerBelief& b) {
                               return std::vector<double>(b.counts().data(), b.counts().data() + b.counts().size());
                             })
      .def(
          "estimate", [](ContainerBelief& b, Rng& rng) { return b.Estimate(rng); }, py::arg("rng"),
          "Algorithm 1 on the current posterior and map (cached until an observation changes them).")
      .def(
          "posterior_mean",
          [](ContainerBelief& b, Rng& rng) {
            const Eigen::VectorXd mean = b.Posterior(rng).Mean();
            return std::vector<double>(mean.data(), mean.data() + mean.size());
          },
          py::arg("rng"), "Posterior mean composition theta per type.");

  py::class_<SearchBelief>(m, "SearchBelief", "What has been seen, and the model's estimates per container.")
      .def_property_readonly("num_containers", &SearchBelief::num_containers)
      .def_property_readonly("seen", [](const SearchBelief& b) { return b.seen(); }, "Every seen object (a copy).")
      .def(
          "find", [](const SearchBelief& b, int id) { return b.Find(id); }, py::arg("object"),
          py::return_value_policy::reference_internal, "The seen object with this id, or None.")
      .def(
          "present_in",
          [](const SearchBelief& b, int c) {
            CheckContainer(b, c);
            std::vector<SeenObject> out;
            for (const SeenObject* s : b.PresentIn(c)) out.push_back(*s);
            return out;
          },
          py::arg("container"))
      .def(
          "container",
          [](SearchBelief& b, int c) -> ContainerBelief& {
            CheckContainer(b, c);
            return b.container(c);
          },
          py::arg("container"), py::return_value_policy::reference_internal);

  py::class_<SearchContext>(m, "SearchContext", "What a decision is made on; valid during the call only.")
      .def_property_readonly("target_type", [](const SearchContext& c) { return c.target_type; })
      .def_property_readonly("num_containers", [](const SearchContext& c) { return c.world.num_containers(); })
      .def_property_readonly(
          "belief", [](SearchContext& c) -> SearchBelief& { return c.belief; }, py::return_value_policy::reference_internal)
      .def_property_readonly(
          "rng", [](SearchContext& c) -> Rng& { return c.rng; }, py::return_value_policy::reference_internal)
      .def_property_readonly("planning_budget_s", [](const SearchContext& c) { return c.planning_budget_s; })
      .def_property_readonly("last_refusal", [](const SearchContext& c) { return std::string(RefusalName(c.last_refusal)); })
      .def_property_readonly("last_error", [](const SearchContext& c) { return c.last_error; })
      .def_property_readonly("refused_objects", [](const SearchContext& c) { return c.refused_objects; })
      .def(
          "removable_objects",
          [](const SearchContext& c, int container) {
            CheckContainer(c.belief, container);
            return c.RemovableObjects(container);
          },
          py::arg("container"), "What may be taken out of the container now, ascending ids.")
      .def(
          "action_cost", [](const SearchContext& c, const Action& a) { return c.world.ActionCost(a); },
          py::arg("action"), "What the world would charge (infinity for what cannot be asked).");
}

}  // namespace rummage::python
