// The environment: TrialEnv (benchmark/runner/trial_env.h) with numpy observations and Gymnasium's return
// conventions. rummage/env.py adds the space descriptions; everything else is here or in C++.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "benchmark/runner/trial_env.h"
#include "benchmark/video/trial_videos.h"
#include "env/mujoco/mujoco_world.h"
#include "python/bindings/bindings.h"
#include "python/bindings/handles.h"
#include "python/bindings/suites.h"

namespace py = pybind11;

namespace rummage::python {
namespace {

template <typename T>
std::vector<py::ssize_t> Shape(bool batched, size_t n, std::vector<py::ssize_t> shape) {
  if (batched) shape.insert(shape.begin(), static_cast<py::ssize_t>(n));
  return shape;
}

template <typename T, typename U>
py::array_t<T> Stack(const std::vector<const EnvObservation*>& obs, std::vector<U> EnvObservation::*field,
                     std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  T* data = out.mutable_data();
  for (const EnvObservation* o : obs) {
    for (const U& v : o->*field) *data++ = static_cast<T>(v);
  }
  return out;
}

}  // namespace

py::dict ObservationArrays(const TrialEnv& env, const std::vector<const EnvObservation*>& obs, bool batched) {
  const py::ssize_t c = env.num_containers(), m = env.max_objects();
  const std::array<int, 3> g = env.grid_shape();
  const size_t n = obs.size();
  py::dict d;
  d["p_target"] = Stack<double>(obs, &EnvObservation::p_target, Shape<double>(batched, n, {c}));
  d["object_seen"] = Stack<bool>(obs, &EnvObservation::object_seen, Shape<bool>(batched, n, {m}));
  d["object_removed"] = Stack<bool>(obs, &EnvObservation::object_removed, Shape<bool>(batched, n, {m}));
  d["object_type"] = Stack<int32_t>(obs, &EnvObservation::object_type, Shape<int32_t>(batched, n, {m}));
  d["object_container"] = Stack<int32_t>(obs, &EnvObservation::object_container, Shape<int32_t>(batched, n, {m}));
  d["object_box"] = Stack<double>(obs, &EnvObservation::object_box, Shape<double>(batched, n, {m, 6}));
  d["unobserved"] = Stack<bool>(obs, &EnvObservation::unobserved, Shape<bool>(batched, n, {c, g[0], g[1], g[2]}));
  return d;
}

py::array_t<bool> MaskArray(const std::vector<uint8_t>& mask) {
  py::array_t<bool> out(static_cast<py::ssize_t>(mask.size()));
  bool* data = out.mutable_data();
  for (size_t i = 0; i < mask.size(); ++i) data[i] = mask[i] != 0;
  return out;
}

py::dict InfoDict(TrialEnv& env, const EnvStepResult* step) {
  py::dict d;
  const EvalTrial& trial = env.trial();
  const EpisodeResult& result = env.result();
  d["action_mask"] = MaskArray(env.ActionMask());
  d["trial"] = trial.index;
  d["domain"] = trial.domain;
  d["target"] = trial.target_name;
  d["target_type"] = env.context().target_type;
  d["status"] = env.done() ? std::string(EpisodeStatusName(result.status)) : std::string("running");
  d["removals"] = static_cast<int>(result.removals.size());
  d["looks"] = result.looks;
  d["cost"] = result.cost;
  d["refusals"] = result.refusals;
  if (step != nullptr) {
    if (step->refused) {
      d["refusal"] = std::string(RefusalName(step->refusal));
      d["refusal_text"] = step->refusal_text;
    }
    d["motion_s"] = step->info.motion_s;
    d["sim_time"] = step->info.sim_time;
    d["disturbance_m"] = step->info.disturbance_m;
    d["arm_planning_s"] = step->info.arm_planning_s;
    d["physics_warnings"] = step->info.physics_warnings;
  }
  if (env.done() && !result.detail.empty()) d["detail"] = result.detail;
  return d;
}


namespace {

// One Python-owned environment: its suite (shared, so the environment keeps it alive) and the C++ environment.
class Env {
 public:
  Env(const std::string& id, std::optional<int> trial, bool images, int posterior_samples)
      : suite_(LoadSharedSuite(id)), images_(images) {
    if (posterior_samples < 10 || posterior_samples > 100000) {
      throw py::value_error("posterior_samples must be in [10, 100000], not " + std::to_string(posterior_samples));
    }
    if (images && suite_->world->name() != "mujoco") {
      throw py::value_error("images=True: the " + suite_->world->name() +
                            " world renders no images (a MuJoCo task does, e.g. rummage/mujoco-paper-v1)");
    }
    PosteriorOptions posterior = Policy::DefaultPosteriorOptions();
    posterior.num_samples = posterior_samples;
    env_ = std::make_unique<TrialEnv>(*suite_, Policies(), trial, posterior);
  }

  ~Env() { episode_token_.Expire(); }  // handles of its context outlive it in Python
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  // (height, width) of a MuJoCo world's camera, None for a world that does not render.
  std::optional<std::pair<int, int>> ImageShape() const {
    if (suite_->world->name() != "mujoco") return std::nullopt;
    const nlohmann::json described = suite_->world->Describe();
    return std::make_pair(described.at("height").get<int>(), described.at("width").get<int>());
  }

  // A colour picture of the last look (its camera and pose, the whole scene), (height, width, 3) uint8.
  py::array_t<uint8_t> Render() {
    Open();
    const InUse in_use(busy_);
    MujocoWorld& world = Mujoco("render()");
    Frame picture;
    {
      py::gil_scoped_release release;
      picture = world.RenderPicture();
    }
    return Rgb(picture);
  }

  py::tuple Reset(std::optional<uint64_t> seed, std::optional<py::dict> options) {
    Open();
    const InUse in_use(busy_);
    std::optional<uint64_t> chosen = seed;
    if (options) {
      for (const auto& [key, value] : *options) {
        throw py::value_error("reset(options=...): unknown option '" + py::str(key).cast<std::string>() +
                              "' (this environment takes none)");
      }
    }
    episode_token_.Expire();  // what was read from the last episode
    episode_token_ = Token();
    {
      py::gil_scoped_release release;
      env_->Reset(chosen);
    }
    return py::make_tuple(Observation(), InfoDict(*env_, nullptr));
  }

  py::tuple Step(py::handle action) {
    Open();
    const InUse in_use(busy_);
    if (!py::isinstance<py::int_>(action) && !py::hasattr(action, "__index__")) {
      throw py::type_error("step(action): action must be an integer index, not " +
                           py::str(action.get_type().attr("__name__")).cast<std::string>());
    }
    const long long index = py::int_(py::reinterpret_borrow<py::object>(action)).cast<long long>();
    if (index < 0 || index >= env_->num_actions()) {
      throw py::value_error("step(action): action " + std::to_string(index) + " is outside the action space [0, " +
                            std::to_string(env_->num_actions()) + ")");
    }
    EnvStepResult step;
    {
      py::gil_scoped_release release;
      step = env_->Step(static_cast<int>(index));
    }
    return py::make_tuple(Observation(), step.reward, step.terminated, step.truncated, InfoDict(*env_, &step));
  }

  py::array_t<bool> ActionMask() {
    Open();
    return MaskArray(env_->ActionMask());
  }

  // Films the next episode (from its reset to its end) to path, with the recorder `rummage episode` uses.
  void Record(const std::string& path, const RecorderOptions& options) {
    Open();
    ThrowIfProblem(options.Problem(), "record");
    const Suite& suite = *suite_;
    env_->ObserveNextEpisode([&suite, options, path](World& world, const Domain& domain) {
      return FilmEpisode(suite, world, domain, options, path);
    });
  }

  void Close() {
    const InUse in_use(busy_);
    episode_token_.Expire();
    env_.reset();
  }

  // The episode's context, as a handle that goes stale at the next reset or close.
  ContextHandle Context() {
    Open();
    return ContextHandle{&env_->context(), episode_token_};
  }
  bool closed() const { return env_ == nullptr; }
  TrialEnv& env() {
    Open();
    return *env_;
  }
  const Suite& suite() const { return *suite_; }

 private:
  void Open() const {
    if (!env_) throw std::logic_error("the environment is closed");
  }

  MujocoWorld& Mujoco(const std::string& what) {
    auto* world = dynamic_cast<MujocoWorld*>(&env_->world());
    if (world == nullptr) {
      throw std::logic_error(what + ": the " + suite_->world->name() +
                             " world renders nothing (a MuJoCo task does, e.g. rummage/mujoco-paper-v1)");
    }
    return *world;
  }

  static py::array_t<uint8_t> Rgb(const Frame& frame) {
    py::array_t<uint8_t> out({frame.height, frame.width, 3});
    std::copy(frame.rgb.begin(), frame.rgb.end(), out.mutable_data());
    return out;
  }

  // The last look's depth (metres along the optical axis) and segmentation (MuJoCo geom ids, -1 background), and
  // a colour picture from the same camera.
  void AddImages(py::dict& d) {
    MujocoWorld& world = Mujoco("images");
    const Frame& look = world.last_frame();
    py::array_t<float> depth({look.height, look.width});
    std::copy(look.depth.begin(), look.depth.end(), depth.mutable_data());
    py::array_t<int32_t> segmentation({look.height, look.width});
    std::copy(look.segmentation.begin(), look.segmentation.end(), segmentation.mutable_data());
    Frame picture;
    {
      py::gil_scoped_release release;
      picture = world.RenderPicture();
    }
    d["rgb"] = Rgb(picture);
    d["depth"] = depth;
    d["segmentation"] = segmentation;
  }

  py::dict Observation() {
    EnvObservation o;
    {
      py::gil_scoped_release release;
      o = env_->Observe();
    }
    py::dict d = ObservationArrays(*env_, {&o}, false);
    if (images_) AddImages(d);
    return d;
  }

  std::shared_ptr<const Suite> suite_;
  bool images_ = false;
  std::unique_ptr<TrialEnv> env_;
  Token episode_token_;
  bool busy_ = false;
};

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<RecorderOptions>(m, "RecorderOptions", "How a video is made (the options of rummage episode).")
      .def(py::init([](int width, int height, int fps, int crf, const std::string& codec, double look_hold_s,
                       double end_hold_s) {
             RecorderOptions o;
             o.video.width = width;
             o.video.height = height;
             o.video.fps = fps;
             o.video.crf = crf;
             o.video.codec = codec;
             o.look_hold_s = look_hold_s;
             o.end_hold_s = end_hold_s;
             ThrowIfProblem(o.Problem(), "record");
             return o;
           }),
           py::arg("width") = 640, py::arg("height") = 480, py::arg("fps") = 30, py::arg("crf") = 23,
           py::arg("codec") = "auto", py::arg("look_hold_s") = 0.5, py::arg("end_hold_s") = 1.0);
  m.def(
      "_record_trial",
      [](const std::string& id, long long trial, const std::string& path, const RecorderOptions& options) {
        const std::shared_ptr<const Suite> suite = LoadSharedSuite(id);
        FilmedTrial filmed;
        {
          py::gil_scoped_release release;
          filmed = FilmTrial(*suite, Policies(), trial, options, path);
        }
        py::dict d;
        d["path"] = filmed.recorder->writer().path();
        d["frames"] = filmed.recorder->writer().frames();
        d["codec"] = filmed.recorder->writer().codec();
        d["status"] = std::string(EpisodeStatusName(filmed.record.episode.status));
        d["removals"] = static_cast<int>(filmed.record.episode.removals.size());
        d["policy"] = filmed.record.policy;
        return d;
      },
      py::arg("id"), py::arg("trial"), py::arg("path"), py::arg("options"));

  py::class_<Env>(m, "TrialEnv", "One trial of a suite driven step by step (use rummage.make).")
      .def(py::init<const std::string&, std::optional<int>, bool, int>(), py::arg("id"), py::arg("trial") = py::none(),
           py::arg("images") = false, py::arg("posterior_samples") = 300)
      .def("render", &Env::Render)
      .def("record", &Env::Record, py::arg("path"), py::arg("options"))
      .def_property_readonly("image_shape", &Env::ImageShape)
      .def("reset", &Env::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &Env::Step, py::arg("action"))
      .def("action_mask", &Env::ActionMask)
      .def("close", &Env::Close)
      .def_property_readonly("closed", &Env::closed)
      .def_property_readonly("num_actions", [](Env& e) { return e.env().num_actions(); })
      .def_property_readonly("max_objects", [](Env& e) { return e.env().max_objects(); })
      .def_property_readonly("num_containers", [](Env& e) { return e.env().num_containers(); })
      .def_property_readonly("num_types", [](Env& e) { return e.env().num_types(); })
      .def_property_readonly("max_extent", [](Env& e) { return e.env().max_extent(); })
      .def_property_readonly("grid_shape", [](Env& e) { return e.env().grid_shape(); })
      .def_property_readonly("num_trials", [](Env& e) { return e.env().eval_set().size(); })
      .def_property_readonly("task_id", [](const Env& e) { return e.suite().id; })
      .def_property_readonly("suite_hash", [](const Env& e) { return e.suite().Hash(); })
      .def_property_readonly("world_name", [](const Env& e) { return e.suite().world->name(); })
      .def_property_readonly(
          "context", [](Env& e) { return e.Context(); },
          "The current episode's search context (for C++ or Python policies driving the environment); valid until "
          "the next reset or close.")
      .def(
          "action_index", [](Env& e, const Action& a) { return e.env().ActionIndex(a); }, py::arg("action"),
          "The index of an Action in the action space (-1 if it has none).");
}

}  // namespace rummage::python
