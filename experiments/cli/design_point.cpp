#include "experiments/cli/design_point.hpp"

#include <fstream>
#include <sstream>

#include "core/design/front.hpp"
#include "core/util/errors.hpp"
#include "core/util/messages.hpp"
#include "core/util/text_file.hpp"

namespace ismc::cli {

bool is_design_result(const std::string& path) {
  const auto j = nlohmann::json::parse(read_text_file(path), nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("best") && j.contains("space") &&
         j.contains("designer");
}

DesignPoint read_design_point(const std::string& path, const std::string& origin) {
  const std::string text = read_input_file(path, origin, "a design's result.json");
  DesignPoint d;
  d.file = path;
  try {
    d.result = nlohmann::json::parse(text);
    d.space.controller = d.result.at("controller").get<std::string>();
    for (const auto& v : d.result.at("space")) {
      const std::string name = v.at("name").get<std::string>();
      d.space.variables.push_back(
          parse_variable(name, v.at("lower").get<double>(), v.at("upper").get<double>()));
      if (!d.result.at("best").contains(name))
        throw InputError(path + ": key 'best' has no value for design variable '" + name +
                         "' (the design found no point)");
      d.x.push_back(d.result.at("best").at(name).get<double>());
    }
    if (d.result.contains("multi_objective"))
      for (const auto& o : d.result.at("multi_objective").at("objectives"))
        d.objectives.push_back(o.at("name").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a design result.json (" + e.what() +
                     "); allowed: the result.json of `ismc design`");
  }
  return d;
}

DesignPoint read_front_point(const std::string& dir, long index) {
  DesignPoint d = read_design_point(dir + "/result.json", "--design");
  const std::string file = dir + "/front.csv";
  std::ifstream in(file);
  if (d.objectives.empty() || !in)
    throw InputError(
        bad_value("--pick", "", std::to_string(index),
                  "--pick with the folder of a design of fitness.objectives",
                  dir + " is not a multi-objective design (no objectives in its result.json or "
                        "no front.csv)"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string indices;
  for (const FrontRow& r : parse_front_csv(ss.str(), file, d.space.names(), d.objectives)) {
    if (r.index == index) {
      d.x = r.x;
      d.pick = index;
      return d;
    }
    indices += (indices.empty() ? "" : ", ") + std::to_string(r.index);
  }
  throw InputError(
      bad_value("--pick", "", std::to_string(index),
                "one of " + (indices.empty() ? std::string("(the front is empty)") : indices),
                "no design of " + file + " has that evaluation index"));
}

}  // namespace ismc::cli
