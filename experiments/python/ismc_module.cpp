// The Python module `ismc` (docs/python.md): scenarios, the fitness evaluator on NumPy arrays,
// closed-loop simulation, and design runs with any registered designer or one written in Python,
// all through the same core as the CLI. The GIL is released while ismc computes, so the
// evaluator's threads and SIMD lanes run as they do for `ismc design`.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "benchmarks/harness/suite.hpp"
#include "benchmarks/harness/suite_export.hpp"
#include "benchmarks/harness/suite_reevaluate.hpp"
#include "core/control/controller_registry.hpp"
#include "core/design/design_run.hpp"
#include "core/design/designer_registry.hpp"
#include "core/io/scenario.hpp"
#include "core/sim/run_controller.hpp"
#include "core/sim/simulation.hpp"
#include "core/util/errors.hpp"
#include "core/util/messages.hpp"
#include "core/util/version.hpp"

namespace py = pybind11;

namespace ismc {
namespace {

// ---- the fitness evaluator --------------------------------------------------------------------

// The design problem of a scenario (its design space, fitness and batch evaluator).
class PyEvaluator {
 public:
  PyEvaluator(const Scenario& s, int threads) : problem_(s, threads) {}
  const DesignProblem& problem() const { return problem_; }

  std::vector<std::string> variables() const {
    std::vector<std::string> out;
    for (const auto& v : problem_.space.variables) out.push_back(v.name);
    return out;
  }
  py::array_t<double> bound(bool upper) const {
    std::vector<double> out;
    for (const auto& v : problem_.space.variables) out.push_back(upper ? v.upper : v.lower);
    return py::array_t<double>(out.size(), out.data());
  }

  py::dict evaluate_batch(const py::array_t<double, py::array::c_style | py::array::forcecast>& X) {
    const int dim = problem_.space.dimension();
    if (X.ndim() != 2 || X.shape(1) != dim)
      throw InputError("evaluate_batch: X has shape " + shape_of(X) + "; allowed: (n, " +
                       std::to_string(dim) + "), one row per candidate");
    std::vector<Point> points(static_cast<std::size_t>(X.shape(0)));
    for (std::size_t i = 0; i < points.size(); ++i)
      points[i].assign(X.data(i, 0), X.data(i, 0) + dim);
    std::vector<Evaluation> ev;
    {
      py::gil_scoped_release release;
      ev = problem_.batch.evaluate_batch(points);
    }
    return to_dict(ev);
  }
  py::dict evaluate(const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
    py::array_t<double> X({static_cast<py::ssize_t>(1), x.size()});
    std::copy(x.data(), x.data() + x.size(), X.mutable_data());
    const py::dict all = evaluate_batch(X);
    py::dict one;
    one["fitness"] = all["fitness"].cast<py::array_t<double>>().at(0);
    one["t_end"] = all["t_end"].cast<py::array_t<double>>().at(0);
    one["reason"] = all["reason"].cast<py::list>()[0];
    py::dict terms;
    for (auto [name, values] : all["terms"].cast<py::dict>())
      terms[name] = values.cast<py::array_t<double>>().at(0);
    one["terms"] = terms;
    return one;
  }

  // Evaluations as columns: fitness, t_end, reason (strings), terms by name.
  static py::dict to_dict(const std::vector<Evaluation>& ev) {
    const std::size_t n = ev.size();
    py::array_t<double> fitness(n), t_end(n);
    py::list reason;
    const auto& names = fitness_term_names();
    std::vector<py::array_t<double>> terms;  // one array per term (not copies of one handle)
    for (std::size_t t = 0; t < names.size(); ++t) terms.emplace_back(n);
    for (std::size_t i = 0; i < n; ++i) {
      fitness.mutable_at(i) = ev[i].fitness;
      t_end.mutable_at(i) = ev[i].t_end;
      reason.append(ev[i].reason);
      for (std::size_t t = 0; t < names.size(); ++t)
        terms[t].mutable_at(i) = t < ev[i].terms.size() ? ev[i].terms[t] : 0.0;
    }
    py::dict d, by_name;
    for (std::size_t t = 0; t < names.size(); ++t) by_name[py::str(names[t])] = terms[t];
    d["fitness"] = fitness;
    d["t_end"] = t_end;
    d["reason"] = reason;
    d["terms"] = by_name;
    return d;
  }

 private:
  static std::string shape_of(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + ")";
  }
  DesignProblem problem_;
};

// ---- simulation -------------------------------------------------------------------------------

py::array_t<double> rows(const TimeSeries::Signal& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(6)});
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 6; ++c) a.mutable_at(i, c) = v[i][c];
  return a;
}

py::dict simulate(const Scenario& s, const std::string& controller, double duration) {
  SimulationResult r;
  {
    py::gil_scoped_release release;
    const ClosedLoop loop(s);
    RunOptions opt;
    opt.log = true;
    opt.duration = duration;
    r = run_controller(loop, controller, opt);
  }
  py::dict d;
  d["ok"] = r.ok();
  d["reason"] = r.reason();
  d["t_end"] = r.t_end;
  d["t"] = py::array_t<double>(r.series.t.size(), r.series.t.data());
  d["X_desired"] = rows(r.series.Xd);
  d["X"] = rows(r.series.X);
  d["X_hat"] = rows(r.series.X_hat);
  d["q"] = rows(r.series.q);
  d["tau"] = rows(r.series.tau);
  d["s"] = rows(r.series.s);
  d["u1"] = rows(r.series.u1);
  d["metrics"] = py::module_::import("json").attr("loads")(to_json(r.metrics).dump());
  return d;
}

// ---- designers written in Python --------------------------------------------------------------

// Handles only: objects the module keeps for the whole process are never released, because
// they would be released after the interpreter has ended.
py::handle budget_exhausted_type;  // ismc.BudgetExhausted

// What a Python designer's run(ctx) sees: the box, the budget, the seed, and batch evaluation.
// When the budget is spent, evaluate raises ismc.BudgetExhausted; the designer may catch it to
// tidy up, or let it end the run (both end the design with the best point seen and termination
// the budget's).
class PythonContext {
 public:
  explicit PythonContext(DesignContext& ctx) : ctx_(ctx) {}
  int dimension() const { return ctx_.dimension(); }
  py::array_t<double> lower() const {
    return py::array_t<double>(ctx_.lower().size(), ctx_.lower().data());
  }
  py::array_t<double> upper() const {
    return py::array_t<double>(ctx_.upper().size(), ctx_.upper().data());
  }
  long remaining() const { return ctx_.remaining(); }
  long used() const { return ctx_.used(); }
  std::uint64_t seed() const { return ctx_.seed(); }
  py::array_t<double> uniform_point() {
    const Point p = ctx_.uniform_point();
    return py::array_t<double>(p.size(), p.data());
  }
  py::dict evaluate(const py::array_t<double, py::array::c_style | py::array::forcecast>& X,
                    int iteration) {
    if (X.ndim() != 2 || X.shape(1) != ctx_.dimension())
      throw InputError("DesignContext.evaluate: X must have shape (n, " +
                       std::to_string(ctx_.dimension()) + ")");
    std::vector<Point> points(static_cast<std::size_t>(X.shape(0)));
    for (std::size_t i = 0; i < points.size(); ++i)
      points[i].assign(X.data(i, 0), X.data(i, 0) + ctx_.dimension());
    std::vector<Evaluation> ev;
    try {
      py::gil_scoped_release release;
      ev = ctx_.evaluate(points, iteration);
    } catch (const BudgetExhausted& b) {
      exhausted_ = b;
      PyErr_SetString(budget_exhausted_type.ptr(), "the design's budget is spent");
      throw py::error_already_set();
    }
    return PyEvaluator::to_dict(ev);
  }
  void end_iteration(int iteration) { ctx_.end_iteration(iteration); }
  // the older way to say a message (a returned one takes precedence); kept for designers written
  // before run(ctx) returned its report
  void set_message(const std::string& m) { message_ = m; }
  const std::string& message() const { return message_; }
  const std::optional<BudgetExhausted>& exhausted() const { return exhausted_; }

 private:
  DesignContext& ctx_;
  std::optional<BudgetExhausted> exhausted_;
  std::string message_;
};

// A Designer whose run is a Python object's run(ctx), which returns None (finished, no message)
// or a dict with the optional keys termination (a name as result.json writes it), message and
// details (a dict of JSON values; NumPy values through their tolist()). A run the budget ended
// has the budget's termination, whatever it returns.
class PythonDesigner : public Designer {
 public:
  PythonDesigner(std::string name, py::object impl)
      : name_(std::move(name)), impl_(std::move(impl)) {}
  ~PythonDesigner() override {
    py::gil_scoped_acquire gil;
    impl_ = py::object();
  }

 private:
  DesignReport run(DesignContext& ctx) override {
    py::gil_scoped_acquire gil;
    PythonContext pc(ctx);
    DesignReport r;
    try {
      r = report_of(impl_.attr("run")(py::cast(&pc, py::return_value_policy::reference)));
    } catch (py::error_already_set& e) {
      // the budget ended it (BudgetExhausted raised through run, or what followed from it)
      if (!pc.exhausted()) throw RuntimeFailure(std::string("Python designer failed: ") + e.what());
    }
    if (r.message.empty()) r.message = pc.message();
    // a designer that caught BudgetExhausted itself was still ended by the budget
    if (pc.exhausted()) {
      DesignReport budget = pc.exhausted()->report();
      r.termination = budget.termination;
      if (r.message.empty()) r.message = std::move(budget.message);
    }
    return r;
  }

  DesignReport report_of(const py::object& returned) const {
    DesignReport r;
    if (returned.is_none()) return r;
    const std::string bad = "Python designer '" + name_ + "': run(ctx) returned ";
    const std::string keys = "the optional keys termination, message and details";
    if (!py::isinstance<py::dict>(returned))
      throw RuntimeFailure(bad + "a value of type " + type_name(returned) +
                           "; allowed: None or a dict with " + keys);
    for (const auto& [k, v] : returned.cast<py::dict>()) {
      const std::string key = py::str(k);
      const bool text = py::isinstance<py::str>(v);
      if (key == "termination" && text) {
        const std::string name = v.cast<std::string>();
        const std::optional<Termination> t = termination_from_string(name);
        if (!t)
          throw RuntimeFailure(bad + "termination '" + name + "'; allowed: one of " +
                               join(termination_names()));
        r.termination = *t;
      } else if (key == "message" && text) {
        r.message = v.cast<std::string>();
      } else if (key == "details" && py::isinstance<py::dict>(v)) {
        r.details = details_json(py::reinterpret_borrow<py::object>(v), bad);
      } else if (key == "termination" || key == "message" || key == "details") {
        throw RuntimeFailure(bad + key + " of type " + type_name(v) +
                             "; allowed: " + (key == "details" ? "a dict" : "a str"));
      } else {
        throw RuntimeFailure(bad + "a dict with key '" + key + "'; allowed: " + keys);
      }
    }
    return r;
  }

  static std::string type_name(py::handle v) {
    return py::str(py::type::of(v).attr("__name__")).cast<std::string>();
  }
  static nlohmann::json details_json(const py::object& details, const std::string& bad) {
    const py::cpp_function to_list([](const py::object& o) -> py::object {
      if (py::hasattr(o, "tolist")) return o.attr("tolist")();  // NumPy arrays and scalars
      throw py::type_error("a value of type " + type_name(o) + " is not JSON");
    });
    try {
      const std::string text =
          py::module_::import("json")
              .attr("dumps")(details, py::arg("default") = to_list, py::arg("allow_nan") = false)
              .cast<std::string>();
      return nlohmann::json::parse(text);
    } catch (py::error_already_set& e) {
      throw RuntimeFailure(bad + "details that are not JSON: " + e.what());
    }
  }

  std::string name_;
  py::object impl_;
};

// Python designers by name: registered once with the registry, the object replaceable.
std::map<std::string, py::object>& python_designers() {
  static auto* m = new std::map<std::string, py::object>;  // see budget_exhausted_type
  return *m;
}

void register_python_designer(const std::string& name, py::object impl) {
  auto& m = python_designers();
  const bool known = m.count(name) > 0;
  m[name] = std::move(impl);
  if (known) return;
  DesignerInfo info;
  info.name = name;
  info.description = "a designer written in Python (docs/python.md)";
  info.make = [name](const std::string&, const YAML::Node&, const std::string&,
                     const std::string&) -> std::unique_ptr<Designer> {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonDesigner>(name, python_designers().at(name));
  };
  info.resolve = [](const YAML::Node& options, const std::string&, const std::string&) {
    return options.IsDefined() ? options : YAML::Node(YAML::NodeType::Map);
  };
  info.describe = [] { return std::vector<OptionDoc>{}; };
  DesignerRegistry::instance().add(std::move(info));
}

py::dict design(const Scenario& s, const std::string& designer, long budget, std::uint64_t seed,
                int threads) {
  DesignRequest req;
  req.designer = designer;
  req.budget.evaluations = budget;
  req.seed = seed;
  req.threads = threads;
  DesignOutcome out;
  {
    py::gil_scoped_release release;
    out = run_design(s, req);
  }
  py::dict d;
  d["best_x"] = py::array_t<double>(out.result.best_x.size(), out.result.best_x.data());
  d["fitness"] = out.result.best.fitness;
  d["evaluations"] = out.result.evaluations;
  d["termination"] = std::string(to_string(out.result.termination));
  d["message"] = out.result.message;
  d["result_json"] = out.result_json.dump(2) + "\n";
  d["history_csv"] = out.history_csv;
  d["result"] = py::module_::import("json").attr("loads")(out.result_json.dump());
  return d;
}

// A suite run in this process, so that designers registered from Python can take part: the runs
// not done yet (at most max_runs), then the summary of every finished one, as `ismc bench suite`.
int run_suite(const std::string& suite, const std::string& out, int max_runs, bool force) {
  const bench::SuiteSpec spec = bench::load_suite(suite);
  py::gil_scoped_release release;
  return bench::run_suite(spec, out, false, max_runs, {}, force);
}

// `ismc bench suite --summary-only` from Python: the summary of every finished run, written again
// (a suite with Python designers loads only here). No run is made, so the runs' evaluator version
// does not matter; held-out and full-task evaluations of another version are recomputed.
void summarise_suite(const std::string& suite, const std::string& out) {
  const bench::SuiteSpec spec = bench::load_suite(suite);
  if (!std::filesystem::is_directory(out + "/runs"))
    throw InputError(
        bad_value("out", "", out, "the out folder of a suite run", "it holds no runs/ folder"));
  py::gil_scoped_release release;
  bench::summarise_suite(spec, out);
}

// `ismc bench suite --reevaluate` from Python (a suite with Python designers loads only here): the
// counts, and out/reevaluation.csv written.
py::dict reevaluate_suite(const std::string& suite, const std::string& out, int threads) {
  const bench::SuiteSpec spec = bench::load_suite(suite);
  bench::Reevaluation r;
  {
    py::gil_scoped_release release;
    r = bench::reevaluate_suite(spec, out, threads);
  }
  py::dict d;
  d["runs"] = r.runs;
  d["identical"] = r.identical;
  d["max_relative"] = r.max_relative;
  d["worst"] = r.worst;
  return d;
}

// `ismc export SUITE_DIR` from Python: the CSV text, one row per run (pandas.read_csv(io.StringIO
// (text)) gives the table).
std::string export_suite(const std::string& dir) {
  std::ostringstream csv;
  bench::export_suite(dir, csv);
  return csv.str();
}

}  // namespace
}  // namespace ismc

PYBIND11_MODULE(ismc, m) {
  using namespace ismc;
  m.doc() = "ismc: integral sliding surface design for a Stewart platform (docs/python.md)";
  m.attr("__version__") = kVersion;
  // the CLI's exit-2 errors are ValueErrors, its runtime failures RuntimeErrors, same messages
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<RuntimeFailure> runtime_failure(m, "RuntimeFailure", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const RuntimeFailure& e) {
      PyErr_SetString(runtime_failure.ptr(), e.what());
    }
  });
  budget_exhausted_type = PyErr_NewException("ismc.BudgetExhausted", PyExc_Exception, nullptr);
  m.attr("BudgetExhausted") = py::reinterpret_borrow<py::object>(budget_exhausted_type);

  py::class_<Scenario>(m, "Scenario", "a parsed, validated scenario (load_scenario)")
      .def_readonly("name", &Scenario::name)
      .def_readonly("source", &Scenario::source)
      .def_readonly("controller", &Scenario::controller);
  m.def(
      "load_scenario",
      [](const std::string& path, const std::vector<std::string>& set) {
        return load_scenario(path, set);
      },
      py::arg("path"), py::arg("set") = std::vector<std::string>{},
      "A scenario file with `key.path=value` overrides, as `--set` gives them.");

  py::class_<PyEvaluator>(m, "Evaluator",
                          "The scenario's design problem: its space, fitness and batch evaluator")
      .def(py::init<const Scenario&, int>(), py::arg("scenario"), py::arg("threads") = 1)
      .def_property_readonly("variables", &PyEvaluator::variables)
      .def_property_readonly("lower", [](const PyEvaluator& e) { return e.bound(false); })
      .def_property_readonly("upper", [](const PyEvaluator& e) { return e.bound(true); })
      .def_property_readonly("term_names", [](const PyEvaluator&) { return fitness_term_names(); })
      .def_property_readonly("path",
                             [](const PyEvaluator& e) { return e.problem().fitness.evaluator(); })
      .def("evaluate", &PyEvaluator::evaluate, py::arg("x"))
      .def("evaluate_batch", &PyEvaluator::evaluate_batch, py::arg("X"));

  m.def("simulate", &simulate, py::arg("scenario"), py::arg("controller") = "",
        py::arg("duration") = -1.0,
        "One closed-loop run with its time series (the scenario's controller by default).");

  py::class_<PythonContext>(m, "DesignContext", "what a Python designer's run(ctx) is given")
      .def_property_readonly("dimension", &PythonContext::dimension)
      .def_property_readonly("lower", &PythonContext::lower)
      .def_property_readonly("upper", &PythonContext::upper)
      .def_property_readonly("remaining", &PythonContext::remaining)
      .def_property_readonly("used", &PythonContext::used)
      .def_property_readonly("seed", &PythonContext::seed)
      .def("uniform_point", &PythonContext::uniform_point)
      .def("evaluate", &PythonContext::evaluate, py::arg("X"), py::arg("iteration") = 0)
      .def("end_iteration", &PythonContext::end_iteration, py::arg("iteration"))
      .def("set_message", &PythonContext::set_message, py::arg("message"));

  m.def("register_designer", &register_python_designer, py::arg("name"), py::arg("designer"),
        "Register an object with a run(ctx) method as designer `name`, for design() and suites.");
  m.def("run_suite", &run_suite, py::arg("suite"), py::arg("out"), py::arg("max_runs") = -1,
        py::arg("force") = false,
        "Run a suite file's pending runs here (Python designers included) and summarise it, as "
        "`ismc bench suite`; returns the number of runs done now.");
  m.def("summarise_suite", &summarise_suite, py::arg("suite"), py::arg("out"),
        "Write the summary of every finished run of a suite again, as `ismc bench suite "
        "--summary-only`; runs nothing.");
  m.def("reevaluate_suite", &reevaluate_suite, py::arg("suite"), py::arg("out"),
        py::arg("threads") = 1,
        "Evaluate every finished run's best design again, as `ismc bench suite --reevaluate`: "
        "{runs, identical, max_relative, worst}, and OUT/reevaluation.csv.");
  m.def("export_suite", &export_suite, py::arg("suite_dir"),
        "The CSV of `ismc export SUITE_DIR` as text: one row per run of a suite folder.");
  m.def("design", &design, py::arg("scenario"), py::arg("designer") = "ga", py::arg("budget") = 420,
        py::arg("seed") = 1, py::arg("threads") = 1,
        "One design run, as `ismc design` makes it; returns its result and history.");
}
