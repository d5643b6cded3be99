// `ismc designers --options NAME` (issue 26 item 3): every family's options with defaults and
// what each allows, from the same visit() that parses them.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/design/designer_registry.hpp"
#include "tests/cli_support.hpp"

namespace ismc {
namespace {

// a.b.c -> value, for the nested sections of a resolved option node
void flatten(const YAML::Node& n, const std::string& prefix,
             std::map<std::string, YAML::Node>& out) {
  for (const auto& kv : n) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap())
      flatten(kv.second, key + ".", out);
    else
      out[key] = kv.second;
  }
}

// The described keys of every family are exactly the keys its resolved (defaults-filled) option
// section writes, and each described default is the value written there: a field described but
// not parsed, or parsed but not described, fails here.
TEST(DesignerOptions, DescribedOptionsAreTheResolvedOptionsWithTheirDefaults) {
  int families = 0;
  for (const auto& d : DesignerRegistry::instance().list()) {
    ASSERT_TRUE(d.describe) << d.name;
    const YAML::Node resolved =
        DesignerRegistry::instance().resolve(d.name, YAML::Node(YAML::NodeType::Map), "test");
    std::map<std::string, YAML::Node> flat;
    flatten(resolved, "", flat);
    std::set<std::string> written, described;
    for (const auto& kv : flat) written.insert(kv.first);
    for (const auto& row : d.describe()) {
      described.insert(row.key);
      ASSERT_TRUE(flat.count(row.key)) << d.name << "." << row.key;
      const YAML::Node& v = flat[row.key];
      if (v.IsScalar() && row.value.find_first_of("e.") == std::string::npos)
        EXPECT_EQ(v.as<std::string>(), row.value) << d.name << "." << row.key;
      else if (v.IsScalar() && row.allowed.find("number") != std::string::npos)
        EXPECT_DOUBLE_EQ(v.as<double>(), std::stod(row.value)) << d.name << "." << row.key;
    }
    EXPECT_EQ(described, written) << d.name;
    ++families;
  }
  EXPECT_GE(families, 8);
}

TEST(DesignerOptions, TheGaOptionsPrintWithDefaultsAndAllowedValues) {
  const auto r = test::run_cli("designers --options ga");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s :
       {"set under design.ga", "population          20  (an integer in [2, 1000000])",
        "mutation_rate       0.01  (a number in [0, 1])",
        "mutation            uniform  (one of uniform, gaussian, adaptive_feasible)",
        "cache               false  (true or false)"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  // a family with sub-algorithms, named with one
  const auto n = test::run_cli("designers --options nlopt:LN_SBPLX");
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_NE(n.out.find("options of nlopt:ALG, set under design.nlopt"), std::string::npos);
}

TEST(DesignerOptions, AnUnknownFamilyIsRefusedWithExit2AndTheNames) {
  const auto r = test::run_cli("designers --options lhs");
  EXPECT_EQ(r.code, 2);
  for (const char* s : {"'--options' has value 'lhs'", "ga", "--plugin"})
    EXPECT_NE(r.err.find(s), std::string::npos) << s << "\n" << r.err;
}

}  // namespace
}  // namespace ismc
