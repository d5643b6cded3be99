#pragma once
// Error types shared by the whole project.
//  - InputError: bad user input (scenario file, CLI flag); the CLI maps it to exit code 2.
//  - RuntimeFailure: something failed while running; exit code 1.
#include <stdexcept>
#include <string>

namespace ismc {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

class RuntimeFailure : public std::runtime_error {
 public:
  explicit RuntimeFailure(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ismc
