// What a policy decides on: the search context, the belief with its per-container estimates, actions and
// decisions, the trial's generator. Python holds them as handles (handles.h): a stale one raises RuntimeError.
#include <pybind11/stl.h>

#include "planners/policy.h"
#include "python/bindings/bindings.h"
#include "python/bindings/handles.h"

namespace py = pybind11;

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
  py::class_<RngHandle>(m, "Rng", "The trial's seeded generator (core/random.h); use it so that a seed fixes a trial.")
      .def(py::init([](uint64_t seed) { return RngHandle{std::make_shared<Rng>(seed), {}}; }), py::arg("seed"))
      .def(
          "below",
          [](const RngHandle& rng, uint64_t n) {
            if (n == 0) throw py::value_error("below(n) needs n >= 1");
            return rng.get().Below(n);
          },
          py::arg("n"), "A uniform integer in [0, n).")
      .def("uniform", [](const RngHandle& rng) { return rng.get().Uniform(); }, "A uniform float in [0, 1).");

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

  // p_the_one (optional): the policy's own P(the one target is in c); left out, the runner derives it from p_target.
  const auto with_the_one = [](Decision d, std::vector<double> the_one) {
    d.p_the_one = std::move(the_one);
    return d;
  };
  py::class_<Decision>(m, "Decision", "What a policy's choose() returns: an action, or giving up.")
      .def_static(
          "act",
          [=](const Action& a, std::vector<double> p, std::vector<double> one) {
            return with_the_one(Decision::Act(a, std::move(p)), std::move(one));
          },
          py::arg("action"), py::arg("p_target") = std::vector<double>{}, py::arg("p_the_one") = std::vector<double>{})
      .def_static(
          "remove",
          [=](int o, std::vector<double> p, std::vector<double> one) {
            return with_the_one(Decision::Act(Action::Remove(o), std::move(p)), std::move(one));
          },
          py::arg("object"), py::arg("p_target") = std::vector<double>{}, py::arg("p_the_one") = std::vector<double>{},
          "Take the object out; p_target (optional): the policy's P(target in c) per container, for calibration; "
          "p_the_one (optional): its P(the one target is in c), derived from p_target when left out.")
      .def_static(
          "look",
          [=](int c, std::vector<double> p, std::vector<double> one) {
            return with_the_one(Decision::Act(Action::Look(c), std::move(p)), std::move(one));
          },
          py::arg("container"), py::arg("p_target") = std::vector<double>{}, py::arg("p_the_one") = std::vector<double>{})
      .def_static(
          "give_up",
          [=](std::string reason, std::vector<double> p, std::vector<double> one) {
            return with_the_one(Decision::GiveUp(std::move(reason), std::move(p)), std::move(one));
          },
          py::arg("reason"), py::arg("p_target") = std::vector<double>{}, py::arg("p_the_one") = std::vector<double>{})
      .def_property_readonly("gives_up", [](const Decision& d) { return d.status == Decision::Status::kGiveUp; })
      .def_readonly("action", &Decision::action)
      .def_readonly("reason", &Decision::reason)
      .def_readonly("p_target", &Decision::p_target)
      .def_readonly("p_the_one", &Decision::p_the_one);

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

  py::class_<ContainerBeliefHandle>(m, "ContainerBelief")
      .def_property_readonly("counts",
                             [](const ContainerBeliefHandle& h) {
                               const Eigen::VectorXd& counts = h.get().counts();
                               return std::vector<double>(counts.data(), counts.data() + counts.size());
                             })
      .def(
          "estimate", [](const ContainerBeliefHandle& h, const RngHandle& rng) { return h.get().Estimate(rng.get()); },
          py::arg("rng"), "Algorithm 1 on the current posterior and map (cached until an observation changes them).")
      .def(
          "posterior_mean",
          [](const ContainerBeliefHandle& h, const RngHandle& rng) {
            const Eigen::VectorXd mean = h.get().Posterior(rng.get()).Mean();
            return std::vector<double>(mean.data(), mean.data() + mean.size());
          },
          py::arg("rng"), "Posterior mean composition theta per type.");

  py::class_<BeliefHandle>(m, "SearchBelief", "What has been seen, and the model's estimates per container.")
      .def_property_readonly("num_containers", [](const BeliefHandle& h) { return h.get().num_containers(); })
      .def_property_readonly("seen", [](const BeliefHandle& h) { return h.get().seen(); }, "Every seen object (a copy).")
      .def(
          "find",
          [](const BeliefHandle& h, int id) -> std::optional<SeenObject> {
            const SeenObject* seen = h.get().Find(id);
            if (seen == nullptr) return std::nullopt;
            return *seen;
          },
          py::arg("object"), "The seen object with this id (a copy), or None.")
      .def(
          "present_in",
          [](const BeliefHandle& h, int c) {
            CheckContainer(h.get(), c);
            std::vector<SeenObject> out;
            for (const SeenObject* s : h.get().PresentIn(c)) out.push_back(*s);
            return out;
          },
          py::arg("container"))
      .def(
          "container",
          [](const BeliefHandle& h, int c) {
            CheckContainer(h.get(), c);
            return ContainerBeliefHandle{&h.get().container(c), h.token};
          },
          py::arg("container"));

  py::class_<ContextHandle>(m, "SearchContext", "What a decision is made on; valid during the call (or episode) only.")
      .def_property_readonly("target_type", [](const ContextHandle& h) { return h.get().target_type; })
      .def_property_readonly("num_containers", [](const ContextHandle& h) { return h.get().world.num_containers(); })
      .def_property_readonly("belief", [](const ContextHandle& h) { return BeliefHandle{&h.get().belief, h.token}; })
      .def_property_readonly("rng", [](const ContextHandle& h) { return RngHandle{nullptr, {&h.get().rng, h.token}}; })
      .def_property_readonly("planning_budget_s", [](const ContextHandle& h) { return h.get().planning_budget_s; })
      .def_property_readonly("last_refusal",
                             [](const ContextHandle& h) { return std::string(RefusalName(h.get().last_refusal)); })
      .def_property_readonly("last_error", [](const ContextHandle& h) { return h.get().last_error; })
      .def_property_readonly("refused_objects", [](const ContextHandle& h) { return h.get().refused_objects; })
      .def(
          "removable_objects",
          [](const ContextHandle& h, int container) {
            CheckContainer(h.get().belief, container);
            return h.get().RemovableObjects(container);
          },
          py::arg("container"), "What may be taken out of the container now, ascending ids.")
      .def(
          "action_cost", [](const ContextHandle& h, const Action& a) { return h.get().world.ActionCost(a); },
          py::arg("action"), "What the world would charge (infinity for what cannot be asked).");
}

}  // namespace rummage::python
