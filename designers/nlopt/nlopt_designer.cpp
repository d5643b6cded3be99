// `nlopt:ALG`: NLopt's algorithms that handle bound constraints (docs/designers.md).
// - local, derivative-free: LN_BOBYQA, LN_COBYLA, LN_SBPLX, LN_NELDERMEAD, from the box centre or
//   design.nlopt.start;
// - global, over the bounds: GN_CRS2_LM, GN_ISRES, GN_DIRECT_L, GN_ESCH, and G_MLSL_LDS (low-
//   discrepancy multistart) with a local optimiser (design.nlopt.local_algorithm, LN_BOBYQA);
//   their x0 (used by CRS2 and ISRES as a member of the first population) is design.nlopt.start
//   if given, else a uniform random point of the box drawn from the run's generator.
// NLopt minimises -ln f = sum (term/w)^2, capped at designers::kNegLogFitnessCap (1e10, also the
// value of a penalised point; designers/common/objective_values.hpp).
// It evaluates one point at a time (ctx.evaluate_one), with maxeval set to the remaining budget.
// NLopt's random generator is process-global: it is seeded with nlopt::srand(seed) at the start of
// every run. The objective never lets an exception cross NLopt's C core: when the budget or the
// wall time is spent, ctx.evaluate throws BudgetExhausted, which the callback catches, calling
// force_stop(); NLopt then unwinds normally and the run ends with termination "budget" (or
// "wall_time"). NLopt's result code is reported in the message and in details.
#include <nlopt.hpp>

#include <cmath>
#include <exception>
#include <limits>

#include "core/design/designer_registry.hpp"
#include "core/util/messages.hpp"
#include "designers/common/objective_values.hpp"
#include "designers/common/start_options.hpp"

namespace ismc {
namespace {

using designers::kNegLogFitnessCap;

struct AlgorithmEntry {
  const char* name;
  nlopt::algorithm algorithm;
  bool global;
  bool random = true;  // draws random numbers (DIRECT_L is deterministic: it never uses x0 or rand)
};
const std::vector<AlgorithmEntry>& algorithms() {
  static const std::vector<AlgorithmEntry> list{{"LN_BOBYQA", nlopt::LN_BOBYQA, false},
                                                {"LN_COBYLA", nlopt::LN_COBYLA, false},
                                                {"LN_SBPLX", nlopt::LN_SBPLX, false},
                                                {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false},
                                                {"GN_CRS2_LM", nlopt::GN_CRS2_LM, true},
                                                {"GN_ISRES", nlopt::GN_ISRES, true},
                                                {"GN_DIRECT_L", nlopt::GN_DIRECT_L, true, false},
                                                {"GN_ESCH", nlopt::GN_ESCH, true},
                                                {"G_MLSL_LDS", nlopt::G_MLSL_LDS, true}};
  return list;
}
std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& a : algorithms()) names.push_back(a.name);
  return names;
}
const std::vector<std::string> kLocalAlgorithms{"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX",
                                                "LN_NELDERMEAD"};

struct NloptOptions {
  designers::StartOptions start;  // start, random_start (designers/common/start_options.hpp)
  double initial_step = 0;  // local: initial step as a fraction of each range (0: NLopt's own)
  double xtol_rel = 1e-8;   // stopping tolerances (0: off); the budget always stops the run
  double ftol_rel = 0;
  double ftol_abs = 0;
  int population = 0;  // GN_CRS2_LM, GN_ISRES, GN_ESCH, G_MLSL_LDS (0: NLopt's default)
  std::string local_algorithm = "LN_BOBYQA";  // G_MLSL_LDS
  double local_xtol_rel = 1e-4;
  double local_ftol_rel = 1e-6;
  int local_maxeval = 0;  // per local search (0: no limit but the budget)
  // where the options came from, for messages
  std::string file;
  std::string path;
};
template <class V>
void visit(V& v, NloptOptions& o) {
  designers::visit_start(v, o.start);
  v.field("initial_step", o.initial_step, closed(0, 1));
  v.field("xtol_rel", o.xtol_rel, nonnegative());
  v.field("ftol_rel", o.ftol_rel, nonnegative());
  v.field("ftol_abs", o.ftol_abs, nonnegative());
  v.field("population", o.population, closed(0, 1e7));
  v.field("local_algorithm", o.local_algorithm, kLocalAlgorithms);
  v.field("local_xtol_rel", o.local_xtol_rel, nonnegative());
  v.field("local_ftol_rel", o.local_ftol_rel, nonnegative());
  v.field("local_maxeval", o.local_maxeval, closed(0, 2e9));
}

nlopt::algorithm local_algorithm(const std::string& name) {
  for (const auto& a : algorithms())
    if (name == a.name) return a.algorithm;
  return nlopt::LN_BOBYQA;
}

std::string result_name(nlopt::result r) {
  const char* s = nlopt_result_to_string(static_cast<nlopt_result>(r));
  return s ? s : "UNKNOWN";
}

// What the objective callback needs; NLopt gets a pointer to it.
struct CallbackState {
  DesignContext* ctx = nullptr;
  nlopt::opt* opt = nullptr;
  bool stopped = false;                   // the budget or the wall time is spent
  Termination why = Termination::budget;  // BudgetExhausted::why
  std::exception_ptr error;               // any other exception, rethrown after optimize()
  long calls = 0;
  long clipped = 0;  // points NLopt proposed outside the box (clipped; should be 0)
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& s = *static_cast<CallbackState*>(data);
  if (grad != nullptr)
    for (unsigned i = 0; i < n; ++i) grad[i] = 0;  // never asked for: all algorithms are LN/GN
  if (s.stopped || s.error) {
    s.opt->force_stop();
    return kNegLogFitnessCap;
  }
  try {
    const Point p(x, x + n);
    const Point q = designers::clip_to_box(p, s.ctx->lower(), s.ctx->upper());
    if (q != p) ++s.clipped;
    const int it = static_cast<int>(s.calls++);
    const double v = designers::capped_neg_log_fitness(s.ctx->evaluate_one(q, it));
    if (s.calls % 10 == 0) s.ctx->end_iteration(it);
    return v;
  } catch (const BudgetExhausted& b) {
    s.stopped = true;
    s.why = b.why;
  } catch (...) {
    s.error = std::current_exception();
  }
  s.opt->force_stop();
  return kNegLogFitnessCap;
}

// The algorithm of `nlopt:NAME`; InputError listing the known ones.
const AlgorithmEntry& find(const std::string& name) {
  for (const auto& a : algorithms())
    if (a.name == name) return a;
  throw InputError("unknown NLopt algorithm '" + name + "' in designer 'nlopt:" + name +
                   "'; known: " + join(algorithm_names()));
}

class NloptDesigner : public Designer {
 public:
  NloptDesigner(const NloptOptions& o, const DesignerArgs& args) : a_(find(args.algorithm)), o_(o) {
    o_.file = args.file;
    o_.path = args.path;
  }
  // local algorithms start at a fixed point (unless random_start) and draw no random numbers;
  // the global ones do, but for DIRECT_L, which ignores x0 and is deterministic
  bool uses_seed() const override { return a_.global ? a_.random : o_.start.uses_seed(); }

 private:
  DesignReport run(DesignContext& ctx) override {
    const int d = ctx.dimension();
    nlopt::srand(static_cast<unsigned long>(ctx.seed()));
    // local: the box centre or `start`; global: `start`, else a uniform point of the box (the
    // algorithms that use x0, CRS2 and ISRES, put it in their first population: the centre would
    // hand them a point no other global method gets)
    Point x = o_.start.point(ctx, o_.file, o_.path);
    if (a_.global && o_.start.start.empty() && !o_.start.random_start) x = ctx.uniform_point();

    nlopt::opt opt(a_.algorithm, static_cast<unsigned>(d));
    opt.set_lower_bounds(ctx.lower());
    opt.set_upper_bounds(ctx.upper());
    opt.set_maxeval(
        static_cast<int>(std::min<long>(ctx.remaining(), std::numeric_limits<int>::max())));
    if (o_.xtol_rel > 0) opt.set_xtol_rel(o_.xtol_rel);
    if (o_.ftol_rel > 0) opt.set_ftol_rel(o_.ftol_rel);
    if (o_.ftol_abs > 0) opt.set_ftol_abs(o_.ftol_abs);
    if (o_.population > 0) opt.set_population(static_cast<unsigned>(o_.population));
    if (o_.initial_step > 0) {
      std::vector<double> dx(d);
      for (int i = 0; i < d; ++i) dx[i] = o_.initial_step * (ctx.upper()[i] - ctx.lower()[i]);
      opt.set_initial_step(dx);
    }
    if (a_.algorithm == nlopt::G_MLSL_LDS) {
      nlopt::opt local(local_algorithm(o_.local_algorithm), static_cast<unsigned>(d));
      if (o_.local_xtol_rel > 0) local.set_xtol_rel(o_.local_xtol_rel);
      if (o_.local_ftol_rel > 0) local.set_ftol_rel(o_.local_ftol_rel);
      if (o_.local_maxeval > 0) local.set_maxeval(o_.local_maxeval);
      opt.set_local_optimizer(local);
    }

    CallbackState state;
    state.ctx = &ctx;
    state.opt = &opt;
    opt.set_min_objective(objective, &state);

    double fmin = kNegLogFitnessCap;
    std::string thrown;
    try {
      opt.optimize(x, fmin);
    } catch (const std::exception& e) {  // NLopt reports negative results as exceptions
      thrown = e.what();
    }
    if (state.error) std::rethrow_exception(state.error);
    ctx.end_iteration(static_cast<int>(state.calls));

    const nlopt::result r = opt.last_optimize_result();
    const std::string rname = result_name(r);
    DesignReport report;
    report.details["nlopt_algorithm"] = a_.name;
    report.details["nlopt_result"] = rname;
    report.details["nlopt_result_code"] = static_cast<int>(r);
    report.details["nlopt_evaluations"] = opt.get_numevals();
    report.details["nlopt_seed"] = ctx.seed();
    report.details["neg_log_fitness_cap"] = kNegLogFitnessCap;
    if (a_.algorithm == nlopt::G_MLSL_LDS) report.details["local_algorithm"] = o_.local_algorithm;
    if (state.clipped > 0) report.details["clipped_points"] = state.clipped;

    if (state.stopped) {
      report.termination = state.why;
    } else {
      switch (r) {
        case nlopt::SUCCESS:
        case nlopt::STOPVAL_REACHED:
        case nlopt::FTOL_REACHED:
        case nlopt::XTOL_REACHED:
          report.termination = Termination::converged;
          break;
        case nlopt::MAXEVAL_REACHED:
          report.termination = Termination::budget;
          break;
        case nlopt::MAXTIME_REACHED:
          report.termination = Termination::wall_time;
          break;
        case nlopt::ROUNDOFF_LIMITED:
          report.termination = Termination::stalled;
          break;
        default:
          report.termination = Termination::failed;
          break;
      }
    }
    report.message = std::string("NLopt ") + a_.name + " returned " + rname + " (" +
                     std::to_string(static_cast<int>(r)) + ") after " + std::to_string(ctx.used()) +
                     " evaluations";
    if (state.stopped)
      report.message += state.why == Termination::wall_time ? "; wall-time budget spent"
                        : state.why == Termination::interrupted
                            ? "; interrupted (SIGINT or SIGTERM)"
                            : "; evaluation budget spent";
    if (!thrown.empty() && r != nlopt::FORCED_STOP) report.message += " (" + thrown + ")";
    return report;
  }

  AlgorithmEntry a_;
  NloptOptions o_;
};

const DesignerRegistration registration{designer_entry<NloptDesigner, NloptOptions>(
    "nlopt",
    "NLopt bound-constrained algorithms on -ln f: local LN_* from the box centre, global GN_* "
    "and G_MLSL_LDS over the box",
    algorithm_names())};

}  // namespace
}  // namespace ismc
