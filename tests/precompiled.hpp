// The headers every test binary parses: precompiled once for all of them (tests/CMakeLists.txt),
// which halves a test file's compile time. Only third-party and standard headers belong here: a
// project header in it would rebuild every test when it changes.
#pragma once

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>
