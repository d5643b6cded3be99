#include "core/design/designer_registry.hpp"

#include <optional>

#include "core/util/errors.hpp"
#include "core/util/messages.hpp"

namespace ismc {
namespace {

// A section kept as given: a family without an option schema (a Python designer builds from it
// as it is) or one not built here (written back unchanged, never built).
class SectionAsGiven final : public DesignerOptions {
 public:
  SectionAsGiven(const YAML::Node& section, std::optional<DesignerInfo> info, std::string file,
                 std::string path)
      : text_(section.IsDefined() && !section.IsNull() ? to_yaml(section) : "{}"),
        info_(std::move(info)),
        file_(std::move(file)),
        path_(std::move(path)) {}
  YAML::Node yaml() const override {
    const YAML::Node n = YAML::Load(text_);
    return info_ && info_->resolve ? info_->resolve(n, file_, path_) : n;
  }
  std::unique_ptr<Designer> make(const std::string& algorithm) const override {
    if (!info_ || !info_->make)
      throw InputError(file_ + ": the designer family of '" + path_ + "' is not built here");
    return info_->make(algorithm, YAML::Load(text_), file_, path_);
  }

 private:
  std::string text_;
  std::optional<DesignerInfo> info_;
  std::string file_, path_;
};

}  // namespace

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

std::shared_ptr<const DesignerOptions> DesignerRegistry::options(const std::string& family,
                                                                 const YAML::Node& section,
                                                                 const std::string& file) const {
  const std::string path = "design." + family + ".";
  const auto it = designers_.find(family);
  if (it == designers_.end())
    return std::make_shared<SectionAsGiven>(section, std::nullopt, file, path);
  if (it->second.parse) return it->second.parse(section, file, path);
  return std::make_shared<SectionAsGiven>(section, it->second, file, path);
}

std::unique_ptr<Designer> DesignerRegistry::make(const std::string& name, const YAML::Node& options,
                                                 const std::string& file) const {
  const std::string family = name.substr(0, name.find(':'));
  const auto it = designers_.find(family);
  if (it == designers_.end()) return make(name, nullptr);  // its error
  return make(name, this->options(family, options, file).get());
}

std::unique_ptr<Designer> DesignerRegistry::make(const std::string& name,
                                                 const DesignerOptions* options) const {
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
  if (options) return options->make(algorithm);
  return info.make(algorithm, YAML::Node(), "<defaults>", "design." + family + ".");
}

}  // namespace ismc
