#include "core/design/designer_registry.hpp"

#include "core/util/errors.hpp"
#include "core/util/messages.hpp"

namespace ismc {

DesignerRegistry& DesignerRegistry::instance() {
  static DesignerRegistry r;
  return r;
}

void DesignerRegistry::add(DesignerInfo info) {
  if (designers_.count(info.name))
    throw InputError("designer family '" + info.name +
                     "' is registered twice; allowed: one "
                     "registration per name (rename one of them)");
  designers_[info.name] = std::move(info);
}

void DesignerRegistry::add_unavailable(const UnavailableFamily& f) { unavailable_.push_back(f); }

void DesignerRegistry::check() const {
  if (!deferred_error_.empty()) throw InputError(deferred_error_);
}

std::vector<DesignerInfo> DesignerRegistry::list() const {
  check();
  std::vector<DesignerInfo> out;
  for (const auto& kv : designers_) out.push_back(kv.second);
  return out;
}

std::string DesignerRegistry::names_list() const {
  std::vector<std::string> names;
  for (const auto& kv : designers_)
    names.push_back(kv.first + (kv.second.takes_algorithm ? ":ALG" : ""));
  return join(names);
}

YAML::Node DesignerRegistry::resolve(const std::string& family, const YAML::Node& options,
                                     const std::string& file) const {
  const auto it = designers_.find(family);
  if (it == designers_.end() || !it->second.resolve) return YAML::Clone(options);
  return it->second.resolve(options, file, "design." + family + ".");
}

std::unique_ptr<Designer> DesignerRegistry::make(const std::string& name, const YAML::Node& options,
                                                 const std::string& file) const {
  check();
  const auto colon = name.find(':');
  const std::string family = name.substr(0, colon);
  const std::string algorithm = colon == std::string::npos ? "" : name.substr(colon + 1);
  const auto it = designers_.find(family);
  if (it == designers_.end()) {
    for (const auto& u : unavailable_)
      if (family == u.family)
        throw InputError("designer '" + name + "': the " + family +
                         " family was not built; install the Debian package " + u.package +
                         " and configure with -D" + u.option + "=ON");
    throw InputError("unknown designer '" + name + "'; known designers: " + names_list() +
                     " (a plugin's designer: load its library with --plugin FILE, or list it "
                     "under `plugins:` in a suite file; docs/plugins.md)");
  }
  const DesignerInfo& info = it->second;
  if (!info.takes_algorithm && !algorithm.empty())
    throw InputError("designer '" + name + "': " + family + " takes no sub-algorithm");
  if (info.takes_algorithm && algorithm.empty()) {
    throw InputError("designer '" + name + "' needs an algorithm, as " + family +
                     ":ALG with ALG one of " + join(info.algorithms));
  }
  return info.make(algorithm, options, file, "design." + family + ".");
}

}  // namespace ismc
