#include "core/control/controller_registry.hpp"

namespace ismc {

ControllerRegistry::ControllerRegistry() {
  register_pid(*this);
  register_ctc(*this);
  register_smc(*this);
  register_task_ismc(*this);
  register_hybrid_ismc(*this);
}

ControllerRegistry& ControllerRegistry::instance() {
  static ControllerRegistry r;
  return r;
}

void ControllerRegistry::add(ControllerEntry e) { entries_[e.name] = std::move(e); }

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& kv : entries_) out.push_back(kv.first);
  return out;
}

std::string ControllerRegistry::names_list() const {
  std::string list;
  for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

const ControllerEntry& ControllerRegistry::get(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end())
    throw InputError("unknown controller '" + name + "'; known controllers: " + names_list());
  return it->second;
}

std::unique_ptr<Controller> make_controller(const Scenario& s, const StewartModel& nominal,
                                            const std::string& name) {
  const std::string n = name.empty() ? s.controller : name;
  const ControllerEntry& e = ControllerRegistry::instance().get(n);
  return e.make(s.controllers[n], s.source, nominal, s);
}

YAML::Node validate_controllers(const Scenario& s) {
  const ControllerRegistry& reg = ControllerRegistry::instance();
  const auto names = reg.names();
  if (std::find(names.begin(), names.end(), s.controller) == names.end())
    throw InputError(s.source + ": key 'controller' has value '" + s.controller +
                     "'; allowed: one of " + reg.names_list());
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : s.controllers) {
    const std::string n = kv.first.as<std::string>();
    if (std::find(names.begin(), names.end(), n) == names.end())
      throw InputError(s.source + ": unknown key 'controllers." + n +
                       "'; allowed keys in 'controllers': " + reg.names_list());
    if (!kv.second.IsMap() && !kv.second.IsNull())
      throw InputError(s.source + ": key 'controllers." + n + "' has value '" +
                       to_yaml(kv.second) + "'; allowed: a mapping of parameters");
  }
  for (const auto& n : names)
    out[n] = reg.get(n).resolve(s.controllers[n], s.source, "controllers." + n + ".");
  return out;
}

}  // namespace ismc
