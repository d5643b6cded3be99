#pragma once
// Designers by name. A family registers itself (static registration in its own folder); names of
// the form `family:ALG` select a sub-algorithm. Families whose library was not found at build
// time are listed as unavailable and say how to enable them.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/design/designer.hpp"
#include "core/io/schema.hpp"

namespace ismc {

struct DesignerInfo {
  std::string name;         // family name (`ga`, `nlopt`)
  std::string description;  // one line
  bool takes_algorithm = false;  // accepts `name:ALG`
  std::vector<std::string> algorithms;  // known sub-algorithms, for listing
  // Build from the sub-algorithm (empty if none) and the designer's option section.
  // `file`/`path` locate the options for error messages.
  std::function<std::unique_ptr<Designer>(const std::string& algorithm, const YAML::Node& options,
                                          const std::string& file, const std::string& path)>
      make;
};

struct UnavailableFamily {
  const char* family;
  const char* package;
  const char* option;
};

class DesignerRegistry {
 public:
  static DesignerRegistry& instance();
  void add(DesignerInfo info);
  void add_unavailable(const UnavailableFamily& f);
  // Build `name` (e.g. "ga", "nlopt:LN_BOBYQA") with options; InputError if unknown.
  std::unique_ptr<Designer> make(const std::string& name, const YAML::Node& options,
                                 const std::string& file) const;
  std::vector<DesignerInfo> list() const;
  std::vector<UnavailableFamily> unavailable() const { return unavailable_; }
  std::string names_list() const;

 private:
  std::map<std::string, DesignerInfo> designers_;
  std::vector<UnavailableFamily> unavailable_;
};

// Registers a designer family at static-initialisation time.
struct DesignerRegistration {
  explicit DesignerRegistration(DesignerInfo info) {
    DesignerRegistry::instance().add(std::move(info));
  }
};

// Parse a designer's options struct O (with visit()) and refuse unknown keys.
template <class O>
O parse_options(const YAML::Node& options, const std::string& file, const std::string& path) {
  O o;
  SchemaReader r(options.IsDefined() && !options.IsNull() ? options
                                                          : YAML::Node(YAML::NodeType::Map),
                 file, path);
  visit(r, o);
  r.finish();
  return o;
}

}  // namespace ismc
