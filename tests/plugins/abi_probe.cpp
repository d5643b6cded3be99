// A designer plugin built for the tests, in three forms from this one file: as a plugin of this
// ismc (ISMC_DESIGNER_PLUGIN, as every plugin is written); with ISMC_TEST_OTHER_ABI, as one built
// against an ismc whose plugin ABI is the next one; with ISMC_TEST_NO_ABI, as one written before
// the check (an entry point and nothing else). The host must load the first and refuse the others
// before calling their entry (tests/io/test_plugin_abi.cpp).
#include "core/design/designer_registry.hpp"
#include "core/design/plugin_abi.hpp"

namespace abi_probe {

struct ProbeOptions {};
template <class V>
void visit(V&, ProbeOptions&) {}

// Evaluates the centre of the box once.
class Centre : public ismc::Designer {
 public:
  explicit Centre(const ProbeOptions&) {}

 private:
  bool uses_seed() const override { return false; }
  ismc::DesignReport run(ismc::DesignContext& ctx) override {
    ismc::Point x(ctx.dimension());
    for (int i = 0; i < ctx.dimension(); ++i) x[i] = 0.5 * (ctx.lower()[i] + ctx.upper()[i]);
    ctx.evaluate_one(x, 0);
    return {ismc::Termination::budget, "the centre of the box, evaluated"};
  }
};

void register_probe(ismc::DesignerRegistry& registry) {
  registry.add(ismc::designer_entry<Centre, ProbeOptions>(
      "abi-probe", "the centre of the box (test plugin of the plugin ABI check)"));
}

}  // namespace abi_probe

#if defined(ISMC_TEST_NO_ABI)
ISMC_PLUGIN_EXPORT void ismc_register_designers(ismc::DesignerRegistry& registry) {
  abi_probe::register_probe(registry);
}
#elif !defined(ISMC_TEST_OTHER_ABI)
ISMC_DESIGNER_PLUGIN(registry) { abi_probe::register_probe(registry); }
#else
// what ISMC_DESIGNER_PLUGIN of an ismc one plugin ABI ahead would export
ISMC_PLUGIN_EXPORT int ismc_plugin_abi() { return ismc::kPluginAbi + 1; }
ISMC_PLUGIN_EXPORT const char* ismc_plugin_built_with() { return "99.0.0"; }
ISMC_PLUGIN_EXPORT void ismc_register_designers(ismc::DesignerRegistry& registry) {
  abi_probe::register_probe(registry);
}
#endif
