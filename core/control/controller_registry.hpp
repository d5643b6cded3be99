#pragma once
// Controllers by name. Each entry validates its own parameter section and builds the controller
// against the nominal model. Unknown names are refused with the list of known ones.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/parameter_binding.hpp"
#include "core/util/schema.hpp"

namespace ismc {

struct ControllerEntry {
  std::string name;
  std::string description;
  // parse and validate `params` once into the typed struct (messages name file and path): the
  // scenario's parameters of this controller (core/control/controller_set.hpp), with design
  // variables bound to its doubles
  std::function<std::unique_ptr<ControllerPrototype>(
      const YAML::Node& params, const std::string& file, const std::string& path)>
      prototype;
};

class ControllerRegistry {
 public:
  static ControllerRegistry& instance();
  void add(ControllerEntry e);
  const ControllerEntry& get(const std::string& name) const;  // InputError if unknown
  std::vector<std::string> names() const;
  std::string names_list() const;

 private:
  ControllerRegistry();
  std::map<std::string, ControllerEntry> entries_;
};

// Build a controller entry from a parameter struct P (with visit()) and a controller class C
// constructible as C(const P&, const StewartModel& nominal, const ControlContext&).
template <class P, class C>
ControllerEntry controller_entry(std::string name, std::string description) {
  ControllerEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  auto parse = [](const YAML::Node& params, const std::string& file, const std::string& path) {
    P p;
    SchemaReader r(params.IsDefined() ? params : YAML::Node(YAML::NodeType::Map), file, path);
    visit(r, p);
    r.finish();
    return p;
  };
  e.prototype = [parse](const YAML::Node& params, const std::string& file,
                        const std::string& path) -> std::unique_ptr<ControllerPrototype> {
    return std::make_unique<TypedPrototype<P, C>>(parse(params, file, path), path);
  };
  return e;
}

// Built-in controllers (each defined in its own file).
void register_pid(ControllerRegistry& r);
void register_ctc(ControllerRegistry& r);
void register_smc(ControllerRegistry& r);
void register_task_ismc(ControllerRegistry& r);
void register_hybrid_ismc(ControllerRegistry& r);

}  // namespace ismc
