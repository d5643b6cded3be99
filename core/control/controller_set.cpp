#include "core/control/controller_set.hpp"

#include <algorithm>

#include "core/control/controller_registry.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {

std::string path_of(const std::string& name) { return "controllers." + name + "."; }

}  // namespace

ControllerSet::ControllerSet() {
  const ControllerRegistry& reg = ControllerRegistry::instance();
  for (const auto& n : reg.names())
    by_name_[n] = reg.get(n).prototype(YAML::Node(YAML::NodeType::Map), "<defaults>", path_of(n));
}

const ControllerPrototype& ControllerSet::at(const std::string& name) const { return *share(name); }

std::shared_ptr<const ControllerPrototype> ControllerSet::share(const std::string& name) const {
  const auto it = by_name_.find(name);
  if (it == by_name_.end()) ControllerRegistry::instance().get(name);  // throws, naming the known
  return it->second;
}

void ControllerSet::parse(const std::string& name, const YAML::Node& params,
                          const std::string& file) {
  by_name_[name] = ControllerRegistry::instance().get(name).prototype(
      params.IsDefined() && !params.IsNull() ? params : YAML::Node(YAML::NodeType::Map), file,
      path_of(name));
}

void ControllerSet::set(const std::string& name, std::shared_ptr<const ControllerPrototype> p) {
  ControllerRegistry::instance().get(name);  // a known controller
  by_name_[name] = std::move(p);
}

void ControllerSet::merge(const std::string& name, const YAML::Node& overrides,
                          const std::string& file) {
  by_name_[name] = at(name).merged(overrides, file, path_of(name));
}

void ControllerSet::set_values(const std::string& name, const std::vector<std::string>& names,
                               const std::vector<double>& values) {
  const ControllerPrototype& p = at(name);
  const std::vector<int> bound = p.bind(names, name, "", "design variable");
  by_name_[name] = p.with_values(bound, values.data());
}

YAML::Node ControllerSet::yaml() const {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& [name, p] : by_name_) out[name] = p->yaml();
  return out;
}

ControllerSet controller_set_from(const YAML::Node& section, const std::string& file) {
  const ControllerRegistry& reg = ControllerRegistry::instance();
  const auto names = reg.names();
  ControllerSet set;
  for (const auto& kv : section) {
    const std::string n = kv.first.as<std::string>();
    if (std::find(names.begin(), names.end(), n) == names.end())
      throw InputError(file + ": unknown key 'controllers." + n + "' (value '" +
                       to_yaml(kv.second) +
                       "'); allowed keys in 'controllers': " + reg.names_list());
    if (!kv.second.IsMap() && !kv.second.IsNull())
      throw InputError(
          bad_value(file, "controllers." + n, to_yaml(kv.second), "a mapping of parameters"));
    set.parse(n, kv.second, file);
  }
  return set;
}

}  // namespace ismc
