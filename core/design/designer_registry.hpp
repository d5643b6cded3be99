#pragma once
// Designers by name. A family registers itself (static registration in its own folder); names of
// the form `family:ALG` select a sub-algorithm. Families whose library was not found at build
// time are listed as unavailable and say how to enable them.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/design/designer.hpp"
#include "core/util/schema.hpp"
#include "core/util/schema_describe.hpp"

namespace ismc {

// One designer family's section (`design.<family>`), parsed once by the family's option schema:
// what a scenario holds instead of the YAML, and what builds the designer.
class DesignerOptions {
 public:
  virtual ~DesignerOptions() = default;
  // every option with its value, as the schema reads it back (resolved scenario.yaml)
  virtual YAML::Node yaml() const = 0;
  // the family's designer with these options; `algorithm` is the ALG of `family:ALG` or empty
  virtual std::unique_ptr<Designer> make(const std::string& algorithm) const = 0;
};

struct DesignerInfo {
  std::string name;                     // family name (`ga`, `nlopt`)
  std::string description;              // one line
  bool takes_algorithm = false;         // accepts `name:ALG`
  std::vector<std::string> algorithms;  // known sub-algorithms, for listing
  // needs a multi-objective problem (fitness.objectives, docs/multi_objective.md#designers)
  bool multi_objective = false;
  // Build from the sub-algorithm (empty if none) and the designer's option section.
  // `file`/`path` locate the options for error messages.
  std::function<std::unique_ptr<Designer>(const std::string& algorithm, const YAML::Node& options,
                                          const std::string& file, const std::string& path)>
      make;
  // The option section with every option and its value (defaults filled in), as it reads back.
  std::function<YAML::Node(const YAML::Node& options, const std::string& file,
                           const std::string& path)>
      resolve;
  // Every option with its default and what it allows (`ismc designers --options NAME`).
  std::function<std::vector<OptionDoc>()> describe;
  // The option section parsed into the family's typed options (set by designer_entry; a family
  // without it, such as a Python designer, keeps its section as given and builds through make).
  std::function<std::shared_ptr<const DesignerOptions>(
      const YAML::Node& options, const std::string& file, const std::string& path)>
      parse;
};

struct UnavailableFamily {
  const char* family;
  const char* package;
  const char* option;
};

class DesignerRegistry {
 public:
  static DesignerRegistry& instance();
  // InputError if `info.name` is already registered (two families must not share a name).
  void add(DesignerInfo info);
  void add_unavailable(const UnavailableFamily& f);
  // Build `name` (e.g. "ga", "nlopt:LN_BOBYQA") with options; InputError if unknown.
  std::unique_ptr<Designer> make(const std::string& name, const YAML::Node& options,
                                 const std::string& file) const;
  // The same from parsed options (null: the family's defaults).
  std::unique_ptr<Designer> make(const std::string& name, const DesignerOptions* options) const;
  // Parse `family`'s section (design.<family>); an unbuilt family's section is kept as given.
  std::shared_ptr<const DesignerOptions> options(const std::string& family,
                                                 const YAML::Node& section,
                                                 const std::string& file) const;
  std::vector<DesignerInfo> list() const;
  // The option section of `family` with every option and its value; an unbuilt or unknown family's
  // section is returned as given.
  YAML::Node resolve(const std::string& family, const YAML::Node& options,
                     const std::string& file) const;
  // A registration error found before main; make() and list() raise it as an InputError.
  void defer_error(const std::string& message) { deferred_error_ = message; }
  std::vector<UnavailableFamily> unavailable() const { return unavailable_; }
  std::string names_list() const;

 private:
  std::map<std::string, DesignerInfo> designers_;
  std::vector<UnavailableFamily> unavailable_;
  std::string deferred_error_;
  void check() const;
};

// Parse a designer's options struct O (with visit()) and refuse unknown keys.
template <class O>
O parse_options(const YAML::Node& options, const std::string& file, const std::string& path) {
  O o;
  SchemaReader r(
      options.IsDefined() && !options.IsNull() ? options : YAML::Node(YAML::NodeType::Map), file,
      path);
  visit(r, o);
  r.finish();
  return o;
}

// Where a designer's options came from and which sub-algorithm was asked for, for designers
// that need them (messages, `family:ALG`).
struct DesignerArgs {
  std::string algorithm;  // empty for families without sub-algorithms
  std::string file;       // the scenario file, for messages
  std::string path;       // the options' key prefix, e.g. "design.ga."
};

// A family's options struct O, parsed, and how its designer D is built from it.
template <class D, class O>
class TypedDesignerOptions final : public DesignerOptions {
 public:
  TypedDesignerOptions(O o, std::string file, std::string path)
      : o_(std::move(o)), file_(std::move(file)), path_(std::move(path)) {}
  YAML::Node yaml() const override {
    O o = o_;
    SchemaWriter w;
    visit(w, o);
    return w.node();
  }
  std::unique_ptr<Designer> make(const std::string& algorithm) const override {
    if constexpr (std::is_constructible_v<D, const O&, const DesignerArgs&>)
      return std::make_unique<D>(o_, DesignerArgs{algorithm, file_, path_});
    else
      return std::make_unique<D>(o_);
  }

 private:
  O o_;
  std::string file_, path_;
};

// The one way to describe a designer family: its options struct O (with visit(V&, O&), parsed
// and checked for unknown keys) and its class D, built as D(const O&) or, when it needs them,
// D(const O&, const DesignerArgs&). Cross-field checks belong in D's constructor (InputError).
// `algorithms` non-empty: the family is selected as `name:ALG`.
template <class D, class O>
DesignerInfo designer_entry(std::string name, std::string description,
                            std::vector<std::string> algorithms = {}) {
  DesignerInfo info;
  info.name = std::move(name);
  info.description = std::move(description);
  info.takes_algorithm = !algorithms.empty();
  info.algorithms = std::move(algorithms);
  info.parse = [](const YAML::Node& options, const std::string& file,
                  const std::string& path) -> std::shared_ptr<const DesignerOptions> {
    return std::make_shared<TypedDesignerOptions<D, O>>(parse_options<O>(options, file, path), file,
                                                        path);
  };
  info.make = [parse = info.parse](const std::string& algorithm, const YAML::Node& options,
                                   const std::string& file, const std::string& path) {
    return parse(options, file, path)->make(algorithm);
  };
  info.resolve = [parse = info.parse](const YAML::Node& options, const std::string& file,
                                      const std::string& path) {
    return parse(options, file, path)->yaml();
  };
  info.describe = [] {
    O o;
    SchemaDescriber d;
    visit(d, o);
    return d.rows();
  };
  return info;
}

// Registers a designer family at static-initialisation time.
// An error here cannot be thrown (it would end the process before main), so it is kept and
// raised by the registry's first use.
struct DesignerRegistration {
  explicit DesignerRegistration(DesignerInfo info) {
    try {
      DesignerRegistry::instance().add(std::move(info));
    } catch (const std::exception& e) {
      DesignerRegistry::instance().defer_error(e.what());
    }
  }
};

}  // namespace ismc
