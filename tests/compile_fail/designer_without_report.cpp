// A designer whose run returns no report must not compile (issue 22: typed reports). ctest builds
// this file once per case (tests/CMakeLists.txt, compile_fail.*) with the flags and include paths
// of the designer families and -DISMC_CASE=N:
//   0  run returns its DesignReport on every path: compiles (the paths and flags are right)
//   1  `void run(DesignContext&) override`, the interface before reports: conflicting return type
//   2  a DesignReport run that returns on one path and falls off its end: -Werror=return-type
//   3  a DesignReport run with no return statement at all: -Werror=return-type
// expect_compile_error.cmake passes a failing case only on the compiler's message for it.
#include <memory>

#include "core/design/designer.hpp"

namespace {

class Centre : public ismc::Designer {
 private:
#if ISMC_CASE == 1
  void run(ismc::DesignContext& ctx) override { ctx.evaluate_one(ctx.uniform_point(), 0); }
#else
  ismc::DesignReport run(ismc::DesignContext& ctx) override {
#if ISMC_CASE != 3
    if (ctx.evaluate_one(ctx.uniform_point(), 0).fitness > 0.5)
      return {ismc::Termination::converged, "fit enough"};
#endif
#if ISMC_CASE == 0
    return {ismc::Termination::finished, "one point"};
#endif
  }
#endif
};

}  // namespace

// used, so that the class's virtual functions are compiled
std::unique_ptr<ismc::Designer> make_centre() { return std::make_unique<Centre>(); }
