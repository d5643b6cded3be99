#pragma once
// Typed design binding (docs/design.md, Design variables). A controller's parameters are parsed
// once into their struct; each design variable is bound, at construction, to one double inside
// that struct (`phi`, or element k of a vector parameter as `K_3`). An evaluation copies the
// struct and writes the candidate's doubles: no YAML on the evaluation path.
#include <cstddef>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/control/controller.hpp"
#include "core/util/errors.hpp"
#include "core/util/format.hpp"
#include "core/util/messages.hpp"
#include "core/util/schema.hpp"

namespace ismc {

// One bindable double: where it sits in the parameter struct and what values it allows.
struct ParameterSlot {
  std::string name;       // design-variable name: "phi", "K_3"
  std::ptrdiff_t offset;  // bytes from the start of the struct
  Range range;
};

// Walks a parameter struct's visit() and records every double (vector elements one by one).
class SlotCollector {
 public:
  explicit SlotCollector(const void* base) : base_(static_cast<const char*>(base)) {}
  void field(const char* key, double& v, Range r) { add(key, &v, r); }
  void field(const char*, int&, Range) {}
  void field(const char*, bool&) {}
  void field(const char*, std::string&, const std::vector<std::string>&) {}
  template <class E>
  void field(const char*, E&, const Choices<E>&) {}
  void field(const char*, std::uint64_t&) {}
  template <int N>
  void field(const char* key, Eigen::Matrix<double, N, 1>& v, Range r) {
    for (int i = 0; i < N; ++i) add(std::string(key) + "_" + std::to_string(i + 1), &v[i], r);
  }
  void vector_field(const char*, std::vector<double>&, int, Range) {}  // not bindable: heap
  template <class T>
  void section(const char*, T&) {}  // nested sections are not design variables
  void raw(const char*, YAML::Node&) {}
  std::vector<ParameterSlot> slots;

 private:
  void add(const std::string& name, const double* p, Range r) {
    slots.push_back({name, reinterpret_cast<const char*>(p) - base_, r});
  }
  const char* base_;
};

// A controller's parsed parameters with bound design variables; builds controllers from
// candidate values. Immutable after construction, safe to use from many threads.
class ControllerPrototype {
 public:
  virtual ~ControllerPrototype() = default;
  // Every bindable name, in schema order.
  virtual const std::vector<ParameterSlot>& slots() const = 0;
  // The controller with slot `bound[i]` set to `values[i]`; nullptr and `error` set if a value
  // is outside its parameter's range.
  virtual std::unique_ptr<Controller> make(const std::vector<int>& bound, const double* values,
                                           const StewartModel& nominal, const ControlContext& ctx,
                                           std::string* error) const = 0;
  // The parameter struct itself with the bound values written, for an evaluator that runs the
  // control law without a Controller object (core/sim/lockstep.hpp): false if `type` is not the
  // struct's type, or (with `error` set) if a value is outside its parameter's range.
  virtual bool parameters(const std::vector<int>& bound, const double* values,
                          const std::type_info& type, void* out, std::string* error) const = 0;
  // The same parameters with `overrides` (a mapping of some of its keys) read over them:
  // InputError naming `file` and the keys under `path` for a bad key or value.
  virtual std::unique_ptr<ControllerPrototype> merged(const YAML::Node& overrides,
                                                      const std::string& file,
                                                      const std::string& path) const = 0;
  // The same parameters with slot `bound[i]` set to `values[i]` (InputError if out of range).
  virtual std::unique_ptr<ControllerPrototype> with_values(const std::vector<int>& bound,
                                                           const double* values) const = 0;
  // Every parameter with its value, as the controller's schema reads it back.
  virtual YAML::Node yaml() const = 0;
  // The controller at these parameters.
  std::unique_ptr<Controller> make(const StewartModel& nominal, const ControlContext& ctx) const {
    return make({}, nullptr, nominal, ctx, nullptr);
  }
  // The slot of each of `names`, in order: the `bound` of make, parameters and with_values. A name
  // no slot has is refused with an InputError naming `source`, `key`, the name and every slot of
  // `controller` (this prototype's controller).
  std::vector<int> bind(const std::vector<std::string>& names, const std::string& controller,
                        const std::string& source, const std::string& key) const {
    std::vector<int> bound;
    const std::vector<ParameterSlot>& all = slots();
    for (const std::string& name : names) {
      std::size_t k = 0;
      while (k < all.size() && all[k].name != name) ++k;
      if (k == all.size()) {
        std::string list;
        for (const ParameterSlot& slot : all) list += (list.empty() ? "" : ", ") + slot.name;
        throw InputError(bad_value(source, key, name,
                                   "a parameter of controller '" + controller + "': " + list));
      }
      bound.push_back(static_cast<int>(k));
    }
    return bound;
  }
};

template <class P>
bool parameters_as(const ControllerPrototype& proto, const std::vector<int>& bound,
                   const double* values, P& out, std::string* error) {
  return proto.parameters(bound, values, typeid(P), &out, error);
}

template <class P, class C>
class TypedPrototype final : public ControllerPrototype {
 public:
  TypedPrototype(P base, std::string path) : base_(std::move(base)), path_(std::move(path)) {
    SlotCollector c(&base_);
    visit(c, base_);
    slots_ = std::move(c.slots);
  }
  const std::vector<ParameterSlot>& slots() const override { return slots_; }
  std::unique_ptr<Controller> make(const std::vector<int>& bound, const double* values,
                                   const StewartModel& nominal, const ControlContext& ctx,
                                   std::string* error) const override {
    P p;
    if (!fill(bound, values, p, error)) return nullptr;
    return std::make_unique<C>(p, nominal, ctx);
  }
  bool parameters(const std::vector<int>& bound, const double* values, const std::type_info& type,
                  void* out, std::string* error) const override {
    return type == typeid(P) && fill(bound, values, *static_cast<P*>(out), error);
  }
  std::unique_ptr<ControllerPrototype> merged(const YAML::Node& overrides, const std::string& file,
                                              const std::string& path) const override {
    P p = base_;
    SchemaReader r(
        overrides.IsDefined() && !overrides.IsNull() ? overrides : YAML::Node(YAML::NodeType::Map),
        file, path);
    visit(r, p);  // reads the keys present, keeps the others
    r.finish();
    return std::make_unique<TypedPrototype>(std::move(p), path_);
  }
  std::unique_ptr<ControllerPrototype> with_values(const std::vector<int>& bound,
                                                   const double* values) const override {
    P p;
    std::string error;
    if (!fill(bound, values, p, &error)) throw InputError(error);
    return std::make_unique<TypedPrototype>(std::move(p), path_);
  }
  YAML::Node yaml() const override {
    P p = base_;
    SchemaWriter w;
    visit(w, p);
    return w.node();
  }

 private:
  bool fill(const std::vector<int>& bound, const double* values, P& p, std::string* error) const {
    p = base_;
    char* raw = reinterpret_cast<char*>(&p);
    for (std::size_t i = 0; i < bound.size(); ++i) {
      const ParameterSlot& s = slots_[bound[i]];
      if (!s.range.contains(values[i])) {
        if (error)
          *error = bad_value("", path_ + s.name, format_number(values[i], digits::value),
                             s.range.describe());
        return false;
      }
      *reinterpret_cast<double*>(raw + s.offset) = values[i];
    }
    return true;
  }

  P base_;
  std::string path_;
  std::vector<ParameterSlot> slots_;
};

}  // namespace ismc
